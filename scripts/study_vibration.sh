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
# A run that finished (summary.json) is kept; one with a checkpoint continues from it (a run stopped
# by a signal, or killed: its history is first cleared of the open-file mark a killed writer leaves).
run() { name=$1; shift; local dir="$out/$name"
  if [ -f "$dir/summary.json" ]; then echo "== $name done before"; return; fi
  echo "== $name $(date +%T)"
  if [ -f "$dir/checkpoint.h5" ]; then
    [ -f "$dir/history.h5" ] && command -v h5clear >/dev/null && h5clear -s -i "$dir/history.h5"
    "$brash" run --restart "$dir/checkpoint.h5" --threads "$threads" >> "$out/$name.log" 2>&1 ||
      echo "run $name failed (exit $?), see $out/$name.log"
  else
    "$brash" run "$scene" -o "$dir" --threads "$threads" "$@" > "$out/$name.log" 2>&1 ||
      echo "run $name failed (exit $?), see $out/$name.log"
  fi; }
for v in ${VELOCITIES:-0.02 0.05 0.1}; do run "modal_v$v" --set "water.current=[$v, 0.0, 0.0]"; done
for v in ${SHELL_VELOCITIES:-0.05}; do
  run "shell_v$v" --set "water.current=[$v, 0.0, 0.0]" --set 'structure.model="shell"'
done
echo "== done $(date +%T)"
