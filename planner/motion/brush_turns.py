"""Which way each stroke turns a flat brush off its path: the way joint 6 turns least.

A flat brush paints the same width with its face at rel_yaw or at -rel_yaw off the path
tangent (`planner.motion.toolpath`), so a stroke painted at an angle has two tool paths
with the same mark, the brush turned one way or the other. Between two strokes painted one
after the other (a hop over the canvas), turning the brush is most of the move: in the
program of a held-out 4,250-stroke portrait joint 6 was the slowest joint of 3,606 of its
4,338 hops, and its rest-to-rest time alone was 1,611 s of their 1,703 s. So along each run
of strokes painted one after the other (travel between them, no dip, wipe, wash or dry),
the ways that minimise the sum of joint 6's rest-to-rest times over the hops
(`cell.arm.rest_to_rest_time` at its speed and acceleration limits) are found exactly by
dynamic programming over the two ways per stroke. With the brush vertical and its axis
joint 6's, joint 6 turns by the yaw change less joint 1's (the change of the bearing of
the TCP from the base's z axis), mod pi (`path_ik` picks the half turn). It needs the
strokes' end yaws and end points alone (`planner.strokes.centreline.end_headings`), so it
costs little beside the tool paths. Left out: the hops into a run and out of it (from and
to a cup, where joint 1 swings), the other joints, the turning along a mirrored stroke.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from cell.arm import rest_to_rest_time
from cell.brush import pose_for_width
from cell.layout import Cell
from planner.motion.path_ik import flip_allowed
from planner.motion.toolpath import held_yaw
from planner.ordering.operations import Operation, Paint, Travel
from planner.strokes.centreline import end_headings, half_turn

GAIN = 1e-6  # s: a stroke is mirrored only where that saves more than this


def mirrored_strokes(ops: Sequence[Operation], cell: Cell) -> frozenset[int]:
    """Indices of the plan's Paint operations whose brush turns the other way (see the
    module notes); none for a round brush, which holds one yaw, nor for a brush off joint
    6's axis, which turns it on a half turn."""
    if not flip_allowed(cell):  # a flat brush on the flange axis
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
    strokes = [ops[i].stroke for i in index]
    at = dict(zip(index, end_yaws(strokes, cell) - _bearings(strokes, cell)[:, None, :]))
    v, a = cell.arm.max_velocity[5], cell.arm.max_acceleration[5]
    out = []
    for r in runs:
        Y = np.array([at[i] for i in r])  # (m, 2 ways, 2 ends): yaw less joint 1's bearing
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
    return np.stack([held_yaw(heading, rel), held_yaw(heading, rel, mirrored=True)], axis=1)


def _bearings(strokes, cell: Cell) -> np.ndarray:
    """(n, 2): the bearing (rad) of each stroke's start and end point seen from the base's
    z axis, which joint 1 follows."""
    ends = np.array([[s.points[0], s.points[-1]] for s in strokes]).reshape(-1, 2)
    p = ends @ cell.canvas.X_BC[:2, :2].T + cell.canvas.X_BC[:2, 3]
    return np.arctan2(p[:, 1], p[:, 0]).reshape(-1, 2)


def _cheapest(cost: np.ndarray) -> list[int]:
    """The way (0 plain, 1 mirrored) to paint each of m strokes, from the (m - 1, 2, 2) hop
    costs, minimising their sum (where a choice saves at most GAIN at its step, plain)."""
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
