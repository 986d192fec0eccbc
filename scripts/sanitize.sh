#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (CMake preset "asan", build-asan/).
# Leak checking is off: ParaView's VTK and OpenMPI keep allocations alive at exit by design.
# Pass ctest arguments to run a part, e.g. `scripts/sanitize.sh -L "unit|filters"`. The whole suite
# takes about an hour on 2 cores, which is why it is not a CI job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset asan
cmake --build --preset asan --parallel "$(nproc)"
# One OpenMP thread per test and one test per core: instrumented OpenMP loops on shared cores wait on
# descheduled threads and run many times slower than the same work spread over processes.
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
ctest --preset asan --parallel "$(nproc)" --timeout 6000 "$@"
