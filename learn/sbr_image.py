"""Image in, painting strokes out: the `bristle render` pipeline around `learn.sbr`.

The picture is turned grey, cropped to the canvas's aspect (a painting fills its canvas)
and shrunk to the working size; strokes are fitted there (`learn.sbr.fit_strokes`), mapped
onto the canvas in metres (column -> +x, row -> -y, as `planner.strokes.stroke.image_to_canvas`)
and quantised to the cell's paint greys and a few brush widths (`planner.strokes.quantise`), which
is what the robot can paint.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import cv2
import numpy as np

from cell.brush import min_width
from cell.cellfile import load_cell
from common.errors import UserError
from learn.sbr import Fit, SBRConfig, fit_strokes, radius_levels
from learn.torch_raster import pixels_to_strokes
from planner.strokes.quantise import QuantiseSummary, quantise
from planner.strokes.stroke import Stroke

LUMA_RGB = np.array([0.299, 0.587, 0.114])  # Rec. 601, as OpenCV and planner.strokes.readers


@dataclass(frozen=True)
class Rendering:
    """What `render` made: the quantised strokes and everything a preview shows."""

    strokes: list[Stroke]  # quantised, painting order, canvas metres
    fitted: list[Stroke]  # before quantisation
    target: np.ndarray  # (H, W) the working image, greys 0..1
    fit: Fit
    summary: QuantiseSummary | None  # None when not quantised
    canvas_size: tuple[float, float]


class ImageFileError(UserError, ValueError):
    """A picture file that cannot be read."""


def load_grey(image) -> np.ndarray:
    """A grey image in [0, 1] from a file path or an array (grey, RGB or RGBA; uint8 or
    floats in [0, 1]). Files are read with OpenCV (BGR); arrays are taken as RGB."""
    if isinstance(image, (str, Path)):
        path = Path(image)
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such image file")
        data = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
        if data is None:
            raise ImageFileError(f"{path}: not an image OpenCV can read")
        if data.ndim == 3:
            data = data[..., [2, 1, 0] + list(range(3, data.shape[2]))]  # BGR(A) -> RGB(A)
        return _to_grey(data, str(path))
    return _to_grey(np.asarray(image), "image array")


def _to_grey(a: np.ndarray, what: str) -> np.ndarray:
    if a.dtype == np.uint8:
        a = a / 255.0
    elif a.dtype == np.uint16:
        a = a / 65535.0
    else:
        a = a.astype(float)
        if not np.all(np.isfinite(a)) or a.min() < 0 or a.max() > 1:
            raise ValueError(f"{what}: float pixels must be finite and in [0, 1]")
    if a.ndim == 3 and a.shape[2] in (3, 4):
        a = a[..., :3] @ LUMA_RGB
    elif a.ndim == 3 and a.shape[2] == 1:
        a = a[..., 0]
    if a.ndim != 2:
        raise ValueError(f"{what}: expected a grey, RGB or RGBA image, got shape {a.shape}")
    return np.clip(a, 0.0, 1.0)


def working_shape(canvas_size: tuple[float, float], size: int) -> tuple[int, int]:
    """(rows, cols) of the working image: `size` pixels along the canvas's longer side."""
    width, height = canvas_size
    scale = size / max(width, height)
    return max(4, round(height * scale)), max(4, round(width * scale))


def prepare_target(image, canvas_size: tuple[float, float], size: int = 128) -> np.ndarray:
    """The grey picture centre-cropped to the canvas's aspect and area-resized."""
    grey = load_grey(image)
    rows, cols = working_shape(canvas_size, size)
    h, w = grey.shape
    aspect = cols / rows
    if w / h > aspect:  # too wide: crop the sides
        keep = max(1, round(h * aspect))
        grey = grey[:, (w - keep) // 2:(w - keep) // 2 + keep]
    else:
        keep = max(1, round(w / aspect))
        grey = grey[(h - keep) // 2:(h - keep) // 2 + keep]
    interp = cv2.INTER_AREA if grey.shape[0] >= rows else cv2.INTER_CUBIC
    out = cv2.resize(grey.astype(np.float32), (cols, rows), interpolation=interp)
    return np.clip(out, 0.0, 1.0)


def render(image, n_strokes: int = 250, canvas_size: tuple[float, float] | None = None, *,
           cell=None, size: int = 128, seed: int = 0, quantised: bool = True,
           aware: bool = True, n_widths: int = 4, config: SBRConfig | None = None,
           device=None, progress: bool = True) -> Rendering:
    """Fit `n_strokes` strokes to `image` for a canvas of `canvas_size` (m; default: the
    cell's canvas), quantised to the cell's paint greys and `n_widths` brush widths.

    `aware` (default): the fit itself snaps each batch to the cup greys and to widths
    spread over its coarse-to-fine scales, and later strokes make up for the rounding;
    `planner.strokes.quantise` then only confirms the levels and reports. `aware=False`: fit
    freely, then k-means the widths and map greys to cups afterwards, as the paper did.
    `cell`: a `cell.layout.Cell` (default: `cell.cellfile.load_cell(None)`); strokes are
    no thinner than its brush paints.
    """
    cell = load_cell(None) if cell is None else cell
    if canvas_size is None:
        canvas_size = (cell.canvas.width, cell.canvas.height)
    target = prepare_target(image, canvas_size, size)
    config = config or SBRConfig()
    px_per_m = target.shape[1] / canvas_size[0]
    brush_radius_px = 0.5 * min_width(cell.tool.brush) * px_per_m
    if brush_radius_px > config.min_radius:
        config = replace(config, min_radius=brush_radius_px)
    levels = {}
    if quantised and aware:
        levels = dict(grey_levels=cell.greys,
                      radius_levels=radius_levels(n_strokes, target.shape, config, n_widths))
    fit = fit_strokes(target, n_strokes, config, seed=seed, device=device, progress=progress,
                      **levels)
    fitted = pixels_to_strokes(fit.ctrl, fit.radii, fit.greys, canvas_size, target.shape,
                               source=f"<bristle render seed={seed}>")
    strokes, summary = fitted, None
    if quantised:
        widths = None if not aware else 2 * levels["radius_levels"] / px_per_m
        strokes, summary = quantise(fitted, canvas_size, cell.greys, n_widths=n_widths,
                                    width_levels=widths, max_radius_fraction=config.max_radius,
                                    grey_mapping="stroke" if aware else "nearest")
    return Rendering(strokes, fitted, target, fit, summary, tuple(canvas_size))


def render_image(image, n_strokes: int = 250, canvas_size: tuple[float, float] | None = None,
                 **options) -> list[Stroke]:
    """Quantised strokes (canvas metres, painting order) that paint `image`; options as
    for `render`."""
    return render(image, n_strokes, canvas_size, **options).strokes


def write_preview(path, strokes: list[Stroke], target: np.ndarray,
                  canvas_size: tuple[float, float]) -> np.ndarray:
    """Write target | painted | residual (mid-grey = exact) as a PNG; returns the painted
    raster (the strokes as the planner's preview draws them)."""
    from planner.strokes.raster import rasterize, write_png

    painted = rasterize(strokes, canvas_size, shape=target.shape)
    residual = np.clip(0.5 + (painted - target), 0.0, 1.0)
    gap = np.ones((target.shape[0], 2))
    write_png(path, np.hstack([target, gap, painted, gap, residual]))
    return painted
