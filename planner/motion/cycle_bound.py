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
state, and each move's chord (from the target before to its own) at most at the speed that
target states, each plus SPEED_SLACK (a joint move's target holds the TCP speed its
validated timing peaks at; a speed profile's targets hold its mean over each move, to the
nearest mm/s, and the tip's time over a move is at least its length over that mean: the
profile is linear along it and 1/v convex). That bound is what the program's own paths and
speeds allow, so cycle / it is what fly-by and faster ramps could still win.
"""

from __future__ import annotations

import numpy as np

from cell import kinematics as kin
from cell.layout import Cell
from planner.motion.program import Phase, Program, Segment
from planner.motion.timing import sample_trajectories

RATE = 50.0  # Hz: trajectory samples per second of program time (fewer samples: a lower bound)
AT_REST = 1e-6  # rad/s: below this a joint counts as still
SPEED_SLACK = 0.0005  # m/s: a profile's target speeds are rounded to the nearest mm/s


def _bang_bang(distance: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Shortest rest-to-rest times over distances with speed and acceleration limits."""
    full = v * v / a  # distance at which the profile reaches full speed
    return np.where(distance < full, 2.0 * np.sqrt(distance / a), distance / v + v / a)


def segment_bounds(segment: Segment, cell: Cell) -> tuple[float, float]:
    """The shortest times (s) the segment's own path allows (see the module notes): at the
    joint limits (painting at the paint speed), and also at its targets' TCP speeds."""
    plain, at_speeds = _bounds([segment], cell)
    return float(plain[0]), float(at_speeds[0])


def cycle_lower_bounds(program: Program, cell: Cell) -> tuple[dict[Phase, float], ...]:
    """Per phase, the sums of its segments' two bounds (s): (joint limits, own speeds)."""
    plain, at_speeds = dict.fromkeys(Phase, 0.0), dict.fromkeys(Phase, 0.0)
    for seg, a, b in zip(program.segments, *_bounds(program.segments, cell)):
        plain[seg.phase] += a
        at_speeds[seg.phase] += b
    return plain, at_speeds


def _bounds(segments, cell: Cell) -> tuple[np.ndarray, np.ndarray]:
    """Both bounds of each segment. A repeated operation (the same dip, wipe, wash or dry)
    shares its segments' trajectory and targets, so each distinct one is worked out once."""
    index = {}  # (trajectory, targets, phase) -> its row among the distinct segments
    rows = [index.setdefault((id(s.trajectory), id(s.targets), s.phase), len(index))
            for s in segments]
    distinct = {row: s for s, row in zip(segments, rows)}
    plain, at_speeds = _distinct_bounds([distinct[k] for k in range(len(index))], cell)
    return plain[rows], at_speeds[rows]


def _distinct_bounds(segments, cell: Cell) -> tuple[np.ndarray, np.ndarray]:
    """Both bounds of each segment, over all of them at once: their samples in one batch
    (forward kinematics included), each segment's sums by `np.add.reduceat` over its rows
    (a loop per segment was 4.3 s of `plan` at 4,250 strokes)."""
    arm, S = cell.arm, len(segments)
    times = [np.linspace(0.0, s.duration, max(2, int(np.ceil(s.duration * RATE)) + 1))
             for s in segments]
    sampled = sample_trajectories([s.trajectory for s in segments], times)
    q = np.concatenate([x[0] for x in sampled])
    dq = np.concatenate([x[1] for x in sampled])
    starts = np.cumsum([0] + [len(t) for t in times[:-1]])
    ends = starts + [len(t) - 1 for t in times]  # each segment's rows: starts .. ends
    own = np.ones(len(q) - 1, bool)
    own[ends[:-1]] = False  # the step from one segment's last row to the next one's first
    variation = np.add.reduceat(np.abs(np.diff(q, axis=0)) * own[:, None], starts, axis=0)
    resting = np.maximum(np.abs(dq[starts]), np.abs(dq[ends])).max(axis=1) < AT_REST
    moving = np.where(resting[:, None], _bang_bang(variation, arm.max_velocity,
                                                   arm.max_acceleration),
                      variation / arm.max_velocity).max(axis=1)
    durations = np.array([s.duration for s in segments])
    plain = np.where(variation.any(axis=1), moving, durations)  # else a dwell
    tip = kin.fk_tcp(arm, q, cell.tool.X_FT)[:, :3, 3]
    lengths = np.add.reduceat(np.linalg.norm(np.diff(tip, axis=0), axis=1) * own, starts)
    paint = np.array([s.phase is Phase.PAINT for s in segments])
    tipped = lengths > 0.0  # not a dwell, nor a joint-6 turn that moves no tip
    plain = np.where(paint & tipped, np.maximum(plain, lengths / cell.motion.paint_speed), plain)
    at_speeds = plain.copy()
    owner = np.repeat(np.arange(S), [len(s.targets) for s in segments])
    if len(owner):
        targets = [t for s in segments for t in s.targets]
        v = np.array([t.speed for t in targets]) + SPEED_SLACK
        p = np.array([t.X_BT[:3, 3] for t in targets])
        first = np.r_[True, owner[1:] != owner[:-1]]  # each segment's first target
        before = np.where(first[:, None], tip[starts[owner]], np.roll(p, 1, axis=0))
        slowest = np.add.reduceat(np.linalg.norm(p - before, axis=1) / v, np.flatnonzero(first))
        fastest = np.maximum.reduceat(v, np.flatnonzero(first))
        has = np.unique(owner)
        at_speeds[has] = np.maximum.reduce([plain[has], lengths[has] / fastest, slowest])
    at_speeds = np.where(tipped, at_speeds, plain)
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
