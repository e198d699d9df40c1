"""The one in-memory stroke type that every reader produces and every stage consumes.

Coordinates are metres in the canvas frame C (origin at a canvas corner, x along the width,
y along the height, z out of the surface). Images map onto the canvas seen from above:
image column -> +x, image row (downward) -> -y, so a picture is painted unmirrored
(`image_to_canvas`). Grey is 0 = black .. 1 = white (the paper is white).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np

BEZIER = "bezier"
POLYLINE = "polyline"


@dataclass(frozen=True, eq=False)
class Stroke:
    """A brush stroke: a centreline with a radius along it, one grey, and its origin.

    kind == "bezier": `points` holds the 3 control points (P0, P1, P2) of a quadratic
    Bezier and `radii` the radius at t = 0 and t = 1 (linear in t in between).
    kind == "polyline": `points` holds N >= 2 vertices and `radii` one radius per vertex.
    Radius = half the painted width.
    """

    kind: str
    points: np.ndarray  # (3, 2) or (N, 2), m
    radii: np.ndarray  # (2,) or (N,), m
    grey: float
    source: str = ""  # the file this stroke was read from
    index: int = -1  # its index in that file

    def __post_init__(self):
        points = np.asarray(self.points, dtype=float)
        radii = np.asarray(self.radii, dtype=float)
        if self.kind == BEZIER:
            if points.shape != (3, 2) or radii.shape != (2,):
                raise ValueError(f"bezier stroke needs (3, 2) points and (2,) radii, got "
                                 f"{points.shape} and {radii.shape}")
        elif self.kind == POLYLINE:
            if points.ndim != 2 or points.shape[1] != 2 or len(points) < 2 \
                    or radii.shape != (len(points),):
                raise ValueError(f"polyline stroke needs (N>=2, 2) points and (N,) radii, got "
                                 f"{points.shape} and {radii.shape}")
        else:
            raise ValueError(f"unknown stroke kind {self.kind!r}: expected 'bezier' or 'polyline'")
        if not (np.all(np.isfinite(points)) and np.all(np.isfinite(radii))):
            raise ValueError("stroke geometry contains NaN or infinity")
        if np.any(radii < 0):
            raise ValueError("stroke radius must be >= 0")
        points.setflags(write=False)
        radii.setflags(write=False)
        object.__setattr__(self, "points", points)
        object.__setattr__(self, "radii", radii)
        object.__setattr__(self, "grey", float(self.grey))

    # -- geometry ---------------------------------------------------------------------

    def centreline(self, tolerance: float = 1e-4) -> tuple[np.ndarray, np.ndarray]:
        """Vertices (M, 2) and radii (M,) of a polyline within `tolerance` (m) of the
        stroke's centreline (chord error), with more points where it curves more."""
        if self.kind == POLYLINE:
            return np.array(self.points), np.array(self.radii)
        p0, p1, p2 = self.points
        # A quadratic Bezier's chord error over a parameter step h is |P0 - 2P1 + P2| h^2 / 4.
        curvature = np.linalg.norm(p0 - 2 * p1 + p2)
        n = max(1, int(np.ceil(np.sqrt(curvature / (4 * max(tolerance, 1e-9))))))
        t = np.linspace(0.0, 1.0, n + 1)
        return self.at(t), self.radii[0] + (self.radii[1] - self.radii[0]) * t

    def at(self, t: np.ndarray) -> np.ndarray:
        """Centreline points at Bezier parameters `t` (bezier strokes only)."""
        if self.kind != BEZIER:
            raise TypeError("Stroke.at is defined for bezier strokes only")
        t = np.asarray(t, dtype=float)[..., None]
        p0, p1, p2 = self.points
        return (1 - t) ** 2 * p0 + 2 * (1 - t) * t * p1 + t ** 2 * p2

    @cached_property
    def _fine(self) -> tuple[np.ndarray, np.ndarray]:
        """The centreline within 1e-5 m, made once: the length and the painted area are
        asked of every stroke again by each schedule and each statistic of a plan (41,929
        centrelines for 4,250 strokes)."""
        return self.centreline(1e-5)

    @property
    def length(self) -> float:
        pts, _ = self._fine
        return float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))

    @property
    def start(self) -> np.ndarray:
        return self.points[0]

    @property
    def end(self) -> np.ndarray:
        return self.points[-1]

    @property
    def max_radius(self) -> float:
        return float(np.max(self.radii))

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Axis-aligned bounds (lo, hi) of the painted footprint (centreline +- radius)."""
        pts, radii = self.centreline(1e-4)
        return (pts - radii[:, None]).min(axis=0), (pts + radii[:, None]).max(axis=0)

    def painted_area(self) -> float:
        """Paint used: centreline length x width (the paint-budget measure)."""
        pts, radii = self._fine
        seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        return float(np.sum(seg * (radii[:-1] + radii[1:])))  # width = 2 x mean radius

    # -- derived strokes --------------------------------------------------------------

    def reversed(self) -> "Stroke":
        return replace(self, points=self.points[::-1].copy(), radii=self.radii[::-1].copy())

    def with_grey(self, grey: float) -> "Stroke":
        return replace(self, grey=grey)


def image_to_canvas(row: np.ndarray, col: np.ndarray, width: float, height: float) -> np.ndarray:
    """Map image fractions (row down, column right, both in [0, 1]) to canvas metres."""
    row = np.asarray(row, dtype=float)
    col = np.asarray(col, dtype=float)
    return np.stack([col * width, (1.0 - row) * height], axis=-1)


def canvas_to_image(p: np.ndarray, width: float, height: float) -> tuple[np.ndarray, np.ndarray]:
    """Inverse of `image_to_canvas`: (row, col) fractions of canvas points (..., 2)."""
    p = np.asarray(p, dtype=float)
    return 1.0 - p[..., 1] / height, p[..., 0] / width
