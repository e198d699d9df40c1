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
    """Both bounds of each segment; the tips of all segments' samples in one FK batch."""
    arm = cell.arm
    samples, joint = [], []
    times = [np.linspace(0.0, s.duration, max(2, int(np.ceil(s.duration * RATE)) + 1))
             for s in segments]
    for seg, (q, dq, _) in zip(segments, sample_trajectories([s.trajectory for s in segments],
                                                              times)):
        variation = np.abs(np.diff(q, axis=0)).sum(axis=0)
        resting = np.abs(dq[[0, -1]]).max() < AT_REST
        joint.append(seg.duration if not variation.any() else  # a dwell
                     float((_bang_bang(variation, arm.max_velocity, arm.max_acceleration)
                            if resting else variation / arm.max_velocity).max()))
        samples.append(q)
    tip = kin.fk_tcp(arm, np.concatenate(samples), cell.tool.X_FT)[:, :3, 3]
    step = np.linalg.norm(np.diff(tip, axis=0), axis=1)
    starts = np.cumsum([0] + [len(q) for q in samples[:-1]])
    ends = starts + [len(q) - 1 for q in samples]  # each segment's steps: starts .. ends - 1
    length = np.cumsum(np.concatenate([[0.0], step]))
    lengths = length[ends] - length[starts]
    plain, at_speeds = np.array(joint), np.array(joint)
    for k, (seg, tip_length) in enumerate(zip(segments, lengths)):
        if tip_length == 0.0:  # a dwell, or a joint-6 turn that moves no tip
            continue
        if seg.phase is Phase.PAINT:
            plain[k] = max(plain[k], tip_length / cell.motion.paint_speed)
        at_speeds[k] = plain[k]
        if seg.targets:
            v = np.array([t.speed for t in seg.targets]) + SPEED_SLACK
            p = np.vstack([tip[starts[k]], [t.X_BT[:3, 3] for t in seg.targets]])
            chords = np.linalg.norm(np.diff(p, axis=0), axis=1)
            at_speeds[k] = max(plain[k], tip_length / v.max(), float((chords / v).sum()))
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
