#!/usr/bin/env bash
# Granular column collapse: spheres and super-quadrics at aspect ratios 0.5, 1 and 2 (L0 = 0.1 m),
# normalised run-out against the planar laws of Lube et al. (2005) and Lajeunesse et al. (2005).
# Usage: bench/column_collapse_sweep.sh OUTDIR   (about an hour on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: $0 OUTDIR}
exe=build/bin/landslide
scene=data/scenes/dem_column_collapse.yaml
mkdir -p "$out"
sq=(--set particles.shape=superquadric --set particles.blockiness=4 --set particles.aspect_ratio_b=0.8
    --set particles.aspect_ratio_c=0.7 --set contact.rolling=none)
for shape in sphere superquadric; do
  for a in 0.5 1 2; do
    h=$(python3 -c "print(0.1*$a)")
    extra=()
    [ "$shape" = superquadric ] && extra=("${sq[@]}")
    "$exe" run "$scene" --out "$out/${shape}_a$a" --force --quiet --set column.height="$h" \
      --set column.floor_length=0.8 --set time.end=5 "${extra[@]}" > /dev/null
  done
done
/usr/bin/python3 - "$out" <<'PY'
import json, sys, pathlib
sys.path.insert(0, "bench")
import benchinfo
runs = []
print(f"{'shape':13s} {'a':>5s} {'(L-L0)/L0':>10s} {'Lube05':>7s} {'Laj05':>7s} {'H_inf/L0':>8s} {'N':>5s} {'p-steps/s':>10s} {'wall s':>7s}")
for d in sorted(pathlib.Path(sys.argv[1]).iterdir()):
    s = json.loads((d / "summary.json").read_text())
    r, dep, ref = s["runout"], s["deposit"], s["references"]
    laj = ref["lajeunesse_2005_normalised_runout"]
    runs.append({"case": d.name, "shape": s["particles"]["shape"], "aspect_ratio": dep["aspect_ratio"],
                 "normalised_runout": r["normalised"], "final_height_over_l0": dep["final_height_m"] / r["initial_length_m"],
                 "reached_end_wall": r.get("reached_end_wall"), "lube_2005": ref["lube_2005_normalised_runout"],
                 "lajeunesse_2005": laj, "grains": s["particles"]["count"], "wall_time_s": s["wall_time_s"],
                 "particle_steps_per_second": s["particle_steps_per_second"]})
    print(f"{s['particles']['shape']:13s} {dep['aspect_ratio']:5.2f} {r['normalised']:10.2f} "
          f"{ref['lube_2005_normalised_runout']:7.2f} {('%7.2f' % laj) if laj is not None else '    n/a'} "
          f"{dep['final_height_m'] / r['initial_length_m']:8.2f} {s['particles']['count']:5d} "
          f"{s['particle_steps_per_second']:10.3g} {s['wall_time_s']:7.0f}")
benchinfo.write_result("dem_column_collapse", {"bench": "dem_column_collapse", "runs": runs})
PY
