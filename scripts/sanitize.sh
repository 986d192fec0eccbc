#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (CMake preset "asan", build-asan/).
# Leak checking is off: ParaView's VTK and OpenMPI keep allocations alive at exit by design.
# Pass ctest arguments to run a part, e.g. `scripts/sanitize.sh -L "unit|filters"`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset asan
cmake --build --preset asan --parallel "$(nproc)"
ctest --preset asan "$@"
