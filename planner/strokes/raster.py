"""Stroke footprints on a pixel grid: the picture every stage compares against.

Footprint (the definition previews, reorder checks and the differentiable renderer share):
the points within distance r(t) of the centreline point c(t) for some t in [0, 1], a swept,
round-capped shape. For a polyline, c and r are linear along each segment between vertices
and vertex radii; a segment's footprint is then exactly the convex hull of its two end
discs. The raster flattens a Bezier stroke with `Stroke.centreline(tol)`, tol = 1/8 of the
smaller pixel side (radius linear in the Bezier parameter at the vertices), so only pixel
centres within tol of the ideal footprint's edge can differ from the ideal footprint.

Pixel grid: an image of shape (rows, cols) covers the canvas [0, W] x [0, H]; pixel (i, j)
has its centre at x = (j + 0.5) W / cols, y = H - (i + 0.5) H / rows, so row 0 is the top of
the canvas (y = H) and the image reads like the picture. A pixel belongs to a footprint when
its centre p satisfies  min_t |p - c(t)| - r(t) <= 0  (distance <= radius).

Painting: strokes are opaque and painted in the given order, so a pixel shows the grey of
the last stroke whose footprint contains it, or the background.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from common.atomic import write_bytes
from planner.strokes.stroke import Stroke

_CHUNK = 1_000_000  # pixel x segment evaluations per vectorised batch (memory bound)
_BLOCK = 8  # px: large footprints are first classified in blocks of BLOCK x BLOCK pixels
_EXACT_MAX = 4096  # px: windows up to this size are tested pixel by pixel straight away


def grid_shape(canvas_size: tuple[float, float], px_per_m: float) -> tuple[int, int]:
    """(rows, cols) of a raster with about `px_per_m` pixels per metre (at least 1 x 1)."""
    width, height = canvas_size
    return max(1, round(height * px_per_m)), max(1, round(width * px_per_m))


def footprint(stroke: Stroke, canvas_size: tuple[float, float], shape: tuple[int, int]
              ) -> tuple[slice, slice, np.ndarray]:
    """The stroke's footprint on the grid: (row slice, column slice, boolean mask there)."""
    width, height = canvas_size
    rows, cols = shape
    dx, dy = width / cols, height / rows
    pts, radii = stroke.centreline(min(dx, dy) / 8)
    lo = (pts - radii[:, None]).min(axis=0)
    hi = (pts + radii[:, None]).max(axis=0)
    j0, j1 = max(0, int(np.ceil(lo[0] / dx - 0.5))), min(cols, int(np.floor(hi[0] / dx - 0.5)) + 1)
    i0 = max(0, int(np.ceil((height - hi[1]) / dy - 0.5)))
    i1 = min(rows, int(np.floor((height - lo[1]) / dy - 0.5)) + 1)
    if j1 <= j0 or i1 <= i0:
        return slice(0, 0), slice(0, 0), np.zeros((0, 0), dtype=bool)
    x = (np.arange(j0, j1) + 0.5) * dx
    y = height - (np.arange(i0, i1) + 0.5) * dy
    segs = _Segments(pts, radii)
    if x.size * y.size <= _EXACT_MAX:
        f = segs.distance(np.tile(x, len(y)), np.repeat(y, len(x)))
        return slice(i0, i1), slice(j0, j1), f.reshape(len(y), len(x)) <= 0.0
    # Distance minus radius is 1-Lipschitz in the point, so a block whose centre is farther
    # than its half diagonal from the footprint's edge is wholly in or out; only the blocks
    # on the edge are tested pixel by pixel. The result is the same as testing every pixel.
    b = _BLOCK
    xb = (np.arange(j0, j1, b) + b / 2) * dx
    yb = height - (np.arange(i0, i1, b) + b / 2) * dy
    half_diagonal = 0.5 * b * np.hypot(dx, dy) * (1 + 1e-9)
    f = segs.distance(np.tile(xb, len(yb)), np.repeat(yb, len(xb))).reshape(len(yb), len(xb))
    window = (i1 - i0, j1 - j0)
    mask = _upsample(f < -half_diagonal, b, window)
    edge_i, edge_j = np.nonzero(_upsample(np.abs(f) <= half_diagonal, b, window))
    mask[edge_i, edge_j] = segs.distance(x[edge_j], y[edge_i]) <= 0.0
    return slice(i0, i1), slice(j0, j1), mask


def _upsample(blocks: np.ndarray, b: int, shape: tuple[int, int]) -> np.ndarray:
    return np.repeat(np.repeat(blocks, b, 0), b, 1)[:shape[0], :shape[1]]


class _Segments:
    """A polyline with linearly varying radius, for the distance test of the module docstring.

    Along a segment of length L with radius slope k = (rb - ra) / L, the minimum over the arc
    position s of sqrt((t - s)^2 + h^2) - ra - k s (t, h: the point's along and across
    coordinates) is at s* = t + k h / sqrt(1 - k^2) when |k| < 1; the function is convex in
    s, so s* clamped to [0, L] gives the minimum over the segment. When |k| >= 1 one end disc
    holds the other and the minimum is at the larger end.
    """

    def __init__(self, pts: np.ndarray, radii: np.ndarray):
        d = pts[1:] - pts[:-1]
        ra, rb = radii[:-1, None], radii[1:, None]
        length = np.sqrt((d * d).sum(axis=1))[:, None]
        point = length <= 0  # a zero-length segment is a disc of the larger radius
        safe = np.where(point, 1.0, length)
        k = np.where(point, 0.0, (rb - ra) / safe)
        self.steep = np.abs(k) >= 1
        self.ax, self.ay = pts[:-1, 0, None], pts[:-1, 1, None]
        self.ux, self.uy = d[:, 0, None] / safe, d[:, 1, None] / safe
        self.length = length
        self.ra = np.where(point, np.maximum(ra, rb), ra)
        self.k = k
        self.slope = np.where(self.steep, 0.0, k / np.sqrt(np.maximum(1 - k * k, 1e-300)))
        self.fixed = np.where(k > 0, length, 0.0)  # the minimiser's position when steep
        self.any_steep = bool(self.steep.any())

    def distance(self, px: np.ndarray, py: np.ndarray) -> np.ndarray:
        """min over the polyline of |p - c(s)| - r(s) at each point (px[i], py[i])."""
        out = np.full(px.shape, np.inf)
        n_seg = len(self.length)
        step = max(1, _CHUNK // max(1, px.size))
        for k0 in range(0, n_seg, step):
            sl = slice(k0, k0 + step)
            qx, qy = px[None, :] - self.ax[sl], py[None, :] - self.ay[sl]
            t = qx * self.ux[sl] + qy * self.uy[sl]
            h = np.sqrt(np.maximum(qx * qx + qy * qy - t * t, 0.0))
            s = np.clip(t + self.slope[sl] * h, 0.0, self.length[sl])
            if self.any_steep:
                s = np.where(self.steep[sl], self.fixed[sl], s)
            f = np.sqrt((t - s) ** 2 + h * h) - self.ra[sl] - self.k[sl] * s
            np.minimum(out, f.min(axis=0), out=out)
        return out


def rasterize(strokes: Sequence[Stroke], canvas_size: tuple[float, float],
              px_per_m: float | None = None, shape: tuple[int, int] | None = None,
              background: float = 1.0) -> np.ndarray:
    """Grey image (rows, cols), row 0 = top of the canvas, of the strokes painted in order.

    Give the resolution as `px_per_m` (e.g. 1000 for 1 mm pixels) or an exact `shape`.
    """
    if (px_per_m is None) == (shape is None):
        raise ValueError("give exactly one of px_per_m and shape")
    shape = grid_shape(canvas_size, px_per_m) if shape is None else tuple(shape)
    image = np.full(shape, float(background))
    for s in strokes:
        rs, cs, mask = footprint(s, canvas_size, shape)
        image[rs, cs][mask] = s.grey
    return image


def write_png(path, image: np.ndarray) -> None:
    """Write a grey image (0 = black .. 1 = white) as an 8-bit PNG, atomically."""
    import cv2

    ok, data = cv2.imencode(".png", np.round(np.clip(image, 0.0, 1.0) * 255).astype(np.uint8))
    if not ok:
        raise ValueError(f"{path}: could not encode the image as PNG")
    write_bytes(path, data.tobytes())


def render_png(path, strokes: Sequence[Stroke], canvas_size: tuple[float, float],
               px_per_m: float | None = None, shape: tuple[int, int] | None = None,
               background: float = 1.0) -> np.ndarray:
    """Rasterise the strokes (see `rasterize`), write the picture as a PNG, return it."""
    image = rasterize(strokes, canvas_size, px_per_m=px_per_m, shape=shape,
                      background=background)
    write_png(path, image)
    return image
