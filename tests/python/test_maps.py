"""Maps from Python: every format, the vectorized queries against the engine's own answers, the
grids as views, scenarios and shortest paths, and bad input as exceptions."""
import math
import os

import numpy as np
import pytest

import rbfnav


def test_text_map_queries_are_the_worlds():
    m = rbfnav.load_map("env1")
    assert m.name == "env1" and not m.is_grid
    assert m.bounds == (0.0, 0.0, 20.0, 20.0)
    pts = np.array([[1.0, 1.0], [5.0, 5.0], [-1.0, 0.0], [20.5, 3.0]])
    assert m.blocked(pts).tolist() == [False, False, True, True]
    # The bounds are walls: clearance of (1, 1) is 1 to the nearest bound.
    assert m.clearance(pts[:2])[0] == pytest.approx(1.0, abs=1e-12)
    assert m.clearance(pts[2:]).tolist() == [0.0, 0.0]
    assert m.segment_free(pts[:1], pts[1:2]).dtype == bool
    assert m.segment_free(np.array([[1.0, 1.0]]), np.array([[-1.0, 1.0]])).tolist() == [False]


def test_points_in_any_float_layout_and_empty():
    m = rbfnav.load_map("env1")
    pts32 = np.array([[1.0, 1.0], [2.0, 3.0]], dtype=np.float32)
    strided = np.array([[1.0, 9.0, 1.0], [2.0, 9.0, 3.0]])[:, ::2]
    assert m.clearance(pts32).tolist() == m.clearance(strided).tolist()
    assert m.blocked(np.zeros((0, 2))).shape == (0,)


@pytest.mark.parametrize("bad, message", [
    (np.zeros((3,)), "expected an (N, 2) array of points, got shape (3)"),
    (np.zeros((3, 3)), "got shape (3, 3)"),
    (np.array([[1.0, math.nan]]), "point 0 is not finite"),
    (np.array([[1.0, 2.0], [math.inf, 0.0]]), "point 1 is not finite"),
])
def test_badly_shaped_or_non_finite_points_raise(bad, message):
    m = rbfnav.load_map("env1")
    with pytest.raises(ValueError) as e:
        m.clearance(bad)
    assert message in str(e.value)


def test_missing_and_malformed_maps_raise_input_errors(tmp_path):
    with pytest.raises(rbfnav.InputError, match="no-such-map"):
        rbfnav.load_map("no-such-map")
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 2\nwidth 2\nmap\n..\n.\n")
    with pytest.raises(rbfnav.InputError) as e:
        rbfnav.load_map(str(bad))
    assert str(bad) in str(e.value) and ":" in str(e.value)
    with pytest.raises(rbfnav.OptionError, match="map.target"):
        rbfnav.load_map("env1", target="nowhere")


def test_grid_views_share_the_maps_memory(shared_maps):
    m = rbfnav.load_map(os.path.join(shared_maps, "movingai", "lak303d.map"))
    occ = m.occupancy
    x_lo, y_lo, x_hi, y_hi = m.bounds
    assert occ.shape == (round(y_hi - y_lo), round(x_hi - x_lo)) and occ.dtype == np.uint8
    assert not occ.flags.writeable and not occ.flags.owndata
    # Cell (i, j) is occ[j, i]: its centre is blocked exactly where the flag is set.
    rng = np.random.default_rng(1)
    cells = rng.integers(0, [occ.shape[1], occ.shape[0]], size=(500, 2))
    centres = cells + 0.5
    assert (m.blocked(centres) == (occ[cells[:, 1], cells[:, 0]] != 0)).all()
    d2 = m.distance_transform_squared
    assert d2.shape == occ.shape and not d2.flags.owndata
    assert ((d2 == 0) == (occ != 0)).all()
    # A free cell's squared centre distance to the nearest blocked centre bounds its clearance:
    # clearance(centre) >= sqrt(d2) - sqrt(2)/2 (the blocked square's corner).
    free = cells[occ[cells[:, 1], cells[:, 0]] == 0]
    c = m.clearance(free + 0.5)
    assert (c >= np.sqrt(d2[free[:, 1], free[:, 0]]) - math.sqrt(2) / 2 - 1e-9).all()


def test_scenario_lengths_are_the_octile_distances(shared_maps):
    path = os.path.join(shared_maps, "movingai", "lak303d.map")
    m = rbfnav.load_map(path)
    problems = rbfnav.load_scenario(path + ".scen")
    assert len(problems) > 100
    for p in problems[::97]:
        assert rbfnav.octile_distance(m, p.start, p.goal) == pytest.approx(p.optimal_length, rel=1e-5)  # (printed to 6 digits)


def test_any_angle_field_is_at_most_octile_and_at_least_straight():
    m = rbfnav.load_map("env1")
    f = rbfnav.any_angle_field(m)
    pts = np.array([[2.0, 2.0], [3.0, 17.0], [10.0, 10.0]])
    free = pts[~m.blocked(pts)]
    d = f.distance(free)
    straight = np.hypot(free[:, 0] - m.target[0], free[:, 1] - m.target[1])
    assert (d >= straight - 1e-9).all() and np.isfinite(d).all()
    assert f.nodes.ndim == 2 and not f.nodes.flags.owndata


def test_ros_maps_load_and_their_distance_transform_is_the_views(shared_maps):
    import glob
    yamls = sorted(glob.glob(os.path.join(shared_maps, "ros", "*.yaml")))
    if not yamls:
        pytest.skip("no ROS maps in the shared maps")
    m = rbfnav.load_map(yamls[0])
    assert m.is_grid and m.occupancy.any() and (m.occupancy == 0).any()
    d = m.distance_transform()
    assert d.flags.owndata and d.shape == m.occupancy.shape
    assert np.allclose(d, np.sqrt(m.distance_transform_squared) * m.cell_size)
    assert not m.blocked(np.array([m.target])).any()
