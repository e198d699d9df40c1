"""Stylizer and sampled-stroke layout: what is kept (grey, order, count, source) and what is
matched (length, direction, width, place), checked against the input strokes' own geometry.

A stand-in for the VAE serves synthetic brush-stroke images, so these tests exercise the
stroke matching, not the training."""

from __future__ import annotations

import numpy as np
import pytest

from learn.stylize import chord_angle, grid_strokes, preview, stroke_shape, stylize
from learn.synthetic_scans import synthetic_strokes
from planner.strokes.stroke_file import check_on_canvas, read_stroke_file, write_strokes
from planner.strokes.stroke import BEZIER, Stroke

CANVAS = (0.25, 0.25)


class SyntheticVAE:
    """Duck-typed TrainedVAE: prior samples are synthetic stroke images."""

    def sample(self, n, seed=0):
        return np.zeros((n, 8)), synthetic_strokes(n, (16, 32), seed=seed)


def raw_strokes(n=12, seed=0):
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        p0 = rng.uniform(0.04, 0.21, 2)
        d = rng.uniform(-0.03, 0.03, 2)
        p2 = np.clip(p0 + d, 0.01, 0.24)
        p1 = (p0 + p2) / 2 + rng.uniform(-0.005, 0.005, 2)
        r = rng.uniform(0.001, 0.004)
        out.append(Stroke(BEZIER, [p0, p1, p2], [r, r * 1.2], grey=round(i / n, 3),
                          source="raw.json", index=i))
    return out


@pytest.fixture(scope="module")
def styled():
    raw = raw_strokes()
    return raw, stylize(raw, SyntheticVAE(), seed=1, bank_size=64, canvas_size=CANVAS)


def test_keeps_count_order_grey_and_origin(styled):
    raw, out = styled
    assert len(out) == len(raw)
    assert [s.grey for s in out] == [s.grey for s in raw]
    assert [(s.source, s.index) for s in out] == [(s.source, s.index) for s in raw]
    assert all(s.kind == "polyline" for s in out)  # the geometry really was replaced


def test_matches_length_direction_width_and_place(styled):
    raw, out = styled
    for a, b in zip(raw, out):
        la, wa = stroke_shape(a)
        assert b.length == pytest.approx(max(la, wa), rel=1e-6)
        assert 2 * np.median(b.radii) == pytest.approx(wa, rel=1e-6)
        turn = np.angle(np.exp(1j * (chord_angle(b) - chord_angle(a))))
        assert abs(turn) < 1e-6
        lo, hi = a.bounds()
        mid = (b.points[0] + b.points[-1]) / 2
        assert np.linalg.norm(mid - (lo + hi) / 2) < 0.02  # shifted only to stay on canvas
    check_on_canvas("stylized", out, CANVAS)


def test_deterministic_for_a_seed_and_varied_across_strokes(styled):
    raw, out = styled
    again = stylize(raw, SyntheticVAE(), seed=1, bank_size=64, canvas_size=CANVAS)
    for a, b in zip(out, again):
        np.testing.assert_array_equal(a.points, b.points)
    # the picks differ from stroke to stroke (normalised shapes are not all one stroke)
    vertex_counts = {len(s.points) for s in out}
    assert len(vertex_counts) > 1


def test_zero_extent_stroke_is_kept():
    dot = Stroke(BEZIER, [[0.1, 0.1]] * 3, [0.0, 0.0], grey=0.5)
    assert stylize([dot], SyntheticVAE(), bank_size=16)[0] is dot


def test_grid_layout_is_on_canvas_in_reading_order(tmp_path):
    images = synthetic_strokes(10, (16, 32), seed=4)
    images[3] = 1.0  # blank paper: nothing to trace
    strokes, skipped = grid_strokes(images, CANVAS, grey=0.25, source="model")
    assert skipped == [3] and len(strokes) == 9
    assert {s.grey for s in strokes} == {0.25}
    assert [s.index for s in strokes] == [0, 1, 2, 4, 5, 6, 7, 8, 9]
    check_on_canvas("grid", strokes, CANVAS)
    ys = [np.mean(s.bounds(), axis=0)[1] for s in strokes]
    assert ys[0] > ys[-1]  # first row at the top of the canvas
    write_strokes(tmp_path / "s.json", strokes, CANVAS)
    back, size, _ = read_stroke_file(tmp_path / "s.json")
    assert size == CANVAS and len(back) == 9


def test_preview_is_raw_beside_stylized(tmp_path, styled):
    raw, out = styled
    image = preview(raw, out, CANVAS, tmp_path / "p.png", px_per_m=400)
    assert image.shape == (100, 2 * 100 + 4)
    assert (tmp_path / "p.png").stat().st_size > 0
    assert image[:, :100].min() < 1.0 and image[:, -100:].min() < 1.0
