"""The paint schedule: when to dip, wipe, wash and dry along an ordered list of strokes.

Rules:

* Paint is budgeted by painted area (centreline length x width, `Stroke.painted_area`):
  a dip loads `BrushSpec.paint_per_dip`; every stroke uses its area. The brush never runs
  below zero: before a stroke that no longer fits what is left, it goes back to the cup
  of the stroke's grey and dips again.
* A stroke larger than a whole dip is cut into consecutive pieces of equal area, each
  within one dip (`split_at_budget`), painted one after the other with a dip between.
* Every dip is followed by a wipe on the same cup's rim.
* At each colour change (and, with `wash_every`, after that many dips of one colour) the
  brush is washed in the water cup and dried on the sponge before the next dip; the plan
  starts with a dip and ends with a wash and a dry.
* Between places the brush travels (`Travel`), pen up.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from cell.layout import Cell
from planner.ordering.operations import (SPONGE_STATION, Dip, Dry, Operation, Paint, Travel,
                                         Wash, Wipe, cup_station)
from planner.strokes.stroke import BEZIER, POLYLINE, Stroke

SPLIT_TOL = 1e-5  # m: a Bezier cut into pieces becomes a polyline within this of the curve
_SAFETY = 1 - 1e-9  # pieces are cut to a hair under the budget (floating point)


@dataclass(frozen=True)
class Unit:
    """What to paint for one input stroke, in painting order: its passes (one, unless the
    stroke is wider than the brush), each already the way round it is painted."""

    source: int
    passes: tuple[Stroke, ...]
    reversed: bool = False


class Itinerary:
    """Operations in the order they are done, with a pen-up Travel wherever the next one
    happens away from where the brush is (`here`: a place, None before the first)."""

    def __init__(self, cell: Cell):
        self.cell = cell
        self.ops: list[Operation] = []
        self.here = None

    def go(self, place) -> None:
        if self.here is not None and place != self.here:
            self.ops.append(Travel(self.here, place))
        self.here = place

    def dip(self, cup) -> None:
        """Dip in paint cup `cup` (a CupSpec) and wipe on its rim."""
        self.go(cup_station(cup.name))
        self.ops += [Dip(cup.name, float(cup.grey)), Wipe(cup.name)]

    def clean(self) -> None:
        """Wash in the water cup, dry on the sponge."""
        self.go(cup_station(self.cell.water_cup.name))
        self.ops.append(Wash(self.cell.water_cup.name))
        self.go(SPONGE_STATION)
        self.ops.append(Dry())

    def paint(self, op: Operation, start, end) -> None:
        """An operation on the canvas from point `start` to point `end`."""
        self.go(start)
        self.ops.append(op)
        self.here = end


def schedule(units: Sequence[Unit], cell: Cell, wash_every: int | None = None) -> list[Operation]:
    """Operations that paint `units` in order with the cell's cups (see the module notes)."""
    if wash_every is not None and wash_every < 1:
        raise ValueError(f"wash_every must be >= 1 dips, got {wash_every}")
    budget = cell.tool.brush.paint_per_dip
    if not budget > 0:
        raise ValueError(f"brush paint_per_dip must be > 0 m^2, got {budget!r}")
    route = Itinerary(cell)
    cup, left, dips_since_wash = None, 0.0, 0
    for unit in units:
        for k, stroke in enumerate(unit.passes):
            target = cell.cup_for_grey(stroke.grey)
            pieces = split_at_budget(stroke, budget)
            for m, piece in enumerate(pieces):
                area = piece.painted_area()
                if target.name != cup or area > left:
                    if cup is not None and (target.name != cup or (
                            wash_every is not None and dips_since_wash >= wash_every)):
                        route.clean()
                        dips_since_wash = 0
                    route.dip(target)
                    cup, left = target.name, budget
                    dips_since_wash += 1
                route.paint(Paint(piece, unit.source, unit.reversed, k, len(unit.passes), m,
                                  len(pieces)), _point(piece.start), _point(piece.end))
                left -= area
    if cup is not None:
        route.clean()
    return route.ops


def _point(p: np.ndarray) -> tuple[float, float]:
    return float(p[0]), float(p[1])


def split_at_budget(stroke: Stroke, budget: float) -> list[Stroke]:
    """`stroke` itself if its painted area fits `budget`, else consecutive polyline pieces
    of equal area, each within the budget, that together are the stroke (a Bezier first
    becomes its polyline within SPLIT_TOL). Neighbouring pieces share their cut vertex."""
    area = stroke.painted_area()
    if area <= budget:
        return [stroke]
    pts, radii = (stroke.centreline(SPLIT_TOL) if stroke.kind == BEZIER
                  else (np.asarray(stroke.points), np.asarray(stroke.radii)))
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg * (radii[:-1] + radii[1:]))])
    count = int(np.ceil(cum[-1] / (budget * _SAFETY)))
    targets = cum[-1] * np.arange(1, count) / count
    k = np.clip(np.searchsorted(cum, targets, side="right") - 1, 0, len(seg) - 1)
    u = np.array([_fraction(seg[i], radii[i], radii[i + 1], t - cum[i])
                  for i, t in zip(k, targets)])
    cut_p = pts[k] + u[:, None] * (pts[k + 1] - pts[k])
    cut_r = radii[k] + u * (radii[k + 1] - radii[k])
    # Insert the cuts as vertices (after vertex k, in order), then slice between them.
    all_p = np.insert(pts, k + 1, cut_p, axis=0)
    all_r = np.insert(radii, k + 1, cut_r)
    bounds = np.concatenate([[0], k + 1 + np.arange(len(k)), [len(all_p) - 1]])
    return [Stroke(POLYLINE, all_p[a:b + 1], all_r[a:b + 1], stroke.grey, stroke.source,
                   stroke.index) for a, b in zip(bounds[:-1], bounds[1:])]


def _fraction(length: float, r0: float, r1: float, area: float) -> float:
    """u in [0, 1] where a segment's painted area from its start, length u (2 r0 + u
    (r1 - r0)) (the trapezoid of Stroke.painted_area), reaches `area`."""
    a, b = length * (r1 - r0), 2 * length * r0
    if abs(a) <= 1e-12 * b:
        u = area / b if b > 0 else 0.0
    else:
        u = (-b + np.sqrt(max(b * b + 4 * a * area, 0.0))) / (2 * a)
    return float(np.clip(u, 0.0, 1.0))
