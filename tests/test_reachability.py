"""TOPP-RA's passes for many paths at once, against toppra itself (Seidel's LP solver) on
the same stages: real joint paths of the cell, timed as `planner.motion.timing` builds
them, and random problems, feasible and not."""

from __future__ import annotations

import numpy as np
import pytest

from cell.cellfile import load_cell
from cell.frames import tool_down
from planner.motion import path_ik, reachability, timing

toppra = pytest.importorskip("toppra")


@pytest.fixture(scope="module")
def cell():
    return load_cell(None)


def _poses(cell, points, yaws):
    X = np.concatenate([tool_down(np.asarray(p)[None], yaw) for p, yaw in zip(points, yaws)])
    (r,) = path_ik.solve_paths(cell, [X])
    assert r.ok, r.failure
    return r.q


def _timings(cell) -> list[timing._PathTiming]:
    """A stroke (approach, paint, lift-off), a brush turning on the spot, and a line
    with a speed profile, with timing's own gridpoints."""
    z, m = cell.canvas.X_BC[2, 3], cell.motion
    f = np.linspace(0.0, 1.0, 30)[:, None]
    down, end = np.array([0.40, -0.05, z - 0.005]), np.array([0.40, 0.07, z - 0.005])
    q_a = _poses(cell, [down + [0, 0, 0.02], down + [0, 0, 0.01], down], [0.2] * 3)
    q_p = _poses(cell, down + f * (end - down), 0.2 + 0.7 * f[:, 0])
    q_r = _poses(cell, [end, end + [0, 0, 0.01], end + [0, 0, 0.02]], [0.9] * 3)
    stroke = [timing.Piece(q_a, m.approach_speed), timing.Piece(q_p, m.paint_speed),
              timing.Piece(q_r, m.approach_speed)]
    turn = [timing.Piece(_poses(cell, [down] * 12, np.linspace(0.0, 2.5, 12)), m.paint_speed)]
    a, b = np.array([0.30, -0.15, z + 0.05]), np.array([0.45, 0.15, z + 0.05])
    q = _poses(cell, a + f * (b - a), [0.0] * 30)
    profile = 0.05 + 0.1 * np.sin(np.linspace(0.0, np.pi, len(q))) ** 2
    line = [timing.Piece(q, float(profile.max()), profile)]
    return [timing._PathTiming(cell.arm, cell.tool.X_FT, pieces, "", timing.GRID_STEP)
            for pieces in (stroke, turn, line)]


class _Rows(toppra.constraint.LinearConstraint):
    """A problem's rows lo <= a u + b x <= hi (and its bounds on x) as a toppra constraint."""

    def __init__(self, problem: reachability.Problem, x_hi: np.ndarray | None = None):
        super().__init__()
        self.problem, self.x_hi, self.dof = problem, x_hi, 6

    def compute_constraint_params(self, path, g):
        p = self.problem
        eye = np.eye(p.a.shape[1])
        F = np.broadcast_to(np.vstack([eye, -eye]), (len(g), 2 * len(eye), len(eye)))
        bounds = np.minimum(np.hstack([p.hi, -p.lo]), 1e15)  # no bound: a far one
        x = None if self.x_hi is None else np.column_stack([np.zeros(len(g)), self.x_hi])
        return p.a, p.b, np.zeros_like(p.a), F, bounds, None, x


def _toppra(path, problem: reachability.Problem, constraints: list) -> np.ndarray | None:
    algo = toppra.algorithm.TOPPRA([_Rows(problem, problem.x_hi), *constraints], path,
                                   gridpoints=problem.g, solver_wrapper="seidel")
    algo.compute_parameterization(0.0, 0.0)
    return algo.problem_data.sd_vec


def test_the_profiles_are_toppras_and_each_path_gets_the_same_alone_or_together(cell):
    timings = _timings(cell)
    problems = [t.problem() for t in timings]
    together = reachability.solve(problems)
    for t, problem, result in zip(timings, problems, together):
        (alone,) = reachability.solve([problem])
        assert np.array_equal(alone.x, result.x)  # the same numbers, whatever the batch
        # toppra's own joint velocity constraint, beside the acceleration and TCP rows
        velocity = toppra.constraint.JointVelocityConstraint(
            cell.arm.max_velocity * timing.JOINT_SAFETY)
        sd = _toppra(t.path, t.problem(timing._LIMITS[1:]), [velocity])
        assert sd is not None
        ours = np.sqrt(result.x)
        assert np.abs(ours - sd).max() <= 1e-9 * max(1.0, sd.max())
        assert ours.max() > 0.01  # the paths move


class _Line:
    """The path toppra asks for beside rows given outright: only its length matters."""

    dof = 6

    def __init__(self, end):
        self.path_interval = np.array([0.0, end])


def _agree_with_toppra(problems) -> int:
    """Solved together, each problem's profile is toppra's, or both find none; how many
    have one."""
    feasible = 0
    for problem, result in zip(problems, reachability.solve(problems)):
        sd = _toppra(_Line(problem.g[-1]), problem, [])
        assert (sd is None) == (result.x is None)
        if sd is not None:
            feasible += 1
            assert np.abs(np.sqrt(result.x) - sd).max() <= 1e-8 * max(1.0, sd.max())
    return feasible


def test_random_problems_agree_with_toppra_feasible_or_not():
    rng = np.random.default_rng(3)
    problems = []
    for n in rng.integers(2, 60, size=40):
        step = rng.uniform(1e-3, 2e-2, n) if len(problems) % 2 else \
            2.0 ** -rng.integers(6, 10, n)  # exact: the parallel rows below exactly parallel
        g = np.concatenate([[0.0], np.cumsum(step)])
        a = rng.normal(0.0, 2.0, (n + 1, 4))
        a[rng.random(a.shape) < 0.1] = 0.0  # rows that bound x alone
        b = rng.normal(0.0, 3.0, (n + 1, 4))
        hi = rng.uniform(0.5, 5.0, (n + 1, 4))
        lo = np.where(rng.random((n + 1, 4)) < 0.5, -np.inf, -hi)
        lo[:, 2] = np.where(rng.random(n + 1) < 0.05, 0.3, lo[:, 2])  # sometimes a floor
        x_hi = rng.uniform(0.01, 4.0, n + 1)
        # a row parallel to the next stage's: lo <= x + 2 delta u = x_i+1 <= hi (hi < 0, or
        # lo above what the next stage allows: none)
        a[:, 3], b[:, 3] = 2 * np.append(np.diff(g), 1.0), 1.0
        hi[:, 3] = rng.uniform(-0.01, 3.0, n + 1)
        lo[:, 3] = np.where(rng.random(n + 1) < 0.03, rng.uniform(0.0, 2.0, n + 1), -np.inf)
        hi[:, 3] = np.maximum(hi[:, 3], lo[:, 3])
        problems.append(reachability.Problem(g, a, b, lo, hi, np.zeros(n + 1), x_hi))
    assert 5 <= _agree_with_toppra(problems) <= 35  # both kinds were tried


def test_parallel_rows_are_kept():
    """Row 0 is x_1 = x_0 + 2 delta u (delta a power of two: exactly parallel to the next
    stage's rows) at most -0.01: no motion; at least 0.5 where x_1 <= 0.1: none; at most
    0.3: a motion. Row 1, u + x, parallel to itself: at most 0.1 and at least 0.5 in the
    last problem: none. (np.tile copies: each problem's arrays are its own.)"""
    g = np.array([0.0, 0.25, 0.5])

    def problem(lo, hi):
        return reachability.Problem(g, np.tile([0.5, 1.0], (3, 1)), np.ones((3, 2)),
                                    np.tile(lo, (3, 1)), np.tile(hi, (3, 1)), np.zeros(3),
                                    np.array([1.0, 0.1, 1.0]))

    free = (-np.inf, np.inf)
    problems = [problem(*np.transpose([row0, free]))
                for row0 in ((-np.inf, -0.01), (0.5, np.inf), (-np.inf, 0.3), (-np.inf, 0.3))]
    problems[3].lo[0, 1], problems[3].hi[0, 1] = 0.5, 0.1  # at stage 0 alone
    problems[3].x_hi[1] = 1.0  # so that only the row itself says it (not with x_1's bound)
    assert [r.x is None for r in reachability.solve(problems)] == [True, True, False, True]
    assert _agree_with_toppra(problems) == 1


def test_a_problem_needs_two_gridpoints():
    one = np.zeros((1, 1))
    with pytest.raises(ValueError, match="two gridpoints"):
        reachability.solve([reachability.Problem(np.zeros(1), one, one, one - 1, one + 1,
                                                 np.zeros(1), np.ones(1))])
