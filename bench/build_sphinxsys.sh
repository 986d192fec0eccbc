#!/usr/bin/env bash
# Builds SPHinXsys's test_2d_column_collapse, the peer that bench/sph_column_collapse_sphinxsys.py races,
# outside this tree. GITDIR is a git directory of SPHinXsys (the `fetch` tool's github:Xiangyu-Hu/SPHinXsys
# gives one; a clone's .git works too), DIR where to build (default /tmp/sphinxsys). Installs the Debian
# packages it needs (Simbody, oneTBB, spdlog; Boost, Eigen and GoogleTest are already the project's),
# takes only what the 2D library and the case need from the tree (its large 3D data files are not), and
# builds with SPHinXsys's own Release flags (-O3, no -march), as a user building it gets it.
# About 40 minutes on 2 cores. Prints the executable's path last.
#   bench/build_sphinxsys.sh GITDIR [DIR]
set -euo pipefail
git_dir=${1:?usage: $0 GITDIR [DIR]}
dir=${2:-/tmp/sphinxsys}
if ! dpkg -s libsimbody-dev libtbb-dev libspdlog-dev > /dev/null 2>&1; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y libsimbody-dev libtbb-dev libspdlog-dev > /dev/null
fi
mkdir -p "$dir/src-tree"
# git may report a missing object for a large 3D data file the fetched snapshot lacks: not one taken here.
git --git-dir="$git_dir" archive --format=tar HEAD CMakeLists.txt CMakePresets.json cmake src PythonScriptStore \
  tests/CMakeLists.txt tests/2d_examples/CMakeLists.txt tests/2d_examples/test_2d_column_collapse |
  tar x -C "$dir/src-tree"
# tests/CMakeLists.txt adds tests_sycl unconditionally; the SYCL tests are not taken, so an empty one stands in.
mkdir -p "$dir/src-tree/tests/tests_sycl"
: > "$dir/src-tree/tests/tests_sycl/CMakeLists.txt"
cmake -S "$dir/src-tree" -B "$dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPHINXSYS_3D=OFF \
  -DSPHINXSYS_DEVELOPER_MODE=OFF -DSPHINXSYS_USE_ONEDPL=OFF -DSPHINXSYS_BUILD_3D_EXAMPLES=OFF \
  -DSPHINXSYS_BUILD_OPTIMIZATION_EXAMPLES=OFF -DSPHINXSYS_BUILD_UNIT_TESTS=OFF \
  -DSPHINXSYS_BUILD_EXTRA_SOURCE_AND_TESTS=OFF -DSPHINXSYS_BUILD_MODULES=OFF \
  -DSPHINXSYS_BUILD_PYTHON_INTERFACE=OFF -DTEST_STATE_RECORDING=OFF > "$dir/configure.log"
ninja -C "$dir/build" -j "$(nproc)" test_2d_column_collapse > "$dir/build.log"
find "$dir/build" -type f -name test_2d_column_collapse -perm -u+x | head -1
