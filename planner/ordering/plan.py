"""The painting plan: strokes -> ordered operations, with a summary, to and from JSON.

`make_plan(strokes, cell)` runs the stages, each usable on its own:

1. passes: a stroke wider than the brush becomes parallel passes
   (`planner.strokes.passes.split_into_passes`); they are what gets painted;
2. precedence on the passes' footprints, colour = the cup of the stroke's grey
   (`planner.ordering.precedence`), and the order (`planner.ordering.order`): input, greedy or optimised;
3. the paint schedule (`planner.ordering.schedule`): dips, wipes, washes, dries, travel, budget
   pieces;

The summary states strokes, colour changes, dips, washes, painted length and pen-up travel
for the input order (scheduled the same way) and for the plan. The operation types live in
`planner.ordering.operations` and are re-exported here.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from cell.layout import Cell
from common.errors import UserError
from planner.ordering.operations import (Dip, Dry, Operation, Paint, Place, Station, StationKind,
                                         Travel, Wash, Wipe)
from planner.ordering.order import METHODS, Ordering, order_strokes
from planner.ordering.precedence import DEFAULT_MARGIN, precedence_graph
from planner.ordering.schedule import Unit, schedule
from planner.strokes.canvas_trim import trim_to_canvas
from planner.strokes.passes import split_into_passes
from planner.strokes.stroke import Stroke

__all__ = ["Dip", "Dry", "Paint", "Plan", "PlanSummary", "ScheduleStats", "Travel", "Wash",
           "Wipe", "make_plan", "schedule_stats"]


class PlanError(UserError, ValueError):
    """Strokes that cannot be planned (none of them on the canvas)."""


@dataclass(frozen=True)
class ScheduleStats:
    """What a list of operations does. Travel is straight-line distance between places
    (canvas points on the surface, stations at their rim or top): a lower bound of the
    robot's path."""

    strokes: int  # input strokes painted
    paint_ops: int  # pieces painted (passes and budget pieces count one each)
    colour_changes: int
    dips: int
    washes: int
    painted_length: float  # m, centreline length painted
    travel_canvas: float  # m, pen-up moves from stroke to stroke
    travel_stations: float  # m, moves to, from and between cups and the sponge


@dataclass(frozen=True)
class PlanSummary:
    input: ScheduleStats  # the strokes painted in input order, scheduled the same way
    planned: ScheduleStats
    order: str  # the ordering method
    precedence_edges: int
    order_seconds: float  # precedence and ordering
    split_strokes: int  # input strokes painted in several parallel passes
    budget_splits: int  # passes cut into pieces to stay within one dip
    trimmed_strokes: int = 0  # strokes whose passes were cut at the canvas edge

    def table(self) -> str:
        """Before / after, one line per figure."""
        rows = [("strokes", "strokes", "{:d}"), ("pieces painted", "paint_ops", "{:d}"),
                ("colour changes", "colour_changes", "{:d}"), ("dips", "dips", "{:d}"),
                ("washes", "washes", "{:d}"), ("painted length (m)", "painted_length", "{:.2f}"),
                ("pen-up travel on canvas (m)", "travel_canvas", "{:.2f}"),
                ("travel to cups, sponge (m)", "travel_stations", "{:.2f}")]
        width = max(len(r[0]) for r in rows)
        lines = [f"{'':{width}}  {'input order':>12}  {self.order + ' order':>16}"]
        for label, key, fmt in rows:
            a, b = getattr(self.input, key), getattr(self.planned, key)
            lines.append(f"{label:{width}}  {fmt.format(a):>12}  {fmt.format(b):>16}")
        lines += [f"precedence edges kept: {self.precedence_edges}, ordering took "
                  f"{self.order_seconds:.2f} s",
                  f"strokes wider than the brush (painted in passes): {self.split_strokes}; "
                  f"passes cut to fit one dip: {self.budget_splits}; "
                  f"strokes trimmed at the canvas edge: {self.trimmed_strokes}"]
        return "\n".join(lines)


@dataclass(frozen=True, eq=False)
class Plan:
    """The operations that paint a picture, in order (the first is a Dip). The tool paths
    are not part of it: the motion stage makes them from the strokes."""

    ops: tuple[Operation, ...]
    summary: PlanSummary
    canvas_size: tuple[float, float]
    cell_source: str
    margin: float  # the precedence margin used (m)
    source: str = ""  # the stroke file
    source_sha256: str = ""  # of the stroke file's bytes as they were read

    @property
    def paints(self) -> list[Paint]:
        return [op for op in self.ops if isinstance(op, Paint)]


def make_plan(strokes: Sequence[Stroke], cell: Cell, order: str = "optimised", *,
              margin: float = DEFAULT_MARGIN, wash_every: int | None = None,
              progress: bool = False, source: str = "", source_sha256: str = "") -> Plan:
    """Plan the painting of `strokes` (quantised to the cell's greys, see
    `planner.strokes.quantise`) in `cell` (see the module notes). order: "input", "greedy" or
    "optimised" (`planner.ordering.order`); margin: the precedence margin (m); wash_every: also
    wash and dry after that many dips of one grey; source, source_sha256: the stroke file and
    its hash, carried to the program."""
    if order not in METHODS:
        raise ValueError(f"unknown ordering method {order!r}: expected one of {METHODS}")
    brush = cell.tool.brush
    size = (cell.canvas.width, cell.canvas.height)
    whole = [tuple(split_into_passes(s, brush)) for s in _bar(strokes, progress, "passes")]
    # Order on the whole passes; paint only their on-canvas parts (a subset of each
    # footprint, so the precedence found on the whole passes still keeps the picture).
    passes = [tuple(piece for p in ps for piece in trim_to_canvas(p, size)) for ps in whole]
    trimmed = sum(len(a) != len(b) or any(x is not y for x, y in zip(a, b))
                  for a, b in zip(whole, passes))
    if not all(passes):
        lost = [s.index for s, p in zip(strokes, passes) if not p]
        raise PlanError(f"strokes {lost[:10]} lie wholly off the canvas: nothing to paint")
    cups = [c.name for c in cell.paint_cups]
    colours = np.array([cups.index(cell.cup_for_grey(s.grey).name) for s in strokes], dtype=int)
    edges, t0 = 0, time.perf_counter()
    if order == "input":
        ordering = order_strokes(strokes, brush, "input", colours=colours)
    else:
        graph = precedence_graph(strokes, colours, margin=margin, footprints=whole)
        ordering = order_strokes(strokes, brush, order, colours=colours, precedence=graph)
        edges = len(graph.edges)
    seconds = time.perf_counter() - t0
    planned = schedule(_units(passes, ordering), cell, wash_every)
    before = schedule([Unit(i, p) for i, p in enumerate(passes)], cell, wash_every)
    summary = PlanSummary(
        input=schedule_stats(before, cell), planned=schedule_stats(planned, cell),
        order=order, precedence_edges=edges, order_seconds=seconds,
        split_strokes=sum(len(p) > 1 for p in whole), trimmed_strokes=trimmed,
        budget_splits=len({(op.source, op.pass_index) for op in planned
                           if isinstance(op, Paint) and op.pieces > 1}))
    return Plan(ops=tuple(planned), summary=summary,
                canvas_size=(cell.canvas.width, cell.canvas.height), cell_source=cell.source,
                margin=margin, source=source, source_sha256=source_sha256)


def _units(passes: Sequence[tuple[Stroke, ...]], ordering: Ordering) -> list[Unit]:
    """The passes of each stroke in the ordering, reversed strokes end to start (their
    passes in the opposite order, so the brush carries on from where it is)."""
    return [Unit(int(i), tuple(p.reversed() for p in passes[i][::-1]) if r else passes[i], bool(r))
            for i, r in zip(ordering.order, ordering.reversed)]


def schedule_stats(ops: Sequence[Operation], cell: Cell) -> ScheduleStats:
    """The summary figures of a list of operations (see `ScheduleStats`)."""
    paints = [op for op in ops if isinstance(op, Paint)]
    dips = [op for op in ops if isinstance(op, Dip)]
    canvas = stations = 0.0
    for op in ops:
        if isinstance(op, Travel):
            d = float(np.linalg.norm(_place_xyz(op.start, cell) - _place_xyz(op.end, cell)))
            if isinstance(op.start, Station) or isinstance(op.end, Station):
                stations += d
            else:
                canvas += d
    return ScheduleStats(
        strokes=len({op.source for op in paints}), paint_ops=len(paints),
        colour_changes=sum(a.cup != b.cup for a, b in zip(dips, dips[1:])), dips=len(dips),
        washes=sum(isinstance(op, Wash) for op in ops),
        painted_length=float(sum(op.stroke.length for op in paints)),
        travel_canvas=canvas, travel_stations=stations)


def _place_xyz(place: Place, cell: Cell) -> np.ndarray:
    """A place in the canvas frame (m): canvas points on the surface, a cup at the middle of
    its rim, the sponge at the middle of its top."""
    if not isinstance(place, Station):
        return np.array([place[0], place[1], 0.0])
    if place.kind is StationKind.SPONGE:
        p_B = cell.sponge.p_BO + [0.0, 0.0, cell.sponge.size[2]]
    else:
        cup = next(c for c in cell.cups if c.name == place.cup)
        p_B = cup.p_BO + [0.0, 0.0, cup.wall + cup.depth]
    X_CB = np.linalg.inv(cell.canvas.X_BC)
    return (X_CB @ np.append(p_B, 1.0))[:3]


def _bar(items, progress: bool, what: str):
    if not progress or len(items) < 200:
        return items
    from tqdm import tqdm

    return tqdm(items, desc=what, unit="stroke", leave=False)
