#!/usr/bin/env bash
# The Debian package (cmake/Packaging.cmake): `cpack -G DEB` makes brash_<version>_amd64.deb whose
# Depends name runtime libraries only (libhdf5, libgmsh, VTK, ...; no -dev package); unpacked into a
# temporary root (dpkg-deb -x, no installation on this machine), its brash prints the version and
# runs an installed example scene whose mesh it finds by the scene's relative path.
# Usage: deb_package_test.sh BUILD_DIR VERSION
set -euo pipefail
build=$1 version=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cpack -G DEB -B "$work/pkg" --config "$build/CPackConfig.cmake" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; exit 1; }
deb="$work/pkg/brash_${version}_amd64.deb"
[ -f "$deb" ] || { echo "FAIL: no $deb"; ls "$work/pkg"; exit 1; }
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for lib in libhdf5 libgmsh libvtk libcholmod; do
  grep -q "$lib" <<<"$depends" || { echo "FAIL: Depends lacks $lib"; exit 1; }
done
if grep -q -- "-dev" <<<"$depends"; then echo "FAIL: Depends names a -dev package"; exit 1; fi
dpkg-deb -x "$deb" "$work/root"
got=$("$work/root/usr/bin/brash" --version)
[ "$got" = "$version" ] || { echo "FAIL: brash --version printed '$got', expected $version"; exit 1; }
scene="$work/root/usr/share/brash/examples/scenes/broken_ice_pile.toml"
"$work/root/usr/bin/brash" run "$scene" --set run.duration=0.02 --set output.vtk_interval=0 \
  -o "$work/out" >"$work/run.log" 2>&1 || { cat "$work/run.log"; exit 1; }
[ -s "$work/out/history.h5" ] && [ -s "$work/out/summary.json" ] ||
  { echo "FAIL: the installed example wrote no history"; cat "$work/run.log"; exit 1; }
if [ -d "$work/root/usr/lib/python3/dist-packages/brash" ]; then  # built with BRASH_PYTHON
  py=$(PYTHONPATH="$work/root/usr/lib/python3/dist-packages" /usr/bin/python3 -c "import brash; print(brash.version)")
  [ "$py" = "$version" ] || { echo "FAIL: the installed Python module gave '$py'"; exit 1; }
fi
echo "deb_package_test: $(basename "$deb") ($(du -h "$deb" | cut -f1)) unpacks, prints $got and runs an example"
