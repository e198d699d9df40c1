"""The footprint raster against dense disc sampling, its grid convention, order and speed."""

from __future__ import annotations

import time

import cv2
import numpy as np
import pytest

import planner.strokes.raster as raster
from planner.strokes.raster import footprint, grid_shape, rasterize, render_png
from planner.strokes.stroke import Stroke
from planner.strokes.synthetic_sets import portrait_strokes, random_strokes

CANVAS = (0.1, 0.08)
SHAPE = (80, 100)  # 1 mm pixels


def pixel_centres(canvas, shape):
    (w, h), (rows, cols) = canvas, shape
    x = (np.arange(cols) + 0.5) * w / cols
    y = h - (np.arange(rows) + 0.5) * h / rows
    return np.meshgrid(x, y)


def dense_distance(stroke: Stroke, canvas, shape, spacing: float = 2e-5) -> np.ndarray:
    """min over discs every `spacing` m along the ideal centreline of |p - c| - r, per pixel
    centre (inf far from the stroke). The sampled union of discs falls short of the swept
    one by at most spacing^2 / (8 r), below 1e-7 m here."""
    X, Y = pixel_centres(canvas, shape)
    if stroke.kind == "bezier":
        t = np.linspace(0, 1, max(200, int(stroke.length / spacing)))
        c, r = stroke.at(t), stroke.radii[0] + (stroke.radii[1] - stroke.radii[0]) * t
    else:
        v, w = stroke.points, stroke.radii
        cs, rs = [], []
        for a, b, ra, rb in zip(v[:-1], v[1:], w[:-1], w[1:]):
            u = np.linspace(0, 1, max(2, int(np.linalg.norm(b - a) / spacing)))[:, None]
            cs.append(a + (b - a) * u)
            rs.append(ra + (rb - ra) * u[:, 0])
        c, r = np.vstack(cs), np.concatenate(rs)
    lo, hi = stroke.bounds()
    near = (X >= lo[0] - 0.002) & (X <= hi[0] + 0.002) & (Y >= lo[1] - 0.002) & (Y <= hi[1] + 0.002)
    px, py = X[near], Y[near]
    best = np.full(px.shape, np.inf)
    for k in range(0, len(c), 500):
        d = np.hypot(px[:, None] - c[k:k + 500, 0], py[:, None] - c[k:k + 500, 1]) - r[k:k + 500]
        best = np.minimum(best, d.min(axis=1))
    out = np.full(X.shape, np.inf)
    out[near] = best
    return out


def full_mask(stroke, canvas=CANVAS, shape=SHAPE):
    out = np.zeros(shape, bool)
    rs, cs, mask = footprint(stroke, canvas, shape)
    out[rs, cs] = mask
    return out


EDGE_CASES = [
    Stroke("bezier", [[0.02, 0.02], [0.05, 0.07], [0.09, 0.02]], [0.001, 0.02], 0.3),  # taper
    Stroke("polyline", [[0.02, 0.02], [0.021, 0.02], [0.05, 0.05]], [0.001, 0.02, 0.003], 0.3),
    Stroke("polyline", [[0.05, 0.04], [0.05, 0.04], [0.07, 0.05]], [0.006, 0.002, 0.004], 0.3),
    Stroke("bezier", [[0.05, 0.04]] * 3, [0.001, 0.01], 0.3),  # a dot
    Stroke("polyline", [[-0.01, 0.04], [0.2, 0.04]], [0.003, 0.003], 0.3),  # off the grid
]


def test_footprint_matches_dense_disc_sampling():
    strokes = random_strokes(40, CANVAS, seed=3) + EDGE_CASES
    tol = 0.001 / 8  # the raster's Bezier flattening tolerance at 1 mm pixels
    differ = total = 0
    for s in strokes:
        ours, d = full_mask(s), dense_distance(s, CANVAS, SHAPE)
        ref = d <= 0
        if s.kind == "polyline":
            assert np.array_equal(ours, ref), s  # exact: the swept disc of a segment
        else:  # only pixel centres within the flattening tolerance of the edge may differ
            assert np.all(np.abs(d[ours != ref]) <= tol + 1e-9)
        differ += (ours != ref).sum()
        total += ref.sum()
    assert differ / total < 0.02  # measured 0.9 % of footprint pixels at 1 mm


def test_block_classification_gives_the_pixel_by_pixel_result(monkeypatch):
    big = [Stroke("bezier", [[0.0, 0.01], [0.05, 0.09], [0.1, 0.03]], [0.025, 0.004], 0.5),
           Stroke("polyline", [[0.01, 0.07], [0.09, 0.01], [0.09, 0.07]], [0.02, 0.01, 0.03], 0.2)]
    blocked = [full_mask(s, shape=(160, 200)) for s in big]
    monkeypatch.setattr(raster, "_EXACT_MAX", 10 ** 9)
    for s, b in zip(big, blocked):
        assert b.sum() > 3000 and np.array_equal(b, full_mask(s, shape=(160, 200)))


def test_grid_convention_and_painting_order():
    top_left = Stroke("polyline", [[0.005, 0.075], [0.015, 0.075]], [0.002, 0.002], 0.0)
    cover = Stroke("polyline", [[0.0, 0.075], [0.02, 0.075]], [0.004, 0.004], 0.6)
    image = rasterize([top_left], CANVAS, px_per_m=1000, background=0.9)
    assert image.shape == SHAPE == grid_shape(CANVAS, 1000)
    rows, cols = np.nonzero(image == 0.0)
    assert rows.max() < 8 and cols.max() < 18 and image[-1, -1] == 0.9  # row 0 = top (max y)
    assert np.all(rasterize([top_left, cover], CANVAS, shape=SHAPE)[image == 0.0] == 0.6)
    assert np.all(rasterize([cover, top_left], CANVAS, shape=SHAPE)[image == 0.0] == 0.0)
    with pytest.raises(ValueError, match="exactly one of px_per_m and shape"):
        rasterize([top_left], CANVAS)


def test_non_square_pixels_follow_the_definition():
    s = Stroke("bezier", [[0.01, 0.01], [0.03, 0.09], [0.09, 0.05]], [0.004, 0.012], 0.5)
    shape = (37, 91)
    ref = dense_distance(s, CANVAS, shape)
    ours = full_mask(s, shape=shape)
    assert np.all(np.abs(ref[ours != (ref <= 0)]) <= 0.08 / 37 / 8 + 1e-9)


def test_render_png_writes_the_picture(tmp_path):
    strokes = random_strokes(30, CANVAS, seed=1)
    image = render_png(tmp_path / "p.png", strokes, CANVAS, px_per_m=1000)
    back = cv2.imread(str(tmp_path / "p.png"), cv2.IMREAD_UNCHANGED)
    assert back.shape == SHAPE and np.abs(back / 255 - image).max() <= 0.5 / 255 + 1e-12
    assert [p.name for p in tmp_path.iterdir()] == ["p.png"]


def test_4250_strokes_at_1_mm_are_fast():
    canvas = (0.25, 0.25)
    strokes = portrait_strokes(4250, canvas, seed=0)
    start = time.perf_counter()
    image = rasterize(strokes, canvas, px_per_m=1000)
    elapsed = time.perf_counter() - start
    print(f"rasterize: 4250 strokes at 1 mm on 0.25 m in {elapsed:.2f} s")
    assert image.shape == (250, 250) and (image < 1).mean() > 0.95
    assert elapsed < 10  # measured 1.4-2.5 s on the shared 2-core machine
