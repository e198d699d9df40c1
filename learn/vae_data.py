"""Stroke images as the VAE sees them: cleaned paper, padded, as ink, split once.

The artist's arrays use 1.0 = white paper, 0.0 = full ink, with a paper background of about
0.97. Summed BCE against such soft targets can never go below their entropy (about 85 nats
per 16 x 32 image here, all of it paper grain), so, like the seed repository, pixels
lighter than `white` (0.9) are set to exactly 1.0 first; that leaves about 27 nats of
irreducible entropy in the strokes themselves. The model then sees ink = 1 - image.

That entropy is heavy-tailed from stroke to stroke, so a plain random 80/20 split moves the
held-out -ELBO by several nats: seed 0 holds out 32.9 nats per image, the most of 200 seeds
(mean 26.9, sd 2.2). `split_indices` can therefore stratify by it.
"""

from __future__ import annotations

import hashlib

import numpy as np

from learn.stroke_images import StrokeImageError

#: Pixels lighter than this are paper (the seed repository's threshold).
WHITE = 0.9


def clean_paper(images: np.ndarray, white: float = WHITE) -> np.ndarray:
    """Copy of `images` (N, H, W), 1 = white, with every pixel above `white` set to 1.0."""
    images = np.array(images, dtype=np.float64)
    if images.ndim != 3:
        raise ValueError(f"stroke images must be an (N, H, W) array, got shape {images.shape}")
    if not np.all(np.isfinite(images)) or images.min() < 0.0 or images.max() > 1.0:
        raise ValueError("stroke images must be finite grey values in [0, 1] "
                         "(1 = white paper, 0 = full ink)")
    images[images > white] = 1.0
    return images


def pad_to(images: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Centre (N, h, w) images on white (1.0) paper of `size` = (H, W) >= (h, w)."""
    h, w = images.shape[1:]
    H, W = size
    if h > H or w > W:
        raise StrokeImageError(f"stroke images are {h}x{w} but the model input is {H}x{W}: "
                         f"resize the images (they may only be padded, never cropped)")
    top, left = (H - h) // 2, (W - w) // 2
    return np.pad(images, ((0, 0), (top, H - h - top), (left, W - w - left)),
                  constant_values=1.0)


def unpad(images: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Inverse of `pad_to`: the central (h, w) = `size` region of (N, H, W) images."""
    H, W = images.shape[-2:]
    h, w = size
    top, left = (H - h) // 2, (W - w) // 2
    return images[..., top:top + h, left:left + w]


def to_ink(images: np.ndarray, size: tuple[int, int], white: float = WHITE) -> np.ndarray:
    """Model input (N, 1, H, W) float32 ink from artist-convention images (N, h, w)."""
    return (1.0 - pad_to(clean_paper(images, white), size))[:, None].astype(np.float32)


def irreducible_nats(ink: np.ndarray) -> np.ndarray:
    """Per image, the summed BCE no model can go below: the entropy of its soft pixels
    (N, ...) in [0, 1]; 0 for pixels that are exactly 0 or 1."""
    p = np.clip(np.asarray(ink, dtype=np.float64), 1e-12, 1 - 1e-12)
    h = -(p * np.log(p) + (1 - p) * np.log1p(-p))
    h[(ink <= 0) | (ink >= 1)] = 0.0
    return h.reshape(len(h), -1).sum(axis=1)


def split_indices(n: int, test_fraction: float = 0.2, seed: int = 0, strata=None):
    """Fixed random train / held-out split of n images: (train_idx, test_idx), sorted.

    With `strata` (one score per image), the images are sorted by it and cut into as many
    consecutive groups as there are held-out images, one drawn at random from each, so the
    held-out set spans the scores like the whole set (a plain random split of the artist's
    strokes can hold out far more ink than average: see `irreducible_nats`)."""
    if not 0.0 < test_fraction < 1.0:
        raise ValueError(f"test fraction must be in (0, 1), got {test_fraction}")
    n_test = int(round(n * test_fraction))
    if n_test < 1 or n_test >= n:
        raise ValueError(f"{n} images are too few to hold out {test_fraction:.0%} of them")
    rng = np.random.default_rng(seed)
    if strata is None:
        test = rng.permutation(n)[:n_test]
    else:
        groups = np.array_split(np.argsort(np.asarray(strata), kind="stable"), n_test)
        test = np.array([rng.choice(g) for g in groups])
    return np.setdiff1d(np.arange(n), test), np.sort(test)


def data_hash(images: np.ndarray) -> str:
    """sha256 of the images as float64 (shape included), to tie a checkpoint to its data."""
    a = np.ascontiguousarray(images, dtype=np.float64)
    h = hashlib.sha256(str(a.shape).encode())
    h.update(a.tobytes())
    return h.hexdigest()
