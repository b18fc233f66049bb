#!/usr/bin/env bash
# Builds brash and runs the default example scene apps/scenes/broken_ice_pile.toml. Outputs (beside
# the scene): apps/scenes/runs/broken_ice_pile/history.h5, summary.json and vtk/*.pvd.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/build.sh"
"$root/build/apps/brash" run "$root/apps/scenes/broken_ice_pile.toml" "$@"
out="$root/apps/scenes/runs/broken_ice_pile"
echo "outputs: $out/history.h5, $out/summary.json, $out/vtk/{particles,bonds,structure,contacts}.pvd"
