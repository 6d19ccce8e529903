#!/usr/bin/env bash
# Issue 7's comparison, as far as it goes: for each map, an rbfnav sweep of
# the default preset against each learning option, then a Markdown table
# (greedy success over 100 starts, path ratio against the any-angle
# shortest path, reflexes, learning steps per second), mean and 95%
# half-width across seeds; each sweep's learning_curves.png is copied to
# docs/figures/.
#   usage: scripts/learning_report.sh [BUILD_DIR]
#   env:   MAPS="lak303d ..."  SEEDS=1-3  EPOCHS=200  THREADS=(all cores)
#          GRID="learner.planning_sweeps=0,1,3"   (one --grid axis)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bin="$build/apps/rbfnav"
maps=${MAPS:-lak303d}
seeds=${SEEDS:-1-3}
epochs=${EPOCHS:-200}
grid=${GRID:-learner.planning_sweeps=0,1,3}
threads=${THREADS:-$(nproc)}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p docs/figures
for map in $maps; do
  "$bin" sweep --map "$map" --epochs "$epochs" --seeds "$seeds" --grid "$grid" --threads "$threads" \
    --quiet --out "$tmp/$map" >/dev/null
  cp "$tmp/$map/learning_curves.png" "docs/figures/learning_${map}.png"  # not committed: large
  python3 - "$tmp/$map" "$map" "$epochs" "$seeds" <<'PY'
import csv, json, os, sys
d, name, epochs, seeds = sys.argv[1:5]
final = json.load(open(os.path.join(d, "final.json")))
print(f"\n{name}, {epochs} epochs, seeds {seeds}:\n")
print("| options | success | path ratio | reflexes | learning steps/s |")
print("|---|---|---|---|---|")
for c in final["combinations"]:
    runs = sorted(r for r in os.listdir(os.path.join(d, "runs")) if r.startswith("c%03d-" % c["combination"]))
    rates = []
    for r in runs:
        m = list(csv.DictReader(open(os.path.join(d, "runs", r, "metrics.csv"))))
        t = list(csv.DictReader(open(os.path.join(d, "runs", r, "timing.csv"))))
        rates.append(sum(int(x["learning_steps"]) for x in m) / sum(float(x["seconds"]) for x in t))
    rates.sort()
    f = lambda k: "%.3f ± %.3f" % (c[k]["mean"], c[k]["ci95"])
    label = ", ".join(f"{k}={v}" for k, v in c["parameters"].items()) or "default"
    print(f"| {label} | {f('success_rate')} | {f('mean_path_ratio')} | "
          f"{c['mean_reflexes']['mean']:.1f} | {rates[len(rates) // 2]:,.0f} |")
PY
done
