"""Inverse kinematics along tool paths: one arm configuration per path, joint 6 unwrapped.

The RAPID program states a configuration (confdata) for every target, and a branch switch
inside a stroke would swing the arm through a singularity while the brush is on the canvas,
so each path gets ONE arm branch (cfx: shoulder, elbow, wrist flip) and one joint-6 turn:

* candidates come from the closed-form IK (`cell.kinematics.solve_ik_tcp`) of every pose
  of every path in a few large batches;
* a branch qualifies when it is valid (inside the limits, away from the singularities)
  at every pose; the previous path's branch is preferred (the program keeps one confdata
  where it can), else the one with the largest joint margin;
* joint 6 is unwrapped along the path and shifted by whole turns (half turns for a flat
  brush whose axis is joint 6's: the brush paints the same mark turned half a turn) to stay
  near the previous path's last angle while keeping `Q6_MARGIN` from the +-400 deg limits;
* continuity: poses are first densified (`MAX_STEP`, `MAX_TURN`), then every interval's
  joint-space midpoint is compared with the Cartesian midpoint (`DEVIATION`) and split until
  the joint path follows the tool path; a jump that does not go away is a failure;
* optionally the samples are collision-checked with the path's contact (thinned to one
  per `COLLISION_STEP` of joint motion, about 2 mm of any point of the arm).

Failures are data (a `common.errors.Diagnostic`: kind, point, where, why), for `bristle
check` to list.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from cell import kinematics as kin
from cell.contact import NO_CONTACT, Contact
from cell.frames import rotation_between
from cell.layout import Cell
from common.errors import Diagnostic

MAX_STEP = 0.01  # m of TCP motion between samples before the deviation test
MAX_TURN = np.radians(10.0)  # rad of tool rotation between samples
DEVIATION = 2e-4  # m: joint-space midpoint may miss the tool path by this much
MAX_JOINT_STEP = 0.2  # rad per sample after refinement; more is a discontinuity
Q6_MARGIN = np.radians(90.0)  # keep joint 6 this far from its limits where possible
COLLISION_STEP = 0.0025  # rad of the fastest joint between collision-checked samples
_REFINE_ROUNDS = 6
_BATCH = 20000  # poses per IK call (memory: 24 candidates x 6 joints each)
_FLIP = np.diag([-1.0, -1.0, 1.0, 1.0])  # the tool turned half a turn about its z axis


@dataclass(frozen=True)
class PathIK:
    """Joint samples of one path (None-free only when `failure` is None).

    `q` and `X_BT` have one row per sample (the input poses plus inserted ones), `source[i]`
    is the input pose of sample i (-1 for inserted samples); `flipped` says the brush was
    turned half a turn (the poses in `X_BT` include it); `branch` is the arm branch (cfx)."""

    q: np.ndarray
    X_BT: np.ndarray
    source: np.ndarray
    branch: int
    flipped: bool
    failure: Diagnostic | None = None  # why it cannot be followed; `point` indexes its inputs

    @property
    def ok(self) -> bool:
        return self.failure is None

    def at_inputs(self) -> tuple[np.ndarray, np.ndarray]:
        """(q, X_BT) at the input poses only, in order."""
        keep = self.source >= 0
        return self.q[keep], self.X_BT[keep]


def flip_allowed(cell: Cell) -> bool:
    """Whether turning the brush half a turn is joint 6 + pi: a flat brush (symmetric under
    the half turn) whose axis is the flange axis."""
    X = cell.tool.X_FT
    on_axis = np.allclose(X[:2, 3], 0.0, atol=1e-9) and np.allclose(X[:3, 2], [0, 0, 1], atol=1e-9)
    return cell.tool.brush.kind == "flat" and on_axis


def _interpolate(X_a: np.ndarray, X_b: np.ndarray, f: np.ndarray) -> np.ndarray:
    """Poses a fraction f of the way from X_a to X_b (linear position, geodesic rotation)."""
    X = np.array(X_a, dtype=float)
    X[:, :3, :3] = rotation_between(X_a[:, :3, :3], X_b[:, :3, :3], f)
    X[:, :3, 3] = X_a[:, :3, 3] + f[:, None] * (X_b[:, :3, 3] - X_a[:, :3, 3])
    return X


def _densify(paths: list[np.ndarray]) -> list[tuple[np.ndarray, np.ndarray]]:
    """Each path's poses with extra ones between inputs more than MAX_STEP / MAX_TURN apart
    (all paths in one interpolation), and the input index of each (-1 for the extra ones)."""
    X_a = np.concatenate([X[:-1] for X in paths])
    X_b = np.concatenate([X[1:] for X in paths])
    dp, angle = kin.pose_error(X_a, X_b)
    n = np.maximum(np.ceil(np.maximum(dp / MAX_STEP, angle / MAX_TURN)), 1).astype(int)
    i = np.repeat(np.arange(len(n)), n)
    f = np.arange(len(i)) - np.repeat(np.cumsum(n) - n, n)
    f = f / np.repeat(n, n)
    X_all = _interpolate(X_a[i], X_b[i], f) if len(i) else np.zeros((0, 4, 4))
    out, start, first = [], 0, 0
    for X in paths:
        m = len(X) - 1  # intervals of this path
        count = int(n[first:first + m].sum())
        rows = slice(start, start + count)
        local = i[rows] - first
        source = np.where(f[rows] == 0, local, -1)
        out.append((np.concatenate([X_all[rows], X[-1:]]), np.append(source, m)))
        start, first = rows.stop, first + m
    return out


def _solve(cell: Cell, X: np.ndarray) -> kin.IKResult:
    parts = [kin.solve_ik_tcp(cell.arm, X[k:k + _BATCH], cell.tool.X_FT)
             for k in range(0, len(X), _BATCH)]
    if len(parts) == 1:
        return parts[0]
    cat = lambda name: np.concatenate([getattr(p, name) for p in parts])  # noqa: E731
    return kin.IKResult(cell.arm, cat("q"), cat("valid"), cat("reason"), cat("limit_violation"),
                        parts[0].n_turns)


def _reason(ik: kin.IKResult, row: int) -> str:
    """Why no candidate of a pose is valid: a singularity if some candidate is only singular
    (inside the limits), else the commonest joint limit, else out of reach."""
    codes = ik.reason[row]
    for code in (kin.WRIST_SINGULARITY, kin.SHOULDER_SINGULARITY, kin.ELBOW_SINGULARITY):
        if np.any(codes == code):
            return kin.REASONS[code]
    limits = codes[(codes >= kin.JOINT_LIMIT) & (codes < kin.UNUSED)]
    return kin.REASONS[int(np.bincount(limits).argmax())] if len(limits) else "out of reach"


def _branch_q(ik: kin.IKResult, rows: slice) -> np.ndarray:
    """(8, M, 6): each arm branch's configuration at each pose (joint 6 mod 2 pi, from the
    first valid turn), NaN rows where the branch is not valid."""
    M, T = rows.stop - rows.start, ik.n_turns
    valid = ik.valid[rows].reshape(M, 8, T)
    pick = np.argmax(valid, axis=2)
    m, b = np.meshgrid(np.arange(M), np.arange(8), indexing="ij")
    q = ik.q[rows].reshape(M, 8, T, 6)[m, b, pick]
    return np.where(valid.any(axis=2)[..., None], q, np.nan).transpose(1, 0, 2)


def _margin(cell: Cell, q: np.ndarray) -> float:
    """Smallest room to a limit of joints 1-5 or to the wrist singularity, rad."""
    arm = cell.arm
    room = np.minimum(q[:, :5] - arm.lower[:5], arm.upper[:5] - q[:, :5])
    return float(min(room.min(), np.abs(q[:, 4]).min() - arm.singularity_margin))


def _unwrap6(cell: Cell, q6: np.ndarray, step: float, q6_prev: float | None):
    """Joint 6 unwrapped and shifted by a multiple k of `step` (2 pi, or pi with the flip):
    the k nearest to q6_prev (else centred on 0) among those keeping Q6_MARGIN, else among
    those inside the limits. Returns (q6, k) or None if no shift fits."""
    lo, hi = cell.arm.lower[5], cell.arm.upper[5]
    q6 = np.unwrap(q6)
    k = np.arange(np.floor((lo - q6.min()) / step), np.ceil((hi - q6.max()) / step) + 1)
    low, high = q6.min() + k * step, q6.max() + k * step
    inside = (low >= lo) & (high <= hi)
    roomy = inside & (low >= lo + Q6_MARGIN) & (high <= hi - Q6_MARGIN)
    ok = roomy if roomy.any() else inside
    if not ok.any():
        return None
    cost = np.abs(q6[0] + k * step - q6_prev) if q6_prev is not None else np.abs(q6.mean() + k * step)
    kk = int(k[ok][np.argmin(cost[ok])])
    return q6 + kk * step, kk


def _choose(cell: Cell, ik: kin.IKResult, rows: slice, prev_branch: int | None,
            q6_prev: float | None, flip: bool):
    """(branch, q (M, 6), flipped) for one path, or (None, sample, kind, reason)."""
    per_branch = _branch_q(ik, rows)
    ok = np.all(np.isfinite(per_branch[:, :, 0]), axis=1)
    if not ok.any():
        none_valid = ~ik.valid[rows].any(axis=1)
        if none_valid.any():
            m = int(np.argmax(none_valid))
            return None, m, "unreachable", _reason(ik, rows.start + m)
        m = int(max(np.argmin(np.isfinite(per_branch[b, :, 0])) for b in range(8)))
        return None, m, "configuration", ("no single arm configuration reaches the whole "
                                          "path: it would have to switch configuration "
                                          "(confdata) here")
    order = sorted(np.flatnonzero(ok), key=lambda b: (b != prev_branch,
                                                      -_margin(cell, per_branch[b])))
    for b in order:
        fitted = _unwrap6(cell, per_branch[b, :, 5], np.pi if flip else 2 * np.pi, q6_prev)
        if fitted is not None:
            q = per_branch[b].copy()
            q[:, 5], k = fitted
            return int(b), q, bool(k % 2) if flip else False
    return None, 0, "limit", "joint 6 cannot follow the path's turn inside its limits"


def _input_point(source: np.ndarray, sample: int) -> int:
    """The input pose at or before a sample."""
    return int(np.max(source[:sample + 1][source[:sample + 1] >= 0], initial=0))


def _fail(X: np.ndarray, source: np.ndarray, sample: int, kind: str, reason: str) -> PathIK:
    failure = Diagnostic("", reason, kind, point=_input_point(source, sample),
                         p=tuple(X[sample, :3, 3]), frame="base")
    return PathIK(np.empty((0, 6)), np.empty((0, 4, 4)), np.empty(0, int), -1, False, failure)


def solve_paths(cell: Cell, paths: list[np.ndarray], scene=None,
                contacts: list[Contact] | None = None,
                q_prev: np.ndarray | None = None, branch_prev: int | None = None) -> list[PathIK]:
    """IK along each path of TCP poses (M_i, 4, 4) in the base frame, in painting order.

    `q_prev`, `branch_prev`: where the arm is before the first path (continuity of joint 6
    and the branch). With a `cell.scene.Scene`, the samples are checked collision-free with
    the path's contact (`contacts[i]`, default none), thinned (`thin_for_collisions`)."""
    (out,) = solve_path_parts(cell, [paths], q_prev, branch_prev)
    if scene is not None:
        out = check_collisions(scene, out, contacts or [NO_CONTACT] * len(out))
    return out


def solve_paths_beside(cell: Cell, paths: list[np.ndarray], contacts: list[Contact],
                       submit, parts: int) -> tuple[list[PathIK], list]:
    """`solve_paths` with the collision checks elsewhere: the IK here in `parts` parts (in
    order, the continuity carried over), and each part's `collision_hits_job` sent to
    `submit` (`MotionPool.submit`: a worker with its own scene) as soon as it is solved, so
    the worker checks one part while this process solves the next. The paths without their
    collisions, and a future per part of its hits: `with_collisions(paths, [hit for f in
    futures for hit in f.result()])` is what `solve_paths` gives (each path's hits depend on
    its own samples alone)."""
    n = len(paths)
    cuts = [(n * k // parts, n * (k + 1) // parts) for k in range(parts)]
    cuts = [(a, b) for a, b in cuts if b > a]
    solved, futures = [], []
    for (a, b), got in zip(cuts, solve_path_parts(cell, [paths[a:b] for a, b in cuts])):
        solved += got
        futures.append(submit(collision_hits_job, [p.q if p.ok else p.q[:0] for p in got],
                              contacts[a:b]))
    return solved, futures


def collision_hits_job(state: dict, qs: list[np.ndarray], contacts: list) -> list:
    """A pool job (`planner.motion.pool`): `collision_hits` in the worker's scene."""
    return collision_hits(state["scene"], qs, contacts)


def solve_path_parts(cell: Cell, parts, q_prev: np.ndarray | None = None,
                     branch_prev: int | None = None) -> Iterator[list[PathIK]]:
    """`solve_paths` without the collision check of consecutive parts (lists of paths) of
    one painting order, a part at a time: each path is solved as with all of them at once
    (the continuity carries over), so a caller can check one part's collisions elsewhere
    while the next is solved."""
    flip = flip_allowed(cell)
    q6_prev = None if q_prev is None else float(q_prev[5])
    for paths in parts:
        dense = _densify([np.asarray(X, dtype=float) for X in paths])
        ik = _solve(cell, np.concatenate([X for X, _ in dense]))
        out, start = [], 0
        for X, source in dense:
            rows = slice(start, start + len(X))
            start = rows.stop
            choice = _choose(cell, ik, rows, branch_prev, q6_prev, flip)
            if choice[0] is None:
                out.append(_fail(X, source, *choice[1:]))
                continue
            b, q, flipped = choice
            out.append(PathIK(q, X @ _FLIP if flipped else X, source, b, flipped))
            branch_prev, q6_prev = b, float(q[-1, 5])
        yield _refine(cell, out)


def _nearest_in_branch(ik: kin.IKResult, branch: int, q_ref: np.ndarray) -> np.ndarray:
    """Per pose, the branch's valid candidate nearest to q_ref (joint 6 by whole turns)."""
    T = ik.n_turns
    cand = ik.q[:, branch * T:(branch + 1) * T]
    dist = np.linalg.norm(cand - q_ref[:, None], axis=2)
    dist = np.where(ik.valid[:, branch * T:(branch + 1) * T], dist, np.inf)
    pick = np.argmin(dist, axis=1)
    q = cand[np.arange(len(pick)), pick].copy()
    q[:, 5] += 2 * np.pi * np.round((q_ref[:, 5] - q[:, 5]) / (2 * np.pi))
    return np.where(np.isfinite(dist.min(axis=1))[:, None], q, np.nan)


def _refine(cell: Cell, paths: list[PathIK]) -> list[PathIK]:
    """Split intervals whose joint-space midpoint leaves the tool path by more than
    DEVIATION (all paths' new poses in one IK batch per round); a jump that survives
    `_REFINE_ROUNDS` halvings, or an inserted pose the branch cannot reach, is a failure."""
    paths, todo = list(paths), []
    for round_ in range(_REFINE_ROUNDS + 1):
        live = [i for i, p in enumerate(paths) if p.ok and len(p.q) > 1]
        if not live:
            break
        X_a = np.concatenate([paths[i].X_BT[:-1] for i in live])
        X_b = np.concatenate([paths[i].X_BT[1:] for i in live])
        q_mid = np.concatenate([0.5 * (paths[i].q[:-1] + paths[i].q[1:]) for i in live])
        mid = _interpolate(X_a, X_b, np.full(len(X_a), 0.5))
        dp, angle = kin.pose_error(kin.fk_tcp(cell.arm, q_mid, cell.tool.X_FT), mid)
        bad_all = (dp > DEVIATION) | (angle > DEVIATION / 0.05)
        todo, start = [], 0
        for i in live:
            rows = slice(start, start + len(paths[i].q) - 1)
            start = rows.stop
            bad = np.flatnonzero(bad_all[rows])
            if len(bad):
                todo.append((i, bad, mid[rows][bad], q_mid[rows][bad]))
        if not todo or round_ == _REFINE_ROUNDS:
            break
        ik = _solve(cell, np.concatenate([t[2] for t in todo]))
        start = 0
        for i, bad, X_new, q_ref in todo:
            p = paths[i]
            rows = slice(start, start + len(bad))
            start = rows.stop
            sub = ik.rows(rows)
            q_new = _nearest_in_branch(sub, p.branch, q_ref)
            if np.isnan(q_new).any():
                m = int(bad[np.argmax(np.isnan(q_new[:, 0]))])
                paths[i] = _fail(p.X_BT, p.source, m, "unreachable", "the path's arm "
                                 f"configuration cannot reach between its poses "
                                 f"({_reason(sub, 0)})")
                continue
            paths[i] = PathIK(np.insert(p.q, bad + 1, q_new, axis=0),
                              np.insert(p.X_BT, bad + 1, X_new, axis=0),
                              np.insert(p.source, bad + 1, -1), p.branch, p.flipped)
    for i, p in enumerate(paths):
        if p.ok:
            step = np.abs(np.diff(p.q, axis=0))
            still = [t for t in todo if t[0] == i] if todo else []
            if still or step.max(initial=0) > MAX_JOINT_STEP:
                m = int(still[0][1][0]) if still else int(np.argmax(step.max(axis=1)))
                j = int(np.argmax(step[m]))
                paths[i] = _fail(p.X_BT, p.source, m, "discontinuity",
                                 f"discontinuity: joint {j + 1} jumps "
                                 f"{np.degrees(step[m, j]):.1f} deg between samples "
                                 "(near a singularity or a configuration change)")
    return paths


def thin_for_collisions(q: np.ndarray, step: float = COLLISION_STEP) -> np.ndarray:
    """Indices of the samples (N, 6) worth a collision check: the ends, and the first sample
    after the fastest joint has turned `step` since the last one kept (so between two
    kept samples no joint turns more than `step` plus one sample's own step)."""
    moved = np.abs(np.diff(q, axis=0)).max(axis=1, initial=0.0)
    bucket = np.floor(np.concatenate([[0.0], np.cumsum(moved)]) / step)
    keep = np.flatnonzero(np.diff(bucket, prepend=-1.0) > 0)
    return np.unique(np.concatenate([keep, [len(q) - 1]]))


def check_collisions(scene, paths: list[PathIK], contacts: list[Contact]) -> list[PathIK]:
    """The paths, those that collide with their contact (`collision_hits`) failed."""
    qs = [p.q if p.ok else p.q[:0] for p in paths]
    return with_collisions(paths, collision_hits(scene, qs, contacts))


def collision_hits(scene, qs: list[np.ndarray], contacts: list[Contact]) -> list:
    """Per path's samples (N_i, 6), None or (sample, what) of the first that collides with
    the path's contact among those worth a check (`thin_for_collisions`); one batch per
    contact. Arrays in, a short list out: what `bristle check`'s worker is sent."""
    hits: list = [None] * len(qs)
    for contact in dict.fromkeys(contacts):
        idx = [i for i, q in enumerate(qs) if len(q) and contacts[i] == contact]
        if not idx:
            continue
        keep = [thin_for_collisions(qs[i]) for i in idx]
        free = scene.free_mask(np.concatenate([qs[i][k] for i, k in zip(idx, keep)]), contact)
        start = 0
        for i, k in zip(idx, keep):
            f = free[start:start + len(k)]
            start += len(k)
            if not f.all():
                m = int(k[np.argmin(f)])
                pairs = scene.colliding_pairs(qs[i][m], contact)
                hits[i] = (m, ", ".join(f"{c.robot_body} with {c.other_body}"
                                        for c in pairs[:2]))
    return hits


def with_collisions(paths: list[PathIK], hits: list) -> list[PathIK]:
    """The paths, each with a hit (`collision_hits`) failed there."""
    return [p if hit is None else
            _fail(p.X_BT, p.source, hit[0], "collision", f"collision ({hit[1] or 'padding'})")
            for p, hit in zip(paths, hits, strict=True)]
