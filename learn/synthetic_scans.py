"""Synthetic brush strokes and scanned stroke sheets with known answers.

Tests must not depend on the artist's data alone, so this module draws look-alikes whose
geometry is known exactly: a stroke is a quadratic Bezier centreline with a linear radius
profile, painted either as a solid band with round caps (the truth for centreline tracing)
or as a bundle of bristle tracks that run dry at different points (the ragged, streaky
strokes of the scans). A sheet is a grid of 2 in cells with printed indices, scale bars and
a hand-written name, unevenly lit, skewed, noisy and JPEG-compressed like a scan.

Points are (row, col) in pixels with pixel centres at integer coordinates (OpenCV's
convention), images are float in [0, 1] with 1 = white paper, 0 = full ink.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

_SHIFT = 4  # OpenCV sub-pixel drawing: coordinates carry 4 fractional bits


def bezier_centreline(p0, p1, p2, r0: float, r1: float, n: int = 200):
    """Dense points (n, 2) and radii (n,) along a quadratic Bezier, radius linear in t."""
    t = np.linspace(0.0, 1.0, n)[:, None]
    p0, p1, p2 = (np.asarray(p, dtype=float) for p in (p0, p1, p2))
    points = (1 - t) ** 2 * p0 + 2 * (1 - t) * t * p1 + t ** 2 * p2
    return points, r0 + (r1 - r0) * t[:, 0]


def random_centreline(rng: np.random.Generator, frame: tuple[int, int], *,
                      length=(0.45, 0.8), radius=(0.06, 0.12), bend: float = 0.25,
                      margin: float = 0.04, n: int = 200):
    """A random stroke (points, radii) in any orientation whose footprint fits `frame` =
    (height, width) px with `margin` (a fraction of the shorter side) to spare."""
    h, w = frame
    side = min(h, w)
    for _ in range(1000):
        r = rng.uniform(*radius) * side
        r0, r1 = r * rng.uniform(0.75, 1.25, size=2)
        span = rng.uniform(*length) * (side if rng.random() < 0.5 else max(h, w))
        theta = rng.uniform(0.0, 2 * np.pi)
        d = 0.5 * span * np.array([np.sin(theta), np.cos(theta)])
        centre = np.array([h, w]) / 2 + rng.uniform(-0.15, 0.15, size=2) * side
        normal = np.array([d[1], -d[0]])
        p1 = centre + 2 * rng.uniform(-bend, bend) * normal
        points, radii = bezier_centreline(centre - d, p1, centre + d, r0, r1, n)
        lo = (points - radii[:, None]).min(axis=0)
        hi = (points + radii[:, None]).max(axis=0)
        if np.all(lo >= margin * side - 0.5) and np.all(hi <= np.array([h, w]) - 0.5 - margin * side):
            return points, radii
    raise ValueError(f"no stroke of the requested size fits a {h}x{w} frame")


def _fixed(points_rc: np.ndarray, supersample: int) -> np.ndarray:
    """(row, col) points -> OpenCV fixed-point (x, y) on a `supersample`x finer raster."""
    xy = points_rc[:, ::-1] * supersample + (supersample - 1) / 2
    return np.round(xy * (1 << _SHIFT)).astype(np.int32)


def _coverage(canvas: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    return cv2.resize(canvas, (shape[1], shape[0]), interpolation=cv2.INTER_AREA) / 255.0


def render_band(points: np.ndarray, radii: np.ndarray, shape: tuple[int, int],
                supersample: int = 8) -> np.ndarray:
    """Solid stroke: the union of discs along the centreline (round caps), anti-aliased by
    area coverage on a `supersample`x finer raster."""
    f = supersample
    canvas = np.zeros((shape[0] * f, shape[1] * f), np.uint8)
    # Discs no further apart than a tenth of a pixel leave no scallops at this resolution.
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    s_dense = np.linspace(0.0, s[-1], max(2, int(s[-1] * 10) + 1))
    dense = np.stack([np.interp(s_dense, s, points[:, k]) for k in range(2)], axis=1)
    r_dense = np.interp(s_dense, s, radii)
    for c, r in zip(_fixed(dense, f), np.round(r_dense * f * (1 << _SHIFT)).astype(int)):
        cv2.circle(canvas, (int(c[0]), int(c[1])), int(r), 255, -1, cv2.LINE_8, _SHIFT)
    return 1.0 - _coverage(canvas, shape)


def render_brush(points: np.ndarray, radii: np.ndarray, shape: tuple[int, int],
                 rng: np.random.Generator, dry: float = 0.5, supersample: int = 4) -> np.ndarray:
    """Brush-like stroke: overlapping bristle tracks across the width; with `dry` > 0 the
    tracks run out of paint at different points, leaving a streaky tail."""
    f = supersample
    canvas = np.zeros((shape[0] * f, shape[1] * f), np.uint8)
    tangent = np.gradient(points, axis=0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.stack([tangent[:, 1], -tangent[:, 0]], axis=1)
    width_px = 2 * float(radii.mean()) * f
    n_bristles = int(np.clip(width_px / 3, 6, 40))
    spacing = width_px / n_bristles
    thickness = max(1, int(round(1.8 * spacing)))
    edge = 1 - 0.5 * thickness / (radii.mean() * f)  # tracks' outer edges meet the radius
    t = np.linspace(0.0, 1.0, len(points))
    for u in np.linspace(-edge, edge, n_bristles) + rng.normal(0, 0.1 * spacing / f, n_bristles):
        t_end = 1.0 - dry * rng.random() ** 2
        keep = t <= t_end
        if rng.random() < dry:  # a dry skip somewhere in the second half
            gap = rng.uniform(0.4, 0.9)
            keep &= ~((t > gap) & (t < gap + rng.uniform(0.03, 0.12)))
        track = points + u * radii[:, None] * normal
        for run in np.split(np.arange(len(t)), np.flatnonzero(np.diff(keep.astype(int))) + 1):
            if keep[run[0]] and len(run) >= 2:
                cv2.polylines(canvas, [_fixed(track[run], f)], False, 255, thickness,
                              cv2.LINE_AA, _SHIFT)
    return 1.0 - _coverage(canvas, shape)


def synthetic_strokes(n: int, shape: tuple[int, int] = (16, 32), seed: int = 0,
                      dry: float = 0.5, wide_fraction: float = 0.2) -> np.ndarray:
    """`n` brush-stroke images in the artist arrays' convention: a 2 in cell is the central
    H x H square of an H x 2H frame (paper either side); a `wide_fraction` of them are
    2 in x 4 in strokes that use the whole frame."""
    h, w = shape
    rng = np.random.default_rng(seed)
    images = np.ones((n, h, w))
    for i in range(n):
        wide = rng.random() < wide_fraction
        frame = (h, w) if wide else (h, h)
        pts, radii = random_centreline(rng, frame)
        left = 0 if wide else (w - h) // 2
        images[i, :, left:left + frame[1]] = render_brush(pts, radii, frame, rng, dry)
    return images


@dataclass(frozen=True)
class SyntheticSheet:
    """A scanned-looking sheet and what extraction should recover from it."""

    image: np.ndarray  # (H, W) uint8 grey scan
    dpi: float
    groups: tuple[tuple[int, int, int, int], ...]  # (row, col, nrows, ncols) per stroke, in order
    truth: dict  # {(h, w): (N, h, w) float images of the strokes alone, artist convention}


def synthetic_sheet(seed: int = 0, dpi: float = 150.0, grid: tuple[int, int] = (5, 4),
                    merged: tuple[tuple[int, int], ...] = ((3, 1),), crossing: int = 6,
                    skew_deg: float = 0.4, sizes=((16, 32), (32, 64))) -> SyntheticSheet:
    """A data-collection sheet like the artist's: `grid` = (rows, cols) of 2 in cells on a
    letter page, the cells at `merged` (row, col) joined with their right neighbour into
    2 in x 4 in rectangles, stroke number `crossing` (0-based) reaching over its cell's
    border into the next cell, a 2 in scale bar above and below, the page turned by
    `skew_deg` degrees."""
    rng = np.random.default_rng(seed)
    page_h, page_w = int(round(11 * dpi)), int(round(8.5 * dpi))
    cell = 2 * dpi
    x0, y0 = 0.25 * dpi, 0.45 * dpi
    ink = np.zeros((page_h, page_w))
    merged = set(merged)
    groups = []
    for r in range(grid[0]):
        for c in range(grid[1]):
            if (r, c - 1) in merged:
                continue
            groups.append((r, c, 1, 2 if (r, c) in merged else 1))
    truth = {size: np.ones((len(groups), *size)) for size in sizes}
    for k, (r, c, nr, nc) in enumerate(groups):
        h, w = int(round(nr * cell)), int(round(nc * cell))
        top, left = int(round(y0 + r * cell)), int(round(x0 + c * cell))
        m = int(0.2 * dpi)  # room to reach over the border
        index_box = (h - 0.4 * dpi, w - 0.65 * dpi)  # keep clear of the printed index
        for _ in range(1000):
            pts, radii = random_centreline(rng, (h, w), radius=(0.07, 0.11))
            if k == crossing:
                pts = pts + np.array([0.0, w - 0.5 - (pts[:, 1] + radii).max() + 0.12 * dpi])
            far = (pts[:, 0] + radii > index_box[0]) & (pts[:, 1] + radii > index_box[1])
            if not far.any():
                break
        stroke = 1.0 - render_brush(pts + m, radii, (h + 2 * m, w + 2 * m), rng, dry=0.4)
        ink[top - m:top + h + m, left - m:left + w + m] = np.maximum(
            ink[top - m:top + h + m, left - m:left + w + m], stroke)
        for size in sizes:
            u = size[0]
            cov = cv2.resize(stroke[m:m + h, m:m + w], (nc * u, nr * u), interpolation=cv2.INTER_AREA)
            off = (size[1] - nc * u) // 2
            truth[size][k, :, off:off + nc * u] = 1.0 - cov
    _draw_print(ink, groups, grid, merged, dpi, x0, y0)
    light = np.linspace(0.88, 1.0, page_w)[None, :] * np.linspace(1.0, 0.94, page_h)[:, None]
    grey = 0.96 * light * (1 - ink) + 0.07 * ink
    turn = cv2.getRotationMatrix2D((page_w / 2, page_h / 2), skew_deg, 1.0)
    grey = cv2.warpAffine(grey, turn, (page_w, page_h), flags=cv2.INTER_LINEAR,
                          borderMode=cv2.BORDER_REPLICATE)
    grey = np.clip(255 * grey + rng.normal(0, 2.5, grey.shape), 0, 255).astype(np.uint8)
    scan = cv2.imdecode(cv2.imencode(".jpg", grey, [cv2.IMWRITE_JPEG_QUALITY, 88])[1],
                        cv2.IMREAD_GRAYSCALE)
    return SyntheticSheet(scan, dpi, tuple(groups), truth)


def _draw_print(ink, groups, grid, merged, dpi, x0, y0) -> None:
    """Grid lines (none between merged cells), indices, scale bars and a hand-written name."""
    canvas = np.zeros(ink.shape, np.uint8)
    cell, lw = 2 * dpi, max(1, int(round(0.008 * dpi)))

    def line(x_a, y_a, x_b, y_b, thick=lw):
        p = np.round(np.array([[x_a, y_a], [x_b, y_b]]) * (1 << _SHIFT)).astype(int)
        cv2.line(canvas, tuple(p[0]), tuple(p[1]), 255, thick, cv2.LINE_AA, _SHIFT)

    def bar(x_a, x_b, y, thick):  # square ends: the bar's length is its printed length
        p = np.array([[x_a, y - thick / 2], [x_b, y - thick / 2], [x_b, y + thick / 2], [x_a, y + thick / 2]])
        cv2.fillConvexPoly(canvas, np.round(p * (1 << _SHIFT)).astype(np.int32), 255, cv2.LINE_AA, _SHIFT)

    rows, cols = grid
    for r in range(rows + 1):
        for c in range(cols):
            line(x0 + c * cell, y0 + r * cell, x0 + (c + 1) * cell, y0 + r * cell)
    for r in range(rows):
        for c in range(cols + 1):
            if (r, c - 1) not in merged:
                line(x0 + c * cell, y0 + r * cell, x0 + c * cell, y0 + (r + 1) * cell)
    font, scale = cv2.FONT_HERSHEY_SIMPLEX, 0.12 * dpi / 22
    thick = max(1, int(round(0.012 * dpi)))
    for k, (r, c, nr, nc) in enumerate(groups):
        label = f"{k + 1:02d}"
        (tw, _), _ = cv2.getTextSize(label, font, scale, thick)
        org = (int(x0 + (c + nc) * cell - 0.06 * dpi - tw), int(y0 + (r + nr) * cell - 0.05 * dpi))
        cv2.putText(canvas, label, org, font, scale, 255, thick, cv2.LINE_AA)
    centre = x0 + cols * cell / 2
    for y in (y0 - 0.25 * dpi, y0 + rows * cell + 0.25 * dpi):
        bar_h = 0.06 * dpi
        bar(centre - dpi, centre, y, bar_h)
        bar(centre + 0.5 * dpi, centre + dpi, y, bar_h)
        bar(centre - dpi, centre + dpi, y, bar_h / 3)
        for k in range(1, 4):
            line(centre + k * dpi / 8, y, centre + k * dpi / 8, y - bar_h * 0.8)
        cv2.putText(canvas, '2"', (int(centre - 0.05 * dpi), int(y + 0.15 * dpi)), font,
                    scale * 0.7, 255, thick, cv2.LINE_AA)
    cv2.putText(canvas, "110919\\01.csv", (int(x0 + 0.1 * dpi), int(y0 + rows * cell + 0.35 * dpi)),
                cv2.FONT_HERSHEY_SCRIPT_SIMPLEX, 0.3 * dpi / 22, 255, thick, cv2.LINE_AA)
    np.maximum(ink, canvas / 255.0, out=ink)
