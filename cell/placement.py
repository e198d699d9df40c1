"""Where things stand on the table: footprints that must not overlap, bottoms not sunk in.

Footprints are convex polygons in the base xy plane (cups as circumscribed polygons, so a
reported overlap is never missed); overlap is tested by separating axes.
"""

from __future__ import annotations

import numpy as np

from cell.layout import Cell
from cell.tomlread import CellFileError

_SIDES = 32
_EPS = 1e-6


def canvas_corners(cell: Cell) -> np.ndarray:
    """(8, 3) corners of the canvas board in the base frame: the surface first, then the back."""
    c = cell.canvas
    u, v = np.meshgrid([0.0, c.width], [0.0, c.height])
    surface = np.stack([u.ravel(), v.ravel(), np.zeros(4)], 1)
    back = surface - [0.0, 0.0, c.thickness]
    p_C = np.vstack([surface, back])
    return p_C @ c.X_BC[:3, :3].T + c.X_BC[:3, 3]


def cup_polygon(center_xy: np.ndarray, radius: float) -> np.ndarray:
    a = np.linspace(0.0, 2 * np.pi, _SIDES, endpoint=False)
    r = radius / np.cos(np.pi / _SIDES)
    return center_xy + r * np.stack([np.cos(a), np.sin(a)], 1)


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise hull vertices of 2-D points (monotone chain)."""
    pts = sorted(set(map(tuple, np.round(points, 12))))

    def chain(seq):
        out: list = []
        for p in seq:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (p[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0])) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(chain(pts) + chain(pts[::-1]))


def overlap(P: np.ndarray, Q: np.ndarray) -> bool:
    """Whether two convex polygons (CCW or CW vertex lists) overlap by more than touching."""
    for poly in (P, Q):
        edges = np.roll(poly, -1, axis=0) - poly
        normals = np.stack([-edges[:, 1], edges[:, 0]], 1)
        a, b = P @ normals.T, Q @ normals.T
        if np.any((a.max(0) <= b.min(0) + _EPS) | (b.max(0) <= a.min(0) + _EPS)):
            return False
    return True


def check_layout(cell: Cell) -> None:
    """Raise `CellFileError` for an object sunk into the table or footprints that overlap."""
    top = cell.table.top_z
    items = []  # (key, label, footprint, lowest z)
    corners = canvas_corners(cell)
    items.append(("canvas.position_mm", "the canvas", convex_hull(corners[:, :2]),
                  corners[:, 2].min()))
    for i, cup in enumerate(cell.cups):
        items.append((f"cups[{i}].position_mm", f"cup {cup.name!r}",
                      cup_polygon(cup.p_BO[:2], cup.diameter / 2 + cup.wall), cup.p_BO[2]))
    s = cell.sponge
    half = s.size[:2] / 2
    box = s.p_BO[:2] + np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * half
    items.append(("sponge.position_mm", "the sponge", box, s.p_BO[2]))
    for key, label, _, low in items:
        if low < top - _EPS:
            raise CellFileError(cell.source, key, f"{label} reaches down to z = "
                                f"{low * 1e3:.1f} mm, below the table top (table.top_z_mm = {top * 1e3:g})")
    for j, (key, label, poly, _) in enumerate(items):
        for other_key, other_label, other, _ in items[:j]:
            if overlap(poly, other):
                where = other_key.rsplit(".", 1)[0]
                where = f" ({where})" if where.startswith("cups") else ""
                raise CellFileError(cell.source, key, f"{label} overlaps {other_label}{where} "
                                    "on the table")
