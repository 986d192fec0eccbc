#!/usr/bin/python3
"""What grain shape does to the angle of repose without rolling resistance: the repose heap of
`data/scenes/dem_repose.yaml` (at half its size: 0.1 x 0.2 m column, ~600 grains, on a 1.2 m floor) with
contact.rolling_friction 0, for spheres and super-quadrics of growing elongation (semi-axes 1 : b : c)
and blockiness n, each over --seeds, their mean angle and solid fraction.

    bench/repose_shape.py [OUT] [--seeds 1 2] [--shapes NAME ...] [--runs DIR] [--set KEY=VALUE ...]
        [--merge EARLIER.json]

Runs are kept in --runs (default /tmp/landslide-repose-shape) and reused, so it resumes. Writes
OUT/repose_shape.json (default bench/results). --merge adds an earlier result's heaps of the same shapes,
heap and --set (those of seeds not run here), so that more seeds extend a stored result without
running its heaps again. Two single-thread runs at a time; spheres take about a
minute a heap, the blockiest super-quadrics several.
"""
import argparse
import json
import pathlib
import statistics
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import benchinfo  # noqa: E402

ROOT = benchinfo.ROOT
EXE = ROOT / "build" / "bin" / "landslide"
SCENE = ROOT / "data" / "scenes" / "dem_repose.yaml"
HEAP = ["column.width=0.1", "column.height=0.2", "column.floor_length=1.2", "contact.rolling_friction=0"]
# name: (b/a, c/a, n); None for spheres.
SHAPES = {
    "sphere": None,
    "ellipsoid_0.8_0.6": (0.8, 0.6, 2.0),
    "ellipsoid_0.6_0.4": (0.6, 0.4, 2.0),
    "n3_0.8_0.6": (0.8, 0.6, 3.0),
    "n4_0.8_0.6": (0.8, 0.6, 4.0),
}


def shape_sets(shape):
    if shape is None:
        return ["particles.shape=sphere"]
    b, c, n = shape
    return ["particles.shape=superquadric", f"particles.aspect_ratio_b={b}", f"particles.aspect_ratio_c={c}",
            f"particles.blockiness={n}"]


def run(runs, name, seed, sets):
    out = runs / name / f"seed-{seed}"
    s = benchinfo.cached_run(EXE, SCENE, out, HEAP + shape_sets(SHAPES[name]) + sets +
                             [f"particles.seed={seed}", "output.interval=1"], threads=1)
    # No heap where the grains never come to rest (spheres that do not resist rolling roll on along the
    # floor until time.end): no angle then.
    rep = s.get("repose", {})
    return {"shape": name, "seed": seed, "angle_deg": rep.get("angle_deg"),
            "solid_fraction": rep.get("solid_fraction"), "fit_columns": rep.get("fit_columns"),
            "reached_end_wall": rep.get("reached_end_wall"), "at_rest": "repose" in s,
            "grains": s["particles"]["count"], "wall_time_s": s["wall_time_s"], "dir": str(out)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", nargs="?", default=str(benchinfo.RESULTS))
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--shapes", nargs="+", default=list(SHAPES), choices=list(SHAPES))
    ap.add_argument("--runs", default="/tmp/landslide-repose-shape")
    ap.add_argument("--set", dest="sets", action="append", default=[])
    ap.add_argument("--merge", help="an earlier repose_shape.json whose heaps to add")
    a = ap.parse_args()
    runs = pathlib.Path(a.runs)
    jobs = [(name, seed) for name in a.shapes for seed in a.seeds]
    # Two single-thread runs side by side: the machine's two cores, no timing compared.
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda j: run(runs, j[0], j[1], a.sets), jobs))
    if a.merge:
        earlier = json.loads(pathlib.Path(a.merge).read_text())
        if earlier["heap"] != HEAP or earlier["sets"] != a.sets:
            sys.exit(f"--merge {a.merge}: its heap {earlier['heap']} and --set {earlier['sets']} are not these "
                     f"({HEAP}, {a.sets})")
        for shape in earlier["shapes"]:
            if shape["shape"] not in a.shapes:
                continue
            for r in shape["runs"]:
                if r["seed"] not in a.seeds:
                    results.append(dict(r, merged_from=earlier["machine"].get("commit")))
        results.sort(key=lambda r: (r["shape"], r["seed"]))
    rows = []
    print(f"{'shape':20s} {'b/a':>4s} {'c/a':>4s} {'n':>3s} {'grains':>6s} {'angles (deg)':>16s} {'mean':>6s} {'solid':>6s}")
    for name in a.shapes:
        mine = [r for r in results if r["shape"] == name]
        rested = [r for r in mine if r["at_rest"]]
        angles = [r["angle_deg"] for r in rested]
        b, c, n = SHAPES[name] or (1.0, 1.0, 2.0)
        row = {"shape": name, "aspect_b": b, "aspect_c": c, "blockiness": n, "sphere": SHAPES[name] is None,
               "runs": mine, "heaps_at_rest": len(rested),
               "mean_angle_deg": statistics.mean(angles) if angles else None,
               "std_angle_deg": statistics.stdev(angles) if len(angles) > 1 else None,
               "mean_solid_fraction": statistics.mean(r["solid_fraction"] for r in rested) if rested else None,
               "grains": statistics.mean(r["grains"] for r in mine)}
        rows.append(row)
        if not angles:
            print(f"{name:20s} {b:4.1f} {c:4.1f} {n:3.0f} {row['grains']:6.0f}  no heap: the grains never came to rest")
            continue
        print(f"{name:20s} {b:4.1f} {c:4.1f} {n:3.0f} {row['grains']:6.0f} "
              f"{' '.join(f'{x:.2f}' for x in angles):>16s} {row['mean_angle_deg']:6.2f} {row['mean_solid_fraction']:6.3f}"
              + ("  END WALL" if any(r["reached_end_wall"] for r in rested) else ""))
    benchinfo.write_result("repose_shape", {"bench": "repose_shape", "scene": str(SCENE.relative_to(ROOT)),
                                            "heap": HEAP, "sets": a.sets, "shapes": rows}, a.out)


if __name__ == "__main__":
    main()
