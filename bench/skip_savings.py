#!/usr/bin/python3
""""Skip what a scene doesn't need", measured: each saving the code makes, with it and without.

    bench/skip_savings.py [OUT] [--runs DIR] [--build DIR] [--repeat R]

1. Stage-1 checkpoint reuse in a strength search: `landslide critical-cohesion` on the reference slope at
   0.5 m (every trial restarted from the search's one gravity checkpoint) against every one of its trials
   run from scratch as a two-stage `landslide run` at the trial's cohesion; the decisions must agree.
2. Plane strain instead of a 3D slice for the same answer: the critical cohesion and the search's wall
   time at 0.5 m in both (from OUT/sph_error_vs_time.json, bench/sph_error_vs_time.py; skipped without it).
3. Early stop on the failure decision: the reference slope at 3 kPa (fails) and 4.5 kPa (stands) with
   `failure.stop_on_decision` true and false (then it runs to time.end = 6 s); the decision must agree.
4. The sphere fast path: the dense bed of bench_dem_bed (20,000 spheres, 300 steps) as spheres and as
   super-quadrics of the same shape (n = 2, one semi-axis shorter by 1e-9, which takes the general path);
   the beds must end alike.
5. Neighbour-list reuse: the DEM bed with its Verlet skin (1.5 mm) and with none (the broad phase rebuilt
   every step), and the reference slope's failure run with `sph.neighbour_skin` 0.25 and 0.
6. No DEM for a stable slope: the default landslide at 30 kPa (ends after sph.failure) against the same
   landslide at its 3 kPa (the whole hand-over and run-out).
Timed cases run alternately, --repeat times (default 2), alone on the machine; the JSON keeps every wall
time and the saving is the ratio of the medians. Writes OUT/skip_savings.json (default bench/results).
About 10 minutes on 2 cores. Never part of CI.
"""
import functools
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import benchinfo  # noqa: E402

ROOT = benchinfo.ROOT
SLOPE = ROOT / "data" / "scenes" / "zienkiewicz_slope.yaml"
LANDSLIDE = ROOT / "data" / "scenes" / "zienkiewicz_landslide.yaml"


def landslide(build, args, out):
    cmd = [str(build / "bin" / "landslide")] + args + ["--out", str(out), "--force", "--quiet"]
    t0 = time.time()
    r = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - t0
    if r.returncode not in (0,):
        raise SystemExit(f"error: {' '.join(cmd)} exited {r.returncode}: {r.stderr[-1500:]}")
    return wall, json.loads((Path(out) / "summary.json").read_text())


def decision(s):
    f = s.get("failure") or {}
    return {"failed": f.get("detected"), "decided_by": f.get("decided_by"), "time_s": f.get("time_s")}


def slope_run(build, sets, out):
    """A timed run of the reference slope with `sets` (KEY=VALUE): its wall time, decision and steps."""
    wall, s = landslide(build, ["run", str(SLOPE)] + [a for kv in sets for a in ("--set", kv)], out)
    return wall, {"decision": decision(s), "simulated_s": s.get("simulated_time_s"), "steps": s.get("steps")}


def bed_run(build, extra):
    """bench_dem_bed's dense bed, 300 steps: its timed steps' wall time and its JSON line."""
    cmd = [str(build / "bin" / "bench_dem_bed"), "--steps", "300"] + extra
    j = json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.strip().splitlines()[-1])
    return j["wall_s"], j


def alternate(repeat, cases):
    """cases: {name: callable returning (wall, detail)}; runs them in turn `repeat` times."""
    res = {name: {"walls_s": [], "detail": None} for name in cases}
    for _ in range(repeat):
        for name, fn in cases.items():
            wall, detail = fn()
            res[name]["walls_s"].append(round(wall, 3))
            res[name]["detail"] = detail
    for v in res.values():
        v["median_s"] = statistics.median(v["walls_s"])
    return res


def saving(with_, without):
    return {"with_s": with_["median_s"], "without_s": without["median_s"],
            "speedup": without["median_s"] / with_["median_s"] if with_["median_s"] > 0 else None}


def main():
    o = benchinfo.options("skip_savings.py", "/tmp/landslide-skip-savings", ["landslide", "bench_dem_bed"],
                          {"--repeat": (int, 2)})
    out, runs, build, repeat = o["out"], o["runs"], o["build"], o["repeat"]
    res = {"bench": "skip_savings"}

    # 1. Stage-1 reuse.
    print("1. strength search with the gravity checkpoint reused, and its trials from scratch", flush=True)
    sdir = runs / "search"
    subprocess.run(["rm", "-rf", str(sdir)], check=True)
    t0 = time.time()
    subprocess.run([str(build / "bin" / "landslide"), "critical-cohesion", str(SLOPE), "--out", str(sdir),
                    "--low", "2000", "--high", "5000", "--tolerance", "100"], check=True, capture_output=True)
    search_wall = time.time() - t0
    search = json.loads((sdir / "summary.json").read_text())
    scratch, agree = [], 0
    for k, trial in enumerate(search["runs"]):
        c = trial["cohesion"]
        wall, s = landslide(build, ["run", str(SLOPE), "--set", f"material.cohesion={c!r}"], runs / f"scratch-{k}")
        ts = json.loads((Path(trial["dir"]) / "summary.json").read_text())
        same = decision(s)["failed"] == decision(ts)["failed"]
        agree += same
        scratch.append({"cohesion_pa": c, "wall_s": round(wall, 3), "failed": decision(s)["failed"],
                        "search_trial_failed": decision(ts)["failed"], "agree": same})
    total = sum(x["wall_s"] for x in scratch)
    res["stage1_reuse"] = {"trials": len(scratch), "search_wall_s": round(search_wall, 3),
                           "search_gravity_stage_wall_s": None, "trials_from_scratch_wall_s": round(total, 3),
                           "speedup": total / search_wall, "decisions_agree": f"{agree}/{len(scratch)}",
                           "scratch_runs": scratch, "critical_cohesion": search["critical_cohesion"]}
    g = sdir / "gravity" / "summary.json"
    if g.exists():
        res["stage1_reuse"]["search_gravity_stage_wall_s"] = json.loads(g.read_text()).get("wall_time_s")

    # 2. Plane strain instead of a slice.
    evt = Path(out) / "sph_error_vs_time.json"
    if evt.exists():
        rows = json.loads(evt.read_text())["critical_cohesion"]
        at = {(r["dimension"], round(r["spacing_m"], 3)): r for r in rows if "critical_cohesion_pa" in r}
        if (2, 0.5) in at and (3, 0.5) in at:
            p, q = at[(2, 0.5)], at[(3, 0.5)]
            res["plane_strain_instead_of_slice"] = {
                "spacing_m": 0.5, "plane_strain": {"critical_cohesion_pa": p["critical_cohesion_pa"], "wall_s": p["wall_s"],
                                                   "trials": p["trials"]},
                "slice": {"critical_cohesion_pa": q["critical_cohesion_pa"], "wall_s": q["wall_s"], "trials": q["trials"]},
                "difference": q["critical_cohesion_pa"] / p["critical_cohesion_pa"] - 1.0,
                "wall_per_trial_ratio": (q["wall_s"] / q["trials"]) / (p["wall_s"] / p["trials"])}
    else:
        print(f"2. skipped: {evt} is missing (run bench/sph_error_vs_time.py first)")

    # 3. Early stop on the decision.
    print("3. early stop on the failure decision", flush=True)
    res["early_stop"] = {}
    for c in (3000, 4500):
        cases = {f"stop_{flag}": functools.partial(slope_run, build, [f"material.cohesion={c}", f"failure.stop_on_decision={flag}"],
                                                   runs / f"stop-{flag}-{c}") for flag in ("true", "false")}
        r = alternate(repeat, cases)
        r["saving"] = saving(r["stop_true"], r["stop_false"])
        r["decisions_agree"] = r["stop_true"]["detail"]["decision"]["failed"] == r["stop_false"]["detail"]["decision"]["failed"]
        res["early_stop"][f"cohesion_{c}"] = r

    # 4. Sphere fast path, 5. neighbour-list reuse (DEM).
    print("4./5. DEM bed: sphere fast path, Verlet skin", flush=True)
    r = alternate(repeat, {"spheres": functools.partial(bed_run, build, []),
                           "general_superquadric": functools.partial(bed_run, build, ["--general", "1"]),
                           "no_skin": functools.partial(bed_run, build, ["--skin", "0"])})
    res["sphere_fast_path"] = {"spheres": r["spheres"], "general_superquadric": r["general_superquadric"],
                               "saving": saving(r["spheres"], r["general_superquadric"])}
    res["neighbour_list_reuse_dem"] = {"skin": r["spheres"], "no_skin": r["no_skin"], "saving": saving(r["spheres"], r["no_skin"])}
    print("5. SPH neighbour skin", flush=True)
    cases = {f"skin_{k}": functools.partial(slope_run, build, [f"sph.neighbour_skin={k}"], runs / f"skin-{k}")
             for k in ("0.25", "0")}
    r = alternate(repeat, cases)
    r["saving"] = saving(r["skin_0.25"], r["skin_0"])
    res["neighbour_list_reuse_sph"] = r

    # 6. No DEM for a stable slope.
    print("6. the default landslide stable (30 kPa) and failed (3 kPa)", flush=True)
    ws, ss = landslide(build, ["run", str(LANDSLIDE), "--set", "material.cohesion=30000"], runs / "landslide-30kPa")
    wf, sf = landslide(build, ["run", str(LANDSLIDE)], runs / "landslide-3kPa")
    res["no_dem_for_stable_slope"] = {
        "stable": {"wall_s": round(ws, 3), "status": ss.get("status"), "phases": [p.get("name") for p in ss.get("phases", [])]},
        "failed": {"wall_s": round(wf, 3), "status": sf.get("status"),
                   "phases": {p.get("name"): p.get("wall_time_s") for p in sf.get("phases", [])}},
        "dem_phases_wall_s": sum(p.get("wall_time_s", 0) for p in sf.get("phases", []) if p.get("name") in ("transition", "dem.runout", "deposit"))}

    path = benchinfo.write_result("skip_savings", res, out)
    print(json.dumps({k: v.get("saving", v.get("speedup")) if isinstance(v, dict) else v for k, v in res.items()}, indent=1, default=str))
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
