#!/usr/bin/env bash
# Study 2 (docs/studies/level_ice_lighthouse.md): the bond calibration at the study's sphere radius
# (R = 0.125 m: a 9 m × 0.5 m × 0.5 m beam on an 8 m span, a 1 × 1 × 2 m prism), then level ice
# 0.5 m thick on the 7.2 m lighthouse at 0.05, 0.1 and 0.2 m/s.
#   scripts/study_lighthouse.sh          # THREADS=1, about 45 min here
# SETS="key=value;key=value" adds --set overrides to every run (the brittle model of the page's
# older tables: SETS="materials.ice.crushing_pressure=inf;ice.0.bonds.plastic_shortening=0;..."); DURATION
# sets run.duration; VELOCITIES the speeds.
# Then: /usr/bin/python3 scripts/study_lighthouse.py STUDY_DIR docs/studies
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
brash="${BRASH:-$root/build/apps/brash}"  # BRASH=/path/to/brash runs another build
scene="$root/apps/scenes/level_ice_lighthouse.toml"
out="${STUDY_DIR:-$root/apps/scenes/runs/study_lighthouse}"
threads="${THREADS:-1}"
[ -x "$brash" ] || bash "$root/scripts/build.sh"
mkdir -p "$out"
# The lighthouse scene's bonds, at its radius.
bonds=(--set ice.0.bonds.youngs_modulus=1.27e9 --set ice.0.bonds.tensile_strength=0.314e6
       --set ice.0.bonds.compressive_strength=2.5e6 --set ice.0.bonds.cohesion=2.0e6
       --set ice.0.bonds.moment_factor=0.0)
"$brash" run "$root/apps/scenes/calibration_bending.toml" -o "$out/calibration_bending" --threads "$threads" \
  --set 'ice.0.region={ x = [0.0, 9.0], y = [0.0, 0.5] }' --set ice.0.thickness=0.5 --set calibration.span=8.0 --set run.duration=6 \
  "${bonds[@]}" > "$out/calibration_bending.log" 2>&1
"$brash" run "$root/apps/scenes/calibration_compression.toml" -o "$out/calibration_compression" --threads "$threads" \
  --set 'ice.0.region={ x = [0.0, 1.0], y = [0.0, 1.0] }' --set ice.0.thickness=2.0 \
  "${bonds[@]}" > "$out/calibration_compression.log" 2>&1
grep -h "modulus\|strength" "$out"/calibration_*.log
extra=()
while IFS= read -r s; do [ -n "$s" ] && extra+=(--set "$s"); done < <(printf '%s\n' "${SETS:-}" | tr ';' '\n')
[ -n "${DURATION:-}" ] && extra+=(--set "run.duration=$DURATION")
for v in ${VELOCITIES:-0.05 0.1 0.2}; do
  echo "== v = $v $(date +%T)"
  "$brash" run "$scene" -o "$out/v$v" --threads "$threads" --set "water.current=[$v, 0.0, 0.0]" "${extra[@]}" \
    > "$out/v$v.log" 2>&1 || { echo "run v = $v failed (exit $?), see $out/v$v.log"; }
done
echo "== done $(date +%T)"
