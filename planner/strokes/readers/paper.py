"""The paper's grayscale strokes: rows ``x0, y0, x1, y1, x2, y2, r0, r1, G`` (CSV, TXT or NPY).

The paper (Bidgoli et al. 2020) ran a grayscale, opaque variant of Learning to Paint, so its
rows keep L2P's geometry; this reader and `planner.strokes.readers.l2p` agree on where a stroke lies:

- x = image ROW (downward), y = image COLUMN, as fractions in [0, 1] of the canvas height
  and width. (x0, y0) and (x2, y2), the start and end, are absolute.
- (x1, y1) is relative, as in L2P: the middle control point is
  ``(x0 + (x2 - x0) x1, y0 + (y2 - y0) y1)``, so with x1, y1 in [0, 1] it lies in the box
  spanned by start and end (the paper's limited control-point offset).
- r0, r1: start and end radius as fractions of the canvas width, in [0, 1] (the paper kept
  them at most 0.25; `planner.strokes.quantise` enforces the limit and reports clamped strokes).
- G: grey, 0 = black .. 1 = white.
- Fractions are continuous: 0 and 1 are the canvas edges (no pixel-centre shift).

Text files may start with a header line of column names and hold '#' comment lines.
"""

from __future__ import annotations

import numpy as np

from common.atomic import write_text
from planner.strokes.readers.arrays import (check_columns, check_unit_range, load_table,
                                    strokes_from_fractions)
from planner.strokes.stroke_file import check_stroke_count
from planner.strokes.stroke import Stroke

NAMES = ["x0", "y0", "x1", "y1", "x2", "y2", "r0", "r1", "G"]


def read_paper(path, canvas_size: tuple[float, float]) -> list[Stroke]:
    """Strokes (canvas metres, file order) from a file of the paper's 9-number rows."""
    table = load_table(path)
    check_columns(table, {9: "x0, y0, x1, y1, x2, y2, r0, r1, G"})
    check_unit_range(table, NAMES)
    check_stroke_count(table.path, len(table.values))
    return rows_to_strokes(table.values, canvas_size, source=str(table.path))


def rows_to_strokes(rows: np.ndarray, canvas_size: tuple[float, float],
                    source: str = "") -> list[Stroke]:
    """Strokes from an (N, 9) array of the paper's rows (values assumed checked)."""
    rows = np.asarray(rows, dtype=float).reshape(-1, 9)
    r = rows[:, [0, 2, 4]].copy()
    c = rows[:, [1, 3, 5]].copy()
    r[:, 1] = r[:, 0] + (r[:, 2] - r[:, 0]) * r[:, 1]
    c[:, 1] = c[:, 0] + (c[:, 2] - c[:, 0]) * c[:, 1]
    return strokes_from_fractions(source, np.stack([r, c], axis=-1), rows[:, 6:8], rows[:, 8],
                                  canvas_size)


def write_paper_rows(path, rows: np.ndarray, comment: str = "", decimals: int = 4) -> None:
    """Write (N, 9) rows as CSV with a header line (and '#' comment lines), atomically."""
    rows = np.asarray(rows, dtype=float)
    if rows.ndim != 2 or rows.shape[1] != 9 or not np.all(np.isfinite(rows)):
        raise ValueError(f"expected finite (N, 9) rows, got shape {rows.shape}")
    head = "".join(f"# {line}\n" for line in comment.splitlines())
    body = "\n".join(",".join(f"{v:.{decimals}f}" for v in row) for row in rows)
    write_text(path, f"{head}{','.join(NAMES)}\n{body}\n")
