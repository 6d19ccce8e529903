#!/usr/bin/env python3
"""Checks sweep folders against the condensed figures of the same sweeps
(scripts/learning_data.py, docs/learning_data/): per run, the hash of the
learned values (model.json's values_fnv1a64), the evaluation's figures, the
epochs reached and the learning steps must be the same, bit for bit. For a
change meant to leave every output as it was: run some of the comparison's
sweeps with the changed binary, then check them here.
usage: learning_check.py OUT DATA [SWEEP ...]   (default: every sweep of OUT
       with a final.json and a DATA/<sweep>.json); exits 1 if any run differs
       or is missing from DATA
"""
import os
import sys

import learning_data


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: learning_check.py OUT DATA [SWEEP ...]")
    out, data = sys.argv[1], sys.argv[2]
    names = sys.argv[3:] or [n for n in learning_data.sweep_dirs(out) if os.path.isfile(os.path.join(data, n + ".json"))]
    if not names:
        sys.exit("learning_check: no sweep of %s has condensed figures in %s" % (out, data))
    checked = bad = 0
    for n in names:
        ref = {r["run"]: r for r in learning_data.read_json(os.path.join(data, n + ".json"))["runs"]}
        for r in learning_data.condense(os.path.join(out, n))["runs"]:
            checked += 1
            want = ref.get(r["run"])
            if want is None:
                bad += 1
                print("%s/%s: not in %s" % (n, r["run"], data))
                continue
            diffs = [k for k in ("values_fnv1a64", "eval", "reached", "learning_steps", "parameters")
                     if r[k] != want.get(k)]
            if diffs:
                bad += 1
                print("%s/%s: differs in %s" % (n, r["run"], ", ".join(diffs)))
    print("learning_check: %d runs of %d sweeps checked, %d differ" % (checked, len(names), bad))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
