#!/usr/bin/env bash
# Study 3 (docs/studies/ice_induced_vibration.md): level ice on the 1 Hz monopile-like tube at ice
# speeds VELOCITIES with the modal model, and the shell model at SHELL_VELOCITIES.
#   scripts/study_vibration.sh          # THREADS=1, about 35 min here
# Then: /usr/bin/python3 scripts/study_vibration.py STUDY_DIR docs/studies
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
brash="${BRASH:-$root/build/apps/brash}"  # BRASH=/path/to/brash runs another build
scene="$root/apps/scenes/ice_induced_vibration.toml"
out="${STUDY_DIR:-$root/apps/scenes/runs/study_vibration}"
threads="${THREADS:-1}"
[ -x "$brash" ] || bash "$root/scripts/build.sh"
mkdir -p "$out"
"$brash" modal "$scene" -o "$out/modes" > "$out/modes.log" 2>&1
run() { name=$1; shift; echo "== $name $(date +%T)"
  "$brash" run "$scene" -o "$out/$name" --threads "$threads" "$@" > "$out/$name.log" 2>&1 ||
    echo "run $name failed (exit $?), see $out/$name.log"; }
for v in ${VELOCITIES:-0.02 0.05 0.1}; do run "modal_v$v" --set "water.current=[$v, 0.0, 0.0]"; done
for v in ${SHELL_VELOCITIES:-0.05}; do
  run "shell_v$v" --set "water.current=[$v, 0.0, 0.0]" --set 'structure.model="shell"'
done
echo "== done $(date +%T)"
