"""Contact sheets: stroke images tiled into one PNG for a person to check by eye.

Used for extracted sheets (each stroke beside its raw crop) and for the VAE's catalogues
(originals beside reconstructions, sample grids, interpolation strips, latent traversals:
one row per dimension with `ncols` steps and a label per tile). Tiles are enlarged with
nearest-neighbour sampling so single pixels stay visible, and framed in mid grey so white
paper is told apart from the gaps.
"""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np

from common.atomic import atomic_path

GAP = 4  # px between tiles
FRAME = 0.6  # grey of gaps and frames
MIN_TILE = 96  # px: tiles are enlarged by a whole factor to at least this height


def contact_sheet_array(images, ncols: int = 10, labels=None, pairs=None, scale: int | None = None,
                        title: str | None = None) -> np.ndarray:
    """The contact sheet as a uint8 grey array. `images` (N, H, W) in [0, 1] (1 = white);
    `pairs` (N, H', W') shown to the right of each image (e.g. its reconstruction);
    `labels` N strings drawn under the tiles; `title` one line above them all."""
    images = _as_stack(images, "images")
    n, h, w = images.shape
    if pairs is not None:
        pairs = _as_stack(pairs, "pairs")
        if len(pairs) != n or pairs.shape[1] != h:
            raise ValueError(f"pairs must be {n} images of height {h} like `images`, got shape {pairs.shape}")
    if labels is not None and len(labels) != n:
        raise ValueError(f"got {len(labels)} labels for {n} images")
    if ncols < 1:
        raise ValueError(f"ncols must be >= 1, got {ncols}")
    k = scale or max(1, math.ceil(MIN_TILE / h))
    tile_w = (w + (pairs.shape[2] + 1 if pairs is not None else 0)) * k
    label_h = 16 if labels is not None else 0
    title_h = 24 if title else 0
    ncols = min(ncols, n)
    nrows = math.ceil(n / ncols)
    sheet = np.full((title_h + GAP + nrows * (h * k + label_h + GAP), GAP + ncols * (tile_w + GAP)),
                    FRAME)
    for i in range(n):
        r, c = divmod(i, ncols)
        y, x = title_h + GAP + r * (h * k + label_h + GAP), GAP + c * (tile_w + GAP)
        sheet[y:y + h * k, x:x + w * k] = np.kron(images[i], np.ones((k, k)))
        if pairs is not None:
            x2 = x + (w + 1) * k
            sheet[y:y + h * k, x2:x2 + pairs.shape[2] * k] = np.kron(pairs[i], np.ones((k, k)))
    out = np.round(np.clip(sheet, 0, 1) * 255).astype(np.uint8)
    font = cv2.FONT_HERSHEY_SIMPLEX
    for i in range(n if labels is not None else 0):
        r, c = divmod(i, ncols)
        y = title_h + GAP + r * (h * k + label_h + GAP) + h * k + 12
        cv2.putText(out, str(labels[i])[: max(1, tile_w // 7)], (GAP + c * (tile_w + GAP) + 2, y),
                    font, 0.4, 0, 1, cv2.LINE_AA)
    if title:
        cv2.putText(out, title, (GAP, 17), font, 0.5, 0, 1, cv2.LINE_AA)
    return out


def contact_sheet(images, path: str | Path, ncols: int = 10, labels=None, pairs=None,
                  scale: int | None = None, title: str | None = None) -> Path:
    """Write the contact sheet of `images` (see `contact_sheet_array`) as a PNG at `path`."""
    out = contact_sheet_array(images, ncols, labels, pairs, scale, title)
    path = Path(path)
    with atomic_path(path) as tmp:
        if not cv2.imwrite(str(tmp), out):
            raise OSError(f"{path}: could not write the PNG")
    return path


def _as_stack(images, name: str) -> np.ndarray:
    a = np.asarray(images, dtype=np.float64)
    if a.ndim != 3 or 0 in a.shape:
        raise ValueError(f"{name} must be an (N, H, W) array of grey images, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} contain NaN or infinity")
    return a
