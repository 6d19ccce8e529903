#!/usr/bin/env bash
# Runs `rbfnav bench-map` on every shipped benchmark map (MovingAI with its
# scenario file, ROS with sampled targets): 2 targets, 100 epochs, 20 starts,
# default parameters, one core each, one after the other. Writes the JSON of
# each and the table bench/RESULTS.md quotes.
# Usage: scripts/bench_maps.sh [BUILD_DIR] [OUT_DIR]   (about 12 minutes)
set -euo pipefail
build=${1:-build}
out=${2:-runs/bench-maps}
maps=${RBFNAV_SHARED_MAPS_DIR:-$(cd "$(dirname "$0")/../.." && pwd)/shared/maps}
[ -d "$maps" ] || { echo "bench_maps: no benchmark maps at $maps (set RBFNAV_SHARED_MAPS_DIR)" >&2; exit 1; }
mkdir -p "$out"
for m in arena lak303d Berlin_0_256 random512-10-0 maze512-32-9 Boston_0_1024; do
  echo "bench_maps: $m" >&2
  /usr/bin/time -f "%M" -o "$out/$m.rss" "$build/apps/rbfnav" bench-map --map "$maps/movingai/$m.map" \
    --scen "$maps/movingai/$m.map.scen" --goals 2 --epochs 100 --starts 20 --quiet --out "$out/$m.json" >/dev/null
done
for m in tb3_sandbox depot warehouse; do
  echo "bench_maps: $m" >&2
  /usr/bin/time -f "%M" -o "$out/$m.rss" "$build/apps/rbfnav" bench-map --map "$maps/ros/$m.yaml" \
    --goals 2 --epochs 100 --starts 20 --quiet --out "$out/$m.json" >/dev/null
done
# Pruning neurons deep inside obstacles: same results, less memory.
for m in lak303d Boston_0_1024; do
  /usr/bin/time -f "%M" -o "$out/$m-pruned.rss" "$build/apps/rbfnav" bench-map --map "$maps/movingai/$m.map" \
    --scen "$maps/movingai/$m.map.scen" --goals 2 --epochs 100 --starts 20 --quiet \
    --set network.prune_deep_obstacles=true --out "$out/$m-pruned.json" >/dev/null
done
/usr/bin/time -f "%M" -o "$out/warehouse-pruned.rss" "$build/apps/rbfnav" bench-map --map "$maps/ros/warehouse.yaml" \
  --goals 2 --epochs 100 --starts 20 --quiet --set network.prune_deep_obstacles=true \
  --out "$out/warehouse-pruned.json" >/dev/null
python3 "$(dirname "$0")/bench_maps_table.py" "$out"
