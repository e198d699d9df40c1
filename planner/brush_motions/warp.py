"""Painting a stroke with the artist's hand: a recorded motion chosen for the stroke and
warped onto its path.

Choice. Every motion's contact phase (its first to last frame at or below the paper) is
described by its path length, its straightness (chord over length) and the median width
the brush paints with its press and roll (`cell.brush.mark_width`); a stroke by its
centreline length, straightness and planned width. The motion nearest in
(log length ratio)^2 + (log width ratio)^2 + (straightness difference)^2 paints it.

Warp. The motion's contact path is laid onto the stroke's centreline by arc length: the
frame at fraction f of the motion's contact length goes to the centreline point at f of the
stroke's length, turned about the paper's normal by the difference of the two paths'
headings there, so the brush leans and rolls relative to the direction of travel as the
artist's did. Frames before touch-down and after lift-off keep their offset from the first
(last) contact frame, turned with it. Kept: the press profile (z), scaled down to the
brush's `press_max` where the artist pressed deeper (the scale is reported), the tilt, the
roll's variation along the stroke, and the timing scaled by the length ratio (so the speed
profile is the artist's). Set: one twist about the brush axis for the whole motion, chosen
so the median mark width is the stroke's planned width (the roll at which a flat brush
paints it, searched), and the grey (the plan's cup).

Headings of both paths are taken over +-`HEADING_WINDOW` of their length (at least 2 mm):
the turn that lays one path onto the other follows their overall bends, not the capture's
jitter or a hook at a stroke's end, which would spin the brush about its axis.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from cell.brush import mark_width
from cell.layout import BrushSpec
from planner.brush_motions.motion import BrushMotion
from planner.strokes.centreline import Centreline
from planner.strokes.stroke import Stroke

HEADING_WINDOW = 0.2  # of the path's length either side of a point, for its heading
WARPED_STEP = 0.001  # m: the warped motion's frames are at most this far apart on the stroke
_TOLERANCE = 1e-4  # m: the stroke centreline's chord tolerance


@dataclass(frozen=True)
class MotionShape:
    """What a motion's contact phase looks like to the chooser (None for a motion that never
    touches the paper)."""

    length: float  # m, contact path length in the paper plane
    straightness: float  # chord / length (1: straight)
    width: float  # m, the median mark width the brush paints with it


@dataclass(frozen=True, eq=False)
class WarpedMotion:
    """A motion laid onto a stroke: positions absolute in the canvas frame (cell centre at
    the origin), the library index it came from, the press scale and the twist applied."""

    motion: BrushMotion
    chosen: int
    press_scale: float
    twist: float  # rad about the brush axis


def contact_frames(motion: BrushMotion) -> tuple[int, int] | None:
    """First and last frame with the tip at or below the paper, or None."""
    touching = np.flatnonzero(motion.p[:, 2] <= 0)
    return (int(touching[0]), int(touching[-1])) if len(touching) else None


def _arc(xy: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])


def _headings(xy: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Path heading at each point (rad, unwrapped), over +-HEADING_WINDOW of its length."""
    if s[-1] <= 0:
        return np.zeros(len(s))
    w = min(max(HEADING_WINDOW * s[-1], 0.002), 0.5 * s[-1])
    ahead, behind = np.minimum(s + w, s[-1]), np.maximum(s - w, 0.0)
    d = np.column_stack([np.interp(ahead, s, xy[:, k]) - np.interp(behind, s, xy[:, k])
                         for k in (0, 1)])
    return np.unwrap(np.arctan2(d[:, 1], d[:, 0]))


def _rel_yaw(R: np.ndarray, heading: np.ndarray) -> np.ndarray:
    """The angle from the path's direction to the brush's face normal (tool y) on the paper."""
    return np.arctan2(R[:, 1, 1], R[:, 0, 1]) - heading


def motion_shape(motion: BrushMotion, brush: BrushSpec) -> MotionShape | None:
    contact = contact_frames(motion)
    if contact is None or contact[1] - contact[0] < 1:
        return None
    a, b = contact
    xy = motion.p[a:b + 1, :2]
    s = _arc(xy)
    if s[-1] <= 0:
        return None
    width = mark_width(brush, _rel_yaw(motion.R[a:b + 1], _headings(xy, s)),
                       -motion.p[a:b + 1, 2])
    return MotionShape(float(s[-1]), float(np.linalg.norm(xy[-1] - xy[0]) / s[-1]),
                       float(np.median(width)))


def _centreline(stroke: Stroke, brush: BrushSpec) -> Centreline:
    """The stroke's centreline as its tool path has it (corners turned over the brush's
    half-width)."""
    return Centreline(stroke, _TOLERANCE, 0.5 * brush.width)


def stroke_shape(stroke: Stroke, brush: BrushSpec) -> MotionShape:
    length = max(_centreline(stroke, brush).length, 1e-9)
    return MotionShape(length, float(np.linalg.norm(stroke.end - stroke.start) / length),
                       float(2 * np.mean(stroke.radii)))


def choose(stroke: Stroke, shapes: list[MotionShape | None], brush: BrushSpec) -> int:
    """The index of the motion nearest the stroke (see the module notes)."""
    want = stroke_shape(stroke, brush)
    best, index = np.inf, -1
    for k, shape in enumerate(shapes):
        if shape is None:
            continue
        d = (np.log(shape.length / want.length) ** 2 + np.log(shape.width / want.width) ** 2
             + (shape.straightness - want.straightness) ** 2)
        if d < best:
            best, index = d, k
    if index < 0:
        raise ValueError("no motion of the hand touches the paper")
    return index


def densified(motion: BrushMotion, step: float) -> BrushMotion:
    """The motion with frames at most `step` (m) of tip travel apart (positions by PCHIP over
    the frame number: no overshoot, so no press deeper than recorded, and a continuous
    velocity, so a timed motion's accelerations are not made up at the recorded frames;
    rotations by spherical interpolation; times linear): a sparse recording laid onto a
    longer stroke keeps its turns between nearby targets."""
    gaps = np.linalg.norm(np.diff(motion.p, axis=0), axis=1)
    n = np.maximum(np.ceil(gaps / step), 1).astype(int)
    if np.all(n == 1):
        return motion
    from scipy.interpolate import PchipInterpolator
    from scipy.spatial.transform import Rotation, Slerp

    clock = np.arange(motion.frames, dtype=float)
    at = np.concatenate([k + np.arange(m) / m for k, m in enumerate(n)] + [[motion.frames - 1]])
    p = PchipInterpolator(clock, motion.p, axis=0)(at)
    R = Slerp(clock, Rotation.from_matrix(motion.R))(at).as_matrix()
    t = None if motion.t is None else np.interp(at, clock, motion.t)
    return replace(motion, p=p, R=R, t=t, contact=None)


def warp_onto(motion: BrushMotion, stroke: Stroke, brush: BrushSpec,
              chosen: int = -1) -> WarpedMotion:
    """`motion` laid onto `stroke` (see the module notes)."""
    from scipy.spatial.transform import Rotation

    cl = _centreline(stroke, brush)
    contact = contact_frames(motion)
    s_contact = _arc(motion.p[contact[0]:contact[1] + 1, :2])[-1]
    motion = densified(motion, WARPED_STEP * s_contact / max(cl.length, 1e-9))
    a, b = contact_frames(motion)
    xy = motion.p[:, :2]
    s_m = _arc(xy[a:b + 1])
    heading_m = _headings(xy[a:b + 1], s_m)
    frac = np.concatenate([np.zeros(a), s_m / s_m[-1], np.ones(len(xy) - b - 1)])
    # the stroke's direction of travel from its own points (the centreline's headings are
    # mod pi: a brush's width line, not a direction)
    s_dense = np.linspace(0.0, cl.length, max(2, int(np.ceil(cl.length / 2e-4)) + 1))
    dense = cl.eval(cl.u_at(s_dense))[0]
    along = frac * cl.length
    points = np.column_stack([np.interp(along, s_dense, dense[:, i]) for i in (0, 1)])
    heading_s = np.interp(along, s_dense, _headings(dense, s_dense))
    k = np.clip(np.arange(len(xy)), a, b)  # each frame's contact frame (itself, or an end)
    turn = heading_s - heading_m[k - a]
    c, s = np.cos(turn), np.sin(turn)
    offset = xy - xy[k]
    p = np.column_stack([points[:, 0] + c * offset[:, 0] - s * offset[:, 1],
                         points[:, 1] + s * offset[:, 0] + c * offset[:, 1], motion.p[:, 2]])
    deepest = float(max(0.0, -motion.p[:, 2].min()))
    press_scale = min(1.0, brush.press_max / deepest) if deepest > 0 else 1.0
    p[:, 2] = np.where(p[:, 2] < 0, p[:, 2] * press_scale, p[:, 2])
    R = Rotation.from_rotvec(np.column_stack([np.zeros((len(turn), 2)), turn])).as_matrix() \
        @ motion.R
    twist = _twist(brush, R[a:b + 1], heading_s[a:b + 1], -p[a:b + 1, 2], 2 * np.mean(
        stroke.radii))
    R = R @ Rotation.from_rotvec([0.0, 0.0, twist]).as_matrix()
    t = None if motion.t is None else motion.t * (cl.length / s_m[-1])
    warped = replace(motion, p=p, R=R, t=t, centre=np.zeros(2), cell=None)
    return WarpedMotion(warped, chosen, press_scale, twist)


def _twist(brush: BrushSpec, R: np.ndarray, heading: np.ndarray, press: np.ndarray,
           width: float) -> float:
    """The turn about the brush axis (R @ Rz(twist)) whose median mark width is `width`,
    searched over +-90 deg (a flat brush is symmetric under a half turn) on a 0.25 deg grid,
    the smallest turn among the best: exact for a tilted brush too, where the turn about
    its own axis does not turn its face on the paper by the same angle."""
    if brush.kind == "round":
        return 0.0
    turns = np.radians(np.arange(-90.0, 90.001, 0.25))
    c, s = np.cos(turns)[:, None, None], np.sin(turns)[:, None, None]
    face = c * R[None, :, :, 1] - s * R[None, :, :, 0]  # tool y after each turn, (A, N, 3)
    rel = np.arctan2(face[..., 1], face[..., 0]) - heading
    miss = np.abs(np.median(mark_width(brush, rel, press[None, :]), axis=1) - width)
    best = np.flatnonzero(miss <= miss.min() + 1e-6)
    return float(turns[best[np.argmin(np.abs(turns[best]))]])
