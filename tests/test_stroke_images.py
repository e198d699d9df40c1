"""Stroke image readers and writers, synthetic strokes, and contact sheets."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from learn.contact_sheet import contact_sheet, contact_sheet_array
from learn.stroke_images import (load_image_folder, load_stroke_array, load_stroke_images,
                                 parse_size, save_image_folder, save_stroke_array)
from learn.synthetic_scans import synthetic_strokes


def test_npy_and_folder_round_trips(tmp_path):
    images = synthetic_strokes(5, (16, 32), seed=2)
    save_stroke_array(tmp_path / "s.npy", images)
    assert np.array_equal(load_stroke_images(tmp_path / "s.npy"), images)
    save_image_folder(tmp_path / "png", images)
    back, names = load_image_folder(tmp_path / "png")
    assert names == [f"stroke_{i:03d}.png" for i in range(5)]
    assert np.abs(back - images).max() <= 0.5 / 255 + 1e-12  # 8-bit rounding only
    # Another resolution of the same aspect ratio is resampled to the requested size.
    big, _ = load_image_folder(tmp_path / "png", size=(8, 16))
    assert big.shape == (5, 8, 16)


def test_synthetic_strokes_follow_the_artist_convention():
    images = synthetic_strokes(40, (16, 32), seed=0, wide_fraction=0.0)
    assert images.shape == (40, 16, 32) and images.min() >= 0.0 and images.max() <= 1.0
    assert images[:, :, :8].min() == 1.0 and images[:, :, 24:].min() == 1.0  # cell in the centre
    assert (images < 0.5).any(axis=(1, 2)).all()  # every image holds a stroke
    wide = synthetic_strokes(40, (16, 32), seed=0, wide_fraction=1.0)
    assert (wide[:, :, :8] < 0.5).any() or (wide[:, :, 24:] < 0.5).any()


def test_bad_files_are_named(tmp_path):
    np.save(tmp_path / "bad.npy", np.full((2, 16, 32), 2.0))
    with pytest.raises(ValueError, match=r"bad\.npy: image 0 has values outside \[0, 1\]"):
        load_stroke_array(tmp_path / "bad.npy")
    (tmp_path / "text.npy").write_text("hello")
    with pytest.raises(ValueError, match="text.npy: not a numpy"):
        load_stroke_array(tmp_path / "text.npy")
    folder = tmp_path / "mixed"
    folder.mkdir()
    cv2.imwrite(str(folder / "a.png"), np.full((16, 32), 255, np.uint8))
    cv2.imwrite(str(folder / "b.png"), np.full((16, 16), 255, np.uint8))
    with pytest.raises(ValueError, match="b.png: image is 16x16, expected the aspect ratio of 16x32"):
        load_image_folder(folder)
    with pytest.raises(FileNotFoundError, match="nothing.npy"):
        load_stroke_images(tmp_path / "nothing.npy")
    with pytest.raises(ValueError, match="expected ROWSxCOLS"):
        parse_size("16by32")
    assert parse_size("32x64") == (32, 64)


def test_contact_sheet_places_tiles_and_pairs(tmp_path):
    images = np.ones((5, 4, 8))
    images[:, 1, 2] = 0.0  # one ink pixel per image
    pairs = 1.0 - images
    sheet = contact_sheet_array(images, ncols=2, pairs=pairs, scale=3, labels=list("abcde"))
    # 3 rows x 2 columns of tiles; each tile is the image, a gap and its pair, scaled 3x.
    tile_w, tile_h = (8 + 1 + 8) * 3, 4 * 3
    assert sheet.shape[1] == 4 + 2 * (tile_w + 4)
    y, x = 4, 4  # first tile's corner
    tile = sheet[y:y + tile_h, x:x + 8 * 3]
    assert (tile[3:6, 6:9] == 0).all() and tile.sum() == 255 * (tile.size - 9)
    pair = sheet[y:y + tile_h, x + 9 * 3:x + 17 * 3]
    assert (pair[3:6, 6:9] == 255).all() and (pair == 255).sum() == 9
    path = contact_sheet(images, tmp_path / "c.png", ncols=3, title="test")
    assert cv2.imread(str(path), cv2.IMREAD_GRAYSCALE).shape[0] > 2 * 4 * 24
    with pytest.raises(ValueError, match="3 labels for 5 images"):
        contact_sheet_array(images, labels=["a", "b", "c"])
    with pytest.raises(ValueError, match="pairs must be 5 images"):
        contact_sheet_array(images, pairs=pairs[:2])
