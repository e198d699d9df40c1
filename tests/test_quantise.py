"""Quantisation: greys land on cup greys, radii on width levels, clamping is reported."""

from __future__ import annotations

import numpy as np
import pytest

from planner.strokes.quantise import kmeans_1d, quantise
from planner.strokes.stroke import Stroke
from planner.strokes.synthetic_sets import portrait_strokes

CANVAS = (0.25, 0.25)
CUPS = (0.1, 0.3, 0.5, 0.7, 0.9)


def test_kmeans_recovers_well_separated_clusters():
    rng = np.random.default_rng(0)
    centres = np.array([0.002, 0.006, 0.011, 0.02])
    data = np.concatenate([c + rng.normal(0, 2e-4, 200 * (i + 1)) for i, c in enumerate(centres)])
    assert kmeans_1d(rng.permutation(data), 4) == pytest.approx(centres, abs=1e-4)
    assert list(kmeans_1d(np.array([0.3, 0.3, 0.7]), 5)) == [0.3, 0.7]


def test_portrait_snaps_to_cups_and_widths():
    strokes = portrait_strokes(250, CANVAS, seed=0)
    out, summary = quantise(strokes, CANVAS, CUPS)
    greys = np.array([s.grey for s in out])
    assert set(greys) <= set(CUPS)
    radii = np.concatenate([s.radii for s in out])
    assert len(summary.width_levels) == 4
    assert set(np.round(2 * radii, 12)) <= set(np.round(summary.width_levels, 12))
    # The summary's errors are what changed, computed independently here.
    grey_err = np.abs(greys - [s.grey for s in strokes])
    assert summary.grey_error_mean == pytest.approx(grey_err.mean())
    assert summary.grey_error_max == pytest.approx(grey_err.max())
    rad_err = np.abs(radii - np.concatenate([np.minimum(s.radii, 0.0625) for s in strokes]))
    assert summary.radius_error_max == pytest.approx(rad_err.max())
    assert summary.n_strokes == 250 and sum(summary.strokes_per_grey) == 250
    assert [(s.source, s.index) for s in out] == [(s.source, s.index) for s in strokes]
    # Greys snapped by k-means + nearest cup: never farther than half a cup spacing plus the
    # cluster's spread, and on average close.
    assert summary.grey_error_mean < 0.1
    text = str(summary)
    assert "250 strokes" in text and "4 brush widths" in text and "width levels" in text
    again, _ = quantise(strokes, CANVAS, CUPS)
    assert all(a.grey == b.grey and np.array_equal(a.radii, b.radii) for a, b in zip(out, again))


def test_clamping_is_reported_and_configurable():
    strokes = [Stroke("bezier", [[0.05, 0.05], [0.1, 0.1], [0.2, 0.1]], [r, 0.01], 0.5)
               for r in (0.01, 0.07, 0.1)]
    out, summary = quantise(strokes, CANVAS, CUPS)
    assert summary.n_clamped == 2 and summary.max_radius == 0.0625
    assert summary.clamp_max == pytest.approx(0.1 - 0.0625)
    assert max(s.max_radius for s in out) <= 0.0625
    assert "2 strokes clamped" in str(summary)
    _, loose = quantise(strokes, CANVAS, CUPS, max_radius_fraction=0.5)
    assert loose.n_clamped == 0


def test_fixed_width_levels_and_rank_mapping():
    strokes = [Stroke("polyline", [[0.01, 0.01], [0.1, 0.1], [0.2, 0.1]], [r, r, 1.1 * r], g)
               for r, g in zip(np.linspace(0.001, 0.01, 20), np.linspace(0.45, 0.55, 20))]
    out, summary = quantise(strokes, CANVAS, CUPS, width_levels=[0.004, 0.012])
    assert summary.width_levels == (0.004, 0.012)
    for s, q in zip(strokes, out):
        expected = np.where(np.abs(s.radii - 0.002) <= np.abs(s.radii - 0.006), 0.002, 0.006)
        assert np.array_equal(q.radii, expected)
    # Narrow tones: nearest snapping puts every stroke in the 0.5 cup; rank mapping spreads
    # the five tonal clusters over all five cups, darkest to darkest.
    assert {s.grey for s in out} == {0.5}
    ranked, summary = quantise(strokes, CANVAS, CUPS, grey_mapping="rank")
    greys = [s.grey for s in ranked]
    assert set(greys) == set(CUPS) and greys == sorted(greys)


def test_stroke_mapping_gives_each_stroke_its_nearest_cup():
    strokes = portrait_strokes(250, CANVAS, seed=1)
    out, summary = quantise(strokes, CANVAS, CUPS, grey_mapping="stroke")
    for s, q in zip(strokes, out):
        assert q.grey == CUPS[int(np.argmin(np.abs(np.array(CUPS) - s.grey)))]
    _, clustered = quantise(strokes, CANVAS, CUPS)
    assert summary.grey_error_max <= 0.1 + 1e-12 < clustered.grey_error_max
    assert "grey error (stroke)" in str(summary)


def test_empty_and_bad_arguments():
    out, summary = quantise([], CANVAS, CUPS)
    assert out == [] and summary.n_strokes == 0 and "0 strokes" in str(summary)
    s = [Stroke("polyline", [[0, 0], [0.1, 0.1]], [0.01, 0.01], 0.5)]
    with pytest.raises(ValueError, match="cup greys"):
        quantise(s, CANVAS, [1.5])
    with pytest.raises(ValueError, match="grey_mapping"):
        quantise(s, CANVAS, CUPS, grey_mapping="closest")
