"""Tool poses in the canvas frame for painting one stroke, and the stroke as a tool motion.

Tool frame T (the brush TCP at the bristle tip), held vertical over the canvas frame C:

    z_T = -z_C (out of the brush, into the canvas)
    x_T = (cos yaw, sin yaw, 0)  the flat brush's width direction (cell file: width along x)
    y_T = (sin yaw, -cos yaw, 0) its face normal, the thickness direction

so yaw = 0 puts the brush's width along canvas x and its face normal along -canvas y, and
X_CT = [x_T y_T z_T] = Rz(yaw) Rx(pi). The brush model's relative yaw is the angle from the
path tangent (heading theta) to the face normal: yaw = theta + pi/2 + rel_yaw, so a full
width mark (rel_yaw = 0) has the width across the path. A flat brush is symmetric: yaw and
yaw + pi paint the same mark, and the path keeps yaw continuous on that freedom (it never
turns half a turn mid-stroke; the motion planner may add pi to a whole path to pick the
joint-6 turn). Its width across the path depends on |rel_yaw| alone, so a mirrored path
(yaw = theta + pi/2 - rel_yaw) paints the same widths with the brush turned the other way
off the tangent: the motion planner mirrors a stroke where that turns joint 6 less between
strokes (`planner.motion.brush_turns`). A round brush keeps yaw = 0 (any constant paints
the same mark).

The TCP z in C is -press (below the surface = pressed). A path is: approach (hover
`approach_height` over the start), touchdown (first contact, press ramping linearly from 0
over `touchdown_length` of the centreline), paint, liftoff (the mirror ramp), retract
(hover over the end). Ramps are at most half the stroke long each, so a short stroke is
all ramp. Poses are sampled adaptively: the chord error of the TCP path (x, y and z) stays
within `tolerance` and yaw turns by at most `yaw_step` between poses. At a polyline corner
the heading (so the yaw) turns linearly over the brush's half-width either side of the
vertex (at most half of each segment); at a vertex of a smooth curve's polyline (a turn of
at most `centreline.SMOOTH_TURN`) it runs linearly from vertex to vertex. A turn packed
into less than `tolerance` of path (a near-cusp of a Bezier) is a corner at that scale: the
brush turns the short way mod pi (the arms either side need the same yaw mod pi), spread
over poses `yaw_step` apart, instead of spinning half a turn in place.
`ToolPath.max_yaw_rate` reports what is left.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell.brush import check_brush, mark_width, pose_for_width
from cell.frames import tool_down
from cell.layout import Cell
from planner.motion.tool_motion import ToolMotion, canvas_motion
from planner.strokes.centreline import (DOT, Centreline, distinct, half_turn, refine,
                                        spread_turns, with_ends)
from planner.strokes.stroke import Stroke

APPROACH, TOUCHDOWN, PAINT, LIFTOFF, RETRACT = range(5)
PHASE_NAMES = ("approach", "touchdown", "paint", "liftoff", "retract")


@dataclass(frozen=True, eq=False)
class ToolPath:
    """The poses that paint one stroke, in order. Arrays have one row per pose (read-only).

    Phases: one APPROACH pose (hovering over the start), TOUCHDOWN poses from first contact
    (press 0) up to the end of the ramp, PAINT, LIFTOFF poses down to the last contact
    (press 0), one RETRACT pose (hovering over the end). Moves between poses are straight.
    """

    p_C: np.ndarray  # (M, 3) TCP positions in the canvas frame, m
    yaw: np.ndarray  # (M,) rad about canvas z, continuous (see module notes)
    s: np.ndarray  # (M,) arc length along the stroke centreline, m
    phase: np.ndarray  # (M,) int: APPROACH .. RETRACT, non-decreasing
    press: np.ndarray  # (M,) depth below the surface (= -z), m; negative above it
    width: np.ndarray  # (M,) mark width the brush model paints there (0 off the surface), m
    target_width: np.ndarray  # (M,) width the stroke asks for there (2 x radius), m
    stroke_index: int
    too_narrow: bool  # some requested width was below the brush's narrowest mark
    too_wide: bool  # some requested width was above its widest (split it first)

    def __post_init__(self):
        for name in ("p_C", "yaw", "s", "phase", "press", "width", "target_width"):
            getattr(self, name).setflags(write=False)

    def X_CT(self) -> np.ndarray:
        """(M, 4, 4) tool poses in the canvas frame."""
        return tool_down(self.p_C, self.yaw)

    def phase_range(self, phase: int) -> slice:
        """The poses of one phase (phases are contiguous; empty slice if absent)."""
        idx = np.flatnonzero(self.phase == phase)
        return slice(int(idx[0]), int(idx[-1]) + 1) if len(idx) else slice(0, 0)

    @property
    def max_yaw_rate(self) -> float:
        """Largest yaw change per metre of centreline between poses in contact, rad/m
        (joint 6 turns at this rate times the painting speed)."""
        contact = (self.phase > APPROACH) & (self.phase < RETRACT)
        ds, dyaw = np.diff(self.s[contact]), np.abs(np.diff(self.yaw[contact]))
        moving = ds > 0
        return float(np.max(dyaw[moving] / ds[moving])) if np.any(moving) else 0.0


def held_yaw(heading, rel_yaw, mirrored: bool = False):
    """The flat brush's yaw (rad) on a path of this heading with its face rel_yaw off the
    tangent, or as far the other way where mirrored (see the module notes)."""
    return heading + np.pi / 2 + (-rel_yaw if mirrored else rel_yaw)


def stroke_toolpath(stroke: Stroke, cell: Cell, tolerance: float = 1e-4,
                    yaw_step: float = np.radians(3.0), stroke_index: int | None = None,
                    mirrored: bool = False) -> ToolPath:
    """Tool poses in the canvas frame that paint `stroke` with the cell's brush (`mirrored`:
    the brush turned the other way off the path tangent, see the module notes)."""
    brush, motion = cell.tool.brush, cell.motion
    check_brush(brush)
    cl = Centreline(stroke, tolerance, 0.5 * brush.width)
    length = cl.length
    ramp = min(motion.touchdown_length, 0.5 * length) if length > DOT else 0.0

    def sample(u):
        xy, heading, radius = cl.eval(u)
        mark = pose_for_width(brush, 2 * radius)
        s = cl.s_at(u)
        grip = np.clip(np.minimum(s, length - s) / ramp, 0.0, 1.0) if ramp > 0 else 1.0
        p = np.column_stack([xy, -mark.press * grip])
        yaw = held_yaw(heading, mark.rel_yaw, mirrored) if brush.kind == "flat" else 0.0 * s
        return p, yaw, s, mark, heading, radius

    if length > DOT:
        u = distinct(np.concatenate([cl.u_seed, cl.u_at(np.array([ramp, length - ramp]))]))
        u = refine(u, lambda u: sample(u)[:2], cl.s_at, tolerance, yaw_step)
        u, yaw = spread_turns(u, sample(u)[1], yaw_step)
        p, _, s, mark, heading, radius = sample(u)
        phase = np.where(s < ramp - DOT, TOUCHDOWN, np.where(s > length - ramp + DOT,
                                                              LIFTOFF, PAINT))
    else:  # a dot: straight down to the painting press and up again
        p, yaw, s, mark, heading, radius = sample(np.zeros(3))
        yaw = half_turn(yaw)
        p[[0, 2], 2] = 0.0
        phase = np.array([TOUCHDOWN, PAINT, LIFTOFF])
    press = -p[:, 2]
    width = mark_width(brush, yaw - np.pi / 2 - heading, press)  # at the yaw actually held
    h = motion.approach_height
    return ToolPath(  # plus the hover poses over the two ends
        p_C=with_ends([*p[0, :2], h], p, [*p[-1, :2], h]),
        yaw=with_ends(yaw[0], yaw, yaw[-1]),
        s=with_ends(s[0], s, s[-1]),
        phase=with_ends(APPROACH, phase, RETRACT),
        press=with_ends(-h, press, -h),
        width=with_ends(0.0, width, 0.0),
        target_width=2 * with_ends(radius[0], radius, radius[-1]),
        stroke_index=stroke.index if stroke_index is None else stroke_index,
        too_narrow=bool(np.any(mark.too_narrow)),
        too_wide=bool(np.any(mark.too_wide)),
    )


def stroke_motion(cell: Cell, stroke: Stroke, mirrored: bool = False) -> ToolMotion:
    """A stroke's tool path (`stroke_toolpath`) as a motion (`canvas_motion`): approach
    (hover -> touch-down), painting (touch-down -> lift-off), approach (lift-off -> hover)."""
    tp = stroke_toolpath(stroke, cell, mirrored=mirrored)
    first = int(np.argmax(tp.phase != APPROACH))
    last = len(tp.phase) - 1 - int(np.argmax(tp.phase[::-1] != RETRACT))
    return canvas_motion(cell, tp.X_CT(), first, last)
