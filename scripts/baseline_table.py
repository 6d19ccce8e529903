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


HEADER = """<!-- written by scripts/baseline_comparison.sh (scripts/baseline_table.py): do not edit -->

# Learning on real maps, against D* Lite

`rbfnav bench-map` runs (scripts/baseline_comparison.sh): per run (one
seed), 3 goals of the map's scenario file as targets; per target, the
learner trains for the epochs given from a fresh network, then 20 seeded
starts joined to the target are scored (success within 4 x the shortest
path + 10 R; path ratio = path / (any-angle shortest path - target
radius), over successful rollouts) for the learned greedy policy, the
potential field, and D* Lite on the same range sensor (first traversal:
knowing nothing; mapped: after driving as many training starts as the
learner's epochs). Figures are means over runs of each run's pooled
figure, with the range across runs.

Columns: reflexes per evaluation rollout (learned policy); failures
unsensed: of the learned policy's failed rollouts (all runs), how many
started in lattice cells training never sensed (`mapping` only); train distance:
map units the learner drove over training against those D* Lite drove over
its training starts; decisions/s: the learned policy's greedy decisions per
second in evaluation against D* Lite's (mapped) decisions with their
repairs, each evaluation including, for D* Lite, a copy of its mapped
robot per rollout; learning steps/s: training, with two or three runs
sharing the machine's 2 cores (not a clean timing: bench/RESULTS.md has
those). Settings were chosen on lak303d, Berlin_0_256, maze512-32-9 and the
shipped maps; the untuned maps (../shared/maps/movingai-untuned/) were run
after, with the same settings, and are reported apart. One defect was found
on an untuned map and fixed (den312d, where robots stalled 1.2 units from a
target in a corner: V's peak sat off the target, and the robot had no step
into it; `learner.target_candidate` and the planner's discounted target
step, README "Graph planning"): no setting was chosen there, but the untuned
figures since are not from maps never looked at.

What the learned policy cannot do that D* Lite mapped does: keep sensing.
The evaluation is greedy on the frozen V, with the reflex only. Where a
start lies in space training never sensed ("failures unsensed"), V there is
still the optimistic free-space value and the robot meets walls it never
mapped. In sensed space two defects held trained robots at local maxima of
V, both mended in the last plan after the last epoch
(`Learner::finish_training`): cells mapped after the learning's last plan
held online values (lak303d seed 1, a dead-end pocket whose V peaked above
its mouth's; fixed by that one more plan); and the learning plan's frontier
optimism, which sends a learning robot to explore, drew the trained one to
unknown cells inside walls whose face rays had crossed but not ended on, and
held it there (found on 32room_000, an untuned map: 51 of its 72 failures
started in sensed space). The mapping preset's last plan therefore exploits
(`learner.exploit_final_plan`): no step onto unknown cells, and the cells
around the known ways at the lowest value beside them. It was chosen on
lak303d and Berlin_0_256 (success 0.980 -> 0.998, 0.997 -> 1.000; path
ratio 1.100 -> 1.027, 1.105 -> 1.014) before the untuned maps were run
again with it; like den312d's defect above, it was found on an untuned map,
so those figures are not from maps never looked at. D* Lite resolves both
by sensing at run time.
"""


def main(root, doc=None):
    lines = [HEADER] if doc else []
    emit = lines.append if doc else print
    tables(root, emit)
    if doc:
        tmp = doc + ".tmp"
        with open(tmp, "w") as f:
            f.write("\n".join(lines) + "\n")
        os.replace(tmp, doc)


def unsensed(rs):
    """Of the learned policy's failed rollouts, how many started in cells
    training never sensed (graph planning only; '-' where a run lacks it)."""
    if not all("unsensed_starts" in r for r in rs):
        return "-"
    starts = sum(len(r["targets"]) * r["starts_per_target"] for r in rs)
    failed = sum(round((1 - r["success_rate"]) * len(r["targets"]) * r["starts_per_target"]) for r in rs)
    failed_unsensed = sum(r["unsensed_starts"] - r["unsensed_successes"] for r in rs)
    return f"{failed_unsensed} of {failed}" if failed else "0 of 0"


def tables(root, emit):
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
            emit(f"\n**`{preset}` preset, {'maps the settings were chosen on' if tuned else 'untuned maps'}** "
                  f"(seeds x 3 targets x 20 starts)\n")
            emit("| map | epochs | runs | success | path ratio | reflexes | failures unsensed | D* Lite first: success "
                  "| path ratio | D* Lite mapped: success | path ratio | potential field: success "
                  "| train distance RL / D* Lite | decisions/s RL / D* Lite mapped | learning steps/s |")
            emit("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
            for n in sorted(names):
                rs = runs[n]
                # Runs with --no-baselines have no D* Lite or potential field: their columns
                # are over the runs that have them ("-" where none has).
                bl = [r for r in rs if "dstar_lite" in r]
                d1 = [r["dstar_lite"]["first_traversal"] for r in bl]
                d2 = [r["dstar_lite"]["after_training"] for r in bl]
                if bl:
                    dist = f"{mean([r['train_distance'] for r in bl]) / mean([r['dstar_lite']['train_distance'] for r in bl]):.1f}x"
                    dps = f"{mean([r['eval_decisions_per_second'] for r in bl]) / mean([x['eval_decisions_per_second'] for x in d2]):.1f}x"
                    pf = fmt(mean([r['potential_field']['success_rate'] for r in bl]), 2)
                else:
                    dist = dps = pf = "-"
                emit(f"| {n} | {rs[0]['epochs']} | {len(rs)} | {span([r['success_rate'] for r in rs])} "
                      f"| {fmt(mean([r['mean_path_ratio'] for r in rs]))} | {fmt(mean([r['mean_reflexes'] for r in rs]), 1)} "
                      f"| {unsensed(rs)} "
                      f"| {span([x['success_rate'] for x in d1])} | {fmt(mean([x['mean_path_ratio'] for x in d1]))} "
                      f"| {span([x['success_rate'] for x in d2])} | {fmt(mean([x['mean_path_ratio'] for x in d2]))} "
                      f"| {pf} | {dist} | {dps} | {mean([r['learning_steps_per_second'] for r in rs]):,.0f} |")

if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--doc=")]
    docs = [a[len("--doc="):] for a in sys.argv[1:] if a.startswith("--doc=")]
    main(args[0] if args else "runs/baseline-comparison", docs[0] if docs else None)
