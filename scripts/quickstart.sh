#!/usr/bin/env bash
# Quick start, step 1: install what is missing, build (Release, OpenMP) and run the default scene.
# Earlier results are never overwritten: each run gets a new results/zienkiewicz_slope-N directory.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
n=1
while [ -e "results/zienkiewicz_slope-$n" ]; do n=$((n + 1)); done
out="results/zienkiewicz_slope-$n"
mkdir -p results
./build/bin/landslide run data/scenes/zienkiewicz_slope.yaml --out "$out"
echo
echo "Open the particles in ParaView:  paraview $out/sph.pvd"
echo "(colour by 'plastic_strain' or 'displacement'; Representation: Point Gaussian)"
