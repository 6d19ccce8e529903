"""NavigationEnv follows the reset/step protocol, with rbfnav's robot as its dynamics."""
import math

import numpy as np
import pytest

import rbfnav


def test_a_random_agent_runs_1000_steps_within_the_spaces():
    env = rbfnav.NavigationEnv("env3")
    obs, info = env.reset(seed=1)
    assert env.observation_space.contains(obs) and "position" in info
    env.action_space.seed(2)
    steps = episodes = 0
    rewards = set()
    while steps < 1000:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        steps += 1
        assert obs.shape == env.observation_space.shape and env.observation_space.contains(obs)
        rewards.add(reward)
        if terminated or truncated:
            episodes += 1
            obs, info = env.reset()
    # The learner's rewards only: 0, r_n, and r_p if it ever got there.
    assert rewards <= {0.0, -0.1, 2.5} and 0.0 in rewards


def test_reset_with_one_seed_twice_gives_the_same_observation_and_episode():
    env = rbfnav.NavigationEnv("env1")
    first, _ = env.reset(seed=9)
    a = [env.step(k % 32)[0] for k in range(20)]
    again, _ = env.reset(seed=9)
    b = [env.step(k % 32)[0] for k in range(20)]
    assert first.tobytes() == again.tobytes()
    assert all(x.tobytes() == y.tobytes() for x, y in zip(a, b))
    other, _ = env.reset(seed=10)
    assert other.tobytes() != first.tobytes()


def test_driving_at_the_target_terminates_with_r_p():
    env = rbfnav.NavigationEnv("env1", action="continuous")
    tx, ty = env.target
    obs, _ = env.reset(options={"start": (tx - 2.0, ty)})
    total = 0
    for _ in range(5):
        obs, reward, terminated, truncated, info = env.step(np.array([0.0]))  # east, at the target
        total += 1
        if terminated:
            break
    assert terminated and reward == 2.5 and not truncated
    assert math.hypot(obs[0] - tx, obs[1] - ty) <= 0.3 + 1e-9
    assert total == 2  # 1.7 map units at R = 1 per step
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.array([0.0]))


def test_a_wall_ahead_fires_the_reflex_and_costs_r_n():
    env = rbfnav.NavigationEnv("env1", action="continuous")
    obs, _ = env.reset(options={"start": (0.5, 10.0)})
    _, reward, _, _, info = env.step(math.pi)  # west, into the bound 0.5 away
    assert info["reflexes"] >= 1 and reward == -0.1
    # The scan reports the bound: the ray pointing west (beam B/2) stops about 0.5 away at the start.
    assert obs[3 + env._env.beams // 2] == pytest.approx(0.5, abs=1e-6)


def test_bad_actions_and_starts_raise():
    env = rbfnav.NavigationEnv("env1")
    env.reset(seed=1)
    with pytest.raises(IndexError):
        env.step(32)
    with pytest.raises(ValueError, match="blocked"):
        env.reset(options={"start": (-5.0, 1.0)})
    with pytest.raises(ValueError, match="action"):
        rbfnav.NavigationEnv("env1", action="teleport")


def test_with_gymnasium_installed_it_is_a_gymnasium_env(tmp_path):
    # gymnasium is not a Debian package: a stand-in with its names (Env, spaces.Box,
    # spaces.Discrete) shows the subclassing path; the real one has the same.
    import os
    import subprocess
    import sys
    stub = tmp_path / "gymnasium"
    stub.mkdir()
    (stub / "__init__.py").write_text(
        "class Env:\n"
        "    def reset(self, *, seed=None, options=None):\n"
        "        self.seen_seed = seed\n")
    (stub / "spaces.py").write_text(
        "import numpy as np\n"
        "class Box:\n"
        "    def __init__(self, low, high, shape=None, dtype=np.float64):\n"
        "        self.low, self.high, self.shape = np.asarray(low), np.asarray(high), np.shape(low)\n"
        "class Discrete:\n"
        "    def __init__(self, n):\n"
        "        self.n = n\n")
    code = ("import gymnasium, rbfnav\n"
            "env = rbfnav.NavigationEnv('env1')\n"
            "assert isinstance(env, gymnasium.Env) and type(env.action_space).__module__ == 'gymnasium.spaces'\n"
            "obs, info = env.reset(seed=4)\n"
            "assert env.seen_seed == 4 and obs.shape == env.observation_space.shape\n"
            "print(env.step(0)[1])\n")
    path = os.pathsep.join([str(tmp_path)] + sys.path)
    out = subprocess.run([sys.executable, "-c", code], env={**os.environ, "PYTHONPATH": path},
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
