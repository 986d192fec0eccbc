#!/usr/bin/env bash
# The configuration of SPHinXsys's test_2d_column_collapse, run by our SPH (issue 15's speed race):
# a 0.2 x 0.1 m column in a 0.5 x 0.15 m tank, dx = 0.002 m (5,000 soil particles), h = 1.3 dx,
# Wendland C2, rho 2040 kg/m^3, E 5.84 MPa, nu 0.3, phi 21.9 deg, c 0, psi 0, CFL 0.4, to t = 0.8 s,
# stress-free start. Reports soil particle-steps/s (and per core), wall time and the normalised run-out
# at 0.8 s into bench/results/sph_column_collapse_sphinxsys.json. SPHinXsys itself is not built here: the
# issue's figures for it (2-core machine: 0.37 M soil particle-steps/s per core, 260 s, run-out ~1.1)
# are quoted beside ours. Usage: bench/sph_column_collapse_sphinxsys.sh OUTDIR [--threads N]  (~5 min)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: $0 OUTDIR [--threads N]}
shift
mkdir -p "$out" bench/results
build/bin/landslide run data/scenes/column_collapse.yaml --out "$out/run" --force --quiet "$@" \
  --set sph.spacing=0.002 --set material.density=2040 --set material.youngs_modulus=5.84e6 \
  --set material.poisson_ratio=0.3 --set material.friction_angle=21.9 --set material.dilatancy_angle=0 \
  --set loading.initial_stress=none --set time.cfl=0.4 --set time.end=0.8 --set time.rest_speed=0 \
  --set geometry.wall_height=0.15 --set output.interval=0.1 > /dev/null
/usr/bin/python3 - "$out/run/summary.json" <<'PY'
import json, sys
sys.path.insert(0, "bench")
import benchinfo
s = json.load(open(sys.argv[1]))
res = {"bench": "sph_column_collapse_sphinxsys",
       "soil_particles": s["particles"]["soil"], "steps": s["steps"], "threads": s["threads"],
       "wall_time_s": s["wall_time_s"], "simulated_time_s": s["simulated_time_s"],
       "particle_steps_per_second": s["particle_steps_per_second"],
       "particle_steps_per_second_per_core": s["particle_steps_per_second"] / s["threads"],
       "normalised_runout": s["runout"]["normalised"],
       "sphinxsys_quoted": {"particle_steps_per_second_per_core": 0.37e6, "wall_time_s": 260, "normalised_runout": 1.1}}
benchinfo.write_result("sph_column_collapse_sphinxsys", res)
q = res["sphinxsys_quoted"]
print(f"ours: {res['soil_particles']} soil particles, {res['steps']} steps, {res['threads']} threads, "
      f"{res['wall_time_s']:.0f} s wall, {res['particle_steps_per_second']:.3g} soil particle-steps/s "
      f"({res['particle_steps_per_second_per_core']:.3g} per core), run-out (L-L0)/L0 = {res['normalised_runout']:.2f} at 0.8 s")
print(f"SPHinXsys (quoted): {q['particle_steps_per_second_per_core']:.3g} per core, {q['wall_time_s']} s, run-out ~{q['normalised_runout']}")
print(f"per core: ours / SPHinXsys = {res['particle_steps_per_second_per_core'] / q['particle_steps_per_second_per_core']:.2f} (goal 5)")
PY
