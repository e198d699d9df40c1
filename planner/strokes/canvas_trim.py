"""Keep the brush on the canvas: cut a stroke's centreline where it leaves the canvas.

Parallel passes (and strokes whose round ends reach the edge) can put the brush tip
beyond the canvas board, where it would press into thin air or the stand and where the
verifier refuses to paint. Paint beyond the edge is lost anyway, so the planner paints
only the part of each centreline that lies on the canvas and reports how many strokes
it trimmed; it never moves a stroke or narrows it.
"""

from __future__ import annotations

import numpy as np

from planner.strokes.stroke import POLYLINE, Stroke

#: Centreline points this close inside the edge still count as on the canvas (m): the
#: brush tip must stay on the board, not on its edge.
EDGE_MARGIN = 1e-4
TOLERANCE = 1e-4  # chord tolerance for sampling Bezier centrelines before cutting


def on_canvas(p: np.ndarray, canvas_size: tuple[float, float]) -> np.ndarray:
    w, h = canvas_size
    return ((p[:, 0] >= EDGE_MARGIN) & (p[:, 0] <= w - EDGE_MARGIN)
            & (p[:, 1] >= EDGE_MARGIN) & (p[:, 1] <= h - EDGE_MARGIN))


def trim_to_canvas(stroke: Stroke, canvas_size: tuple[float, float]) -> list[Stroke]:
    """The on-canvas pieces of `stroke`, in painting order: [stroke] itself when its whole
    centreline is on the canvas, [] when none of it is. Each centreline segment is clipped
    to the canvas, radii interpolated at the cuts, and points on the very edge are moved
    EDGE_MARGIN inwards (a stroke along the edge is painted, the tip stays on the board)."""
    pts, radii = stroke.centreline(TOLERANCE)
    if on_canvas(pts, canvas_size).all():
        return [stroke]
    lo = np.zeros(2)
    hi = np.asarray(canvas_size, dtype=float)
    pieces: list[tuple[list, list]] = []
    joined = False  # whether the last clipped segment reached its end point
    for k in range(len(pts) - 1):
        span = _clip(pts[k], pts[k + 1], lo, hi)
        if span is None:
            joined = False
            continue
        t0, t1 = span
        a = pts[k] + t0 * (pts[k + 1] - pts[k])
        b = pts[k] + t1 * (pts[k + 1] - pts[k])
        ra = radii[k] + t0 * (radii[k + 1] - radii[k])
        rb = radii[k] + t1 * (radii[k + 1] - radii[k])
        if joined and t0 == 0.0:
            pieces[-1][0].append(b)
            pieces[-1][1].append(rb)
        else:
            pieces.append(([a, b], [ra, rb]))
        joined = t1 == 1.0
    out = []
    for p, r in pieces:
        p = np.clip(np.array(p), lo + EDGE_MARGIN, hi - EDGE_MARGIN)
        if len(p) > 2 or np.linalg.norm(p[-1] - p[0]) > 0:
            out.append(Stroke(POLYLINE, p, np.array(r), stroke.grey, stroke.source, stroke.index))
    return out


def _clip(a: np.ndarray, b: np.ndarray, lo: np.ndarray, hi: np.ndarray):
    """Liang-Barsky: the parameter span [t0, t1] of segment a->b inside the box, or None."""
    t0, t1 = 0.0, 1.0
    d = b - a
    for axis in range(2):
        for p, q in ((-d[axis], a[axis] - lo[axis]), (d[axis], hi[axis] - a[axis])):
            if p == 0:
                if q < 0:
                    return None
                continue
            t = q / p
            if p < 0:
                t0 = max(t0, t)
            else:
                t1 = min(t1, t)
    if t0 > t1 or (t0 == t1 and np.any(d)):  # misses, or only touches a corner
        return None
    return t0, t1
