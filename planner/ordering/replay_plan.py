"""The plan of a replay: recorded brush motions laid out on canvases, with their dips.

Layout (the sheet layout): the artist's grid of 2-inch cells laid on the canvas
(`planner.brush_motions.sheet.fit_grid`: as many as fit, centred), the selected motions in
order, one per cell, row-major from the lower left; when a canvas is full the next one
follows. Each motion's cell centre goes to its slot's centre; the motion keeps its
recorded offset from it.

What a brush can replay is checked here, before any motion planning, per motion: a press
deeper than the brush allows (`press_max_mm` of the cell file) refuses the motion unless
the user asked for a press limit, to which it is then clamped (`Clamp`, reported); a tilt
is clamped only to a `max_tilt` the user asked for (what tilt the arm can hold at a place
is for the IK to find); a contact frame (tip at or below the paper) off the canvas refuses
it. A refused motion keeps its slot empty, so every replayed motion is where the
catalogue says, whatever else was refused; the refusals are `Diagnostic`s naming the motion
and frame.

Schedule: one paint cup for all motions (the darkest, unless a grey is asked for), a dip
and a wipe before the first motion and whenever the next one's paint (its contact path's
length x the brush width) does not fit what is left of a dip; at the end of every canvas a
wash and a dry, then a stop at home for the operator to put up the next canvas
(`ChangeCanvas`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from cell.layout import Cell
from common.errors import Diagnostic
from planner.brush_motions.limits import Clamp, clamp_press, clamp_tilt, press_depth
from planner.brush_motions.motion import BrushMotion
from planner.brush_motions.sheet import CELL_2IN, Grid, fit_grid
from planner.ordering.operations import HOME, ChangeCanvas, Operation, Replay
from planner.ordering.schedule import Itinerary

CANVAS_EDGE_TOL = 1e-6  # m: a contact frame this close outside the canvas edge is on it


@dataclass(frozen=True)
class ReplayOptions:
    """max_tilt (rad) / max_press (m): clamp to these (None: refuse a tilt the arm cannot
    hold at the motion's place, found by IK, and a press deeper than the brush's
    `press_max`); grey: the paint (None: the darkest cup); cell_size: the grid's cells (m)."""

    max_tilt: float | None = None
    max_press: float | None = None
    grey: float | None = None
    cell_size: float = CELL_2IN


@dataclass(frozen=True, eq=False)
class Placement:
    """The motions laid out: one Replay per placed motion, the refusals, the clamps (by
    motion number), the grid and the number of canvases."""

    replays: tuple[Replay, ...]
    refused: tuple[Diagnostic, ...]
    clamps: dict[int, tuple[Clamp, ...]]
    grid: Grid
    sheets: int


def place_motions(motions: Sequence[BrushMotion], cell: Cell,
                  options: ReplayOptions = ReplayOptions(),
                  numbers: Sequence[int] | None = None) -> Placement:
    """Lay `motions` out on canvases in this order (see the module notes); `numbers`: their
    own numbers (default 1..N), which name them in the plan and the refusals."""
    canvas = cell.canvas
    grid = fit_grid(canvas.width, canvas.height, options.cell_size)
    press_max = cell.tool.brush.press_max
    press_limit = press_max if options.max_press is None else min(options.max_press, press_max)
    replays, refused, clamps = [], [], {}
    numbers = range(1, len(motions) + 1) if numbers is None else numbers
    for k, (motion, number) in enumerate(zip(motions, numbers)):
        sheet, slot = divmod(k, grid.cells)
        centre = tuple(float(v) for v in grid.centre(slot + 1))
        changed = []
        if options.max_tilt is not None:
            motion, clamp = clamp_tilt(motion, options.max_tilt)
            changed.append(clamp)
        if options.max_press is not None:
            motion, clamp = clamp_press(motion, options.max_press)
            changed.append(clamp)
        problem = _refusal(motion, number, centre, press_limit, (canvas.width, canvas.height))
        if problem is not None:
            refused.append(problem)
            continue
        clamps[number] = tuple(c for c in changed if c is not None)
        replays.append(Replay(motion, centre, sheet + 1, number))
    sheets = (len(motions) + grid.cells - 1) // grid.cells
    return Placement(tuple(replays), tuple(refused), clamps, grid, sheets)


def _refusal(motion: BrushMotion, number: int, centre, press_limit: float,
             size: tuple[float, float]) -> Diagnostic | None:
    press = press_depth(motion)
    if press.max() > press_limit + 1e-12:
        k = int(np.argmax(press))
        return Diagnostic(f"motion {number}", f"presses {press[k] * 1e3:.2f} mm at frame {k}: "
                          f"the brush allows {press_limit * 1e3:.2f} mm (press_max_mm of the "
                          f"cell file; --max-press-mm clamps)", "press", stroke=number)
    xy = motion.p[:, :2] + centre
    touching = motion.p[:, 2] <= 0
    outside = touching & np.any((xy < -CANVAS_EDGE_TOL) | (xy > np.array(size) + CANVAS_EDGE_TOL),
                                axis=1)
    if outside.any():
        k = int(np.argmax(outside))
        return Diagnostic(f"motion {number}", f"touches the paper at ({xy[k, 0] * 1e3:.1f}, "
                          f"{xy[k, 1] * 1e3:.1f}) mm at frame {k}, off the {size[0] * 1e3:.0f} x "
                          f"{size[1] * 1e3:.0f} mm canvas", "off canvas", stroke=number)
    return None


def paint_area(motion: BrushMotion, width: float) -> float:
    """The paint a motion uses: its contact path's length (both frames at or below the paper)
    x the brush width, m^2."""
    touching = motion.p[:, 2] <= 0
    steps = np.linalg.norm(np.diff(motion.p[:, :2], axis=0), axis=1)
    return float(steps[touching[:-1] & touching[1:]].sum() * width)


@dataclass(frozen=True, eq=False)
class ReplayPlan:
    """The operations of a replay in order, with what `plan_motion` reads (`ops`, `source`,
    `source_sha256`) and the placement they came from."""

    ops: tuple[Operation, ...]
    placement: Placement
    cup: str
    source: str = ""
    source_sha256: str = ""

    @property
    def replays(self) -> list[Replay]:
        return [op for op in self.ops if isinstance(op, Replay)]


def replay_plan(placement: Placement, cell: Cell, options: ReplayOptions = ReplayOptions(),
                source: str = "", source_sha256: str = "",
                leave_out: frozenset[int] = frozenset()) -> ReplayPlan:
    """The operations that replay the placed motions (except the motion numbers in
    `leave_out`: found unreplayable later; their slots stay empty), see the module notes."""
    cup = cell.paint_cups[int(np.argmin(cell.greys))] if options.grey is None else \
        cell.cup_for_grey(options.grey)
    budget = cell.tool.brush.paint_per_dip
    route = Itinerary(cell)
    left = 0.0
    replays = [r for r in placement.replays if r.number not in leave_out]
    for i, op in enumerate(replays):
        new_sheet = i > 0 and op.sheet != replays[i - 1].sheet
        if new_sheet:
            route.clean()
            route.go(HOME)
            route.ops.append(ChangeCanvas(op.sheet, placement.sheets))
        area = paint_area(op.motion, cell.tool.brush.width)
        if i == 0 or new_sheet or area > left:
            route.dip(cup)
            left = budget
        ends = [(float(op.centre[0] + p[0]), float(op.centre[1] + p[1]))
                for p in op.motion.p[[0, -1]]]
        route.paint(op, *ends)
        left -= area
    if replays:
        route.clean()
    return ReplayPlan(tuple(route.ops), placement, cup.name, source, source_sha256)
