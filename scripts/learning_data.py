#!/usr/bin/env python3
"""Condenses the sweep folders of issue 7's comparison into the few figures
scripts/learning_tables.py reads, one JSON file per sweep, small enough to
commit (docs/learning_data/): the tables can then be rebuilt, and checked,
without rerunning hours of sweeps, and a comparison can span sessions.

Per sweep: its sweep.json (map, preset, sets, epochs, seeds, grid), the
commit its binary was built from (SWEEP.commit beside the sweep folder, which
the reports write when they run the sweep; else the environment's
LEARNING_COMMIT, if set), and per finished run: the combination's parameters, the
seed, the evaluation's figures the tables use, the training epochs reached
as a string of 0 and 1, the learning steps, the training seconds, and the
hash of the learned values (model.json's values_fnv1a64: a later run of the
same sweep can be checked bit for bit against it without the runs); and,
for the learning curves, each epoch's learning steps and seconds (4
significant digits), and with replay (replay.csv) the transitions its
phases evaluated and backed up.
usage: learning_data.py OUT DEST [SWEEP ...]   (default: every sweep in OUT
       with a final.json); writes DEST/<sweep>.json through a temporary name
"""
import csv
import json
import os
import sys

EVAL_KEYS = ["starts", "success_rate", "mean_path_ratio", "mean_straight_ratio", "mean_reflexes"]


def fail(path, what):
    sys.exit("learning_data: %s: %s" % (path, what))


def read_json(path):
    try:
        return json.load(open(path))
    except (OSError, ValueError) as e:
        fail(path, e)


def read_csv(path):
    try:
        return list(csv.DictReader(open(path)))
    except OSError as e:
        fail(path, e)


def sweep_dirs(out):
    """The sweeps of OUT (folders with a final.json), by name."""
    if not os.path.isdir(out):
        fail(out, "not a folder of sweeps")
    return sorted(n for n in os.listdir(out) if os.path.isfile(os.path.join(out, n, "final.json")))


def condense(sweep):
    """A sweep folder's figures; exits naming the file (or run) on a broken one."""
    final = read_json(os.path.join(sweep, "final.json"))
    try:
        params = {c["combination"]: c["parameters"] for c in final["combinations"]}
    except (KeyError, TypeError) as e:
        fail(os.path.join(sweep, "final.json"), "no combination parameters (%s)" % e)
    runs = []
    for r in sorted(os.listdir(os.path.join(sweep, "runs"))):
        if not r.startswith("c"):
            continue
        d = os.path.join(sweep, "runs", r)
        ev = read_json(os.path.join(d, "eval.json"))
        model = read_json(os.path.join(d, "model.json"))
        metrics = read_csv(os.path.join(d, "metrics.csv"))
        timing = read_csv(os.path.join(d, "timing.csv"))
        replay = read_csv(os.path.join(d, "replay.csv")) if os.path.isfile(os.path.join(d, "replay.csv")) else None
        try:
            extra = {"epoch_seconds": [float("%.4g" % float(x["seconds"])) for x in timing],
                     "epoch_learning_steps": [int(m["learning_steps"]) for m in metrics]}
            if replay is not None:
                extra["replay_evaluated"] = sum(int(x["evaluated"]) for x in replay)
                extra["replay_backups"] = sum(int(x["backups"]) for x in replay)
            runs.append({
                "run": r,
                "parameters": params[int(r[1:4])],
                "seed": int(r.split("-s")[1]),
                "eval": {k: ev[k] for k in EVAL_KEYS},
                "reached": "".join("1" if int(m["reached"]) else "0" for m in metrics),
                "learning_steps": sum(int(m["learning_steps"]) for m in metrics),
                "seconds": sum(float(x["seconds"]) for x in timing),
                "values_fnv1a64": model["values_fnv1a64"],
                **extra,
            })
        except (KeyError, ValueError, IndexError) as e:
            fail(d, "not a finished run of this sweep (%s: %s)" % (type(e).__name__, e))
    return {
        "format": "rbfnav-learning-data",
        "version": 1,
        "commit": sweep_commit(sweep),
        "sweep": read_json(os.path.join(sweep, "sweep.json")),
        "runs": runs,
    }


def sweep_commit(sweep):
    path = os.path.normpath(sweep) + ".commit"
    if os.path.isfile(path):
        with open(path) as f:
            return f.read().strip()
    return os.environ.get("LEARNING_COMMIT", "")


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: learning_data.py OUT DEST [SWEEP ...]")
    out, dest = sys.argv[1], sys.argv[2]
    names = sys.argv[3:] or sweep_dirs(out)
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
