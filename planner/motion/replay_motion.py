"""A recorded brush motion as a tool motion on the canvas: the artist's tip path and brush
orientation, tilt and roll included, placed at its cell.

The sheet frame of a recording and the canvas frame share their axes (origin at the lower
left, x along the width, y along the height, z out of the surface), so a frame's tool pose
in the canvas frame is the recorded R_ST with the tip at the cell centre plus the recorded
offset; z below 0 is the press. The motion hovers over its first frame at the travel
height (or higher, where the recording starts higher) with the first frame's orientation,
comes down to it, replays every frame, and goes up from the last frame the same way
(`planner.motion.tool_motion.canvas_motion`). Travel height, not the approach height of a
stroke: a program resumed before a replay comes down onto it from the travel height
(`GoEntry` in the RAPID post), and a tilted brush held there is not always in reach, so the
hover pose is part of the planned, checked path.

Speed. A motion with no time base (the paper's layout) is replayed at the cell's paint
speed. A timed one keeps its recorded TCP speed profile, slowed by one factor `s` >= 1 per
motion where the arm's joint limits need it (`time_scale`): the profile is the TOPP-RA
speed limit along the path, so the replay follows the artist's speeds, divided by s,
wherever the joint acceleration allows, and comes to rest at the ends.
"""

from __future__ import annotations

import numpy as np

from cell.layout import Cell
from planner.brush_motions.motion import BrushMotion
from planner.motion.program import Phase
from planner.motion.tool_motion import ToolMotion, canvas_motion
from planner.ordering.operations import HandPaint, Replay

MIN_SPEED = 0.002  # m/s: the slowest TCP speed a profile asks for (a pause is not a stop)
HOVER_ABOVE_START = 0.005  # m over a recording's first frame, where that is above travel height


def placed_poses(motion: BrushMotion, centre) -> np.ndarray:
    """(T, 4, 4) the recorded tool poses in the canvas frame, cell centre at `centre`."""
    X = np.zeros((motion.frames, 4, 4))
    X[:, :3, :3] = motion.R
    X[:, :3, 3] = motion.p
    X[:, :2, 3] += np.asarray(centre, dtype=float)
    X[:, 3, 3] = 1.0
    return X


def recorded_speed(motion: BrushMotion) -> np.ndarray | None:
    """(T,) the tip's recorded speed at each frame, m/s (central differences), or None
    without a time base."""
    if motion.t is None:
        return None
    return np.linalg.norm(np.gradient(motion.p, motion.t, axis=0), axis=1)


def painted_piece(motion: ToolMotion) -> int:
    """The piece of a canvas motion that replays the recorded frames (its poses are they)."""
    return motion.phases.index(Phase.PAINT)


def time_scale(cell: Cell, motion: BrushMotion, q: np.ndarray) -> float:
    """The least s >= 1 at which the recorded timing, stretched by s, keeps the joint speeds
    and accelerations within the arm's limits at the frames (q: one configuration per
    frame); 1 for a motion with no time base. Velocities scale as 1/s, accelerations as 1/s^2."""
    from planner.motion.timing import JOINT_SAFETY

    if motion.t is None:
        return 1.0
    qd = np.gradient(q, motion.t, axis=0)
    qdd = np.gradient(qd, motion.t, axis=0)
    arm = cell.arm
    s_v = np.max(np.abs(qd) / (arm.max_velocity * JOINT_SAFETY))
    s_a = np.sqrt(np.max(np.abs(qdd) / (arm.max_acceleration * JOINT_SAFETY)))
    return float(max(1.0, s_v, s_a))


def replay_motion(cell: Cell, op: Replay | HandPaint, s: float = 1.0) -> ToolMotion:
    """The tool motion that replays `op.motion` at its place, cell centre at `op.centre` (a
    HandPaint's motion is on the canvas already: its centre is the origin; see the module
    notes); a timed motion's speed profile divided by `s`."""
    X = placed_poses(op.motion, op.centre)
    hover = max(cell.motion.travel_height, X[0, 2, 3] + HOVER_ABOVE_START,
                X[-1, 2, 3] + HOVER_ABOVE_START)
    up_start, up_end = X[0].copy(), X[-1].copy()
    up_start[2, 3] = up_end[2, 3] = hover
    X_CT = np.concatenate([up_start[None], X, up_end[None]])
    v = recorded_speed(op.motion)
    profile = None if v is None else np.maximum(v / s, MIN_SPEED)
    return canvas_motion(cell, X_CT, 1, len(X_CT) - 2, profile)
