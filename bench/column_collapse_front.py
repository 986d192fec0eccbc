#!/usr/bin/python3
"""The DEM column collapse's run-out under fronts of different thickness, from finished runs.

    bench/column_collapse_front.py RUN_DIR... [--thickness 0.001 0.002 0.003 0.005] [--out OUT]
        [--result NAME] [--landslide EXE]

Each RUN_DIR is a finished `landslide run` of `dem_column_collapse.yaml`. Its last snapshot is measured
by `landslide analyze RUN_DIR --front-thickness T` (the solver's own front rule, coupling::depositFront
through the filter vtkLandslideDepositFront: bins two diameters d wide from the median grain forward,
the deposit ending before the first bin whose solid thickness over the slice is under max(d/4, T)),
once with T = 0 (the default rule, d/4: summary.json's run-out exactly) and once for each fixed
thickness given (m; the scene key `runout.front_thickness`). Runs are grouped by aspect ratio (to the
nearest 0.5), slice sides and L0/d; per group the mean (L - L0)/L0 under each threshold. Writes
OUT/NAME.json (default bench/results/dem_column_collapse_front.json) and prints the table. It answers
which part of a run-out that grows with L0/d is bulk deposit and which a sheet thinner than a given
thickness.
"""
import argparse
import json
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile


sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import benchinfo  # noqa: E402


def scene_value(text, section, key):
    """`section.key` of the resolved scene.yaml (two-level YAML as `landslide run` writes it)."""
    m = re.search(r"\n" + section + r":\n(?:  .*\n)*?  " + key + r": ([0-9.eE+-]+)", text)
    return float(m.group(1))


def analyzed_runout(exe, run, thickness, scratch):
    """(L - L0)/L0 of the run's last snapshot by `landslide analyze --front-thickness`."""
    out = pathlib.Path(scratch) / "analysis"
    subprocess.run([exe, "analyze", str(run), "--out", str(out), "--force", "--front-thickness", repr(thickness)],
                   check=True, stdout=subprocess.DEVNULL)
    return json.loads((out / "analysis.json").read_text())["runout"]["normalised"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--thickness", type=float, nargs="+", default=[0.001, 0.002, 0.003, 0.005])
    ap.add_argument("--out", default=str(benchinfo.RESULTS))
    ap.add_argument("--result", default="dem_column_collapse_front")
    ap.add_argument("--landslide", default=str(benchinfo.ROOT / "build" / "bin" / "landslide"))
    a = ap.parse_args()
    thresholds = [0.0] + a.thickness
    groups = {}
    scratch = tempfile.mkdtemp(prefix="column_collapse_front-")
    for run in a.runs:
        p = pathlib.Path(run)
        scene = (p / "scene.yaml").read_text()
        d = scene_value(scene, "particles", "diameter")
        L0 = scene_value(scene, "column", "width")
        summary = json.loads((p / "summary.json").read_text())
        aspect = round(2.0 * summary["deposit"]["aspect_ratio"]) / 2.0
        sides = re.search(r"\n  slice_sides: \"?(\w+)", scene).group(1)
        row = {"dir": str(p), "aspect_ratio": aspect, "sides": sides, "grains_across": round(L0 / d),
               "grains": summary["particles"]["count"],
               "summary_normalised_runout": summary["runout"]["normalised"],
               "normalised_runout": [analyzed_runout(a.landslide, p, t, scratch) for t in thresholds]}
        # The run's own rule (d/4 where it set no front_thickness) must give back its summary.
        if abs(row["normalised_runout"][0] - row["summary_normalised_runout"]) > 1e-9 and \
                summary["runout"].get("front_thickness_m", 0.25 * d) <= 0.25 * d + 1e-12:
            print(f"warning: {p.name}: analyze's d/4 front differs from summary.json's", file=sys.stderr)
        groups.setdefault((aspect, sides, row["grains_across"]), []).append(row)
        print(p.name, "summary %.3f" % row["summary_normalised_runout"],
              " ".join("%.3f" % v for v in row["normalised_runout"]))
    table = []
    print("a   sides     L0/d runs summary " + " ".join("d/4" if t == 0.0 else "%gmm" % (1e3 * t) for t in thresholds))
    for key in sorted(groups):
        rows = groups[key]
        means = [statistics.mean(r["normalised_runout"][k] for r in rows) for k in range(len(thresholds))]
        table.append({"aspect_ratio": key[0], "sides": key[1], "grains_across": key[2], "runs": len(rows),
                      "summary_mean": statistics.mean(r["summary_normalised_runout"] for r in rows),
                      "mean_normalised_runout": means})
        print("%-3g %-9s %4d %4d %.3f " % (key[0], key[1], key[2], len(rows), table[-1]["summary_mean"])
              + " ".join("%.3f" % m for m in means))
    benchinfo.write_result(a.result, {"bench": "column_collapse_front", "thresholds_m": thresholds,
                                      "threshold_rule": "max(d/4, thickness); 0: d/4", "groups": table,
                                      "runs": [r for k in sorted(groups) for r in groups[k]]}, a.out)


if __name__ == "__main__":
    main()
