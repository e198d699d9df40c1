"""The paper's layout of recorded brush motions: an (N, 60, 6) array, read and written.

The artist study's repository keeps each motion as 60 frames of `[rot_x, rot_y, rot_z, t_x,
t_y, t_z]`: extrinsic x-y-z Euler angles in radians (scipy's `as_euler("xyz")`) of the brush
orientation R_ST (see `planner.brush_motions.motion`; its z axis points out of the brush, so the
padding pose (pi, 0, 0) holds the brush straight down), then the tip position in millimetres
relative to the centre of the stroke's grid cell. Motions longer than 60 frames were
undersampled at random (so the layout has no time base) and shorter ones padded at the end
with frames exactly `(pi, 0, 0, 0, 0, 0)`.

Reading takes every frame up to the trailing padding. Writing keeps a motion of at most
`frames` frames as it is and pads it the same way; a longer one is resampled uniformly in
time (uniformly in frame number where it has no time base): positions linearly, rotations
by spherical interpolation. Units are converted (m <-> mm), so a round trip is exact to
float64 rounding, not bit for bit.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from common.errors import UserError
from planner.brush_motions.motion import BrushMotion, resample_frames

FRAMES = 60
PADDING = np.array([np.pi, 0.0, 0.0, 0.0, 0.0, 0.0])


class MotionFileError(UserError, ValueError):
    """A motion file that cannot be read: the message names the file, motion and frame."""


def valid_frames(rows: np.ndarray) -> int:
    """The number of frames of one (F, 6) motion before its trailing padding."""
    padded = np.all(rows == PADDING, axis=1)
    n = len(rows)
    while n and padded[n - 1]:
        n -= 1
    return n


def read_paper_motions(path) -> list[BrushMotion]:
    """Every motion of a paper-layout `.npy` file, without its padding frames."""
    from scipy.spatial.transform import Rotation

    path = Path(path)
    try:
        data = np.load(path, allow_pickle=False)
    except (OSError, ValueError) as exc:
        raise MotionFileError(f"{path}: not a readable .npy array ({exc})") from None
    if data.ndim != 3 or data.shape[2] != 6 or data.shape[1] < 2:
        raise MotionFileError(f"{path}: array of shape {data.shape}: expected (motions, frames, "
                              f"6) rows of rot_x, rot_y, rot_z (rad), t_x, t_y, t_z (mm)")
    if not np.issubdtype(data.dtype, np.number):
        raise MotionFileError(f"{path}: array of {data.dtype}: expected numbers")
    data = data.astype(float)
    motions = []
    for i, rows in enumerate(data):
        n = valid_frames(rows)
        bad = np.argwhere(~np.isfinite(rows[:n]))
        if len(bad):
            raise MotionFileError(f"{path}: motion {i}, frame {bad[0][0]}: "
                                  f"{'rot_x rot_y rot_z t_x t_y t_z'.split()[bad[0][1]]} is not "
                                  f"a finite number")
        if n < 2:
            raise MotionFileError(f"{path}: motion {i} has {n} frame(s) before its padding: "
                                  f"expected at least 2")
        R = Rotation.from_euler("xyz", rows[:n, :3]).as_matrix()
        motions.append(BrushMotion(p=rows[:n, 3:] / 1000.0, R=R, source=str(path), index=i))
    return motions


def to_paper_rows(motion: BrushMotion, frames: int = FRAMES) -> np.ndarray:
    """One motion as (frames, 6) rows of the paper's layout (see the module notes)."""
    from scipy.spatial.transform import Rotation

    p, R = motion.p, motion.R
    if motion.frames > frames:
        p, R = resample_frames(p, R, frames, motion.t)
    rows = np.tile(PADDING, (frames, 1))
    rows[:len(p), :3] = Rotation.from_matrix(R).as_euler("xyz")
    rows[:len(p), 3:] = p * 1000.0
    if valid_frames(rows) != len(p):
        raise ValueError(f"motion {motion.index}: its last frame is exactly the padding pose "
                         f"(pi, 0, 0) at the cell centre; the paper layout cannot tell it apart")
    return rows


def write_paper_motions(path, motions, frames: int = FRAMES) -> Path:
    """Write motions as an (N, frames, 6) `.npy` file, atomically."""
    from common.atomic import atomic_path

    data = np.stack([to_paper_rows(m, frames) for m in motions])
    path = Path(path)
    with atomic_path(path) as tmp:
        np.save(tmp, data)
    return path
