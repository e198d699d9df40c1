"""RRT-Connect: valid paths where the straight edge is blocked, seeded determinism,
diagnostics on failure."""

from __future__ import annotations

import numpy as np
import pytest

from cell.scene import build_scene
from planner.motion.rrt import RRTFailure, RRTOptions, plan_rrt, sample_box
from planner.motion.sweep import sweep_of
from transfer_cells import CELL, LOW_WALL, in_cup, over_canvas

Q0 = over_canvas(0.2, 0.05, 0.04)
Q1 = in_cup(0, CELL.paint_cups[0].depth + 0.02)


@pytest.fixture(scope="module")
def scene():
    return build_scene(LOW_WALL)


def dense_free(scene, path, step=0.002) -> bool:
    """Every edge sampled every `step` rad (max norm), each sample checked by Drake."""
    for a, b in zip(path[:-1], path[1:]):
        n = max(1, int(np.ceil(np.abs(b - a).max() / step)))
        if not scene.free_mask(a + np.linspace(0, 1, n + 1)[:, None] * (b - a)).all():
            return False
    return True


def test_rrt_finds_a_valid_path_where_the_edge_is_blocked(scene):
    assert not dense_free(scene, [Q0, Q1])
    found = plan_rrt(scene, Q0, Q1)
    path = found.waypoints
    np.testing.assert_array_equal(path[0], Q0)
    np.testing.assert_array_equal(path[-1], Q1)
    assert dense_free(scene, path)
    assert np.all(CELL.arm.within_limits(path))
    assert 2 < len(path) <= found.raw_waypoints
    assert found.iterations >= 1 and min(found.nodes) >= 1 and found.checks > 0
    sweep = sweep_of(scene)
    assert sweep.bound(np.diff(path, axis=0)).sum() < 6 * float(sweep.bound(Q1 - Q0))


def test_rrt_is_deterministic_per_seed(scene):
    a = plan_rrt(scene, Q0, Q1, options=RRTOptions(seed=7))
    b = plan_rrt(scene, Q0, Q1, options=RRTOptions(seed=7))
    c = plan_rrt(scene, Q0, Q1, options=RRTOptions(seed=8))
    np.testing.assert_array_equal(a.waypoints, b.waypoints)
    assert a.iterations == b.iterations and a.checks == b.checks
    assert a.waypoints.shape != c.waypoints.shape or not np.array_equal(a.waypoints, c.waypoints)


def test_rrt_failures_say_why(scene):
    with pytest.raises(RRTFailure, match=r"no path after 2 iterations .* came within \d+ mm"):
        plan_rrt(scene, Q0, Q1, options=RRTOptions(max_iterations=2))
    inside = over_canvas(0.1, 0.1, -0.03)
    with pytest.raises(RRTFailure, match="start configuration collides: bristles-canvas"):
        plan_rrt(scene, inside, Q1)


def test_samples_keep_joint_6_near_its_ends(scene):
    q1 = Q1.copy()
    q1[5] = 1.0
    lower, upper = sample_box(scene, Q0, q1)
    assert lower[5] == pytest.approx(min(Q0[5], 1.0) - np.pi)
    assert upper[5] == pytest.approx(max(Q0[5], 1.0) + np.pi)
    np.testing.assert_array_equal(lower[:5], CELL.arm.lower[:5])
