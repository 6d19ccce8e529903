#!/usr/bin/env bash
# What each departure of the default preset buys: the default preset with
# one option set back to the paper's, on env1/env2/env3 after the paper's
# epoch counts, mean greedy success over the seeds. Prints Markdown rows
# (see scripts/preset_report.sh for the columns).
#   usage: scripts/ablation.sh [BUILD_DIR] [SEEDS...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
for revert in "" network.init=bump learner.reachable_candidates=false learner.update=nearest \
  learner.eta=0.1 learner.gamma=0.9 learner.lambda=0 learner.traces=accumulating learner.bootstrap=chosen; do
  echo "## default${revert:+ with $revert}"
  PRESETS=default RBFNAV_SETS="$revert" bash scripts/preset_report.sh "$build" "$@" | tail -n +3
done
