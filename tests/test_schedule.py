"""The paint schedule: budget pieces, and the rules walked along whole plans.

Paint used is measured independently of `Stroke.painted_area`: each painted piece is
sampled densely (2,000 points) and its length x width summed there.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from cell.cellfile import load_cell
from planner.ordering.operations import (SPONGE_STATION, Dip, Dry, Paint, Travel, Wash, Wipe,
                                         cup_station)
from planner.ordering.order import order_strokes
from planner.strokes.quantise import quantise
from planner.strokes.raster import rasterize
from planner.ordering.schedule import SPLIT_TOL, Unit, schedule, split_at_budget
from planner.strokes.stroke import BEZIER, POLYLINE, Stroke
from planner.strokes.synthetic_sets import portrait_strokes, random_strokes
from planner.strokes.passes import split_into_passes


def _cell(paint_per_dip: float):
    cell = load_cell(None)
    brush = replace(cell.tool.brush, paint_per_dip=paint_per_dip)
    return replace(cell, tool=replace(cell.tool, brush=brush))


def _dense_area(stroke: Stroke) -> float:
    """Length x width by dense sampling of the true centreline (independent reference)."""
    if stroke.kind == BEZIER:
        t = np.linspace(0, 1, 2001)
        pts, r = stroke.at(t), stroke.radii[0] + (stroke.radii[1] - stroke.radii[0]) * t
    else:
        seg = np.linalg.norm(np.diff(stroke.points, axis=0), axis=1)
        arc = np.concatenate([[0], np.cumsum(seg)])
        s = np.linspace(0, arc[-1], 2001)
        pts = np.stack([np.interp(s, arc, stroke.points[:, k]) for k in (0, 1)], axis=1)
        r = np.interp(s, arc, stroke.radii)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    return float(np.sum(seg * (r[:-1] + r[1:])))


def test_budget_pieces_are_the_stroke_in_consecutive_parts():
    rng = np.random.default_rng(2)
    for k in range(40):
        if k % 2:
            s = Stroke(BEZIER, rng.uniform(0, 0.2, (3, 2)), rng.uniform(0, 0.01, 2), 0.5)
        else:
            pts = rng.uniform(0, 0.2, (int(rng.integers(2, 7)), 2))
            s = Stroke(POLYLINE, pts, rng.uniform(0, 0.01, len(pts)), 0.5)
        budget = s.painted_area() / rng.uniform(1.2, 6.0)
        pieces = split_at_budget(s, budget)
        assert len(pieces) == int(np.ceil(s.painted_area() / budget - 1e-9))
        assert max(_dense_area(p) for p in pieces) <= budget * (1 + 1e-5)
        for a, b in zip(pieces, pieces[1:]):
            assert np.array_equal(a.points[-1], b.points[0]) and a.radii[-1] == b.radii[0]
        assert np.array_equal(pieces[0].points[0], s.start)
        assert np.array_equal(pieces[-1].points[-1], s.end)
        # The pieces' union is the stroke: its polyline exactly, within SPLIT_TOL of a Bezier.
        whole = s if s.kind == POLYLINE else Stroke(POLYLINE, *s.centreline(SPLIT_TOL), 0.5)
        size = (0.2, 0.2)
        assert np.array_equal(rasterize([whole], size, px_per_m=2000),
                              rasterize(pieces, size, px_per_m=2000))
    s = Stroke(POLYLINE, np.array([[0, 0], [0.1, 0]]), np.full(2, 0.002), 0.5)
    assert split_at_budget(s, 1.0) == [s]


def _units(strokes, brush, order=None):
    passes = [tuple(split_into_passes(s, brush)) for s in strokes]
    order = range(len(strokes)) if order is None else order
    return [Unit(int(i), passes[i]) for i in order]


def _walk(ops, cell, wash_every=None):
    """Check the schedule rules along the operations (module notes of planner.ordering.schedule)."""
    budget = cell.tool.brush.paint_per_dip
    assert isinstance(ops[0], Dip)
    assert isinstance(ops[-3], Wash) and isinstance(ops[-1], Dry)  # wash, travel, dry
    paint, cup, clean, dips_of_colour = 0.0, None, True, 0
    here = None
    for k, op in enumerate(ops):
        if isinstance(op, Travel):
            assert here is None or op.start == here
            here = op.end
            continue
        if isinstance(op, Dip):
            if cup is not None and op.cup != cup:
                assert clean, f"op {k}: colour change without wash and dry"
            if clean:
                dips_of_colour = 0
            if wash_every:
                assert dips_of_colour < wash_every
            assert k == 0 or here == cup_station(op.cup)
            assert isinstance(ops[k + 1], Wipe) and ops[k + 1].cup == op.cup
            paint, cup, clean = budget, op.cup, False
            dips_of_colour += 1
        elif isinstance(op, Paint):
            assert cup == cell.cup_for_grey(op.stroke.grey).name, f"op {k}: wrong paint"
            assert here == tuple(op.stroke.start)
            paint -= _dense_area(op.stroke)
            assert paint >= -1e-6 * budget, f"op {k}: brush ran dry"
            here = tuple(op.stroke.end)
        elif isinstance(op, Wash):
            assert here == cup_station(cell.water_cup.name)
            clean = False
        elif isinstance(op, Dry):
            assert here == SPONGE_STATION and isinstance(ops[k - 2], Wash)
            clean = True


@pytest.mark.parametrize("budget_mm2", [2000, 300])
def test_schedule_rules_hold_along_plans(budget_mm2):
    cell = _cell(budget_mm2 * 1e-6)
    size = (cell.canvas.width, cell.canvas.height)
    strokes, _ = quantise(portrait_strokes(150, size, seed=3) + random_strokes(30, size, seed=1),
                          size, cell.greys)
    brush = cell.tool.brush
    ordering = order_strokes(strokes, brush, "optimised",
                             footprints=[split_into_passes(s, brush) for s in strokes])
    for order in (None, ordering.order):
        ops = schedule(_units(strokes, brush, order), cell)
        _walk(ops, cell)
        pieces = [op for op in ops if isinstance(op, Paint)]
        assert {op.source for op in pieces} == set(range(len(strokes)))
        if budget_mm2 == 300:
            assert any(op.pieces > 1 for op in pieces)


def test_wash_every_n_dips():
    cell = _cell(200e-6)
    line = np.array([[0.02, 0.1], [0.2, 0.1]])
    strokes = [Stroke(POLYLINE, line + [0, 0.01 * i], np.full(2, 0.002), 0.5) for i in range(6)]
    ops = schedule(_units(strokes, cell.tool.brush), cell, wash_every=2)
    _walk(ops, cell, wash_every=2)
    assert sum(isinstance(op, Wash) for op in ops) > 2
    with pytest.raises(ValueError, match="wash_every"):
        schedule([], cell, wash_every=0)


def test_the_rule_walk_catches_a_bad_schedule():
    cell = _cell(300e-6)
    line = np.array([[0.02, 0.1], [0.2, 0.1]])
    strokes = [Stroke(POLYLINE, line + [0, 0.01 * i], np.full(2, 0.002), g)
               for i, g in enumerate([0.5, 0.5, 0.1])]
    ops = schedule(_units(strokes, cell.tool.brush), cell)
    _walk(ops, cell)
    no_redip = [op for k, op in enumerate(ops) if k == 0 or not isinstance(op, (Dip, Wipe))]
    with pytest.raises(AssertionError):
        _walk(no_redip, cell)
    no_wash = [op for op in ops[:-3] if not isinstance(op, (Wash, Dry))] + ops[-3:]
    with pytest.raises(AssertionError):
        _walk(no_wash, cell)


def test_a_cut_bezier_differs_only_at_the_footprint_edge():
    """The pieces of a cut Bezier follow it within SPLIT_TOL, so against the rasteriser's
    own drawing of the Bezier (its polyline within 1/8 pixel) the only pixels that change
    are those whose centre lies that close to the footprint's edge."""
    rng = np.random.default_rng(4)
    size, px = (0.2, 0.2), 1000
    changed = painted = 0
    for _ in range(15):
        s = Stroke(BEZIER, rng.uniform(0.02, 0.18, (3, 2)), rng.uniform(0.002, 0.01, 2), 0.5)
        pieces = split_at_budget(s, s.painted_area() / 3)
        a, b = rasterize([s], size, px_per_m=px), rasterize(pieces, size, px_per_m=px)
        rows, cols = np.nonzero(a != b)
        changed += len(rows)
        painted += int(np.sum(a < 1))
        centre = np.stack([(cols + 0.5) / px, size[1] - (rows + 0.5) / px], axis=1)
        t = np.linspace(0, 1, 20001)
        edge = np.min(np.linalg.norm(centre[:, None] - s.at(t)[None], axis=2)
                      - (s.radii[0] + (s.radii[1] - s.radii[0]) * t)[None], axis=1)
        assert np.all(np.abs(edge) <= 1 / px / 8 + SPLIT_TOL + 1e-6)
    assert changed < 0.02 * painted  # a few edge pixels
