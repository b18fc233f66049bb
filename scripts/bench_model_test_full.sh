#!/usr/bin/env bash
# The model-test case at the paper's size with rigid floes (issue 29, Speed; docs/performance.md,
# "Rigid floes at the paper's size"): the second seed paper's 100 m × 40 m field at 70 %, two layers
# (560,000 spheres of R = 0.05 m for its 0.2 m ice), polypropylene's modulus (1.5 GPa), no
# recycling, 0.125 m/s, on the rigid 0.55 m cylinder; DURATION s simulated on THREADS threads.
#   scripts/bench_model_test_full.sh                 # DURATION=60 THREADS=2
#   DURATION=0.5 scripts/bench_model_test_full.sh    # a throughput sample
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
brash="${BRASH:-$root/build/apps/brash}"
out="${OUT:-$root/apps/scenes/runs/model_test_full}"
[ -x "$brash" ] || bash "$root/scripts/build.sh"
/usr/bin/time -f "wall %e s, max RSS %M kB" "$brash" run "$root/apps/scenes/broken_ice_model_test.toml" \
  --threads "${THREADS:-2}" -o "$out" \
  --set 'ice.0.floes="rigid"' --set 'ice.0.region={ x = [-100.3, -0.3], y = [-20.0, 20.0] }' \
  --set 'domain.periodic=[]' --set materials.ice.youngs_modulus=1.5e9 \
  --set 'water.current=[0.125, 0.0, 0.0]' --set "run.duration=${DURATION:-60}" \
  --set output.spin_up=0 --set output.history_interval=0.01
grep -E '"(n_particles|n_steps|dt|wall_time|particle_steps_per_second)"' "$out/summary.json"
