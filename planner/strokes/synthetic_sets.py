"""Realistic and random stroke sets for tests, benchmarks and examples.

`portrait_rows` paints a photograph that ships with scikit-image (the astronaut portrait)
the way a stroke-based renderer does, coarse to fine: a few large strokes first, then
ever smaller ones, the small ones drawn where the picture has edges, each stroke laid along
the image's isophotes (across the gradient) with the picture's grey under it. It is a
stand-in for a learned renderer: no optimisation, just the spatial structure (sizes, order,
overlaps, grey statistics) that ordering and scheduling need to be measured on.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from planner.strokes.readers.paper import rows_to_strokes
from planner.strokes.stroke import BEZIER, Stroke

#: Stroke radius (fraction of the canvas width) of the coarsest level, and the finest
#: level's radius FINE_SCALE / sqrt(n) kept within FINE_LIMITS: more strokes, finer detail.
COARSE_RADIUS, FINE_SCALE, FINE_LIMITS, LEVELS = 0.12, 0.45, (0.008, 0.05), 5
#: Strokes per level grow as radius^-COUNT_EXPONENT (2 would keep coverage per level equal).
COUNT_EXPONENT = 1.3


def astronaut_grey() -> np.ndarray:
    """scikit-image's astronaut portrait as a grey image in [0, 1] (512 x 512)."""
    from skimage import color, data

    return color.rgb2gray(data.astronaut())


def levels(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Radius (fraction of the canvas width) and stroke count of each level, coarse to fine."""
    fine = np.clip(FINE_SCALE / np.sqrt(max(n, 1)), *FINE_LIMITS)
    radii = np.geomspace(COARSE_RADIUS, fine, LEVELS)
    share = radii ** -COUNT_EXPONENT
    counts = np.floor(n * share / share.sum()).astype(int)
    counts[-1] += n - counts.sum()
    return radii, counts


def portrait_rows(n: int, seed: int = 0, image: np.ndarray | None = None) -> np.ndarray:
    """(n, 9) rows in the paper's format (`planner.strokes.readers.paper`), coarse to fine."""
    img = astronaut_grey() if image is None else np.asarray(image, dtype=float)
    rng = np.random.default_rng(seed)
    size = np.array(img.shape, dtype=float)
    rows = []
    for radius, count in zip(*levels(n)):
        sigma = max(1.0, radius * size[1] / 2)
        blurred = ndimage.gaussian_filter(img, sigma)
        g_row, g_col = ndimage.sobel(blurred, 0), ndimage.sobel(blurred, 1)
        magnitude = np.hypot(g_row, g_col)
        weight = magnitude + 0.1 * magnitude.mean() + 1e-12  # edges, plus some everywhere
        if radius > 0.05:
            weight = np.ones_like(weight)  # the underpainting covers the canvas evenly
        cells = rng.choice(weight.size, size=count, p=(weight / weight.sum()).ravel())
        centre = (np.stack(np.unravel_index(cells, img.shape), 1)
                  + rng.uniform(0, 1, (count, 2))) / size  # (row, col) fractions
        for c in centre:
            i, j = np.minimum((c * size).astype(int), np.array(img.shape) - 1)
            g = np.array([g_row[i, j], g_col[i, j]])
            if np.linalg.norm(g) > 1e-6:
                direction = np.array([-g[1], g[0]]) / np.linalg.norm(g)  # along the isophote
            else:
                a = rng.uniform(0, np.pi)
                direction = np.array([np.sin(a), np.cos(a)])
            half = 0.5 * radius * rng.uniform(3, 6) * direction
            p0, p2 = np.clip(c - half, 0, 1), np.clip(c + half, 0, 1)
            along = np.linspace(p0, p2, 5)
            idx = np.minimum((along * size).astype(int), np.array(img.shape) - 1)
            grey = float(blurred[idx[:, 0], idx[:, 1]].mean())
            bend = rng.uniform(0.3, 0.7, 2)
            r0, r1 = radius * rng.uniform(0.85, 1.0), radius * rng.uniform(0.6, 1.0)
            rows.append([p0[0], p0[1], bend[0], bend[1], p2[0], p2[1], r0, r1, grey])
    return np.clip(np.array(rows).reshape(-1, 9), 0.0, 1.0)


def portrait_strokes(n: int, canvas_size: tuple[float, float], seed: int = 0) -> list[Stroke]:
    """`n` coarse-to-fine strokes (canvas metres) whose greys follow the astronaut portrait."""
    return rows_to_strokes(portrait_rows(n, seed), canvas_size,
                           source=f"<portrait n={n} seed={seed}>")


def random_strokes(n: int, canvas_size: tuple[float, float], seed: int = 0) -> list[Stroke]:
    """`n` Bezier strokes with uniform positions, directions, lengths, widths and greys."""
    rng = np.random.default_rng(seed)
    size = np.asarray(canvas_size, dtype=float)
    scale = size.min()
    centre = rng.uniform(0, 1, (n, 2)) * size
    angle = rng.uniform(0, 2 * np.pi, n)
    half = 0.5 * rng.uniform(0.02, 0.3, n) * scale
    u = np.stack([np.cos(angle), np.sin(angle)], 1)
    normal = np.stack([-u[:, 1], u[:, 0]], 1)
    bend = rng.uniform(-0.5, 0.5, n) * half
    ctrl = np.stack([centre - u * half[:, None], centre + normal * bend[:, None],
                     centre + u * half[:, None]], 1)
    ctrl = np.clip(ctrl, 0, size)  # the curve stays in its control points' hull: on the canvas
    radii = rng.uniform(0.003, 0.04, (n, 2)) * scale
    grey = rng.uniform(0, 1, n)
    return [Stroke(BEZIER, ctrl[i], radii[i], grey[i], source=f"<random n={n} seed={seed}>",
                   index=i) for i in range(n)]
