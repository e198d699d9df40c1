"""The brush tip and its frame, expressed in the sheet frame frame by frame.

Frames (monogram names): W the capture world, S the sheet (the Paper rigid body's frame:
origin at the sheet's lower-left corner, x along its width, y along its height, z out of
the paper), B the Brush rigid body, T bristle's brush frame (origin at the tip, z out of
the brush). The tip is a fixed offset p_BT in B, given or found by pivot calibration.

T's axes in B (`tip_frame`): the brush axis points from the tip to B's origin, so T's z is
p_BT / |p_BT| (from B's origin through the tip, out of the brush). T's x is B's x axis made
perpendicular to that z (Gram-Schmidt), or B's y axis when B's x lies within 25 deg of the
brush axis; y = z cross x. Mounting the markers with B's x across the brush's flat side
makes T's x that side's normal, so the roll replayed is the roll the artist held.

Every pose is taken relative to the sheet at the same frame (X_ST = X_WS^-1 X_WB X_BT), so
the paper may move during a take, and the world's up axis never enters: the cut-off height
is the tip's z in S.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learn.mocap.motive import MocapFileError
from learn.mocap.track import Gap, PoseTrack

_AXIS_NEAR_X = np.cos(np.radians(25.0))


@dataclass(frozen=True, eq=False)
class TipPath:
    """The tip in the sheet frame: p (T, 3) m and R (T, 3, 3) = R_ST, NaN where either body
    was not `valid`; `gaps` are both bodies' unfilled gaps in take order."""

    t: np.ndarray
    p: np.ndarray
    R: np.ndarray
    valid: np.ndarray
    gaps: tuple[Gap, ...]


def tip_frame(p_BT: np.ndarray) -> np.ndarray:
    """R_BT: T's axes (columns) in B for a tip at p_BT (see the module notes)."""
    p_BT = np.asarray(p_BT, dtype=float)
    length = np.linalg.norm(p_BT)
    if not length > 1e-3:
        raise MocapFileError(f"tip offset {', '.join(f'{v * 1000:g}' for v in p_BT)} mm: the tip "
                             f"must lie at least 1 mm from "
                             f"the brush rigid body's origin (the brush axis runs from the tip "
                             f"to that origin)")
    z = p_BT / length
    seed = np.eye(3)[0] if abs(z[0]) < _AXIS_NEAR_X else np.eye(3)[1]
    x = seed - z * (seed @ z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def tip_path(t: np.ndarray, paper: PoseTrack, brush: PoseTrack, p_BT: np.ndarray) -> TipPath:
    """Tip positions and brush frames in S at every frame where both bodies are known."""
    from scipy.spatial.transform import Rotation

    valid = paper.valid & brush.valid
    n = len(t)
    p = np.full((n, 3), np.nan)
    R = np.full((n, 3, 3), np.nan)
    if valid.any():
        R_WS = Rotation.from_quat(paper.q[valid])
        R_WB = Rotation.from_quat(brush.q[valid])
        p_WT = brush.p[valid] + R_WB.apply(p_BT)
        p[valid] = R_WS.inv().apply(p_WT - paper.p[valid])
        R[valid] = (R_WS.inv() * R_WB).as_matrix() @ tip_frame(p_BT)
    gaps = tuple(sorted(paper.gaps + brush.gaps, key=lambda g: (g.first, g.last)))
    return TipPath(t=t, p=p, R=R, valid=valid, gaps=gaps)
