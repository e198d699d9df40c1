"""Learning to Paint actor actions -> strokes (Huang et al., ICCV 2019; conventions in DESIGN.md).

A stroke is 13 numbers in [0, 1]: ``x0 y0 x1 y1 x2 y2 z0 z2 w0 w2 c0 c1 c2``.

- x is the image ROW (downward), y the COLUMN. The middle control point is relative:
  ``x1 <- x0 + (x2 - x0) * x1`` (same for y). The reference rasteriser (`stroke_gen.draw`)
  puts a coordinate u at pixel ``u * 255`` of a 256-pixel raster, i.e. at the picture
  fraction ``(255 u + 0.5) / 256`` (pixel centres); we use that, so strokes land where the
  reference draws them.
- Radius: ``(1 + floor(64 z)) / 256`` of the canvas width, linear from z0 to z2.
- w0, w2 (opacity) are dropped: the robot paints opaque.
- c0 c1 c2 follow the input image's channel order, BGR in the reference scripts
  (`cv2.imread`); grey = Rec. 601 luma (0.299 R + 0.587 G + 0.114 B).

File layout (.npy, .csv or .txt): one stroke per row (13 columns), or one actor step per row
(65 columns: the step's 5 strokes side by side, stroke k in columns 13k .. 13k + 12). Rows
are in the order the reference test script computes them:

- ``divide = 1``: every step paints the whole canvas; rows are in painting order.
- ``divide = d > 1``: S steps on the whole canvas, then S steps on the d x d patches. Each
  patch step is d*d consecutive 65-number rows, one per patch, patch index = row block * d +
  column block. The test script halves its ``--max_step`` when it divides, so S =
  max_step // 2; pass the same ``max_step`` as to the script, or leave it out and S is taken
  from the row count (5 S (1 + d^2) strokes). Patch coordinates are local:
  global = (block + local) / d and radius / d. Within a patch step the reference paints
  stroke k of every patch before stroke k + 1; the strokes are returned in that order.

`Stroke.index` is the stroke's position in the file (its 13-number row, 5 per 65-row).
The reference clips a patch's strokes to the patch; a real brush does not, so a wide patch
stroke near a patch edge paints a little over the neighbouring patch.
"""

from __future__ import annotations

import numpy as np

from planner.strokes.readers.arrays import (LUMA_RGB, check_columns, check_unit_range, load_table,
                                    strokes_from_fractions)
from planner.strokes.stroke_file import StrokeFileError, check_stroke_count
from planner.strokes.stroke import Stroke

NAMES = ["x0", "y0", "x1", "y1", "x2", "y2", "z0", "z2", "w0", "w2", "c0", "c1", "c2"]
STROKES_PER_STEP = 5
REFERENCE_RASTER = 256  # px: the raster the reference draws strokes on
CHANNELS = {"bgr": LUMA_RGB[::-1], "rgb": LUMA_RGB}


def read_l2p(path, canvas_size: tuple[float, float], divide: int = 1,
             max_step: int | None = None, channels: str = "bgr") -> list[Stroke]:
    """Strokes (canvas metres, painting order) from a file of Learning to Paint actions."""
    table = load_table(path)
    check_columns(table, {13: "one stroke per row", 65: "one actor step of 5 strokes per row"})
    check_unit_range(table, NAMES)
    actions = table.values.reshape(-1, 13)
    check_stroke_count(table.path, len(actions))
    return actions_to_strokes(actions, canvas_size, divide, max_step, channels,
                              source=str(table.path))


def actions_to_strokes(actions: np.ndarray, canvas_size: tuple[float, float], divide: int = 1,
                       max_step: int | None = None, channels: str = "bgr",
                       source: str = "") -> list[Stroke]:
    """Strokes from an (N, 13) array of actions laid out as described in the module docstring."""
    actions = np.asarray(actions, dtype=float).reshape(-1, 13)
    if channels not in CHANNELS:
        raise ValueError(f"channels {channels!r}: expected one of {sorted(CHANNELS)}")
    if not (isinstance(divide, (int, np.integer)) and divide >= 1):
        raise ValueError(f"divide must be an integer >= 1, got {divide!r}")
    order, patch = _layout(source or "actions", len(actions), int(divide), max_step)
    a = actions[order]
    rows = a[:, [0, 2, 4]].copy()
    cols = a[:, [1, 3, 5]].copy()
    rows[:, 1] = rows[:, 0] + (rows[:, 2] - rows[:, 0]) * rows[:, 1]
    cols[:, 1] = cols[:, 0] + (cols[:, 2] - cols[:, 0]) * cols[:, 1]
    n_px = REFERENCE_RASTER
    rows, cols = ((u * (n_px - 1) + 0.5) / n_px for u in (rows, cols))
    radius = (1 + np.floor(64 * a[:, 6:8])) / n_px
    scale = np.where(patch >= 0, 1.0 / divide, 1.0)[:, None]
    block_row = np.where(patch >= 0, patch // divide, 0)[:, None]
    block_col = np.where(patch >= 0, patch % divide, 0)[:, None]
    rowcol = np.stack([(block_row + rows) * scale, (block_col + cols) * scale], axis=-1)
    grey = np.clip(a[:, 10:13] @ CHANNELS[channels], 0.0, 1.0)
    return strokes_from_fractions(source, rowcol, radius * scale, grey, canvas_size,
                                  index=order)


def _layout(source: str, n: int, divide: int, max_step: int | None
            ) -> tuple[np.ndarray, np.ndarray]:
    """Painting order (file stroke indices) and the patch of each (-1 = whole canvas)."""
    k = STROKES_PER_STEP
    if divide == 1:
        if max_step is not None and n != k * max_step:
            raise StrokeFileError(f"{source}: {n} strokes, but max_step={max_step} gives "
                                  f"{k} x {max_step} = {k * max_step}")
        return np.arange(n), np.full(n, -1)
    per_phase_step = k * (1 + divide ** 2)
    if max_step is None:
        if n % per_phase_step:
            raise StrokeFileError(
                f"{source}: {n} strokes do not fit divide={divide}: expected a multiple of "
                f"{per_phase_step} (per step: {k} whole-canvas + {k} x {divide ** 2} patch "
                f"strokes)")
        steps = n // per_phase_step
    else:
        steps = max_step // 2
        if n != steps * per_phase_step:
            raise StrokeFileError(
                f"{source}: {n} strokes, but divide={divide}, max_step={max_step} lays out "
                f"{steps} whole-canvas steps + {steps} patch steps = {steps * per_phase_step}")
    first = np.arange(k * steps)
    # Patch phase in the file: [step, patch, stroke]; painted as [step, stroke, patch].
    d2 = divide ** 2
    file_index = k * steps + np.arange(steps * d2 * k).reshape(steps, d2, k)
    patch_of = np.broadcast_to(np.arange(d2)[None, :, None], file_index.shape)
    order = np.concatenate([first, file_index.transpose(0, 2, 1).ravel()])
    patch = np.concatenate([np.full(len(first), -1), patch_of.transpose(0, 2, 1).ravel()])
    return order, patch
