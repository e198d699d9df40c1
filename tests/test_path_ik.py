"""IK along tool paths: one configuration per path, joint 6 unwrapped, continuity, failures.

References: forward kinematics (tested against Drake in test_kinematics) for round trips,
RAPID confdata computed from the joint angles for "one configuration", the reach geometry
of the arm for which poses must fail, and dense joint-space interpolation for continuity.
"""

from __future__ import annotations

import numpy as np
import pytest

from cell.contact import CANVAS
from cell import kinematics as kin
from cell.cellfile import load_cell
from cell.confdata import confdata
from planner.motion import path_ik
from planner.motion.toolpath import stroke_motion
from cell.frames import rotation_between, tool_down
from planner.strokes.synthetic_sets import portrait_strokes, random_strokes


def test_rotations_between_poses_are_scipy_slerp():
    """The densified poses turn as scipy's Slerp (a different implementation) has it: random
    pairs, equal pairs, pairs a hair apart and pairs just short of a half turn."""
    from scipy.spatial.transform import Rotation, Slerp

    rng = np.random.default_rng(11)
    R_a = Rotation.random(400, random_state=12)
    turns = np.concatenate([Rotation.random(100, random_state=13).as_rotvec(),
                            np.zeros((100, 3)), rng.normal(size=(100, 3)) * 1e-9,
                            _unit(rng.normal(size=(100, 3))) * (np.pi - 1e-6)])
    R_b = R_a * Rotation.from_rotvec(turns)
    f = np.concatenate([[0.0, 1.0], rng.random(398)])
    got = rotation_between(R_a.as_matrix(), R_b.as_matrix(), f)
    for i in range(len(f)):
        ref = Slerp([0.0, 1.0], Rotation.concatenate([R_a[i], R_b[i]]))(f[i]).as_matrix()
        np.testing.assert_allclose(got[i], ref, atol=1e-12, err_msg=f"pair {i}")


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=1, keepdims=True)


@pytest.fixture(scope="module")
def cell():
    return load_cell(None)


@pytest.fixture(scope="module")
def solved(cell):
    size = (cell.canvas.width, cell.canvas.height)
    strokes = portrait_strokes(120, size, seed=3)[60:] + random_strokes(30, size, seed=4)
    motions = [stroke_motion(cell, s) for s in strokes]
    return motions, path_ik.solve_paths(cell, [m.X_BT for m in motions])


def test_every_sample_reproduces_its_pose_and_inputs_are_the_tool_path(cell, solved):
    motions, results = solved
    assert all(r.ok for r in results), [str(r.failure) for r in results if not r.ok]
    for m, r in zip(motions, results):
        X = kin.fk_tcp(cell.arm, r.q, cell.tool.X_FT)
        dp, angle = kin.pose_error(X, r.X_BT)
        assert dp.max() < 1e-9 and angle.max() < 1e-9
        q_in, X_in = r.at_inputs()
        assert len(X_in) == len(m.X_BT)
        # the same position and brush axis; the flat brush may be turned half a turn
        assert np.allclose(X_in[:, :3, 3], m.X_BT[:, :3, 3], atol=1e-12)
        assert np.allclose(X_in[:, :3, 2], m.X_BT[:, :3, 2], atol=1e-12)
        sign = -1.0 if r.flipped else 1.0
        assert np.allclose(X_in[:, :3, 0], sign * m.X_BT[:, :3, 0], atol=1e-12)
    assert any(r.flipped for r in results) and not all(r.flipped for r in results)


def test_one_configuration_per_path_and_joint6_inside_its_limits(cell, solved):
    _, results = solved
    arm = cell.arm
    for r in results:
        cfx = confdata(arm, r.q)[:, 3]
        assert np.all(cfx == r.branch), "a configuration change inside a path"
        assert arm.within_limits(r.q).all()
        assert np.abs(r.q[:, 4]).min() >= arm.singularity_margin
        assert np.abs(r.q[:, 5]).max() <= arm.upper[5] - path_ik.Q6_MARGIN + 1e-9
    # consecutive paths keep joint 6 close (the flip reaches any yaw within a quarter turn,
    # up to a yaw step), unless the closer half turn would leave the margin to the limits
    lo, hi = arm.lower[5] + path_ik.Q6_MARGIN, arm.upper[5] - path_ik.Q6_MARGIN
    closer_blocked = 0
    for a, b in zip(results[:-1], results[1:]):
        jump = b.q[0, 5] - a.q[-1, 5]
        if abs(jump) > np.pi / 2 + np.radians(10):
            other = b.q[:, 5] - np.sign(jump) * np.pi
            assert other.min() < lo or other.max() > hi, "a closer joint-6 turn was free"
            closer_blocked += 1
    assert closer_blocked < len(results) // 10


def test_joint_path_follows_the_tool_path_between_samples(cell, solved):
    """Linear joint interpolation, 8 points per interval, stays on the Cartesian polyline
    (independent of the refinement's own midpoint test)."""
    motions, results = solved
    for m, r in zip(motions, results):
        f = np.linspace(0.0, 1.0, 9)[1:-1]
        q = (r.q[:-1, None] * (1 - f[:, None]) + r.q[1:, None] * f[:, None]).reshape(-1, 6)
        p = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3]
        a, b = m.X_BT[:-1, :3, 3], m.X_BT[1:, :3, 3]
        d = b - a
        t = np.clip(np.einsum("pk,sk->ps", p, d) - np.einsum("sk,sk->s", a, d), 0, None)
        t = np.minimum(t / np.maximum(np.einsum("sk,sk->s", d, d), 1e-18), 1.0)
        dist = np.linalg.norm(p[:, None] - (a + t[..., None] * d), axis=2).min(axis=1)
        assert dist.max() < 2.5 * path_ik.DEVIATION
        assert np.abs(np.diff(r.q, axis=0)).max() <= path_ik.MAX_JOINT_STEP


def test_an_unreachable_pose_fails_at_that_point(cell):
    """A line running away from the robot: the first pose whose wrist centre is beyond the
    arm's stretched length is the failure point."""
    x = np.linspace(0.35, 0.75, 41)
    X = tool_down(np.column_stack([x, np.zeros_like(x), np.full_like(x, 0.12)]), 0.0)
    (r,) = path_ik.solve_paths(cell, [X])
    assert not r.ok
    o = cell.arm.joint_origins
    wrist = X[:, :3, 3] + [0.0, 0.0, cell.tool.X_FT[2, 3] + o[5, 0]]
    reach = np.linalg.norm(o[2]) + np.hypot(o[3, 0] + o[4, 0], o[3, 2] + o[4, 2])
    beyond = np.hypot(wrist[:, 0], wrist[:, 2] - o[1, 2]) > reach
    assert r.failure.point == int(np.argmax(beyond))
    assert r.failure.why in ("out of reach", "elbow singularity")


def test_a_path_over_the_base_axis_fails_as_a_shoulder_singularity(cell):
    y = np.linspace(-0.1, 0.1, 21)
    X = tool_down(np.column_stack([np.full_like(y, 0.0), y, np.full_like(y, 0.3)]), 0.0)
    (r,) = path_ik.solve_paths(cell, [X])
    assert not r.ok
    wrist_radius = np.abs(y)  # the wrist centre is straight above the TCP
    assert r.failure.point == int(np.argmax(wrist_radius < cell.arm.shoulder_margin))
    assert "shoulder singularity" in r.failure.why


def test_collisions_are_reported_with_the_bodies(cell):
    """The brush pushed deeper into the canvas than its bristles are long: the holder hits
    the board, which 'paint' does not allow (only the bristles may touch the canvas)."""
    from cell.scene import build_scene

    scene = build_scene(cell)
    top = cell.canvas.X_BC[2, 3]
    X = tool_down(np.array([[0.45, 0.0, top + 0.05], [0.45, 0.0, top - 0.03]]), 0.0)
    (ok,) = path_ik.solve_paths(cell, [X[:1]], scene, [CANVAS])
    assert ok.ok
    (r,) = path_ik.solve_paths(cell, [X], scene, [CANVAS])
    assert not r.ok and r.failure.kind == "collision" and r.failure.why.startswith("collision")
    assert "brush_holder with canvas" in r.failure.why
    assert r.failure.point == 0  # the densified samples between the two poses collide


def test_collision_samples_are_never_farther_apart_than_the_step():
    rng = np.random.default_rng(0)
    q = np.cumsum(rng.uniform(0, 0.002, (500, 6)) * rng.choice([0.1, 5.0], (500, 1)), axis=0)
    keep = path_ik.thin_for_collisions(q)
    assert keep[0] == 0 and keep[-1] == len(q) - 1
    step = np.abs(np.diff(q, axis=0)).max(axis=1)
    for a, b in zip(keep[:-1], keep[1:]):
        assert np.abs(q[b] - q[a]).max() <= path_ik.COLLISION_STEP + step[b - 1] + 1e-12
    slow = step < 0.0005  # a tenth of the motion: most of these samples are skipped
    assert np.isin(np.flatnonzero(slow) + 1, keep).mean() < 0.5


def test_solving_in_parts_is_solving_at_once(cell, solved):
    """`solve_path_parts` carries the branch and joint 6 across parts: any split gives the
    same samples, branches and failures as one call (`bristle check` solves in parts)."""
    motions, whole = solved
    paths = [m.X_BT for m in motions]
    for cuts in ([4], [14, 22, 50], [84]):
        fresh = path_ik.solve_paths(cell, paths[cuts[0]:])  # no continuity: other joint-6 turns
        assert any(not np.array_equal(a.q, b.q) for a, b in zip(fresh, whole[cuts[0]:]))
        bounds = [0, *cuts, len(paths)]
        parts = [paths[a:b] for a, b in zip(bounds[:-1], bounds[1:])]
        got = [p for part in path_ik.solve_path_parts(cell, parts) for p in part]
        assert len(got) == len(whole)
        for a, b in zip(got, whole):
            assert (a.ok, a.branch, a.flipped) == (b.ok, b.branch, b.flipped)
            assert np.array_equal(a.q, b.q) and np.array_equal(a.source, b.source)


def test_collision_hits_name_the_sample_and_bodies_and_fail_only_those_paths(cell):
    """`collision_hits` (what `bristle check`'s worker returns) and `with_collisions` give
    what the in-process check gives: the colliding path failed at its first colliding
    sample, the free one kept."""
    from cell.scene import build_scene

    scene = build_scene(cell)
    top = cell.canvas.X_BC[2, 3]
    free = tool_down(np.array([[0.45, 0.0, top + 0.05], [0.45, 0.05, top + 0.05]]), 0.0)
    deep = tool_down(np.array([[0.45, 0.0, top + 0.05], [0.45, 0.0, top - 0.03]]), 0.0)
    paths = path_ik.solve_paths(cell, [free, deep])
    hits = path_ik.collision_hits(scene, [p.q for p in paths], [CANVAS, CANVAS])
    assert hits[0] is None and "brush_holder with canvas" in hits[1][1]
    assert not scene.free_mask(paths[1].q[hits[1][0]], CANVAS)[0]
    assert scene.free_mask(paths[1].q[:hits[1][0]], CANVAS).all()  # the first one
    checked = path_ik.with_collisions(paths, hits)
    reference = path_ik.solve_paths(cell, [free, deep], scene, [CANVAS, CANVAS])
    assert checked[0] is paths[0]
    assert str(checked[1].failure) == str(reference[1].failure)
