"""TOPP-RA's two passes (Pham and Pham, 2018) for many paths at once.

A program has hundreds of paths to time, each a few hundred gridpoints long. toppra solves
one small LP per gridpoint and pass from Python (6-7 ms a path here, most of it call
overhead), so this module runs the same algorithm with each step done for every path
at once in numpy: the stages of all the paths in one array, the paths aligned at their
ends for the backward pass and at their starts for the forward pass.

Each stage i (between gridpoints s_i and s_i+1, delta_i apart) constrains the path
acceleration u and x = sdot^2 by two-sided rows lo <= a u + b x <= hi and bounds on x.
With two variables the stage LP needs no solver: u is eliminated exactly (Fourier-Motzkin).
Written with u alone on one side, every row gives an upper bound u <= p - r x and a lower
bound u >= p' - r x; x is feasible where every lower bound lies under every upper bound,
and each (upper, lower) pair is one linear inequality in x. So:

* controllable sets, backward from K_N = {0}: K_i is the x-interval where some u keeps
  x + 2 delta_i u in K_i+1; the pairs among a stage's own rows do not depend on K_i+1 and
  are done for all stages at once, only those with K_i+1's two rows step by step;
* forward from x_0 = 0: the largest u that the stage's upper bounds and K_i+1 allow, then
  toppra's guard against rounding (x_i+1 lowered by 0.01 % or 1e-8, kept inside K_i+1).

The result equals toppra's with its Seidel solver (`tests/test_reachability.py` compares
them on the paths of a program), and each path's profile is computed from its own numbers
only, so it does not depend on which paths are solved with it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

U_BOUND = 1e8  # |u| bound, as toppra's Seidel solver has (never reached by a real path)
_FLAT = 1e-12  # |a| below this: the row bounds x alone
_EMPTY = 1e-9  # an interval is empty where its lower end exceeds its upper by more
_START_SLACK = 1e-5  # x_0 = 0 may lie this far outside K_0 (toppra's SMALL)
_SHRINK, _SHRINK_ABS = 0.9999, 1e-8  # toppra's forward-pass guard


@dataclass(frozen=True)
class Problem:
    """One path's stages: gridpoints g (N+1,), rows lo <= a u + b x <= hi at each gridpoint
    (N+1, m; the last gridpoint starts no stage, its rows are ignored), and bounds x_lo <=
    x <= x_hi at each gridpoint (N+1,). lo may be -inf and hi +inf."""

    g: np.ndarray
    a: np.ndarray
    b: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    x_lo: np.ndarray
    x_hi: np.ndarray


@dataclass(frozen=True)
class Result:
    """x = sdot^2 at the gridpoints (None where the path is not controllable) and the
    controllable sets K (N+1, 2), NaN where empty."""

    x: np.ndarray | None
    K: np.ndarray


class _Stages:
    """Every stage of every problem, its rows as u-bounds: upper u <= p_up - r x, lower
    u >= p_lo - r x (one of each per row, the same r), and the x-interval its own rows
    allow."""

    def __init__(self, problems: list[Problem]):
        a = np.concatenate([p.a[:-1] for p in problems])
        b = np.concatenate([p.b[:-1] for p in problems])
        lo = np.concatenate([p.lo[:-1] for p in problems])
        hi = np.concatenate([p.hi[:-1] for p in problems])
        self.delta = np.concatenate([np.diff(p.g) for p in problems])
        ones = np.ones((len(a), 1))  # the u bound as one more row
        a, b = np.hstack([a, ones]), np.hstack([b, 0 * ones])
        lo, hi = np.hstack([lo, -U_BOUND * ones]), np.hstack([hi, U_BOUND * ones])
        x_lo = np.concatenate([p.x_lo[:-1] for p in problems]).astype(float)
        x_hi = np.concatenate([p.x_hi[:-1] for p in problems]).astype(float)
        with np.errstate(divide="ignore", invalid="ignore"):
            up, down, flat = a > _FLAT, a < -_FLAT, np.abs(a) <= _FLAT
            self.r = np.where(flat, 0.0, b / a)
            self.p_up = np.where(up, hi / a, np.where(down, lo / a, np.inf))
            self.p_lo = np.where(up, lo / a, np.where(down, hi / a, -np.inf))
            # a flat row bounds b x alone
            pos, neg = flat & (b > 0), flat & (b < 0)
            x_hi = np.minimum(x_hi, np.min(np.where(pos, hi / b, np.where(neg, lo / b, np.inf)),
                                           axis=1))
            x_lo = np.maximum(x_lo, np.max(np.where(pos, lo / b, np.where(neg, hi / b, -np.inf)),
                                           axis=1))
            zero = flat & (b == 0) & ((lo > 0) | (hi < 0))
            x_hi[zero.any(axis=1)] = -np.inf
            for k in range(self.r.shape[1]):  # the pairs (upper k, every lower)
                lo_k, hi_k, empty = _pair_bounds(self.p_up[:, k:k + 1], self.r[:, k:k + 1],
                                                 self.p_lo, self.r)
                x_lo, x_hi = np.maximum(x_lo, lo_k), np.minimum(x_hi, hi_k)
                x_hi[empty] = -np.inf
        self.x_lo, self.x_hi = x_lo, x_hi


def _pair_bounds(p_up, r_up, p_lo, r_lo):
    """The x-interval where p_lo - r_lo x <= p_up - r_up x for every pair (broadcast over
    the last axis), and where a parallel pair admits no x."""
    dr, dp = r_up - r_lo, p_up - p_lo
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = dp / dr
    hi = np.min(np.where(dr > 0, ratio, np.inf), axis=-1)
    lo = np.max(np.where(dr < 0, ratio, -np.inf), axis=-1)
    empty = np.any((dr == 0) & (dp < -_EMPTY), axis=-1)
    return lo, hi, empty


def solve(problems: list[Problem]) -> list[Result]:
    """TOPP-RA's rest-to-rest profile (sdot = 0 at both ends) of each problem."""
    if not problems:
        return []
    n = np.array([len(p.g) - 1 for p in problems])
    if np.any(n < 1):
        raise ValueError("a problem needs at least two gridpoints")
    stages = _Stages(problems)
    first = np.concatenate([[0], np.cumsum(n)[:-1]])  # each problem's first stage
    order = np.argsort(-n, kind="stable")  # longest first: the active ones are a prefix
    n_sorted, first_sorted = n[order], first[order]
    active = np.searchsorted(-n_sorted, -np.arange(n_sorted[0]), side="left")  # n > k
    steps = np.concatenate([[0], np.cumsum(active)])  # step k's rows: steps[k]:steps[k + 1]
    # the stages of step k, in the order of `order`: backward from each problem's end,
    # forward from its start
    k_of = np.repeat(np.arange(len(active)), active)
    j_of = np.arange(len(k_of)) - steps[k_of]
    back = first_sorted[j_of] + n_sorted[j_of] - 1 - k_of
    ahead = first_sorted[j_of] + k_of
    # K at gridpoint i of problem j: row first[j] + j + i; a stage's K_i: its row + j
    owner = np.repeat(np.arange(len(n)), n)
    K = np.zeros((int(n.sum()) + len(n), 2))
    K_back = _Backward(stages, back).run(steps)
    K[back + owner[back]] = K_back
    x = np.zeros(len(K))
    rows = ahead + owner[ahead] + 1  # each forward stage's gridpoint i + 1
    x[rows] = _Forward(stages, ahead, K[rows]).run(steps)
    ok = np.all(np.isfinite(K), axis=1)
    out = []
    for j in range(len(problems)):
        rows = slice(first[j] + j, first[j] + j + n[j] + 1)
        k_j = K[rows]
        good = bool(np.all(ok[rows])) and k_j[0, 0] <= _START_SLACK and k_j[0, 1] >= 0.0
        out.append(Result(x[rows].copy() if good else None, k_j.copy()))
    return out


class _Backward:
    """The backward pass over stages laid out step after step (`solve`): each step's K_i+1
    is a prefix of the previous step's K_i, so a step reads only slices. Per stage, the
    pairs of K_i+1's rows (lo <= x + 2 delta u <= hi) with the stage's own rows are, with u
    eliminated, (1 - 2d r) x <= hi - 2d p_lo and (2d r - 1) x <= 2d p_up - lo (2d = 2 delta):
    bounds (hi - c) / a and (e - lo) / b on x, their c, a, e, b made here once, split by
    the sign of a and b into upper and lower bounds (the others set to give +-inf)."""

    def __init__(self, stages: _Stages, index: np.ndarray):
        two_d = 2 * stages.delta[index, None]
        r = two_d * stages.r[index]
        c, a = two_d * stages.p_lo[index], 1.0 - r  # against each lower row
        e, b = two_d * stages.p_up[index], r - 1.0  # against each upper row
        self.c_up, self.a_up = np.where(a > 0, c, -np.inf), np.where(a > 0, a, 1.0)
        self.c_lo, self.a_lo = np.where(a < 0, c, -np.inf), np.where(a < 0, a, -1.0)
        self.e_up, self.b_up = np.where(b > 0, e, np.inf), np.where(b > 0, b, 1.0)
        self.e_lo, self.b_lo = np.where(b < 0, e, np.inf), np.where(b < 0, b, -1.0)
        # parallel pairs: none where hi - c or e - lo < -_EMPTY for any of them
        self.c_par = np.max(np.where(a == 0, c, -np.inf), axis=1)
        self.e_par = np.min(np.where(b == 0, e, np.inf), axis=1)
        self.x_lo, self.x_hi = np.maximum(stages.x_lo[index], 0.0), stages.x_hi[index]

    def run(self, steps: np.ndarray) -> np.ndarray:
        """K_i of every stage (rows as laid out), NaN where empty."""
        out = np.empty((steps[-1], 2))
        K_next = np.zeros((steps[1] - steps[0], 2))  # K_N = {0} (sdot = 0 at the end)
        with np.errstate(divide="ignore", invalid="ignore"):
            for k in range(len(steps) - 1):
                rows = slice(steps[k], steps[k + 1])
                K_next = K_next[:rows.stop - rows.start]
                out[rows] = self._step(rows, K_next[:, :1], K_next[:, 1:])
                K_next = out[rows]
        return out

    def _step(self, rows: slice, lo_next: np.ndarray, hi_next: np.ndarray) -> np.ndarray:
        hi = np.minimum.reduce([self.x_hi[rows],
                                np.min((hi_next - self.c_up[rows]) / self.a_up[rows], axis=1),
                                np.min((self.e_up[rows] - lo_next) / self.b_up[rows], axis=1)])
        lo = np.maximum.reduce([self.x_lo[rows],
                                np.max((hi_next - self.c_lo[rows]) / self.a_lo[rows], axis=1),
                                np.max((self.e_lo[rows] - lo_next) / self.b_lo[rows], axis=1)])
        hi_next, lo_next = hi_next[:, 0], lo_next[:, 0]
        bad = ((hi_next - self.c_par[rows] < -_EMPTY) | (self.e_par[rows] - lo_next < -_EMPTY)
               | (lo > hi + _EMPTY) | np.isnan(hi_next) | np.isnan(lo_next))
        out = np.column_stack([np.minimum(lo, hi), hi])
        out[bad] = np.nan
        return out


class _Forward:
    """The forward pass over stages laid out step after step: x_i+1 = x_i + 2 delta u with
    the largest u the stage's upper bounds and K_i+1 allow, then toppra's guard."""

    def __init__(self, stages: _Stages, index: np.ndarray, K_next: np.ndarray):
        self.two_d = 2 * stages.delta[index, None]
        self.p_up, self.r, self.K_next = stages.p_up[index], stages.r[index], K_next

    def run(self, steps: np.ndarray) -> np.ndarray:
        """x_i+1 of every stage (rows as laid out), from x_0 = 0."""
        out = np.empty(steps[-1])
        x = np.zeros(steps[1] - steps[0])
        with np.errstate(invalid="ignore"):
            for k in range(len(steps) - 1):
                rows = slice(steps[k], steps[k + 1])
                x = x[:rows.stop - rows.start, None]
                reach = x + self.two_d[rows] * (self.p_up[rows] - self.r[rows] * x)
                lo, hi = self.K_next[rows, 0], self.K_next[rows, 1]
                x_next = np.minimum(np.min(reach, axis=1), hi)
                x_next = np.maximum(x_next - _SHRINK_ABS, _SHRINK * x_next)
                out[rows] = x = np.minimum(hi, np.maximum(lo, x_next))
        return out
