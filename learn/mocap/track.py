"""One rigid body's pose stream made usable: short gaps filled, long gaps reported, smoothed.

Gaps. A body occluded for up to `MAX_FILLED_GAP_S` (1/12 s: 10 frames at 120 fps, about
8 mm of brush travel at a painting speed of 100 mm/s) is filled by a cubic least-squares
fit to up to `GAP_FIT_FRAMES` recorded frames on each side of the gap, in time: positions
directly, rotations as rotation vectors relative to the last frame before the gap (a
local chart, in which a turn at constant rate is a straight line, so the fit is exact for
slerp-like motion and follows a changing rate too). A longer gap, or one at either end of
the take (which would need extrapolation), stays invalid and is reported as a `Gap`.

Smoothing without lag: a Savitzky-Golay filter (cubic, `SMOOTH_WINDOW_S` = 11/120 s, 11
frames at 120 fps, zero phase; it removes noise above about 15 Hz and keeps brush motion,
which lies below 5 Hz) over each stretch of valid frames, on positions and on the
quaternions' four components after making their signs continuous, renormalised after.
The filter runs on frame index, not on the Time column: frames are sampled uniformly and
some exports round Time to the millisecond.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MAX_FILLED_GAP_S = 10 / 120
GAP_FIT_FRAMES = 6
SMOOTH_WINDOW_S = 11 / 120
SMOOTH_ORDER = 3


@dataclass(frozen=True)
class Gap:
    """Frames first..last (row indices into the take, inclusive) where `body` was not seen
    and could not be filled."""

    body: str
    first: int
    last: int


@dataclass(frozen=True, eq=False)
class PoseTrack:
    """A body's poses in the world: p (T, 3) m, q (T, 4) unit quaternions [x, y, z, w]
    (both NaN where not `valid`); `filled` marks interpolated frames."""

    name: str
    p: np.ndarray
    q: np.ndarray
    valid: np.ndarray
    filled: np.ndarray
    gaps: tuple[Gap, ...]


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) index pairs, inclusive, of the stretches where `mask` is true."""
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1))


def pose_track(name: str, t: np.ndarray, p: np.ndarray, q: np.ndarray,
               frame_time: float) -> PoseTrack:
    """Fill short gaps, report long ones and smooth the poses of one body."""
    valid = np.isfinite(p[:, 0])
    p, q = p.copy(), q.copy()
    filled = np.zeros(len(p), bool)
    gaps = []
    longest = int(round(MAX_FILLED_GAP_S / frame_time))
    for first, last in runs(~valid):
        if first == 0 or last == len(p) - 1 or last - first + 1 > longest:
            gaps.append(Gap(name, int(first), int(last)))
            continue
        lo = max(0, first - GAP_FIT_FRAMES)
        before = np.flatnonzero(valid[lo:first]) + lo
        after = np.flatnonzero(valid[last + 1:last + 1 + GAP_FIT_FRAMES]) + last + 1
        p[first:last + 1], q[first:last + 1] = _fill(t, p, q, np.concatenate([before, after]),
                                                     np.arange(first, last + 1))
        filled[first:last + 1] = True
    valid = valid | filled
    p, q = smooth(p, q, valid, frame_time)
    return PoseTrack(name=name, p=p, q=q, valid=valid, filled=filled, gaps=tuple(gaps))


def _fill(t, p, q, known: np.ndarray, missing: np.ndarray):
    """Positions and quaternions at `missing` frames from a cubic fit to the `known` ones."""
    from scipy.spatial.transform import Rotation

    reference = Rotation.from_quat(q[known[known < missing[0]][-1]])
    chart = (reference.inv() * Rotation.from_quat(q[known])).as_rotvec()
    degree = min(3, len(known) - 1)
    t0 = t[missing[0]]
    coef, *_ = np.linalg.lstsq(np.vander(t[known] - t0, degree + 1),
                               np.column_stack([p[known], chart]), rcond=None)
    fit = np.vander(t[missing] - t0, degree + 1) @ coef
    return fit[:, :3], (reference * Rotation.from_rotvec(fit[:, 3:])).as_quat()


def smooth(p: np.ndarray, q: np.ndarray, valid: np.ndarray,
           frame_time: float) -> tuple[np.ndarray, np.ndarray]:
    """Savitzky-Golay smoothing of positions and quaternions over each valid stretch."""
    from scipy.signal import savgol_filter

    window = 2 * int(round(SMOOTH_WINDOW_S / frame_time / 2 - 0.5)) + 1
    p, q = p.copy(), q.copy()
    for first, last in runs(valid):
        n = last - first + 1
        w = min(window, n if n % 2 else n - 1)
        if w <= SMOOTH_ORDER:
            continue
        span = slice(first, last + 1)
        p[span] = savgol_filter(p[span], w, SMOOTH_ORDER, axis=0)
        qs = q[span].copy()
        flips = np.cumsum(np.concatenate([[0], np.einsum("ij,ij->i", qs[1:], qs[:-1]) < 0])) % 2
        qs[flips == 1] *= -1
        qs = savgol_filter(qs, w, SMOOTH_ORDER, axis=0)
        q[span] = qs / np.linalg.norm(qs, axis=1, keepdims=True)
    return p, q
