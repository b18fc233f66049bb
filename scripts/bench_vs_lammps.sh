#!/usr/bin/env bash
# bench_dem's Bed/N/T against LAMMPS on the same bed (scripts/lammps_bed.sh), alternating, for
# N = 10^4, 10^5, 10^6 and T = 1, 2 threads (ranks). Prints one line per run.
#   scripts/bench_vs_lammps.sh [ROUNDS=2] [BENCH=build/tests/benchmarks/bench_dem]
set -euo pipefail
rounds=${1:-2}; bench=${2:-build/tests/benchmarks/bench_dem}
here=$(cd "$(dirname "$0")" && pwd)
for r in $(seq "$rounds"); do
  for n in 10000 100000 1000000; do
    # The same window as bench_dem's Bed (tests/benchmarks/bench_dem.cpp, kWindow): 20 warm-up
    # steps, then 150 timed, at every size; the bed's contacts change as it moves.
    s=150
    for t in 1 2; do
      "$bench" --benchmark_filter="Bed/$n/$t\$" --benchmark_min_time=1 2>&1 |
        grep -o "Bed/[0-9/]* .*particle_steps_per_second=[0-9.]*[kMG]" | awk '{print "brash", $1, $NF}'
      "$here/lammps_bed.sh" "$n" "$t" "$s" | sed -n 1p  # sed reads all: head would end the pipe early (SIGPIPE, pipefail)
    done
  done
done
