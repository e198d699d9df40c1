"""A recorded brush motion: where the tip went and how the brush was held, frame by frame.

The input type of human-demonstration replay and of the motion model, as `Stroke` is of
painting: motion capture (`learn.mocap`), the paper's array layout and bristle's motion file
all produce `BrushMotion`s, and every consumer takes them.

Frames. The sheet frame S is the paper's: origin at its lower-left corner, x along its width,
y along its height, z out of the paper. A motion's positions are relative to the centre of
its grid cell (`centre`, in S), so the same motion can be placed anywhere on a canvas. The
brush frame T is bristle's tool frame: origin at the bristle tip, z pointing out of the brush
(from the handle through the tip: straight down when the brush is held vertical over the
paper). `R[k]` is R_ST at frame k (its columns are T's axes in S).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class BrushMotion:
    """One stroke as the artist moved the brush.

    p: (T, 3) tip positions in S relative to the cell centre, m (z < 0: below the paper
    surface, the bristles pressed). R: (T, 3, 3) brush orientations R_ST. t: (T,) seconds
    from the first frame, strictly increasing, or None when the source has no time base
    (the paper's layout was undersampled at random). contact: the first and last frame
    with the tip at or below the cut-off (the frames around them are approach and lift-off),
    or None when not known. cell: the grid cell, row-major from 1 at the lower left, or None.
    flags: what a user should know about the recording (a gap that was not interpolated).
    """

    p: np.ndarray
    R: np.ndarray
    t: np.ndarray | None = None
    centre: np.ndarray = field(default_factory=lambda: np.zeros(2))
    cell: int | None = None
    contact: tuple[int, int] | None = None
    flags: tuple[str, ...] = ()
    source: str = ""  # the file it was read from
    index: int = -1  # its index in that file

    def __post_init__(self):
        p = np.array(self.p, dtype=float)
        R = np.array(self.R, dtype=float)
        n = len(p)
        if p.ndim != 2 or p.shape[1] != 3 or n < 2:
            raise ValueError(f"a brush motion needs (T >= 2, 3) tip positions, got {p.shape}")
        if R.shape != (n, 3, 3):
            raise ValueError(f"a brush motion needs ({n}, 3, 3) orientations, got {R.shape}")
        if not (np.all(np.isfinite(p)) and np.all(np.isfinite(R))):
            raise ValueError("brush motion contains NaN or infinity")
        error = np.abs(np.einsum("kji,kjl->kil", R, R) - np.eye(3)).max()
        if error > 1e-6 or np.any(np.linalg.det(R) < 0):
            raise ValueError(f"brush motion orientations must be rotations (R^T R = I to 1e-6, "
                             f"det +1); worst deviation {error:.2g}")
        arrays = {"p": p, "R": R, "centre": np.array(self.centre, dtype=float)}
        if arrays["centre"].shape != (2,):
            raise ValueError(f"a brush motion's cell centre is (x, y), got shape "
                             f"{arrays['centre'].shape}")
        if self.t is not None:
            t = np.array(self.t, dtype=float)
            if t.shape != (n,) or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
                raise ValueError(f"brush motion times must be ({n},) finite and strictly "
                                 f"increasing")
            arrays["t"] = t
        if self.contact is not None:
            i0, i1 = (int(i) for i in self.contact)
            if not 0 <= i0 <= i1 < n:
                raise ValueError(f"brush motion contact frames {self.contact} are not in "
                                 f"0 .. {n - 1} in order")
            object.__setattr__(self, "contact", (i0, i1))
        for name, value in arrays.items():
            value.setflags(write=False)
            object.__setattr__(self, name, value)
        object.__setattr__(self, "flags", tuple(self.flags))

    @property
    def frames(self) -> int:
        return len(self.p)

    @property
    def axis(self) -> np.ndarray:
        """(T, 3) unit brush axes in S, pointing out of the brush (T's z)."""
        return self.R[:, :, 2]

    @property
    def tilt(self) -> np.ndarray:
        """(T,) angle between the brush and the paper's normal, rad (0 = held vertical)."""
        return np.arccos(np.clip(-self.axis[:, 2], -1.0, 1.0))

    @property
    def duration(self) -> float | None:
        return None if self.t is None else float(self.t[-1] - self.t[0])


def resample_frames(p: np.ndarray, R: np.ndarray, frames: int,
                    clock: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Tip positions (T, 3) and rotations (T, 3, 3) at `frames` samples uniform in `clock`
    (the frames' times; default their index): positions linearly, rotations by spherical
    interpolation. Unchanged when T == frames and no clock is given."""
    from scipy.spatial.transform import Rotation, Slerp

    n = len(p)
    if n == frames and clock is None:
        return np.array(p, dtype=float), np.array(R, dtype=float)
    clock = np.arange(n, dtype=float) if clock is None else np.asarray(clock, dtype=float)
    at = np.linspace(clock[0], clock[-1], frames)
    p_out = np.column_stack([np.interp(at, clock, p[:, k]) for k in range(3)])
    return p_out, Slerp(clock, Rotation.from_matrix(R))(at).as_matrix()
