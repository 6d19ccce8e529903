#!/usr/bin/env python3
"""Tables of scripts/baseline_comparison.sh's runs: per preset and map, the
learned policy against D* Lite (first traversal, and after driving as many
training starts as the learner's epochs) and the potential field. Figures
are means over the runs (seeds) of each run's pooled figure over its 3
targets x 20 starts, with the spread across seeds (min-max); path ratios
over successful rollouts (null where a run had none)."""
import glob
import json
import os
import sys

UNTUNED = {"den312d", "maze512-4-6", "random512-40-5", "32room_000"}


def mean(v):
    v = [x for x in v if x is not None]
    return sum(v) / len(v) if v else None


def fmt(x, d=3):
    return "-" if x is None else f"{x:.{d}f}"


def span(v, d=2):
    v = [x for x in v if x is not None]
    return f"{fmt(mean(v), d)} ({fmt(min(v), d)}-{fmt(max(v), d)})" if v else "-"


def main(root):
    for preset in sorted(os.listdir(root)):
        runs = {}
        for f in sorted(glob.glob(os.path.join(root, preset, "*.json"))):
            j = json.load(open(f))
            name = os.path.basename(j["map"]).removesuffix(".map")
            runs.setdefault(name, []).append(j)
        for tuned in (True, False):
            names = [n for n in runs if (n not in UNTUNED) == tuned]
            if not names:
                continue
            print(f"\n**`{preset}` preset, {'maps the settings were chosen on' if tuned else 'untuned maps'}** "
                  f"(seeds x 3 targets x 20 starts)\n")
            print("| map | epochs | runs | success | path ratio | reflexes | D* Lite first: success | path ratio "
                  "| D* Lite mapped: success | path ratio | potential field: success | train distance RL / D* Lite "
                  "| decisions/s RL / D* Lite mapped | learning steps/s |")
            print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
            for n in sorted(names):
                rs = runs[n]
                d1 = [r["dstar_lite"]["first_traversal"] for r in rs]
                d2 = [r["dstar_lite"]["after_training"] for r in rs]
                dist = mean([r["train_distance"] for r in rs]) / mean([r["dstar_lite"]["train_distance"] for r in rs])
                dps = mean([r["eval_decisions_per_second"] for r in rs]) / mean(
                    [x["eval_decisions_per_second"] for x in d2])
                print(f"| {n} | {rs[0]['epochs']} | {len(rs)} | {span([r['success_rate'] for r in rs])} "
                      f"| {fmt(mean([r['mean_path_ratio'] for r in rs]))} | {fmt(mean([r['mean_reflexes'] for r in rs]), 1)} "
                      f"| {span([x['success_rate'] for x in d1])} | {fmt(mean([x['mean_path_ratio'] for x in d1]))} "
                      f"| {span([x['success_rate'] for x in d2])} | {fmt(mean([x['mean_path_ratio'] for x in d2]))} "
                      f"| {fmt(mean([r['potential_field']['success_rate'] for r in rs]), 2)} "
                      f"| {dist:.1f}x | {dps:.1f}x | {mean([r['learning_steps_per_second'] for r in rs]):,.0f} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "runs/baseline-comparison")
