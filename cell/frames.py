"""The frame conventions every stage shares: roll-pitch-yaw angles, quaternions, and the
brush held straight into a surface.

Roll-pitch-yaw (`rpy_matrix`, `rpy_of`) are rotations about the fixed x, y, z axes,
R = Rz(yaw) Ry(pitch) Rx(roll): the cell file's `rpy_deg` and URDF's `rpy` alike.

Quaternions are [w (scalar), x, y, z], RAPID's order [q1, q2, q3, q4], in a canonical sign
(the first nonzero component positive); `rotation_between` turns along the shorter arc.

`tool_down` is the pose of the tool frame T (the brush TCP at the bristle tip) pointing into
a surface with frame S: z_T = -z_S (out of the brush, into the surface), x_T = (cos yaw,
sin yaw, 0) in S (a flat brush's width direction), y_T = (sin yaw, -cos yaw, 0) (its face
normal), so R_ST = Rz(yaw) Rx(pi). Strokes use it in the canvas frame, the dips, wipes,
washes and dries in the base frame, the reach checks on any surface.
"""

from __future__ import annotations

import numpy as np


def rpy_matrix(rpy: np.ndarray) -> np.ndarray:
    """Rotation matrix for roll-pitch-yaw angles (rad) about fixed x, y, z: Rz Ry Rx."""
    (cr, cp, cy), (sr, sp, sy) = np.cos(rpy), np.sin(rpy)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def rpy_of(R: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw (rad) of a rotation matrix, the inverse of `rpy_matrix`; at gimbal
    lock (pitch +-90 deg) the yaw is 0 and the roll takes the whole turn about z."""
    pitch = np.arcsin(-np.clip(R[2, 0], -1.0, 1.0))
    if abs(R[2, 0]) > 1.0 - 1e-12:
        return np.array([np.arctan2(-np.sign(R[2, 0]) * R[0, 1], R[1, 1]), pitch, 0.0])
    return np.array([np.arctan2(R[2, 1], R[2, 2]), pitch, np.arctan2(R[1, 0], R[0, 0])])


def tool_down(p_S, yaw, R_BS: np.ndarray | None = None) -> np.ndarray:
    """(N, 4, 4) tool poses at positions p_S ((3,) or (N, 3)) with tool x at `yaw` (a number
    or (N,)), pointing into the surface S; with R_BS, rotated from S into B (the positions
    are then in B). Positions and yaws broadcast against each other."""
    p = np.atleast_2d(np.asarray(p_S, dtype=float))
    c, s = np.cos(np.atleast_1d(yaw)), np.sin(np.atleast_1d(yaw))
    n = max(len(p), len(c))
    R = np.zeros((n, 3, 3))
    R[:, 0, 0], R[:, 1, 0] = c, s
    R[:, 0, 1], R[:, 1, 1] = s, -c
    R[:, 2, 2] = -1.0
    X = np.zeros((n, 4, 4))
    X[:, :3, :3] = R if R_BS is None else np.asarray(R_BS) @ R
    X[:, :3, 3] = p
    X[:, 3, 3] = 1.0
    return X


def quaternion_of(R: np.ndarray) -> np.ndarray:
    """Unit quaternions [q1 (scalar), q2, q3, q4] of rotation matrices (..., 3, 3) ->
    (..., 4), in the canonical sign (`canonical`)."""
    R = np.asarray(R, dtype=float)
    r = lambda i, j: R[..., i, j]  # noqa: E731
    m = np.stack([1 + r(0, 0) + r(1, 1) + r(2, 2), 1 + r(0, 0) - r(1, 1) - r(2, 2),
                  1 - r(0, 0) + r(1, 1) - r(2, 2), 1 - r(0, 0) - r(1, 1) + r(2, 2)], axis=-1)
    k = np.argmax(m, axis=-1)  # the largest component: divide by it for accuracy
    s = 2.0 * np.sqrt(np.maximum(m.max(axis=-1), 1e-300))
    a, b, c = r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1)
    d, e, f = r(0, 1) + r(1, 0), r(0, 2) + r(2, 0), r(1, 2) + r(2, 1)
    by_k = np.stack([np.stack([s / 4, a / s, b / s, c / s], axis=-1),  # k = 0: q1 largest
                     np.stack([a / s, s / 4, d / s, e / s], axis=-1),
                     np.stack([b / s, d / s, s / 4, f / s], axis=-1),
                     np.stack([c / s, e / s, f / s, s / 4], axis=-1)])
    return canonical(np.take_along_axis(by_k, k[None, ..., None], axis=0)[0])


def canonical(q: np.ndarray) -> np.ndarray:
    """q / |q| (..., 4) with the sign that makes each first nonzero component positive."""
    q = np.asarray(q, dtype=float)
    q = q / np.sqrt((q * q).sum(axis=-1, keepdims=True))  # the rounding of q.dot(q)
    lead = np.take_along_axis(q, np.argmax(np.abs(q) > 1e-12, axis=-1)[..., None], axis=-1)
    return np.where(lead > 0, q, -q)


def rotation_of(q: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of quaternions [w, x, y, z] (..., 4), normalised first."""
    q = np.asarray(q, dtype=float)
    w, x, y, z = np.moveaxis(q / np.linalg.norm(q, axis=-1, keepdims=True), -1, 0)
    R = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    return np.moveaxis(np.array(R), (0, 1), (-2, -1))


def rotation_between(R_a: np.ndarray, R_b: np.ndarray, f: np.ndarray) -> np.ndarray:
    """Rotations (n, 3, 3) a fraction f (n,) of the way from R_a to R_b (n, 3, 3), about
    the axis of the rotation between them, the shorter way round (slerp)."""
    q = quaternion_of(np.einsum("nji,njk->nik", R_a, R_b))  # R_a^T R_b, w >= 0 (canonical)
    sine = np.linalg.norm(q[:, 1:], axis=1)
    half = f * np.arctan2(sine, q[:, 0])
    axis = q[:, 1:] / np.where(sine > 0.0, sine, 1.0)[:, None]
    return R_a @ rotation_of(np.column_stack([np.cos(half), np.sin(half)[:, None] * axis]))
