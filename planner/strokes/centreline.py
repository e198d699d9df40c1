"""A stroke's centreline sampled for a brush: points, heading (mod pi) and radius on one
parameter, refined until chords and turns are small.

Shared by the tool path (`planner.motion.toolpath`) and the pass splitter
(`planner.strokes.passes`). A flat brush paints the same mark turned half a turn, so
headings are angles mod pi; at a polyline corner the heading turns linearly over a blend
window either side of the vertex.
"""

from __future__ import annotations

import numpy as np

from planner.strokes.stroke import BEZIER, Stroke

MIN_STEP = 1e-7  # smallest parameter step the sampler subdivides (t or m)
DOT = 1e-9  # a stroke shorter than this (m) is a dot: press down and lift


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
            self._alpha = np.arctan2(d[:, 1], d[:, 0])  # per segment
            # per vertex (the ends turn by 0): turn there, and half the window it turns over
            self._turn = np.concatenate([[0.0], half_turn(np.diff(self._alpha)), [0.0]])
            self._blend = np.concatenate([[1.0], np.minimum(blend, 0.5 * np.minimum(
                seg[:-1], seg[1:])), [1.0]])
            inner = self._s_tab[1:-1]
            self.u_seed = distinct(np.concatenate([self._s_tab, inner - self._blend[1:-1],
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
            cusp = np.linalg.norm(d, axis=1) < 1e-12 * max(self.length, DOT)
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
