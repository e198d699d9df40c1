"""Training motions varied in ways the artist could have moved: the model sees a new
variant of each motion every epoch.

With under 300 training motions and 541 numbers per motion, the VAE otherwise learns the
training set by heart (500 epochs: held-out tip error 5.6 mm against 0.7 mm on the
training motions). Three
variations, each applied to the whole motion (positions and brush orientation together):

* turned about the paper normal through the cell centre by up to `rotate` (rad): the same
  stroke painted with the sheet turned a little. The artist's lean points to one side (its
  azimuth spans about 30 to 120 deg), so the turn stays small; a mirror image would lean
  the brush the other way (a left-handed artist) and is not used;
* moved in the paper plane by up to `shift` (m) along x and y: the same stroke placed
  elsewhere in its cell (the recorded strokes' centroids spread about +-11 mm);
* re-timed by a smooth monotone warp of the frame index, u -> u + a sin(pi u) / pi with
  |a| <= `warp` (< 1, so the order of the frames is kept): the same path at another speed
  profile (the recordings have no time base, and their longer strokes were undersampled at
  random, so the frame index is already a random re-timing). Between frames the 6-D
  columns are interpolated linearly: neighbouring frames differ by about 0.5 deg (median),
  and decoding orthonormalises them anyway.

Measured on the artist's motions, held-out tip RMS / orientation error, latent 8, one seed.
With 500 epochs on a plain random split: no augmentation 5.65 mm / 8.1 deg; turns of 15 deg
5.28 / 7.2; plus shifts of 3 mm 4.88 / 7.0; plus warps of 0.3 4.46 / 5.8; turns of 30 deg,
shifts of 5 mm, warps of 0.3 (the defaults) 4.25 / 4.9 (PCA 5.06 / 9.1). With the default
training (1500 epochs, stratified split): no augmentation 6.53 / 7.85, the defaults 5.19 /
5.79 (PCA 6.57 / 7.99; `benchmarks/train_motion_model.py --ablation`).
"""

from __future__ import annotations

import numpy as np


def augment(sequences: np.ndarray, rng: np.random.Generator, rotate: float = 0.0,
            shift: float = 0.0, warp: float = 0.0) -> np.ndarray:
    """A random variant of each (N, F, 9) raw sequence (m and 6-D; see `representation`)."""
    out = np.array(sequences, dtype=float)
    n, frames, _ = out.shape
    if rotate:
        angle = rng.uniform(-rotate, rotate, size=(n, 1))
        c, s = np.cos(angle), np.sin(angle)
        for k in (0, 3, 6):  # the tip, R's first column, R's second: each turned about z
            x, y = out[:, :, k].copy(), out[:, :, k + 1].copy()
            out[:, :, k], out[:, :, k + 1] = c * x - s * y, s * x + c * y
    if shift:
        out[:, :, :2] += rng.uniform(-shift, shift, size=(n, 1, 2))
    if warp:
        if not 0.0 < warp < 1.0:
            raise ValueError(f"warp {warp}: expected 0 <= warp < 1 (a monotone re-timing)")
        u = np.linspace(0.0, 1.0, frames)
        a = rng.uniform(-warp, warp, size=(n, 1))
        at = (u + a * np.sin(np.pi * u) / np.pi) * (frames - 1)
        i0 = np.clip(np.floor(at).astype(int), 0, frames - 2)
        w = (at - i0)[:, :, None]
        rows = np.arange(n)[:, None]
        out = out[rows, i0] * (1 - w) + out[rows, i0 + 1] * w
    return out
