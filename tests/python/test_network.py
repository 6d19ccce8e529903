"""The network from Python: V through the truncated SIMD path equals the program's values bit for
bit, y is a writable view that value() and greedy() read, and the greedy search is the learner's."""
import csv
import os

import numpy as np
import pytest

import rbfnav


def value_grid(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    pts = np.array([[float(r["x"]), float(r["y"])] for r in rows])
    return pts, np.array([float(r["v"]) for r in rows])


def test_value_equals_the_programs_bit_for_bit(cli, tmp_path):
    out = tmp_path / "run"
    cli("train", "--map", "env3", "--preset", "mapping", "--epochs", "15", "--seed", "4", "--quiet",
        "--no-figures", "--out", str(out))
    model = rbfnav.load_model(str(out))
    pts, v = value_grid(out / "value_after.csv")
    got = model.value(pts)
    assert got.tobytes() == v.tobytes(), np.abs(got - v).max()
    # Before learning: the initial network's values, as value_before.csv.
    pts0, v0 = value_grid(out / "value_before.csv")
    assert rbfnav.network("env3", preset="mapping").value(pts0).tobytes() == v0.tobytes()


def test_truncated_value_is_within_the_bound_of_the_dense_sum():
    net = rbfnav.network("env1")
    rng = np.random.default_rng(3)
    pts = rng.uniform(0.5, 19.5, size=(200, 2))
    y_max = np.abs(net.y).max()
    err = np.abs(net.value(pts) - net.value_dense(pts))
    assert err.max() <= 1e-5 * y_max  # the truncation tolerance 1e-6 plus the float kernel's rounding


def test_y_is_a_writable_view_that_value_reads():
    net = rbfnav.network("env1")
    y = net.y
    assert y.shape == (net.size,) and y.flags.writeable and not y.flags.owndata
    p = np.array([[5.0, 5.0]])
    before = net.value(p)[0]
    y[:] = 3.0  # every neuron the same: V is that value everywhere
    assert net.value(p)[0] == pytest.approx(3.0, abs=1e-5)
    assert net.y[0] == 3.0  # a second view sees the write
    y[:] = 0.0
    assert net.value(p)[0] == pytest.approx(0.0, abs=1e-6) and before != 0.0


def test_greedy_climbs_a_slope_written_through_y():
    net = rbfnav.network("env1")
    c = net.centres
    net.y[:] = c[:, 0]  # V grows with x: the best candidate is the one straight east
    g = net.greedy(np.array([[10.0, 3.0], [4.0, 16.0]]))
    assert g["found"].all()
    assert g["candidate"].tolist() == [0, 0] and np.allclose(g["heading"], 0.0)
    R = 0.1 * 10  # robot.speed x robot.steps_per_learning_step
    assert np.allclose(g["point"], [[10.0 + R, 3.0], [4.0 + R, 16.0]])


def test_options_are_validated_with_the_key_named():
    with pytest.raises(rbfnav.OptionError, match="learner.eta"):
        rbfnav.network("env1", learner__eta=-1)
    with pytest.raises(rbfnav.OptionError, match="learner.etta"):
        rbfnav.network("env1", **{"learner.etta": 0.5})
    with pytest.raises(rbfnav.InputError):
        rbfnav.load_model(os.path.join("no", "such", "run"))
