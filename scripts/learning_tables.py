#!/usr/bin/env python3
"""Tables of issue 7's comparison from the sweep folders scripts/learning_report.sh
writes (OUT/<map>-presets, OUT/<map>-paper+<option>, OUT/<map>-default-graph,
OUT/env1-default-<epochs>), as Markdown on stdout.

Per variant and map, over every run (seeds x targets):
  success      greedy success rate (eval.json, 100 starts per run): mean over
               seeds of each seed's mean over targets, and the 95% half-width
               across seeds (Student t);
  path ratio   path / any-angle shortest path, mean over runs with successes;
  straight     path / straight line, the same way (env1's target);
  reflexes     per evaluation rollout, mean over runs;
  epochs to 95%  first epoch whose trailing 10 epochs reached the target at
               least 95% of the time (training epochs), median over runs;
               "never" if more than half the runs never got there;
  steps/s      learning steps per second of training, median over runs
               (runs shared the cores with one another).
The cost table (OUT/<map>-cost: the paper and default presets on COST_SEEDS,
one run at a time on one thread) gives each preset's learning steps per
second, median over its runs, and the default preset's time per learning
step against the paper preset's (issue 7's target: at most 3x), with the
training seconds of a whole run (the default preset learns in fewer steps).
Each sweep is read from its folder OUT/<sweep>, or else from its condensed
figures DATA/<sweep>.json (scripts/learning_data.py; the comparison's are
committed in docs/learning_data/).
usage: learning_tables.py OUT [DATA]
"""
import math
import os
import statistics
import sys

import learning_data

T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
       10: 2.228, 15: 2.131, 20: 2.086, 30: 2.042}


def t95(df):
    if df <= 0:
        return float("nan")
    keys = sorted(k for k in T95 if k <= df)
    return T95[keys[-1]] if df <= 30 else 1.96


def load_runs(out, data, name):
    """Every finished run of sweep NAME, from its folder OUT/NAME, or else from
    its condensed figures DATA/NAME.json (scripts/learning_data.py): a list of
    (parameters, seed, eval, reached per epoch, learning steps, seconds);
    None if neither is there."""
    folder = os.path.join(out, name)
    if os.path.isfile(os.path.join(folder, "final.json")):
        condensed = learning_data.condense(folder)
    elif data and os.path.isfile(os.path.join(data, name + ".json")):
        condensed = learning_data.read_json(os.path.join(data, name + ".json"))
    else:
        return None
    return [(r["parameters"], r["seed"], r["eval"], [c == "1" for c in r["reached"]], r["learning_steps"],
             r["seconds"]) for r in condensed["runs"]]


def epochs_to_95(reached, window=10):
    for e in range(window - 1, len(reached)):
        if sum(reached[e - window + 1:e + 1]) >= 0.95 * window:
            return e + 1
    return None


def summarize(runs):
    by_seed = {}
    for _, seed, ev, _, _, _ in runs:
        by_seed.setdefault(seed, []).append(ev["success_rate"])
    per_seed = [statistics.mean(v) for v in by_seed.values()]
    mean = statistics.mean(per_seed)
    half = t95(len(per_seed) - 1) * statistics.stdev(per_seed) / math.sqrt(len(per_seed)) if len(per_seed) > 1 else float("nan")
    ok = [ev for _, _, ev, _, _, _ in runs if ev["success_rate"] > 0]
    e95 = [epochs_to_95(reached) for _, _, _, reached, _, _ in runs]
    reached = sorted(e for e in e95 if e is not None)
    if len(reached) * 2 < len(e95):
        e95_text = "never"
    else:
        # The median, the runs that never got there last; with exactly half
        # of them never there, the last epoch the other half reached.
        n = len(e95)
        upper = reached[n // 2] if n // 2 < len(reached) else None
        if n % 2 == 1:
            middle = upper
        else:
            middle = reached[n // 2 - 1] if upper is None else (reached[n // 2 - 1] + upper) / 2
        e95_text = "%d" % middle
    rates = [steps / s for _, _, _, _, steps, s in runs if s > 0]
    return {
        "runs": len(runs),
        "seeds": len(per_seed),
        "success": mean,
        "half": half,
        "path_ratio": statistics.mean(ev["mean_path_ratio"] for ev in ok) if ok else float("nan"),
        "straight": statistics.mean(ev["mean_straight_ratio"] for ev in ok) if ok else float("nan"),
        "reflexes": statistics.mean(ev["mean_reflexes"] for _, _, ev, _, _, _ in runs),
        "e95": e95_text,
        "rate": statistics.median(rates) if rates else float("nan"),
    }


def ratio(x):
    return "-" if math.isnan(x) else "%.3f" % x  # no successful rollout: no ratio


def row(label, s):
    half = "" if math.isnan(s["half"]) else " ± %.3f" % s["half"]
    return "| %s | %d x %d | %.3f%s | %s | %s | %.2f | %s | %s |" % (
        label, s["seeds"], s["runs"] // max(s["seeds"], 1), s["success"], half, ratio(s["path_ratio"]),
        ratio(s["straight"]), s["reflexes"], s["e95"], format(round(s["rate"]), ","))


HEADER = ("| variant | seeds x targets | success | path ratio | path / straight | reflexes | "
          "epochs to 95% | learning steps/s |\n|---|---|---|---|---|---|---|---|")

OPTIONS = [
    ("init", "paper + optimistic initial values"),
    ("reachable", "paper + reachable candidates"),
    ("gradient", "paper + gradient update"),
    ("gamma", "paper + gamma 0.99"),
    ("traces", "paper + replacing traces, lambda 0.9"),
    ("graph", "paper + graph planning (lattice 0.5)"),
    ("curriculum", "paper + reverse curriculum"),
    ("dyna", "paper + 1 Dyna sweep per epoch"),
]


def cost_table(out, data, maps):
    rows = []
    for m in maps:
        runs = load_runs(out, data, m + "-cost")
        if runs is None:
            continue
        by_preset = {}
        for params, _, _, _, steps, seconds in runs:
            by_preset.setdefault(params.get("preset"), []).append((steps / seconds, seconds))
        if "paper" not in by_preset or "default" not in by_preset:
            continue
        rate = {k: statistics.median(r for r, _ in v) for k, v in by_preset.items()}
        secs = {k: statistics.median(t for _, t in v) for k, v in by_preset.items()}
        rows.append("| %s | %d | %s | %s | %.2fx | %.2f s | %.2f s |" % (
            m, len(by_preset["default"]), format(round(rate["paper"]), ","), format(round(rate["default"]), ","),
            rate["paper"] / rate["default"], secs["paper"], secs["default"]))
    if not rows:
        return
    print("## What the default preset costs per learning step\n")
    print("One run at a time, one thread (OUT/<map>-cost); medians over runs.\n")
    print("| map | runs per preset | paper: learning steps/s | default: learning steps/s | "
          "default's time per step / paper's | paper: training s per run | default: training s per run |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print(r)
    print()


MAPS = ["env1", "env2", "env3", "arena", "lak303d", "Berlin_0_256", "maze512-32-9"]


def map_section(out, data, m):
    """The map's table, from whichever of its sweeps are there; False if none is."""
    sweeps = [("presets", None)] + [("paper+" + key, label) for key, label in OPTIONS] + [
        ("default-graph", "default without graph planning (lattice 1)")]
    found = {suffix: load_runs(out, data, "%s-%s" % (m, suffix)) for suffix, _ in sweeps}
    found = {k: v for k, v in found.items() if v}
    if not found:
        return False
    epochs = len(next(iter(found.values()))[0][3])
    print("## %s, %d epochs\n" % (m, epochs))
    print(HEADER)
    by_preset = {}
    for r in found.get("presets", []):
        by_preset.setdefault(r[0].get("preset", "default"), []).append(r)
    if "paper" in by_preset:
        print(row("paper preset", summarize(by_preset["paper"])))
    for suffix, label in sweeps[1:]:
        if suffix in found:
            print(row(label, summarize(found[suffix])))
    if "default" in by_preset:
        print(row("**default preset**", summarize(by_preset["default"])))
    if m == "env1":
        for e in (100, 200):
            runs = load_runs(out, data, "env1-default-%d" % e)
            if runs:
                print(row("default preset, %d epochs" % e, summarize(runs)))
    print("\n![learning curves on %s](figures/learning_%s.png)\n" % (m, m))
    return True


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: learning_tables.py OUT [DATA]")
    out = sys.argv[1]
    data = sys.argv[2] if len(sys.argv) == 3 else None
    print("<!-- written by scripts/learning_report.sh (scripts/learning_tables.py): do not edit -->")
    print("# Learning on real maps: the measured comparison\n")
    print(__doc__.split("usage:")[0].strip() + "\n")
    cost_table(out, data, MAPS)
    for m in MAPS:
        map_section(out, data, m)


if __name__ == "__main__":
    main()
