#!/usr/bin/env bash
# Quick start on a fresh Debian 12 machine: installs what the build needs,
# builds rbfnav (Release, in build/), and runs the default experiment:
# environment 1, the default preset, 50 epochs, then a greedy evaluation.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
out=runs/quickstart-env1
rm -rf "$out"
./build/apps/rbfnav train --map env1 --epochs 50 --seed 1 --out "$out"
./build/apps/rbfnav eval --model "$out" | tee "$out/eval.json.tmp" && mv "$out/eval.json.tmp" "$out/eval.json"
echo
echo "The run's outputs are in $(pwd)/$out/ (eval.json holds the evaluation above; figures: trajectories.png, value.png, learning_curves.png, and .svg)."
