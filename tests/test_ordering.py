"""Ordering: every order paints the same picture, groups greys, and shortens travel.

The picture check rasterises the footprints (`planner.strokes.raster`, pixel centres tested
exactly) in input order and in the new order: the images must be identical, pixel for
pixel. A reordering that ignores precedence changes thousands of pixels on the same sets,
so the check can fail.
"""

from __future__ import annotations

import numpy as np
import pytest

from cell.cellfile import load_cell
from planner.ordering.order import colour_runs, order_strokes
from planner.ordering.precedence import precedence_graph
from planner.strokes.quantise import quantise
from planner.strokes.raster import rasterize
from planner.strokes.stroke import POLYLINE, Stroke
from planner.strokes.synthetic_sets import portrait_strokes, random_strokes
from planner.ordering.local_search import Tour

SIZE = (0.25, 0.25)


@pytest.fixture(scope="module")
def brush():
    return load_cell(None).tool.brush


def _greys(strokes, levels=(0.1, 0.3, 0.5, 0.7, 0.9)):
    out, _ = quantise(strokes, SIZE, levels)
    return out


@pytest.fixture(scope="module")
def sets():
    return {"random": _greys(random_strokes(300, SIZE, seed=4)),
            "portrait": _greys(portrait_strokes(600, SIZE, seed=2))}


@pytest.mark.parametrize("name", ["random", "portrait"])
@pytest.mark.parametrize("method", ["greedy", "optimised"])
def test_reordering_keeps_the_picture(sets, brush, name, method):
    strokes = sets[name]
    ordering = order_strokes(strokes, brush, method)
    assert np.array_equal(np.sort(ordering.order), np.arange(len(strokes)))
    before = rasterize(strokes, SIZE, px_per_m=1000)
    after = rasterize(ordering.strokes(strokes), SIZE, px_per_m=1000)
    assert np.array_equal(before, after)
    if name == "portrait":  # the same test fails for an order that ignores precedence
        by_grey = sorted(range(len(strokes)), key=lambda i: -strokes[i].grey)
        naive = rasterize([strokes[i] for i in by_grey], SIZE, px_per_m=1000)
        assert np.sum(naive != before) > 1000


def test_finer_raster_random_polylines(brush):
    rng = np.random.default_rng(8)
    strokes = []
    for i in range(120):
        pts = rng.uniform(0.02, 0.23, 2) + np.cumsum(rng.uniform(-0.02, 0.02, (4, 2)), axis=0)
        strokes.append(Stroke(POLYLINE, np.clip(pts, 0, 0.25), rng.uniform(0.001, 0.006, 4),
                              float(rng.choice([0.1, 0.5, 0.9])), index=i))
    ordering = order_strokes(strokes, brush)
    assert np.array_equal(rasterize(strokes, SIZE, px_per_m=4000),
                          rasterize(ordering.strokes(strokes), SIZE, px_per_m=4000))


def test_fewer_colour_changes_and_less_travel(sets, brush):
    strokes = sets["portrait"]
    graph = precedence_graph(strokes)
    result = {m: order_strokes(strokes, brush, m, precedence=graph)
              for m in ("input", "greedy", "optimised")}
    assert result["greedy"].colour_changes * 3 <= result["input"].colour_changes
    assert result["optimised"].colour_changes <= result["greedy"].colour_changes
    assert result["optimised"].travel <= 0.85 * result["greedy"].travel
    assert result["greedy"].travel < result["input"].travel
    for m in ("greedy", "optimised"):
        assert len(graph.violations(result[m].order)) == 0
        assert result[m].edges == len(graph.edges)


def test_light_to_dark_when_free():
    # Far apart strokes: no edges, so one run per grey, lightest first.
    strokes = [Stroke(POLYLINE, np.array([[0.02 * i, 0.0], [0.02 * i, 0.01]]), np.full(2, 0.001),
                      g) for i, g in enumerate([0.1, 0.9, 0.5, 0.1, 0.5, 0.9, 0.3])]
    ordering = order_strokes(strokes, None, "greedy")
    greys = [strokes[i].grey for i in ordering.order]
    assert greys == sorted(greys, reverse=True)
    assert ordering.colour_changes == 3
    assert not ordering.reversed.any()  # no brush given: nothing is painted backwards


def test_colour_runs_take_every_ready_stroke():
    # Stroke 1 (dark) covers 0 (light); 2 (light) covers 1: light, dark, light.
    line = np.array([[0.0, 0.0], [0.05, 0.0]])
    strokes = [Stroke(POLYLINE, line, np.full(2, 0.002), g) for g in (0.9, 0.1, 0.9)]
    strokes.append(Stroke(POLYLINE, line + [0, 0.05], np.full(2, 0.002), 0.9))  # free, light
    graph = precedence_graph(strokes)
    runs = colour_runs(np.array([1, 0, 1, 1]), graph, np.array([0.1, 0.9]))
    assert [r.tolist() for r in runs] == [[0, 3], [1], [2]]


def test_reversal_only_where_allowed(sets, brush):
    strokes = sets["random"][:120]
    assert not order_strokes(strokes, None, "optimised").reversed.any()
    ordering = order_strokes(strokes, brush, "optimised")
    assert ordering.reversed.any()  # the flat brush may paint either way
    painted = ordering.strokes(strokes)
    for k, i in enumerate(ordering.order):
        expect = strokes[i].reversed() if ordering.reversed[k] else strokes[i]
        assert np.array_equal(painted[k].points, expect.points)


def test_tour_travel_is_the_sum_of_its_moves(sets, brush):
    strokes = sets["random"][:150]
    graph = precedence_graph(strokes)
    g = order_strokes(strokes, brush, "greedy", precedence=graph)
    heads = np.array([s.start for s in strokes])
    tails = np.array([s.end for s in strokes])
    colour = np.unique([s.grey for s in strokes], return_inverse=True)[1]
    tour = Tour(heads, tails, np.ones(len(strokes), bool), colour, graph, g.order, g.reversed,
                heads[g.order[0]])
    before = tour.travel
    tour.improve()
    painted = [strokes[i].reversed() if r else strokes[i] for i, r in zip(tour.order, tour.flipped)]
    moves = [np.linalg.norm(b.start - a.end) for a, b in zip(painted, painted[1:])]
    assert tour.travel == pytest.approx(np.linalg.norm(painted[0].start - heads[g.order[0]])
                                        + sum(moves), rel=1e-12)
    assert tour.travel < before
    assert len(graph.violations(tour.order)) == 0


def test_bad_method():
    with pytest.raises(ValueError, match="ordering method"):
        order_strokes([], None, "fastest")
    assert len(order_strokes([], None).order) == 0
