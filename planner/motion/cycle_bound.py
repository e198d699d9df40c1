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

The issue's bound leaves the cell's TCP speeds out of every phase but painting, so where the
cell asks for slow moves (50 mm/s in and out of paint, water and sponge) no timing can come
near it. The second bound adds them: the tip's path at most at the fastest speed its targets
state, plus SPEED_SLACK (a joint move's target holds the TCP speed its validated timing
peaks at; a recorded speed profile's targets hold its mean over each move, to the nearest
mm/s, and over a segment the tip's mean speed cannot exceed the largest of those). That
bound is what the program's own paths and speeds allow, so cycle / it is what fly-by and
faster ramps could still win.
"""

from __future__ import annotations

import numpy as np

from cell import kinematics as kin
from cell.layout import Cell
from planner.motion.program import Phase, Program, Segment

RATE = 250.0  # Hz: trajectory samples per second of program time
AT_REST = 1e-6  # rad/s: below this a joint counts as still
SPEED_SLACK = 0.0005  # m/s: a profile's target speeds are rounded to the nearest mm/s


def _bang_bang(distance: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Shortest rest-to-rest times over distances with speed and acceleration limits."""
    full = v * v / a  # distance at which the profile reaches full speed
    return np.where(distance < full, 2.0 * np.sqrt(distance / a), distance / v + v / a)


def segment_bounds(segment: Segment, cell: Cell) -> tuple[float, float]:
    """The shortest times (s) the segment's own path allows (see the module notes): at the
    joint limits (painting at the paint speed), and also at its targets' TCP speeds."""
    arm = cell.arm
    n = max(2, int(np.ceil(segment.duration * RATE)) + 1)
    q, dq, _ = segment.trajectory.eval(np.linspace(0.0, segment.duration, n))
    q, dq = np.asarray(q, float), np.asarray(dq, float)
    variation = np.abs(np.diff(q, axis=0)).sum(axis=0)
    if not variation.any():
        return segment.duration, segment.duration  # a dwell
    resting = np.abs(dq[[0, -1]]).max() < AT_REST
    joint = float((_bang_bang(variation, arm.max_velocity, arm.max_acceleration) if resting
                   else variation / arm.max_velocity).max())
    tip = kin.fk_tcp(arm, q, cell.tool.X_FT)[:, :3, 3]
    length = float(np.linalg.norm(np.diff(tip, axis=0), axis=1).sum())
    plain = max(joint, length / cell.motion.paint_speed) if segment.phase is Phase.PAINT \
        else joint
    if not segment.targets or length == 0.0:  # a joint-6 turn moves no tip
        return plain, plain
    return plain, max(plain, length / (max(t.speed for t in segment.targets) + SPEED_SLACK))


def cycle_lower_bounds(program: Program, cell: Cell) -> tuple[dict[Phase, float], ...]:
    """Per phase, the sums of its segments' two bounds (s): (joint limits, own speeds)."""
    plain, at_speeds = dict.fromkeys(Phase, 0.0), dict.fromkeys(Phase, 0.0)
    for seg in program.segments:
        a, b = segment_bounds(seg, cell)
        plain[seg.phase] += a
        at_speeds[seg.phase] += b
    return plain, at_speeds


def bound_text(program: Program, cell: Cell) -> str:
    """Report lines: both bounds and the cycle's ratio to each."""
    what = (f"these paths at the joint limits, painting at {cell.motion.paint_speed * 1e3:.0f} "
            "mm/s, dwells kept", "also at the program's own TCP speeds")
    lines = []
    for text, bound in zip(what, cycle_lower_bounds(program, cell)):
        total = sum(bound.values())
        ratio = program.cycle_time / total if total > 0 else float("nan")
        lines.append(f"lower bound on the cycle ({text}): {total:.1f} s; cycle / bound "
                     f"{ratio:.2f}")
    return "\n".join(lines)
