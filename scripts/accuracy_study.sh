#!/usr/bin/env bash
# The speed–accuracy study of docs/accuracy-vs-speed.md on apps/scenes/study_broken_ice.toml:
# resolution (layers), time step (dt_safety), structure substeps, structure model, and the recycled
# window against a large domain, each with SEEDS seeds, DURATION s of simulated time. Writes
# STUDY_DIR/<name>/study.csv per sweep and then the tables and figures (scripts/accuracy_tables.py).
#   scripts/accuracy_study.sh                         # DURATION=80 SEEDS=3: about 100 impacts per run
#   LAYERS=1,2 SWEEPS="layers dt_safety substeps model" scripts/accuracy_study.sh   # what docs/accuracy-vs-speed.md ran
#   DURATION=10 SEEDS=2 LAYERS=1,2 scripts/accuracy_study.sh   # the earlier pilot
#   RESUME=1 scripts/accuracy_study.sh                # continue a stopped study (brash study --resume):
#                                                     # finished runs kept, a stopped run from its checkpoint
# SWEEPS selects among: layers dt_safety substeps model domain (all by default). The modal rows use
# no static correction (the main example's model; its coupling limit allows up to 8 substeps here,
# while the shell's lumped-mass limit is below one DEM step of this scene, so the shell always runs
# one substep and a substeps sweep of the shell would repeat one setting).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
brash="${BRASH:-$root/build/apps/brash}"  # BRASH=/path/to/brash runs another build
scene="$root/apps/scenes/study_broken_ice.toml"
out="${STUDY_DIR:-$root/apps/scenes/runs/accuracy_study}"
duration="${DURATION:-80}"
seeds="${SEEDS:-3}"
layers="${LAYERS:-1,2,3,4}"
base_layers="${BASE_LAYERS:-1}"
threads="${THREADS:-0}"
[ -x "$brash" ] || bash "$root/scripts/build.sh"
# A checkpoint every 10 min of wall time, so that even a killed study loses at most that (RESUME=1).
common=(--set "run.duration=$duration" --set "output.checkpoint_interval=${CHECKPOINT_INTERVAL:-600}" --seeds "$seeds"
  --threads "$threads")
[ -n "${RESUME:-}" ] && common+=(--resume)
run() { name=$1; shift; echo "== $name"; "$brash" study "$scene" "${common[@]}" -o "$out/$name" "$@" 2>"$out/$name.log" | tail -n +1; }
mkdir -p "$out"
sweeps=" ${SWEEPS:-layers dt_safety substeps model domain} "
want() { [[ "$sweeps" == *" $1 "* ]]; }
modal=(--set 'structure.model="modal"' --set structure.static_correction=false)
want layers && run layers --vary "ice.0.layers=$layers"
want dt_safety && run dt_safety --set "ice.0.layers=$base_layers" --vary "run.dt_safety=0.05,0.1,0.2,0.5"
want substeps && run substeps --set "ice.0.layers=$base_layers" "${modal[@]}" --vary "structure.substeps=1,3,10"
want model && run model --set "ice.0.layers=$base_layers" --set structure.static_correction=false \
  --vary 'structure.model="rigid","modal","shell"'
# The window against a large domain: the same field without recycling, long enough upstream that the
# ice at the pile never runs out (0.5 m/s × duration + the window); compare with model's "rigid" row.
upstream=$(/usr/bin/python3 -c "print(-(0.5 * $duration + 3.5))")
want domain && run domain --set "ice.0.layers=$base_layers" --set ice.0.recycle=false --vary "ice.0.region.x=[$upstream, -0.3]"
/usr/bin/python3 "$root/scripts/accuracy_tables.py" "$out"
