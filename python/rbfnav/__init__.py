"""rbfnav from Python: maps, the truncated PRBF network, training, evaluation,
sweeps and the robot as an environment with Gymnasium's reset/step protocol.

    import rbfnav
    run = rbfnav.train("env1", preset="mapping", epochs=50, seed=1)
    run.metrics["reached"].mean()
    rbfnav.evaluate(run.model, starts=100)["success_rate"]

Parameters are the keys of `rbfnav params` (rbfnav.parameters() lists them):
pass them as keyword arguments with the dot written as a double underscore
(learner__eta=0.5) or in a dict (**{"learner.eta": 0.5}). Errors from the
engine arrive as rbfnav.InputError (a file: the message names it and the
line) and rbfnav.OptionError (a parameter: the message names the key), both
ValueErrors, with the program's one-line message.
"""
import os as _os
import shutil as _shutil
import tempfile as _tempfile

from . import _core
from ._core import (AnyAngleField, InputError, Map, Network, OptionError, ScenarioProblem, any_angle_field,
                    load_map, load_model, load_scenario, map_search_path, octile_distance, parameters,
                    scenario_targets, set_map_search_path)
from .navigation_env import NavigationEnv
from .run_result import RunResult

__all__ = ["load_map", "train", "evaluate", "sweep", "network", "NavigationEnv", "RunResult", "Map", "Network",
           "AnyAngleField", "InputError", "OptionError", "load_model", "load_scenario", "scenario_targets",
           "octile_distance", "any_angle_field", "parameters", "set_map_search_path", "map_search_path"]


def _default_map_search_path():
    # As the rbfnav program looks up short names (apps/map_search_policy.cpp):
    # RBFNAV_MAPS_DIR, else the maps shipped beside the package (pip install)
    # or in the source tree; then RBFNAV_SHARED_MAPS_DIR, else the team's
    # benchmark maps beside the source tree.
    here = _os.path.dirname(__file__)
    shipped = _os.path.join(here, "maps")
    maps = _os.environ.get("RBFNAV_MAPS_DIR") or (shipped if _os.path.isdir(shipped) else _core._source_maps_dir)
    shared = _os.environ.get("RBFNAV_SHARED_MAPS_DIR") or _core._source_shared_maps_dir
    return [maps, shared]


set_map_search_path(_default_map_search_path())


def _text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def assignments(params):
    """KEY=VALUE texts from keyword arguments (learner__eta=0.5 or "learner.eta": 0.5)."""
    return [f"{key.replace('__', '.')}={_text(value)}" for key, value in params.items()]


def _target_in(sets):
    """The map.target the assignments set (the last), or None."""
    return next((s.split("=", 1)[1] for s in reversed(sets) if s.startswith("map.target=")), None)


def _map_name(map, sets):
    """The map as the engine takes it (a file or a short name); a Map keeps its own target (appended
    to sets as map.target unless the caller set one)."""
    if isinstance(map, Map):
        if not map.path:
            raise ValueError(f"map '{map.name}' was not read from a file: pass its file name")
        if _target_in(sets) is None:
            x, y = map.target
            sets.append(f"map.target={x!r},{y!r}")
        return map.path
    return _os.fspath(map)


def _loaded(map, sets):
    """A Map as given, or the map a name or file names, with the assignments' map.target."""
    return map if isinstance(map, Map) else load_map(_os.fspath(map), _target_in(sets))


def network(map, preset="default", **params):
    """The network before learning on `map` (a Map, or a name or file as load_map takes)."""
    sets = assignments(params)
    return _core._network(_loaded(map, sets), preset, sets)


def train(map, preset="default", epochs=None, seed=None, out=None, **params):
    """Trains as `rbfnav train --map MAP --preset PRESET --epochs E --seed S --set KEY=VALUE ...` does
    (the same metrics.csv for the same arguments) and returns a RunResult: the per-epoch metrics as
    numpy arrays, the recorded trajectories and the learned model. out: the run's folder (new or
    empty), kept; None: a temporary folder, removed after."""
    keep = out is not None
    folder = _os.fspath(out) if keep else _tempfile.mkdtemp(prefix="rbfnav-train-")
    if keep and _os.path.isdir(folder) and _os.listdir(folder):
        raise InputError(f"{folder}: the output folder is not empty")
    try:
        sets = assignments(params)
        r = _core._train(_map_name(map, sets), preset, sets, epochs, seed, folder)
    finally:
        if not keep:
            _shutil.rmtree(folder, ignore_errors=True)
    return RunResult(r["metrics"], r["trajectories"], r["model"], r["seconds"], folder if keep else None)


def evaluate(model, starts=None, seed=1000, policy="learned", **params):
    """Greedy rollouts of a model (a Network, or a run folder), as `rbfnav eval --model DIR --details`
    with the same seed (default 1000): a dict of the summary figures (success_rate, mean_path_ratio,
    ...; None where no rollout succeeded) and "rollouts", each with its path as an (M, 2) array.
    policy: learned, potential_field or dstar_lite. params: eval.* and potential.* only."""
    if isinstance(model, RunResult):
        model = model.model
    if not isinstance(model, Network):
        model = load_model(_os.fspath(model))
    return _core._evaluate(model, assignments(params), starts, seed, policy)


def sweep(map, out, preset="default", epochs=50, seeds=(1, 1), grid=None, eval_seed=1000, threads=1, **params):
    """Every (combination, seed) run, as `rbfnav sweep` (the same files, whatever `threads`): seeds is
    (first, last) inclusive; grid maps a key to its values, e.g. {"learner.eta": [0.1, 0.5]}.
    Writes out/summary.csv and out/final.json; returns out."""
    first, last = seeds
    axes = [(key.replace("__", "."), [_text(v) for v in values]) for key, values in (grid or {}).items()]
    sets = assignments(params)
    _core._sweep(_map_name(map, sets), preset, sets, int(epochs), int(first), int(last), axes,
                 int(eval_seed), _os.fspath(out), int(threads))
    return _os.fspath(out)
