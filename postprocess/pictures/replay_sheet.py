"""Pictures of replayed human brush motions: the mark a recorded motion leaves on the paper.

A recorded motion (`BrushMotion`) says where the tip went and how the brush was held, not
what it painted; these pictures show what bristle's brush would paint replaying it, on a
whole sheet of grid cells (to compare with the artist's scanned sheet) and for each stroke
alone (a catalogue entry), so a wrong axis convention or a bad recording is seen at once.

Footprint model. At a frame with press d = -p_z > 0 (the tip below the paper plane) the
bristles in contact form a patch on the paper. Its base is centred at the tip: for a flat
brush a rectangle f W x f T, W = `brush.width` along the width direction u (tool x projected
onto the paper and normalised; tool y's projection turned by 90 deg where tool x stands
vertical) and T = `brush.thickness` across it; for a round brush a disc of diameter f W (a
32-gon); f = `cell.brush.press_factor(brush, d)`. Tool z points out of the brush toward the
paper, so the handle lies along -z: the straight bristle axis crosses the paper plane
d tan(tilt) from the tip on the handle's side, and the pressed bristles bend to lie along
the paper over that span. The patch is therefore the convex hull of the base and the base
moved by trail = min(d tan(tilt), `brush.length`) along h = -(horizontal part of tool z),
normalised (a rectangle f W x (f T + trail) when the brush leans across its face, a
stadium for a round brush). Between consecutive frames both in contact the convex hull of
their two patches is filled, so sparse frames of a fast stroke still paint one mark. Paint
is black (0) on white (1), opaque, antialiased (4 x 4 supersampled: a pixel's grey is the
fraction of it covered, to 1/4 px); the cells' grid lines are a faint grey below it.

Pixels (as `planner.strokes.raster`): an image of `rows` rows whose lower-left corner is the
canvas point `origin` covers pixel (i, j) = [j, j + 1) x [i, i + 1) in continuous
(column, row) coordinates, col = (x - origin_x) px_per_m, row = rows - (y - origin_y)
px_per_m: row 0 is the top (canvas y up) and pixel (i, j) has its centre at (j + .5, i + .5).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Sequence

import numpy as np

from cell.brush import press_factor
from cell.layout import BrushSpec
from planner.brush_motions.motion import BrushMotion
from planner.brush_motions.sheet import CELL_2IN, Grid
from planner.strokes.raster import grid_shape, write_png

SHEET_PX_PER_M = 2000  # 0.5 mm pixels
STROKE_PX_PER_M = 4000  # 0.25 mm pixels
GRID_GREY = 0.8
_ROUND_SIDES = 32  # the round brush's disc as a regular polygon
_SUPERSAMPLE = 4  # polygons are filled on a grid this much finer, then averaged down
_SHIFT = 4  # fixed-point bits of the polygon vertices given to OpenCV (1/16 fine pixel)
_EPS = 1e-12

Placed = tuple[BrushMotion, Sequence[float]]  # a motion and its cell centre (x, y), m


def canvas_to_pixel(xy, origin: Sequence[float], px_per_m: float, rows: int) -> np.ndarray:
    """(N, 2) continuous (column, row) pixel coordinates of canvas points `xy` (N, 2), m, on
    an image of `rows` rows whose lower-left corner is canvas point `origin` (module notes)."""
    xy = np.asarray(xy, dtype=float)
    col = (xy[..., 0] - origin[0]) * px_per_m
    row = rows - (xy[..., 1] - origin[1]) * px_per_m
    return np.stack([col, row], axis=-1)


def _patches(motion: BrushMotion, brush: BrushSpec, centre: Sequence[float]
             ) -> tuple[np.ndarray, np.ndarray]:
    """(contact frames' indices (C,), their patches' points (C, K, 2) in the canvas, m):
    each patch is the convex hull of its K points (module notes)."""
    press = -motion.p[:, 2]
    k = np.flatnonzero(press > 0.0)
    d, R = press[k], motion.R[k]
    tip = motion.p[k, :2] + np.asarray(centre, dtype=float)
    f = press_factor(brush, d)
    u = R[:, :2, 0]
    across_y = np.stack([R[:, 1, 1], -R[:, 0, 1]], axis=1)  # tool y's projection turned
    u = np.where((np.linalg.norm(u, axis=1) < 1e-9)[:, None], across_y, u)  # tool x vertical
    u /= np.linalg.norm(u, axis=1)[:, None]
    v = np.stack([-u[:, 1], u[:, 0]], axis=1)
    if brush.kind == "round":
        a = 2 * np.pi * np.arange(_ROUND_SIDES) / _ROUND_SIDES
        r = 0.5 * f[:, None, None] * brush.width
        base = r * (np.cos(a)[None, :, None] * u[:, None] + np.sin(a)[None, :, None] * v[:, None])
    else:
        su = np.array([-1.0, 1.0, 1.0, -1.0])[None, :, None] * 0.5 * brush.width
        sv = np.array([-1.0, -1.0, 1.0, 1.0])[None, :, None] * 0.5 * brush.thickness
        base = f[:, None, None] * (su * u[:, None] + sv * v[:, None])
    axis = R[:, :, 2]
    horizontal = np.linalg.norm(axis[:, :2], axis=1)
    down = -axis[:, 2]
    tan = np.divide(horizontal, down, out=np.full_like(down, np.inf), where=down > _EPS)
    trail = np.minimum(d * tan, brush.length)
    h = -axis[:, :2] / np.maximum(horizontal, _EPS)[:, None]
    shift = (trail * (horizontal > _EPS))[:, None] * h
    points = tip[:, None] + np.concatenate([base, base + shift[:, None]], axis=1)
    return k, points


def footprint_polygons(motion: BrushMotion, brush: BrushSpec,
                       centre: Sequence[float] = (0.0, 0.0)) -> list[np.ndarray]:
    """Each contact frame's patch as a convex (K, 2) polygon (counter-clockwise) in the
    canvas frame, m, the motion's positions taken relative to cell centre `centre`."""
    import cv2

    # OpenCV's hull is counter-clockwise with y up (its documented convention)
    return [pts[cv2.convexHull((pts - pts[0]).astype(np.float32), returnPoints=False)[:, 0]]
            for pts in _patches(motion, brush, centre)[1]]


def draw_footprints(image: np.ndarray, placed: Sequence[Placed], brush: BrushSpec,
                    origin: Sequence[float], px_per_m: float,
                    greys: Sequence[float] | None = None) -> np.ndarray:
    """Paint the footprints of every (motion, cell centre) of `placed` into the grey `image`
    (rows, cols) in place and return it; its lower-left corner is the canvas point `origin`
    (m), `px_per_m` its scale (the mapping of `canvas_to_pixel`). Black paint, or with
    `greys` each motion in its own grey, opaque, in order (the later one on top)."""
    if greys is None:
        np.minimum(image, 1.0 - _coverage(image.shape, placed, brush, origin, px_per_m),
                   out=image)
        return image
    for one, grey in zip(placed, greys):
        cover = _coverage(image.shape, [one], brush, origin, px_per_m)
        image *= 1.0 - cover
        image += grey * cover
    return image


def _coverage(shape: tuple[int, int], placed: Sequence[Placed], brush: BrushSpec,
              origin: Sequence[float], px_per_m: float) -> np.ndarray:
    """(rows, cols) fraction of each pixel the footprints cover."""
    import cv2

    rows, cols = shape
    ink = np.zeros((rows * _SUPERSAMPLE, cols * _SUPERSAMPLE), dtype=np.uint8)
    scale = _SUPERSAMPLE << _SHIFT
    for motion, centre in placed:
        k, points = _patches(motion, brush, centre)
        if not len(k):
            continue
        # OpenCV puts a pixel's centre at integer coordinates: half a (fine) pixel off ours
        px = np.round((canvas_to_pixel(points, origin, px_per_m, rows) - 0.5 / _SUPERSAMPLE)
                      * scale).astype(np.int32)
        joined = np.append(np.diff(k) == 1, False)  # the next frame is in contact too
        for c in range(len(k)):
            pts = np.concatenate([px[c], px[c + 1]]) if joined[c] else px[c]
            cv2.fillConvexPoly(ink, cv2.convexHull(pts), 255, cv2.LINE_8, _SHIFT)
    return cv2.resize(ink, (cols, rows), interpolation=cv2.INTER_AREA) / 255.0


def _grid_lines(image: np.ndarray, origin: Sequence[float], px_per_m: float,
                grid_origin: Sequence[float], cell_size: float, columns: int, rows: int) -> None:
    """Draw the borders of the columns x rows cells of `cell_size` from `grid_origin` as 1 px
    lines of GRID_GREY into `image` (lower-left corner at canvas point `origin`) in place."""
    height, width = image.shape
    corners = np.asarray(grid_origin, dtype=float) + cell_size * np.column_stack(
        [np.arange(max(columns, rows) + 1)] * 2)
    # a border on a pixel edge takes the pixel after it (1e-6 px: round-off on an exact edge)
    px = np.floor(canvas_to_pixel(corners, origin, px_per_m, height) + 1e-6).astype(int)
    cols = np.clip(px[:columns + 1, 0], 0, width - 1)
    rws = np.clip(px[:rows + 1, 1], 0, height - 1)
    span_rows = slice(rws.min(), rws.max() + 1)
    span_cols = slice(cols.min(), cols.max() + 1)
    image[span_rows, cols] = np.minimum(image[span_rows, cols], GRID_GREY)
    image[rws, span_cols] = np.minimum(image[rws, span_cols], GRID_GREY)


def sheet_image(placed: Sequence[Placed], canvas_size: tuple[float, float], brush: BrushSpec,
                grid: Grid, px_per_m: float = SHEET_PX_PER_M) -> np.ndarray:
    """Grey image of one canvas of `canvas_size` (width, height), m: the `grid` of cells (its
    origin in the canvas frame) in faint lines, then every placed motion's footprint."""
    image = np.ones(grid_shape(canvas_size, px_per_m))
    _grid_lines(image, (0.0, 0.0), px_per_m, grid.origin, grid.cell, grid.columns, grid.rows)
    return draw_footprints(image, placed, brush, (0.0, 0.0), px_per_m)


def stroke_image(motion: BrushMotion, brush: BrushSpec, cell_size: float = CELL_2IN,
                 px_per_m: float = STROKE_PX_PER_M, margin: float = 0.0) -> np.ndarray:
    """Grey image of one motion alone: its cell, a `cell_size` square with the motion's
    centre in the middle, grown by `margin` (m) on every side (the cell's border then drawn
    faintly); ink beyond the window is cut off."""
    side = cell_size + 2 * margin
    image = np.ones(grid_shape((side, side), px_per_m))
    origin = (-0.5 * side, -0.5 * side)
    if margin > 0:
        corner = (-0.5 * cell_size, -0.5 * cell_size)
        _grid_lines(image, origin, px_per_m, corner, cell_size, 1, 1)
    return draw_footprints(image, [(motion, (0.0, 0.0))], brush, origin, px_per_m)


def write_sheet_previews(directory: str | os.PathLike, sheets: Sequence[Sequence[Placed]],
                         canvas_size: tuple[float, float], brush: BrushSpec, grid: Grid,
                         px_per_m: float = SHEET_PX_PER_M) -> list[Path]:
    """Write each canvas's `sheet_image` as `sheet_01.png`, `sheet_02.png`, ... in
    `directory`. Returns the paths written."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    paths = []
    for k, placed in enumerate(sheets, start=1):
        path = directory / f"sheet_{k:02d}.png"
        write_png(path, sheet_image(placed, canvas_size, brush, grid, px_per_m))
        paths.append(path)
    return paths


def write_stroke_images(directory: str | os.PathLike, motions: Sequence[BrushMotion],
                        brush: BrushSpec, cell_size: float = CELL_2IN,
                        numbers: Sequence[int] | None = None,
                        px_per_m: float = STROKE_PX_PER_M, margin: float = 0.0) -> list[Path]:
    """Write each motion's `stroke_image` as `stroke_0001.png`, ... (numbered by `numbers`,
    default 1.. in input order) in `directory`. Returns the paths written."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    numbers = range(1, len(motions) + 1) if numbers is None else numbers
    paths = []
    for number, motion in zip(numbers, motions):
        path = directory / f"stroke_{number:04d}.png"
        write_png(path, stroke_image(motion, brush, cell_size, px_per_m, margin))
        paths.append(path)
    return paths


def painted_image(ops, canvas_size: tuple[float, float], brush: BrushSpec,
                  px_per_m: float = SHEET_PX_PER_M) -> np.ndarray:
    """Grey image of a plan's painting in its order: a Paint's stroke as planned (its
    centreline footprint, `planner.strokes.raster`), a HandPaint's footprints (the model
    above) in the stroke's grey, each opaque over what was painted before."""
    from planner.ordering.operations import HandPaint, Paint
    from planner.strokes.raster import footprint

    shape = grid_shape(canvas_size, px_per_m)
    image = np.ones(shape)
    for op in ops:
        if isinstance(op, Paint):
            rs, cs, mask = footprint(op.stroke, canvas_size, shape)
            image[rs, cs][mask] = op.stroke.grey
        elif isinstance(op, HandPaint):
            draw_footprints(image, [(op.motion, (0.0, 0.0))], brush, (0.0, 0.0), px_per_m,
                            [op.paint.stroke.grey])
    return image
