"""Joint paths as splines over a path parameter, for TOPP-RA and for evaluating its result.

A path is a chain of pieces, each a natural cubic spline q(s) through joint samples, with
s the TCP arc length plus `JOINT_LENGTH` m per rad of joint motion (so a piece that only
turns the brush still has length). q is continuous where pieces meet; its derivatives are
not (the arm rests there), so evaluation takes the piece explicitly (`eval(s, order,
piece)`). Samples closer than `MIN_KNOT_GAP` of s are merged into one knot. The class
also implements toppra's geometric-path interface (`__call__(s, order)`, `dof`,
`path_interval`): the tests time it with toppra as the reference.
"""

from __future__ import annotations

import numpy as np

from cell import kinematics as kin
from cell.arm import ArmModel

JOINT_LENGTH = 0.01  # m of path parameter per rad of joint motion
MIN_KNOT_GAP = 5e-5  # m of path parameter between knots (closer samples are merged)


class JointPath:
    """Chain of natural cubic splines q(s), continuous in q, with kinks at the piece joins
    (see the module notes); `joins` are the s of the piece ends."""

    def __init__(self, arm: ArmModel, X_FT: np.ndarray, pieces: list[np.ndarray]):
        self.dof = 6
        pieces = [np.asarray(q, dtype=float) for q in pieces]
        p_all = kin.fk_tcp(arm, np.concatenate(pieces), X_FT)[:, :3, 3]  # one FK for all
        ends = np.cumsum([len(q) for q in pieces])
        knots, coeffs, bounds, start = [], [], [], 0.0
        self.sample_s = []  # per piece, the path parameter of every sample (merged ones too)
        for k, (q, p) in enumerate(zip(pieces, np.split(p_all, ends[:-1]))):
            if k and np.abs(q[0] - pieces[k - 1][-1]).max() > 1e-9:
                raise ValueError(f"piece {k} does not start where piece {k - 1} ends "
                                 f"(joint gap {np.abs(q[0] - pieces[k - 1][-1]).max():.2e} rad)")
            ds = np.hypot(np.linalg.norm(np.diff(p, axis=0), axis=1),
                          JOINT_LENGTH * np.linalg.norm(np.diff(q, axis=0), axis=1))
            s = np.concatenate([[0.0], np.cumsum(ds)])
            if len(q) < 2 or s[-1] <= MIN_KNOT_GAP:
                raise ValueError(f"piece {k}: needs joint samples spanning more than "
                                 f"{MIN_KNOT_GAP:g} of path (got {len(q)} spanning {s[-1]:.2e})")
            keep = _spaced(s)
            self.sample_s.append(start + s)
            s, q = start + s[keep], q[keep]
            first = sum(len(c) for c in coeffs)
            knots.append(s[:-1])
            coeffs.append(_natural_spline(s, q))
            bounds.append((first, first + len(s) - 2))
            start = s[-1]
        self.knots = np.concatenate(knots + [[start]])
        self.coeffs = np.concatenate(coeffs)  # (intervals, 4, 6)
        self.piece_bounds = np.array(bounds)  # first, last spline interval of each piece
        self.joins = np.array([self.knots[b[0]] for b in bounds] + [start])  # (K + 1,)

    @property
    def path_interval(self) -> np.ndarray:
        return np.array([self.joins[0], self.joins[-1]])

    def __call__(self, s, order: int = 0) -> np.ndarray:
        s = np.atleast_1d(np.asarray(s, dtype=float))
        return self.eval(s, order, np.searchsorted(self.joins, s, side="right") - 1)

    def eval(self, s: np.ndarray, order: int, piece: np.ndarray) -> np.ndarray:
        """q (order 0), dq/ds (1) or d2q/ds2 (2) at s, inside the given pieces: (n, 6)."""
        piece = np.clip(piece, 0, len(self.piece_bounds) - 1)
        lo, hi = self.piece_bounds[piece].T
        i = np.clip(np.searchsorted(self.knots, s, side="right") - 1, lo, hi)
        tau = (s - self.knots[i])[:, None]
        C = self.coeffs[i]
        a, b, c, d = C[:, 0], C[:, 1], C[:, 2], C[:, 3]
        if order == 0:
            return a + tau * (b + tau * (c + tau * d))
        if order == 1:
            return b + tau * (2 * c + 3 * tau * d)
        return 2 * c + 6 * tau * d


def _spaced(s: np.ndarray) -> np.ndarray:
    """Indices of the samples kept as knots: the ends, and samples at least MIN_KNOT_GAP
    from the previous knot and from the end. Near-duplicate samples (a tool path's vertex
    and its blend point 1 um apart, where the yaw rate changes) would make the spline
    bend without bound between them; dropping them moves the path by under the gap."""
    keep, last = [0], s[0]
    for i in range(1, len(s) - 1):
        if s[i] - last >= MIN_KNOT_GAP and s[-1] - s[i] >= MIN_KNOT_GAP:
            keep.append(i)
            last = s[i]
    return np.array(keep + [len(s) - 1])


def _natural_spline(s: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Coefficients (M - 1, 4, 6) of the natural cubic spline through (s, q)."""
    from scipy.linalg import solve_banded

    h = np.diff(s)
    slope = np.diff(q, axis=0) / h[:, None]
    m = np.zeros_like(q)  # second derivatives, zero at the ends
    if len(s) > 2:
        ab = np.zeros((3, len(s) - 2))
        ab[0, 1:], ab[1], ab[2, :-1] = h[1:-1], 2 * (h[:-1] + h[1:]), h[1:-1]
        m[1:-1] = solve_banded((1, 1), ab, 6 * np.diff(slope, axis=0))
    b = slope - h[:, None] * (2 * m[:-1] + m[1:]) / 6
    return np.stack([q[:-1], b, m[:-1] / 2, np.diff(m, axis=0) / (6 * h[:, None])], axis=1)


def tcp_rate(arm: ArmModel, X_FT: np.ndarray, q: np.ndarray, dq: np.ndarray) -> np.ndarray:
    """|J_p(q) dq| per row: the TCP speed of joint velocity dq at q (one kinematic pass,
    joint i contributing axis_i x (p_TCP - o_i) dq_i)."""
    frames = list(kin.joint_frames(arm, q))
    cols6, p6 = frames[-1]
    p_6 = (arm.X_6F @ X_FT)[:3, 3]  # TCP in the joint-6 frame
    tcp = p6 + np.stack(cols6, axis=2) @ p_6
    v = np.zeros_like(tcp)
    for i, (cols, p) in enumerate(frames):
        axis = cols[int(np.argmax(arm.joint_axes[i]))]
        v += kin.cross(axis, tcp - p) * dq[:, i:i + 1]
    return np.linalg.norm(v, axis=1)
