#!/usr/bin/env bash
# The speed–accuracy study of docs/accuracy-vs-speed.md on apps/scenes/study_broken_ice.toml:
# resolution (layers), time step (dt_safety), structure substeps, structure model, and the recycled
# window against a large domain, each with SEEDS seeds, DURATION s of simulated time. Writes
# STUDY_DIR/<name>/study.csv per sweep and then the tables and figures (scripts/accuracy_tables.py).
#   scripts/accuracy_study.sh                         # DURATION=80 SEEDS=3: about 100 impacts per run
#   DURATION=10 SEEDS=2 LAYERS=1,2 scripts/accuracy_study.sh   # the pilot in docs/accuracy-vs-speed.md
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
brash="$root/build/apps/brash"
scene="$root/apps/scenes/study_broken_ice.toml"
out="${STUDY_DIR:-$root/apps/scenes/runs/accuracy_study}"
duration="${DURATION:-80}"
seeds="${SEEDS:-3}"
layers="${LAYERS:-1,2,3,4}"
base_layers="${BASE_LAYERS:-1}"
threads="${THREADS:-0}"
[ -x "$brash" ] || bash "$root/scripts/build.sh"
common=(--set "run.duration=$duration" --seeds "$seeds" --threads "$threads")
run() { name=$1; shift; echo "== $name"; "$brash" study "$scene" "${common[@]}" -o "$out/$name" "$@" 2>"$out/$name.log" | tail -n +1; }
mkdir -p "$out"
run layers --vary "ice.0.layers=$layers"
run dt_safety --set "ice.0.layers=$base_layers" --vary "run.dt_safety=0.05,0.1,0.2,0.5"
run model --set "ice.0.layers=$base_layers" --vary 'structure.model="rigid","modal","shell"'
run substeps --set "ice.0.layers=$base_layers" --set 'structure.model="shell"' --vary "structure.substeps=1,3,10,30"
# The window against a large domain: the same field without recycling, long enough upstream that the
# ice at the pile never runs out (0.5 m/s × duration + the window); compare with model's "rigid" row.
upstream=$(/usr/bin/python3 -c "print(-(0.5 * $duration + 3.5))")
run domain --set "ice.0.layers=$base_layers" --set ice.0.recycle=false --vary "ice.0.region.x=[$upstream, -0.3]"
/usr/bin/python3 "$root/scripts/accuracy_tables.py" "$out"
