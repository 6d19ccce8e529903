#!/usr/bin/env bash
# Issue 22's comparison, one command: rbfnav sweeps of the learners that use
# only the robot's own transitions, each with its learning curves:
#   paper        the paper preset (nearest-neuron TD, no optimism);
#   mf1          model-free as it was before network.init_detour (1: the
#                straight line's optimism);
#   mf           the model-free preset (init_detour 2);
#   mapping      the mapping preset (graph planning on the map its range
#                sensor builds: the planner mode, beside, not model-free);
#   uniformB     + replay of the transitions drawn uniformly, budget B;
#   prioritizedB + prioritized sweeping over them, budget B;
#   batchedB     the same in batches of 256 (learner.replay_batch);
#   batchedB-N   in batches of N;
#   V+best       variant V (a replay one) with learner.replay_target=best
#                (the best target of the remembered moves from x's cell);
# (B: each of BUDGETS, transitions evaluated per learning step), on env1,
# env2, env3 (their own targets) and the MovingAI maps of MAPS (3 goals of
# each scenario file as targets), each at its epoch count; then
# docs/replay_comparison.md (scripts/replay_tables.py: success, path ratio,
# reflexes, epochs to 95%, learning steps and backups per second, training
# seconds) with docs/figures/replay_MAP.png (training success against
# epochs and against wall-clock seconds), from the condensed figures
# (docs/replay_data/, scripts/learning_data.py).
#   usage: scripts/replay_report.sh [BUILD_DIR]
#   env:   OUT=runs/replay-report   sweep folders (kept: a rerun finishes what
#                                   is missing and reuses the rest; with more
#                                   SEEDS it adds the seeds a folder lacks,
#                                   `rbfnav sweep --resume DIR --seeds`), each
#                                   with NAME.commit beside it (the commit that
#                                   ran it: what scripts/learning_data.py records)
#          SEEDS=1-10
#          MAPS="env1 env2 env3 arena lak303d"   (also: Berlin_0_256,
#                                   maze512-32-9, and the untuned maps of
#                                   ../shared/maps/movingai-untuned/, reported
#                                   apart)
#          VARIANTS="paper mf1 mf uniform2 prioritized2"
#          PYTHON=python3           (with matplotlib: scripts/setup.sh installs it)
#          THREADS=(all cores)      (runs share them: the seconds are not a
#                                   clean timing; bench/RESULTS.md has those)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bin="$build/apps/rbfnav"
out=${OUT:-runs/replay-report}
seeds=${SEEDS:-1-10}
maps=${MAPS-env1 env2 env3 arena lak303d}
variants=${VARIANTS-paper mf1 mf uniform2 prioritized2}
threads=${THREADS:-$(nproc)}
shared=${RBFNAV_SHARED_MAPS_DIR:-$(cd .. && pwd)/shared/maps}
LEARNING_COMMIT="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD -- engine kernels apps 2>/dev/null || echo +changes)"
export LEARNING_COMMIT
mkdir -p "$out" docs/figures docs/replay_data

epochs_of() {
  case $1 in
    env1) echo 50 ;; env2 | arena) echo 100 ;; env3 | lak303d) echo 200 ;; *) echo 500 ;;
  esac
}
map_flags() {
  case $1 in
    env*) echo "--map $1" ;;
    den312d | maze512-4-6 | random512-40-5 | 32room_000)
      echo "--map $shared/movingai-untuned/$1.map --scen $shared/movingai-untuned/$1.map.scen --goals 3" ;;
    *) echo "--map $shared/movingai/$1.map --scen $shared/movingai/$1.map.scen --goals 3" ;;
  esac
}
variant_flags() {
  case $1 in
    *+best) echo "$(variant_flags "${1%+best}") --set learner.replay_target=best" ;;
    paper) echo "--preset paper" ;;
    mf1) echo "--preset model-free --set network.init_detour=1" ;;
    mf) echo "--preset model-free" ;;
    mapping) echo "--preset mapping" ;;
    uniform*) echo "--preset model-free --set learner.replay_budget=${1#uniform} --set learner.replay_order=uniform" ;;
    prioritized*) echo "--preset model-free --set learner.replay_budget=${1#prioritized}" ;;
    batched*-*) b=${1#batched}; echo "--preset model-free --set learner.replay_budget=${b%-*} --set learner.replay_batch=${b#*-}" ;;
    batched*) echo "--preset model-free --set learner.replay_budget=${1#batched} --set learner.replay_batch=256" ;;
    *) echo "replay_report: unknown variant '$1'" >&2; exit 2 ;;
  esac
}
# A-B of a sweep folder's sweep.json; of SEEDS (A alone: A-A).
seeds_of() { tr -d ' \n' <"$1/sweep.json" | sed -n 's/.*"seeds":\[\([0-9]*\),\([0-9]*\)\].*/\1-\2/p'; }
case $seeds in *-*) range=$seeds ;; *) range=$seeds-$seeds ;; esac
for map in $maps; do
  for v in $variants; do
    name="$map-rp-$v"
    if [ -f "$out/$name/sweep.json" ]; then
      [ -f "$out/$name/final.json" ] && [ "$(seeds_of "$out/$name")" = "$range" ] && continue
      echo "replay_report: $name (resumed, seeds $range)" >&2
      "$bin" sweep --resume "$out/$name" --seeds "$seeds" --threads "$threads" --quiet >/dev/null
    else
      echo "replay_report: $name" >&2
      flags=$(variant_flags "$v")
      # shellcheck disable=SC2046,SC2086
      "$bin" sweep $(map_flags "$map") --epochs "$(epochs_of "$map")" --seeds "$seeds" --threads "$threads" \
        $flags --quiet --out "$out/$name" >/dev/null
    fi
    # The commit that ran it (what scripts/learning_data.py records); a
    # folder run by two, "first, then second".
    commit="$LEARNING_COMMIT"
    if [ -f "$out/$name.commit" ]; then
      before=$(cat "$out/$name.commit")
      case $before in "$commit" | *", then $commit") commit=$before ;; *) commit="$before, then $commit" ;; esac
    fi
    echo "$commit" >"$out/$name.commit"
  done
done
names=()
for d in "$out"/*-rp-*; do [ -f "$d/final.json" ] && names+=("$(basename "$d")"); done
${PYTHON:-python3} scripts/learning_data.py "$out" docs/replay_data "${names[@]}"
${PYTHON:-python3} scripts/replay_tables.py docs/replay_data docs/figures >docs/replay_comparison.md.tmp
mv docs/replay_comparison.md.tmp docs/replay_comparison.md
echo "docs/replay_comparison.md rewritten from $out" >&2
