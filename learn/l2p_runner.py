"""Run a Learning to Paint actor + neural renderer on an image, as its test script does,
and keep the actions (which that script does not save) so the robot can paint them.

The procedure follows the reference test script:

- the canvas starts black (zeros); the image is read as BGR and resized to 128 x 128;
- each step the actor sees (canvas, image, step / max_step, row and column coordinates in
  [0, 1]) = 9 channels and emits 5 strokes; the neural renderer turns each stroke's first
  10 numbers into an opacity a, and the canvas becomes canvas (1 - a) + a colour, stroke
  after stroke;
- with divide d > 1 the script halves max_step, paints max_step / 2 steps on the whole
  canvas, resizes that canvas to 128 d px, cuts it and the image into d x d patches and
  paints every patch for max_step / 2 more steps, all patches as one batch.

The actions are laid out as `planner.strokes.readers.l2p` reads them: steps x 65 rows, the whole-
canvas steps first, then per patch step one row per patch (patch = row block x d + column
block). `replay` paints such rows again with the renderer; the runner's own canvas is what
it must give back. The script's seam smoothing of saved patch pictures is a display filter
and is left out of the canvas.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
import torch
from tqdm import tqdm

from learn.l2p_model import SIZE, STROKE_NUMBERS, STROKES_PER_STEP, Actor, Renderer


@dataclass(frozen=True)
class L2PRun:
    """A painted picture and the actions that painted it."""

    actions: np.ndarray  # (rows, 65) in the reader's layout
    canvas: np.ndarray  # (128 d, 128 d, 3) BGR in [0, 1]: the renderer's picture
    divide: int
    max_step: int  # as given to the test script (before halving)


def phase_steps(max_step: int, divide: int) -> int:
    """Steps per phase: the script halves max_step when it divides."""
    return max_step // 2 if divide != 1 else max_step


def paint(actions: torch.Tensor, canvas: torch.Tensor, renderer: Renderer) -> torch.Tensor:
    """Paint one step: actions (B, 65) over canvases (B, 3, 128, 128), stroke by stroke."""
    strokes = actions.reshape(-1, STROKE_NUMBERS)
    alpha = (1.0 - renderer(strokes[:, :10])).reshape(-1, STROKES_PER_STEP, 1, SIZE, SIZE)
    colour = strokes[:, 10:].reshape(-1, STROKES_PER_STEP, 3, 1, 1)
    for k in range(STROKES_PER_STEP):
        canvas = canvas * (1 - alpha[:, k]) + alpha[:, k] * colour[:, k]
    return canvas


def coordinates(n: int, device) -> torch.Tensor:
    """(n, 2, 128, 128): row / 127 and column / 127 (CoordConv channels)."""
    ramp = torch.arange(SIZE, dtype=torch.float32, device=device) / (SIZE - 1)
    rows, cols = torch.meshgrid(ramp, ramp, indexing="ij")
    return torch.stack([rows, cols])[None].expand(n, 2, SIZE, SIZE)


def to_patches(image: np.ndarray, divide: int) -> np.ndarray:
    """(128 d, 128 d, C) -> (d * d, C, 128, 128), patch = row block * d + column block."""
    c = image.shape[2]
    x = image.reshape(divide, SIZE, divide, SIZE, c).transpose(0, 2, 4, 1, 3)
    return np.ascontiguousarray(x.reshape(divide * divide, c, SIZE, SIZE))


def from_patches(patches: np.ndarray, divide: int) -> np.ndarray:
    """Inverse of `to_patches`: (d * d, C, 128, 128) -> (128 d, 128 d, C)."""
    c = patches.shape[1]
    x = patches.reshape(divide, divide, c, SIZE, SIZE).transpose(0, 3, 1, 4, 2)
    return x.reshape(divide * SIZE, divide * SIZE, c)


def _bgr(image: np.ndarray) -> np.ndarray:
    """uint8 BGR / grey image -> float32 BGR in [0, 1] (H, W, 3)."""
    image = np.asarray(image)
    if image.ndim == 2:
        image = np.repeat(image[..., None], 3, axis=2)
    if image.ndim != 3 or image.shape[2] != 3:
        raise ValueError(f"expected a grey or 3-channel BGR image, got shape {image.shape}")
    if image.dtype != np.uint8:
        raise ValueError(f"expected 8-bit pixels (as cv2.imread gives), got {image.dtype}")
    return image


def run_l2p(image: np.ndarray, actor: Actor, renderer: Renderer, max_step: int = 40,
            divide: int = 4, device=None, progress: bool = True) -> L2PRun:
    """Paint `image` (uint8, BGR as cv2.imread reads it, or grey) like the test script."""
    if max_step < 1 or (divide != 1 and max_step < 2):
        raise ValueError(f"max_step must be >= 1 (>= 2 with divide > 1), got {max_step}")
    if divide < 1:
        raise ValueError(f"divide must be >= 1, got {divide}")
    device = torch.device(device or ("cuda" if torch.cuda.is_available() else "cpu"))
    actor, renderer = actor.to(device).eval(), renderer.to(device).eval()
    img = _bgr(image)
    as_t = lambda a: torch.as_tensor(a, device=device).float()  # noqa: E731
    target = as_t(cv2.resize(img, (SIZE, SIZE)).transpose(2, 0, 1)[None]) / 255.0
    steps = phase_steps(max_step, divide)
    rows = []
    bar = tqdm(total=steps * (2 if divide != 1 else 1), desc="Learning to Paint",
               unit="step", disable=not progress)
    with torch.no_grad():
        canvas = torch.zeros(1, 3, SIZE, SIZE, device=device)
        canvas = _phase(actor, renderer, canvas, target, steps, rows, bar)
        if divide != 1:
            whole = canvas[0].cpu().numpy().transpose(1, 2, 0)
            big = cv2.resize(whole, (SIZE * divide, SIZE * divide))
            patch_img = to_patches(cv2.resize(img, (SIZE * divide, SIZE * divide)), divide)
            canvas = _phase(actor, renderer, as_t(to_patches(big, divide)),
                            as_t(patch_img) / 255.0, steps, rows, bar)
    bar.close()
    patches = canvas.cpu().numpy()
    out = from_patches(patches, divide) if divide != 1 else patches[0].transpose(1, 2, 0)
    return L2PRun(np.concatenate(rows), out, divide, max_step)


def _phase(actor, renderer, canvas, target, steps, rows, bar):
    n = canvas.shape[0]
    coord = coordinates(n, canvas.device)
    for i in range(steps):
        step = torch.full((n, 1, SIZE, SIZE), i / steps, device=canvas.device)
        actions = actor(torch.cat([canvas, target, step, coord], 1))
        canvas = paint(actions, canvas, renderer)
        rows.append(actions.cpu().numpy())
        bar.update(1)
    return canvas


def replay(actions: np.ndarray, renderer: Renderer, max_step: int, divide: int,
           device="cpu") -> np.ndarray:
    """Paint exported actions again with the renderer, one stroke at a time in the rows'
    order, on a black canvas resized and cut into patches as the run does; the picture."""
    actions = np.asarray(actions, dtype=np.float32).reshape(-1, STROKES_PER_STEP * STROKE_NUMBERS)
    steps = phase_steps(max_step, divide)
    n_patch = divide * divide if divide != 1 else 0
    if len(actions) != steps * (1 + n_patch):
        raise ValueError(f"{len(actions)} action rows, expected {steps * (1 + n_patch)} for "
                         f"max_step={max_step}, divide={divide}")
    renderer = renderer.to(device).eval()
    as_t = lambda a: torch.as_tensor(a, device=device).float()  # noqa: E731

    def stroke_by_stroke(canvas, row):
        for stroke in row.reshape(STROKES_PER_STEP, STROKE_NUMBERS):
            alpha = 1.0 - renderer(as_t(stroke[None, :10]))[:, None]
            canvas = canvas * (1 - alpha) + alpha * as_t(stroke[10:]).reshape(1, 3, 1, 1)
        return canvas

    with torch.no_grad():
        canvas = torch.zeros(1, 3, SIZE, SIZE, device=device)
        for row in actions[:steps]:
            canvas = stroke_by_stroke(canvas, row)
        if divide == 1:
            return canvas[0].cpu().numpy().transpose(1, 2, 0)
        whole = canvas[0].cpu().numpy().transpose(1, 2, 0)
        patches = [as_t(p[None]) for p in
                   to_patches(cv2.resize(whole, (SIZE * divide, SIZE * divide)), divide)]
        for step in range(steps):
            for p in range(n_patch):
                patches[p] = stroke_by_stroke(patches[p], actions[steps + step * n_patch + p])
    return from_patches(torch.cat(patches).cpu().numpy(), divide)
