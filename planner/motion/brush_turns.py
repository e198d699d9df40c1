"""Which way each stroke turns a flat brush off its path: the way joint 6 turns least.

A flat brush paints the same width with its face at rel_yaw or at -rel_yaw off the path
tangent (`planner.motion.toolpath`), so a stroke painted at an angle has two tool paths
with the same mark, the brush turned one way or the other. Between two strokes painted one
after the other (a hop over the canvas), turning the brush is most of the move: in the
program of a held-out 4,250-stroke portrait joint 6 was the slowest joint of 3,606 of its
4,338 hops, and its rest-to-rest time alone was 1,611 s of their 1,703 s. So along each run
of strokes painted one after the other (travel between them, no dip, wipe, wash or dry),
the choice per stroke that minimises the sum of joint 6's rest-to-rest times over the yaw
changes (mod pi, `cell.arm.rest_to_rest_time` at its speed and acceleration limits) is
found exactly by dynamic programming over the two choices. It needs the strokes' end yaws
alone (`planner.strokes.centreline.end_headings`), so it costs little beside the tool paths.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from cell.arm import rest_to_rest_time
from cell.brush import pose_for_width
from cell.layout import Cell
from planner.ordering.operations import Operation, Paint, Travel
from planner.strokes.centreline import end_headings, half_turn

GAIN = 1e-6  # s: a stroke is mirrored only where that saves more than this


def mirrored_strokes(ops: Sequence[Operation], cell: Cell) -> frozenset[int]:
    """Indices of the plan's Paint operations whose brush turns the other way (see the
    module notes); none for a round brush, which holds one yaw."""
    brush = cell.tool.brush
    if brush.kind != "flat":
        return frozenset()
    runs, run = [], []
    for i, op in enumerate(ops):
        if isinstance(op, Paint):
            run.append(i)
        elif not isinstance(op, Travel) and run:
            runs.append(run)
            run = []
    runs.append(run)
    runs = [r for r in runs if len(r) > 1]
    if not runs:
        return frozenset()
    index = [i for r in runs for i in r]
    yaws = end_yaws([ops[i].stroke for i in index], cell)
    at = dict(zip(index, yaws))
    v, a = cell.arm.max_velocity[5], cell.arm.max_acceleration[5]
    out = []
    for r in runs:
        Y = np.array([at[i] for i in r])  # (m, 2 ways, 2 ends)
        # cost[k, p, c]: hop from stroke k painted way p to stroke k + 1 painted way c
        cost = rest_to_rest_time(np.abs(half_turn(Y[1:, None, :, 0] - Y[:-1, :, None, 1])),
                                 v, a)
        out += [i for i, way in zip(r, _cheapest(cost)) if way]
    return frozenset(out)


def end_yaws(strokes, cell: Cell) -> np.ndarray:
    """(n, 2, 2): per stroke, painted plainly and mirrored, the brush yaw (rad, mod pi) at
    its start and at its end, as `toolpath.stroke_toolpath` holds it there."""
    brush = cell.tool.brush
    heading, radius = map(np.array, zip(*(end_headings(s, 0.5 * brush.width) for s in strokes)))
    rel = pose_for_width(brush, 2 * radius).rel_yaw
    base = heading + np.pi / 2
    return np.stack([base + rel, base - rel], axis=1)


def _cheapest(cost: np.ndarray) -> list[int]:
    """The way (0 plain, 1 mirrored) to paint each of m strokes, from the (m - 1, 2, 2) hop
    costs, minimising their sum; plain where mirroring saves at most GAIN."""
    total = np.zeros(2)
    back = []
    for step in cost:
        through = total[:, None] + step  # (from way, to way)
        best = np.where(through[1] < through[0] - GAIN, 1, 0)
        back.append(best)
        total = through[best, [0, 1]]
    way = 1 if total[1] < total[0] - GAIN else 0
    ways = [way]
    for best in reversed(back):
        way = int(best[way])
        ways.append(way)
    return ways[::-1]
