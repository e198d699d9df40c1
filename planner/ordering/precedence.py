"""Which strokes must keep their input order: the footprint overlap graph.

A picture painted with opaque strokes shows, at each point, the grey of the last stroke
that covers it. Reordering keeps every point's grey if, for every pair of strokes whose
footprints overlap and whose greys differ, the earlier one (in input order) stays earlier.
Same-grey pairs may swap.

Rule (conservative, decided exactly): strokes i < j get the edge i -> j when their colours
differ and their outlined footprints (`planner.ordering.footprint_segments`: polylines whose footprints hold
the strokes' and are at most 2 x CHORD_TOL = 0.2 mm larger) come within `margin` (0.5 mm)
of each other. Near-touching strokes thus count as overlapping, so a rasteriser that draws a
footprint up to margin / 2 larger still gives the same picture in any allowed order.

Speed: bounding boxes (sort and sweep) give candidate pairs. Then, for all pairs at once,
round by round, the larger of each pair's two nodes (parts of a stroke's segment list,
`Footprints` trees) is split in halves: a pair of nodes whose boxes stay apart is dropped,
one whose middle vertex discs meet proves the overlap, and two single segments get the
exact cone test.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from planner.ordering.footprint_segments import Footprints, box_pairs
from planner.strokes.stroke import Stroke

DEFAULT_MARGIN = 5e-4  # m: footprints closer than this count as overlapping


@dataclass(frozen=True, eq=False)
class Precedence:
    """The overlap DAG on n strokes: edge (i, j), i < j, means i must be painted before j."""

    n: int
    edges: np.ndarray  # (E, 2) int, sorted, i < j
    candidates: int  # different-colour pairs whose bounding boxes meet
    margin: float

    def predecessors(self) -> list[np.ndarray]:
        return _adjacency(self.n, self.edges[:, 1], self.edges[:, 0])

    def successors(self) -> list[np.ndarray]:
        return _adjacency(self.n, self.edges[:, 0], self.edges[:, 1])

    def violations(self, order: Sequence[int]) -> np.ndarray:
        """Edges (i, j) that `order` (a permutation of range(n)) paints j before i."""
        order = np.asarray(order, dtype=int)
        if not np.array_equal(np.sort(order), np.arange(self.n)):
            raise ValueError(f"order is not a permutation of the {self.n} strokes")
        position = np.empty(self.n, dtype=int)
        position[order] = np.arange(self.n)
        return self.edges[position[self.edges[:, 0]] > position[self.edges[:, 1]]]


def precedence_graph(strokes: Sequence[Stroke], colours: Sequence | None = None, *,
                     margin: float = DEFAULT_MARGIN,
                     footprints: Sequence[Sequence[Stroke]] | None = None) -> Precedence:
    """The precedence DAG of `strokes` in their input order.

    colours: a paint key per stroke (e.g. cup index); equal keys never get an edge.
    Default: the grey value. footprints: per stroke, the strokes actually painted for it
    (its parallel passes); default: the stroke itself.
    """
    n = len(strokes)
    colours = np.asarray([s.grey for s in strokes] if colours is None else colours)
    parts = [[s] for s in strokes] if footprints is None else list(footprints)
    if colours.shape != (n,) or len(parts) != n:
        raise ValueError(f"need one colour and one footprint list per stroke: {n} strokes, "
                         f"{colours.shape} colours, {len(parts)} footprint lists")
    if any(len(p) == 0 for p in parts):
        raise ValueError("every stroke needs at least one footprint stroke")
    if margin < 0:
        raise ValueError(f"margin must be >= 0, got {margin}")
    if n < 2:
        return Precedence(n=n, edges=np.zeros((0, 2), dtype=int), candidates=0, margin=margin)
    shapes = Footprints(parts)
    i, j = box_pairs(*_stroke_boxes(shapes, margin / 2))
    keep = colours[i] != colours[j]
    pairs = np.stack([i[keep], j[keep]], axis=1)
    edges = pairs[_overlapping(pairs, shapes, margin)].astype(int)
    edges = edges[np.lexsort((edges[:, 1], edges[:, 0]))]
    return Precedence(n=n, edges=edges, candidates=len(pairs), margin=margin)


def _stroke_boxes(shapes: Footprints, pad: float) -> tuple[np.ndarray, np.ndarray]:
    box = shapes.box[:shapes.n]  # the roots
    return box[:, :2] - pad, -box[:, 2:] + pad


def _overlapping(pairs: np.ndarray, shapes: Footprints, margin: float) -> np.ndarray:
    """Indices of the stroke pairs whose outlines come within `margin`."""
    proved = np.zeros(len(pairs), dtype=bool)
    pair = np.arange(len(pairs))
    a, b = pairs[:, 0].copy(), pairs[:, 1].copy()  # tree nodes (the strokes' roots)
    while len(pair):
        # One segment each: the exact test decides. Larger nodes: their middle vertex
        # discs (inside the outlines) may prove the overlap before any splitting.
        single = (shapes.size[a] == 1) & (shapes.size[b] == 1)
        hit = np.zeros(len(pair), dtype=bool)
        hit[single] = shapes.segment_gap(shapes.start[a[single]], shapes.start[b[single]]) <= margin
        d = shapes.mid_xy[a] - shapes.mid_xy[b]
        hit |= ~single & (np.hypot(d[:, 0], d[:, 1]) <= shapes.mid_r[a] + shapes.mid_r[b] + margin)
        proved[pair[hit]] = True
        split = ~single & ~proved[pair]
        pair, a, b = pair[split], a[split], b[split]
        # Split the larger node of each pair into its two halves.
        first = shapes.size[a] >= shapes.size[b]
        big = np.where(first, a, b)
        pair = np.concatenate([pair, pair])
        other = np.concatenate([np.where(first, b, a)] * 2)
        half = np.concatenate([shapes.left[big], shapes.right[big]])
        first = np.concatenate([first, first])
        a, b = np.where(first, half, other), np.where(first, other, half)
        # Keep the pairs whose boxes come within margin (lo_a <= hi_b + margin and
        # lo_b <= hi_a + margin, in x and y) and that are not settled.
        near = np.all(shapes.box[a] + shapes.box_swapped[b] <= margin, axis=1)
        keep = near & ~proved[pair]
        pair, a, b = pair[keep], a[keep], b[keep]
    return np.flatnonzero(proved)


def _adjacency(n: int, key: np.ndarray, value: np.ndarray) -> list[np.ndarray]:
    by_key = np.argsort(key, kind="stable")
    return np.split(value[by_key], np.searchsorted(key[by_key], np.arange(1, n)))
