"""VAE stroke images onto the canvas: restyled strokes (the paper's next step), and
sampled strokes laid out in a grid (`grid_strokes`, for `bristle vae sample --strokes`).

Restyling: each input stroke keeps its grey, its place in the painting order, its source
and index, the centre of its footprint and the direction of its chord; its geometry is
replaced by a stroke decoded from the VAE and scaled to the input's centreline length and
mean width (`image_to_stroke`). The decoded stroke is one of the `choice` strokes of a bank
of prior samples whose width / length ratio is closest to the input's (in log ratio),
picked at random (seeded) so that a painting does not repeat one stroke; matching the
ratio keeps the rescaling to the input's width small. A stroke of no extent (zero length
and width) is kept as it is.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from learn.image_to_stroke import NoStrokeError, image_to_stroke, trace_stroke
from learn.vae_checkpoint import TrainedVAE
from planner.strokes.stroke import Stroke


@dataclass(frozen=True)
class StrokeBank:
    """Decoded prior samples and the width / length ratio of the stroke each one traces."""

    images: np.ndarray  # (K, h, w), 1 = white
    aspect: np.ndarray  # (K,) median width / centreline length


def stroke_shape(stroke: Stroke) -> tuple[float, float]:
    """(centreline length, mean painted width) of a stroke, m."""
    length = stroke.length
    if length <= 0.0:
        return 0.0, 2.0 * stroke.max_radius
    return length, stroke.painted_area() / length


def make_bank(vae: TrainedVAE, size: int = 256, seed: int = 0) -> StrokeBank:
    """Decode `size` prior samples and measure the stroke `trace_stroke` finds in each
    (images without a traceable stroke are left out)."""
    _, images = vae.sample(size, seed)
    keep, aspect = [], []
    for i, img in enumerate(images):
        try:
            t = trace_stroke(img)
        except NoStrokeError:
            continue
        if t.length > 0.0 and t.width > 0.0:
            keep.append(i)
            aspect.append(t.width / t.length)
    if not keep:
        raise NoStrokeError("none of the VAE's samples holds a traceable stroke: is the model "
                         "trained?")
    return StrokeBank(images=images[keep], aspect=np.asarray(aspect))


def chord_angle(stroke: Stroke) -> float:
    """Direction of the stroke from its start to its end, rad from canvas +x."""
    d = stroke.end - stroke.start
    return float(np.arctan2(d[1], d[0])) if np.any(d) else 0.0


def centre(stroke: Stroke) -> np.ndarray:
    """Centre of the stroke's painted footprint bounds (m)."""
    lo, hi = stroke.bounds()
    return (lo + hi) / 2


def stylize(strokes: list[Stroke], vae: TrainedVAE, seed: int = 0, bank_size: int = 256,
            choice: int = 8, canvas_size: tuple[float, float] | None = None) -> list[Stroke]:
    """One VAE stroke per input stroke, same order, grey, source and index. With
    `canvas_size`, a stroke that would leave the canvas is shifted back onto it."""
    bank = make_bank(vae, bank_size, seed)
    rng = np.random.default_rng(seed)
    log_aspect = np.log(bank.aspect)
    out = []
    for s in strokes:
        length, width = stroke_shape(s)
        length = max(length, width)  # a dot becomes a stroke at least as long as it is wide
        if length <= 0.0:
            out.append(s)
            continue
        target = np.log(width / length) if width > 0.0 else log_aspect.min()
        nearest = np.argsort(np.abs(log_aspect - target), kind="stable")
        img = bank.images[rng.choice(nearest[:choice])]
        new = image_to_stroke(img, length=length, angle=chord_angle(s), centre=centre(s),
                              radius=width / 2, grey=s.grey, source=s.source, index=s.index)
        out.append(new if canvas_size is None else _onto_canvas(new, canvas_size))
    return out


def grid_strokes(images: np.ndarray, canvas_size: tuple[float, float], grey: float = 0.0,
                 margin: float = 0.1, source: str = "") -> tuple[list[Stroke], list[int]]:
    """Trace stroke images (N, h, w) into strokes laid out on the canvas in reading order,
    one per grid cell, all at one scale (each frame fits its cell less `margin`), turned as
    drawn. Returns the strokes and the indices of images with no traceable stroke."""
    n, h, w = images.shape
    width, height = canvas_size
    ncols = max(1, min(n, int(np.ceil(np.sqrt(n * width * h / (height * w))))))
    nrows = int(np.ceil(n / ncols))
    cell_w, cell_h = width / ncols, height / nrows
    pixel_size = (1.0 - margin) * min(cell_w / w, cell_h / h)
    strokes, skipped = [], []
    for i, img in enumerate(images):
        r, c = divmod(i, ncols)
        centre_i = ((c + 0.5) * cell_w, height - (r + 0.5) * cell_h)
        try:
            s = image_to_stroke(img, pixel_size=pixel_size, centre=centre_i, grey=grey,
                                source=source, index=i)
        except NoStrokeError:
            skipped.append(i)
            continue
        strokes.append(_onto_canvas(s, canvas_size))
    return strokes, skipped


def _onto_canvas(s: Stroke, canvas_size) -> Stroke:
    """Shift a stroke so its centreline lies on the canvas (no change when it already does)."""
    pts, _ = s.centreline(1e-4)
    size = np.asarray(canvas_size, dtype=float)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    shift = np.maximum(0.0, -lo) - np.maximum(0.0, hi - size)
    if not np.any(shift):
        return s
    return replace(s, points=s.points + shift)


def preview(raw: list[Stroke], styled: list[Stroke], canvas_size, path,
            px_per_m: float = 1600.0) -> np.ndarray:
    """Raw and stylized paintings side by side (a 2% grey gutter between), as a PNG."""
    from planner.strokes.raster import rasterize, write_png
    a = rasterize(raw, canvas_size, px_per_m=px_per_m)
    b = rasterize(styled, canvas_size, px_per_m=px_per_m)
    gutter = np.full((a.shape[0], max(4, a.shape[1] // 50)), 0.5)
    image = np.hstack([a, gutter, b])
    write_png(path, image)
    return image
