#!/usr/bin/env python3
"""Writes bench/RESULTS.md (to stdout) from the raw outputs of bench/run.sh."""
import json
import os
import platform
import subprocess
import sys

out = sys.argv[1]


def load(name):
    with open(os.path.join(out, name)) as f:
        return json.load(f)


def lines(name):
    with open(os.path.join(out, name)) as f:
        return [json.loads(l) for l in f if l.strip()]


def medians(doc):
    """name -> benchmark entry of its median aggregate."""
    return {b["run_name"]: b for b in doc["benchmarks"] if b.get("aggregate_name") == "median"}


def ns(b, key="cpu_time"):
    unit = {"ns": 1, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
    return b[key] * unit


def fmt_rate(x):
    return f"{x / 1e9:.2f} G/s" if x >= 1e9 else f"{x / 1e6:.0f} M/s"


def cpu_model():
    try:
        for l in open("/proc/cpuinfo"):
            if l.startswith("model name"):
                return l.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True).stdout.strip()
kernel = medians(load("kernel.json"))
network = medians(load("network.json"))
ctx = load("kernel.json")["context"]
scaling = lines("scaling.jsonl")
memory = lines("memory.jsonl")
large = open(os.path.join(out, "large_map.txt")).read().strip()
target = scaling[0]["simd_target"]

p = print
p("# Benchmarks")
p()
p(f"Machine: {cpu_model()}, {ctx['num_cpus']} cores, {ctx['mhz_per_cpu']} MHz, "
  f"caches {', '.join(str(c['size'] // 1024) + ' KiB L' + str(c['level']) for c in ctx['caches'] if c['type'] != 'Instruction')}; "
  f"Linux {platform.release()}; SIMD target chosen at run time: {target}. "
  f"Commit {commit}{' (with uncommitted changes)' if dirty else ''}, Release build (-O3, no -march).")
p()
p("Rerun: `bash bench/run.sh` (about 10 minutes; raw JSON in `build/bench-results/`). The machine is a shared, "
  "noisy VM: every figure is the median of 5 repetitions (Google Benchmark) or of 3 rounds (scaling), "
  "CPU time for single-threaded work, wall time where threads are compared; compare ratios within one run.")
p()
p("## Kernels: Gaussian sums (`kernel_benchmark`)")
p()
p("Contributions (neurons x queries) per second, one core, float inputs; `scalar_f64` is the engine's double "
  "reference (std::exp), `scalar_f32_ref` the float kernels' scalar reference, `simd_f32/T` the Highway kernel "
  "forced to target T.")
p()
sizes = [64, 170, 256, 1024, 4096]
variants = ["scalar_f64", "scalar_f32_ref"] + sorted(
    {k.split("/")[2] for k in kernel if k.startswith("kernel/simd_f32/")}, key=lambda t: ["AVX3", "AVX2", "SSE4", "SSSE3", "SCALAR"].index(t) if t in ["AVX3", "AVX2", "SSE4", "SSSE3", "SCALAR"] else 9)
p("| kernel | " + " | ".join(f"n = {n}" for n in sizes) + " |")
p("|---|" + "---|" * len(sizes))
for v in variants:
    name = f"kernel/{v}" if v.startswith("scalar") else f"kernel/simd_f32/{v}"
    row = [fmt_rate(kernel[f"{name}/{n}"]["contributions/s"]) if f"{name}/{n}" in kernel else "-" for n in sizes]
    p(f"| {v} | " + " | ".join(row) + " |")
p()
p("Batched, 32 queries against the same neighbours (the greedy search):")
p()
p("| kernel | n = 170 | n = 256 | speed-up over the scalar reference (n = 170) |")
p("|---|---|---|---|")
ref = kernel["kernel_batch32/scalar_f32_ref/170"]["contributions/s"]
for k in sorted(b for b in kernel if b.startswith("kernel_batch32/") and b.endswith("/170")):
    v = k[len("kernel_batch32/"):-len("/170")]
    r170 = kernel[k]["contributions/s"]
    r256 = kernel[k.replace("/170", "/256")]["contributions/s"]
    p(f"| {v} | {fmt_rate(r170)} | {fmt_rate(r256)} | {r170 / ref:.1f}x |")
p()
p("The lattice kernel (`lattice_gaussian_sums.hpp`, what the greedy search runs on lattice gathers): 32 queries "
  "against a disc of 197 lattice neurons (radius 8 cells, spacing 0.5, widths 2 and 8), one exponential per "
  "column and row; values all positive (rows take one width) or mixed (one in 25 negative: every row takes "
  "the two-width path). Contributions per second (neurons x queries, as above):")
p()
p("| kernel | positive values | mixed signs | time per search (positive) | against the general batched kernel (n = 256) |")
p("|---|---|---|---|---|")
for k in sorted(b for b in kernel if b.startswith("kernel_batch32_lattice/") and b.endswith("/8/0")):
    v = k[len("kernel_batch32_lattice/"):-len("/8/0")]
    pos, mixed = kernel[k], kernel.get(k[:-len("/0")] + "/1")
    general = kernel.get("kernel_batch32/" + v + "/256")
    p(f"| {v} | {fmt_rate(pos['contributions/s'])} | {fmt_rate(mixed['contributions/s']) if mixed else '-'} | "
      f"{ns(pos) / 1e3:.2f} us | "
      + (f"{pos['contributions/s'] / general['contributions/s']:.1f}x" if general else "-") + " |")
p()
p("## Network operations at 10^6 neurons (`network_benchmark`)")
p()
s6 = scaling[3]
side = (round(s6["neurons"] ** 0.5) - 1) * s6.get("lattice_spacing", 1.0)
p("A %g x %g room (`bench/bench_maps.hpp`: a wall and two discs), lattice spacing %g, the default parameters "
  "(sigma %g / %g, eps 1e-6: cutoff radius %.2f). Median CPU time per operation."
  % (side, side, s6.get("lattice_spacing", 1.0), s6.get("sigma_negative", 0.5), s6.get("sigma_positive", 1.0),
     s6["cutoff"]))
p()
p("| operation | time | note |")
p("|---|---|---|")
notes = {
    "query/kdtree/random": "nanoflann radius query (unsorted), random points",
    "query/kdtree/walk": "nanoflann, points along a walk of steps R",
    "query/lattice/random": "lattice index arithmetic, random points",
    "query/lattice/walk": "lattice, along a walk",
    "value/truncated": "V(x) at random points: gather + SIMD kernel",
    "value/dense_simd": "V(x) over all 10^6 neurons, same SIMD kernel",
    "search/per_candidate": "greedy search, K = 32: one truncated V per candidate",
    "search/shared": "one gather of radius R + cutoff, batched kernel",
    "search/cached": "shared gather kept while within 1 map unit (refreshing y); off by default",
    "search/shared_parallel_2threads": "shared, candidates in TBB blocks on 2 threads (wall time)",
    "search/kdtree_per_candidate": "the same three with the KD-tree index: per candidate",
    "search/kdtree_shared": "KD-tree, one gather",
    "search/kdtree_cached": "KD-tree, cached gather",
}
for k, note in notes.items():
    if k in network:
        b = network[k]
        t = ns(b, "real_time" if "threads" in k else "cpu_time")
        extra = f" ({b['neighbours']:.0f} neighbours)" if b.get("neighbours", 0) > 0 else ""
        p(f"| `{k}` | {t / 1e3:.2f} us | {note}{extra} |")
vt = ns(network["value/truncated"])
vd = ns(network["value/dense_simd"])
sp = ns(network["search/per_candidate"])
ss = ns(network["search/shared"])
p()
nb = network["search/shared"]["neighbours"]
batch = kernel["kernel_batch32_lattice/simd_f32/" + target + "/8/0"]["contributions/s"]
general = kernel["kernel_batch32/simd_f32/" + target + "/256"]["contributions/s"]
kernel_ns = 32 * nb / batch * 1e9
p(f"The shared search gathers {nb:.0f} neighbours; at the lattice kernel's rate ({fmt_rate(batch)}) its 32 x {nb:.0f} "
  f"contributions take {kernel_ns / 1e3:.2f} us of the search's {ss / 1e3:.2f} us: **{100 * kernel_ns / ss:.0f}%** of "
  f"the search is kernel (target at least 50%); the rest is the gather, candidate set-up and the clearance bound. "
  f"(With the general batched kernel ({fmt_rate(general)}) the same contributions would take "
  f"{32 * nb / general * 1e6:.2f} us: the lattice kernel took the kernel's share down by making it faster.)")
p()
p(f"V(x) truncated against dense with the same kernel: **{vd / vt:.0f}x** faster (target 100x). "
  f"A whole greedy search against 32 dense evaluations: **{32 * vd / ss:.0f}x** (target 1,000x). "
  f"One gather against per-candidate queries: **{sp / ss:.1f}x**.")
p()
p("Serial against TBB (2 threads, blocks of 2 candidates) for the batched kernel, K = 32, wall time:")
p()
p("| neighbours n | K x n | 1 thread | 2 threads | speed-up |")
p("|---|---|---|---|---|")
for n in [32, 64, 128, 256, 512, 1024, 2048]:
    a, b = network.get(f"batch32_threads/{n}/1"), network.get(f"batch32_threads/{n}/2")
    if a and b:
        p(f"| {n} | {32 * n} | {ns(a, 'real_time') / 1e3:.1f} us | {ns(b, 'real_time') / 1e3:.1f} us | "
          f"{ns(a, 'real_time') / ns(b, 'real_time'):.2f}x |")
p()
p("`search.parallel_threshold` (default 32768 = K x n) follows from this table: on this 2-vCPU VM the second "
  "thread only pays for wide neurons (about 1,000 neighbours per candidate), and then little.")
p()
if os.path.isfile(os.path.join(out, "replay.json")):
    rm = medians(load("replay.json"))
    passes = [(int(k.split("/")[1]), b) for k, b in rm.items() if k.startswith("BM_PrioritizedReplayPass/")]
    passes.sort()
    r = passes[0][1] if passes else None
    if r:
        p("## Replay of the robot's transitions at 10^6 neurons (`replay_benchmark`)")
        p()
        p("The room of 10^6 neurons with the `model-free` preset (spacing 1, sigma 0.5 / 1): a prioritized replay "
          f"pass (PrioritizedReplay::run) over {r['transitions']:,.0f} transitions of a robot walk, every entry due, "
          "one at a time (`learner.replay_batch` 1) and in batches. A transition evaluated: one truncated V(x') "
          "and the support of x; a backup adds the sparse update and the raising of the transitions arriving near "
          "x (near its group, in batches). Medians over the repetitions, one core.")
        p()
        p("| learner.replay_batch | pass | transitions evaluated / s | backups / s | against batch 1 | target |")
        p("|---|---|---|---|---|---|")
        for batch, b in passes:
            p(f"| {batch} | {ns(b) / 1e6:.1f} ms | {b['evaluated_per_s']:,.0f} | {b['backups_per_s']:,.0f} | "
              f"{b['evaluated_per_s'] / r['evaluated_per_s']:.2f}x | 1,000,000 / s |")
        p()
        a = medians(load("replay.json")).get("BM_RaiseArrivalsWithinCutoff")
        if a:
            p(f"The raising alone (`BM_RaiseArrivalsWithinCutoff`: the transitions arriving within the cutoff of "
              f"each x of the memory, {a['arrivals_per_lookup']:.0f} a lookup on average): "
              f"{1e6 / a['lookups_per_s']:.2f} us a lookup.")
            p()
p("## Scaling: 10^3 to 10^7 neurons (`scaling_benchmark`)")
p()
p("Rooms of each size (`bench_maps.hpp`), the default parameters, one core.")
p()
p("Greedy searches here test every candidate for reachability (no clearance bound), unlike the learner's.")
p()
p("| neurons | build: lattice / KD-tree | V(x), random points | greedy search: per candidate / shared / cached | "
  "shared bytes / neuron | run bytes / neuron | peak RSS |")
p("|---|---|---|---|---|---|---|")
for s in scaling:
    n = s["neurons"]
    p(f"| {n:,} | {s['build_s_lattice'] * 1e3:.1f} ms / {s['build_s_kdtree'] * 1e3:.0f} ms | "
      f"{s['ns_per_value'] / 1e3:.2f} us | {s['ns_per_search_per_candidate'] / 1e3:.1f} / "
      f"{s['ns_per_search_shared'] / 1e3:.1f} / {s['ns_per_search_cached'] / 1e3:.1f} us | "
      f"{s['structure_bytes_lattice'] / n:.1f} | {s['run_state_bytes'] / n:.1f} | {s['peak_rss_mib']:.0f} MiB |")
p()
p("Learning steps per second over whole epochs from random starts, median of 3 rounds of 1 s (in brackets: "
  "over all 3 rounds, plans included wherever they fall): in the room "
  "with obstacles and in the open room (no obstacles), with the default preset's graph planning and with the "
  "online learning step alone (graph planning off). Graph planning costs per lattice cell sensed (a node or "
  "a wall of its graph, and a plan values the nodes again whose paths changed): the last column gives the "
  "cells sensed per learning step. In a small room the robot has sensed every cell after a few epochs; in "
  "the open room of 10^7 it is still exploring, and each step into unseen space senses a strip of cells.")
p()
p("| neurons | obstacles: with planning | obstacles: online step alone | open: with planning | "
  "open: online step alone | cells sensed per learning step: obstacles / open |")
p("|---|---|---|---|---|---|")
for s in scaling:
    p(f"| {s['neurons']:,} | {s['learning_steps_per_s']:,.0f} ({s['learning_steps_per_s_all_rounds']:,.0f}) | "
      f"{s['learning_steps_per_s_online']:,.0f} | "
      f"{s['learning_steps_per_s_open']:,.0f} ({s['learning_steps_per_s_open_all_rounds']:,.0f}) | "
      f"{s['learning_steps_per_s_open_online']:,.0f} | "
      f"{s['learning_steps_per_s_sensed_per_step']:.3f} / {s['learning_steps_per_s_open_sensed_per_step']:.3f} |")
p()
p("The graph planner's two costs apart, on the positions the open-room learner sensed from: a fresh planner "
  "senses from all of them (per cell sensed: a node or a wall), then plans once from nothing (per node valued). "
  "Median of at least 3 rounds.")
p()
p("| neurons | cells sensed | ns per cell sensed | nodes planned | ns per node planned |")
p("|---|---|---|---|---|")
for s in scaling:
    p(f"| {s['neurons']:,} | {s['planner_cells_sensed']:,} | {s['planner_ns_per_cell_sensed']:.0f} | "
      f"{s['planner_nodes_valued']:,} | {s['planner_ns_per_node_planned']:.0f} |")
first, last = scaling[0], scaling[-1]
ratio = lambda key: first[key] / last[key]
p()
p(f"Cost per learning step, 10^7 against 10^3 neurons (target: within 1.5x): room with obstacles "
  f"{ratio('learning_steps_per_s'):.2f}x with graph planning, {ratio('learning_steps_per_s_online'):.2f}x "
  f"for the online step alone; open room {ratio('learning_steps_per_s_open'):.2f}x with graph planning, "
  f"{ratio('learning_steps_per_s_open_online'):.2f}x for the online step alone. Over all rounds: "
  f"{ratio('learning_steps_per_s_all_rounds'):.2f}x and {ratio('learning_steps_per_s_open_all_rounds'):.2f}x "
  f"with graph planning. "
  f"With the KD-tree the shared part is {last['structure_bytes_kdtree'] / last['neurons']:.1f} bytes / neuron.")
p()
p("## Memory: runs sharing one structure")
p()
p("| neurons | runs | shared structure | one run's state (y) | peak RSS, all runs after an epoch each |")
p("|---|---|---|---|---|")
for m in memory:
    p(f"| {m['neurons']:,} | {m['runs']} | {m['structure_bytes'] / 2**20:.0f} MiB | "
      f"{m['run_state_bytes'] / 2**20:.1f} MiB | {m['peak_rss_mib'] / 1024:.2f} GiB |")
p()
p("## A large map that learns")
p()
p(large)

cost_file = os.path.join(out, "preset_cost.jsonl")
if os.path.isfile(cost_file) and os.path.getsize(cost_file) > 0:
    cost = lines("preset_cost.jsonl")
    p()
    p("## What a learning step costs per preset (`bench/preset_cost_benchmark`)")
    p()
    p("Learning steps per second over `Learner::run_epoch` alone (a fresh learner per round, the first goal of "
      "the scenario file as the target on the MovingAI maps), the presets' rounds interleaved; median over "
      f"{cost[0]['rounds']} rounds, and the median over rounds of each preset's rate over the paper preset's "
      "in the same round (issue 19's target: `mapping` at least 1/3). One core. The presets learn at "
      "different speeds, so their epochs differ in length and in how much new space they sense.")
    p()
    p("| map, epochs | preset | learning steps (one run) | learning steps / s | / paper | s per run |")
    p("|---|---|---|---|---|---|")
    for c in cost:
        p(f"| {c['map']}, {c['epochs']} | {c['preset']} | {c['learning_steps']:,} | "
          f"{c['median_steps_per_second']:,.0f} | {c['ratio_to_paper']:.2f} | "
          f"{c['learning_steps'] / c['median_steps_per_second']:.2f} |")

maps_dir = os.path.join(out, "maps")
if os.path.isdir(maps_dir):
    table = subprocess.run([sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts",
                                                         "bench_maps_table.py"), maps_dir],
                           check=True, capture_output=True, text=True).stdout
    p()
    p("## Benchmark maps (`scripts/bench_maps.sh`)")
    p()
    p("`rbfnav bench-map` on every shipped map: 2 targets (MovingAI: goals spread over the scenario file; ROS: "
      "the default target and one sampled), 100 epochs each from a fresh network, then 20 seeded starts per "
      "target for the learned policy (RL) and the potential field (PF); default parameters, one core. Path ratio: "
      "path / (any-angle shortest - target radius), over successful rollouts. Load s: reading the file and "
      "building the grid world (distance transforms, components). World / network MiB: the grid world, and "
      "the network's shared structure plus one run's y values. Peak RSS: the whole bench-map process.")
    p()
    p(table.rstrip())

# What is written by hand (commentary on the figures, the sweep scaling
# runs of scripts/sweep_scaling.sh) follows this marker in RESULTS.md and is
# carried over from the current file.
MARKER = "<!-- written by hand below: bench/make_results.py keeps it -->"
current = os.path.join(os.path.dirname(os.path.abspath(__file__)), "RESULTS.md")
if os.path.isfile(current):
    text = open(current).read()
    if MARKER in text:
        p()
        p(MARKER + text.split(MARKER, 1)[1].rstrip())
