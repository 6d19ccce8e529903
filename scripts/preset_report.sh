#!/usr/bin/env bash
# The presets on the paper's three environments, after the paper's epoch
# counts (env1 50, env2 100, env3 500): per (map, preset), the mean over
# seeds of the greedy success rate (100 seeded starts, the eval budget), the
# path length over the straight line and the path ratio against the any-angle
# shortest path (successful rollouts), the reflexes per
# rollout and the training time. Prints a Markdown table. The path ratio is
# averaged over the seeds with at least one successful rollout.
#   usage: scripts/preset_report.sh [BUILD_DIR] [SEEDS...]   (default: build 1 2 3)
#   extra parameters for every run: RBFNAV_SETS="key=value key=value"
set -euo pipefail
build=${1:-build}
shift || true
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(1 2 3)
bin="$build/apps/rbfnav"
presets=${PRESETS:-"default paper"}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sets=()
for s in ${RBFNAV_SETS:-}; do sets+=(--set "$s"); done
field() { grep -o "\"$1\": [-0-9.e+]*" "$2" | head -1 | awk '{print $2}'; }
echo "| map | epochs | preset | success rate (per seed) | mean success | path / straight line | path ratio (shortest) | reflexes per rollout | training s (mean) |"
echo "|---|---|---|---|---|---|---|---|---|"
for spec in env1:50 env2:100 env3:500; do
  map=${spec%%:*}
  epochs=${spec##*:}
  for preset in $presets; do
    per_seed=""
    rows="$tmp/rows"
    : >"$rows"
    for seed in "${seeds[@]}"; do
      out="$tmp/$map-$preset-$seed"
      line=$("$bin" train --quiet --map "$map" --preset "$preset" --epochs "$epochs" --seed "$seed" \
        --out "$out" ${sets[@]+"${sets[@]}"} | head -1)
      secs=$(echo "$line" | sed -E 's/.* in ([0-9.]+) s;.*/\1/')
      "$bin" eval --model "$out" >"$out/eval.json"
      sr=$(field success_rate "$out/eval.json")
      echo "$sr $(field mean_straight_ratio "$out/eval.json") $(field mean_reflexes "$out/eval.json") $secs $(field mean_path_ratio "$out/eval.json")" >>"$rows"
      per_seed="$per_seed${per_seed:+, }$sr"
      rm -rf "$out"
    done
    awk -v map="$map" -v ep="$epochs" -v preset="$preset" -v per="$per_seed" '
      { s += $1; f += $3; t += $4; n++; if ($1 > 0) { r += $2; q += $5; m++ } }
      END { ratio = m > 0 ? sprintf("%.3f", r/m) : "-"; pr = m > 0 ? sprintf("%.3f", q/m) : "-"
            printf "| %s | %s | %s | %s | %.3f | %s | %s | %.2f | %.2f |\n", map, ep, preset, per, s/n, ratio, pr, f/n, t/n }' "$rows"
  done
done
