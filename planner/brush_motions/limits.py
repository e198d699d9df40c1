"""What a brush can replay of a recorded motion: its press and tilt against limits, clamped
only when the user asks.

Press is the tip's depth below the paper (-z, where z < 0); a brush cannot be pressed deeper
than its cell file allows (`press_max_mm`) without its holder coming down onto the paper.
Tilt is the angle between the brush axis and the paper's normal. A clamp changes only the
frames beyond its limit: a press is raised to the limit; a tilt is turned back to the limit
about the horizontal axis across the tilt (the smallest rotation that does it), so the
direction the brush leans and its roll about its own axis are kept.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from planner.brush_motions.motion import BrushMotion


@dataclass(frozen=True)
class Clamp:
    """Frames of one motion changed to meet a limit: `worst` the largest value before (rad
    for tilt, m for press), `limit` the value they were brought to."""

    what: str  # "tilt" or "press"
    frames: int
    worst: float
    limit: float

    def __str__(self) -> str:
        if self.what == "tilt":
            return (f"tilt clamped to {np.degrees(self.limit):.1f} deg in {self.frames} frame(s) "
                    f"(up to {np.degrees(self.worst):.1f} deg recorded)")
        return (f"press clamped to {self.limit * 1e3:.1f} mm in {self.frames} frame(s) (up to "
                f"{self.worst * 1e3:.1f} mm recorded)")


def press_depth(motion: BrushMotion) -> np.ndarray:
    """(T,) how far the tip is below the paper at each frame, m (0 above it)."""
    return np.maximum(-motion.p[:, 2], 0.0)


def clamp_press(motion: BrushMotion, limit: float) -> tuple[BrushMotion, Clamp | None]:
    """The motion with no frame pressed deeper than `limit` (m)."""
    deep = press_depth(motion) > limit
    if not deep.any():
        return motion, None
    p = motion.p.copy()
    p[deep, 2] = -limit
    return replace(motion, p=p), Clamp("press", int(deep.sum()), float(press_depth(motion).max()),
                                       limit)


def clamp_tilt(motion: BrushMotion, limit: float) -> tuple[BrushMotion, Clamp | None]:
    """The motion with no frame tilted more than `limit` (rad) from the paper's normal."""
    from scipy.spatial.transform import Rotation

    tilt = motion.tilt
    steep = tilt > limit
    if not steep.any():
        return motion, None
    axis = motion.axis[steep]
    across = np.cross(axis, [0.0, 0.0, -1.0])  # turning about it brings the axis upright
    across /= np.linalg.norm(across, axis=1, keepdims=True)
    turn = Rotation.from_rotvec(across * (tilt[steep] - limit)[:, None]).as_matrix()
    R = motion.R.copy()
    R[steep] = turn @ R[steep]
    return replace(motion, R=R), Clamp("tilt", int(steep.sum()), float(tilt.max()), limit)
