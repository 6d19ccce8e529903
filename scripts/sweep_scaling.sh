#!/usr/bin/env bash
# Sweep scaling: runs per second with 1 thread, 2 threads, and 2 MPI ranks
# of 1 thread each (same 16-run sweep: env3, paper preset, 100 epochs,
# seeds 1-16), parallel efficiency against 1 thread; then the peak memory of
# a 64-run sweep on Boston_0_1024 (10^6 neurons; 2 epochs each), whose runs
# share one network structure. Prints Markdown. Needs a build with
# RBFNAV_WITH_MPI=ON for the MPI row.
# Usage: scripts/sweep_scaling.sh [BUILD_DIR]   (about 5 minutes)
set -euo pipefail
build=${1:-build}
bin="$build/apps/rbfnav"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
maps=${RBFNAV_SHARED_MAPS_DIR:-$(cd "$(dirname "$0")/../.." && pwd)/shared/maps}
sweep=(sweep --map env3 --preset paper --epochs 100 --seeds 1-16 --quiet)
wall() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null; t1=$(date +%s.%N); echo "$t1 - $t0" | bc -l; }
root=""
[ "$(id -u)" -eq 0 ] && root="--allow-run-as-root"
t1=$(wall "$bin" "${sweep[@]}" --threads 1 --out "$tmp/t1")
t2=$(wall "$bin" "${sweep[@]}" --threads 2 --out "$tmp/t2")
echo "| sweep (16 runs) | wall s | runs/s | efficiency | summary.csv as 1 thread |"
echo "|---|---|---|---|---|"
row() { printf "| %s | %.2f | %.2f | %.2f | %s |\n" "$1" "$2" "$(echo "16 / $2" | bc -l)" "$(echo "$t1 / ($2 * $3)" | bc -l)" "$4"; }
same() { cmp -s "$tmp/t1/summary.csv" "$1/summary.csv" && echo "identical" || echo "DIFFERENT"; }
row "1 thread" "$t1" 1 "-"
row "2 threads" "$t2" 2 "$(same "$tmp/t2")"
if command -v mpirun >/dev/null; then
  tm=$(wall mpirun -n 2 --oversubscribe $root "$bin" "${sweep[@]}" --threads 1 --out "$tmp/mpi")
  row "2 MPI ranks x 1 thread" "$tm" 2 "$(same "$tmp/mpi")"
fi
if [ -f "$maps/movingai/Boston_0_1024.map" ]; then
  /usr/bin/time -f "%M" -o "$tmp/rss" "$bin" sweep --map "$maps/movingai/Boston_0_1024.map" --epochs 2 \
    --seeds 1-64 --threads 2 --quiet --set eval.starts=5 --set output.value_grid_points=11 --out "$tmp/boston" >/dev/null
  echo
  echo "64 runs on Boston_0_1024 (1,050,626 neurons), 2 threads: peak RSS $(awk '{printf "%.0f", $1/1024}' "$tmp/rss") MiB."
fi
