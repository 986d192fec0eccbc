#!/usr/bin/env bash
# Installs the Debian 12 packages Landslide builds against. Idempotent: packages already
# present are skipped, so a second run costs a few seconds and needs no network.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libgtest-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libcgal-dev zlib1g-dev
  # HDF5 built against OpenMPI: the HDF5 that ParaView's VTK links (see docs/build.md).
  libhdf5-openmpi-dev libopenmpi-dev
  # ParaView 5.11 with its own VTK 9.2; python3-paraview is required by find_package(ParaView).
  paraview-dev python3-paraview
  qtbase5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools libqt5x11extras5-dev libqt5opengl5-dev
  # Libraries ParaView's VTK CMake package looks for even when only a few modules are requested.
  libutfcpp-dev libdouble-conversion-dev liblz4-dev liblzma-dev libexpat1-dev libjpeg-dev libpng-dev
  libtiff-dev libfreetype-dev libxml2-dev libglew-dev libgl2ps-dev libogg-dev libtheora-dev
  # Plots (Figure 2 of the paper) without a display.
  python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
