"""The tip offset from a pivot take: the brush rocked about its resting tip.

At every frame i the tip sits at the same world point, so R_WB,i p_BT + p_WB,i = p_W,pivot.
Stacked over the frames, [R_i  -I] [p_BT; p_pivot] = -p_i is one linear least-squares
problem in six unknowns. Its residual (the RMS distance of each frame's tip from the
pivot) says how still the tip stayed.

Rotation about a single axis leaves the tip's position along that axis undetermined, so a
take must turn the brush about two axes: the RMS angles of the frames' rotations about the
mean rotation, along their principal axes, must reach `MIN_TURN_DEG` on the second one.
Only recorded frames are used (no gap filling, no smoothing: least squares averages the
noise, and a filled frame would only repeat its neighbours).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from learn.mocap.motive import MocapFileError, read_motive_csv

MIN_TURN_DEG = 5.0
MIN_FRAMES = 30
MAX_RESIDUAL_M = 2e-3  # a tip that wandered more than this slipped on the table


@dataclass(frozen=True)
class Pivot:
    """p_BT: the tip in the brush body's frame (m); p_W: the pivot point in the world (m)."""

    p_BT: np.ndarray
    p_W: np.ndarray
    residual_rms: float  # m
    frames: int
    turn_deg: tuple[float, float, float]  # RMS turn about the principal axes, largest first


def calibrate_pivot(p: np.ndarray, q: np.ndarray, source: str = "") -> Pivot:
    """The pivot solution from the recorded poses (p (N, 3) m, q (N, 4) [x, y, z, w]) of the
    frames where the body was seen."""
    from scipy.spatial.transform import Rotation

    keep = np.isfinite(p[:, 0])
    p, rotations = p[keep], Rotation.from_quat(q[keep])
    where = f"{source}: " if source else ""
    if len(p) < MIN_FRAMES:
        raise MocapFileError(f"{where}{len(p)} frames with the brush seen: a pivot take needs at "
                             f"least {MIN_FRAMES}")
    relative = (rotations.mean().inv() * rotations).as_rotvec()
    spread = np.sqrt(np.maximum(np.linalg.eigvalsh(relative.T @ relative / len(p)), 0.0))[::-1]
    turn = tuple(float(np.degrees(s)) for s in spread)
    if turn[1] < MIN_TURN_DEG:
        raise MocapFileError(
            f"{where}the brush turned {turn[0]:.1f} and {turn[1]:.1f} deg RMS about its two main "
            f"axes: a pivot take must turn it at least {MIN_TURN_DEG:g} deg about two different "
            f"axes (rock it in a cone about its resting tip) to determine the tip offset")
    R = rotations.as_matrix()
    A = np.concatenate([R, -np.broadcast_to(np.eye(3), R.shape)], axis=2).reshape(-1, 6)
    x, *_ = np.linalg.lstsq(A, -p.reshape(-1), rcond=None)
    p_BT, p_W = x[:3], x[3:]
    residual = float(np.sqrt(np.mean(np.sum((rotations.apply(p_BT) + p - p_W) ** 2, axis=1))))
    if residual > MAX_RESIDUAL_M:
        raise MocapFileError(f"{where}the tip moved {residual * 1000:.1f} mm RMS about the pivot "
                             f"point: a pivot take must keep the tip still (at most "
                             f"{MAX_RESIDUAL_M * 1000:g} mm)")
    return Pivot(p_BT=p_BT, p_W=p_W, residual_rms=residual, frames=len(p), turn_deg=turn)


def pivot_from_take(path: str | os.PathLike, brush: str) -> Pivot:
    """Pivot calibration of the rigid body `brush` in a Motive CSV take."""
    take = read_motive_csv(path, [brush])
    body = take.bodies[brush]
    return calibrate_pivot(body.p, body.q, source=str(take.path))
