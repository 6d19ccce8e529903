#!/usr/bin/env bash
# Runs every benchmark and rewrites bench/RESULTS.md (one command):
#   bash bench/run.sh [BUILD_DIR]        (default: build, configured Release)
# Raw outputs go to BUILD_DIR/bench-results/. Takes about 20 minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target kernel_benchmark network_benchmark scaling_benchmark \
  preset_cost_benchmark replay_benchmark rbfnav
out="$build/bench-results"
mkdir -p "$out"
gb=(--benchmark_format=json --benchmark_repetitions=5 --benchmark_report_aggregates_only=true)
"$build/bench/kernel_benchmark" "${gb[@]}" >"$out/kernel.json"
"$build/bench/network_benchmark" "${gb[@]}" >"$out/network.json"
"$build/bench/replay_benchmark" "${gb[@]}" >"$out/replay.json"
: >"$out/scaling.jsonl"
for n in 1000 10000 100000 1000000 10000000; do
  "$build/bench/scaling_benchmark" "$n" 1 >>"$out/scaling.jsonl"
done
: >"$out/memory.jsonl"
"$build/bench/scaling_benchmark" 10000000 1 runs=16 >>"$out/memory.jsonl"
"$build/bench/scaling_benchmark" 1000000 1 runs=64 >>"$out/memory.jsonl"
bash scripts/large_map_run.sh "$build" >"$out/large_map.txt"
"$build/bench/preset_cost_benchmark" "${RBFNAV_SHARED_MAPS_DIR:-../shared/maps}" 5 >"$out/preset_cost.jsonl"
if [ -d "${RBFNAV_SHARED_MAPS_DIR:-../shared/maps}" ]; then
  bash scripts/bench_maps.sh "$build" "$out/maps" >/dev/null
fi
python3 bench/make_results.py "$out" >bench/RESULTS.md.tmp
mv bench/RESULTS.md.tmp bench/RESULTS.md
echo "bench/RESULTS.md rewritten from $out"
