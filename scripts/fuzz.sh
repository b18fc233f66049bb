#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan; build-fuzz/) and fuzzes the scene reader and the
# mesh reader for SECONDS each (`scripts/fuzz.sh 3600` is the long run). `scripts/fuzz.sh ci` is
# the short, reproducible run CI does: a fixed seed and a fixed number of inputs from a fresh corpus
# (50,000 scenes, 5,000 meshes: about 20 s each here), so CI passes or fails the same way every time. Corpora grow in build-fuzz/corpus/; a crash leaves crash-* files in build-fuzz/ and
# fails the script: copy the file to tests/regression/{scene,mesh}/ so the replay test
# (tests/unit/fuzz_regression_test.cpp) keeps it fixed.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mode="${1:-30}"
bash "$root/scripts/setup.sh"
cmake -S "$root" -B "$root/build-fuzz" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DBRASH_FUZZ=ON \
      -DBRASH_BUILD_TESTS=OFF -DBRASH_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$root/build-fuzz" -j "$(nproc)" --target fuzz_scene fuzz_mesh
cd "$root/build-fuzz"
if [ "$mode" = ci ]; then rm -rf corpus; fi
for kind in scene mesh; do
  mkdir -p "corpus/$kind"
  cp -n "$root/tests/fuzz/corpus/$kind/"* "corpus/$kind/" 2>/dev/null || true
  cp -n "$root/tests/regression/$kind/"* "corpus/$kind/" 2>/dev/null || true
  if [ "$mode" = ci ]; then
    runs=50000
    [ "$kind" = mesh ] && runs=5000
    limit=(-seed=1 -runs="$runs")
    echo "fuzz: $kind reader, $runs inputs (seed 1)"
  else
    limit=(-max_total_time="$mode")
    echo "fuzz: $kind reader for $mode s"
  fi
  ASAN_OPTIONS=detect_leaks=0 "./tests/fuzz/fuzz_$kind" "${limit[@]}" -max_len=65536 \
      -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 "corpus/$kind" 2>&1 | tail -n 12
done
