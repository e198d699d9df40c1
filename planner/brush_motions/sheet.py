"""A sheet's grid of cells: where recorded motions were painted and where they are replayed.

The artist painted one stroke per square cell of a grid on the sheet, cells numbered
row-major from 1 at the lower left; each recorded motion is kept relative to its cell's
centre. Replay lays the same grid on the canvas (`fit_grid`): as many whole cells as fit,
the grid centred on the canvas, so a motion lands where it would on the artist's sheet
relative to its neighbours.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

CELL_2IN = 0.0508  # m: the artist's sheet's cells, 2 inches


@dataclass(frozen=True)
class Grid:
    """`columns` x `rows` square cells of side `cell` (m) from `origin` (the grid's lower-left
    corner in its sheet's frame, m)."""

    columns: int = 4
    rows: int = 5
    cell: float = CELL_2IN
    origin: tuple[float, float] = (0.0, 0.0)

    @property
    def cells(self) -> int:
        return self.columns * self.rows

    def cell_at(self, xy: np.ndarray) -> int | None:
        col, row = np.floor((np.asarray(xy) - self.origin) / self.cell).astype(int)
        if 0 <= col < self.columns and 0 <= row < self.rows:
            return int(row * self.columns + col + 1)
        return None

    def centre(self, cell: int) -> np.ndarray:
        row, col = divmod(cell - 1, self.columns)
        return np.asarray(self.origin) + (np.array([col, row]) + 0.5) * self.cell


def fit_grid(width: float, height: float, cell: float = CELL_2IN) -> Grid:
    """The most whole cells of side `cell` that fit a width x height (m) surface, centred."""
    columns, rows = int(np.floor(width / cell + 1e-9)), int(np.floor(height / cell + 1e-9))
    if columns < 1 or rows < 1:
        raise ValueError(f"a {width * 1e3:.1f} x {height * 1e3:.1f} mm surface holds no "
                         f"{cell * 1e3:.1f} mm cell")
    return Grid(columns, rows, cell, ((width - columns * cell) / 2, (height - rows * cell) / 2))
