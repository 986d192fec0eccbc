#!/usr/bin/env bash
# SPH granular column collapse (data/scenes/column_collapse.yaml, Bui et al. 2008's rods) at aspect
# ratios 0.5, 1 and 2 and three spacings (H0/dx = 10, 20, 40 for H0 = 0.1 m), normalised run-out
# against the planar laws of Lube et al. (2005) and Lajeunesse et al. (2005) and the rods' laws of
# Nguyen/Bui et al.; the run-out's convergence with spacing. In a 1 m tank, so that no front reaches the
# end wall. Writes OUTDIR/<case>/ runs, bench/results/sph_column_collapse.json and prints the table.
# Runs already in OUTDIR (its summary.json there) are reused, so a sweep resumes or extends. SPACINGS and
# ASPECTS (environment, space-separated) choose the cases: SPACINGS="0.01 0.005 0.0025 0.00125" adds
# H0/dx = 80 (about 20 more minutes); RESULT names the result file (default sph_column_collapse), for a
# sweep with other --set values (e.g. --set runout.front_thickness=0.005) beside the default one.
# Each aspect ratio's run-outs at halving spacings give the observed
# order of convergence and a Richardson estimate of the converged run-out (in the JSON's convergence).
# Usage: bench/sph_column_collapse_sweep.sh OUTDIR [EXTRA --set ...]   (about 15 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: $0 OUTDIR [--set key=value ...]}
shift
exe=build/bin/landslide
scene=data/scenes/column_collapse.yaml
mkdir -p "$out" bench/results
# a: L0 H0 (m)
declare -A L0=([0.5]=0.2 [1]=0.1 [2]=0.1) H0=([0.5]=0.1 [1]=0.1 [2]=0.2)
for a in ${ASPECTS:-0.5 1 2}; do
  for dx in ${SPACINGS:-0.01 0.005 0.0025}; do
    L=${L0[$a]} H=${H0[$a]}
    [[ -f "$out/a${a}_dx$dx/summary.json" ]] && continue
    "$exe" run "$scene" --out "$out/a${a}_dx$dx" --force --quiet \
      --set "geometry.surface=[[0, $H], [$L, $H], [$L, 0], [1.0, 0]]" --set geometry.wall_height=0.25 \
      --set sph.spacing="$dx" --set time.end=3 --set output.interval=0.1 "$@" > /dev/null || true
  done
done
/usr/bin/python3 - "$out" "$@" <<'PY'
import json, math, os, sys, pathlib
sys.path.insert(0, "bench")
import benchinfo
out = pathlib.Path(sys.argv[1])
rows = []
for d in sorted(out.iterdir()):
    f = d / "summary.json"
    if not f.exists():
        continue
    s = json.loads(f.read_text())
    r, dep, ref = s["runout"], s["deposit"], s["references"]
    # The case's nominal aspect ratio (its name): the measured one differs in the last digits with spacing.
    rows.append({"case": d.name, "case_aspect_ratio": float(d.name.split("_")[0][1:]), "aspect_ratio": dep["aspect_ratio"], "spacing_m": s["scene"]["sph"]["spacing"],
                 "normalised_runout": r["normalised"], "final_length_m": r["final_length_m"],
                 "front_thickness_m": r.get("front_thickness_m"),
                 "final_height_m": dep["final_height_m"], "height_ratio": dep["initial_height_m"] / dep["final_height_m"],
                 "lube_2005": ref["lube_2005_normalised_runout"], "lajeunesse_2005": ref["lajeunesse_2005_normalised_runout"],
                 "nguyen_runout_ratio": ref["nguyen_runout_ratio"], "nguyen_height_ratio": ref["nguyen_height_ratio"],
                 "rest_reached": s["rest"]["reached"], "rest_time_s": s["rest"]["time_s"], "status": s["status"],
                 "soil_particles": s["particles"]["soil"], "steps": s["steps"], "wall_time_s": s["wall_time_s"],
                 "particle_steps_per_second": s["particle_steps_per_second"], "threads": s["threads"]})
# Convergence with spacing, per aspect ratio over its spacings halving in turn: the successive
# differences' ratio r, the observed order log2(1/r), and the Richardson estimate finest + last difference
# r / (1 - r) (only where the differences shrink, 0 < r < 1).
convergence = []
for a in sorted({x["case_aspect_ratio"] for x in rows}):
    runs = sorted((x for x in rows if x["case_aspect_ratio"] == a), key=lambda x: -x["spacing_m"])
    values = [x["normalised_runout"] for x in runs]
    c = {"aspect_ratio": a, "spacings_m": [x["spacing_m"] for x in runs], "normalised_runouts": values,
         "difference_ratios": [], "observed_orders": [], "richardson_normalised_runout": None}
    for i in range(2, len(values)):
        d0, d1 = values[i - 1] - values[i - 2], values[i] - values[i - 1]
        r = d1 / d0 if d0 != 0.0 else None
        c["difference_ratios"].append(r)
        c["observed_orders"].append(math.log2(1.0 / r) if r is not None and 0.0 < r < 1.0 else None)
    r = c["difference_ratios"][-1] if c["difference_ratios"] else None
    if r is not None and 0.0 < r < 1.0:
        c["richardson_normalised_runout"] = values[-1] + (values[-1] - values[-2]) * r / (1.0 - r)
    convergence.append(c)
name = os.environ.get("RESULT", "sph_column_collapse")
benchinfo.write_result(name, {"bench": "sph_column_collapse", "sets": sys.argv[2:], "runs": rows, "convergence": convergence})
fmt = lambda v: "  n/a" if v is None else f"{v:5.2f}"
print(f"{'a':>4s} {'dx m':>7s} {'(L-L0)/L0':>9s} {'Lube':>5s} {'Laj':>5s} {'L/L0':>5s} {'Nguyen':>6s} {'H0/Hinf':>7s} {'Nguyen':>6s} {'rest s':>6s} {'N':>6s} {'p-steps/s':>9s} {'wall s':>6s}")
for x in sorted(rows, key=lambda x: (x["case_aspect_ratio"], -x["spacing_m"])):
    print(f"{x['aspect_ratio']:4.1f} {x['spacing_m']:7.4f} {x['normalised_runout']:9.2f} {fmt(x['lube_2005'])} {fmt(x['lajeunesse_2005'])} "
          f"{x['normalised_runout'] + 1:5.2f} {fmt(x['nguyen_runout_ratio']):>6s} {x['height_ratio']:7.2f} {fmt(x['nguyen_height_ratio']):>6s} "
          f"{(x['rest_time_s'] or float('nan')):6.2f} {x['soil_particles']:6d} {x['particle_steps_per_second']:9.3g} {x['wall_time_s']:6.0f}")
print("convergence with spacing (ratio of successive differences, observed order, Richardson estimate):")
for c in convergence:
    fr = lambda v, f="{:.2f}": "n/a" if v is None else f.format(v)
    print(f"  a = {c['aspect_ratio']:.1f}: " + ", ".join(f"{v:.2f}" for v in c["normalised_runouts"]) +
          f"; r = {', '.join(fr(r) for r in c['difference_ratios'])}; order {', '.join(fr(p) for p in c['observed_orders'])}; "
          f"estimate {fr(c['richardson_normalised_runout'])}")
PY
