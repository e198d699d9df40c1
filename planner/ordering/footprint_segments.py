"""Painted footprints of many strokes as flat arrays of segments, for overlap queries.

A footprint is the union of discs along a stroke's centreline with the linearly
interpolated radius; for a polyline, each segment's footprint is a "cone", the convex hull
of its two end discs. Here every stroke is outlined by a polyline whose footprint contains
the stroke's and is at most 2 x CHORD_TOL larger (`_outline`), and a stroke painted as
several pieces (passes) is the union of their outlines.

The segments are stored grouped by stroke; a binary tree over each stroke's segments
(halving its list) gives the bounding boxes of ever smaller parts of its footprint, and
`segment_gap` the exact distance between two segments' cones.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from planner.strokes.stroke import BEZIER, Stroke

CHORD_TOL = 1e-4  # m


class Footprints:
    """The outlined footprints of n strokes, each the union of one or more pieces."""

    def __init__(self, parts: Sequence[Sequence[Stroke]]):
        pieces = [stroke for strokes in parts for stroke in strokes]
        owner = np.repeat(np.arange(len(parts)), [len(p) for p in parts])
        lines = [_outline(stroke) for stroke in pieces]
        counts = np.array([len(pts) for pts, _ in lines])
        vertex_piece = np.repeat(np.arange(len(pieces)), counts)
        xy = np.concatenate([pts for pts, _ in lines])
        r = np.concatenate([radii for _, radii in lines])
        first = np.flatnonzero(np.diff(vertex_piece) == 0)  # segments: first vertex index
        self.n = len(parts)
        self.a, self.b = xy[first], xy[first + 1]
        self.ra, self.rb = r[first], r[first + 1]
        self.offsets = np.concatenate([[0], np.cumsum(np.bincount(
            owner[vertex_piece[first]], minlength=self.n))])
        self._build_tree()

    def _build_tree(self) -> None:
        """Per stroke, a binary tree over its segment list: a node is a range start ..
        stop - 1, split at the middle, down to single segments. Arrays over the nodes:
        start, stop, size, left / right child (-1: a leaf) and box (lo_x, lo_y, -hi_x,
        -hi_y, so that a minimum over nodes is their joint box); node k < n is stroke k's
        root."""
        lo = np.minimum(self.a - self.ra[:, None], self.b - self.rb[:, None])
        hi = np.maximum(self.a + self.ra[:, None], self.b + self.rb[:, None])
        seg_box = np.hstack([lo, -hi])
        levels = [(self.offsets[:-1], self.offsets[1:])]  # breadth first
        children, total = [], self.n
        while True:
            s, e = levels[-1]
            split = np.flatnonzero(e - s > 1)
            kids = np.full((len(s), 2), -1)
            kids[split, 0] = total + 2 * np.arange(len(split))
            kids[split, 1] = kids[split, 0] + 1
            children.append(kids)
            if len(split) == 0:
                break
            mid = (s[split] + e[split]) // 2
            levels.append((np.column_stack([s[split], mid]).ravel(),
                           np.column_stack([mid, e[split]]).ravel()))
            total += 2 * len(split)
        self.start = np.concatenate([s for s, _ in levels])
        self.stop = np.concatenate([e for _, e in levels])
        self.size = self.stop - self.start
        self.left, self.right = np.concatenate(children).T
        self.box = seg_box[self.start].copy()  # right for the leaves
        first = np.cumsum([0] + [len(s) for s, _ in levels])
        for lo_node, hi_node in reversed(list(zip(first[:-1], first[1:]))):  # bottom up
            nodes = np.arange(lo_node, hi_node)
            nodes = nodes[self.left[nodes] >= 0]
            self.box[nodes] = np.minimum(self.box[self.left[nodes]], self.box[self.right[nodes]])
        self.box_swapped = self.box[:, [2, 3, 0, 1]].copy()  # (-hi_x, -hi_y, lo_x, lo_y)
        middle = (self.start + self.stop) // 2  # a vertex inside each node: its disc
        self.mid_xy, self.mid_r = self.a[middle], self.ra[middle]

    def segment_gap(self, k: np.ndarray, m: np.ndarray) -> np.ndarray:
        """Exact gap between the cones of segments k and m; <= 0 where they overlap."""
        return cone_gap(self.a[k], self.b[k], self.ra[k], self.rb[k],
                        self.a[m], self.b[m], self.ra[m], self.rb[m])


def _outline(stroke: Stroke) -> tuple[np.ndarray, np.ndarray]:
    """Vertices and radii of a polyline whose footprint holds the stroke's and lies within
    2 x CHORD_TOL of it: a polyline itself; for a Bezier, `centreline(CHORD_TOL)` (within
    CHORD_TOL of the curve at equal parameter, so at equal radius) with CHORD_TOL added to
    the radii."""
    if stroke.kind == BEZIER:
        pts, radii = stroke.centreline(CHORD_TOL)
        return pts, radii + CHORD_TOL
    return np.asarray(stroke.points), np.asarray(stroke.radii)


def cone_gap(a0, a1, ra0, ra1, b0, b1, rb0, rb1) -> np.ndarray:
    """Distance between cone A = conv(D(a0, ra0), D(a1, ra1)) and cone B (vectorised);
    a value <= 0 means they overlap (not the depth).

    In the plane, the closest points of two disjoint cones lie on an end disc of one of
    them (a tangent side's closest point to anything convex is at its end, on an end
    circle), so the gap is the least of the four end-disc-to-other-cone distances. Two cones
    overlap iff that least distance is <= 0 or their centrelines cross (if no end disc
    meets the other cone, the overlap is bounded by the four tangent sides, which makes
    each centreline run across the other cone).
    """
    gap = np.minimum.reduce([_disc_to_cone(a0, ra0, b0, b1, rb0, rb1),
                             _disc_to_cone(a1, ra1, b0, b1, rb0, rb1),
                             _disc_to_cone(b0, rb0, a0, a1, ra0, ra1),
                             _disc_to_cone(b1, rb1, a0, a1, ra0, ra1)])
    return np.where(_crossing(a0, a1, b0, b1), np.minimum(gap, 0.0), gap)


def _disc_to_cone(p, rp, a0, a1, ra0, ra1) -> np.ndarray:
    """min over the segment of |p - c(s)| - r(s) - rp: along the segment (length L, radius
    slope k), the minimiser of sqrt((t - s)^2 + h^2) - r(s) is s = t + k h / sqrt(1 - k^2),
    clamped to [0, L] (the function is convex in s); when |k| >= 1 one end disc holds the
    other and the larger end is the minimiser."""
    d = a1 - a0
    length = np.hypot(d[..., 0], d[..., 1])
    safe = np.where(length > 0, length, 1.0)
    q = p - a0
    t = (q[..., 0] * d[..., 0] + q[..., 1] * d[..., 1]) / safe
    h = np.sqrt(np.maximum(q[..., 0] ** 2 + q[..., 1] ** 2 - t ** 2, 0.0))
    k = np.where(length > 0, (ra1 - ra0) / safe, 0.0)
    steep = np.abs(k) >= 1
    s = np.clip(t + np.where(steep, 0.0, k) * h / np.sqrt(np.maximum(1 - k ** 2, 1e-300)),
                0.0, length)
    s = np.where(steep, np.where(k > 0, length, 0.0), s)
    r = np.where(length > 0, ra0 + k * s, np.maximum(ra0, ra1))
    return np.sqrt((t - s) ** 2 + h ** 2) - r - rp


def _crossing(a0, a1, b0, b1) -> np.ndarray:
    """Whether segments a0-a1 and b0-b1 cross properly (a touching end is a disc case)."""
    def side(o, p, q):
        return (p[..., 0] - o[..., 0]) * (q[..., 1] - o[..., 1]) - \
            (p[..., 1] - o[..., 1]) * (q[..., 0] - o[..., 0])
    return (side(a0, a1, b0) * side(a0, a1, b1) < 0) & (side(b0, b1, a0) * side(b0, b1, a1) < 0)


def box_pairs(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """All pairs (i < j) of overlapping axis-aligned boxes: sort and sweep along x."""
    n = len(lo)
    if n < 2:
        return np.zeros(0, dtype=int), np.zeros(0, dtype=int)
    by_x = np.argsort(lo[:, 0], kind="stable")
    stop = np.searchsorted(lo[by_x, 0], hi[by_x, 0], side="right")
    start = np.arange(1, n + 1)
    count = np.maximum(stop - start, 0)
    a = by_x[np.repeat(np.arange(n), count)]
    b = by_x[ranges(start, count)]
    overlap = (lo[a, 1] <= hi[b, 1]) & (lo[b, 1] <= hi[a, 1])
    a, b = a[overlap], b[overlap]
    return np.minimum(a, b), np.maximum(a, b)


def ranges(first: np.ndarray, count: np.ndarray) -> np.ndarray:
    """Concatenated integer ranges first[k] .. first[k] + count[k] - 1."""
    base = np.cumsum(count) - count
    return np.arange(count.sum()) - np.repeat(base - first, count)
