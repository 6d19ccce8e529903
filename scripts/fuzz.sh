#!/usr/bin/env bash
# Runs every libFuzzer target (tests/fuzz/reader_fuzzer.cpp) for SECONDS
# each under ASan + UBSan: a crash, a sanitizer report, an input that takes
# over 10 s or an allocation over 2 GB is a finding, saved with its
# reproducer (printed) under BUILD_DIR/fuzz-findings/. Exits 1 if any target
# found something. Builds BUILD_DIR with clang first (-DRBFNAV_FUZZ=ON).
#   usage: scripts/fuzz.sh [SECONDS=60] [BUILD_DIR=build-fuzz] [TARGET ...]
#   Seeds: tests/fuzz/seeds/TARGET/, the shipped maps (text_map), and the
#   files of a small trained run (model, checkpoint, run_outputs); the
#   corpus grows in BUILD_DIR/fuzz-corpus/TARGET/ (kept between runs).
#   Reproduce a finding: BUILD_DIR/tests/fuzz/fuzz_TARGET FILE
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${2:-build-fuzz}
shift $(( $# > 2 ? 2 : $# ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(text_map movingai_map scenario ros_map image experiment sweep model checkpoint run_outputs)
mkdir -p "$build"
if ! { cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRBFNAV_FUZZ=ON \
         -DRBFNAV_BUILD_TESTS=OFF -DRBFNAV_BUILD_BENCH=OFF -DRBFNAV_BUILD_APPS=OFF &&
       cmake --build "$build" -j"$(nproc)"; } >"$build/fuzz-build.log" 2>&1; then
  tail -30 "$build/fuzz-build.log" >&2
  echo "fuzz: the build failed (log: $build/fuzz-build.log)" >&2
  exit 1
fi
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions="$PWD/scripts/lsan.supp"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=()
for t in "${targets[@]}"; do
  bin="$build/tests/fuzz/fuzz_$t"
  [ -x "$bin" ] || { echo "fuzz: no target $t ($bin)" >&2; exit 2; }
  corpus="$build/fuzz-corpus/$t"
  findings="$build/fuzz-findings/$t"
  mkdir -p "$corpus" "$findings"
  seeds=()
  [ -d "tests/fuzz/seeds/$t" ] && seeds+=("tests/fuzz/seeds/$t")
  [ "$t" = text_map ] && seeds+=(maps)
  case $t in model|checkpoint|run_outputs) RBFNAV_FUZZ_SEEDS="$corpus" "$bin" -runs=0 "$corpus" >/dev/null 2>&1 ;; esac
  log="$findings/log.txt"
  if "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
       -artifact_prefix="$findings/" -print_final_stats=1 "$corpus" "${seeds[@]}" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz: $t: $runs inputs in ${seconds} s, nothing found"
  else
    failed+=("$t")
    echo "fuzz: $t: FOUND (log: $log)"
    grep -E "ERROR|runtime error|SUMMARY|reader_fuzzer:" "$log" | head -5 || true
    for f in "$findings"/crash-* "$findings"/timeout-* "$findings"/oom-* "$findings"/leak-*; do
      [ -e "$f" ] || continue
      echo "  reproducer $f: $bin $f"
      head -c 300 "$f" | od -c | head -8
    done
  fi
done
[ ${#failed[@]} -eq 0 ] || { echo "fuzz: findings in ${failed[*]}" >&2; exit 1; }
