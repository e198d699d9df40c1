"""The cycle's lower bound: hand numbers, a move at the limits that meets it exactly, and
planned programs that never beat it."""

from __future__ import annotations

import numpy as np
import pytest

from cell import kinematics as kin
from cell.cellfile import default_cell
from cell.contact import NO_CONTACT
from planner.motion.cycle_bound import (SPEED_SLACK, _bang_bang, cycle_lower_bounds,
                                        segment_bounds)
from planner.motion.program import Phase, Segment, Target
from rapid_programs import tiny_program

CELL = default_cell()


def test_bang_bang_against_hand_numbers():
    v, a = np.array([1.0, 1.0]), np.array([4.0, 4.0])
    # 1 rad: 0.25 rad to reach 1 rad/s, so 1/1 + 1/4 s; 0.1 rad: 2 sqrt(0.1 / 4) s
    np.testing.assert_allclose(_bang_bang(np.array([1.0, 0.1]), v, a), [1.25, 2 * 0.1 ** 0.5 / 2])


class _AtTheLimits:
    """Joint 1 from rest to rest over `distance` at its speed and acceleration limits."""

    def __init__(self, distance: float):
        self.v, self.a = CELL.arm.max_velocity[0], CELL.arm.max_acceleration[0]
        self.ramp = self.v / self.a
        self.cruise = (distance - self.v * self.ramp) / self.v
        assert self.cruise > 0

    @property
    def duration(self) -> float:
        return 2 * self.ramp + self.cruise

    def eval(self, t):
        t = np.asarray(t, float)
        up = np.minimum(t, self.ramp)
        flat = np.clip(t - self.ramp, 0.0, self.cruise)
        down = np.clip(t - self.ramp - self.cruise, 0.0, self.ramp)
        x = self.a * up ** 2 / 2 + self.v * flat + self.v * down - self.a * down ** 2 / 2
        v = self.a * up - self.a * down
        q = np.zeros((len(t), 6))
        dq = np.zeros((len(t), 6))
        q[:, 0], dq[:, 0] = x, np.where(t < self.duration, v, 0.0)
        return q, dq, np.zeros((len(t), 6))


def test_a_move_at_the_limits_meets_the_bound():
    move = _AtTheLimits(2.0)
    seg = Segment(Phase.TRAVEL, 0.0, move, (), NO_CONTACT)
    plain, at_speeds = segment_bounds(seg, CELL)
    assert plain == pytest.approx(move.duration, rel=1e-3) and at_speeds == plain


def test_the_bound_at_the_programs_speeds_is_the_tip_arc_at_that_speed():
    """Joint 1 turns 2 rad: the tip sweeps an arc of 2 r (r its distance from axis 1); at a
    stated 0.1 m/s (plus the rounding slack) that takes about 20 r s, far longer than the
    joint needs."""
    move = _AtTheLimits(2.0)
    q_end = move.eval([move.duration])[0][0]
    X = kin.fk_tcp(CELL.arm, np.zeros((1, 6)), CELL.tool.X_FT)[0]
    r = float(np.hypot(*X[:2, 3]))
    target = Target(X, q_end, "AbsJ", 0.1, None)
    seg = Segment(Phase.TRAVEL, 0.0, move, (target,), NO_CONTACT)
    plain, at_speeds = segment_bounds(seg, CELL)
    assert plain == pytest.approx(move.duration, rel=1e-3)
    assert at_speeds == pytest.approx(2.0 * r / (0.1 + SPEED_SLACK), rel=1e-3)


def test_the_bound_at_the_programs_speeds_takes_each_move_at_its_own_speed():
    """The same arc stated as two moves, the second at half the speed: each chord at its
    own speed (plus the slack) is longer than the whole arc at the faster one."""
    move = _AtTheLimits(2.0)
    q = move.eval([move.duration / 2, move.duration])[0]
    X = kin.fk_tcp(CELL.arm, np.vstack([np.zeros((1, 6)), q]), CELL.tool.X_FT)
    targets = (Target(X[1], q[0], "AbsJ", 0.1, None), Target(X[2], q[1], "AbsJ", 0.05, None))
    seg = Segment(Phase.TRAVEL, 0.0, move, targets, NO_CONTACT)
    _, at_speeds = segment_bounds(seg, CELL)
    chords = np.linalg.norm(np.diff(X[:, :3, 3], axis=0), axis=1)
    assert at_speeds == pytest.approx(chords[0] / (0.1 + SPEED_SLACK)
                                      + chords[1] / (0.05 + SPEED_SLACK), rel=1e-9)


@pytest.fixture(scope="module")
def planned():
    """Six portrait strokes planned in the default cell (TOPP-RA and ruckig timing)."""
    from cell.scene import build_scene
    from planner.motion.planning import plan_motion
    from planner.ordering.plan import make_plan
    from planner.strokes.quantise import quantise
    from planner.strokes.synthetic_sets import portrait_strokes

    size = (CELL.canvas.width, CELL.canvas.height)
    inside = [s for s in portrait_strokes(250, size, seed=1)[150:]
              if np.all(s.bounds()[0] > 0.01) and np.all(s.bounds()[1] < np.subtract(size, 0.01))]
    strokes, _ = quantise(inside[:6], size, CELL.greys)
    return plan_motion(make_plan(strokes, CELL, "greedy"), CELL, build_scene(CELL),
                       progress=False)


@pytest.mark.parametrize("which", ["synthetic", "planned"])
def test_programs_never_beat_their_bound(which, planned):
    program = tiny_program(CELL) if which == "synthetic" else planned
    for seg in program.segments:
        plain, at_speeds = segment_bounds(seg, CELL)
        assert plain <= at_speeds and plain <= seg.duration * (1 + 1e-6) + 1e-9, seg.phase
        if which == "planned":  # the synthetic program's timing ignores its stated speeds
            assert at_speeds <= seg.duration * (1 + 1e-6) + 1e-9, seg.phase
    bound, at_speeds = cycle_lower_bounds(program, CELL)
    assert bound[Phase.PAINT] > 0 and bound[Phase.TRAVEL] > 0
    if which == "planned":  # timed at the limits: not far from the floor, never below it
        assert 0.3 * program.cycle_time < sum(bound.values()) <= program.cycle_time
        assert sum(bound.values()) < sum(at_speeds.values()) <= program.cycle_time
