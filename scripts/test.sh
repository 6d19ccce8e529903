#!/usr/bin/env bash
# Installs what the build needs, builds rbfnav and runs every test, installs
# the package and builds and runs a project that uses it, pip-installs the
# Python package and runs its example; then the whole
# suite once more, built with AddressSanitizer and
# UndefinedBehaviorSanitizer (without MPI, whose runtime the leak checker
# does not know); then every reader's libFuzzer target for a short time
# (scripts/fuzz.sh, FUZZ_SECONDS each, 15 by default), and the threaded
# tests under ThreadSanitizer (scripts/tsan.sh). Each stage prints its
# time. Exits non-zero if anything fails.
set -euo pipefail
cd "$(dirname "$0")/.."
started=$SECONDS
stage_start=$SECONDS
stage() {  # prints the time of the stage that ends, then the next one's title
  echo "== ($((SECONDS - stage_start)) s)"
  stage_start=$SECONDS
  [ $# -eq 0 ] || echo "== $*"
}
bash scripts/setup.sh
jobs=$(nproc)

stage "Release build (with MPI) and tests"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DRBFNAV_WITH_MPI=ON
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

stage "The installed package: cmake --install, then a project using find_package(rbfnav), a program per target"
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install build --prefix "$prefix/install" >/dev/null
cmake -S tests/consumer -B "$prefix/consumer" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix/install"
cmake --build "$prefix/consumer" -j"$jobs"
for program in consumer_engine consumer_experiments consumer_figures; do
  "$prefix/consumer/$program" maps/env1.map
done

stage "The Python package: pip install into a virtual environment (offline), then the example from it"
python3_debian=/usr/bin/python3
"$python3_debian" -m venv --system-site-packages "$prefix/venv"
"$prefix/venv/bin/pip" install --no-build-isolation --quiet .
"$prefix/venv/bin/python" examples/train_env1.py "$prefix/env1_value.png"

stage "AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
# -O1, as the sanitizers' documentation advises: about 40% less compile
# time than -O2 (sweep.cpp: 46 s against 78 s), stack traces still exact.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DRBFNAV_SANITIZE=ON -DRBFNAV_BUILD_BENCH=OFF
cmake --build build-sanitize -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions="$PWD/scripts/lsan.supp" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --test-dir build-sanitize --output-on-failure -j"$jobs"
stage "libFuzzer targets of every reader, ${FUZZ_SECONDS:-15} s each (clang, ASan + UBSan)"
bash scripts/fuzz.sh "${FUZZ_SECONDS:-15}" build-fuzz
stage "ThreadSanitizer: the parallel candidate search and the sweeps"
bash scripts/tsan.sh build-tsan
stage
echo "== all tests passed in $((SECONDS - started)) s"
