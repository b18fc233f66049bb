#!/usr/bin/env bash
# Rigid floes against bonded floes whose bonds cannot break (issue 29; docs/accuracy-vs-speed.md,
# "Rigid floes against bonded floes"): the model-test scene at 0.125 m/s, SEEDS seeds of DURATION s
# each way, one thread per run; then the statistics side by side with Welch 95 % intervals. The
# setting of that comparison: the 4 m x 4 m recycled window, E = 1e8 Pa (the scene's earlier setting).
#   scripts/rigid_vs_bonded.sh            # DURATION=20 SEEDS=5, about 25 min here
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
brash="${BRASH:-$root/build/apps/brash}"  # BRASH=/path/to/brash runs another build
out="${STUDY_DIR:-$root/apps/scenes/runs/rigid_vs_bonded}"
[ -x "$brash" ] || bash "$root/scripts/build.sh"
"$brash" study "$root/apps/scenes/broken_ice_model_test.toml" --threads 1 --seeds "${SEEDS:-5}" \
  --set "run.duration=${DURATION:-20}" --set 'water.current=[0.125, 0.0, 0.0]' \
  --set ice.0.bonds.tensile_strength=1e30 --set ice.0.bonds.cohesion=1e30 \
  --set 'domain.periodic=[]' --set 'ice.0.region={ x = [-4.3, -0.3], y = [-2.0, 2.0] }' \
  --set ice.0.recycle=true --set materials.ice.youngs_modulus=1.0e8 \
  --vary 'ice.0.floes="bonded","rigid"' -o "$out" > "$out.log" 2>&1
BRASH="$brash" /usr/bin/python3 "$root/scripts/rigid_vs_bonded.py" "$out"
