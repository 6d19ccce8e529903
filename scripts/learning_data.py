#!/usr/bin/env python3
"""Condenses the sweep folders of issue 7's comparison into the few figures
scripts/learning_tables.py reads, one JSON file per sweep, small enough to
commit (docs/learning_data/): the tables can then be rebuilt, and checked,
without rerunning hours of sweeps, and a comparison can span sessions.

Per sweep: its sweep.json (map, preset, sets, epochs, seeds, grid), the
commit its binary was built from (environment LEARNING_COMMIT, if set: the
report sets it), and per finished run: the combination's parameters, the
seed, the evaluation's figures the tables use, the training epochs reached
as a string of 0 and 1, the learning steps, the training seconds, and the
hash of the learned values (model.json's values_fnv1a64: a later run of the
same sweep can be checked bit for bit against it without the runs).
usage: learning_data.py OUT DEST [SWEEP ...]   (default: every sweep in OUT
       with a final.json); writes DEST/<sweep>.json through a temporary name
"""
import csv
import json
import os
import sys

EVAL_KEYS = ["starts", "success_rate", "mean_path_ratio", "mean_straight_ratio", "mean_reflexes"]


def condense(sweep):
    final = json.load(open(os.path.join(sweep, "final.json")))
    params = {c["combination"]: c["parameters"] for c in final["combinations"]}
    runs = []
    for r in sorted(os.listdir(os.path.join(sweep, "runs"))):
        if not r.startswith("c"):
            continue
        combo, seed = int(r[1:4]), int(r.split("-s")[1])
        d = os.path.join(sweep, "runs", r)
        ev = json.load(open(os.path.join(d, "eval.json")))
        model = json.load(open(os.path.join(d, "model.json")))
        metrics = list(csv.DictReader(open(os.path.join(d, "metrics.csv"))))
        seconds = sum(float(x["seconds"]) for x in csv.DictReader(open(os.path.join(d, "timing.csv"))))
        runs.append({
            "run": r,
            "parameters": params[combo],
            "seed": seed,
            "eval": {k: ev[k] for k in EVAL_KEYS},
            "reached": "".join("1" if int(m["reached"]) else "0" for m in metrics),
            "learning_steps": sum(int(m["learning_steps"]) for m in metrics),
            "seconds": seconds,
            "values_fnv1a64": model["values_fnv1a64"],
        })
    return {
        "format": "rbfnav-learning-data",
        "version": 1,
        "commit": os.environ.get("LEARNING_COMMIT", ""),
        "sweep": json.load(open(os.path.join(sweep, "sweep.json"))),
        "runs": runs,
    }


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: learning_data.py OUT DEST [SWEEP ...]")
    out, dest = sys.argv[1], sys.argv[2]
    names = sys.argv[3:] or sorted(n for n in os.listdir(out)
                                   if os.path.isfile(os.path.join(out, n, "final.json")))
    os.makedirs(dest, exist_ok=True)
    for n in names:
        data = condense(os.path.join(out, n))
        path = os.path.join(dest, n + ".json")
        with open(path + ".tmp", "w") as f:
            json.dump(data, f, indent=0, sort_keys=True)
            f.write("\n")
        os.replace(path + ".tmp", path)
        print("learning_data: %s (%d runs)" % (path, len(data["runs"])), file=sys.stderr)


if __name__ == "__main__":
    main()
