#!/usr/bin/env bash
# rbfnav train on maps/large1000.map (about 10^6 neurons) for 10 epochs, then
# a greedy evaluation from 20 starts; prints a Markdown paragraph of what it
# measured (bench/run.sh puts it into bench/RESULTS.md).
#   usage: scripts/large_map_run.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bin="$build/apps/rbfnav"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
line=$("$bin" train --quiet --map maps/large1000.map --epochs 10 --seed 1 --out "$out/run" | head -1)
neurons=$(grep -o '"neurons": [0-9]*' "$out/run/model.json" | awk '{print $2}')
steps=$(awk -F, 'NR > 1 { s += $2 } END { print s }' "$out/run/metrics.csv")
secs=$(awk -F, 'NR > 1 { s += $2 } END { printf "%.2f", s }' "$out/run/timing.csv")
"$bin" eval --model "$out/run" --starts 20 >"$out/eval.json"
field() { grep -o "\"$1\": [-0-9.e+]*" "$out/eval.json" | head -1 | awk '{print $2}'; }
echo "\`rbfnav train --map maps/large1000.map --epochs 10 --seed 1\` (999 x 999 map units, $neurons neurons,"
echo "default parameters, one core): $line. The epochs took $secs s for $steps learning steps"
echo "($(awk -v s="$steps" -v t="$secs" 'BEGIN { printf "%.0f", s / t }') learning steps per second, map loading and outputs excluded)."
echo "Then \`rbfnav eval --starts 20\`: success rate $(field success_rate), path / straight line"
echo "$(field mean_straight_ratio | awk '{printf "%.3f", $1}') (successful rollouts), $(field mean_reflexes) reflexes per rollout."
