"""Precedence: the overlap graph against dense sampling, and the exact cone distance.

Reference: footprints sampled densely along both centrelines (discs at every sample), with
the sampling error bounded, so the graph is checked to hold every true overlap and nothing
farther apart than its stated slack.
"""

from __future__ import annotations

import numpy as np
import pytest

from planner.ordering.footprint_segments import CHORD_TOL, cone_gap
from planner.ordering.precedence import DEFAULT_MARGIN, precedence_graph
from planner.strokes.stroke import BEZIER, POLYLINE, Stroke
from planner.strokes.synthetic_sets import random_strokes


def _dense(stroke: Stroke, step: float = 2e-4):
    """Points every <= step along the true centreline and their radii."""
    if stroke.kind == BEZIER:
        rough = np.linalg.norm(np.diff(stroke.points, axis=0), axis=1).sum()
        t = np.linspace(0, 1, int(rough / step) + 2)
        return stroke.at(t), stroke.radii[0] + (stroke.radii[1] - stroke.radii[0]) * t
    pts, radii = [], []
    for (a, b), (ra, rb) in zip(zip(stroke.points, stroke.points[1:]),
                                zip(stroke.radii, stroke.radii[1:])):
        u = np.linspace(0, 1, int(np.linalg.norm(b - a) / step) + 2)
        pts.append(a + u[:, None] * (b - a))
        radii.append(ra + u * (rb - ra))
    return np.vstack(pts), np.concatenate(radii)


def _dense_gap(s: Stroke, t: Stroke, step: float) -> float:
    """Least gap between sampled discs: at most `step` more than the true gap."""
    (p, r), (q, u) = _dense(s, step), _dense(t, step)
    far = _box_gap(p, r, q, u)
    if far > 0.01:
        return far  # a lower bound is enough this far apart
    d = np.linalg.norm(p[:, None] - q[None], axis=2) - r[:, None] - u[None]
    return float(d.min())


def _box_gap(p, r, q, u) -> float:
    lo_a, hi_a = (p - r[:, None]).min(0), (p + r[:, None]).max(0)
    lo_b, hi_b = (q - u[:, None]).min(0), (q + u[:, None]).max(0)
    return float(np.max(np.maximum(lo_b - hi_a, lo_a - hi_b)))


def _mixed_strokes(n: int, seed: int) -> list[Stroke]:
    rng = np.random.default_rng(seed)
    out = random_strokes(n, (0.12, 0.1), seed)
    for k in range(0, n, 3):  # a third become polylines, some with a zero-length segment
        steps = rng.uniform(-0.015, 0.015, (int(rng.integers(2, 6)), 2))
        pts = rng.uniform([0.02, 0.02], [0.1, 0.08]) + np.cumsum(steps, axis=0)
        if k % 2:
            pts = np.vstack([pts[:1], pts])
        out[k] = Stroke(POLYLINE, pts, rng.uniform(0, 0.006, len(pts)), out[k].grey, index=k)
    return [Stroke(s.kind, s.points, s.radii * 0.5, round(s.grey * 3) / 3, index=i)
            for i, s in enumerate(out)]


def test_cone_gap_matches_dense_sampling():
    rng = np.random.default_rng(1)
    for i in range(100):
        a0, a1, b0, b1 = rng.uniform(-1, 1, (4, 2))
        ra0, ra1, rb0, rb1 = rng.uniform(0, 0.4, 4)
        if i % 5 == 0:
            a1 = a0.copy()  # a disc
        if i % 7 == 0:
            ra1 = ra0 + rng.uniform(1, 2)  # one end disc holds the other
        g = cone_gap(a0, a1, ra0, ra1, b0, b1, rb0, rb1)
        u = np.linspace(0, 1, 500)[:, None]
        d = np.linalg.norm((a0 + u * (a1 - a0))[:, None] - (b0 + u * (b1 - b0))[None], axis=2) \
            - (ra0 + u * (ra1 - ra0)) - (rb0 + u * (rb1 - rb0)).T
        dense = d.min()
        if dense > 0:
            assert g <= dense + 1e-12  # never farther than any sampled pair
        if g > 0:
            assert dense - g < 6e-3  # and as close as the sampling can tell
        else:
            assert dense < 6e-3  # an overlap it reports is there (or within the sampling)
        if dense < 0:
            assert g <= 0


def test_graph_holds_every_overlap_and_nothing_far():
    strokes = _mixed_strokes(40, 3)
    graph = precedence_graph(strokes)
    edges = {tuple(e) for e in graph.edges.tolist()}
    step = 1e-4  # dense sampling: a sampled gap is at most about this above the true one
    slack = 4 * CHORD_TOL + 2 * step  # outline inflation, both strokes, + the sampling
    for i in range(len(strokes)):
        for j in range(i + 1, len(strokes)):
            if strokes[i].grey == strokes[j].grey:
                assert (i, j) not in edges
                continue
            gap = _dense_gap(strokes[i], strokes[j], step)
            if gap < DEFAULT_MARGIN:
                assert (i, j) in edges, f"missed overlap {i} {j} gap {gap}"
            elif gap > DEFAULT_MARGIN + slack:
                assert (i, j) not in edges, f"edge {i} {j} but gap {gap}"
    assert all(i < j for i, j in edges)
    assert len(edges) > 20  # the set overlaps enough for the test to mean something


def test_margin_counts_near_touching_strokes():
    a = Stroke(POLYLINE, np.array([[0.0, 0.0], [0.05, 0.0]]), np.full(2, 0.002), 0.1)
    for gap, expected in ((0.4e-3, 1), (0.7e-3, 0)):
        b = Stroke(POLYLINE, np.array([[0.0, 0.004 + gap], [0.05, 0.004 + gap]]),
                   np.full(2, 0.002), 0.9)
        assert len(precedence_graph([a, b]).edges) == expected
        assert len(precedence_graph([a, b], margin=0.0).edges) == 0


def test_footprints_of_passes_and_colour_keys():
    wide = Stroke(POLYLINE, np.array([[0.0, 0.0], [0.1, 0.0]]), np.full(2, 0.001), 0.2)
    far = Stroke(POLYLINE, np.array([[0.0, 0.02], [0.1, 0.02]]), np.full(2, 0.001), 0.8)
    passes = [[wide, Stroke(POLYLINE, wide.points + [0, 0.018], wide.radii, 0.2)], [far]]
    assert len(precedence_graph([wide, far]).edges) == 0
    assert precedence_graph([wide, far], footprints=passes).edges.tolist() == [[0, 1]]
    assert len(precedence_graph([wide, far], colours=[3, 3], footprints=passes).edges) == 0


def test_violations_and_bad_input():
    strokes = _mixed_strokes(30, 5)
    graph = precedence_graph(strokes)
    assert len(graph.violations(np.arange(30))) == 0
    i, j = graph.edges[0]
    order = np.arange(30)
    order[[i, j]] = order[[j, i]]
    assert [i, j] in graph.violations(order).tolist()
    with pytest.raises(ValueError, match="permutation"):
        graph.violations(np.zeros(30, dtype=int))
    with pytest.raises(ValueError, match="one colour"):
        precedence_graph(strokes, colours=[0, 1])
    with pytest.raises(ValueError, match="margin"):
        precedence_graph(strokes, margin=-1.0)
    assert len(precedence_graph(strokes[:1]).edges) == 0
