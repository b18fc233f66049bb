#!/usr/bin/env bash
# A study on both cores two ways (docs/performance.md "Studies over ranks"): one rank with two
# threads per run (`brash study --threads 2`) against two ranks with one thread each
# (`mpirun -np 2 brash study --threads 1`), in interleaved rounds; prints each round's wall time and
# the medians. The study: SCENE (default apps/scenes/broken_ice_pile.toml) for DURATION s (default 2),
# SEEDS seeds (default 4).
# Usage: scripts/bench_study_ranks.sh [ROUNDS] [BRASH]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rounds="${1:-3}"
brash="${2:-$root/build/apps/brash}"
scene="${SCENE:-$root/apps/scenes/broken_ice_pile.toml}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
args=("$scene" --vary "materials.ice.friction=0.3" --seeds "${SEEDS:-4}" --set "run.duration=${DURATION:-2}")
a=() b=()
for r in $(seq 1 "$rounds"); do
  t0=$(date +%s.%N)
  "$brash" study "${args[@]}" --threads 2 -o "$out/a$r" > "$out/a$r.log" 2>&1
  t1=$(date +%s.%N)
  mpirun --oversubscribe -np 2 "$brash" study "${args[@]}" --threads 1 -o "$out/b$r" > "$out/b$r.log" 2>&1
  t2=$(date +%s.%N)
  a+=("$(echo "$t1 - $t0" | bc)") b+=("$(echo "$t2 - $t1" | bc)")
  echo "round $r: 1 rank x 2 threads ${a[-1]} s, 2 ranks x 1 thread ${b[-1]} s"
  cmp <(cut -d, -f1-4 "$out/a$r/study.csv") <(cut -d, -f1-4 "$out/b$r/study.csv") >/dev/null ||
    echo "round $r: the two tables differ in their first columns"
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR%2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2)}'; }
echo "median: 1 rank x 2 threads $(median "${a[@]}") s, 2 ranks x 1 thread $(median "${b[@]}") s"
