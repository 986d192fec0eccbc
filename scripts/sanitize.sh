#!/usr/bin/env bash
# The test suite under the sanitizers. Usage:
#   scripts/sanitize.sh [asan|address|undefined] [ctest arguments...]
# asan (the default): AddressSanitizer + UndefinedBehaviorSanitizer in one build (build-asan/);
# address / undefined: each alone (build-address/, build-undefined/). Leak checking is off: ParaView's
# VTK and OpenMPI keep allocations alive at exit by design.
# Cost, measured on one thread (SlopeStability.StableAt30kPa, 4.4 s in Release): ASan alone 46.5 s,
# UBSan alone 30.6 s, both in one build 216 s. With both, the suite without its two fine-resolution
# strength searches is about 2 hours of test time (about 1 hour on 2 cores):
#   scripts/sanitize.sh asan -E "CriticalCohesion.ReferenceSlopeAtQuarterMetre|SliceCriticalCohesion"
# and those two take hours each; each sanitizer alone runs the whole suite (98 min of test time for ASan,
# 66 min for UBSan; about half that on 2 cores):
#   scripts/sanitize.sh address && scripts/sanitize.sh undefined
# That is why it is not a CI job.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=asan
case "${1:-}" in
  asan|address|undefined) preset="$1"; shift ;;
esac
bash scripts/install-deps.sh
cmake --preset "$preset"
cmake --build --preset "$preset" --parallel "$(nproc)"
# One OpenMP thread per test and one test per core: instrumented OpenMP loops on shared cores wait on
# descheduled threads and run many times slower than the same work spread over processes.
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
ctest --preset "$preset" --parallel "$(nproc)" --timeout 6000 "$@"
