"""From a stroke image (scanned or generated) to a stroke the planner can paint.

The image is enlarged (bilinear) so that the ink boundary, thresholded half-way between
paper and ink, is found to a fraction of a pixel; the ink mask keeps the largest blob
(after closing the gaps of dry-brush streaks and filling small holes). Its skeleton gives
the centreline and the distance transform the radius along it. The longest path through the
skeleton graph is the stroke (spurs drop out); at each end, where the skeleton forks into
the corners of a flat-brush end, the path is cut back by the local radius and extended
straight to where a round brush of that radius just reaches the ink's edge. The path is
then simplified (Douglas-Peucker in (position, radius), so radius changes keep their
vertices) and turned so the end whose third of the footprint holds more ink comes first:
a brush lays most paint where it lands and runs dry towards the end.

Image pixels are (row, col) with pixel centres at integers; the canvas gets image columns as
+x and image rows as -y (planner.strokes.stroke' convention), so a stroke is not mirrored.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra
from skimage.morphology import remove_small_holes, skeletonize

from common.errors import UserError
from learn.sheet_grid import CELL_INCHES
from planner.strokes.stroke import POLYLINE, Stroke

INCH = 0.0254  # m
CELL_M = CELL_INCHES * INCH  # a frame's height is one 2 in cell of the artist's sheets


class NoStrokeError(UserError, ValueError):
    """The image holds no ink that can be traced as a stroke."""


@dataclass(frozen=True)
class Trace:
    """A traced stroke in image pixels."""

    points: np.ndarray  # (N, 2) row, col of the centreline vertices, start first
    radii: np.ndarray  # (N,) px
    ink_kept: float  # fraction of the image's ink pixels inside the traced blob

    @property
    def length(self) -> float:
        return float(np.sum(np.linalg.norm(np.diff(self.points, axis=0), axis=1)))

    @property
    def width(self) -> float:
        """Median painted width (2 x radius), px."""
        return 2.0 * float(np.median(self.radii))


def cell_pixel_size(shape: tuple[int, int], cell: float = CELL_M) -> float:
    """Metres per pixel of an artist-convention image: its height is one `cell` (2 in)."""
    return cell / shape[0]


def ink_mask(img: np.ndarray, upsample: int = 8, min_contrast: float = 0.25):
    """(mask, kept): the largest ink blob as a boolean mask on a grid `upsample` times finer
    than `img`, and the fraction of the image's ink pixels it holds."""
    img = np.asarray(img, dtype=np.float64)
    if img.ndim != 2 or min(img.shape) < 2 or not np.all(np.isfinite(img)):
        raise ValueError(f"expected a finite grey image (H, W), got shape {img.shape}")
    paper, ink = np.percentile(img, 90), np.percentile(img, 1)
    if paper - ink < min_contrast:
        raise NoStrokeError(f"no ink: the darkest pixels ({ink:.2f}) are barely darker than "
                            f"the paper ({paper:.2f})")
    big = cv2.resize(img.astype(np.float32), (img.shape[1] * upsample, img.shape[0] * upsample),
                     interpolation=cv2.INTER_LINEAR)
    # Padded with paper while closing, so that the frame does not act as ink.
    raw = np.pad(big < (paper + ink) / 2, upsample, constant_values=False)
    mask = cv2.morphologyEx(raw.astype(np.uint8), cv2.MORPH_CLOSE,
                            cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (upsample + 1,) * 2))
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    if n < 2:
        raise NoStrokeError("no ink blob found")
    blob = labels == 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    blob = remove_small_holes(blob, max_size=4 * upsample ** 2)
    kept = np.count_nonzero(blob & raw) / max(np.count_nonzero(raw), 1)
    return blob[upsample:-upsample, upsample:-upsample], kept


def trace_stroke(img: np.ndarray, upsample: int = 8, tolerance: float = 0.2) -> Trace:
    """The centreline and radius profile of the stroke in `img` (1 = paper), in image pixels;
    `tolerance` (px) is the simplification's allowed deviation in position and radius."""
    f = upsample
    mask, kept = ink_mask(img, f)
    padded = np.pad(mask, 1).astype(np.uint8)  # distances to the frame count as edges
    dist = cv2.distanceTransform(padded, cv2.DIST_L2, cv2.DIST_MASK_PRECISE)[1:-1, 1:-1]
    path = _longest_path(skeletonize(mask))
    if len(path) < 2:
        raise NoStrokeError("the ink blob is too small to have a centreline")
    pts = _smooth(path.astype(float), f)
    # Distances run between pixel centres; the ink edge lies half a pixel further out.
    radii = np.maximum(dist[path[:, 0], path[:, 1]] - 0.5, 0.5)
    radii = _smooth(radii[:, None], f)[:, 0]
    pts, radii = _fit_end(pts, radii, mask)
    pts, radii = _fit_end(pts[::-1], radii[::-1], mask)
    pts = (pts - (f - 1) / 2) / f  # back to image pixels
    radii = radii / f
    keep = _douglas_peucker(np.column_stack([pts, radii]), tolerance)
    pts, radii = pts[keep], radii[keep]
    first, last = _ink_along(img, pts, radii)
    if last > first:
        pts, radii = pts[::-1], radii[::-1]
    return Trace(pts, radii, kept)


def image_to_stroke(img: np.ndarray, *, length: float | None = None, pixel_size: float | None = None,
                    angle: float | None = None, centre=(0.0, 0.0), radius: float | None = None,
                    grey: float = 0.0, source: str = "", index: int = -1,
                    upsample: int = 8, tolerance: float = 0.2) -> Stroke:
    """A polyline Stroke (metres, canvas frame) traced from a stroke image.

    Scale: `length` (m) sets the centreline length, else `pixel_size` (m per px), else the
    image's own scale (its height is one 2 in cell, `cell_pixel_size`). `angle` (rad, from +x
    towards +y) turns the stroke so its start-to-end chord points that way (default: as
    drawn). The chord's midpoint goes to `centre` (m). `radius` (m) rescales the radii so
    their median is that, keeping the profile."""
    if length is not None and pixel_size is not None:
        raise ValueError("give either length or pixel_size, not both")
    if length is not None and length <= 0:
        raise ValueError(f"stroke length must be > 0, got {length}")
    t = trace_stroke(img, upsample, tolerance)
    p = np.column_stack([t.points[:, 1], -t.points[:, 0]])  # col -> +x, row -> -y
    if length is not None:
        scale = length / t.length
    else:
        scale = pixel_size if pixel_size is not None else cell_pixel_size(np.shape(img))
    p = p * scale
    radii = t.radii * scale
    mid = (p[0] + p[-1]) / 2
    if angle is not None:
        chord = p[-1] - p[0]
        turn = angle - np.arctan2(chord[1], chord[0])
        c, s = np.cos(turn), np.sin(turn)
        p = (p - mid) @ np.array([[c, s], [-s, c]]) + mid
    p = p - mid + np.asarray(centre, dtype=float)
    if radius is not None:
        radii = radii * (radius / np.median(radii))
    return Stroke(POLYLINE, p, radii, grey, source, index)


def _longest_path(skeleton: np.ndarray) -> np.ndarray:
    """(row, col) pixels of the longest shortest path through an 8-connected skeleton."""
    rc = np.argwhere(skeleton)
    if len(rc) < 2:
        return rc
    idx = -np.ones(skeleton.shape, np.int64)
    idx[rc[:, 0], rc[:, 1]] = np.arange(len(rc))
    padded = np.pad(idx, 1, constant_values=-1)
    src, dst, w = [], [], []
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        nb = padded[rc[:, 0] + 1 + dr, rc[:, 1] + 1 + dc]
        ok = nb >= 0
        src.append(np.arange(len(rc))[ok])
        dst.append(nb[ok])
        w.append(np.full(ok.sum(), np.hypot(dr, dc)))
    g = coo_matrix((np.concatenate(w), (np.concatenate(src), np.concatenate(dst))),
                   shape=(len(rc), len(rc))).tocsr()
    d0 = dijkstra(g, directed=False, indices=0)
    a = int(np.argmax(np.where(np.isfinite(d0), d0, -1)))
    da, pred = dijkstra(g, directed=False, indices=a, return_predecessors=True)
    node = int(np.argmax(np.where(np.isfinite(da), da, -1)))
    path = [node]
    while pred[node] >= 0:
        node = int(pred[node])
        path.append(node)
    return rc[path[::-1]]


def _smooth(values: np.ndarray, window: int) -> np.ndarray:
    """Moving average along a path (ends kept), to take the pixel staircase out."""
    if len(values) < 3 or window < 2:
        return values
    k = min(window, len(values) - 1 if len(values) % 2 == 0 else len(values))
    k = k if k % 2 == 1 else k - 1
    padded = np.pad(values, ((k // 2, k // 2), (0, 0)), mode="reflect", reflect_type="odd")
    kernel = np.ones(k) / k
    return np.column_stack([np.convolve(padded[:, j], kernel, mode="valid")
                            for j in range(values.shape[1])])


def _fit_end(pts: np.ndarray, radii: np.ndarray, mask: np.ndarray):
    """Cut the path's end back by the local radius (where the skeleton turns off into the
    corners of a square end or into ragged bristles), then extend it straight until a disc
    of that radius touches the ink's edge. Works on the last end; call again reversed for
    the first."""
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    from_end = s[-1] - s
    inner = np.flatnonzero(from_end >= radii)
    if len(inner) < 2:
        return pts, radii
    k = inner[-1]
    back = np.flatnonzero(s <= s[k] - max(radii[k], 2.0))
    j = back[-1] if len(back) else 0
    direction = pts[k] - pts[j]
    norm = np.linalg.norm(direction)
    if norm == 0:
        return pts, radii
    direction /= norm
    steps = np.arange(0.0, 4 * radii[k] + 4 * mask.shape[0], 0.5)
    ray = pts[k] + steps[:, None] * direction
    r, c = np.round(ray).astype(int).T
    inside = (r >= 0) & (r < mask.shape[0]) & (c >= 0) & (c < mask.shape[1])
    inside[inside] &= mask[r[inside], c[inside]]
    exit_at = steps[np.argmin(inside)] if not inside.all() else steps[-1]
    reach = exit_at - radii[k]
    if reach <= 0:
        return pts[:k + 1], radii[:k + 1]
    return np.vstack([pts[:k + 1], pts[k] + reach * direction]), np.append(radii[:k + 1], radii[k])


def _douglas_peucker(points: np.ndarray, tolerance: float) -> np.ndarray:
    """Indices of the vertices Douglas-Peucker keeps (distance in all columns of `points`)."""
    keep = np.zeros(len(points), bool)
    keep[[0, -1]] = True
    stack = [(0, len(points) - 1)]
    while stack:
        a, b = stack.pop()
        if b - a < 2:
            continue
        seg = points[b] - points[a]
        rel = points[a + 1:b] - points[a]
        t = np.clip(rel @ seg / max(seg @ seg, 1e-12), 0.0, 1.0)
        d = np.linalg.norm(rel - t[:, None] * seg, axis=1)
        i = int(np.argmax(d))
        if d[i] > tolerance:
            keep[a + 1 + i] = True
            stack += [(a, a + 1 + i), (a + 1 + i, b)]
    return np.flatnonzero(keep)


def _ink_along(img: np.ndarray, pts: np.ndarray, radii: np.ndarray) -> tuple[float, float]:
    """Mean ink (1 - grey) over the footprint's first and last thirds (by arc length)."""
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    t = np.linspace(0.0, s[-1], max(2, int(4 * s[-1]) + 1))
    dense = np.column_stack([np.interp(t, s, pts[:, 0]), np.interp(t, s, pts[:, 1])])
    r = np.interp(t, s, radii)
    pix = np.indices(np.shape(img)).reshape(2, -1).T
    d = np.linalg.norm(pix[:, None, :] - dense[None], axis=2)
    near = np.argmin(d, axis=1)
    inside = d[np.arange(len(pix)), near] <= r[near] + 0.5
    ink = 1.0 - np.asarray(img, dtype=float).ravel()
    first = inside & (t[near] < s[-1] / 3)
    last = inside & (t[near] > 2 * s[-1] / 3)
    return (float(ink[first].mean()) if first.any() else 0.0,
            float(ink[last].mean()) if last.any() else 0.0)
