#!/usr/bin/env bash
# Quick start, step 2: the whole test suite (GoogleTest units, physics validation, CLI, ...) under ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
# Serial on purpose: the solver's OpenMP loops already use every core, and two tests sharing cores
# with a static schedule run many times slower.
ctest --test-dir build --output-on-failure "$@"
