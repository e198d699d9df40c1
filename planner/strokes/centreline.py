"""A stroke's centreline sampled for a brush: points, heading (mod pi) and radius on one
parameter, refined until chords and turns are small.

Shared by the tool path (`planner.motion.toolpath`) and the pass splitter
(`planner.strokes.passes`). A flat brush paints the same mark turned half a turn, so
headings are angles mod pi; at a polyline corner the heading turns linearly over a blend
window either side of the vertex. A vertex that turns by at most SMOOTH_TURN (mod pi: where
the path doubles back, a flat brush need not turn) is, as a rule, a sample of a smooth
curve (a pass's offset of a Bezier, a flattened SVG curve): there the heading runs linearly
from vertex to vertex through the bisector of its two segments, so the tool path needs no
poses at blend ends (three poses per vertex before: about half the paint moves of
portrait_250), and the brush is never more than half the turn off its segment.
"""

from __future__ import annotations

import numpy as np

from planner.strokes.stroke import BEZIER, Stroke

MIN_STEP = 1e-7  # smallest parameter step the sampler subdivides (t or m)
DOT = 1e-9  # a stroke shorter than this (m) is a dot: press down and lift
SMOOTH_TURN = np.radians(3.0)  # a polyline vertex turning by at most this is a smooth curve's


def half_turn(angle):
    """Angles wrapped to [-pi/2, pi/2): differences of headings that are defined mod pi."""
    return (np.asarray(angle) + np.pi / 2) % np.pi - np.pi / 2


def unwrap_half(angle: np.ndarray) -> np.ndarray:
    """Make a sequence of mod-pi angles continuous, starting in [-pi/2, pi/2)."""
    steps = half_turn(np.diff(angle))
    return half_turn(angle[0]) + np.concatenate([[0.0], np.cumsum(steps)])


class Centreline:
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
            keep = np.concatenate([[True], np.linalg.norm(np.diff(pts, axis=0), axis=1) > DOT])
            self._pts, self._radii = pts[keep], stroke.radii[keep]
            d = np.diff(self._pts, axis=0)
            seg = np.linalg.norm(d, axis=1)
            self._u_tab = self._s_tab = np.concatenate([[0.0], np.cumsum(seg)])
            self._s_head, self._head = _heading_knots(self._s_tab, d, blend)
            self.u_seed = distinct(np.concatenate([self._s_tab, self._s_head]))
        self.length = float(self._s_tab[-1])

    def s_at(self, u: np.ndarray) -> np.ndarray:
        return np.interp(u, self._u_tab, self._s_tab)

    def u_at(self, s: np.ndarray) -> np.ndarray:
        return np.interp(s, self._s_tab, self._u_tab)

    def eval(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Points (n, 2), headings (n,) mod pi and radii (n,) at parameters u."""
        if self.stroke.kind == BEZIER:
            r0, r1 = self.stroke.radii
            return (self.stroke.at(u), _bezier_headings(self.stroke.points, u, self.length),
                    r0 + (r1 - r0) * u)
        s = self._s_tab
        points = np.stack([np.interp(u, s, self._pts[:, i]) for i in (0, 1)], axis=1)
        radii = np.interp(u, s, self._radii)
        return points, np.interp(u, self._s_head, self._head), radii


def end_headings(stroke: Stroke, blend: float) -> tuple[np.ndarray, np.ndarray]:
    """Headings (mod pi) and radii at the stroke's start and end, as `Centreline.eval` gives
    them there (a dot: its start's at both, as its tool path holds them), without a
    Bezier's arc-length table (to weigh many strokes at once; B' counts as zero against
    the control polygon's length, which is at least the arc's)."""
    if stroke.kind == BEZIER:
        scale = np.linalg.norm(np.diff(stroke.points, axis=0), axis=1).sum()
        u = np.array([0.0, 0.0 if scale <= DOT else 1.0])
        r0, r1 = stroke.radii
        return _bezier_headings(stroke.points, u, scale), r0 + (r1 - r0) * u
    line = Centreline(stroke, 0.0, blend)
    _, headings, radii = line.eval(np.array([0.0, line.length if line.length > DOT else 0.0]))
    return headings, radii


def _bezier_headings(points: np.ndarray, u: np.ndarray, scale: float) -> np.ndarray:
    """Headings of a quadratic Bezier at parameters u; `scale` (m, about its length) sets
    where B' counts as zero: there the tangent is along B'' (mod pi)."""
    p0, p1, p2 = points
    d = 2 * (1 - u)[:, None] * (p1 - p0) + 2 * u[:, None] * (p2 - p1)
    cusp = np.linalg.norm(d, axis=1) < 1e-12 * max(scale, DOT)
    d[cusp] = p0 - 2 * p1 + p2
    return np.arctan2(d[:, 1], d[:, 0])


def _heading_knots(s: np.ndarray, d: np.ndarray, blend: float) -> tuple[np.ndarray, np.ndarray]:
    """(s, heading) where a polyline's heading (continuous, mod pi) changes slope, linear
    in between: its segments' headings at both ends; at a corner, the previous segment's
    up to `blend` (at most half of either segment) before the vertex and the next one's as
    far after; at a vertex turning by at most SMOOTH_TURN, the bisector (see the module
    notes). s: the vertices' arc lengths; d: the segments (vertex differences)."""
    if len(d) == 0:  # a dot
        return np.zeros(1), np.zeros(1)
    alpha = np.arctan2(d[:, 1], d[:, 0])
    turn = half_turn(np.diff(alpha))
    heading = alpha[0] + np.concatenate([[0.0], np.cumsum(turn)])  # per segment, continuous
    seg = np.diff(s)
    w = np.minimum(blend, 0.5 * np.minimum(seg[:-1], seg[1:]))  # per inner vertex
    smooth = np.abs(turn) <= SMOOTH_TURN
    inner = s[1:-1]
    at = np.where(smooth[:, None], inner[:, None], inner[:, None] + np.outer(w, [-1.0, 1.0]))
    value = np.where(smooth[:, None], (heading[:-1] + 0.5 * turn)[:, None],
                     np.column_stack([heading[:-1], heading[1:]]))
    keep = np.column_stack([np.ones(len(inner), bool), ~smooth]).ravel()
    return (np.concatenate([[s[0]], at.ravel()[keep], [s[-1]]]),
            np.concatenate([[heading[0]], value.ravel()[keep], [heading[-1]]]))


def distinct(u: np.ndarray) -> np.ndarray:
    """Sorted parameters without near-duplicates (seeds that meet from two sides)."""
    u = np.unique(u)
    keep = np.concatenate([[True], np.diff(u) > 0.01 * MIN_STEP])
    return np.append(u[keep][:-1], u[-1]) if len(u) > 1 else u


def with_ends(first, middle: np.ndarray, last) -> np.ndarray:
    return np.concatenate([np.asarray(first)[None], middle, np.asarray(last)[None]])


def refine(u: np.ndarray, pose, s_at, tolerance: float, yaw_step: float) -> np.ndarray:
    """Subdivide parameter intervals until each chord of the pose curve is within
    `tolerance` at its middle and its yaw turns by at most `yaw_step` (mod pi). Intervals
    shorter than `tolerance` are not split for their turn: at that scale the path has a
    corner, turned the short way mod pi (`spread_turns`), so a near-cusp does not spin
    the brush half a turn in place."""
    for _ in range(60):
        p, psi = pose(u)
        um = 0.5 * (u[:-1] + u[1:])
        pm, psim = pose(um)
        chord = np.linalg.norm(pm - 0.5 * (p[:-1] + p[1:]), axis=1)
        turn = np.abs(half_turn(psim - psi[:-1])) + np.abs(half_turn(psi[1:] - psim))
        bad = (chord > tolerance) | ((turn > yaw_step) & (np.diff(s_at(u)) > tolerance))
        bad &= np.diff(u) > MIN_STEP
        if not np.any(bad):
            break
        u = np.sort(np.concatenate([u, um[bad]]))
    return u


def spread_turns(u: np.ndarray, psi: np.ndarray, yaw_step: float):
    """Continuous yaw from mod-pi yaws `psi` at `u`, with parameters added where one
    interval still turns by more than `yaw_step` (there the yaw is interpolated)."""
    yaw = unwrap_half(psi)
    n = np.ceil(np.abs(np.diff(yaw)) / yaw_step).astype(int)
    extra = [np.linspace(a, b, k + 1)[1:-1] for a, b, k in zip(u[:-1], u[1:], n) if k > 1]
    u_all = np.sort(np.concatenate([u, *extra]))
    return u_all, np.interp(u_all, u, yaw)
