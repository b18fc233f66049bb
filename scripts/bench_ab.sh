#!/usr/bin/env bash
# A/B timing on a noisy machine: runs each benchmark binary in turn, ROUNDS times, and prints per
# binary and benchmark the best and the median particle-steps/s (in millions) (the best is the least disturbed run).
#   scripts/bench_ab.sh FILTER ROUNDS BINARY...
#   scripts/bench_ab.sh 'Bed/' 3 /tmp/old/bench_dem build/tests/benchmarks/bench_dem
set -euo pipefail
filter=$1; rounds=$2; shift 2
for r in $(seq "$rounds"); do
  for b in "$@"; do
    "$b" --benchmark_filter="$filter" --benchmark_min_time=1 2>&1 | grep "particle_steps_per_second=" |
      awk -v b="$b" '{for (i = 1; i <= NF; i++) if ($i ~ /particle_steps_per_second/) {split($i, a, "="); v = a[2]; m = 1; if (v ~ /k$/) m = 1e-3; if (v ~ /G$/) m = 1e3; sub(/[kMG]$/, "", v); print b, $1, v * m}}'
  done
done | /usr/bin/python3 -c '
import statistics, sys
d = {}
for line in sys.stdin:
    b, n, v = line.split()
    d.setdefault((b, n), []).append(float(v))
for (b, n), v in sorted(d.items()):
    print("%-40s %-16s best %6.2f M  median %6.2f M  (%s)" % (b, n, max(v), statistics.median(v), " ".join("%.2f" % x for x in v)))
'
