#!/usr/bin/env bash
# Builds brash and runs the whole test suite (ctest): the Release build runs every test; a Debug
# build with AddressSanitizer + UndefinedBehaviorSanitizer runs the unit tests (label "unit").
# Usage: scripts/test.sh [--no-sanitize]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/build.sh"
(cd "$root/build" && ctest --output-on-failure -j 2)
if [ "${1:-}" != "--no-sanitize" ]; then
  cmake -S "$root" -B "$root/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DBRASH_SANITIZE=ON \
        -DBRASH_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build "$root/build-asan" -j "$(nproc)"
  (cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j 2 -L unit)
fi
