#!/usr/bin/env bash
# Installs every Debian 12 package brash uses (build, tests, benchmarks, fuzzing, plotting).
# Checks first and installs only what is missing; safe to run repeatedly.
set -euo pipefail
PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libsuitesparse-dev libspectra-dev
  libhdf5-dev hdf5-tools
  libgmsh-dev gmsh
  libvtk9-dev
  libtomlplusplus-dev libcli11-dev libboost-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang clang-format libclang-rt-14-dev libomp-14-dev
  nlohmann-json3-dev
  python3-numpy python3-h5py python3-matplotlib
)
missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
