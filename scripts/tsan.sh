#!/usr/bin/env bash
# ThreadSanitizer: builds BUILD_DIR with -DRBFNAV_TSAN=ON (the program and
# the tests that run threads) and runs the parallel candidate search's tests
# and the sweep tests that run `rbfnav sweep` with several threads (the
# program itself built with TSan). Any report fails (TSan exits 66). TBB's
# hand-offs are stated to TSan where rbfnav calls parallel_for
# (engine/src/base/tsan_handoff.hpp); scripts/tsan.supp suppresses only reports
# inside TBB's own headers, each entry justified there.
#   usage: scripts/tsan.sh [BUILD_DIR=build-tsan]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-tsan}
mkdir -p "$build"
if ! { cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRBFNAV_TSAN=ON -DRBFNAV_BUILD_BENCH=OFF &&
       cmake --build "$build" -j"$(nproc)" --target rbfnav candidate_search_test sweep_test; } >"$build/tsan-build.log" 2>&1; then
  tail -30 "$build/tsan-build.log" >&2
  echo "tsan: the build failed (log: $build/tsan-build.log)" >&2
  exit 1
fi
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/scripts/tsan.supp"
echo "tsan: candidate_search_test"
"$build/tests/candidate_search_test" --gtest_brief=1
# The sweep tests that run threads (--threads 2); the others run one.
echo "tsan: sweep_test (the threaded sweeps)"
"$build/tests/sweep_test" --gtest_brief=1 \
  --gtest_filter='Sweep.SameSummaryWhateverTheThreads*:Sweep.KilledThenResumed*:Sweep.InterruptKeepsOnlyFinishedRuns:Sweep.SetUpEndsAtOnceOnSigterm:Sweep.APresetAxis*'

echo "tsan: no report"
