#!/usr/bin/env python3
"""Issue 22's comparison from the condensed sweeps of scripts/replay_report.sh
(DATA/<map>-rp-<variant>.json, scripts/learning_data.py): per map, a table of
the variants and a figure of their learning curves (FIGURES/replay_<map>.png),
as Markdown on stdout.

Per variant and map, over every run (seeds x targets):
  success        greedy success rate of the evaluation (eval.json): mean over
                 seeds of each seed's mean over targets, +- the 95% half-width
                 across seeds (Student t);
  path ratio     path / any-angle shortest path, mean over runs with successes;
  reflexes       per evaluation rollout, mean over runs;
  epochs to 95%  first epoch whose trailing 10 training epochs reached the
                 target at least 95% of the time, median over runs ("never"
                 if more than half never got there);
  learning steps/s, backups/s  over the whole training (replay's phases
                 included), median over runs; backups: replay's, 0 without;
  train s        training seconds of a run, median (the runs shared the
                 machine's cores with one another: not a clean timing).
The curves: learning steps per training epoch (the time the robot takes to
get to the target from a random start, or to the epoch's cap: the paper's
own learning curve), trailing mean over 10 epochs, median over runs,
against the epoch and against the run's own cumulative training seconds
(on a common grid of seconds, from when every run has finished its first
epoch; a run holds its last value after it ended).
usage: replay_tables.py DATA FIGURES
"""
import json
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import learning_tables  # noqa: E402  (summarize)

UNTUNED = {"den312d", "maze512-4-6", "random512-40-5", "32room_000"}
MAPS = ["env1", "env2", "env3", "arena", "lak303d", "Berlin_0_256", "maze512-32-9",
        "den312d", "maze512-4-6", "random512-40-5", "32room_000"]


def split_best(v):
    """(the variant without its "+best", whether it had one)"""
    return (v[:-len("+best")], True) if v.endswith("+best") else (v, False)


def label(v):
    base, best = split_best(v)
    if best:
        return label(base) + ", best target of the cell"
    if v == "paper":
        return "paper preset"
    if v == "mf1":
        return "model-free, init_detour 1 (the preset before)"
    if v == "mf":
        return "**model-free preset** (init_detour 2)"
    if v == "mapping":
        return "mapping preset (plans on the map its sensor builds: not model-free)"
    if v.startswith("uniform"):
        return "model-free + uniform replay, budget " + v[len("uniform"):]
    if v.startswith("prioritized"):
        return "model-free + prioritized replay, budget " + v[len("prioritized"):]
    if v.startswith("batched"):
        budget, _, batch = v[len("batched"):].partition("-")
        return f"model-free + prioritized replay in batches of {batch or 256}, budget {budget}"
    return v


def order(v):
    base, best = split_best(v)
    if best:
        return (*order(base), 1)
    for i, p in enumerate(["paper", "mf1", "mf", "uniform", "prioritized", "batched", "mapping"]):
        if v == p or (p in ("uniform", "prioritized", "batched") and v.startswith(p)):
            digits = v[len(p):].split("-")
            return (i, *[int(d) if d.isdigit() else 0 for d in digits])
    return (9, 0)


def summarize(runs):
    """learning_tables.summarize's figures (success and its band, path ratio,
    reflexes, epochs to 95%, learning steps/s) of these condensed runs, with
    replay's backups per second and the median training seconds."""
    s = learning_tables.summarize([(r["parameters"], r["seed"], r["eval"], [c == "1" for c in r["reached"]],
                                    r["learning_steps"], r["seconds"]) for r in runs])
    timed = [r for r in runs if r["seconds"] > 0]
    s["backups"] = statistics.median(r.get("replay_backups", 0) / r["seconds"] for r in timed) if timed else float("nan")
    s["seconds"] = statistics.median(r["seconds"] for r in runs)
    return s


def trailing(values, window=10):
    out, total = [], 0
    for i, c in enumerate(values):
        total += c
        if i >= window:
            total -= values[i - window]
        out.append(total / min(i + 1, window))
    return out


def figure(m, variants, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 5))
    # One colour per variant without its target rule (tab20: distinct for up
    # to 20), dashed with best targets.
    bases = sorted({split_best(v)[0] for v in variants}, key=order)
    for v in variants:
        runs = variants[v]
        base, best = split_best(v)
        style = {"color": plt.cm.tab20(bases.index(base) * 2 % 20), "linestyle": "--" if best else "-"}
        curves = [trailing(r["epoch_learning_steps"]) for r in runs]
        epochs = min(len(c) for c in curves)
        mean = [statistics.median(c[e] for c in curves) for e in range(epochs)]
        a.plot(range(1, epochs + 1), mean, label=label(v).replace("**", ""), **style)
        # Against each run's cumulative seconds, on a log grid shared by the runs.
        times = []
        for r in runs:
            t, acc = [], 0.0
            for s in r["epoch_seconds"]:
                acc += s
                t.append(acc)
            times.append(t)
        lo = max(max(t[0] for t in times), 1e-4)  # from when every run has a first epoch (no survivor bias)
        hi = max(t[-1] for t in times)
        grid = [lo * (hi / lo) ** (k / 199) for k in range(200)] if hi > lo else [lo]
        ys = []
        for g in grid:
            vals = []
            for t, c in zip(times, curves):
                i = 0
                while i + 1 < len(t) and t[i + 1] <= g:
                    i += 1
                vals.append(c[i])
            ys.append(statistics.median(vals))
        b.plot(grid, ys, **style)
    a.set_xlabel("epoch")
    a.set_ylabel("learning steps per epoch (trailing 10, median of runs)")
    b.set_xlabel("training seconds (each run's own clock)")
    b.set_xscale("log")
    for ax in (a, b):
        ax.set_yscale("log")
        ax.grid(alpha=0.3)
    fig.legend(*a.get_legend_handles_labels(), fontsize=7, loc="lower center", ncol=3, frameon=False)
    fig.suptitle(m)
    fig.tight_layout(rect=(0, 0.17, 1, 1))
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=90)
    plt.close(fig)
    os.replace(tmp, path)


def fmt(x, d=3):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else "%.*f" % (d, x)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: replay_tables.py DATA FIGURES")
    data, figures = sys.argv[1], sys.argv[2]
    sweeps = {}
    for f in sorted(os.listdir(data)):
        if f.endswith(".json") and "-rp-" in f:
            m, v = f[:-len(".json")].split("-rp-")
            sweeps.setdefault(m, {})[v] = json.load(open(os.path.join(data, f)))["runs"]
    print("<!-- written by scripts/replay_report.sh (scripts/replay_tables.py): do not edit -->")
    print("# Learning from the robot's own transitions: the comparison (issue 22)\n")
    print(__doc__.split("usage:")[0].strip() + "\n")
    for m in [x for x in MAPS if x in sweeps] + sorted(x for x in sweeps if x not in MAPS):
        variants = {v: sweeps[m][v] for v in sorted(sweeps[m], key=order)}
        epochs = len(next(iter(variants.values()))[0]["reached"])
        print("## %s, %d epochs%s\n" % (m, epochs, " (untuned)" if m in UNTUNED else ""))
        print("| variant | seeds x targets | success | path ratio | reflexes | epochs to 95% | learning steps/s "
              "| backups/s | train s |")
        print("|---|---|---|---|---|---|---|---|---|")
        for v, runs in variants.items():
            s = summarize(runs)
            half = "" if math.isnan(s["half"]) else " ± %.3f" % s["half"]
            print("| %s | %d x %d | %.3f%s | %s | %.2f | %s | %s | %s | %.3g |" % (
                label(v), s["seeds"], s["runs"] // max(s["seeds"], 1), s["success"], half, fmt(s["path_ratio"]),
                s["reflexes"], s["e95"], format(round(s["rate"]), ","), format(round(s["backups"]), ","),
                s["seconds"]))
        png = os.path.join(figures, "replay_%s.png" % m)
        figure(m, variants, png)
        print("\n![learning curves on %s](%s)\n" % (m, os.path.relpath(png, "docs")))


if __name__ == "__main__":
    main()
