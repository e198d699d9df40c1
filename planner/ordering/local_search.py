"""Shorter pen-up travel for a painting sequence, keeping its precedence and colour runs.

A sequence is a list of strokes, each painted from its head or, if reversible, from its
tail; pen-up travel is the sum of the straight moves from each stroke's end to the next
stroke's start (the path starts at a given point and ends free). Two moves improve it:

* relocate: take one stroke out and put it into another gap, either way round, where all
  its predecessors stay before it and all its successors after, and where a neighbour has
  its colour (so no colour change is added; one may go away);
* 2-opt within a colour run: reverse a stretch of the run, flipping each stroke. A run's
  strokes have no edges among themselves (same colour) and all others lie outside it, so
  any order inside a run keeps the precedence.

Candidates come from neighbour lists (the strokes with an end nearest to a stroke's ends)
and are evaluated for all strokes at once; then the best improving moves that touch
disjoint positions (and, for relocations, strokes without an edge between them) are applied
together, so each move's gain is exactly what it was evaluated at. Repeat until no move
improves the travel.
"""

from __future__ import annotations

import numpy as np

from planner.ordering.footprint_segments import ranges
from planner.ordering.precedence import Precedence

NEIGHBOURS = 10  # candidate strokes per stroke end
CHAIN = 2  # or-opt moves chains of up to this many strokes
SPAN = 128  # 2-opt tries every stretch up to this long (longer: from the neighbour lists)
PASSING = 6  # candidate gaps per stroke end whose move passes near it
SAMPLE_STEP = 5e-3  # m, sampling of the moves for finding those gaps
MAX_BATCHES = 200  # guard: local search stops after this many batches of moves
_EPS = 1e-12  # m: smallest improvement a move must make


def _dist(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    return np.abs(p - q)  # points are complex numbers x + iy here: fewer temporaries


def _complex(points: np.ndarray) -> np.ndarray:
    points = np.asarray(points, dtype=float)
    return points[..., 0] + 1j * points[..., 1]


def _real(points: np.ndarray) -> np.ndarray:
    return np.stack([points.real, points.imag], axis=-1)


class Tour:
    """A sequence of strokes (heads, tails: (n, 2) arrays) improved in place.

    order[k]: the stroke at position k; flipped[k]: painted tail to head; colour: (n,) int
    per stroke; start: where the brush comes from."""

    def __init__(self, heads, tails, reversible, colour, precedence: Precedence,
                 order, flipped, start):
        self.heads, self.tails, self.reversible = _complex(heads), _complex(tails), reversible
        self.colour = np.asarray(colour)
        self.edges = precedence.edges
        self.preds, self.succs = precedence.predecessors(), precedence.successors()
        self.order = np.array(order, dtype=int)
        self.flipped = np.array(flipped, dtype=bool)
        self.start = _complex(start)
        self.near = _neighbours(heads, tails, self.colour, NEIGHBOURS)
        self._update()

    def _update(self) -> None:
        f = self.flipped
        self.a = np.where(f, self.tails[self.order], self.heads[self.order])  # painted starts
        self.b = np.where(f, self.heads[self.order], self.tails[self.order])  # painted ends
        self.col = self.colour[self.order]
        self.pos = np.empty(len(self.order), dtype=int)
        self.pos[self.order] = np.arange(len(self.order))
        n = len(self.order)
        # prev[g] / nxt[g]: the points either side of gap g (between positions g - 1 and
        # g); the path's start before gap 0, nothing (a free end) after gap n.
        self.prev = np.concatenate([[self.start], self.b])
        self.nxt = np.concatenate([self.a, [0.0]])
        self.edge = _dist(self.prev, self.nxt)
        self.edge[n] = 0.0

    @property
    def travel(self) -> float:
        return float(self.edge.sum())

    def improve(self, active: np.ndarray | None = None, passing: bool = True) -> None:
        """Batches of moves until none helps. After the first batch (`active` strokes, or
        all), only the strokes near the last batch's changes (their neighbour lists).
        passing: also try the gaps whose moves pass near a stroke (slower per batch)."""
        active = np.ones(len(self.order), dtype=bool) if active is None else active.copy()
        for _ in range(MAX_BATCHES):
            changed = np.concatenate([self._relocate_batch(active, passing),
                                      self._two_opt_batch(active)])
            if len(changed) == 0:
                break
            active[:] = False
            active[changed] = True
            active[self.near[changed].ravel()] = True

    def perturb(self, kicks: int, seed: int = 0) -> None:
        """Iterated local search: `kicks` times, reverse a random stretch in each of three
        random runs (flipping the strokes that may be flipped), improve around them, and
        keep the result only if the travel fell."""
        rng = np.random.default_rng(seed)
        n = len(self.order)
        for _ in range(kicks):
            run = np.concatenate([[0], np.cumsum(self.col[1:] != self.col[:-1])])
            first = np.concatenate([[0], np.flatnonzero(np.diff(run)) + 1])
            size = np.diff(np.concatenate([first, [n]]))
            big = np.flatnonzero(size >= 2)
            if len(big) == 0:
                return
            saved = self.order.copy(), self.flipped.copy(), self.travel
            ends = []
            for r in rng.choice(big, 3):  # reverse a random stretch in three random runs
                i, j = first[r] + np.sort(rng.choice(size[r], 2, replace=False))
                self.order[i:j + 1] = self.order[i:j + 1][::-1].copy()
                turn = self.reversible[self.order[i:j + 1]]  # the others keep their way
                self.flipped[i:j + 1] = self.flipped[i:j + 1][::-1] != turn
                ends += [i - 1, i, j, j + 1]
            self._update()
            touched = self.order[np.clip(ends, 0, n - 1)]
            active = np.zeros(n, dtype=bool)
            active[touched] = True
            active[self.near[touched].ravel()] = True
            self.improve(active, passing=False)
            if self.travel >= saved[2] - _EPS:
                self.order, self.flipped = saved[0], saved[1]
                self._update()

    def _to_next(self, points: np.ndarray, gaps: np.ndarray) -> np.ndarray:
        """Distance from points to the point after each gap (0 past the free end)."""
        return np.where(gaps < len(self.order), _dist(points, self.nxt[gaps]), 0.0)

    # -- relocate -----------------------------------------------------------------------

    def _relocate_batch(self, active: np.ndarray, passing: bool) -> np.ndarray:
        """Move chains of 1 to CHAIN same-colour strokes (or-opt) to their best gaps;
        chains that start or end with an `active` stroke. Returns the strokes changed."""
        n = len(self.order)
        if n < 2:
            return np.zeros(0, dtype=int)
        lo = np.zeros(n, dtype=int)  # per stroke, the first allowed gap: after its preds
        np.maximum.at(lo, self.edges[:, 1], self.pos[self.edges[:, 0]] + 1)
        hi = np.full(n, n)  # and the last: before its successors
        np.minimum.at(hi, self.edges[:, 0], self.pos[self.edges[:, 1]])
        lo, hi = lo[self.order], hi[self.order]  # per position
        passing = self._gaps_passing(active) if passing else np.zeros((n, 0), dtype=int)
        run = np.concatenate([[0], np.cumsum(self.col[1:] != self.col[:-1])])
        fixed = np.concatenate([[0], np.cumsum(~self.reversible[self.order])])
        found = []
        for length in range(1, min(CHAIN, n) + 1):
            p = np.arange(n - length + 1)
            last = p + length - 1
            keep = (run[p] == run[last]) & (active[self.order[p]] | active[self.order[last]])
            p, last = p[keep], last[keep]
            chain_lo = np.max([lo[p + k] for k in range(length)], axis=0)
            chain_hi = np.min([hi[p + k] for k in range(length)], axis=0)
            ends = self.order[p], self.order[last]
            gaps = np.hstack([self.pos[self.near[ends[0]]], self.pos[self.near[ends[1]]] + 1,
                              passing[ends[0]], passing[ends[1]]])
            c = self.col[p][:, None]
            beside = ((gaps > 0) & (self.col[np.maximum(gaps - 1, 0)] == c)) | \
                ((gaps < n) & (self.col[np.minimum(gaps, n - 1)] == c))
            ok = beside & (gaps >= chain_lo[:, None]) & (gaps <= chain_hi[:, None]) & \
                ((gaps < p[:, None]) | (gaps > last[:, None] + 1))
            gain = self.edge[p] + self.edge[last + 1] - self._to_next(self.prev[p], last + 1)
            prev, base = self.prev[gaps], self.edge[gaps]
            can_flip = (fixed[last + 1] == fixed[p])[:, None]
            for backwards in (False, True):
                head, tail = (self.b[last], self.a[p]) if backwards else (self.a[p], self.b[last])
                cost = _dist(prev, head[:, None]) + self._to_next(tail[:, None], gaps) - base
                cost = np.where(ok & (can_flip | (not backwards)), cost, np.inf)
                k = np.argmin(cost, axis=1)
                value = cost[np.arange(len(p)), k] - gain
                good = value < -_EPS
                found.append(np.stack([value[good], p[good], np.full(good.sum(), length),
                                       gaps[np.arange(len(p)), k][good],
                                       np.full(good.sum(), backwards)], axis=1))
        return self._apply_moves(np.concatenate(found))

    def _apply_moves(self, moves: np.ndarray) -> np.ndarray:
        """Apply the best moves (value, start, length, gap, backwards) that touch disjoint
        positions and strokes without edges between them, all at once. Returns the
        strokes moved or next to a move."""
        n = len(self.order)
        chosen = np.zeros(n, dtype=bool)  # strokes moved
        touched = np.zeros(n + 2, dtype=bool)  # positions, shifted by one
        key = np.arange(n, dtype=float)
        flipped = self.flipped.copy()
        count = 0
        for _, p, length, gap, backwards in moves[np.argsort(moves[:, 0])].tolist():
            p, length, gap = int(p), int(length), int(gap)
            chain = self.order[p:p + length]
            if touched[p:p + length + 2].any() or touched[gap:gap + 2].any() or any(
                    chosen[self.preds[x]].any() or chosen[self.succs[x]].any() for x in chain):
                continue
            touched[p:p + length + 2] = True
            touched[gap:gap + 2] = True
            chosen[chain] = True
            rank = np.arange(length)[::-1] if backwards else np.arange(length)
            key[p:p + length] = gap - 1 + (rank + 1) / (length + 1)
            if backwards:
                flipped[p:p + length] = ~flipped[p:p + length]
            count += 1
        changed = self.order[np.flatnonzero(touched[1:n + 1])]
        if count:
            perm = np.argsort(key, kind="stable")
            self.order, self.flipped = self.order[perm], flipped[perm]
            self._update()
        return changed

    def _gaps_passing(self, active: np.ndarray) -> np.ndarray:
        """Per `active` stroke: gaps of its colour whose straight move passes near its ends
        (a long move takes in a stroke on its way at little cost), found among samples of
        the moves every SAMPLE_STEP. Others get gap 0 (just one more candidate)."""
        from scipy.spatial import cKDTree

        n = len(self.order)
        g = np.arange(n)  # gaps 0 .. n - 1 have a move; gap n (the free end) is a neighbour's
        length = _dist(self.prev[g], self.nxt[g])
        count = np.ceil(length / SAMPLE_STEP).astype(int) + 1
        gap = np.repeat(g, count)
        t = (np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)) / \
            np.repeat(np.maximum(count - 1, 1), count)
        points = _real(self.prev[gap] + t * (self.nxt[gap] - self.prev[gap]))
        out = np.zeros((n, 2 * PASSING), dtype=int)
        left = np.concatenate([[-1], self.col])  # colour before / after each gap
        right = np.concatenate([self.col, [-1]])
        for c in np.unique(self.col):
            mine = (left[gap] == c) | (right[gap] == c)
            strokes = np.flatnonzero((self.colour == c) & active)
            k = min(PASSING, int(mine.sum()))
            tree = cKDTree(points[mine])
            ends = _real(np.concatenate([self.heads[strokes], self.tails[strokes]]))
            hit = gap[mine][tree.query(ends, k=k)[1].reshape(len(ends), k)]
            out[strokes, :k] = hit[:len(strokes)]
            out[strokes, PASSING:PASSING + k] = hit[len(strokes):]
            out[strokes, k:PASSING] = hit[:len(strokes), :1]
            out[strokes, PASSING + k:] = hit[len(strokes):, :1]
        return out

    # -- 2-opt --------------------------------------------------------------------------

    def _two_opt_batch(self, active: np.ndarray) -> np.ndarray:
        """Reverse positions i..j of one run: every j < i + SPAN, and farther j among the
        positions of the strokes whose ends lie nearest the point before i."""
        n = len(self.order)
        if n == 0:
            return np.zeros(0, dtype=int)
        run = np.concatenate([[0], np.cumsum(self.col[1:] != self.col[:-1])])
        run_end = np.concatenate([np.flatnonzero(np.diff(run)) + 1, [n]])[run]
        fixed = np.concatenate([[0], np.cumsum(~self.reversible[self.order])])
        first = np.arange(n)
        first = first[active[self.order] | active[self.order[np.maximum(first - 1, 0)]]]
        count = np.minimum(run_end[first], first + SPAN) - first
        i = np.repeat(first, count)
        j = ranges(first, count)
        far_i = np.repeat(first, self.near.shape[1])
        far_j = self.pos[self.near[self.order[np.maximum(first - 1, 0)]]].ravel()
        far = (far_j >= far_i + SPAN) & (far_j < run_end[far_i])
        i, j = np.concatenate([i, far_i[far]]), np.concatenate([j, far_j[far]])
        keep = fixed[j + 1] == fixed[i]  # all of i..j may be painted backwards
        i, j = i[keep], j[keep]
        delta = _dist(self.prev[i], self.b[j]) + self._to_next(self.a[i], j + 1) \
            - self.edge[i] - self.edge[j + 1]
        good = delta < -_EPS
        i, j, delta = i[good], j[good], delta[good]
        by_gain = np.argsort(delta)
        covered = np.zeros(n + 2, dtype=bool)  # positions i - 1 .. j + 1, shifted by one
        moves = 0
        for s, e in zip(i[by_gain], j[by_gain]):
            if covered[s:e + 3].any():
                continue
            covered[s:e + 3] = True
            self.order[s:e + 1] = self.order[s:e + 1][::-1].copy()
            self.flipped[s:e + 1] = ~self.flipped[s:e + 1][::-1]
            moves += 1
        if moves:
            self._update()
        return self.order[np.flatnonzero(covered[1:n + 1])]


def _neighbours(heads: np.ndarray, tails: np.ndarray, colour: np.ndarray, k: int) -> np.ndarray:
    """Per stroke: the strokes of its colour with an end among the k nearest to either of
    its ends (moves only go beside strokes of the same colour); padded with itself."""
    from scipy.spatial import cKDTree

    n = len(heads)
    near = np.repeat(np.arange(n)[:, None], 2 * k, axis=1)
    for c in np.unique(colour):
        members = np.flatnonzero(colour == c)
        m = len(members)
        kk = min(k, 2 * m)
        ends = np.vstack([heads[members], tails[members]])
        idx = cKDTree(ends).query(ends, k=kk)[1].reshape(2 * m, kk)
        owner = members[idx % m]
        near[members, :kk] = owner[:m]
        near[members, k:k + kk] = owner[m:]
    return near
