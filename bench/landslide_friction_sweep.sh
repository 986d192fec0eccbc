#!/usr/bin/env bash
# The default landslide's run-out against the grains' friction (grain-grain and grain-slip-plane alike),
# beside the paper's Figure 6: how far the deposit's figures move with the one DEM parameter the paper
# does not state. About 3 minutes a run on 2 cores; run alone on the machine.
#   bench/landslide_friction_sweep.sh OUT [FRICTION...]      (default: 0.1 0.15 0.2)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: bench/landslide_friction_sweep.sh OUT [FRICTION...]}
shift
frictions=("$@")
[ ${#frictions[@]} -eq 0 ] && frictions=(0.1 0.15 0.2)
mkdir -p "$out"
for mu in "${frictions[@]}"; do
  build/bin/landslide run data/scenes/zienkiewicz_landslide.yaml --out "$out/mu$mu" --force --quiet \
    --set contact.friction="$mu" --set contact.wall_friction="$mu" >/dev/null
done
/usr/bin/python3 - "$out" "${frictions[@]}" <<'PY'
import json, sys
sys.path.insert(0, "bench")
import benchinfo
out, mus = sys.argv[1], sys.argv[2:]
runs = []
rows = ["| friction | fraction on slip plane | front speed, first 1 s (m/s) | mean speed 4 s after failure (m/s) | at rest after failure (s) | run-out beyond the toe exit (m) | travel angle (deg) |",
        "|---|---|---|---|---|---|---|",
        "| paper (Figure 6) | about 0.5 | about 2 | 2.5 | about 8 | - | - |"]
for mu in mus:
    s = json.load(open(f"{out}/mu{mu}/summary.json"))
    r, d = s["runout"], s["deposit"]
    rest = r["time_to_rest_s"]
    runs.append({"friction": float(mu), "runout": r, "deposit": d})
    rows.append(f"| {mu} | {d['fraction_on_slip_plane']:.2f} | {r['front_speed_initial_m_s']:.2f} | "
                f"{r['mean_speed_4s_after_failure_m_s']:.2f} | {rest if rest is None else round(rest, 1)} | "
                f"{r['distance_m']:.1f} | {r['travel_angle_deg']:.1f} |")
text = "\n".join(rows)
print(text)
open(f"{out}/friction_sweep.md", "w").write(text + "\n")
benchinfo.write_result("landslide_friction_sweep", {"bench": "landslide_friction_sweep", "runs": runs})
PY
