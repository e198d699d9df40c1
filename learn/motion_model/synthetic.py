"""Look-alike brush motions with known structure, so the motion model's tests never need
the artist's recordings.

Each motion follows what the recordings show (`shared/data/README.md`): 10 to 60 frames; a
tip path in the paper plane that is a bent arc of 20 to 100 mm, in any direction, near the
cell centre, run with a minimum-jerk speed profile; the tip pressed below the paper in the
middle (a few mm to about 14 mm) and near z = 0 at both ends; the brush leaning 15 to 45 deg
from vertical towards one side of the artist (azimuth about 70 deg, spread 20 deg), its
lean and its roll about its own axis (the flat brush turned) drifting along the stroke; a
little tracking noise. Everything in SI (m, rad).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from planner.brush_motions.motion import BrushMotion

DEG = np.pi / 180.0


def synthetic_motions(n: int, seed: int = 0, lean_deg=(15.0, 45.0),
                      press_mm=(3.0, 14.0), frames=(10, 60)) -> list[BrushMotion]:
    """n random motions (see the module notes); `lean_deg`, `press_mm` and `frames` are the
    ranges drawn from, so a test can make a clearly different set."""
    rng = np.random.default_rng(seed)
    return [_motion(rng, i, lean_deg, press_mm, frames) for i in range(n)]


def _motion(rng, index: int, lean_deg, press_mm, frames) -> BrushMotion:
    count = int(rng.integers(frames[0], frames[1] + 1))
    u = np.linspace(0.0, 1.0, count)
    s = 10 * u ** 3 - 15 * u ** 4 + 6 * u ** 5  # minimum-jerk progress along the path
    length = rng.uniform(0.020, 0.100)
    heading = rng.uniform(0.0, 2 * np.pi)
    d = 0.5 * length * np.array([np.cos(heading), np.sin(heading)])
    centre = rng.uniform(-0.008, 0.008, size=2)
    bulge = centre + rng.uniform(-0.4, 0.4) * np.array([-d[1], d[0]])
    a, b = centre - d, centre + d
    xy = ((1 - s) ** 2)[:, None] * a + (2 * (1 - s) * s)[:, None] * bulge + (s ** 2)[:, None] * b
    press = rng.uniform(*press_mm) / 1000.0
    z = -press * np.sin(np.pi * u) ** 0.7 + rng.uniform(-0.0005, 0.0005)
    p = np.column_stack([xy, z]) + rng.normal(0.0, 1e-4, size=(count, 3))

    lean = (rng.uniform(*lean_deg) + rng.uniform(-5.0, 5.0) * u) * DEG
    lean = np.clip(lean, 0.0, 80 * DEG)
    azimuth = (70.0 + rng.normal(0.0, 20.0)) * DEG + rng.normal(0.0, 5.0) * DEG * u
    roll = rng.uniform(-np.pi, np.pi) + rng.normal(0.0, 30.0) * DEG * u
    down = Rotation.from_euler("x", np.pi)  # the brush straight down (the padding pose)
    toward = np.column_stack([-np.sin(azimuth), np.cos(azimuth), np.zeros(count)])
    tilt = Rotation.from_rotvec(-toward * lean[:, None])  # leans the axis towards `azimuth`
    noise = Rotation.from_rotvec(rng.normal(0.0, 0.2 * DEG, size=(count, 3)))
    R = (noise * tilt * down * Rotation.from_euler("z", roll[:, None])).as_matrix()
    return BrushMotion(p=p, R=R, source="synthetic", index=index)
