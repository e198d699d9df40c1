"""The differentiable stroke raster against independent references: dense sampling of the
true swept disc, finite differences, a painter's loop, and planner.strokes.raster's footprint."""

from __future__ import annotations

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from learn.torch_raster import (composite, coverage, pixels_to_strokes,  # noqa: E402
                                render_strokes, strokes_to_pixels, swept_disc_sdf)
from planner.strokes.raster import rasterize  # noqa: E402
from planner.strokes.stroke import Stroke  # noqa: E402

CANVAS = (0.25, 0.2)  # m
SHAPE = (80, 100)  # rows, cols: 2.5 mm square pixels
pytestmark = pytest.mark.usefixtures("torch_one_thread")


def random_strokes(n: int, seed: int) -> list[Stroke]:
    """Beziers with random bends, tapers (some steep: r changes faster than the chord) and
    a few degenerate ones (zero length), all with control points on the canvas."""
    rng = np.random.default_rng(seed)
    size = np.array(CANVAS)
    out = []
    for i in range(n):
        c = rng.uniform(0.1, 0.9, 2) * size
        half = rng.uniform(0.0, 0.2) * size.min() * np.array([np.cos(a := rng.uniform(0, 7)),
                                                              np.sin(a)])
        bend = rng.uniform(-0.15, 0.15, 2) * size.min()
        pts = np.clip(np.stack([c - half, c + bend, c + half]), 0, size)
        if i % 10 == 9:
            pts = np.repeat(c[None], 3, axis=0)
        radii = rng.uniform(0.001, 0.03, 2)
        out.append(Stroke("bezier", pts, radii, rng.uniform(0, 1), index=i))
    return out


def brute_force_sdf(ctrl: np.ndarray, radii: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """min over the true curve of |p - B(t)| - r(t): 2001 samples of t, then 1001 more
    around each point's best one (a step of 2e-6 in t)."""
    def f(t):  # t (P, S) -> (P, S)
        tt = t[..., None]
        b = (1 - tt) ** 2 * ctrl[0] + 2 * (1 - tt) * tt * ctrl[1] + tt ** 2 * ctrl[2]
        return np.linalg.norm(pts[:, None, :] - b, axis=-1) - (radii[0] + (radii[1] - radii[0]) * t)

    coarse = np.broadcast_to(np.linspace(0, 1, 2001), (len(pts), 2001))
    best = coarse[0][np.argmin(f(coarse), axis=1)]
    fine = np.clip(best[:, None] + np.linspace(-1e-3, 1e-3, 1001)[None], 0, 1)
    return f(fine).min(axis=1)


def test_signed_distance_matches_dense_sampling_of_the_true_curve():
    rng = np.random.default_rng(1)
    strokes = random_strokes(12, seed=1)
    ctrl, radii, _ = strokes_to_pixels(strokes, CANVAS, SHAPE)
    pts = rng.uniform(-5, 105, (200, 2))
    sd = swept_disc_sdf(torch.tensor(ctrl), torch.tensor(radii), torch.tensor(pts),
                        segments=64).numpy()
    ref = np.stack([brute_force_sdf(ctrl[n], radii[n], pts) for n in range(len(ctrl))])
    # 64 chords: the centreline is within |P0 - 2P1 + P2| / 16384 < 0.01 px of the curve
    # (measured max error 0.0013 px; 16 chords: 0.022 px).
    assert np.abs(sd - ref).max() < 0.01


def test_zero_length_stroke_is_a_disc_of_the_larger_radius():
    ctrl = torch.tensor([[[10.0, 12.0]] * 3], dtype=torch.float64)
    radii = torch.tensor([[2.0, 5.0]], dtype=torch.float64)
    pts = torch.tensor([[10.0, 12.0], [14.0, 12.0], [10.0, 20.0]], dtype=torch.float64)
    sd = swept_disc_sdf(ctrl, radii, pts)[0].numpy()
    assert np.allclose(sd, [-5.0, -1.0, 3.0])


def test_gradients_match_finite_differences():
    strokes = random_strokes(6, seed=2)
    ctrl, radii, _ = strokes_to_pixels(strokes, CANVAS, SHAPE)
    pts = torch.tensor(np.random.default_rng(2).uniform(0, 100, (60, 2)))
    c = torch.tensor(ctrl).requires_grad_()
    r = torch.tensor(radii).requires_grad_()
    assert torch.autograd.gradcheck(lambda c, r: swept_disc_sdf(c, r, pts, 8), (c, r),
                                    eps=1e-6, atol=1e-5)


def test_composite_is_painters_order():
    rng = np.random.default_rng(3)
    alpha = torch.tensor(rng.uniform(0, 1, (7, 50)))
    alpha[2, :10] = 1.0  # fully opaque pixels must hide everything below them
    greys = torch.tensor(rng.uniform(0, 1, 7))
    background = torch.tensor(rng.uniform(0, 1, 50))
    ref = background.clone()
    for a, g in zip(alpha, greys):
        ref = ref * (1 - a) + a * g
    assert torch.allclose(composite(alpha, greys, background), ref)


def test_hard_raster_equals_planner_raster():
    for seed in range(3):
        strokes = random_strokes(40, seed)
        ref = rasterize(strokes, CANVAS, shape=SHAPE)
        assert np.array_equal(render_strokes(strokes, CANVAS, SHAPE, softness=0.0), ref)


def test_soft_raster_tends_to_planner_raster():
    """Mean absolute difference on 40 random strokes (stated in learn/torch_raster.py):
    measured 0.0070, 0.0173 and 0.0332 at softness 0.1, 0.25 and 0.5 px."""
    strokes = random_strokes(40, seed=0)
    ref = rasterize(strokes, CANVAS, shape=SHAPE)
    mad = [np.abs(render_strokes(strokes, CANVAS, SHAPE, softness=s) - ref).mean()
           for s in (0.5, 0.25, 0.1, 0.02)]
    assert all(a > b for a, b in zip(mad, mad[1:]))
    assert mad[1] < 0.03 and mad[-1] < 0.003


def test_pixel_conversion_round_trip_and_orientation():
    strokes = random_strokes(5, seed=4)
    ctrl, radii, greys = strokes_to_pixels(strokes, CANVAS, SHAPE)
    back = pixels_to_strokes(ctrl, radii, greys, CANVAS, SHAPE)
    for a, b in zip(strokes, back):
        assert np.allclose(a.points, b.points) and np.allclose(a.radii, b.radii)
    # canvas (0, H) is the picture's top-left corner: pixel (u, v) = (0, 0)
    top_left = Stroke("bezier", [[0.0, CANVAS[1]]] * 3, [0.01, 0.01], 0.0)
    assert np.allclose(strokes_to_pixels([top_left], CANVAS, SHAPE)[0][0], 0.0)
    with pytest.raises(ValueError, match="square pixels"):
        strokes_to_pixels(strokes, CANVAS, (80, 120))


def test_coverage_is_hard_at_zero_softness():
    sd = torch.tensor([-1.0, 0.0, 1e-9, 2.0])
    assert coverage(sd, 0.0).tolist() == [1.0, 1.0, 0.0, 0.0]
    assert torch.allclose(coverage(sd, 0.5)[1], torch.tensor(0.5))
