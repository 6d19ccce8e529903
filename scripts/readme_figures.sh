#!/usr/bin/env bash
# Regenerates the figures the README shows (docs/figures/): an env1 run of
# the default preset (50 epochs, seed 1), and a 10-seed env3 sweep of
# learner.reachable_candidates (100 epochs).
# Needs a Release build in build/ (scripts/quickstart.sh makes one).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/apps/rbfnav
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" train --map env1 --epochs 50 --seed 1 --quiet --out "$tmp/run"
"$bin" sweep --map env3 --epochs 100 --seeds 1-10 --grid learner.reachable_candidates=false,true \
  --quiet --out "$tmp/sweep"
mkdir -p docs/figures
for f in trajectories value learning_curves; do
  cp "$tmp/run/$f.png" "docs/figures/env1_$f.png"
done
cp "$tmp/sweep/learning_curves.png" docs/figures/env3_sweep_learning_curves.png
ls -l docs/figures
