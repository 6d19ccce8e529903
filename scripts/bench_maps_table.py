#!/usr/bin/env python3
"""Markdown table of the bench-map JSON files in a folder (scripts/bench_maps.sh)."""
import json
import pathlib
import sys

order = ["arena", "lak303d", "Berlin_0_256", "random512-10-0", "maze512-32-9", "Boston_0_1024",
         "tb3_sandbox", "depot", "warehouse"]
folder = pathlib.Path(sys.argv[1])
print("| map | cells (w x h, cell) | free cells | neurons | load s | world MiB | network MiB | peak RSS MiB "
      "| RL success | RL path ratio (worst) | RL train s | learning steps/s | PF success | PF path ratio |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for name in order:
    f = folder / f"{name}.json"
    if not f.exists():
        continue
    j = json.loads(f.read_text())
    rss = folder / f"{name}.rss"
    rss_mib = int(rss.read_text().split()[-1]) / 1024 if rss.exists() else float("nan")
    pf = j["potential_field"]
    print(f"| {name} | {j['width']} x {j['height']}, {j['cell_size']:g} | {j['free_cells']} | {j['neurons']} "
          f"| {j['load_seconds']:.3f} | {j['world_bytes'] / 2**20:.1f} | {j['network_bytes'] / 2**20:.1f} "
          f"| {rss_mib:.0f} | {j['success_rate']:.2f} | {j['mean_path_ratio']:.3f} ({j['worst_path_ratio']:.2f}) "
          f"| {j['train_seconds']:.1f} | {j['learning_steps_per_second']:.0f} | {pf['success_rate']:.2f} "
          f"| {pf['mean_path_ratio']:.3f} |")

pruned = [n for n in order if (folder / f"{n}-pruned.json").exists() and (folder / f"{n}.json").exists()]
if pruned:
    print()
    print("With `--set network.prune_deep_obstacles=true` (neurons deeper than R + cutoff inside obstacles left out):")
    print()
    print("| map | neurons | network MiB | learning steps/s | same success and path ratio |")
    print("|---|---|---|---|---|")
    for name in pruned:
        a = json.loads((folder / f"{name}.json").read_text())
        b = json.loads((folder / f"{name}-pruned.json").read_text())
        same = all(a[k] == b[k] for k in ("success_rate", "mean_path_ratio", "worst_path_ratio", "mean_reflexes"))
        print(f"| {name} | {a['neurons']} -> {b['neurons']} | {a['network_bytes'] / 2**20:.2f} -> "
              f"{b['network_bytes'] / 2**20:.2f} | {a['learning_steps_per_second']:.0f} -> "
              f"{b['learning_steps_per_second']:.0f} | {'yes, bit for bit' if same else 'NO'} |")
