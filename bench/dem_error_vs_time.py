#!/usr/bin/python3
"""Run time against error for the DEM: the column collapse's run-out against resolution and time step.

    bench/dem_error_vs_time.py [OUT] [--runs DIR] [--build DIR] [--quick]

`data/scenes/dem_column_collapse.yaml` (spheres with rolling resistance, a = 1, L0 = H0 = 0.1 m) at
L0/d = 5, 10, 15, 20 and 30 grains across the column (the slice four diameters thick, so that the grain
count grows as (L0/d)^2 and not as its cube), dem.time_step_fraction 0.1; and at L0/d = 15 with time-step
fractions 0.05, 0.1, 0.2 and 0.3. One seed's run-out scatters by a quarter from seed to seed in so thin
a slice (measured: 2.12 and 2.65 at L0/d = 15), more than the resolution changes it, so every point is
the mean of --seeds seeds (default 3; the L0/d = 30 column, about 4 minutes a run, of one) with their
standard deviation. The mean normalised run-out (L_inf - L0)/L0 and final height H_inf/L0 against the
finest point of its series, with the mean wall time of one run; beside them the planar law of Lube et
al. (2005), (L_inf - L0)/L0 = 1.2 a, which the DEM does not meet yet (issue 14).

Writes OUT/dem_error_vs_time.json and OUT/dem_error_vs_time.png (default OUT: bench/results); runs go to
--runs (default /tmp/landslide-dem-error-vs-time), and a run already there is reused. About 20 minutes
on 2 cores with three seeds (--quick: to L0/d = 20, two time-step fractions, one seed). Never part of CI.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import benchinfo  # noqa: E402

ROOT = benchinfo.ROOT
SCENE = ROOT / "data" / "scenes" / "dem_column_collapse.yaml"
L0 = 0.1
RESOLUTIONS = [5, 10, 15, 20, 30]
FRACTIONS = [0.05, 0.1, 0.2, 0.3]
MIDDLE = 15


def run(build, runs, n, fraction, seed=1):
    d = runs / f"n{n}-dt{fraction:g}-seed{seed}"
    diameter = L0 / n
    s = benchinfo.cached_run(build / "bin" / "landslide", SCENE, d,
                             [f"particles.diameter={diameter!r}", f"dem.slice_thickness={4 * diameter!r}",
                              f"dem.time_step_fraction={fraction!r}", f"particles.seed={seed}", "time.end=5"],
                             echo=True)
    return {"grains_across": n, "diameter_m": L0 / n, "time_step_fraction": fraction, "seed": seed,
            "grains": s["particles"]["count"], "steps": s["steps"], "wall_s": s["wall_time_s"],
            "status": s.get("status"), "normalised_runout": s["runout"]["normalised"],
            "final_height_over_l0": s["deposit"]["final_height_m"] / s["runout"]["initial_length_m"],
            "reached_end_wall": s["runout"].get("reached_end_wall"),
            "lube_2005": s["references"]["lube_2005_normalised_runout"], "dir": str(d)}


def point(build, runs, n, fraction, seeds):
    """The mean over seeds 1..seeds of one configuration, with the seed-to-seed standard deviation."""
    rs = [run(build, runs, n, fraction, seed) for seed in range(1, seeds + 1)]
    mean = lambda k: sum(r[k] for r in rs) / len(rs)
    sd = lambda k: (sum((r[k] - mean(k)) ** 2 for r in rs) / (len(rs) - 1)) ** 0.5 if len(rs) > 1 else None
    return {"grains_across": n, "diameter_m": L0 / n, "time_step_fraction": fraction, "seeds": len(rs),
            "grains": round(mean("grains")), "wall_s": mean("wall_s"), "normalised_runout": mean("normalised_runout"),
            "normalised_runout_sd": sd("normalised_runout"), "final_height_over_l0": mean("final_height_over_l0"),
            "final_height_over_l0_sd": sd("final_height_over_l0"),
            "reached_end_wall": any(r["reached_end_wall"] for r in rs), "lube_2005": rs[0]["lube_2005"], "runs": rs}


def against(rows, finest):
    for r in rows:
        r["runout_error_vs_finest"] = None if r is finest else abs(r["normalised_runout"] / finest["normalised_runout"] - 1)
        r["height_error_vs_finest"] = None if r is finest else abs(r["final_height_over_l0"] / finest["final_height_over_l0"] - 1)


def plot(res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, key, title, lab in [(axes[0], "resolution", "grains across the column", "L0/d"),
                                (axes[1], "time_step", "time-step fraction", "dt fraction")]:
        rows = [r for r in res[key] if r["runout_error_vs_finest"]]
        ax.loglog([r["wall_s"] for r in rows], [r["runout_error_vs_finest"] for r in rows], "o-", label="run-out")
        hr = [r for r in res[key] if r["height_error_vs_finest"]]
        ax.loglog([r["wall_s"] for r in hr], [max(r["height_error_vs_finest"], 1e-4) for r in hr], "s--",
                  label="final height")
        for r in rows:
            v = r["grains_across"] if key == "resolution" else r["time_step_fraction"]
            ax.annotate(f"{lab} {v:g}", (r["wall_s"], r["runout_error_vs_finest"]), textcoords="offset points",
                        xytext=(4, 4), fontsize=7)
        if res.get("seed_spread") is not None:
            ax.axhline(res["seed_spread"], ls=":", color="grey", label="seed-to-seed sd of one run's run-out, relative")
        ax.set_xlabel("wall time (s, 2 cores)")
        ax.set_ylabel("relative error against the finest run")
        ax.set_title(f"DEM column collapse, {title}")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    o = benchinfo.options("dem_error_vs_time.py", "/tmp/landslide-dem-error-vs-time", ["landslide"],
                          {"--quick": (None, False), "--seeds": (int, 3)})
    out, runs, build, quick = o["out"], o["runs"], o["build"], o["quick"]
    seeds = 1 if quick else o["seeds"]
    resolution = [point(build, runs, n, 0.1, 1 if n >= 30 else seeds) for n in (RESOLUTIONS[:4] if quick else RESOLUTIONS)]
    fractions = [0.1, 0.3] if quick else FRACTIONS
    time_step = [point(build, runs, MIDDLE, f, seeds) for f in fractions]
    middle = next(r for r in resolution if r["grains_across"] == MIDDLE)
    spread = middle["normalised_runout_sd"] / middle["normalised_runout"] if middle["normalised_runout_sd"] else None
    against(resolution, max(resolution, key=lambda r: r["grains_across"]))
    against(time_step, min(time_step, key=lambda r: r["time_step_fraction"]))
    res = {"bench": "dem_error_vs_time", "scene": str(SCENE.relative_to(ROOT)), "aspect_ratio": 1.0,
           "resolution": resolution, "time_step": time_step, "seed_spread": spread}
    path = benchinfo.write_result("dem_error_vs_time", res, out)
    plot(res, out / "dem_error_vs_time.png")
    print(f"{'L0/d':>5} {'dt frac':>7} {'seeds':>5} {'grains':>6} {'(L-L0)/L0':>9} {'sd':>5} {'H/L0':>6} {'err run-out':>11} {'err H':>7} {'wall s':>7}")
    for r in resolution + time_step:
        e1 = f"{100 * r['runout_error_vs_finest']:.1f}%" if r.get("runout_error_vs_finest") is not None else "-"
        e2 = f"{100 * r['height_error_vs_finest']:.1f}%" if r.get("height_error_vs_finest") is not None else "-"
        sd = f"{r['normalised_runout_sd']:.2f}" if r["normalised_runout_sd"] is not None else "-"
        print(f"{r['grains_across']:>5} {r['time_step_fraction']:>7.2f} {r['seeds']:>5} {r['grains']:>6} {r['normalised_runout']:>9.3f} {sd:>5} "
              f"{r['final_height_over_l0']:>6.3f} {e1:>11} {e2:>7} {r['wall_s']:>7.1f}")
    if spread is not None:
        print(f"seed-to-seed sd of one run's run-out at L0/d = {MIDDLE}: {100 * spread:.1f}% of the mean; "
              f"Lube et al. (2005): {middle['lube_2005']:.2f}")
    print(f"wrote {path} and {out / 'dem_error_vs_time.png'}")


if __name__ == "__main__":
    main()
