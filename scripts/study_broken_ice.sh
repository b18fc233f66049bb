#!/usr/bin/env bash
# Study 1 (docs/studies/broken_ice_model_test.md): broken ice on the 0.55 m cylinder driven by the
# current at 0.05, 0.075, 0.125 m/s; rigid with SEEDS seeds, the flexible (modal) cylinder and the
# friction sensitivity with one seed each (seed 1: the same initial ice as the rigid seed-1 run).
#   scripts/study_broken_ice.sh                    # DURATION=30 SEEDS=2 THREADS=1, about 100 min here
#   PARTS=flexible FLEX_VELOCITIES='[0.125, 0.0, 0.0]' scripts/study_broken_ice.sh   # one part
# Then: /usr/bin/python3 scripts/study_broken_ice.py STUDY_DIR docs/studies
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
brash="${BRASH:-$root/build/apps/brash}"  # BRASH=/path/to/brash runs another build
scene="$root/apps/scenes/broken_ice_model_test.toml"
out="${STUDY_DIR:-$root/apps/scenes/runs/study_broken_ice}"
duration="${DURATION:-30}"
seeds="${SEEDS:-2}"
threads="${THREADS:-1}"
[ -x "$brash" ] || bash "$root/scripts/build.sh"
mkdir -p "$out"
velocities='[0.05, 0.0, 0.0],[0.075, 0.0, 0.0],[0.125, 0.0, 0.0]'
run() { name=$1; shift; echo "== $name $(date +%T)"
  "$brash" study "$scene" --set "run.duration=$duration" --threads "$threads" -o "$out/$name" "$@" \
    2>"$out/$name.log"; }
parts="${PARTS:-rigid flexible friction}"
flex_velocities="${FLEX_VELOCITIES:-$velocities}"
for part in $parts; do
  case $part in
    rigid) run rigid --seeds "$seeds" --vary "water.current=$velocities" ;;
    flexible) run flexible --seeds 1 --set 'structure.model="modal"' --set structure.static_correction=false \
                --vary "water.current=$flex_velocities" ;;
    friction) for mu in 0.2 0.4; do
                run "friction_$mu" --seeds 1 --set "water.current=[0.125, 0.0, 0.0]" \
                  --vary "materials.ice.friction=$mu" --set "contact.pair.0.friction=$mu"
              done ;;
    *) echo "unknown part $part (rigid, flexible, friction)"; exit 2 ;;
  esac
done
echo "== done $(date +%T)"
