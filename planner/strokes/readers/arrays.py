"""What the array readers share: rows from .npy/.csv/.txt, range checks, fractions -> strokes."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from planner.strokes.stroke_file import StrokeFileError, check_file_size
from planner.strokes.stroke import BEZIER, Stroke, image_to_canvas

#: Rec. 601 luma weights on (R, G, B): OpenCV's and most image tools' colour -> grey.
LUMA_RGB = np.array([0.299, 0.587, 0.114])

_SEPARATORS = re.compile(r"[,;\s]+")


@dataclass(frozen=True)
class Table:
    """Numeric rows of a stroke file, and where each row came from (for error messages)."""

    path: Path
    values: np.ndarray  # (N, C) float
    lines: np.ndarray | None  # 1-based text line of each row; None for .npy files

    def where(self, i: int) -> str:
        return f"line {self.lines[i]}" if self.lines is not None else f"row {i}"


def load_table(path) -> Table:
    """Rows of numbers from a .npy array (2-D, or 1-D for one row) or a text file.

    Text files: one row per line, numbers separated by commas, semicolons or whitespace;
    blank lines and lines starting with '#' are skipped, and so is one header line of
    column names (no token a number) before the first row.
    """
    path = check_file_size(path)
    if path.suffix.lower() == ".npy":
        return _load_npy(path)
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise StrokeFileError(f"{path}: not a text file of numbers (byte {exc.start} is not "
                              f"UTF-8)") from None
    rows, lines, header_seen = [], [], False
    for n, line in enumerate(text.splitlines(), start=1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        tokens = [t for t in _SEPARATORS.split(line) if t]
        try:
            row = [float(t) for t in tokens]
        except ValueError:
            if not rows and not header_seen and not any(map(_is_number, tokens)):
                header_seen = True
                continue
            bad = next(t for t in tokens if not _is_number(t))
            raise StrokeFileError(f"{path}: line {n}: {bad!r} is not a number") from None
        if rows and len(row) != len(rows[0]):
            raise StrokeFileError(f"{path}: line {n}: {len(row)} columns, expected "
                                  f"{len(rows[0])} as on line {lines[0]}")
        rows.append(row)
        lines.append(n)
    if not rows:
        raise StrokeFileError(f"{path}: the file holds no rows of numbers")
    return Table(path, np.array(rows, dtype=float), np.array(lines))


def _is_number(token: str) -> bool:
    try:
        float(token)
    except ValueError:
        return False
    return True


def _load_npy(path: Path) -> Table:
    try:
        a = np.load(path, allow_pickle=False)
    except (ValueError, OSError, EOFError) as exc:
        raise StrokeFileError(f"{path}: not a readable .npy array ({exc})") from None
    if not isinstance(a, np.ndarray) or not (np.issubdtype(a.dtype, np.number)
                                             or a.dtype == bool):
        raise StrokeFileError(f"{path}: expected a numeric array, got {getattr(a, 'dtype', a)}")
    if a.ndim == 1:
        a = a[None, :]
    if a.ndim != 2:
        raise StrokeFileError(f"{path}: expected a 2-D array of rows, got shape {a.shape}")
    if a.shape[0] == 0:
        raise StrokeFileError(f"{path}: the array holds no rows")
    return Table(path, a.astype(float), None)


def check_columns(table: Table, allowed: dict[int, str]) -> None:
    """Refuse a table whose column count is not one of `allowed` (count -> description)."""
    n = table.values.shape[1]
    if n not in allowed:
        expect = " or ".join(f"{k} ({v})" for k, v in allowed.items())
        raise StrokeFileError(f"{table.path}: {n} columns per row: expected {expect}")


def check_unit_range(table: Table, names: list[str], lo: float = 0.0, hi: float = 1.0) -> None:
    """Refuse NaN, infinity and values outside [lo, hi], naming the row and column."""
    v = table.values
    bad = ~np.isfinite(v) | (v < lo) | (v > hi)
    if not bad.any():
        return
    i, j = np.argwhere(bad)[0]
    x = v[i, j]
    if np.isnan(x):
        what = "NaN"
    elif not np.isfinite(x):
        what = f"{x} is not finite"
    else:
        what = f"{x:g} out of range [{lo:g}, {hi:g}]"
    raise StrokeFileError(f"{table.path}: {table.where(i)}, column {j + 1} "
                          f"({names[j % len(names)]}): {what}")


def strokes_from_fractions(source: str, rowcol: np.ndarray, radius: np.ndarray,
                           grey: np.ndarray, canvas_size: tuple[float, float],
                           index: np.ndarray | None = None) -> list[Stroke]:
    """Bezier strokes from image fractions.

    rowcol (N, 3, 2): control points as (row, column) fractions of the picture (row down);
    radius (N, 2): start and end radius as fractions of the canvas width; grey (N,) 0..1.
    """
    width, height = canvas_size
    points = image_to_canvas(rowcol[..., 0], rowcol[..., 1], width, height)
    radii = radius * width
    index = np.arange(len(rowcol)) if index is None else index
    return [Stroke(BEZIER, points[i], radii[i], float(grey[i]), source=source,
                   index=int(index[i])) for i in range(len(rowcol))]
