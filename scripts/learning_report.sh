#!/usr/bin/env bash
# Issue 7's comparison, one command: rbfnav sweeps of
#   - the paper preset against the default preset (the best combination),
#     with their learning curves (mean and 95% band across seeds);
#   - the paper preset with each learning option alone;
#   - the default preset without graph planning (the preset before it);
# on env1, env2, env3 (their own targets), and arena, lak303d, Berlin_0_256
# and maze512-32-9 (3 goals of each scenario file as targets), each at its
# epoch count; then docs/option_comparison.md (tables, from
# scripts/learning_tables.py), the figures they use per sweep
# (docs/learning_data/, from scripts/learning_data.py) and
# docs/figures/learning_MAP.png.
#   usage: scripts/learning_report.sh [BUILD_DIR]
#   env:   OUT=runs/learning-report   sweep folders (kept: a rerun finishes
#                                     what is missing and reuses the rest)
#          SEEDS=1-10                 seeds of the paper / default sweeps
#          OPTION_SEEDS=1-10          seeds of the option sweeps
#          MAPS="env1 ... maze512-32-9"  maps of the paper / default sweeps
#          OPTION_MAPS="env1 ... maze512-32-9"  maps of the option sweeps
#          BIG_SEEDS=$SEEDS           seeds on Berlin_0_256 and maze512-32-9
#                                     (presets and options)
#          BIG_PRESETS=paper,default  presets there (paper runs to the step
#                                     cap on failed epochs: slow on big maps)
#          COST_MAPS="env1 env2 env3 arena lak303d Berlin_0_256"  maps of the cost
#                                     sweeps (paper and default, one thread,
#                                     one run at a time: clean timing)
#          COST_SEEDS=1-3             their seeds (more: a steadier median on a
#                                     noisy machine)
#          THREADS=(all cores)
#          REUSE_DATA=0               1: skip a sweep whose condensed figures
#                                     are in docs/learning_data/ and whose folder
#                                     is not in OUT (a comparison spanning
#                                     machines or sessions; only for a binary
#                                     whose outputs are those sweeps', bit for
#                                     bit: check with scripts/learning_check.py)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bin="$build/apps/rbfnav"
out=${OUT:-runs/learning-report}
seeds=${SEEDS:-1-10}
option_seeds=${OPTION_SEEDS:-$seeds}
maps=${MAPS-env1 env2 env3 arena lak303d Berlin_0_256 maze512-32-9}
option_maps=${OPTION_MAPS-env1 env2 env3 arena lak303d Berlin_0_256 maze512-32-9}
cost_maps=${COST_MAPS-env1 env2 env3 arena lak303d Berlin_0_256}
cost_seeds=${COST_SEEDS:-1-3}
big_seeds=${BIG_SEEDS:-$seeds}
big_presets=${BIG_PRESETS:-paper,default}
threads=${THREADS:-$(nproc)}
reuse_data=${REUSE_DATA:-0}
shared=${RBFNAV_SHARED_MAPS_DIR:-$(cd .. && pwd)/shared/maps}
# The commit the binary is taken to be built from, kept with the figures.
LEARNING_COMMIT="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD -- engine kernels apps 2>/dev/null || echo +changes)"
export LEARNING_COMMIT
mkdir -p "$out" docs/figures

epochs_of() {
  case $1 in
    env1) echo 50 ;; env2 | arena) echo 100 ;; env3 | Berlin_0_256 | maze512-32-9) echo 500 ;; *) echo 200 ;;
  esac
}
# The map and target flags: a text map keeps its target; a MovingAI map gets
# 3 goals of its scenario file.
map_flags() {
  case $1 in
    env*) echo "--map $1" ;;
    *) echo "--map $shared/movingai/$1.map --scen $shared/movingai/$1.map.scen --goals 3" ;;
  esac
}
sweep() {  # NAME MAP SEEDS FLAGS...
  local name=$1 map=$2 s=$3
  shift 3
  if [ "$reuse_data" = 1 ] && [ ! -d "$out/$name" ] && [ -f "docs/learning_data/$name.json" ]; then
    echo "learning_report: $name (reused: docs/learning_data/$name.json)" >&2
    return
  fi
  echo "learning_report: $name" >&2
  # shellcheck disable=SC2046
  "$bin" sweep $(map_flags "$map") --epochs "${sweep_epochs:-$(epochs_of "$map")}" --seeds "$s" --threads "${sweep_threads:-$threads}" \
    --quiet --out "$out/$name" "$@" >/dev/null
}

# The cost per learning step, first (nothing else runs then): one thread.
for map in $cost_maps; do
  sweep_threads=1 sweep "$map-cost" "$map" "$cost_seeds" --grid preset=paper,default
done

for map in $maps; do
  case $map in
    Berlin_0_256 | maze512-32-9) sweep "$map-presets" "$map" "$big_seeds" --grid "preset=$big_presets" ;;
    *) sweep "$map-presets" "$map" "$seeds" --grid preset=paper,default ;;
  esac
  if [ -f "$out/$map-presets/learning_curves.png" ]; then
    cp "$out/$map-presets/learning_curves.png" "docs/figures/learning_$map.png"
  fi
done
# env1's target: no worse at 100 and 200 epochs than at 50.
for e in 100 200; do
  sweep_epochs=$e sweep "env1-default-$e" env1 "$seeds"
done
options=(
  "init network.init=optimistic"
  "reachable learner.reachable_candidates=true"
  "gradient learner.update=gradient"
  "gamma learner.gamma=0.99"
  "traces learner.lambda=0.9 learner.traces=replacing"
  "graph learner.graph_planning=true network.lattice_spacing=0.5 network.sigma_negative=0.25"
  "curriculum curriculum.enabled=true"
  "dyna learner.planning_sweeps=1"
)
for map in $option_maps; do
  s=$option_seeds
  case $map in Berlin_0_256 | maze512-32-9) s=$big_seeds ;; esac
  for o in "${options[@]}"; do
    read -r label sets <<<"$o"
    flags=()
    for kv in $sets; do flags+=(--set "$kv"); done
    sweep "$map-paper+$label" "$map" "$s" --preset paper "${flags[@]}"
  done
  sweep "$map-default-graph" "$map" "$s" --set learner.graph_planning=false \
    --set network.lattice_spacing=1 --set network.sigma_negative=0.5
done
# The figures the tables use, condensed and committed: docs/learning_data/.
python3 scripts/learning_data.py "$out" docs/learning_data
python3 scripts/learning_tables.py "$out" docs/learning_data >docs/option_comparison.md.tmp
mv docs/option_comparison.md.tmp docs/option_comparison.md
echo "docs/option_comparison.md rewritten from $out" >&2
