"""The cycle's lower bound: hand numbers, a move at the limits that meets it exactly, and
planned programs that never beat it."""

from __future__ import annotations

import numpy as np
import pytest

from cell.cellfile import default_cell
from cell.contact import NO_CONTACT
from planner.motion.cycle_bound import _bang_bang, cycle_lower_bound, segment_bound
from planner.motion.program import Phase, Segment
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
    assert segment_bound(seg, CELL) == pytest.approx(move.duration, rel=1e-3)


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
        assert segment_bound(seg, CELL) <= seg.duration * (1 + 1e-6) + 1e-9, seg.phase
    bound = cycle_lower_bound(program, CELL)
    assert bound[Phase.PAINT] > 0 and bound[Phase.TRAVEL] > 0
    if which == "planned":  # timed at the limits: not far from the floor, never below it
        assert 0.3 * program.cycle_time < sum(bound.values()) <= program.cycle_time
