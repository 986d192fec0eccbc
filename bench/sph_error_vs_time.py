#!/usr/bin/python3
"""Run time against error for the SPH: the reference slope's critical cohesion against spacing.

    bench/sph_error_vs_time.py [OUT] [--runs DIR] [--build DIR] [--quick]

For each spacing, `landslide critical-cohesion data/scenes/zienkiewicz_slope.yaml` (bisection of the
cohesion, every trial from the search's one gravity checkpoint) in plane strain at 1.0, 0.5, 1/3, 0.25 and
0.2 m and in a 3D periodic slice seven spacings wide at 1.0, 0.5 and 1/3 m (the slice's searches start
from the plane-strain bracket of the same spacing, +-400 Pa, since a 3D trial costs about 40 times a
plane-strain one). Each search's wall time is its own (`summary.json` wall_time_s, gravity stage
included). The error is taken against the finest plane-strain answer and against Bishop's simplified
method on the same geometry (`landslide lem --critical-cohesion`); the observed order is the slope of a
least-squares line through log |c(h) - c_finest| against log h (spacings coarser than the finest).
Beside it, the validation tests' elastic references against spacing (`bench_sph_convergence`): the
geostatic column's sigma_v and K0 sigma_h, and the elastic column's period.

Writes OUT/sph_error_vs_time.json and OUT/error_vs_time.png (default OUT: bench/results); the searches go
to --runs (default /tmp/landslide-sph-error-vs-time) and a search already there (its summary.json) is
reused, so an interrupted bench resumes. About 45 minutes on 2 cores (--quick: plane strain to 0.25 m
and the slice at 1.0 and 0.5 m, about 15). Never part of CI.
"""
import json
import math
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import benchinfo  # noqa: E402

ROOT = benchinfo.ROOT
SCENE = ROOT / "data" / "scenes" / "zienkiewicz_slope.yaml"
PLANE = [1.0, 0.5, 1.0 / 3.0, 0.25, 0.2]
SLICE = [1.0, 0.5, 1.0 / 3.0]
TOLERANCE = 50.0  # Pa: the bracket's width, 1.7% of 3 kPa
SLICE_TOLERANCE = 100.0
GEOSTATIC = {2: [1.0, 0.5, 0.25, 0.125], 3: [1.0, 0.5, 0.25]}
WAVE = {2: [1.0, 0.5, 0.25, 0.125], 3: [1.0, 0.5, 0.25]}


def label(h):
    return f"{h:.3f}".rstrip("0").rstrip(".")


def search(build, runs, dimension, h, low, high, tolerance, suffix=""):
    d = runs / f"cc-{dimension}d-{label(h)}{suffix}"
    summary = d / "summary.json"
    if not summary.exists():
        if d.exists():
            subprocess.run(["rm", "-rf", str(d)], check=True)
        cmd = [str(build / "bin" / "landslide"), "critical-cohesion", str(SCENE), "--out", str(d),
               "--set", f"sph.spacing={h!r}", "--low", f"{low:.0f}", "--high", f"{high:.0f}",
               "--tolerance", f"{tolerance:.0f}"]
        if dimension == 3:
            cmd += ["--set", "dimension=3", "--set", f"geometry.width={7 * h!r}"]
        print("+", " ".join(cmd), flush=True)
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            print(r.stderr[-2000:], file=sys.stderr)
            return {"dimension": dimension, "spacing_m": h, "error": r.stderr.strip().splitlines()[-1:],
                    "exit_status": r.returncode}
    s = json.loads(summary.read_text())
    cc = s["critical_cohesion"]
    if cc.get("estimate") is None:
        return {"dimension": dimension, "spacing_m": h, "low_pa": low, "high_pa": high, "bracketed": False,
                "broke_down_at_pa": s.get("broke_down_at"), "breakdowns": s.get("breakdowns"),
                "error": [r.get("error", "") for r in s.get("runs", []) if r.get("broke_down")][:1],
                "wall_s": s["wall_time_s"], "dir": str(d)}
    particles = None
    for run in s.get("runs", []):
        rs = Path(run["dir"]) / "summary.json"
        if rs.exists():
            particles = json.loads(rs.read_text()).get("particles", {}).get("soil")
            break
    return {"dimension": dimension, "spacing_m": h, "critical_cohesion_pa": cc["estimate"],
            "stable_min_pa": cc["stable_min"], "failed_max_pa": cc["failed_max"], "tolerance_pa": tolerance,
            "bracketed": s.get("bracketed"), "trials": len(s.get("runs", [])), "wall_s": s["wall_time_s"], "soil_particles": particles,
            "dir": str(d)}


def convergence(build, which, dimension, h):
    out = subprocess.run([str(build / "bin" / "bench_sph_convergence"), "--case", which, "--dimension",
                          str(dimension), "--spacing", repr(h)], capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def order(hs, errors):
    """Least-squares slope of log(error) against log(h) where the error is positive."""
    pts = [(math.log(h), math.log(e)) for h, e in zip(hs, errors) if e is not None and e > 0]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else None


def plot(res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.5))
    for dim, marker, name in [(2, "o", "plane strain"), (3, "s", "3D slice")]:
        rows = [r for r in res["critical_cohesion"] if r["dimension"] == dim and "critical_cohesion_pa" in r]
        if not rows:
            continue
        t = [r["wall_s"] for r in rows]
        a1.loglog(t, [max(r["error_vs_bishop"], 1e-4) for r in rows], marker + "-", label=f"{name}: against Bishop")
        fin = [(r["wall_s"], r["error_vs_finest"]) for r in rows if r["error_vs_finest"] and r["error_vs_finest"] > 0]
        if fin:
            a1.loglog([x[0] for x in fin], [x[1] for x in fin], marker + "--", label=f"{name}: against the finest")
        for r in rows:
            a1.annotate(f"{r['spacing_m']:.2g} m", (r["wall_s"], max(r["error_vs_bishop"], 1e-4)),
                        textcoords="offset points", xytext=(4, 4), fontsize=7)
    a1.set_xlabel("wall time of the search (s, 2 cores)")
    a1.set_ylabel("relative error of the critical cohesion")
    ex = res.get("extrapolated_plane_strain_order1")
    a1.set_title("critical cohesion: error against run time" +
                 (f"\n(plane strain extrapolated to h -> 0: {ex['critical_cohesion_pa']:.0f} Pa, "
                  f"Bishop {res['bishop']['critical_cohesion_pa']:.0f} Pa)" if ex else ""), fontsize=9)
    a1.legend(fontsize=7)
    for key, name in [("geostatic_sigma_v", "geostatic sigma_v (RMS)"), ("geostatic_sigma_h", "geostatic K0 sigma_h (RMS)"),
                      ("wave_period", "elastic wave period")]:
        for dim, ls in [(2, "-"), (3, ":")]:
            rows = [r for r in res["elastic"][key] if r["dimension"] == dim]
            if rows:
                a2.loglog([r["spacing_m"] for r in rows], [max(r["error"], 1e-5) for r in rows], "o" + ls,
                          label=f"{name}, {dim}D (order {res['elastic']['orders'][f'{key}_{dim}d'] or 0:.2f})")
    rows = [r for r in res["critical_cohesion"] if r["dimension"] == 2 and r.get("error_vs_finest")]
    if rows:
        a2.loglog([r["spacing_m"] for r in rows], [r["error_vs_finest"] for r in rows], "k^-",
                  label=f"critical cohesion vs finest, 2D (order {res['orders']['critical_cohesion_2d_vs_finest'] or 0:.2f})")
    a2.set_xlabel("particle spacing h (m)")
    a2.set_ylabel("relative error")
    a2.set_title("error against spacing")
    a2.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    o = benchinfo.options("sph_error_vs_time.py", "/tmp/landslide-sph-error-vs-time",
                          ["landslide", "bench_sph_convergence"], {"--quick": (None, False)})
    out, runs, build, quick = o["out"], o["runs"], o["build"], o["quick"]
    plane = PLANE[:4] if quick else PLANE
    slice_ = SLICE[:2] if quick else SLICE

    t0 = time.time()
    lem = json.loads(subprocess.run([str(build / "bin" / "landslide"), "lem", str(SCENE), "--critical-cohesion",
                                     "--json"], capture_output=True, text=True, check=True).stdout)
    lem_wall = time.time() - t0
    bishop = lem["critical_cohesion"]

    results = []
    for h in plane:
        r = search(build, runs, 2, h, 2000, 5000, TOLERANCE)
        prev = next((x for x in reversed(results) if "critical_cohesion_pa" in x), None)
        if "critical_cohesion_pa" not in r and prev:
            # A failed trial far below the answer slides fast, and at fine spacings the SPH can break down
            # in that slide (large deformation, issue 15) before the detector decides: search again in a
            # bracket around the next coarser spacing's answer, where the slides are slow.
            print(f"  {h:.3g} m: no answer in 2-5 kPa ({r.get('error')}); again in {prev['critical_cohesion_pa']:.0f} +- 400 Pa")
            r2 = search(build, runs, 2, h, prev["critical_cohesion_pa"] - 400, prev["critical_cohesion_pa"] + 400,
                        TOLERANCE, "-narrow")
            r2["first_attempt"] = r
            r = r2
        results.append(r)
    plane_at = {r["spacing_m"]: r for r in results if "critical_cohesion_pa" in r}
    for h in slice_:
        c2 = plane_at.get(h, {}).get("critical_cohesion_pa", 3000.0)
        results.append(search(build, runs, 3, h, c2 - 400, c2 + 400, SLICE_TOLERANCE))

    ok = [r for r in results if "critical_cohesion_pa" in r]
    finest = min((r for r in ok if r["dimension"] == 2), key=lambda r: r["spacing_m"], default=None)
    for r in ok:
        r["error_vs_bishop"] = abs(r["critical_cohesion_pa"] / bishop - 1.0)
        r["error_vs_finest"] = abs(r["critical_cohesion_pa"] / finest["critical_cohesion_pa"] - 1.0) if finest else None
        if r is finest:
            r["error_vs_finest"] = None
    orders = {}
    for dim in (2, 3):
        rows = [r for r in ok if r["dimension"] == dim and r is not finest]
        orders[f"critical_cohesion_{dim}d_vs_finest"] = order([r["spacing_m"] for r in rows],
                                                              [r["error_vs_finest"] for r in rows])
        rows = [r for r in ok if r["dimension"] == dim]
        orders[f"critical_cohesion_{dim}d_vs_bishop"] = order([r["spacing_m"] for r in rows],
                                                              [r["error_vs_bishop"] for r in rows])

    # The bracket is 50 Pa wide (1.5%), so the differences between the finest spacings (25-100 Pa) are
    # too close to it for an order from them; a first-order fit c(h) = c0 + k h through the three finest
    # plane-strain answers extrapolates to h -> 0 instead.
    extrapolated = None
    fine = sorted((r for r in ok if r["dimension"] == 2), key=lambda r: r["spacing_m"])[:3]
    if len(fine) == 3:
        hs = [r["spacing_m"] for r in fine]
        cs = [r["critical_cohesion_pa"] for r in fine]
        mh, mc = sum(hs) / 3, sum(cs) / 3
        k = sum((h - mh) * (c - mc) for h, c in zip(hs, cs)) / sum((h - mh) ** 2 for h in hs)
        c0 = mc - k * mh
        extrapolated = {"spacings_m": hs, "critical_cohesion_pa": c0, "slope_pa_per_m": k,
                        "vs_bishop": c0 / bishop - 1.0}

    elastic = {"geostatic_sigma_v": [], "geostatic_sigma_h": [], "wave_period": []}
    for dim, hs in GEOSTATIC.items():
        for h in (hs[:3] if quick else hs):
            g = convergence(build, "geostatic", dim, h)
            print(f"geostatic {dim}D h {h}: sigma_v RMS {g['error_rms']:.4f}, sigma_h {g['error_h_rms']:.4f}, {g['wall_s']:.1f} s", flush=True)
            common = {"dimension": dim, "spacing_m": h, "wall_s": g["wall_s"], "particles": g["particles"], "steps": g["steps"]}
            elastic["geostatic_sigma_v"].append(dict(common, error=g["error_rms"], error_max=g["error_max"]))
            elastic["geostatic_sigma_h"].append(dict(common, error=g["error_h_rms"], error_max=g["error_h_max"]))
    for dim, hs in WAVE.items():
        for h in (hs[:3] if quick else hs):
            w = convergence(build, "wave", dim, h)
            print(f"wave {dim}D h {h}: period {w['period_s']} against {w['period_expected_s']}, {w['wall_s']:.1f} s", flush=True)
            elastic["wave_period"].append({"dimension": dim, "spacing_m": h, "wall_s": w["wall_s"], "particles": w["particles"],
                                           "steps": w["steps"], "error": w["error_max"], "period_s": w["period_s"],
                                           "period_expected_s": w["period_expected_s"]})
    elastic["orders"] = {}
    for key, rows in list(elastic.items()):
        if key == "orders":
            continue
        for dim in (2, 3):
            sel = [r for r in rows if r["dimension"] == dim]
            elastic["orders"][f"{key}_{dim}d"] = order([r["spacing_m"] for r in sel], [r["error"] for r in sel])

    res = {"bench": "sph_error_vs_time", "scene": str(SCENE.relative_to(ROOT)),
           "bishop": {"critical_cohesion_pa": bishop, "wall_s": lem_wall},
           "finest": {"dimension": 2, "spacing_m": finest["spacing_m"]} if finest else None,
           "critical_cohesion": results, "orders": orders, "extrapolated_plane_strain_order1": extrapolated,
           "elastic": elastic}
    path = benchinfo.write_result("sph_error_vs_time", res, out)
    plot(res, out / "error_vs_time.png")
    print(f"{'dim':>3} {'h (m)':>6} {'c (Pa)':>8} {'bracket':>13} {'vs Bishop':>9} {'vs finest':>9} {'trials':>6} {'wall (s)':>8}")
    for r in ok:
        fin = f"{100 * r['error_vs_finest']:.1f}%" if r["error_vs_finest"] is not None else "-"
        print(f"{r['dimension']:>3} {r['spacing_m']:>6.3f} {r['critical_cohesion_pa']:>8.0f} "
              f"{r['failed_max_pa']:>6.0f}-{r['stable_min_pa']:<6.0f} {100 * r['error_vs_bishop']:>8.1f}% {fin:>9} "
              f"{r['trials']:>6} {r['wall_s']:>8.1f}")
    print(f"Bishop {bishop:.0f} Pa; orders {orders}; elastic orders {elastic['orders']}")
    if extrapolated:
        print(f"plane strain extrapolated to h -> 0 (first order, three finest): {extrapolated['critical_cohesion_pa']:.0f} Pa, "
              f"{100 * extrapolated['vs_bishop']:+.1f}% against Bishop")
    print(f"wrote {path} and {out / 'error_vs_time.png'}")


if __name__ == "__main__":
    main()
