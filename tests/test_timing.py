"""TOPP-RA timing: limits hold on dense samples, the TCP runs at its speed, rests at joins.

References: forward kinematics of the sampled joint trajectory for the TCP speed (not the
path's own |dp/ds|), finite differences of the sampled positions for the velocities, and
closed-form lower bounds on the duration (length / speed, joint travel / joint speed).
"""

from __future__ import annotations

import numpy as np
import pytest

from cell import kinematics as kin
from cell.cellfile import load_cell
from planner.motion import path_ik, timing
from planner.motion.joint_path import tcp_rate
from cell.frames import tool_down


@pytest.fixture(scope="module")
def cell():
    return load_cell(None)


def _line(cell, a, b, yaw=(0.0, 0.0), n=30):
    """IK samples of a straight TCP line from a to b (brush down), yaw interpolated."""
    f = np.linspace(0.0, 1.0, n)
    p = np.asarray(a) + f[:, None] * (np.asarray(b) - np.asarray(a))
    X = np.concatenate([tool_down(p[i:i + 1], yaw[0] + fi * (yaw[1] - yaw[0]))
                        for i, fi in enumerate(f)])
    (r,) = path_ik.solve_paths(cell, [X])
    assert r.ok, r.failure
    return r.q


def _sample(traj, rate=2000.0):
    t = np.linspace(0.0, traj.duration, int(traj.duration * rate) + 2)
    return (t, *traj.eval(t))


def _tcp_speed(cell, q, t):
    p = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3]
    return np.linalg.norm(np.diff(p, axis=0), axis=1) / np.diff(t)


def test_stroke_chain_keeps_every_limit_and_paints_at_the_paint_speed(cell):
    z = cell.canvas.X_BC[2, 3]
    hover = [0.40, -0.05, z + 0.015]
    down, end = [0.40, -0.05, z - 0.005], [0.40, 0.07, z - 0.005]
    q_a = _line(cell, hover, down, yaw=(0.2, 0.2), n=3)
    q_p = _line(cell, down, end, yaw=(0.2, 0.9))
    q_r = _line(cell, end, [0.40, 0.07, z + 0.015], yaw=(0.9, 0.9), n=3)
    m = cell.motion
    pieces = [timing.Piece(q_a, m.approach_speed), timing.Piece(q_p, m.paint_speed),
              timing.Piece(q_r, m.approach_speed)]
    traj = timing.time_pieces(cell.arm, cell.tool.X_FT, pieces)
    t, q, qd, qdd = _sample(traj)
    arm = cell.arm
    assert np.abs(qd / arm.max_velocity).max() <= 1.0
    assert np.abs(qdd / arm.max_acceleration).max() <= 1.0
    assert arm.within_limits(q).all()
    # velocities are the derivative of the positions (the evaluation is consistent), up to
    # the acceleration steps between TOPP-RA's constant-acceleration intervals
    fd = np.diff(q, axis=0) / np.diff(t)[:, None]
    step = np.diff(t).max() * arm.max_acceleration.max()
    assert np.abs(fd - 0.5 * (qd[1:] + qd[:-1])).max() < step
    # rests at the joins, exact ends
    j = traj.join_times
    _, qd_j, _ = traj.eval(j)
    assert np.abs(qd_j).max() < 1e-9
    assert np.allclose(traj.eval(j)[0], [q_a[0], q_p[0], q_r[0], q_r[-1]], atol=1e-12)
    # TCP speed from FK: within each piece's limit, and at the paint speed along the stroke
    v = _tcp_speed(cell, q, t)
    mid = 0.5 * (t[1:] + t[:-1])
    for k, limit in enumerate([m.approach_speed, m.paint_speed, m.approach_speed]):
        inside = (mid > j[k]) & (mid < j[k + 1])
        assert v[inside].max() <= limit * 1.001
    painting = (mid > j[1] + 0.1) & (mid < j[2] - 0.1)
    assert v[painting].min() >= 0.95 * m.paint_speed
    length = np.linalg.norm(np.subtract(end, down))
    assert length / m.paint_speed <= j[2] - j[1] <= length / m.paint_speed + 0.15


def test_a_turn_in_place_is_limited_by_joint_six(cell):
    """Turning the brush half a turn on the spot: no TCP motion, so joint 6's speed and
    acceleration bind; the duration is at least the bang-bang time of the turn."""
    p = [0.38, 0.0, cell.canvas.X_BC[2, 3] + 0.015]
    q = _line(cell, p, p, yaw=(0.0, np.pi), n=40)
    traj = timing.time_pieces(cell.arm, cell.tool.X_FT, [timing.Piece(q, 0.1)])
    t, _, qd, qdd = _sample(traj)
    arm = cell.arm
    turn = abs(q[-1, 5] - q[0, 5])
    v, a = arm.max_velocity[5], arm.max_acceleration[5]
    bang = turn / v + v / a if turn > v * v / a else 2 * np.sqrt(turn / a)
    assert traj.duration >= bang
    assert traj.duration <= 1.3 * bang / timing.JOINT_SAFETY
    assert np.abs(qd[:, 5]).max() <= v and np.abs(qd[:, 5]).max() >= 0.9 * v
    assert np.abs(qdd / arm.max_acceleration).max() <= 1.0


@pytest.mark.parametrize("height, length, speed", [(0.02, 0.18, 0.5), (0.01, 0.02, 0.05)])
def test_a_stop_costs_what_the_programs_model_gives_it(cell, height, length, speed):
    """The rests ramp with the controller's jerk: a straight move down from rest to rest
    takes what the program's cycle-time model (`postprocess.rapid.cycle_time`: its slowest
    joint's jerk-limited rest-to-rest time) gives the same move, within 4 %. Without the
    ramps TOPP-RA is 17 % (fast, 180 mm) and 9 % (slow, 20 mm) quicker."""
    from postprocess.rapid.cycle_time import move_time

    z = cell.canvas.X_BC[2, 3] + height
    q = _line(cell, [0.40, -0.05, z + length], [0.40, -0.05, z], n=40)
    traj = timing.time_pieces(cell.arm, cell.tool.X_FT, [timing.Piece(q, speed)])
    p = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3]
    written = move_time(cell.arm, q, p, 0.0, speed * 1e3, 1e4, True, True, True)
    assert abs(traj.duration / written - 1) < 0.04


def test_windows_and_holds_are_trajectories(cell):
    z = cell.canvas.X_BC[2, 3] + 0.02
    q = _line(cell, [0.35, 0.0, z], [0.35, 0.05, z])
    traj = timing.time_pieces(cell.arm, cell.tool.X_FT, [timing.Piece(q[:15], 0.1),
                                                         timing.Piece(q[14:], 0.05)])
    w0, w1 = traj.window(0), traj.window(1)
    assert w0.duration + w1.duration == pytest.approx(traj.duration)
    assert np.allclose(w0.eval(np.array([w0.duration]))[0], w1.eval(np.zeros(1))[0])
    hold = timing.Hold(q[0], 0.3)
    qh, vh, ah = hold.eval(np.linspace(0, 0.3, 5))
    assert hold.duration == 0.3 and np.all(qh == q[0]) and not vh.any() and not ah.any()


def test_bad_pieces_are_refused(cell):
    q = np.zeros((3, 6)) + [0.0, 0.3, 0.3, 0.0, 1.0, 0.0]
    with pytest.raises(ValueError, match="piece 0"):
        timing.time_pieces(cell.arm, cell.tool.X_FT, [timing.Piece(q, 0.1)])
    moving = q + np.linspace(0, 0.1, 3)[:, None]
    with pytest.raises(ValueError, match="piece 1 does not start where piece 0 ends"):
        timing.time_pieces(cell.arm, cell.tool.X_FT,
                           [timing.Piece(moving, 0.1), timing.Piece(moving + 0.01, 0.1)])
    with pytest.raises(ValueError, match="speed"):
        timing.time_pieces(cell.arm, cell.tool.X_FT,
                           [timing.Piece(q + np.linspace(0, 0.1, 3)[:, None], 0.0)])


def test_an_untimeable_path_names_the_limit_that_fails(cell, monkeypatch):
    """A joint acceleration band made empty (its upper end under its lower): TimingError
    names that limit alone, the path's label and where it first fails; in a batch, the
    first failing path's error is raised and its neighbours' are not."""
    z = cell.canvas.X_BC[2, 3]
    q = _line(cell, [0.40, -0.05, z - 0.005], [0.40, 0.05, z - 0.005], n=20)
    rows = timing._acceleration_rows

    def empty_band(*args):
        a, b, lo, hi = rows(*args)
        return a, b, lo, lo - 1.0

    monkeypatch.setattr(timing, "_acceleration_rows", empty_band)
    with pytest.raises(timing.TimingError, match=r"stroke 7: TOPP-RA: the joint acceleration "
                                                  r"limit alone admits no motion at gridpoint"):
        timing.time_paths(cell.arm, cell.tool.X_FT, [([timing.Piece(q, 0.1)], "stroke 7"),
                                                     ([timing.Piece(q, 0.1)], "stroke 8")])


def test_tcp_rate_is_the_derivative_of_forward_kinematics(cell):
    rng = np.random.default_rng(5)
    q = rng.uniform(cell.arm.lower, cell.arm.upper, (200, 6))
    dq = rng.normal(size=(200, 6))
    h = 1e-6
    p = lambda x: kin.fk_tcp(cell.arm, x, cell.tool.X_FT)[:, :3, 3]  # noqa: E731
    fd = np.linalg.norm(p(q + h * dq) - p(q - h * dq), axis=1) / (2 * h)
    assert np.allclose(tcp_rate(cell.arm, cell.tool.X_FT, q, dq), fd, rtol=1e-6, atol=1e-9)


# One pass of an over-wide portrait stroke (planner.strokes.synthetic_sets.portrait_rows(250, seed=0),
# stroke 214, first of its 2 passes), mm: a dense polyline whose tool path, with its
# vertices blended as corners (SMOOTH_TURN 0: as for vertices that turn more), has pose
# pairs about 1 um apart at the vertices, where the yaw rate changes.
PASS_214 = [[153.3664, 96.5133], [148.416, 93.4055], [147.3312, 92.7018], [146.2724, 91.9694],
            [145.2394, 91.208], [144.2321, 90.4176], [143.2502, 89.5981], [142.2934, 88.7493],
            [141.3618, 87.8711], [140.455, 86.9632], [139.573, 86.0255], [138.7156, 85.0578],
            [137.8827, 84.0598], [137.0743, 83.0314], [136.2903, 81.9723], [135.5306, 80.8824],
            [134.7952, 79.7614], [134.0842, 78.6092], [133.3976, 77.4254], [132.7353, 76.2101],
            [131.4842, 73.684], [130.3315, 71.0296], [129.2779, 68.246], [127.3351, 62.7333]]


def test_near_duplicate_samples_at_yaw_kinks_are_timed(cell, monkeypatch):
    """Taken as spline knots, such near-duplicate poses bend the joint path without bound
    (TOPP-RA then cannot keep the limits between gridpoints); merged, the pass is timed
    within every limit and stays on its poses."""
    from planner.motion.toolpath import stroke_motion
    from planner.strokes import centreline
    from planner.strokes.stroke import POLYLINE, Stroke

    monkeypatch.setattr(centreline, "SMOOTH_TURN", 0.0)
    pts = np.array(PASS_214) * 1e-3
    stroke = Stroke(POLYLINE, pts, np.full(len(pts), 3.5999e-3), 0.5, index=214)
    m = stroke_motion(cell, stroke)
    (r,) = path_ik.solve_paths(cell, [m.X_BT])
    gaps = np.linalg.norm(np.diff(m.X_BT[:, :3, 3], axis=0), axis=1)
    assert (gaps < 1e-5).sum() > 10  # the pattern this test is about
    stops = [int(np.flatnonzero(r.source == s)[0]) for s in m.stops]
    pieces = [timing.Piece(r.q[a:b + 1], v) for a, b, v in zip(stops[:-1], stops[1:], m.speeds)]
    traj = timing.time_pieces(cell.arm, cell.tool.X_FT, pieces)
    t, q, qd, qdd = _sample(traj)
    assert np.abs(qd / cell.arm.max_velocity).max() <= 1.0
    assert np.abs(qdd / cell.arm.max_acceleration).max() <= 1.0
    p = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3]
    poses = m.X_BT[:, :3, 3]
    assert np.linalg.norm(p[:, None] - poses[None], axis=2).min(axis=0).max() < 2e-4


def test_a_peak_between_the_interval_samples_is_split_away(cell):
    """A stroke of a held-out set whose timing, checked at the interval samples only,
    peaked 0.04 % over a joint limit between them (the dense check found such peaks): with
    intervals split where a sample comes near a limit, 4 kHz samples keep every limit."""
    import json
    from pathlib import Path

    case = json.loads((Path(__file__).parent / "cases" /
                       "timing_peak_between_samples.json").read_text())
    pieces = [timing.Piece(np.array(p["q_rad"]), p["speed_m_s"]) for p in case["pieces"]]
    traj = timing.time_pieces(cell.arm, cell.tool.X_FT, pieces)
    _, _, qd, qdd = _sample(traj, rate=4000.0)
    assert np.abs(qd / cell.arm.max_velocity).max() <= 1.0
    assert np.abs(qdd / cell.arm.max_acceleration).max() <= 1.0
