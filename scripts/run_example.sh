#!/usr/bin/env bash
# Builds brash and runs the default example scene. Outputs: runs/example/history.h5 and
# runs/example/summary.json (beside the scene: apps/scenes/runs/example_pile/).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/build.sh"
"$root/build/apps/brash" run "$root/apps/scenes/example_pile.toml" "$@"
echo "outputs: $root/apps/scenes/runs/example_pile/history.h5, $root/apps/scenes/runs/example_pile/summary.json"
