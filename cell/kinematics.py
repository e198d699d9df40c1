"""Forward and closed-form inverse kinematics of the IRB 120 (spherical wrist), vectorised.

The planner solves IK for every point of every stroke, so everything here works on stacks
of configurations (N, 6) and poses (N, 4, 4) without Python loops over them. IK returns all
candidates (8 arm branches x joint-6 turns) with a reason per candidate, because `bristle
check` must say *why* a pose fails, and the planner picks the branch (RAPID confdata) itself.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell.arm import ArmModel

# Reason codes of IKResult.reason; REASONS[code] is the text shown to users.
OK, OUT_OF_REACH, WRIST_SINGULARITY, SHOULDER_SINGULARITY, ELBOW_SINGULARITY = range(5)
JOINT_LIMIT = 5  # JOINT_LIMIT + k - 1: joint k outside its limits (k = 1..6)
UNUSED = 11
REASONS = ("ok", "out of reach", "wrist singularity", "shoulder singularity",
           "elbow singularity", *(f"joint limit (joint {k})" for k in range(1, 7)), "unused")
_TINY = 1e-12  # below this an angle is undefined (exactly singular): take it from the hint


def _rot(axis: int, angle: np.ndarray) -> np.ndarray:
    """(N,) angles -> (N, 3, 3) rotations about base axis 0 (x), 1 (y) or 2 (z)."""
    c, s = np.cos(angle), np.sin(angle)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    R = np.zeros(angle.shape + (3, 3))
    R[..., axis, axis] = 1.0
    R[..., i, i], R[..., i, j], R[..., j, i], R[..., j, j] = c, -s, s, c
    return R


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b over the last axis, as np.cross computes it (np.cross is slow on small arrays)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def _batch(q: np.ndarray) -> tuple[np.ndarray, bool]:
    q = np.asarray(q, dtype=float)
    if q.ndim not in (1, 2) or q.shape[-1] != 6:
        raise ValueError(f"joint configurations must have shape (6,) or (N, 6), got {q.shape}")
    return np.atleast_2d(q), q.ndim == 1


def joint_frames(arm: ArmModel, q: np.ndarray, count: int = 6):
    """Yield (cols, p) of joint frames 1..count for q of shape (N, 6), in B: cols = the
    frame's x, y and z axes, each (N, 3) (the columns of its rotation), p (N, 3).

    Rotations about principal axes only mix two columns of R, so the chain is built from
    column arrays with elementwise arithmetic (several times faster than stacked matmuls);
    callers stack a rotation (np.stack(cols, axis=2)) only where they need one.
    """
    n = len(q)
    cols = [np.zeros((n, 3)) for _ in range(3)]
    for k in range(3):
        cols[k][:, k] = 1.0
    p = np.zeros((n, 3))
    for i in range(count):
        p = p + sum(cols[k] * arm.joint_origins[i, k] for k in range(3)
                    if arm.joint_origins[i, k] != 0.0)
        a = int(np.argmax(arm.joint_axes[i]))  # ArmModel admits only +x, +y, +z axes
        c, s = np.cos(q[:, i:i + 1]), np.sin(q[:, i:i + 1])
        u, v = [(1, 2), (2, 0), (0, 1)][a]
        cols[u], cols[v] = c * cols[u] + s * cols[v], c * cols[v] - s * cols[u]
        yield tuple(cols), p


def link_poses(arm: ArmModel, q: np.ndarray) -> np.ndarray:
    """Poses X_Bi of the joint frames i = 1..6: (N, 6, 4, 4), or (6, 4, 4) for q of shape (6,)."""
    qs, single = _batch(q)
    X = np.zeros((len(qs), 6, 4, 4))
    X[:, :, 3, 3] = 1.0
    for i, (cols, p) in enumerate(joint_frames(arm, qs)):
        X[:, i, :3, :3], X[:, i, :3, 3] = np.stack(cols, axis=2), p
    return X[0] if single else X


def fk(arm: ArmModel, q: np.ndarray) -> np.ndarray:
    """Flange poses X_BF (ABB tool0): (N, 4, 4), or (4, 4) for q of shape (6,)."""
    qs, single = _batch(q)
    *_, (cols, p) = joint_frames(arm, qs)
    R = np.stack(cols, axis=2)
    X = np.zeros((len(qs), 4, 4))
    X[:, :3, :3] = (R.reshape(-1, 3) @ arm.X_6F[:3, :3]).reshape(-1, 3, 3)
    X[:, :3, 3] = p + R @ arm.X_6F[:3, 3]
    X[:, 3, 3] = 1.0
    return X[0] if single else X


def fk_tcp(arm: ArmModel, q: np.ndarray, X_FT: np.ndarray) -> np.ndarray:
    """Tool poses X_BT = X_BF X_FT, shaped like `fk`."""
    return fk(arm, q) @ np.asarray(X_FT, dtype=float)


def wrist_centre(arm: ArmModel, q: np.ndarray) -> np.ndarray:
    """p_BC, the intersection of axes 4, 5 and 6 (origin of joint 5): (N, 3) or (3,)."""
    qs, single = _batch(q)
    *_, (_, p) = joint_frames(arm, qs, count=5)
    return p[0] if single else p


def pose_error(X_a: np.ndarray, X_b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Position distance (m) and rotation angle (rad) between poses, accurate near zero."""
    X_a, X_b = np.asarray(X_a, float), np.asarray(X_b, float)
    dp = np.linalg.norm(X_a[..., :3, 3] - X_b[..., :3, 3], axis=-1)
    chord = np.linalg.norm(X_a[..., :3, :3] - X_b[..., :3, :3], axis=(-2, -1))
    return dp, 2.0 * np.arcsin(np.minimum(chord / (2.0 * np.sqrt(2.0)), 1.0))


@dataclass(frozen=True)
class IKResult:
    """All IK candidates of N poses; S = 8 arm branches x `n_turns` joint-6 turn variants.

    q: (N, S, 6), NaN where the arm cannot reach or the turn variant is unused.
    valid: (N, S) reason == OK: reproduces the pose, inside all limits, not singular.
    reason: (N, S) codes into REASONS (first violated joint for joint limits).
    limit_violation: (N, S, 6) which joints are outside their limits.
    Candidate s belongs to arm branch s // n_turns = 4 shoulder + 2 elbow + 1 wrist: bit 2 set
    when the wrist centre is behind axis 1, bit 1 when it is behind the lower arm, bit 0
    when q5 < 0; for the IRB 120 this equals RAPID's cfx (`cell.confdata`).
    """

    arm: ArmModel
    q: np.ndarray
    valid: np.ndarray
    reason: np.ndarray
    limit_violation: np.ndarray
    n_turns: int

    def reason_text(self, n: int, s: int) -> str:
        return REASONS[int(self.reason[n, s])]

    def rows(self, index) -> "IKResult":
        """The candidates of some of the poses only (a slice, indices or a mask)."""
        return IKResult(self.arm, self.q[index], self.valid[index], self.reason[index],
                        self.limit_violation[index], self.n_turns)


def _wrap(angle: np.ndarray, centre: np.ndarray | float) -> np.ndarray:
    """Angle + 2 pi k in [centre - pi, centre + pi)."""
    return (angle - centre + np.pi) % (2.0 * np.pi) - np.pi + centre


def _check_poses(X: np.ndarray) -> tuple[np.ndarray, bool]:
    X = np.asarray(X, dtype=float)
    if X.ndim not in (2, 3) or X.shape[-2:] != (4, 4):
        raise ValueError(f"poses must have shape (4, 4) or (N, 4, 4), got {X.shape}")
    Xs = X.reshape(-1, 4, 4)
    R = Xs[:, :3, :3]
    bad = ~np.all(np.isfinite(Xs), axis=(1, 2))
    bad |= np.abs(R @ R.transpose(0, 2, 1) - np.eye(3)).max(axis=(1, 2), initial=0) > 1e-6
    bad |= np.abs(np.linalg.det(np.where(bad[:, None, None], np.eye(3), R)) - 1.0) > 1e-6
    if bad.any():
        raise ValueError(f"pose {int(np.argmax(bad))} is not a rigid transform "
                         "(finite, orthonormal rotation with det +1)")
    return Xs, X.ndim == 2


def _arm_branches(arm: ArmModel, p_BC: np.ndarray, hint: np.ndarray):
    """Joints 1-3 for the 4 shoulder/elbow branches: q (N, 4, 3), reach, singular flags."""
    o = arm.joint_origins
    c = p_BC - o[0]
    radial = np.hypot(c[:, 0], c[:, 1])
    q1 = np.where(radial > _TINY, np.arctan2(c[:, 1], c[:, 0]), hint[:, 0])
    q1 = np.stack([q1, q1 + np.pi], axis=1)  # front, behind axis 1
    r = c[:, None, 0] * np.cos(q1) + c[:, None, 1] * np.sin(q1)
    u, w = r - o[1, 0], c[:, None, 2] - o[1, 2]  # joint 2 -> wrist centre in the arm plane
    (a_x, a_z), (e_x, e_z) = o[2, [0, 2]], o[3, [0, 2]] + o[4, [0, 2]]
    A, B = a_x * e_x + a_z * e_z, a_x * e_z - a_z * e_x
    kappa = (u**2 + w**2 - a_x**2 - a_z**2 - e_x**2 - e_z**2) / (2.0 * np.hypot(A, B))
    reach = np.abs(kappa) <= 1.0 + 1e-12
    alpha = np.arccos(np.clip(kappa, -1.0, 1.0))
    elbow_singular = (alpha < arm.elbow_margin) | (alpha > np.pi - arm.elbow_margin)
    q3 = np.arctan2(B, A) + np.stack([alpha, -alpha], axis=2)  # in front of, behind lower arm
    m_x = a_x + e_x * np.cos(q3) + e_z * np.sin(q3)
    m_z = a_z - e_x * np.sin(q3) + e_z * np.cos(q3)
    q2 = np.arctan2(u, w)[..., None] - np.arctan2(m_x, m_z)
    q = np.stack([np.broadcast_to(q1[..., None], q2.shape), q2, q3], axis=3).reshape(-1, 4, 3)
    return (q, np.repeat(reach, 2, axis=1), np.repeat(elbow_singular, 2, axis=1),
            radial < arm.shoulder_margin)


def _wrist(R_36: np.ndarray, hint4: np.ndarray) -> np.ndarray:
    """Joints 4-6 (x-y-x angles) of R_36 (M, 3, 3) for q5 >= 0 and q5 <= 0: (M, 2, 3)."""
    sin5 = np.hypot(R_36[:, 1, 0], R_36[:, 2, 0])
    q4 = np.where(sin5 > _TINY, np.arctan2(R_36[:, 1, 0], -R_36[:, 2, 0]), hint4)
    q4 = np.stack([q4, q4 + np.pi], axis=1)
    # Joints 5 and 6 from R_x(q4)^T R_36 = R_y(q5) R_x(q6): exact for any q4 of the branch.
    M = _rot(0, -q4) @ R_36[:, None]
    q5 = np.arctan2(-M[..., 2, 0], M[..., 0, 0])
    q6 = np.arctan2(-M[..., 1, 2], M[..., 1, 1])
    return np.stack([q4, q5, q6], axis=2)


def solve_ik(arm: ArmModel, X_BF: np.ndarray, q_hint: np.ndarray | None = None) -> IKResult:
    """All closed-form IK candidates of flange poses X_BF (4, 4) or (N, 4, 4); N = 1 for one.

    At an exact singularity the free angle is taken from `q_hint` ((6,) or (N, 6); default
    zeros): q1 when the wrist centre is on axis 1, q4 when q5 = 0.
    """
    Xs, _ = _check_poses(X_BF)
    n = len(Xs)
    hint = np.zeros((n, 6)) if q_hint is None else np.broadcast_to(
        np.asarray(q_hint, dtype=float), (n, 6))
    X_B6 = Xs @ np.linalg.inv(arm.X_6F)
    p_BC = X_B6[:, :3, 3] - X_B6[:, :3, :3] @ arm.joint_origins[5]
    q123, reach, elbow_sing, shoulder_sing = _arm_branches(arm, p_BC, hint)
    R_B3 = _rot(2, q123[..., 0]) @ _rot(1, q123[..., 1] + q123[..., 2])
    R_36 = R_B3.transpose(0, 1, 3, 2) @ X_B6[:, None, :3, :3]
    q456 = _wrist(R_36.reshape(-1, 3, 3), np.repeat(hint[:, 3], 4)).reshape(n, 4, 2, 3)
    q = np.concatenate([np.broadcast_to(q123[:, :, None], (n, 4, 2, 3)), q456], axis=3)
    q = q.reshape(n, 8, 6)
    mid = (arm.lower + arm.upper) / 2.0
    q[..., :5] = _wrap(q[..., :5], mid[:5])
    width6 = arm.upper[5] - arm.lower[5]
    n_turns = int(np.floor(width6 / (2.0 * np.pi))) + 1
    k0 = np.ceil((arm.lower[5] - q[..., 5]) / (2.0 * np.pi))
    q = np.repeat(q, n_turns, axis=1)
    turn = np.tile(np.arange(n_turns), 8)
    q[..., 5] += 2.0 * np.pi * (np.repeat(k0, n_turns, axis=1) + turn)
    reach = np.repeat(np.repeat(reach, 2, axis=1), n_turns, axis=1)
    unused = (turn > 0) & (q[..., 5] > arm.upper[5])
    q[~reach | unused] = np.nan
    violation = ~arm.within_limits(q, tol=0.0) & ~np.isnan(q)
    reason = np.full(q.shape[:2], OK, dtype=np.int8)
    reason[np.repeat(np.repeat(elbow_sing, 2, axis=1), n_turns, axis=1)] = ELBOW_SINGULARITY
    reason[np.broadcast_to(shoulder_sing[:, None], reason.shape)] = SHOULDER_SINGULARITY
    reason[np.abs(q[..., 4]) < arm.singularity_margin] = WRIST_SINGULARITY
    limited = violation.any(axis=2)
    reason[limited] = JOINT_LIMIT + np.argmax(violation, axis=2)[limited]
    reason[unused] = UNUSED
    reason[~reach] = OUT_OF_REACH
    return IKResult(arm, q, reason == OK, reason, violation, n_turns)


def solve_ik_tcp(arm: ArmModel, X_BT: np.ndarray, X_FT: np.ndarray,
                 q_hint: np.ndarray | None = None) -> IKResult:
    """IK for tool poses X_BT of a tool whose TCP is X_FT in the flange frame."""
    return solve_ik(arm, np.asarray(X_BT, float) @ np.linalg.inv(np.asarray(X_FT, float)),
                    q_hint)


def nearest_solution(result: IKResult, q_ref: np.ndarray, weights: np.ndarray | None = None,
                     include_singular: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Per pose, the valid candidate closest to q_ref ((6,) or (N, 6)) in weighted
    Euclidean joint distance (e.g. weights = 1 / max_velocity); continuity along paths.

    Returns q (N, 6) (NaN rows where no candidate qualifies) and its index (N,) (-1 there).
    `include_singular` also admits candidates marked singular (inside all limits).
    """
    q_ref = np.broadcast_to(np.asarray(q_ref, dtype=float), (len(result.q), 6))
    w = np.ones(6) if weights is None else np.asarray(weights, dtype=float)
    ok = result.valid
    if include_singular:
        ok = ok | np.isin(result.reason,
                          (WRIST_SINGULARITY, SHOULDER_SINGULARITY, ELBOW_SINGULARITY))
    dist = np.linalg.norm((result.q - q_ref[:, None]) * w, axis=2)
    dist = np.where(ok, dist, np.inf)
    index = np.argmin(dist, axis=1)
    found = np.isfinite(dist[np.arange(len(index)), index])
    q = np.where(found[:, None], result.q[np.arange(len(index)), index], np.nan)
    return q, np.where(found, index, -1)
