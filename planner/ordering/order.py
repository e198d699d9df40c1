"""Painting order: few colour changes, little pen-up travel, the same picture.

Every order here keeps each precedence edge (`planner.ordering.precedence`), so the picture stays
the same. Stages:

1. Colour runs (`colour_runs`): a topological sort that paints, in one run, every ready
   stroke (all its predecessors painted) of the current colour. Painting strokes of one
   colour never readies another of that colour (same-colour pairs have no edges), so a
   run is exactly the ready set, and any order inside a run keeps the precedence (all of
   a stroke's edges lead to earlier or later runs). The next colour is the one with the
   most ready strokes relative to what is left of it (a colour is best painted when most
   of it can go at once); among equals the lightest: light to dark where the order allows.
2. Greedy ("greedy" stops here): within each run, nearest neighbour from where the brush
   is, each stroke painted from whichever end is nearer where the brush allows
   (`planner.strokes.passes.can_reverse`).
3. Local search ("optimised"): or-opt relocation across runs and 2-opt within runs
   (`planner.ordering.local_search`), then a short iterated local search on small paintings.

Pen-up travel: the sum of the straight moves on the canvas from each stroke's end to the
next one's start (trips to the cups are the schedule's, `planner.ordering.schedule`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from cell.layout import BrushSpec
from planner.ordering.precedence import DEFAULT_MARGIN, Precedence, precedence_graph
from planner.strokes.stroke import Stroke
from planner.ordering.local_search import Tour

METHODS = ("input", "greedy", "optimised")
#: Iterated local search after the local search: KICK_STROKES / n kicks (cheap for small
#: paintings, where the first local optimum leaves the most to gain), at most MAX_KICKS
#: and at most n.
KICK_STROKES, MAX_KICKS = 25_000, 100


@dataclass(frozen=True, eq=False)
class Ordering:
    """Strokes in painting order: position k paints strokes[order[k]], end to start when
    reversed[k]."""

    order: np.ndarray  # (n,) int
    reversed: np.ndarray  # (n,) bool
    method: str
    colour_changes: int
    travel: float  # m, pen-up on the canvas between consecutive strokes
    edges: int  # precedence edges kept
    seconds: float  # time to order, precedence included

    def strokes(self, strokes: Sequence[Stroke]) -> list[Stroke]:
        """The strokes in this order, each the way round it is painted."""
        return [strokes[i].reversed() if r else strokes[i]
                for i, r in zip(self.order, self.reversed)]


def order_strokes(strokes: Sequence[Stroke], brush: BrushSpec | None = None,
                  method: str = "optimised", *, colours: Sequence | None = None,
                  precedence: Precedence | None = None,
                  footprints: Sequence[Sequence[Stroke]] | None = None,
                  margin: float = DEFAULT_MARGIN,
                  start: np.ndarray | None = None) -> Ordering:
    """Order `strokes` for painting (see the module notes).

    brush: decides which strokes may be painted backwards (`planner.strokes.passes.can_reverse`);
    None: none. colours: a paint key per stroke (default: its grey). precedence: a graph
    computed before (else built here from `footprints`, `margin`). start: where the brush
    comes from (canvas m); default: the first run's first stroke in input order.
    """
    if method not in METHODS:
        raise ValueError(f"unknown ordering method {method!r}: expected one of {METHODS}")
    t0 = time.perf_counter()
    n = len(strokes)
    keys = np.asarray([s.grey for s in strokes] if colours is None else colours)
    if keys.shape != (n,):
        raise ValueError(f"need one colour per stroke: {n} strokes, colours {keys.shape}")
    heads = np.array([s.start for s in strokes]).reshape(n, 2)
    tails = np.array([s.end for s in strokes]).reshape(n, 2)
    order, flipped = np.arange(n), np.zeros(n, dtype=bool)
    if method != "input" and n:
        if precedence is None:
            precedence = precedence_graph(strokes, keys, margin=margin, footprints=footprints)
        if precedence.n != n:
            raise ValueError(f"precedence graph is for {precedence.n} strokes, not {n}")
        reversible = np.array([_reversible(s, brush) for s in strokes], dtype=bool)
        code = np.unique(keys, return_inverse=True)[1]
        lightness = np.zeros(code.max() + 1)
        np.maximum.at(lightness, code, [s.grey for s in strokes])
        runs = colour_runs(code, precedence, lightness)
        here = heads[runs[0][0]] if start is None else np.asarray(start, dtype=float)
        origin = here
        order, flipped = [], []
        for run in runs:
            run_order, run_flipped, here = _greedy(heads[run], tails[run], reversible[run], here)
            order.append(run[run_order])
            flipped.append(run_flipped)
        order, flipped = np.concatenate(order), np.concatenate(flipped)
        if method == "optimised":
            tour = Tour(heads, tails, reversible, code, precedence, order, flipped, origin)
            tour.improve()
            tour.perturb(min(MAX_KICKS, KICK_STROKES // n, n))
            order, flipped = tour.order, tour.flipped
        if len(precedence.violations(order)):
            raise RuntimeError("internal error: the ordering broke a precedence edge")
    edges = 0 if precedence is None else len(precedence.edges)
    a = np.where(flipped[:, None], tails[order], heads[order])
    b = np.where(flipped[:, None], heads[order], tails[order])
    travel = float(np.sum(np.linalg.norm(a[1:] - b[:-1], axis=1)))
    changes = int(np.sum(keys[order][1:] != keys[order][:-1]))
    return Ordering(order=order, reversed=flipped, method=method, colour_changes=changes,
                    travel=travel, edges=edges, seconds=time.perf_counter() - t0)


def _reversible(stroke: Stroke, brush: BrushSpec | None) -> bool:
    if brush is None:
        return False
    from planner.strokes.passes import can_reverse

    return can_reverse(stroke, brush)


def colour_runs(colour: np.ndarray, precedence: Precedence,
                lightness: np.ndarray) -> list[np.ndarray]:
    """The strokes of each colour run, in painting order (stage 1 of the module notes).

    colour: (n,) int codes 0 .. k - 1; lightness: (k,) per code, larger = lighter."""
    n = len(colour)
    successors = precedence.successors()
    waiting = np.bincount(precedence.edges[:, 1], minlength=n)
    rank = np.argsort(-np.asarray(lightness), kind="stable")  # lightest first
    left = np.bincount(colour, minlength=len(lightness)).astype(float)
    ready = [set(np.flatnonzero((waiting == 0) & (colour == c)).tolist())
             for c in range(len(lightness))]
    runs = []
    while any(ready):
        count = np.array([len(r) for r in ready], dtype=float)
        share = np.where(count > 0, count / np.maximum(left, 1), -1.0)[rank]
        c = int(rank[np.argmax(share)])  # argmax keeps the first: the lightest of equals
        run = np.array(sorted(ready[c]), dtype=int)
        ready[c] = set()
        left[c] -= len(run)
        runs.append(run)
        unlocked = np.concatenate([successors[i] for i in run])
        np.subtract.at(waiting, unlocked, 1)
        for j in np.unique(unlocked[waiting[unlocked] == 0]):
            ready[colour[j]].add(int(j))
    if sum(len(r) for r in runs) != n:
        raise RuntimeError("internal error: the precedence graph has a cycle")
    return runs


def _greedy(heads: np.ndarray, tails: np.ndarray, reversible: np.ndarray, here: np.ndarray):
    """Nearest neighbour through one run from `here`: (order, flipped, where it ends)."""
    m = len(heads)
    free = np.ones(m, dtype=bool)
    order, flipped = np.empty(m, dtype=int), np.zeros(m, dtype=bool)
    for k in range(m):
        d_head = np.where(free, np.sum((heads - here) ** 2, axis=1), np.inf)
        d_tail = np.where(free & reversible, np.sum((tails - here) ** 2, axis=1), np.inf)
        i_head, i_tail = int(np.argmin(d_head)), int(np.argmin(d_tail))
        if d_tail[i_tail] < d_head[i_head]:
            order[k], flipped[k], here = i_tail, True, heads[i_tail]
        else:
            order[k], here = i_head, tails[i_head]
        free[order[k]] = False
    return order, flipped, here
