"""Geometry of a replayed RAPID program: targets to configurations, moves to checked paths.

Independent of the planner on purpose: everything is recomputed from the program text and
the cell (a planner bug must not be able to hide itself), so this twin of
`planner.motion.path_ik` shares only the closed-form IK; the two are tied by
tests/test_verify.py (every planned target reads back to its configuration).

* A robtarget is reached with the configuration its confdata selects among the closed-form
  IK candidates (`cell.confdata.match_confdata`): valid means inside the joint limits and
  away from the singularities; a jointtarget must be inside the limits and off the wrist
  singularity too.
* A MoveL is what the controller does with ConfL \\On: the TCP moves on the straight line
  (positions linear, orientations slerped) in one arm configuration. It is sampled every
  LINEAR_STEP / LINEAR_TURN; each sample is solved by IK in the target's arm branch, the
  candidate nearest the joint-space interpolation is taken, and the joints may not jump
  (JUMP) or end anywhere but at the target's configuration.
* MoveJ / MoveAbsJ interpolate the joints; Drake's edge check (every 0.005 rad) covers
  the collisions and TCP samples every JOINT_STEP cover the canvas rules.
* Canvas rules on every TCP sample over the canvas (its rectangle widened by half the brush
  width): below the surface only in painting moves, never deeper than press_max, and a
  painting move touches the surface only inside the canvas.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from cell import kinematics as kin
from cell.confdata import READBACK_TOLERANCE, confdata, confdata_matches
from cell.layout import Cell
from common.units import mm

LINEAR_STEP = 0.002  # m between MoveL samples
LINEAR_TURN = np.radians(2.0)  # rad of tool rotation between MoveL samples
JOINT_STEP = 0.01  # rad between joint-move TCP samples (canvas rules, path length)
JUMP = 0.1  # rad: a larger joint step between MoveL samples is a configuration flip
SURFACE_TOL = 1e-5  # m
_BATCH = 20000


@dataclass(frozen=True)
class Resolved:
    q: np.ndarray | None  # None when the target fails
    problem: str | None


def _cf_text(cf) -> str:
    return "[" + ",".join(str(int(c)) for c in cf) + "]"


def _matches(ik, cf, valid_only: bool) -> np.ndarray:
    """Candidates with exactly the stated confdata, else within the read-back tolerance of
    its quadrants (a target planned on a quadrant boundary)."""
    return confdata_matches(ik, cf, valid_only, READBACK_TOLERANCE)


def resolve_robtargets(cell: Cell, X_BT: np.ndarray, X_FT: np.ndarray, cf: np.ndarray,
                       q_hint: np.ndarray | None = None) -> list[Resolved]:
    """The configuration each robtarget's confdata selects (batched IK)."""
    out = []
    for lo in range(0, len(X_BT), _BATCH):
        X, c = X_BT[lo:lo + _BATCH], cf[lo:lo + _BATCH]
        ik = kin.solve_ik_tcp(cell.arm, X, X_FT)
        ok = _matches(ik, c, valid_only=True)
        unmatched = np.flatnonzero(~ok.any(axis=1))  # only these need the why
        finite = dict(zip(unmatched, _matches(ik.rows(unmatched), c[unmatched], False)))
        for n in range(len(X)):
            if ok[n].any():
                out.append(Resolved(ik.q[n, int(np.argmax(ok[n]))].copy(), None))
            elif finite[n].any():
                s = int(np.argmax(finite[n]))
                out.append(Resolved(None, f"the configuration its confdata {_cf_text(c[n])} "
                                          f"selects is not usable: {ik.reason_text(n, s)}"))
            else:
                reasons = sorted({ik.reason_text(n, s) for s in range(ik.q.shape[1])
                                  if ik.reason[n, s] != kin.UNUSED})
                out.append(Resolved(None, f"no configuration with confdata {_cf_text(c[n])} "
                                          f"reaches it ({', '.join(reasons)})"))
    return out


def resolve_joints(cell: Cell, q: np.ndarray) -> Resolved:
    arm = cell.arm
    if not arm.within_limits(q, tol=1e-6).all():
        k = int(np.argmin(arm.within_limits(q, tol=1e-6))) + 1
        return Resolved(None, f"joint {k} at {np.degrees(q[k - 1]):.3f} deg is outside its "
                              "limits")
    if abs(q[4]) < arm.singularity_margin:
        return Resolved(None, f"|q5| = {abs(np.degrees(q[4])):.2f} deg is within "
                              f"{np.degrees(arm.singularity_margin):g} deg of the wrist "
                              "singularity")
    return Resolved(q.copy(), None)


def linear_samples(X0: np.ndarray, X1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """TCP poses on the straight lines from X0 to X1 (N, 4, 4 each), positions linear and
    orientations on the shorter geodesic (slerp): each move's n samples at s = 1/n .. 1
    (n from LINEAR_STEP and LINEAR_TURN), concatenated, and the n of each move."""
    R0 = Rotation.from_matrix(X0[:, :3, :3])
    turn = (R0.inv() * Rotation.from_matrix(X1[:, :3, :3])).as_rotvec()
    dist = np.linalg.norm(X1[:, :3, 3] - X0[:, :3, 3], axis=1)
    angle = np.linalg.norm(turn, axis=1)
    n = np.maximum(1, np.ceil(np.maximum(dist / LINEAR_STEP, angle / LINEAR_TURN))).astype(int)
    owner, s = np.repeat(np.arange(len(n)), n), _fractions(n)
    X = np.tile(np.eye(4), (len(owner), 1, 1))
    X[:, :3, :3] = (R0[owner] * Rotation.from_rotvec(s[:, None] * turn[owner])).as_matrix()
    X[:, :3, 3] = X0[owner, :3, 3] + s[:, None] * (X1[owner, :3, 3] - X0[owner, :3, 3])
    X[np.cumsum(n) - 1] = X1
    return X, n


def _fractions(n: np.ndarray) -> np.ndarray:
    """1/n_i .. n_i/n_i for each count n_i, concatenated."""
    start = np.repeat(np.cumsum(n) - n, n)
    return (np.arange(int(n.sum())) - start + 1) / np.repeat(n, n)


@dataclass(frozen=True)
class PathResult:
    q: np.ndarray  # (n, 6) joint samples along the move (the end included)
    p_B: np.ndarray  # (n, 3) TCP positions there
    problem: str | None


def linear_paths(cell: Cell, moves: list[tuple[np.ndarray, np.ndarray]]) -> list[PathResult]:
    """MoveL from q0 to q1 (both resolved) for each (q0, q1): see the module notes."""
    arm, X_FT = cell.arm, cell.tool.X_FT
    out: list[PathResult | None] = [None] * len(moves)
    if not moves:
        return out
    ends = np.array([m for pair in moves for m in pair])  # q0, q1, q0, q1, ...
    X_ends = kin.fk_tcp(arm, ends, X_FT)
    branch = confdata(arm, ends)[:, 3]
    for i in np.flatnonzero(branch[0::2] != branch[1::2]):
        b0, b1 = branch[2 * i], branch[2 * i + 1]
        out[i] = PathResult(moves[i][1][None], X_ends[2 * i + 1][None, :3, 3], f"a linear "
                            f"move cannot change the arm configuration: it starts with cfx "
                            f"{b0}, the target has cfx {b1}")
    kept = np.flatnonzero(branch[0::2] == branch[1::2])
    if not len(kept):
        return out
    X, n = linear_samples(X_ends[2 * kept], X_ends[2 * kept + 1])
    owner, s = np.repeat(kept, n), _fractions(n)
    q0s = np.array([m[0] for m in moves])[owner]
    q1s = np.array([m[1] for m in moves])[owner]
    ref = q0s + s[:, None] * (q1s - q0s)
    Q = np.full((len(X), 6), np.nan)
    why = np.full(len(X), -1)
    for lo in range(0, len(X), _BATCH):
        sl = slice(lo, lo + _BATCH)
        ik = kin.solve_ik_tcp(arm, X[sl], X_FT)
        branch = np.arange(ik.q.shape[1]) // ik.n_turns
        target_branch = confdata(arm, q1s[sl])[:, 3]
        in_branch = branch[None, :] == target_branch[:, None]
        dist = np.linalg.norm(np.nan_to_num(ik.q - ref[sl, None], nan=1e9), axis=2)
        dist = np.where(in_branch & np.all(np.isfinite(ik.q), axis=2), dist, np.inf)
        pick = np.argmin(dist, axis=1)
        rows = np.arange(len(pick))
        found = np.isfinite(dist[rows, pick])
        Q[sl][found] = ik.q[rows[found], pick[found]]
        reason = ik.reason[rows, pick]
        why[lo:lo + _BATCH] = np.where(found, reason, kin.OUT_OF_REACH)
    Q = np.nan_to_num(Q)  # only read where every sample of the move was found
    P = kin.fk_tcp(arm, Q, X_FT)[:, :3, 3]
    # Per move, in one pass over all samples: the first sample that fails, the largest
    # joint step (from q0 to the first sample, then between samples) and the miss at q1.
    first = np.cumsum(n) - n
    last = first + n - 1
    prev = np.roll(Q, 1, axis=0)
    prev[first] = q0s[first]
    steps = np.abs(Q - prev).max(axis=1)
    order = np.where(why != kin.OK, np.arange(len(why)), len(why))
    failed_at = np.minimum.reduceat(order, first)
    jump = np.maximum.reduceat(steps, first)
    miss = np.abs(Q[last] - q1s[last]).max(axis=1)
    for j, (i, lo, hi) in enumerate(zip(kept, first, last + 1)):
        problem = None
        if failed_at[j] < hi:
            k = failed_at[j]
            problem = (f"the linear path fails at {100 * s[k]:.0f}% (TCP "
                       f"{mm(X[k, :3, 3])} mm): {kin.REASONS[why[k]]}")
        elif jump[j] > JUMP or miss[j] > 1e-4:
            k = lo + int(np.argmax(steps[lo:hi]))
            problem = (f"the linear path cannot keep one configuration: the joints jump by "
                       f"{np.degrees(steps[k]):.1f} deg near {100 * s[k]:.0f}% (a "
                       "singularity or a confdata that the path does not lead to)")
        out[i] = PathResult(Q[lo:hi], P[lo:hi], problem)
    return out


def joint_samples(q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
    n = max(1, int(np.ceil(np.abs(q1 - q0).max() / JOINT_STEP)))
    s = np.arange(1, n + 1) / n
    return q0 + s[:, None] * (q1 - q0)


def canvas_problems(cell: Cell, paths: list[np.ndarray], painting: list[bool]) -> list[str | None]:
    """The canvas rules (module notes) on each move's TCP samples (n, 3), all moves in one
    batch; per move the first rule broken (None if they hold)."""
    if not paths:
        return []
    c, b = cell.canvas, cell.tool.brush
    X_CB = np.linalg.inv(c.X_BC)
    p = np.concatenate(paths) @ X_CB[:3, :3].T + X_CB[:3, 3]
    paint = np.repeat(np.asarray(painting, bool), [len(x) for x in paths])
    margin = b.width / 2
    over = ((p[:, 0] > -margin) & (p[:, 0] < c.width + margin) & (p[:, 1] > -margin)
            & (p[:, 1] < c.height + margin))
    below = ~paint & over & (p[:, 2] < -SURFACE_TOL)
    deep = paint & over & (p[:, 2] < -b.press_max - SURFACE_TOL)
    outside = paint & (p[:, 2] <= SURFACE_TOL) & (
        (p[:, 0] < -SURFACE_TOL) | (p[:, 0] > c.width + SURFACE_TOL)
        | (p[:, 1] < -SURFACE_TOL) | (p[:, 1] > c.height + SURFACE_TOL))
    ends = np.cumsum([len(x) for x in paths])
    starts = ends - [len(x) for x in paths]
    broken = np.concatenate([[0], np.cumsum(below | deep | outside)])
    out: list[str | None] = [None] * len(paths)
    for m in np.nonzero(broken[ends] > broken[starts])[0]:
        lo, hi = starts[m], ends[m]
        for rule, words in ((below, "below"), (deep, "deep"), (outside, "outside")):
            if rule[lo:hi].any():
                k = lo + int(np.argmax(rule[lo:hi]))
                out[m] = _canvas_text(cell, words, p[k])
                break
    return out


def _canvas_text(cell: Cell, rule: str, p: np.ndarray) -> str:
    c, b = cell.canvas, cell.tool.brush
    if rule == "below":
        return (f"the brush goes {-p[2] * 1e3:.2f} mm below the canvas surface at "
                f"{mm(p[:2])} mm (canvas frame) outside a painting move")
    if rule == "deep":
        return (f"the brush presses {-p[2] * 1e3:.2f} mm into the canvas at {mm(p[:2])} "
                f"mm, deeper than press_max {b.press_max * 1e3:g} mm")
    return (f"a painted point {mm(p[:2])} mm (canvas frame) lies outside the "
            f"{c.width * 1e3:g} x {c.height * 1e3:g} mm canvas")
    deep = over & (p[:, 2] < -b.press_max - SURFACE_TOL)
    if deep.any():
        k = int(np.argmax(deep))
        return (f"the brush presses {-p[k, 2] * 1e3:.2f} mm into the canvas at {mm(p[k, :2])} "
                f"mm, deeper than press_max {b.press_max * 1e3:g} mm")
    touch = p[:, 2] <= SURFACE_TOL
    outside = touch & ((p[:, 0] < -SURFACE_TOL) | (p[:, 0] > c.width + SURFACE_TOL)
                       | (p[:, 1] < -SURFACE_TOL) | (p[:, 1] > c.height + SURFACE_TOL))
    if outside.any():
        k = int(np.argmax(outside))
        return (f"a painted point {mm(p[k, :2])} mm (canvas frame) lies outside the "
                f"{c.width * 1e3:g} x {c.height * 1e3:g} mm canvas")
    return None
