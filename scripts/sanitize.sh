#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (CMake preset "asan", build-asan/).
# Leak checking is off: ParaView's VTK and OpenMPI keep allocations alive at exit by design.
# Pass ctest arguments to run a part, e.g. `scripts/sanitize.sh -L "unit|filters"`. Sanitized SPH runs
# are 60-170x slower than Release (measured, one thread), so on 2 cores the suite without its two
# fine-resolution strength searches is about 2 hours of test time (about 1 hour on 2 cores):
#   scripts/sanitize.sh -E "CriticalCohesion.ReferenceSlopeAtQuarterMetre|SliceCriticalCohesion"
# and those two would take hours each. That is why it is not a CI job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset asan
cmake --build --preset asan --parallel "$(nproc)"
# One OpenMP thread per test and one test per core: instrumented OpenMP loops on shared cores wait on
# descheduled threads and run many times slower than the same work spread over processes.
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
ctest --preset asan --parallel "$(nproc)" --timeout 6000 "$@"
