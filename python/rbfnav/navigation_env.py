"""rbfnav's robot as an environment with Gymnasium's reset/step protocol.

The dynamics are the learner's (engine: learning/navigation_environment.hpp):
one action is one learning step, the robot driving robot.steps_per_learning_step
moves at robot.speed along the chosen heading (or, after a reflex, to the end of
its straight run); reward r_p on reaching the target, r_n after a reflex or near
an obstacle (robot.reward_radius), else 0; terminated at the target, truncated
after learner.max_epoch_length map diagonals of driving.

Observation: float64 [x, y, heading, ray_0 .. ray_{B-1}]: the robot's position
(map units), its heading (radians in [0, 2 pi), after any reflex turn) and one scan of its
range sensor, B = sensor.beams rays at angles 2 pi k / B, each up to
sensor.range (what a ray reports stops at the first obstacle).

Action: by default discrete, one of the K = learner.candidates headings
2 pi k / K of the paper's greedy search (its candidates on the circle of radius
R), so an outside agent chooses among the moves rbfnav's learner chooses among
and the two compare directly. action="continuous" takes a heading in radians
(a one-element array or a float) for agents with continuous actions.

With gymnasium installed the class subclasses gymnasium.Env and its spaces
are gymnasium's; without it (gymnasium is not a Debian package) the same
protocol stands alone, with small Box and Discrete stand-ins.
"""
import math

import numpy as np

from . import _core

try:
    import gymnasium as _gym
    _Base = _gym.Env
    from gymnasium.spaces import Box, Discrete
except ImportError:  # the protocol without gymnasium
    _gym = None
    _Base = object

    class Box:
        """A box of float64 values, low <= x <= high (gymnasium.spaces.Box's fields)."""

        def __init__(self, low, high, shape=None, dtype=np.float64):
            self.low = np.broadcast_to(np.asarray(low, dtype=dtype), shape or np.shape(low)).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=dtype), self.low.shape).copy()
            self.shape = self.low.shape
            self.dtype = np.dtype(dtype)
            self._rng = np.random.default_rng()

        def seed(self, seed=None):
            self._rng = np.random.default_rng(seed)

        def sample(self):
            return self._rng.uniform(self.low, self.high).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    class Discrete:
        """Integers 0 .. n-1 (gymnasium.spaces.Discrete's fields)."""

        def __init__(self, n):
            self.n = int(n)
            self.shape = ()
            self.dtype = np.dtype(np.int64)
            self._rng = np.random.default_rng()

        def seed(self, seed=None):
            self._rng = np.random.default_rng(seed)

        def sample(self):
            return int(self._rng.integers(self.n))

        def contains(self, x):
            return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n

        def __repr__(self):
            return f"Discrete({self.n})"


class NavigationEnv(_Base):
    """NavigationEnv(map="env1", preset="default", action="discrete", **params): see the module's help."""

    metadata = {"render_modes": []}

    def __init__(self, map="env1", preset="default", action="discrete", **params):
        from . import _loaded, assignments  # (the package imports this module first)
        if action not in ("discrete", "continuous"):
            raise ValueError(f"action must be 'discrete' or 'continuous', got {action!r}")
        sets = assignments(params)
        self.map = _loaded(map, sets)
        self._env = _core._Environment(self.map, preset, sets)
        self.action = action
        x_lo, y_lo, x_hi, y_hi = self.map.bounds
        beams, reach = self._env.beams, self._env.range
        self.observation_space = Box(
            low=np.array([x_lo, y_lo, 0.0] + [0.0] * beams),
            high=np.array([x_hi, y_hi, 2 * math.pi] + [reach] * beams), dtype=np.float64)
        if action == "discrete":
            self.action_space = Discrete(self._env.candidates)
        else:
            self.action_space = Box(low=np.array([-2 * math.pi]), high=np.array([2 * math.pi]), dtype=np.float64)

    def reset(self, *, seed=None, options=None):
        """A new episode: from a start drawn as training draws them, or options={"start": (x, y)}.
        seed restarts the environment's generator (starts and reflex sides)."""
        if _gym is not None:
            super().reset(seed=seed)
        if seed is not None:
            self._env.seed(int(seed))
        start = (options or {}).get("start")
        obs = self._env.reset() if start is None else self._env.reset_at(float(start[0]), float(start[1]))
        return obs, {"position": self._env.position}

    def step(self, action):
        if self.action == "discrete":
            obs, reward, terminated, truncated, info = self._env.step_candidate(int(action))
        else:
            obs, reward, terminated, truncated, info = self._env.step(float(np.asarray(action).reshape(-1)[0]))
        info["position"] = (obs[0], obs[1])
        return obs, reward, terminated, truncated, info

    @property
    def target(self):
        return self.map.target

    def close(self):
        pass
