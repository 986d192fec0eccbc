#!/usr/bin/env bash
# Quick start, step 1: install what is missing, build (Release, OpenMP) and run the whole landslide:
# the reference slope fails in SPH, is handed over to DEM grains and runs out to rest.
# Earlier results are never overwritten: each run gets a new results/zienkiewicz_landslide-N directory.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
n=1
while [ -e "results/zienkiewicz_landslide-$n" ]; do n=$((n + 1)); done
out="results/zienkiewicz_landslide-$n"
mkdir -p results
./build/bin/landslide run data/scenes/zienkiewicz_landslide.yaml --out "$out"
# landslide run has printed where the deposit, the picture (landslide.png) and the ParaView script are.
