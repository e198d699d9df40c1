"""The two frame conventions every stage shares: roll-pitch-yaw angles, and the brush held
straight into a surface.

Roll-pitch-yaw (`rpy_matrix`, `rpy_of`) are rotations about the fixed x, y, z axes,
R = Rz(yaw) Ry(pitch) Rx(roll): the cell file's `rpy_deg` and URDF's `rpy` alike.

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
