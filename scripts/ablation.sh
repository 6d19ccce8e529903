#!/usr/bin/env bash
# What each departure of the model-free preset (the online learner) buys:
# the model-free preset with one option set back to the paper's, on
# env1/env2/env3 after the paper's epoch counts, mean greedy success over
# the seeds. Prints Markdown rows (see scripts/preset_report.sh for the
# columns). (Reachable candidates off takes the reflex-free ones off too:
# they are a kind of reachable candidate.)
#   usage: scripts/ablation.sh [BUILD_DIR] [SEEDS...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
for revert in "" network.init=bump network.init_detour=1 "learner.reachable_candidates=false learner.reflex_free_candidates=false" \
  learner.reflex_free_candidates=false learner.update=nearest learner.eta=0.1 learner.gamma=0.9 learner.lambda=0 \
  learner.traces=accumulating learner.bootstrap=chosen; do
  echo "## model-free${revert:+ with $revert}"
  PRESETS=model-free RBFNAV_SETS="$revert" bash scripts/preset_report.sh "$build" "$@" | tail -n +3
done
