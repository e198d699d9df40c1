"""Stroke images in and out: the artist's .npy arrays and folders of image files.

Every reader returns the one in-memory form, a float64 array (N, H, W) in [0, 1] with
1.0 = white paper and 0.0 = full ink (the artist arrays' convention; see learn/sheets.py for
what one pixel means), so the VAE, the catalogues and the tracer never see file formats.
"""

from __future__ import annotations

import re
from pathlib import Path

import cv2
import numpy as np

from common.atomic import atomic_path
from common.errors import UserError

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp")


class StrokeImageError(UserError, ValueError):
    """Stroke images that cannot be used: the message names the file or image and why."""


def parse_size(text: str) -> tuple[int, int]:
    """'16x32' -> (16, 32): rows x columns."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m or int(m[1]) < 1 or int(m[2]) < 1:
        raise StrokeImageError(f"image size {text!r}: expected ROWSxCOLS, e.g. 16x32")
    return int(m[1]), int(m[2])


def check_images(images: np.ndarray, source: str) -> np.ndarray:
    """`images` as float64 (N, H, W) in [0, 1], or a ValueError naming `source`."""
    a = np.asarray(images)
    if a.ndim == 2:
        a = a[None]
    if a.ndim != 3 or 0 in a.shape:
        raise StrokeImageError(f"{source}: expected stroke images as an (N, H, W) array, got shape {a.shape}")
    if not np.issubdtype(a.dtype, np.number):
        raise StrokeImageError(f"{source}: expected numeric grey values, got dtype {a.dtype}")
    a = a.astype(np.float64)
    if not np.all(np.isfinite(a)):
        raise StrokeImageError(f"{source}: image {int(np.argwhere(~np.isfinite(a))[0, 0])} contains NaN or infinity")
    if a.min() < 0.0 or a.max() > 1.0:
        bad = int(np.argwhere((a < 0) | (a > 1))[0, 0])
        raise StrokeImageError(f"{source}: image {bad} has values outside [0, 1] (range {a.min():g}.."
                         f"{a.max():g}); expected 1.0 = white paper, 0.0 = full ink")
    return a


def load_stroke_array(path: str | Path) -> np.ndarray:
    """The artist's (N, H, W) float array saved with numpy (.npy)."""
    path = Path(path)
    try:
        a = np.load(path, allow_pickle=False)
    except (OSError, ValueError) as exc:
        raise StrokeImageError(f"{path}: not a numpy .npy array of stroke images ({exc})") from None
    return check_images(a, str(path))


def load_image_folder(folder: str | Path, size: tuple[int, int] | None = None):
    """Every image file in `folder` (sorted by name) as grey (N, H, W); returns (images, names).
    Images of another size are resampled to `size` (default: the first image's) when their
    aspect ratio matches within 2%."""
    folder = Path(folder)
    files = sorted(p for p in folder.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
    if not files:
        raise StrokeImageError(f"{folder}: no image files ({', '.join(IMAGE_SUFFIXES)}) in this folder")
    images = []
    for p in files:
        img = cv2.imread(str(p), cv2.IMREAD_GRAYSCALE | cv2.IMREAD_ANYDEPTH)
        if img is None:
            raise StrokeImageError(f"{p}: cannot read it as an image")
        img = img.astype(np.float64) / (65535.0 if img.dtype == np.uint16 else 255.0)
        size = size or img.shape
        if img.shape != tuple(size):
            if abs(img.shape[1] / img.shape[0] / (size[1] / size[0]) - 1) > 0.02:
                raise StrokeImageError(f"{p}: image is {img.shape[0]}x{img.shape[1]}, expected the aspect "
                                 f"ratio of {size[0]}x{size[1]}")
            img = cv2.resize(img, (size[1], size[0]), interpolation=cv2.INTER_AREA)
        images.append(img)
    return check_images(np.stack(images), str(folder)), [p.name for p in files]


def load_stroke_images(path: str | Path, size: tuple[int, int] | None = None) -> np.ndarray:
    """Stroke images from a .npy array or a folder of image files."""
    path = Path(path)
    if path.is_dir():
        return load_image_folder(path, size)[0]
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such stroke image file or folder")
    images = load_stroke_array(path)
    if size is not None and images.shape[1:] != tuple(size):
        raise StrokeImageError(f"{path}: images are {images.shape[1]}x{images.shape[2]}, expected "
                         f"{size[0]}x{size[1]}")
    return images


def save_stroke_array(path: str | Path, images: np.ndarray) -> Path:
    """Write (N, H, W) stroke images as a float64 .npy array (atomically)."""
    images = check_images(images, str(path))
    path = Path(path)
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            np.save(f, images)
    return path


def save_image_folder(folder: str | Path, images: np.ndarray, stem: str = "stroke") -> list[Path]:
    """Write each image as an 8-bit PNG `<stem>_<index>.png` (atomically, one by one)."""
    images = check_images(images, str(folder))
    folder = Path(folder)
    width = max(3, len(str(len(images) - 1)))
    paths = []
    for i, img in enumerate(images):
        path = folder / f"{stem}_{i:0{width}d}.png"
        with atomic_path(path) as tmp:
            if not cv2.imwrite(str(tmp), np.round(img * 255).astype(np.uint8)):
                raise OSError(f"{path}: could not write the PNG")
        paths.append(path)
    return paths
