"""Distributions that say whether generated motions move like the artist: jerk and tilt.

Jerk is the third difference of the tip path per frame (mm per frame^3), taken on each
motion at its own number of frames: there is no time base to make it per second, and the
frame is the unit the recordings share (the unsampled ones at 120 fps; the longer ones
undersampled at random, which makes their jerk noisier than the hand's). The values of all
frames of all motions are pooled. Tilt is the angle between the brush and the paper normal
(`BrushMotion.tilt`), pooled over frames likewise.
"""

from __future__ import annotations

import numpy as np


def jerk_per_frame(motion) -> np.ndarray:
    """(T - 3,) magnitudes of the tip path's third difference, m per frame^3."""
    return np.linalg.norm(np.diff(motion.p, n=3, axis=0), axis=1)


def motion_statistics(motions) -> dict:
    """Pooled jerk (mm per frame^3: median, 90th percentile) and tilt (deg: 5th, median,
    95th percentile) of `motions`, in report units."""
    jerk = np.concatenate([jerk_per_frame(m) for m in motions if m.frames > 3]) * 1000.0
    tilt = np.degrees(np.concatenate([m.tilt for m in motions]))
    j50, j90 = np.percentile(jerk, (50, 90))
    t5, t50, t95 = np.percentile(tilt, (5, 50, 95))
    return {"jerk_mm_per_frame3": {"median": float(j50), "p90": float(j90)},
            "tilt_deg": {"p5": float(t5), "median": float(t50), "p95": float(t95)},
            "frames_median": float(np.median([m.frames for m in motions])),
            "motions": len(motions)}
