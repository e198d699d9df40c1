"""Contact phases of brush strokes for generated takes: built-in ones, and the paper's own.

A contact phase is a `BrushMotion` in the cell-centre frame, from touch-down to lift-off,
sampled densely (`RATE_HZ`) so a take can be sampled from it at any rate. The tip starts
and ends on the paper (z = 0 or just below) and stays pressed (z <= 0) in between.

Built-in strokes (`synthetic_stroke`) are what the artist's recorded motions look like in
`../shared/data` (README): 15 to 45 mm along a gently curved path, 40 to 100 mm/s, pressed 2
to 8 mm with the press varying along the stroke, entering and leaving the paper at about
25 to 200 mm/s, the brush leaning 15 to 40 deg along its travel and turning a little about
its axis. The paper's recorded motions (`from_paper_motion`) have no time base: they are
given one at an assumed 40 mm/s along the path (0.4 to 3 s). (Those shorter than 60 frames
were not undersampled and so are at the study's 120 fps, but at that rate their recorded,
unsmoothed capture noise, accelerations of 30 m/s^2 median, would become part of the
truth; at 80 mm/s the undersampled ones already jitter at near 10 g.) Their positions are
first smoothed over 7 frames (Savitzky-Golay, quadratic: the study's capture noise and
jumps are not brush motion), then interpolated shape-preservingly (PCHIP, so the tip stays
pressed between pressed frames). Only those that touch down once, stay pressed, and enter
and leave the paper at `MIN_TOUCH_SPEED_M_S` or more are used (216 of the 347): a grazing
touch-down is lost in 0.1 mm of noise, for any reader.
"""

from __future__ import annotations

import numpy as np

from planner.brush_motions.motion import BrushMotion

RATE_HZ = 1000.0
PAPER_SPEED_M_S = 0.04
MIN_TOUCH_SPEED_M_S = 0.015  # vertical, over the first and last 25 ms


def _dense_times(duration: float) -> np.ndarray:
    return np.linspace(0.0, duration, max(2, int(round(duration * RATE_HZ)) + 1))


def synthetic_stroke(rng: np.random.Generator, offset: float = 0.005) -> BrushMotion:
    """One built-in contact phase near the cell centre (within `offset`, m)."""
    from scipy.spatial.transform import Rotation

    length = rng.uniform(0.015, 0.045)
    duration = max(0.4, length / rng.uniform(0.04, 0.10))
    heading = rng.uniform(0, 2 * np.pi)
    along = np.array([np.cos(heading), np.sin(heading)])
    across = np.array([-along[1], along[0]])
    mid = rng.uniform(-offset, offset, 2)
    ends = mid + np.outer([-0.5, 0.5], along) * length
    bend = mid + across * rng.uniform(-0.3, 0.3) * length
    t = _dense_times(duration)
    u = t / duration
    xy = ((1 - u) ** 2)[:, None] * ends[0] + (2 * u * (1 - u))[:, None] * bend \
        + (u ** 2)[:, None] * ends[1]
    plunge = rng.uniform(0.04, 0.08)  # s: touch-down and lift-off
    depth = rng.uniform(0.002, 0.008) * (1 + 0.3 * np.sin(2 * np.pi * u + rng.uniform(0, 6.3)))
    z = -depth * np.tanh(t / plunge) * np.tanh((duration - t) / plunge)
    tilt = np.radians(rng.uniform(15, 40) + 5 * np.sin(np.pi * u))
    roll = rng.uniform(-np.pi, np.pi) + np.radians(rng.uniform(-15, 15)) * u
    down = Rotation.from_euler("x", np.pi)  # T's z straight down
    lean = Rotation.from_rotvec(np.append(across, 0.0) * tilt[:, None])  # leans along the travel
    R = (lean * down * Rotation.from_euler("z", roll[:, None])).as_matrix()
    return BrushMotion(p=np.column_stack([xy, z]), R=R, t=t)


def from_paper_motion(motion: BrushMotion) -> BrushMotion | None:
    """A recorded motion of the paper's layout as a contact phase, or None when it is not
    one decisive touch: it leaves the paper between its first and last pressed frames, has
    fewer than 10 pressed frames, or grazes the paper (enters or leaves it slower than
    `MIN_TOUCH_SPEED_M_S`, where 0.1 mm of noise hides the touch-down frame)."""
    from scipy.interpolate import PchipInterpolator
    from scipy.signal import savgol_filter
    from scipy.spatial.transform import Rotation, Slerp

    p = savgol_filter(motion.p, 7, 2, axis=0) if motion.frames >= 7 else motion.p
    pressed = np.flatnonzero(p[:, 2] <= 0.0)
    if len(pressed) < 10 or len(pressed) != pressed[-1] - pressed[0] + 1:
        return None
    p = p[pressed[0]:pressed[-1] + 1]
    R = motion.R[pressed[0]:pressed[-1] + 1]
    length = np.linalg.norm(np.diff(p[:, :2], axis=0), axis=1).sum()
    duration = float(np.clip(length / PAPER_SPEED_M_S, 0.4, 3.0))
    clock = np.linspace(0.0, duration, len(p))
    t = _dense_times(duration)
    dense = PchipInterpolator(clock, p, axis=0)(t)  # shape-preserving: stays pressed
    k = int(0.025 * RATE_HZ)
    touch, lift = dense[0, 2] - dense[k, 2], dense[-1, 2] - dense[-1 - k, 2]
    if min(touch, lift) < MIN_TOUCH_SPEED_M_S * k / RATE_HZ:
        return None
    return BrushMotion(p=dense, R=Slerp(clock, Rotation.from_matrix(R))(t).as_matrix(), t=t,
                       source=motion.source, index=motion.index)
