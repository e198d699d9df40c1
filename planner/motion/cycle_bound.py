"""A lower bound on a program's cycle time: how far its timing is from the floor.

No controller can follow the program's own joint paths faster than this, so cycle / bound
says how much a better timing (fly-by, fewer stops, faster transfers along the same paths)
could still win, and a ratio near 1 says the time is in the paths themselves. Per segment:
- every joint covers its path's total variation (from samples of the trajectory at
  RATE Hz, which can only under-count it) at most at its speed limit, and where the
  segment starts and ends at rest, with a bang-bang profile at its acceleration limit;
- painting moves the tip along its path (the polyline through the samples, which can only
  be shorter) at most at the cell's paint speed;
- a segment in which nothing moves is a dwell the painting needs (paint soaking in, the
  sponge drawing water) and counts in full.
"""

from __future__ import annotations

import numpy as np

from cell import kinematics as kin
from cell.layout import Cell
from planner.motion.program import Phase, Program, Segment

RATE = 250.0  # Hz: trajectory samples per second of program time
AT_REST = 1e-6  # rad/s: below this a joint counts as still


def _bang_bang(distance: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Shortest rest-to-rest times over distances with speed and acceleration limits."""
    full = v * v / a  # distance at which the profile reaches full speed
    return np.where(distance < full, 2.0 * np.sqrt(distance / a), distance / v + v / a)


def segment_bound(segment: Segment, cell: Cell) -> float:
    """The shortest time (s) the segment's own path allows (see the module notes)."""
    arm = cell.arm
    n = max(2, int(np.ceil(segment.duration * RATE)) + 1)
    q, dq, _ = segment.trajectory.eval(np.linspace(0.0, segment.duration, n))
    q, dq = np.asarray(q, float), np.asarray(dq, float)
    variation = np.abs(np.diff(q, axis=0)).sum(axis=0)
    if not variation.any():
        return segment.duration  # a dwell
    resting = np.abs(dq[[0, -1]]).max() < AT_REST
    joint = (_bang_bang(variation, arm.max_velocity, arm.max_acceleration) if resting
             else variation / arm.max_velocity).max()
    if segment.phase is not Phase.PAINT:
        return float(joint)
    tip = kin.fk_tcp(arm, q, cell.tool.X_FT)[:, :3, 3]
    length = np.linalg.norm(np.diff(tip, axis=0), axis=1).sum()
    return float(max(joint, length / cell.motion.paint_speed))


def cycle_lower_bound(program: Program, cell: Cell) -> dict[Phase, float]:
    """Per phase, the sum of its segments' bounds (s)."""
    out = dict.fromkeys(Phase, 0.0)
    for seg in program.segments:
        out[seg.phase] += segment_bound(seg, cell)
    return out


def bound_text(program: Program, cell: Cell) -> str:
    """One report line: the bound and the cycle's ratio to it."""
    bound = sum(cycle_lower_bound(program, cell).values())
    ratio = program.cycle_time / bound if bound > 0 else float("nan")
    return (f"lower bound on the cycle (these paths at the joint limits, painting at "
            f"{cell.motion.paint_speed * 1e3:.0f} mm/s, dwells kept): {bound:.1f} s; "
            f"cycle / bound {ratio:.2f}")
