#!/usr/bin/env bash
# The bench_dem bed (Bed/<particles>/<ranks>) in LAMMPS, for the comparison of issue 7's DEM target
# ("about 1.5x what LAMMPS's granular styles reach on it here"). Debian's LAMMPS has the GRANULAR
# package and MPI, not the OPENMP package: two cores are two MPI ranks. Installs lammps if missing.
# Prints LAMMPS's loop time and the particle-steps per second of the timed run.
#   scripts/lammps_bed.sh [PARTICLES=100000] [RANKS=1] [STEPS=2000]
set -euo pipefail
n=${1:-100000}; ranks=${2:-1}; steps=${3:-2000}
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v lmp > /dev/null || ! command -v mpirun > /dev/null; then
  [ "$(id -u)" = 0 ] || { echo "lammps_bed.sh: needs lmp and mpirun (apt-get install lammps)" >&2; exit 1; }
  apt-get update -q > /dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q lammps > /dev/null
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
L=$(/usr/bin/python3 "$here/lammps/bed_data.py" "$n" "$work/bed.data")
mpirun --allow-run-as-root --oversubscribe -np "$ranks" lmp -in "$here/lammps/bed.in" -var datafile "$work/bed.data" \
  -var L "$L" -var steps "$steps" -log none -screen "$work/screen" > /dev/null
# The second "Loop time" line is the timed run (the first is the 20 warm-up steps).
grep "Loop time" "$work/screen" | tail -1 |
  awk -v s="$steps" -v r="$ranks" '{t = $4; n = $12; printf "LAMMPS Bed/%d/%d: %d steps in %.3f s, %.2f M particle-steps/s\n", n, r, s, t, n * s / t / 1e6}'
grep -E "^(Pair|Neigh|Comm|Modify) " "$work/screen" | tail -4
grep "Ave neighs/atom\|Neighbor list builds" "$work/screen" | tail -2
