"""Strokes the brush paints in more than one pass, and which strokes may be painted backwards.

Both are questions the ordering stage asks of a stroke and the cell's brush, before any
tool path exists.
"""

from __future__ import annotations

import numpy as np

from cell.brush import check_brush, max_width
from cell.layout import BrushSpec
from planner.strokes.centreline import DOT, Centreline, refine, unwrap_half
from planner.strokes.stroke import POLYLINE, Stroke

#: Neighbouring passes of a split stroke overlap by this fraction of their width.
PASS_OVERLAP = 0.1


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
    cl = Centreline(stroke, tolerance, 0.5 * brush.width)

    def on_surface(u):
        xy, heading, _ = cl.eval(u)
        return np.column_stack([xy, np.zeros(len(u))]), heading

    u = refine(cl.u_seed, on_surface, cl.s_at, tolerance, np.radians(3.0)) if cl.length > DOT \
        else np.zeros(1)
    xy, heading, r = cl.eval(u)
    heading = unwrap_half(heading)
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
