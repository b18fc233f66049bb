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
  libopenmpi-dev openmpi-bin
  python3-numpy python3-h5py python3-matplotlib python3-dev pybind11-dev python3-pytest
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
# apt's dry run first: this script never removes a package of the user's. Debian's ParaView
# (python3-paraview, a recommend of paraview) conflicts with python3-vtk9, which libvtk9-dev needs.
reason=""
if ! plan=$(apt-get install -s --no-install-recommends "${missing[@]}" 2>&1); then
  reason="apt cannot install them beside what is installed"
else
  removed=$(printf '%s\n' "$plan" | awk '/^Remv /{print $2}' | tr '\n' ' ')
  [ -z "$removed" ] || reason="installing them would remove: ${removed}"
fi
if [ -n "$reason" ]; then
  printf '%s\n' "$plan" | grep -E "Conflicts|Breaks|^Remv|^E:" | head -n 8 >&2 || true
  cat >&2 <<MSG
setup: stopped before apt changed anything: ${reason}.
  brash builds against Debian's VTK (libvtk9-dev needs python3-vtk9), and Debian's ParaView Python
  (python3-paraview, a recommend of paraview) conflicts with python3-vtk9. Keep both with ParaView
  without its recommends:
      sudo apt-get remove python3-paraview && sudo apt-get install --no-install-recommends paraview
  or use ParaView's own binaries (paraview.org/download) beside Debian's VTK; then rerun this script.
MSG
  exit 1
fi
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
