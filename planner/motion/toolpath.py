"""Tool poses in the canvas frame for painting one stroke, and splitting over-wide strokes.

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
joint-6 turn). A round brush keeps yaw = 0 (any constant paints the same mark).

The TCP z in C is -press (below the surface = pressed). A path is: approach (hover
`approach_height` over the start), touchdown (first contact, press ramping linearly from 0
over `touchdown_length` of the centreline), paint, liftoff (the mirror ramp), retract
(hover over the end). Ramps are at most half the stroke long each, so a short stroke is
all ramp. Poses are sampled adaptively: the chord error of the TCP path (x, y and z) stays
within `tolerance` and yaw turns by at most `yaw_step` between poses. At a polyline corner
the heading (so the yaw) turns linearly over the brush's half-width either side of the
vertex (at most half of each segment). A turn packed into less than `tolerance` of path
(a near-cusp of a Bezier) is a corner at that scale: the brush turns the short way mod pi
(the arms either side need the same yaw mod pi), spread over poses `yaw_step` apart,
instead of spinning half a turn in place. `ToolPath.max_yaw_rate` reports what is left.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell.brush import check_brush, mark_width, max_width, pose_for_width
from cell.layout import BrushSpec, Cell
from planner.strokes.stroke import BEZIER, POLYLINE, Stroke

APPROACH, TOUCHDOWN, PAINT, LIFTOFF, RETRACT = range(5)
PHASE_NAMES = ("approach", "touchdown", "paint", "liftoff", "retract")
#: Neighbouring passes of a split stroke overlap by this fraction of their width.
PASS_OVERLAP = 0.1
_MIN_STEP = 1e-7  # smallest parameter step the sampler subdivides (t or m)
_DOT = 1e-9  # a stroke shorter than this (m) is a dot: press down and lift


def _half_turn(angle):
    """Angles wrapped to [-pi/2, pi/2): differences of headings that are defined mod pi."""
    return (np.asarray(angle) + np.pi / 2) % np.pi - np.pi / 2


def _unwrap_half(angle: np.ndarray) -> np.ndarray:
    """Make a sequence of mod-pi angles continuous, starting in [-pi/2, pi/2)."""
    steps = _half_turn(np.diff(angle))
    return _half_turn(angle[0]) + np.concatenate([[0.0], np.cumsum(steps)])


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
        c, s = np.cos(self.yaw), np.sin(self.yaw)
        X = np.zeros((len(self.yaw), 4, 4))
        X[:, 0, 0], X[:, 1, 0] = c, s
        X[:, 0, 1], X[:, 1, 1] = s, -c
        X[:, 2, 2] = -1.0
        X[:, :3, 3] = self.p_C
        X[:, 3, 3] = 1.0
        return X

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


class _Centreline:
    """A stroke's centreline on one parameter u (Bezier t, or polyline arc length), with
    heading (mod pi) and radius, and the map between u and arc length s."""

    def __init__(self, stroke: Stroke, tolerance: float, blend: float):
        self.stroke = stroke
        if stroke.kind == BEZIER:
            self.u_seed = np.linspace(0.0, 1.0, len(stroke.centreline(tolerance)[0]))
            # Arc length by 1024 chords: 0.03 um short on the tight test stroke (257
            # chords: 0.5 um), far below the 0.1 mm tolerance of the path; 4096 cost
            # a quarter of the tool path's time.
            self._u_tab = np.linspace(0.0, 1.0, 1025)
            seg = np.linalg.norm(np.diff(stroke.at(self._u_tab), axis=0), axis=1)
            self._s_tab = np.concatenate([[0.0], np.cumsum(seg)])
        else:
            pts = stroke.points
            keep = np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) > _DOT])
            self._pts, self._radii = pts[keep], stroke.radii[keep]
            d = np.diff(self._pts, axis=0)
            seg = np.linalg.norm(d, axis=1)
            self._u_tab = self._s_tab = np.concatenate([[0.0], np.cumsum(seg)])
            self._alpha = np.arctan2(d[:, 1], d[:, 0])  # per segment
            # per vertex (the ends turn by 0): turn there, and half the window it turns over
            self._turn = np.concatenate([[0.0], _half_turn(np.diff(self._alpha)), [0.0]])
            self._blend = np.concatenate([[1.0], np.minimum(blend, 0.5 * np.minimum(
                seg[:-1], seg[1:])), [1.0]])
            inner = self._s_tab[1:-1]
            self.u_seed = _distinct(np.concatenate([self._s_tab, inner - self._blend[1:-1],
                                                     inner + self._blend[1:-1]]))
        self.length = float(self._s_tab[-1])

    def s_at(self, u: np.ndarray) -> np.ndarray:
        return np.interp(u, self._u_tab, self._s_tab)

    def u_at(self, s: np.ndarray) -> np.ndarray:
        return np.interp(s, self._s_tab, self._u_tab)

    def eval(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Points (n, 2), headings (n,) mod pi and radii (n,) at parameters u."""
        if self.stroke.kind == BEZIER:
            p0, p1, p2 = self.stroke.points
            d = 2 * (1 - u)[:, None] * (p1 - p0) + 2 * u[:, None] * (p2 - p1)
            cusp = np.linalg.norm(d, axis=1) < 1e-12 * max(self.length, _DOT)
            d[cusp] = p0 - 2 * p1 + p2  # where B' = 0 the tangent is along B'' (mod pi)
            r0, r1 = self.stroke.radii
            return self.stroke.at(u), np.arctan2(d[:, 1], d[:, 0]), r0 + (r1 - r0) * u
        s = self._s_tab
        points = np.stack([np.interp(u, s, self._pts[:, i]) for i in (0, 1)], axis=1)
        radii = np.interp(u, s, self._radii)
        if len(self._alpha) == 0:  # a dot
            return points, np.zeros_like(u), radii
        k = np.clip(np.searchsorted(s, u, side="right") - 1, 0, len(self._alpha) - 1)
        w0, w1 = self._blend[k], self._blend[k + 1]  # windows at the segment's two ends
        after = np.maximum(w0 - (u - s[k]), 0.0) / (2 * w0)
        before = np.maximum(w1 - (s[k + 1] - u), 0.0) / (2 * w1)
        heading = self._alpha[k] - self._turn[k] * after + self._turn[k + 1] * before
        return points, heading, radii


def _distinct(u: np.ndarray) -> np.ndarray:
    """Sorted parameters without near-duplicates (seeds that meet from two sides)."""
    u = np.unique(u)
    keep = np.concatenate([[True], np.diff(u) > 0.01 * _MIN_STEP])
    return np.append(u[keep][:-1], u[-1]) if len(u) > 1 else u


def _with_ends(first, middle: np.ndarray, last) -> np.ndarray:
    return np.concatenate([np.asarray(first)[None], middle, np.asarray(last)[None]])


def _refine(u: np.ndarray, pose, s_at, tolerance: float, yaw_step: float) -> np.ndarray:
    """Subdivide parameter intervals until each chord of the pose curve is within
    `tolerance` at its middle and its yaw turns by at most `yaw_step` (mod pi). Intervals
    shorter than `tolerance` are not split for their turn: at that scale the path has a
    corner, turned the short way mod pi (`_spread_turns`), so a near-cusp does not spin
    the brush half a turn in place."""
    for _ in range(60):
        p, psi = pose(u)
        um = 0.5 * (u[:-1] + u[1:])
        pm, psim = pose(um)
        chord = np.linalg.norm(pm - 0.5 * (p[:-1] + p[1:]), axis=1)
        turn = np.abs(_half_turn(psim - psi[:-1])) + np.abs(_half_turn(psi[1:] - psim))
        bad = (chord > tolerance) | ((turn > yaw_step) & (np.diff(s_at(u)) > tolerance))
        bad &= np.diff(u) > _MIN_STEP
        if not np.any(bad):
            break
        u = np.sort(np.concatenate([u, um[bad]]))
    return u


def _spread_turns(u: np.ndarray, psi: np.ndarray, yaw_step: float):
    """Continuous yaw from mod-pi yaws `psi` at `u`, with parameters added where one
    interval still turns by more than `yaw_step` (there the yaw is interpolated)."""
    yaw = _unwrap_half(psi)
    n = np.ceil(np.abs(np.diff(yaw)) / yaw_step).astype(int)
    extra = [np.linspace(a, b, k + 1)[1:-1] for a, b, k in zip(u[:-1], u[1:], n) if k > 1]
    u_all = np.sort(np.concatenate([u, *extra]))
    return u_all, np.interp(u_all, u, yaw)


def stroke_toolpath(stroke: Stroke, cell: Cell, tolerance: float = 1e-4,
                    yaw_step: float = np.radians(3.0),
                    stroke_index: int | None = None) -> ToolPath:
    """Tool poses in the canvas frame that paint `stroke` with the cell's brush."""
    brush, motion = cell.tool.brush, cell.motion
    check_brush(brush)
    cl = _Centreline(stroke, tolerance, 0.5 * brush.width)
    length = cl.length
    ramp = min(motion.touchdown_length, 0.5 * length) if length > _DOT else 0.0

    def sample(u):
        xy, heading, radius = cl.eval(u)
        mark = pose_for_width(brush, 2 * radius)
        s = cl.s_at(u)
        grip = np.clip(np.minimum(s, length - s) / ramp, 0.0, 1.0) if ramp > 0 else 1.0
        p = np.column_stack([xy, -mark.press * grip])
        yaw = heading + np.pi / 2 + mark.rel_yaw if brush.kind == "flat" else 0.0 * s
        return p, yaw, s, mark, heading, radius

    if length > _DOT:
        u = _distinct(np.concatenate([cl.u_seed, cl.u_at(np.array([ramp, length - ramp]))]))
        u = _refine(u, lambda u: sample(u)[:2], cl.s_at, tolerance, yaw_step)
        u, yaw = _spread_turns(u, sample(u)[1], yaw_step)
        p, _, s, mark, heading, radius = sample(u)
        phase = np.where(s < ramp - _DOT, TOUCHDOWN, np.where(s > length - ramp + _DOT,
                                                              LIFTOFF, PAINT))
    else:  # a dot: straight down to the painting press and up again
        p, yaw, s, mark, heading, radius = sample(np.zeros(3))
        yaw = _half_turn(yaw)
        p[[0, 2], 2] = 0.0
        phase = np.array([TOUCHDOWN, PAINT, LIFTOFF])
    press = -p[:, 2]
    width = mark_width(brush, yaw - np.pi / 2 - heading, press)  # at the yaw actually held
    h = motion.approach_height
    return ToolPath(  # plus the hover poses over the two ends
        p_C=_with_ends([*p[0, :2], h], p, [*p[-1, :2], h]),
        yaw=_with_ends(yaw[0], yaw, yaw[-1]),
        s=_with_ends(s[0], s, s[-1]),
        phase=_with_ends(APPROACH, phase, RETRACT),
        press=_with_ends(-h, press, -h),
        width=_with_ends(0.0, width, 0.0),
        target_width=2 * _with_ends(radius[0], radius, radius[-1]),
        stroke_index=stroke.index if stroke_index is None else stroke_index,
        too_narrow=bool(np.any(mark.too_narrow)),
        too_wide=bool(np.any(mark.too_wide)),
    )


def can_reverse(stroke: Stroke, brush: BrushSpec) -> bool:
    """Whether painting `stroke` end to start leaves the same mark with `brush`.

    True for both brush kinds held vertical: the mark model depends on the yaw mod pi and the
    press, both the same at a point whichever way the brush travels, and the two ramps are
    alike. Not modelled, so not a reason to refuse: the paint load runs down along a stroke
    (reversing moves the heavier end), and bent bristles trail the TCP slightly.
    """
    check_brush(brush)
    return brush.kind in ("flat", "round")


def split_into_passes(stroke: Stroke, brush: BrushSpec, tolerance: float = 1e-4) -> list[Stroke]:
    """`stroke` itself if the brush can paint it in one pass, else k parallel polyline passes
    whose footprints cover its footprint (centreline +- radius, round ends included).

    k is constant along the stroke: enough for its widest point with PASS_OVERLAP between
    neighbours; each pass is at most max_width(brush) wide. Passes are offset along the
    centreline normal by fractions of the local radius (outer edges on the footprint's
    edge) and run on along the end tangents to cover the round ends.
    """
    check_brush(brush)
    widest = max_width(brush)
    if 2 * stroke.max_radius <= widest * (1 + 1e-9):
        return [stroke]
    k = int(np.ceil(2 * stroke.max_radius * (1 + PASS_OVERLAP) / widest))
    cl = _Centreline(stroke, tolerance, 0.5 * brush.width)

    def on_surface(u):
        xy, heading, _ = cl.eval(u)
        return np.column_stack([xy, np.zeros(len(u))]), heading

    u = _refine(cl.u_seed, on_surface, cl.s_at, tolerance, np.radians(3.0)) if cl.length > _DOT \
        else np.zeros(1)
    xy, heading, r = cl.eval(u)
    heading = _unwrap_half(heading)
    tangent = np.stack([np.cos(heading), np.sin(heading)], axis=1)
    normal = np.stack([-tangent[:, 1], tangent[:, 0]], axis=1)
    rho = r * (1 + PASS_OVERLAP) / k
    ends = []  # the tangents at the two ends, pointing out of the stroke
    for end, inward, sign in ((0, 1, -1.0), (-1, -2, 1.0)):
        along = np.dot(tangent[end], xy[end] - xy[inward]) if len(xy) > 1 else sign
        ends.append(tangent[end] * (1.0 if along >= 0 else -1.0))
    passes = []
    for i in range(k):
        offset = -r + rho + i * (2 * r - 2 * rho) / (k - 1)
        pts = xy + offset[:, None] * normal
        reach = np.sqrt(np.maximum(r ** 2 - offset ** 2, 0.0))  # to the round end's edge
        pts = np.vstack([pts[0] + reach[0] * ends[0], pts, pts[-1] + reach[-1] * ends[1]])
        radii = np.concatenate([rho[:1], rho, rho[-1:]])
        passes.append(Stroke(POLYLINE, pts, radii, stroke.grey, stroke.source, stroke.index))
    return passes
