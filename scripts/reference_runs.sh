#!/usr/bin/env bash
# Runs every scene of apps/scenes/ for the bit-identity check of a refactoring: the example and
# verification scenes as written, the study scenes for their first second of simulated time
# (run.duration = 1), no VTK output. Compare two such directories with
# scripts/compare_histories.py A B.
# Usage: scripts/reference_runs.sh OUT_DIR [BRASH_BINARY]   (default binary: build/apps/brash)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: scripts/reference_runs.sh OUT_DIR [BRASH_BINARY]}"
brash="${2:-$root/build/apps/brash}"
mkdir -p "$out"
full=(example example_pile broken_ice_pile level_ice_pile chung_ooi_1 chung_ooi_2 chung_ooi_3
      calibration_bending calibration_compression)
study=(study_broken_ice broken_ice_model_test level_ice_lighthouse ice_induced_vibration)
run() {
  local name="$1"; shift
  local t0=$SECONDS
  "$brash" run "$root/apps/scenes/$name.toml" -o "$out/$name" --threads 2 \
    --set output.vtk_interval=0 "$@" >"$out/$name.log" 2>&1 || { echo "$name: failed (see $out/$name.log)"; return 1; }
  echo "$name: $((SECONDS - t0)) s"
}
for s in "${full[@]}"; do run "$s"; done
for s in "${study[@]}"; do run "$s" --set run.duration=1.0; done
