#!/usr/bin/env python3
"""Do two rbfnav programs give the same outputs? Runs the same commands
(train with every preset, eval of a model and of both baselines, a sweep,
bench-map) with the same seeds through BEFORE and AFTER, and compares every
file they write, byte for byte. Only wall-clock figures may differ: timing.csv,
and JSON keys or CSV columns whose name holds "seconds" (dropped before the
comparison). Lists every file compared; exits 1 if any differs.
A refactoring (issue 20) must pass this against the commit before it.

  usage: scripts/same_outputs.py BEFORE_BINARY AFTER_BINARY [--keep DIR]
"""
import csv
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.environ.get("RBFNAV_SHARED_MAPS_DIR", os.path.join(os.path.dirname(ROOT), "shared", "maps"))

# (name, arguments); OUT is the case's folder. Every preset, and the
# switches none of them turns on (Dyna sweeps, the curriculum, replay in both orders).
CASES = [
    ("train-env1-mapping", "train --map env1 --preset mapping --epochs 30 --seed 3 --quiet --out OUT/run"),
    ("train-env3-paper", "train --map env3 --preset paper --epochs 60 --seed 2 --quiet --out OUT/run"),
    ("train-env2-model-free", "train --map env2 --preset model-free --epochs 40 --seed 5 --quiet --out OUT/run"),
    ("train-arena-mapping-set",
     "train --map arena --epochs 20 --seed 7 --set learner.eta=0.4 --set eval.starts=30 --quiet --out OUT/run"),
    ("train-env3-dyna", "train --map env3 --preset model-free --epochs 30 --seed 4 --set learner.planning_sweeps=2 "
     "--quiet --no-figures --out OUT/run"),
    ("train-env2-curriculum", "train --map env2 --preset model-free --epochs 40 --seed 6 --set curriculum.enabled=true "
     "--quiet --no-figures --out OUT/run"),
    ("train-env3-replay", "train --map env3 --preset model-free --epochs 30 --seed 4 --set learner.replay_budget=2 "
     "--quiet --no-figures --out OUT/run"),
    ("train-env2-uniform-replay", "train --map env2 --preset model-free --epochs 30 --seed 8 --set learner.replay_budget=2 "
     "--set learner.replay_order=uniform --quiet --no-figures --out OUT/run"),
    ("eval-model", "eval --model CASE(train-env1-mapping)/run --seed 11 --details --paths OUT/paths.csv"),
    ("eval-potential", "eval --policy potential_field --map env3 --seed 4 --paths OUT/paths.csv"),
    ("eval-dstar", "eval --policy dstar_lite --map env2 --seed 4 --paths OUT/paths.csv"),
    ("sweep", "sweep --map env1 --epochs 10 --seeds 1-2 --grid learner.eta=0.3,0.5 --threads 2 --quiet --out OUT/sweep"),
    ("bench-map-env3", "bench-map --map env3 --goals 2 --epochs 30 --starts 10 --seed 2 --quiet --out OUT/bench.json"),
]
if os.path.isdir(os.path.join(SHARED, "movingai")):
    m = os.path.join(SHARED, "movingai", "lak303d.map")
    CASES.append(("bench-map-lak303d",
                  f"bench-map --map {m} --scen {m}.scen --goals 1 --epochs 20 --starts 10 --seed 1 --quiet "
                  "--out OUT/bench.json"))


def run(binary, work, name, args):
    out = os.path.join(work, name)
    os.makedirs(out, exist_ok=True)
    words = []
    for w in args.split():
        w = w.replace("OUT", out)
        if w.startswith("CASE("):
            ref, rest = w[5:].split(")", 1)
            w = os.path.join(work, ref) + rest
        words.append(w)
    # both programs read the same maps, whatever folder each was built in
    env = dict(os.environ, RBFNAV_MAPS_DIR=os.path.join(ROOT, "maps"), RBFNAV_SHARED_MAPS_DIR=SHARED)
    p = subprocess.run([binary] + words, cwd=ROOT, capture_output=True, text=True, env=env)
    if p.returncode != 0:
        sys.exit(f"same_outputs: {binary} {args}: exit {p.returncode}: {p.stderr.strip()}")
    with open(os.path.join(out, "stdout.txt"), "w") as f:
        f.write(p.stdout.replace(work, "WORK"))  # the folder differs, not what is in it


def without_wall_clock(path, data):
    """The file's bytes with its wall-clock figures removed."""
    name = os.path.basename(path)
    if name.endswith(".json"):
        def strip(v):
            if isinstance(v, dict):
                return {k: strip(x) for k, x in v.items() if "second" not in k}
            if isinstance(v, list):
                return [strip(x) for x in v]
            return v
        try:
            return json.dumps(strip(json.loads(data)), indent=1).encode()
        except ValueError:
            return data
    if name.endswith(".csv"):
        rows = list(csv.reader(io.StringIO(data.decode())))
        if rows and any("second" in h for h in rows[0]):
            keep = [i for i, h in enumerate(rows[0]) if "second" not in h]
            return "\n".join(",".join(r[i] for i in keep if i < len(r)) for r in rows).encode()
    if name == "stdout.txt":
        # JSON (eval, bench-map) as above; train's summary line names its
        # time ("in 0.07 s;"): compared without that line
        try:
            json.loads(data)
            return without_wall_clock("stdout.json", data)
        except ValueError:
            return b"\n".join(l for l in data.split(b"\n") if b" s;" not in l)
    return data


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    before, after = (os.path.abspath(b) for b in sys.argv[1:3])
    keep = sys.argv[sys.argv.index("--keep") + 1] if "--keep" in sys.argv else None
    work = keep or tempfile.mkdtemp(prefix="rbfnav-same-")
    a, b = os.path.join(work, "before"), os.path.join(work, "after")
    for d in (a, b):
        shutil.rmtree(d, ignore_errors=True)
    for name, args in CASES:
        run(before, a, name, args)
        run(after, b, name, args)
    compared, differ = 0, []
    files_a = sorted(os.path.relpath(os.path.join(r, f), a) for r, _, fs in os.walk(a) for f in fs)
    files_b = sorted(os.path.relpath(os.path.join(r, f), b) for r, _, fs in os.walk(b) for f in fs)
    for f in sorted(set(files_a) ^ set(files_b)):
        differ.append(f + " (only in " + ("before" if f in files_a else "after") + ")")
    for f in files_a:
        if f not in files_b or os.path.basename(f) == "timing.csv":
            continue
        da = open(os.path.join(a, f), "rb").read()
        db = open(os.path.join(b, f), "rb").read()
        compared += 1
        same = da == db or without_wall_clock(f, da) == without_wall_clock(f, db)
        print(("same    " if same else "DIFFERS ") + f)
        if not same:
            differ.append(f)
    print(f"same_outputs: {compared} files compared in {len(CASES)} cases, {len(differ)} differ")
    for f in differ:
        print("  " + f)
    if not keep:
        shutil.rmtree(work)
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
