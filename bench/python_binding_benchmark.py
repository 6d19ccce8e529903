"""What the Python binding adds (issue 23's speed targets), as ratios within one run:

- value(points) for 10^6 points from Python against the same PrbfNetwork::values call timed in
  C++ alone (rbfnav._core._time_values), on lak303d's network at lattice spacing 0.25 (603,730
  neurons) and on env1's (1,682): median of ROUNDS each;
- NavigationEnv.step() against the engine's NavigationEnvironment::step plus the scan (the
  observation), timed in C++ alone over the same number of steps (._time_steps): the difference
  is the binding's cost per step.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_binding_benchmark.py [ROUNDS]
Prints one JSON object per measurement.
"""
import json
import os
import statistics
import sys
import time

import numpy as np

import rbfnav
from rbfnav import _core

rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 7


def median_seconds(f):
    times = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def values(name, net):
    x_lo, y_lo, x_hi, y_hi = net.map.bounds
    pts = np.random.default_rng(1).uniform([x_lo, y_lo], [x_hi, y_hi], size=(1_000_000, 2))
    py = median_seconds(lambda: net.value(pts))
    cpp = _core._time_values(net, pts, rounds)
    print(json.dumps({"measure": "value(10^6 points)", "map": name, "neurons": net.size, "python_s": py,
                      "cpp_s": cpp, "ratio": py / cpp}))


def steps(name):
    env = rbfnav.NavigationEnv(name)
    n = 20000
    env.reset(seed=1)
    cpp = statistics.median(env._env._time_steps(n) for _ in range(rounds))

    def run():
        env.reset(seed=1)
        for k in range(n):
            _, _, terminated, truncated, _ = env.step(k % 32)
            if terminated or truncated:
                env.reset()

    py = median_seconds(run) / n
    print(json.dumps({"measure": "NavigationEnv.step", "map": name, "python_us": py * 1e6, "cpp_us": cpp * 1e6,
                      "binding_us": (py - cpp) * 1e6}))


values("env1", rbfnav.network("env1"))
shared = rbfnav.map_search_path()[1]
lak = os.path.join(shared, "movingai", "lak303d.map")
if os.path.exists(lak):
    values("lak303d (spacing 0.25)", rbfnav.network(lak, network__lattice_spacing=0.25))
steps("env1")
steps("env3")
