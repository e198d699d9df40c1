"""Stroke-based rendering by optimisation: quality, the paper's limits, determinism,
quantisation to the cell, and `bristle render`. Tiny images and few strokes (fast)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

torch = pytest.importorskip("torch")

from bristle.cli import main  # noqa: E402
from cell.cellfile import load_cell  # noqa: E402
from learn.sbr import SBRConfig, fit_strokes, psnr, radius_levels, radius_schedule  # noqa: E402
from learn.sbr_image import prepare_target, render  # noqa: E402
from learn.torch_raster import pixels_to_strokes  # noqa: E402
from planner.strokes.raster import rasterize  # noqa: E402
from planner.strokes.stroke_file import read_stroke_file  # noqa: E402

FAST = SBRConfig(iterations=15, polish=5)
pytestmark = pytest.mark.usefixtures("torch_one_thread")


def picture(size: int = 32) -> np.ndarray:
    """A dark disc, a mid-grey bar and a light gradient: edges at several scales."""
    v, u = np.mgrid[0:size, 0:size] / size
    img = 0.9 - 0.2 * u
    img[(u - 0.35) ** 2 + (v - 0.4) ** 2 < 0.2 ** 2] = 0.1
    img[(v > 0.7) & (v < 0.8) & (u > 0.2)] = 0.5
    return img.astype(np.float32)


def test_fit_paints_the_target_and_its_canvas_is_the_planner_raster():
    target = picture()
    fit = fit_strokes(target, 20, FAST, progress=False)
    blank = psnr(np.ones_like(target), target)
    assert psnr(fit.canvas, target) > blank + 8  # measured: 8.1 dB blank -> 18.4 dB
    canvas = (0.2, 0.2)
    strokes = pixels_to_strokes(fit.ctrl, fit.radii, fit.greys, canvas, target.shape)
    painted = rasterize(strokes, canvas, shape=target.shape)
    # The fit keeps its canvas with planner.strokes.raster's footprint and chords: the same picture
    # up to float32 greys.
    assert np.abs(painted - fit.canvas).max() < 1e-6


def test_strokes_respect_the_papers_limits():
    target = picture(40)
    config = SBRConfig(iterations=15, polish=5, coarse_radius=0.25)
    fit = fit_strokes(target, 30, config, progress=False)
    side = min(target.shape)
    caps = radius_schedule(30, target.shape, config)
    assert caps[0] == pytest.approx(0.25 * side) and np.all(np.diff(caps) < 0)
    for radii, cap in zip(fit.radii.reshape(len(caps), -1), caps):  # coarse to fine
        assert radii.max() <= cap + 1e-4
        assert radii.min() >= min(config.min_radius, 0.5 * cap) - 1e-4
    p0, p1, p2 = fit.ctrl[:, 0], fit.ctrl[:, 1], fit.ctrl[:, 2]
    # Middle control point in the box spanned by start and end (the limited offset).
    assert np.all(p1 >= np.minimum(p0, p2) - 1e-4) and np.all(p1 <= np.maximum(p0, p2) + 1e-4)
    assert fit.ctrl.min() >= 0 and np.all(fit.ctrl[..., 0] <= target.shape[1] + 1e-4)
    assert np.all(fit.ctrl[..., 1] <= target.shape[0] + 1e-4)
    assert np.all((fit.greys > 0) & (fit.greys < 1))


def test_same_seed_same_strokes_other_seed_other_strokes():
    target = picture(24)
    a = fit_strokes(target, 10, FAST, seed=3, progress=False)
    b = fit_strokes(target, 10, FAST, seed=3, progress=False)
    c = fit_strokes(target, 10, FAST, seed=4, progress=False)
    assert np.array_equal(a.ctrl, b.ctrl) and np.array_equal(a.greys, b.greys)
    assert not np.array_equal(a.ctrl, c.ctrl)


def test_quantisation_aware_fit_ends_on_the_levels():
    target = picture()
    greys = np.array([0.1, 0.3, 0.5, 0.7, 0.9])
    levels = radius_levels(20, target.shape, FAST)
    fit = fit_strokes(target, 20, FAST, progress=False, grey_levels=greys, radius_levels=levels)
    assert np.abs(fit.greys[:, None] - greys).min(axis=1).max() < 1e-6
    assert np.abs(fit.radii.reshape(-1, 1) - levels).min(axis=1).max() < 1e-5
    assert psnr(fit.canvas, target) > psnr(np.ones_like(target), target) + 6


def test_render_gives_quantised_strokes_on_the_cell_canvas():
    cell = load_cell(None)
    image = (np.dstack([picture(64)] * 3) * 255).astype(np.uint8)
    r = render(image, 20, cell=cell, size=32, config=FAST, progress=False)
    assert len(r.strokes) == 20
    size = (cell.canvas.width, cell.canvas.height)
    assert r.canvas_size == size
    for s in r.strokes:
        assert s.grey in set(cell.greys)
        assert np.all(s.points >= -1e-9) and np.all(s.points <= np.array(size) + 1e-9)
    assert len({round(float(x), 9) for s in r.strokes for x in s.radii}) <= 4
    painted = rasterize(r.strokes, size, shape=r.target.shape)
    assert np.abs(painted - r.fit.canvas).mean() < 0.01  # quantised in the fit already


def test_prepare_target_crops_to_the_canvas_aspect():
    image = np.zeros((100, 300), dtype=np.uint8)
    image[:, 100:200] = 255  # a white middle third
    target = prepare_target(image, (0.2, 0.2), size=16)
    assert target.shape == (16, 16) and target.min() > 0.99  # the crop kept the middle
    assert prepare_target(image, (0.4, 0.2), size=32).shape == (16, 32)
    with pytest.raises(ValueError, match="in \\[0, 1\\]"):
        prepare_target(np.full((8, 8), 2.0), (0.2, 0.2))


def test_render_command_writes_strokes_and_preview(tmp_path, capsys):
    img = tmp_path / "picture.png"
    cv2.imwrite(str(img), (picture(48) * 255).astype(np.uint8))
    out, preview = tmp_path / "strokes.json", tmp_path / "preview.png"
    assert main(["render", str(img), "--strokes", "10", "--size", "24", "-o", str(out),
                 "--preview", str(preview)]) == 0
    strokes, canvas, meta = read_stroke_file(out)
    assert len(strokes) == 10 and meta["seed"] == 0
    pic = cv2.imread(str(preview), cv2.IMREAD_GRAYSCALE)
    assert pic.shape == (24, 3 * 24 + 4)  # target | painted | residual
    assert "PSNR" in capsys.readouterr().out


def test_render_command_refuses_bad_input(tmp_path, capsys):
    bad = tmp_path / "not_an_image.png"
    bad.write_text("hello")
    assert main(["render", str(bad), "-o", str(tmp_path / "s.json")]) == 1
    assert "not an image" in capsys.readouterr().err
    assert main(["render", str(tmp_path / "missing.png"), "-o", str(tmp_path / "s.json")]) == 1
    assert not (tmp_path / "s.json").exists()
    assert main(["render", str(bad), "-o", str(tmp_path / "s.json"),
                 "--l2p-actor", str(bad)]) == 1
    assert "both --l2p-actor and --l2p-renderer" in capsys.readouterr().err
