"""Stroke-based rendering by optimisation: fit the paper's strokes to a grayscale image.

The paper's strokes are grayscale, opaque quadratic Beziers whose middle control point lies
in the box spanned by the start and end (the limited control-point offset of its
9-number rows) and whose radius is at most 25% of the canvas. We fit them coarse to fine:
each batch of strokes gets a radius cap that shrinks geometrically from a coarse radius
(15% of the canvas, inside the paper's limit) to a fine one set by the stroke budget, is
placed where painting helps most (the largest residual that a disc of that size can
remove), initialised along the image's isophotes, and optimised jointly with Adam through
`learn.torch_raster`, over a canvas that holds the earlier batches painted hard; a new
batch is painted over the old ones, so the order of the result is the painting order.
Given the paint greys and brush radii, each batch is snapped to them before the next is
placed, so later strokes make up for the rounding (quantisation-aware fitting).

Each stroke is evaluated only in a window that its parameterisation cannot leave, and the
large early strokes on a coarser grid, which keeps 250 strokes on 128 x 128 well within two
minutes of two shared CPU cores. Geometry is in pixels of the working image (u = column,
v = row, `learn.torch_raster`); `learn.sbr_image` turns images into targets and fits into
bristle strokes.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import cv2
import numpy as np
import torch
from tqdm import tqdm

from learn.torch_raster import (chord_counts, composite, coverage, pixel_centres, render,
                                swept_disc_sdf)


@dataclass(frozen=True)
class SBRConfig:
    """How strokes are fitted. Lengths in working pixels unless a name says otherwise."""

    batch: int = 10  # strokes optimised jointly
    iterations: int = 50  # Adam steps per batch
    polish: int = 20  # Adam steps on the shapes after snapping to grey / radius levels
    lr: float = 0.1  # Adam step on the (unbounded) stroke parameters
    max_radius: float = 0.25  # largest radius, fraction of the canvas's shorter side (paper)
    coarse_radius: float = 0.15  # first batch's radius cap, same unit (<= max_radius)
    fine_radius: float = 0.15  # last batch's radius cap = this x sqrt(pixels / strokes)
    min_radius: float = 0.75  # smallest radius, px
    length_per_radius: float = 6.0  # stroke chord at most this x the batch's radius cap
    softness: float = 0.3  # sigmoid edge width while fitting, in grid pixels
    min_grid_radius: float = 3.0  # coarse grid: radius cap >= this many grid pixels
    segments: int = 12  # Bezier chords while fitting
    # CPU threads while fitting (None: torch's setting). The tensors are small; on the two
    # shared cores here one thread took 36 s where two took 213 s (oversubscription).
    threads: int | None = 1


@dataclass(frozen=True)
class Fit:
    """Fitted strokes in painting order (working pixels) and the pictures they make."""

    ctrl: np.ndarray  # (N, 3, 2) control points (u, v), px
    radii: np.ndarray  # (N, 2) start and end radius, px
    greys: np.ndarray  # (N,) 0 = black .. 1 = white
    target: np.ndarray  # (H, W) the image fitted
    canvas: np.ndarray  # (H, W) the strokes painted hard on white
    seconds: float


def pick_device(device: str | torch.device | None = None) -> torch.device:
    """The given device, else CUDA when present, else the CPU."""
    if device is not None:
        return torch.device(device)
    return torch.device("cuda" if torch.cuda.is_available() else "cpu")


def radius_schedule(n_strokes: int, shape: tuple[int, int], config: SBRConfig) -> np.ndarray:
    """Radius cap (px) of each batch: geometric from the coarse to the fine radius."""
    n_batches = max(1, -(-n_strokes // config.batch))
    r_max = min(config.coarse_radius, config.max_radius) * min(shape)
    r_end = float(np.clip(config.fine_radius * np.sqrt(shape[0] * shape[1] / n_strokes),
                          config.min_radius * 1.5, r_max))
    return np.geomspace(r_max, r_end, n_batches) if n_batches > 1 else np.array([r_max])


def radius_levels(n_strokes: int, shape: tuple[int, int], config: SBRConfig,
                  n_levels: int = 4) -> np.ndarray:
    """Brush radii (px) for a quantisation-aware fit: geometric over the schedule's caps,
    so every scale of the coarse-to-fine schedule has a width near it."""
    caps = radius_schedule(n_strokes, shape, config)
    return np.geomspace(max(caps[-1], config.min_radius), caps[0], n_levels)


def fit_strokes(target: np.ndarray, n_strokes: int = 250, config: SBRConfig = SBRConfig(),
                seed: int = 0, device: str | torch.device | None = None,
                progress: bool = True, grey_levels: np.ndarray | None = None,
                radius_levels: np.ndarray | None = None) -> Fit:
    """Fit `n_strokes` strokes to `target` (H, W) greys in [0, 1] on a white canvas.

    `grey_levels` (paint greys) and `radius_levels` (px): fit quantisation-aware, every
    stroke ending on those levels (see `_fit_batch`).
    """
    target = np.asarray(target, dtype=np.float32)
    if target.ndim != 2 or min(target.shape) < 4:
        raise ValueError(f"target must be a 2-D grey image of at least 4 x 4 px, got shape "
                         f"{target.shape}")
    if not np.all(np.isfinite(target)) or target.min() < 0 or target.max() > 1:
        raise ValueError("target greys must be finite and in [0, 1]")
    if n_strokes < 1:
        raise ValueError(f"n_strokes must be >= 1, got {n_strokes}")
    dev = pick_device(device)
    threads = torch.get_num_threads()
    if dev.type == "cpu" and config.threads:
        torch.set_num_threads(config.threads)
    try:
        levels = None if grey_levels is None and radius_levels is None else \
            (grey_levels, radius_levels)
        return _fit(target, n_strokes, config, seed, dev, progress, levels)
    finally:
        torch.set_num_threads(threads)


def _fit(target, n_strokes, config, seed, dev, progress, levels) -> Fit:
    rng = np.random.default_rng(seed)
    start = time.perf_counter()
    shape = target.shape
    canvas = np.ones(shape, dtype=np.float32)
    caps = radius_schedule(n_strokes, shape, config)
    out_ctrl, out_radii, out_greys = [], [], []
    bar = tqdm(total=n_strokes, desc="fitting strokes", unit="stroke", disable=not progress)
    for b, r_cap in enumerate(caps):
        count = min(config.batch, n_strokes - b * config.batch)
        ctrl, radii, greys = _fit_batch(target, canvas, count, float(r_cap), config, rng, dev,
                                         levels)
        canvas = _paint(canvas, ctrl, radii, greys, dev)
        out_ctrl.append(ctrl)
        out_radii.append(radii)
        out_greys.append(greys)
        bar.update(count)
        bar.set_postfix(radius=f"{r_cap:.1f}px",
                        psnr=f"{psnr(canvas, target):.1f}dB")
    bar.close()
    return Fit(np.concatenate(out_ctrl), np.concatenate(out_radii), np.concatenate(out_greys),
               target, canvas, time.perf_counter() - start)


def psnr(image: np.ndarray, reference: np.ndarray) -> float:
    """Peak signal-to-noise ratio (dB) for greys in [0, 1]."""
    mse = float(np.mean((np.asarray(image, float) - np.asarray(reference, float)) ** 2))
    return float("inf") if mse == 0 else 10.0 * np.log10(1.0 / mse)


def _paint(canvas: np.ndarray, ctrl, radii, greys, dev) -> np.ndarray:
    """Paint fitted strokes over `canvas` as `planner.strokes.raster` will (hard, same chords)."""
    as_t = lambda x: torch.as_tensor(x, dtype=torch.float64, device=dev)  # noqa: E731
    with torch.no_grad():
        out = render(as_t(ctrl), as_t(radii), as_t(greys), canvas.shape, softness=0.0,
                     background=as_t(canvas), segments=chord_counts(ctrl))
    return out.cpu().numpy().astype(np.float32)


class _Batch(torch.nn.Module):
    """A batch's strokes as unbounded parameters; `geometry()` maps them into the limits.

    Chord midpoint M = anchor + move tanh(p_mid); half chord h = (length / 2) tanh(p_half);
    start P0 = M - h, end P2 = M + h, middle P1 = P0 + (P2 - P0) sigmoid(p_bend) (in the box
    spanned by start and end); radii in [r_min, r_cap]; grey in (0, 1). Control points are
    kept on the canvas. After `snap`, radii and greys are fixed to their levels.
    """

    def __init__(self, anchor, half, grey, radius, r_min, r_cap, move, length, size):
        super().__init__()
        self.register_buffer("anchor", anchor)
        self.r_min, self.r_cap, self.move, self.length = r_min, r_cap, move, length
        self.register_buffer("size", size)
        n = anchor.shape[0]
        frac = torch.clamp((radius - r_min) / (r_cap - r_min), 0.05, 0.95)
        self.p_mid = torch.nn.Parameter(torch.zeros_like(anchor))
        self.p_half = torch.nn.Parameter(torch.atanh(torch.clamp(2 * half / length, -0.95, 0.95)))
        self.p_bend = torch.nn.Parameter(torch.zeros_like(anchor))
        self.p_radii = torch.nn.Parameter(torch.logit(frac).expand(n, 2).clone())
        self.p_grey = torch.nn.Parameter(torch.logit(torch.clamp(grey, 0.02, 0.98)))
        self.fixed = None  # (radii, greys) once snapped

    def shape_parameters(self):
        return [self.p_mid, self.p_half, self.p_bend]

    def geometry(self):
        mid = self.anchor + self.move * torch.tanh(self.p_mid)
        half = 0.5 * self.length * torch.tanh(self.p_half)
        p0 = torch.minimum(torch.clamp(mid - half, min=0.0), self.size)
        p2 = torch.minimum(torch.clamp(mid + half, min=0.0), self.size)
        p1 = p0 + (p2 - p0) * torch.sigmoid(self.p_bend)
        if self.fixed is not None:
            return torch.stack([p0, p1, p2], dim=1), *self.fixed
        radii = self.r_min + (self.r_cap - self.r_min) * torch.sigmoid(self.p_radii)
        return torch.stack([p0, p1, p2], dim=1), radii, torch.sigmoid(self.p_grey)

    @torch.no_grad()
    def snap(self, grey_levels, radius_levels):
        """Fix greys to the nearest level and radii to the nearest level in log scale."""
        _, radii, greys = self.geometry()
        if grey_levels is not None:
            greys = grey_levels[(greys[:, None] - grey_levels).abs().argmin(1)]
        if radius_levels is not None:
            near = (radii[..., None].log() - radius_levels.log()).abs().argmin(-1)
            radii = radius_levels[near]
        self.fixed = (radii, greys)


def _fit_batch(target, canvas, count, r_cap, config, rng, dev, levels):
    """Place and optimise one batch of `count` strokes over `canvas`; numpy results (px).

    With `levels` (grey levels, radius levels in px; either may be None), greys and radii
    are then snapped to them and the strokes' shapes optimised again around the snapped
    values, so that the strokes painted later see (and make up for) the quantised ones.
    """
    shape = target.shape
    r_min = min(config.min_radius, 0.5 * r_cap)
    length = min(config.length_per_radius * r_cap, float(max(shape)))
    move = r_cap
    anchor, half, grey0 = _place(target, canvas, count, r_cap, rng)
    # Coarse grid: the cap spans >= min_grid_radius grid pixels (power-of-two factor).
    f = int(2 ** max(0, np.floor(np.log2(r_cap / config.min_grid_radius))))
    f = max(1, min(f, min(shape) // 8))
    grid_shape = (shape[0] // f, shape[1] // f)
    as_t = lambda x: torch.as_tensor(np.ascontiguousarray(x), dtype=torch.float32,  # noqa: E731
                                     device=dev)
    tgt = as_t(_downsample(target, f)).reshape(-1)
    base = as_t(_downsample(canvas, f)).reshape(-1)
    model = _Batch(as_t(anchor), as_t(half), as_t(grey0), torch.tensor(0.6 * r_cap), r_min,
                   r_cap, move, length, as_t([shape[1], shape[0]])).to(dev)
    grey_levels, radius_levels = (None, None) if levels is None else \
        (None if x is None else as_t(x) for x in levels)
    # Each stroke's footprint stays within anchor +- reach: evaluate it there only.
    r_reach = r_cap
    if radius_levels is not None and bool((radius_levels >= r_cap).any()):
        r_reach = float(radius_levels[radius_levels >= r_cap].min())
    reach = move + 0.5 * length + r_reach + 3 * config.softness * f
    pts, index = _windows(anchor, reach, grid_shape, f, dev)
    n_pix = tgt.numel()

    def optimise(parameters, iterations):
        opt = torch.optim.Adam(parameters, lr=config.lr)
        for _ in range(iterations):
            opt.zero_grad(set_to_none=True)
            ctrl, radii, greys = model.geometry()
            alpha = coverage(swept_disc_sdf(ctrl, radii, pts, config.segments),
                             config.softness * f)
            if index is not None:  # scatter window coverage onto the grid
                alpha = torch.zeros(count, n_pix, device=dev).scatter(1, index, alpha)
            loss = ((composite(alpha, greys, base) - tgt) ** 2).mean()
            loss.backward()
            opt.step()

    optimise(list(model.parameters()), config.iterations)
    if levels is not None:
        model.snap(grey_levels, radius_levels)
        optimise(model.shape_parameters(), config.polish)
    with torch.no_grad():
        ctrl, radii, greys = model.geometry()
    return ctrl.cpu().numpy(), radii.cpu().numpy(), greys.cpu().numpy()


def _windows(anchor: np.ndarray, reach: float, grid_shape, f: int, dev):
    """Pixel centres (working px) of a grid window around each anchor that holds everything
    within `reach` of it, shifted inside the grid, and their flat grid indices; (all
    centres, None) when the window is the whole grid."""
    rows, cols = grid_shape
    side = int(np.ceil(2 * reach / f)) + 2
    side_r, side_c = min(side, rows), min(side, cols)
    if side_r * side_c == rows * cols:
        return pixel_centres(grid_shape, device=dev) * f, None
    n = len(anchor)
    j0 = np.clip(np.floor(anchor[:, 0] / f - side_c / 2).astype(int), 0, cols - side_c)
    i0 = np.clip(np.floor(anchor[:, 1] / f - side_r / 2).astype(int), 0, rows - side_r)
    jj = (j0[:, None, None] + np.arange(side_c)[None, None, :]).repeat(side_r, 1).reshape(n, -1)
    ii = (i0[:, None, None] + np.arange(side_r)[None, :, None]).repeat(side_c, 2).reshape(n, -1)
    pts = np.stack([(jj + 0.5) * f, (ii + 0.5) * f], axis=-1)
    return (torch.as_tensor(pts, dtype=torch.float32, device=dev),
            torch.as_tensor(ii * cols + jj, dtype=torch.int64, device=dev))


def _downsample(image: np.ndarray, f: int) -> np.ndarray:
    """Mean over f x f blocks (the grid pixel's area), cropping a ragged edge."""
    if f == 1:
        return image
    rows, cols = image.shape[0] // f, image.shape[1] // f
    return image[:rows * f, :cols * f].reshape(rows, f, cols, f).mean(axis=(1, 3))


def _place(target, canvas, count, r_cap, rng):
    """Anchors (count, 2) where a stroke of radius ~r_cap removes the most squared error,
    half chords along the target's isophotes there, and the target's local mean grey.

    Gain of an ideal disc at x: sum over it of (canvas - target)^2 minus the target's own
    variance there (a flat grey cannot do better), both as Gaussian-weighted local means.
    """
    sigma = max(0.6 * r_cap, 0.7)
    blur = lambda x: cv2.GaussianBlur(x, (0, 0), sigma, borderType=cv2.BORDER_REFLECT)  # noqa
    mean_t = blur(target)
    gain = blur((canvas - target) ** 2) - (blur(target * target) - mean_t ** 2)
    gx = cv2.Sobel(mean_t, cv2.CV_32F, 1, 0, ksize=3)
    gy = cv2.Sobel(mean_t, cv2.CV_32F, 0, 1, ksize=3)
    jxx, jxy, jyy = blur(gx * gx), blur(gx * gy), blur(gy * gy)
    rows, cols = target.shape
    vv, uu = np.mgrid[0:rows, 0:cols]
    gain = gain.copy()
    keep_out = min(1.5 * r_cap, 0.5 * np.sqrt(rows * cols / count))
    anchors, halves, greys = [], [], []
    for _ in range(count):
        i, j = np.unravel_index(int(np.argmax(gain)), gain.shape)
        # Isophote = across the dominant gradient; random where the image has no direction.
        angle = 0.5 * np.arctan2(2 * jxy[i, j], jxx[i, j] - jyy[i, j]) + np.pi / 2
        coherence = np.hypot(jxx[i, j] - jyy[i, j], 2 * jxy[i, j]) / (jxx[i, j] + jyy[i, j] + 1e-9)
        if coherence < 0.3:
            angle = rng.uniform(0, np.pi)
        angle += rng.normal(0, 0.1)
        anchors.append([j + 0.5 + rng.uniform(-0.5, 0.5), i + 0.5 + rng.uniform(-0.5, 0.5)])
        halves.append(1.2 * r_cap * np.array([np.cos(angle), np.sin(angle)]))
        greys.append(mean_t[i, j])
        near = (uu - j) ** 2 + (vv - i) ** 2 <= keep_out ** 2
        gain[near] = -np.inf
    return np.array(anchors), np.array(halves), np.array(greys)
