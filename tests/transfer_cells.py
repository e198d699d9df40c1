"""Test cells and poses for the transfer and RRT tests, and the independent transfer check.

Cells: the default cell, plus walls between the canvas (x 0.25..0.5 m, y -0.125..0.125 m)
and the paint cups (y 0.32..0.42 m): a low wall that a lift-over clears and a wall too tall
to lift over (higher than the arm can raise the brush), which only a detour around its
inner end passes. The independent check samples a timed transfer at 250 Hz and checks
every sample with the scene's boolean collision check (not `planner.motion.sweep`), the limits
by finite differences, and the ends.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from cell.contact import NO_CONTACT
from cell import kinematics as kin
from cell.cellfile import default_cell
from cell.layout import Cell, ObstacleSpec
from cell.frames import tool_down
from planner.motion.ruckig_move import MoveLimits

CELL = default_cell()
Q_REF = np.zeros(6)


def box(name: str, lo, hi) -> ObstacleSpec:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    X = np.eye(4)
    X[:3, 3] = (lo + hi) / 2
    return ObstacleSpec(name=name, shape="box", X_BO=X, size=hi - lo)


def with_obstacles(*obstacles: ObstacleSpec) -> Cell:
    return dataclasses.replace(CELL, obstacles=CELL.obstacles + obstacles)


LOW_WALL = with_obstacles(box("low wall", [0.25, 0.19, 0.0], [0.5, 0.21, 0.25]))
TALL_WALL = with_obstacles(box("tall wall", [0.3, 0.19, 0.0], [0.7, 0.21, 0.8]))


def brush_at(p_B, yaw: float = 0.0, R_BS=np.eye(3), cell: Cell = CELL) -> np.ndarray:
    """A valid configuration with the brush tip at p_B pointing along -z of R_BS."""
    X = tool_down(p_B, yaw, np.asarray(R_BS, float))
    q, index = kin.nearest_solution(kin.solve_ik_tcp(cell.arm, X, cell.tool.X_FT), Q_REF)
    assert index[0] >= 0, f"test setup: no IK solution at {p_B}"
    return q[0]


def over_canvas(u: float, v: float, h: float, yaw: float = 0.0) -> np.ndarray:
    c = CELL.canvas
    return brush_at(c.X_BC[:3, :3] @ [u, v, h] + c.X_BC[:3, 3], yaw, c.X_BC[:3, :3])


def in_cup(index: int, height: float) -> np.ndarray:
    """Brush over paint cup `index`, tip `height` above its inside bottom."""
    cup = CELL.paint_cups[index]
    return brush_at(cup.p_BO + [0.0, 0.0, cup.wall + height])


def independent_check(scene, transfer, q_start, q_goal, rate: float = 250.0) -> dict:
    """Sample the transfer at `rate` and check it; returns the largest limit ratios."""
    cell = scene.cell
    traj = transfer.trajectory
    T = traj.duration
    t = np.append(np.arange(0.0, T, 1.0 / rate), T)
    q, qd, qdd = traj.eval(t)
    assert np.array_equal(q[0], q_start) and np.array_equal(q[-1], q_goal), "ends not exact"
    np.testing.assert_array_equal(qd[[0, -1]], 0.0)
    for t0, t1, contact in transfer.contacts:
        span = (t >= t0) & (t <= t1)
        free = scene.free_mask(q[span], contact)
        assert free.all(), f"collision under {contact!r} at t = {t[span][~free][0]:.3f} s"
        if contact != NO_CONTACT:  # an end move: out of contact once out
            out = scene.free_mask(q[span])
            out = out if t0 == 0.0 else out[::-1]
            assert out[-1] and np.all(np.diff(out.astype(int)) >= 0), "brush re-enters contact"
    assert np.all(cell.arm.within_limits(q, tol=1e-9)), "joint limit"
    dt = np.diff(t)
    p = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3]
    ratios = {
        "velocity": np.max(np.abs(qd) / cell.arm.max_velocity),
        "acceleration": np.max(np.abs(qdd) / cell.arm.max_acceleration),
        "jerk": np.max(np.abs(np.diff(qdd, axis=0)) / dt[:, None]
                       / MoveLimits.for_arm(cell.arm).max_jerk),
        "tcp_speed": np.max(np.linalg.norm(np.diff(p, axis=0), axis=1) / dt)
        / cell.motion.travel_speed,
    }
    for name, value in ratios.items():
        assert value <= 1.0 + 1e-6, f"{name} ratio {value:.6f} > 1"
    return ratios
