#!/usr/bin/env bash
# The whole landslide, slope at rest to deposit at rest, timed phase by phase (issue: the default
# plane-strain landslide in under 3 minutes on 2 cores, the 3D slice in under 20). Run alone on the
# machine: another OpenMP process ruins the timing. Never part of the test suite.
#   bench/landslide_phases.sh OUT [3d]
# OUT/plane (and OUT/slice with "3d") are the runs; a table of phase wall times, DEM particle-steps
# per second and peak memory is printed and kept in OUT/phases.md.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: bench/landslide_phases.sh OUT [3d]}
mkdir -p "$out"
scene=data/scenes/zienkiewicz_landslide.yaml
runs=(plane)
[ "${2:-}" = 3d ] && runs+=(slice)
for r in "${runs[@]}"; do
  sets=()
  [ "$r" = slice ] && sets=(--set dimension=3)
  /usr/bin/time -f "%e %M" -o "$out/$r.time" build/bin/landslide run "$scene" --out "$out/$r" --force --quiet "${sets[@]}" >/dev/null
done
/usr/bin/python3 - "$out" "${runs[@]}" <<'PY'
import json, sys
sys.path.insert(0, "bench")
import benchinfo
out, runs = sys.argv[1], sys.argv[2:]
rows = []
lines = ["| run | " + " | ".join(["sph.gravity", "sph.failure", "transition", "dem.runout", "deposit"]) +
         " | total wall s | DEM particle-steps/s | grains | peak RSS MiB |", "|---" * 10 + "|"]
for r in runs:
    s = json.load(open(f"{out}/{r}/summary.json"))
    wall, rss = open(f"{out}/{r}.time").read().split()
    w = {p["name"]: p["wall_time_s"] for p in s["phases"]}
    dem = s.get("dem", {})
    rows.append({"run": r, "phases_wall_s": w, "total_wall_s": float(wall), "peak_rss_mib": int(rss) / 1024,
                 "dem_particle_steps_per_second": dem.get("particle_steps_per_second"),
                 "grains": s.get("transition", {}).get("grains")})
    cells = [f"{w[n]:.1f}" if n in w else "-" for n in ["sph.gravity", "sph.failure", "transition", "dem.runout", "deposit"]]
    lines.append(f"| {r} | " + " | ".join(cells) +
                 f" | {float(wall):.1f} | {dem.get('particle_steps_per_second', 0):.3g} |"
                 f" {s.get('transition', {}).get('grains', '-')} | {int(rss) / 1024:.0f} |")
text = "\n".join(lines)
print(text)
open(f"{out}/phases.md", "w").write(text + "\n")
benchinfo.write_result("landslide_phases", {"bench": "landslide_phases", "scene": "data/scenes/zienkiewicz_landslide.yaml",
                                            "runs": rows})
PY
