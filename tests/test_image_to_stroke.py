"""Stroke image -> paintable stroke: checked against strokes drawn with a known centreline
and width, and, for the artist's data, against the ink each trace should cover."""

from __future__ import annotations

import numpy as np
import pytest

from learn.image_to_stroke import (NoStrokeError, cell_pixel_size, image_to_stroke, ink_mask,
                                   trace_stroke)
from learn.synthetic_scans import bezier_centreline, random_centreline, render_band, render_brush
from planner.strokes.stroke import POLYLINE


def _dense(points, radii, step=0.1):
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    t = np.append(np.arange(0.0, s[-1], step), s[-1])
    return (np.column_stack([np.interp(t, s, points[:, 0]), np.interp(t, s, points[:, 1])]),
            np.interp(t, s, radii))


def _footprint(points, radii, shape):
    """Independent raster of a round brush along a polyline: pixel centres within the
    linearly interpolated radius of some segment."""
    q = np.indices(shape).reshape(2, -1).T[:, None, :].astype(float)
    a, b = points[:-1][None], points[1:][None]
    ab = b - a
    t = np.clip(((q - a) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12), 0, 1)
    d = np.linalg.norm(q - (a + t[..., None] * ab), axis=-1)
    r = radii[:-1][None] + t * (radii[1:] - radii[:-1])[None]
    return (d <= r).any(axis=1).reshape(shape)


@pytest.mark.parametrize("shape, radius", [((32, 64), (0.06, 0.12)), ((16, 32), (0.08, 0.14))])
def test_band_centreline_and_width_match_the_drawn_stroke(shape, radius):
    rng = np.random.default_rng(0)
    worst_dist, worst_width = 0.0, 0.0
    for i in range(30):
        frame = (shape[0], shape[0]) if i % 2 else shape  # square cells and wide rectangles
        pts, radii = random_centreline(rng, frame, radius=radius)
        pts = pts + [0, (shape[1] - frame[1]) // 2]
        trace = trace_stroke(render_band(pts, radii, shape))
        got, got_r = _dense(trace.points, trace.radii)
        d = np.linalg.norm(got[:, None] - pts[None], axis=2)
        # Both ways: every traced point near the truth, every true point near the trace.
        worst_dist = max(worst_dist, d.min(axis=1).max(), d.min(axis=0).max())
        rel = np.abs(got_r / radii[d.argmin(axis=1)] - 1)
        worst_width = max(worst_width, float(np.median(rel)))
    assert worst_dist <= 1.0, f"centreline off by {worst_dist:.2f} px"
    assert worst_width <= 0.10, f"median width error {worst_width:.1%}"


def test_straight_band_length_width_and_taper():
    shape = (32, 64)
    pts, radii = bezier_centreline((16, 12), (16, 32), (16, 52), 4.0, 2.0)
    trace = trace_stroke(render_band(pts, radii, shape))
    assert trace.length == pytest.approx(40.0, abs=1.0)
    assert trace.radii.max() == pytest.approx(4.0, rel=0.1)
    assert trace.radii.min() == pytest.approx(2.0, rel=0.15)
    # The taper survives simplification: radius falls from the wide end to the narrow one.
    near_wide = np.argmin(np.abs(trace.points[:, 1] - 12))
    near_narrow = np.argmin(np.abs(trace.points[:, 1] - 52))
    assert trace.radii[near_wide] > 1.6 * trace.radii[near_narrow]
    assert len(trace.points) < 10  # simplified, not a pixel chain


def test_heavier_inked_end_comes_first():
    shape = (32, 64)
    pts, radii = bezier_centreline((10, 54), (16, 32), (22, 10), 3.0, 3.0)
    band = render_band(pts, radii, shape)
    fade = np.linspace(1.0, 0.6, shape[1])[None, :]  # ink is heavy on the left only
    img = 1.0 - (1.0 - band) * fade
    trace = trace_stroke(img)
    assert trace.points[0][1] < trace.points[-1][1], "start should be the dense (left) end"


def test_brush_textured_strokes_trace_near_their_centreline():
    rng = np.random.default_rng(3)
    mean_dist = []
    for _ in range(20):
        pts, radii = random_centreline(rng, (32, 64), radius=(0.07, 0.12))
        trace = trace_stroke(render_brush(pts, radii, (32, 64), rng, dry=0.3))
        got, _ = _dense(trace.points, trace.radii)
        mean_dist.append(np.linalg.norm(got[:, None] - pts[None], axis=2).min(axis=1).mean())
    assert np.median(mean_dist) <= 0.5 and max(mean_dist) <= 1.5


def test_image_to_stroke_places_scales_and_turns():
    shape = (16, 32)
    # Lower left to upper right in the image: up and to the right on the canvas (not mirrored).
    pts, radii = bezier_centreline((12, 8), (8, 16), (4, 24), 1.5, 1.5)
    img = render_band(pts, radii, shape)
    own = image_to_stroke(img, grey=0.3, source="x.npy", index=7)
    assert own.kind == POLYLINE and own.grey == 0.3 and own.source == "x.npy" and own.index == 7
    chord = own.end - own.start  # either way along it, but rising to the right
    assert chord[0] * chord[1] > 0
    trace = trace_stroke(img)
    assert cell_pixel_size(shape) == pytest.approx(2 * 0.0254 / 16)
    assert own.length == pytest.approx(trace.length * 2 * 0.0254 / 16, rel=1e-9)
    assert np.median(own.radii) == pytest.approx(np.median(trace.radii) * 2 * 0.0254 / 16, rel=1e-9)

    s = image_to_stroke(img, length=0.05, angle=np.pi / 2, centre=(0.3, 0.2), radius=0.004)
    assert s.length == pytest.approx(0.05, rel=1e-9)
    chord = s.end - s.start
    assert np.arctan2(chord[1], chord[0]) == pytest.approx(np.pi / 2, abs=1e-9)
    assert (s.start + s.end) / 2 == pytest.approx([0.3, 0.2], abs=1e-12)
    assert np.median(s.radii) == pytest.approx(0.004, rel=1e-9)
    # `radius` rescales the profile without reshaping it.
    assert s.radii / own.radii == pytest.approx(np.full(len(s.radii), s.radii[0] / own.radii[0]))
    # Turning and scaling keep the shape: distances and radii relative to length stay.
    t = image_to_stroke(img, length=0.05, angle=1.0, centre=(0.3, 0.2))
    assert t.radii / t.length == pytest.approx(own.radii / own.length, rel=1e-9)
    assert np.linalg.norm(np.diff(t.points, axis=0), axis=1) / t.length == pytest.approx(
        np.linalg.norm(np.diff(own.points, axis=0), axis=1) / own.length, rel=1e-9)

    p = image_to_stroke(img, pixel_size=0.001)
    assert p.length == pytest.approx(trace.length * 0.001, rel=1e-9)


def test_bad_input_is_refused():
    with pytest.raises(NoStrokeError, match="no ink"):
        trace_stroke(np.full((16, 32), 0.97))
    with pytest.raises(ValueError, match="grey image"):
        ink_mask(np.ones((3, 16, 32)))
    img = render_band(*bezier_centreline((8, 8), (8, 16), (8, 24), 2, 2), (16, 32))
    with pytest.raises(ValueError, match="either length or pixel_size"):
        image_to_stroke(img, length=0.05, pixel_size=0.001)
    with pytest.raises(ValueError, match="length must be > 0"):
        image_to_stroke(img, length=0.0)


def test_artist_strokes_mostly_give_valid_strokes(shared_data):
    images = np.load(shared_data / "brush_strokes_16x32.npy")
    valid, lengths, widths, ious = 0, [], [], []
    for img in images:
        try:
            trace = trace_stroke(img)
        except NoStrokeError:
            continue
        paper, ink = np.percentile(img, 90), np.percentile(img, 1)
        mask = img < (paper + ink) / 2
        foot = _footprint(trace.points, trace.radii, img.shape)
        iou = (mask & foot).sum() / max((mask | foot).sum(), 1)
        ious.append(iou)
        if iou >= 0.5:  # the painted footprint covers the stroke's ink, not something else
            valid += 1
            lengths.append(trace.length)
            widths.append(trace.width)
    fraction = valid / len(images)
    mm = cell_pixel_size(images.shape[1:]) * 1000
    print(f"\nartist strokes: {valid}/{len(images)} valid ({fraction:.1%}); median footprint IoU "
          f"{np.median(ious):.2f}; median length {np.median(lengths):.1f} px = "
          f"{np.median(lengths) * mm:.1f} mm, width {np.median(widths):.2f} px = "
          f"{np.median(widths) * mm:.1f} mm (2 in per 16 px)")
    assert fraction >= 0.9
