#!/usr/bin/env bash
# Builds brash and runs the whole test suite (ctest): the Release build runs every test; a Debug
# build with AddressSanitizer + UndefinedBehaviorSanitizer runs the unit tests (label "unit"); a
# clang build fuzzes the scene and mesh readers (scripts/fuzz.sh ci: a fixed seed and input count;
# a crash fails). The C++ format is checked first (scripts/format.sh --check).
# Usage: scripts/test.sh [--no-sanitize] [--no-fuzz]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/build.sh"
bash "$root/scripts/format.sh" --check
(cd "$root/build" && ctest --output-on-failure -j 2)
sanitize=1
fuzz=1
for a in "$@"; do
  case "$a" in
    --no-sanitize) sanitize=0 ;;
    --no-fuzz) fuzz=0 ;;
    *) echo "usage: scripts/test.sh [--no-sanitize] [--no-fuzz]" >&2; exit 2 ;;
  esac
done
if [ "$sanitize" = 1 ]; then
  cmake -S "$root" -B "$root/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DBRASH_SANITIZE=ON \
        -DBRASH_BUILD_BENCHMARKS=OFF >/dev/null
  # Only the programs the unit tests run (the verification programs are not run here).
  cmake --build "$root/build-asan" -j "$(nproc)" --target unit_tests
  (cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j 2 -L unit)
fi
if [ "$fuzz" = 1 ]; then
  bash "$root/scripts/fuzz.sh" ci
fi
