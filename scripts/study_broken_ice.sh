#!/usr/bin/env bash
# Study 1 (docs/studies/broken_ice_model_test.md): what carries the model test's loads on the 0.55 m
# cylinder. From the reference setting (apps/scenes/broken_ice_model_test.toml) one ingredient is
# varied at a time, each part at 0.05 and 0.125 m/s with SEEDS seeds of 60 s after the 5 s spin-up;
# the final setting also predicts the blind 0.075 m/s case. Parts:
#   reference  the scene as it is: a 12 m x 8 m field periodic across the flow, PP's modulus 1.5 GPa,
#              uniform floes 0.4-1.2 m, rigid floes, the current alone, 2 layers
#   soft       contact modulus 1e8 Pa (the earlier setting)
#   pushed     the field's upstream edge also pushed at the ice speed by a plate (a moving wall)
#   powerlaw   floe sizes N(>d) ~ d^-1.5 on 0.4-2.4 m
#   field2x    the field doubled in length and width (24 m x 16 m)
#   layers3    three layers of spheres instead of two
#   final      the final setting (FINAL_SETS) at 0.05, 0.075 (blind) and 0.125 m/s; with FINAL_SETS
#              empty it is the reference, run at 0.075 m/s only
# Every (part, velocity) is one `brash study` in STUDY_DIR/<part>/v<velocity>; WORKERS of them run at
# once, THREADS threads each. Rerunning continues: finished runs are kept, a run with a checkpoint
# continues from it (brash study --resume), a larger SEEDS adds seeds. A (part, velocity) with no
# study directory yet starts from its rows in docs/data/broken_ice_model_test (commit them there).
#   scripts/study_broken_ice.sh                          # all parts; about 15 h here (2 cores)
#   PARTS="reference soft" scripts/study_broken_ice.sh   # some parts
#   SEEDS=1 JOBS="pushed:0.05 pushed:0.125" scripts/study_broken_ice.sh   # given (part, velocity)s
# Then: /usr/bin/python3 scripts/study_broken_ice.py STUDY_DIR docs/studies
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
brash="${BRASH:-$root/build/apps/brash}"  # BRASH=/path/to/brash runs another build
scene="$root/apps/scenes/broken_ice_model_test.toml"
out="${STUDY_DIR:-$root/apps/scenes/runs/study_broken_ice}"
seeds="${SEEDS:-5}"
threads="${THREADS:-1}"
workers="${WORKERS:-2}"
parts="${PARTS:-reference soft pushed powerlaw field2x layers3}"
final_sets="${FINAL_SETS:-}"  # the --set arguments of the final setting, once the parts have chosen it
[ -x "$brash" ] || bash "$root/scripts/build.sh"
mkdir -p "$out"

sets_of() {  # the --set arguments of a part, one per line
  case $1 in
    reference) ;;
    soft) echo "materials.ice.youngs_modulus=1.0e8" ;;
    pushed) echo 'wall=[{point = [-12.35, 0.0, 0.0], normal = [1.0, 0.0, 0.0], material = "steel", velocity = "current"}]' ;;
    powerlaw) echo "ice.0.floe_size=[0.4, 2.4]"; echo "ice.0.floe_size_exponent=1.5" ;;
    field2x) echo "ice.0.region={x = [-24.3, -0.3], y = [-8.0, 8.0]}"; echo "domain.y=[-8.0, 8.0]" ;;
    layers3) echo "ice.0.layers=3" ;;
    final) [ -z "$final_sets" ] || printf '%s\n' "$final_sets" | tr ';' '\n' ;;
    *) echo "unknown part $1 (reference soft pushed powerlaw field2x layers3 final)" >&2; return 2 ;;
  esac
}
# The final setting runs all three speeds; when it is the reference (FINAL_SETS empty) only the blind
# 0.075 m/s, the reference's 0.05 and 0.125 m/s runs being its own.
velocities_of() {
  if [ "$1" != final ]; then echo "0.05 0.125"
  elif [ -n "$final_sets" ]; then echo "0.05 0.075 0.125"
  else echo "0.075"; fi
}

job() {  # PART VELOCITY: one brash study, resumed where it stopped
  local part=$1 v=$2 dir="$out/$1/v$2" args=()
  while IFS= read -r s; do [ -n "$s" ] && args+=(--set "$s"); done < <(sets_of "$part")
  mkdir -p "$dir"
  # A study directory without runs.csv starts from the rows committed to docs/data (the runs of
  # earlier machines), so a new machine adds seeds instead of repeating them.
  [ -f "$dir/runs.csv" ] || [ ! -f "$data/${part}_v$v.csv" ] || cp "$data/${part}_v$v.csv" "$dir/runs.csv"
  [ -f "$dir/runs.csv" ] && args+=(--resume)
  echo "== $part v=$v start $(date +%T)"
  if "$brash" study "$scene" "${args[@]}" --seeds "$seeds" --threads "$threads" --keep-vtk \
      --set output.vtk_interval=32.5 --vary "water.current=[$v, 0.0, 0.0]" -o "$dir" >"$dir.log" 2>&1; then
    echo "== $part v=$v done $(date +%T)"
  else
    echo "== $part v=$v stopped (exit $?; $dir.log) $(date +%T)"
  fi
}
export -f job sets_of
data="$root/docs/data/broken_ice_model_test"
export brash scene out seeds threads final_sets data

# JOBS="part:v part:v ...": these (part, velocity) studies in this order instead of PARTS × velocities
# (a first pass of one seed over every part: SEEDS=1 JOBS=...; more seeds later with a larger SEEDS).
if [ -n "${JOBS:-}" ]; then
  list=$(for j in $JOBS; do echo "${j%%:*} ${j#*:}"; done)
else
  list=$(for part in $parts; do for v in $(velocities_of "$part"); do echo "$part $v"; done; done)
fi
while read -r part _; do sets_of "$part" >/dev/null || exit 2; done <<<"$list"
printf '%s\n' "$list" | xargs -P "$workers" -L 1 bash -c 'job "$0" "$1"'
echo "== done $(date +%T)"
