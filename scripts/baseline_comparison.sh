#!/usr/bin/env bash
# Issue 19's comparison: `rbfnav bench-map` with one preset against the D*
# Lite and potential field baselines, 3 goals of each map's scenario file
# as targets, 20 evaluation starts per target, one run per seed (10 seeds by
# default), on the maps the settings were chosen on (lak303d 200 epochs,
# Berlin_0_256 and maze512-32-9 500) and, reported apart, on the untuned
# maps of ../shared/maps/movingai-untuned/ (500 epochs). Each run's JSON
# goes to OUT/PRESET/MAP-seedS.json (kept: a rerun does what is missing);
# then scripts/baseline_table.py writes docs/learning_results.md from every
# run in OUT (each preset's folder).
#   usage: scripts/baseline_comparison.sh [BUILD_DIR]
#   env:   PRESET=mapping  SEEDS="1 2 ... 10"  OUT=runs/baseline-comparison
#          MAPS="lak303d Berlin_0_256 maze512-32-9"
#          UNTUNED="den312d maze512-4-6 random512-40-5 32room_000"
#          SET="KEY=VALUE ..." (each passed as --set KEY=VALUE)
#          FLAGS="..." (more bench-map flags, e.g. --no-baselines)
#          DOC=docs/learning_results.md (DOC= : no table written)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
preset=${PRESET:-mapping}
seeds=${SEEDS:-1 2 3 4 5 6 7 8 9 10}
out=${OUT:-runs/baseline-comparison}/$preset
maps_dir=${RBFNAV_SHARED_MAPS_DIR:-$(cd .. && pwd)/shared/maps}
[ -d "$maps_dir" ] || { echo "baseline_comparison: no maps at $maps_dir (set RBFNAV_SHARED_MAPS_DIR)" >&2; exit 1; }
mkdir -p "$out"
sets=()
for kv in ${SET-}; do sets+=(--set "$kv"); done
doc=${DOC-docs/learning_results.md}
run() {  # folder map epochs
  local folder=$1 map=$2 epochs=$3
  for s in $seeds; do
    local f="$out/$map-seed$s.json"
    [ -s "$f" ] && continue
    echo "baseline_comparison: $preset $map seed $s" >&2
    "$build/apps/rbfnav" bench-map --map "$maps_dir/$folder/$map.map" --scen "$maps_dir/$folder/$map.map.scen" \
      --goals 3 --epochs "$epochs" --starts 20 --seed "$s" --preset "$preset" "${sets[@]}" ${FLAGS-} --quiet --out "$f" >/dev/null
  done
}
for m in ${MAPS-lak303d Berlin_0_256 maze512-32-9}; do
  case $m in lak303d) e=200 ;; *) e=500 ;; esac
  run movingai "$m" "$e"
done
for m in ${UNTUNED-den312d maze512-4-6 random512-40-5 32room_000}; do
  run movingai-untuned "$m" 500
done
[ -z "$doc" ] || python3 scripts/baseline_table.py "${OUT:-runs/baseline-comparison}" --doc="$doc"
