"""Scanned sheets -> stroke images: on a synthetic sheet whose strokes are known, and on the
artist's scanned sheet (no grid line, no printed index may survive)."""

from __future__ import annotations

import functools
import json

import cv2
import numpy as np
import pytest

from bristle.cli import main
from learn.sheet_grid import find_grid
from learn.sheets import extract_sheet
from learn.synthetic_scans import synthetic_sheet

DPI = 150.0


def _iou(a, b):
    a, b = a < 0.5, b < 0.5
    return (a & b).sum(axis=(-2, -1)) / (a | b).sum(axis=(-2, -1))


@pytest.fixture(scope="module")
def synthetic():
    sheet = synthetic_sheet(seed=0, dpi=DPI, skew_deg=0.4)
    return sheet, extract_sheet(sheet.image)


@functools.lru_cache(maxsize=1)
def _extract_real(path):
    return extract_sheet(path)


@pytest.fixture
def real(shared_data):
    return _extract_real(shared_data / "stroke_sheet_01.jpg")


def test_synthetic_sheet_strokes_match_the_drawn_ones(synthetic):
    sheet, ex = synthetic
    assert [(c.row, c.col, c.nrows, c.ncols) for c in ex.cells] == list(sheet.groups)
    assert any(c.ncols == 2 for c in ex.cells), "the merged 2 in x 4 in cell was found"
    assert ex.grid.ppi == pytest.approx(DPI, rel=0.02)
    for size, truth in sheet.truth.items():
        got = ex.images[size]
        assert got.shape == truth.shape and got.min() >= 0.0 and got.max() <= 1.0
        iou = _iou(got, truth)
        print(f"\n{size}: IoU of ink masks per stroke: min {iou.min():.3f}, median {np.median(iou):.3f}")
        assert iou.min() >= 0.85
        assert np.abs(got - truth).mean(axis=(1, 2)).max() <= 0.03
        # The strokes keep clear of the printed indices, so nothing may be left there.
        assert _corner_ink(truth, ex.cells).max() == 0.0
        assert _corner_ink(got, ex.cells).max() <= 0.02
        assert _edge_darkening(got, ex.cells) <= _edge_darkening(truth, ex.cells) + 0.01


def test_neighbours_ink_is_removed(synthetic):
    sheet, ex = synthetic
    k = 6  # synthetic_sheet's default `crossing` stroke reaches over its right border
    h = 32
    truth = sheet.truth[(h, 2 * h)]
    left = (2 * h - h) // 2
    assert truth[k, :, left + h - 1].min() < 0.5, "the crossing stroke does reach the border"
    # The neighbour's left edge column: no trace of the crossing stroke.
    assert ex.images[(h, 2 * h)][k + 1, :, left:left + 2].min() > 0.9


def test_a_line_missing_along_its_whole_length_merges_a_column():
    sheet = synthetic_sheet(seed=2, dpi=DPI, merged=tuple((r, 1) for r in range(5)), crossing=-1)
    ex = extract_sheet(sheet.image)
    assert [(c.row, c.col, c.nrows, c.ncols) for c in ex.cells] == list(sheet.groups)
    assert _iou(ex.images[(32, 64)], sheet.truth[(32, 64)]).min() >= 0.85


def test_cells_merged_vertically_are_turned_into_the_frame(synthetic):
    """The same sheet scanned a quarter turn clockwise: its 2 in x 4 in rectangle stands
    upright, and comes back turned to lie in the frame as drawn. (The scale bars now stand
    beside the grid, so the scale comes from the grid pitch.)"""
    sheet, _ = synthetic
    ex = extract_sheet(np.ascontiguousarray(np.rot90(sheet.image, -1)))
    assert ex.grid.ppi_source == "grid pitch" and ex.grid.ppi == pytest.approx(DPI, rel=0.02)
    tall = [k for k, c in enumerate(ex.cells) if (c.nrows, c.ncols) == (2, 1)]
    wide = [k for k, g in enumerate(sheet.groups) if g[2:] == (1, 2)]
    assert len(tall) == len(wide) == 1
    for size, truth in sheet.truth.items():
        assert _iou(ex.images[size][tall[0]], truth[wide[0]]) >= 0.85


def test_grid_corners_follow_a_turned_scan():
    skew = -1.0
    sheet = synthetic_sheet(seed=1, dpi=DPI, skew_deg=skew)
    grid = find_grid(sheet.image)
    h, w = sheet.image.shape
    turn = cv2.getRotationMatrix2D((w / 2, h / 2), skew, 1.0)  # how the page was turned
    cell, x0, y0 = 2 * DPI, 0.25 * DPI, 0.45 * DPI
    err = [np.linalg.norm(grid.corner(i, j) - turn @ [x0 + j * cell, y0 + i * cell, 1.0])
           for i in range(len(grid.rows)) for j in range(len(grid.cols))]
    assert max(err) <= 1.5  # px at 150 dpi: 0.01 in


def test_a_page_without_grid_is_refused():
    blank = np.full((1100, 850), 240, np.uint8)
    cv2.putText(blank, "no grid here", (100, 500), cv2.FONT_HERSHEY_SIMPLEX, 2, 0, 3)
    with pytest.raises(ValueError, match="blank.png: found .* grid lines"):
        extract_sheet(blank, source="blank.png")


def test_cli_extracts_both_sizes_and_a_contact_sheet(tmp_path, synthetic):
    sheet, _ = synthetic
    scan = tmp_path / "sheet.png"
    cv2.imwrite(str(scan), sheet.image)
    out = tmp_path / "out" / "strokes.npy"
    assert main(["strokes", "extract", str(scan), "--out", str(out),
                 "--contact", str(tmp_path / "check.png")]) == 0
    n = len(sheet.groups)
    assert np.load(tmp_path / "out" / "strokes_16x32.npy").shape == (n, 16, 32)
    assert np.load(tmp_path / "out" / "strokes_32x64.npy").shape == (n, 32, 64)
    meta = json.loads((tmp_path / "out" / "strokes_cells.json").read_text())
    assert len(meta["cells"]) == n and meta["ppi_source"] == "scale bar"
    assert cv2.imread(str(tmp_path / "check.png")) is not None
    assert main(["strokes", "extract", str(scan), "--out", str(out), "--size", "16x32"]) == 0
    assert np.load(out).shape == (n, 16, 32)
    assert main(["strokes", "extract", str(tmp_path / "missing.jpg"), "--out", str(out)]) == 1


def _areas(images, cells):
    """Each stroke's cell area within its frame (one cell = the frame's height)."""
    h, w = images.shape[1:]
    for img, cell in zip(images, cells):
        left = (w - cell.ncols * h) // 2
        yield img[:, left:left + cell.ncols * h]


def _ink(images):
    """Ink per pixel (px of full ink) beyond the paper's grain (grey 0.97 .. 1)."""
    return np.clip(0.97 - np.asarray(images), 0.0, None) / 0.97


def _corner_ink(images, cells):
    """Ink in the lower-right 0.3 in x 0.6 in of each cell area, where the index is printed."""
    h = images.shape[1]
    return np.array([_ink(a[h - int(0.3 * h / 2):, a.shape[1] - int(0.6 * h / 2):]).sum()
                     for a in _areas(images, cells)])


def _edge_darkening(images, cells) -> float:
    """How much darker a cell edge is than the paper just inside it (medians along the
    edge): a line residue darkens a whole edge, a stroke touching it only part."""
    worst = -1.0
    for a in _areas(images, cells):
        for edge, inner in ((a[0], a[2]), (a[-1], a[-3]), (a[:, 0], a[:, 2]), (a[:, -1], a[:, -3])):
            worst = max(worst, float(np.median(inner) - np.median(edge)))
    return worst


def test_real_sheet_gives_20_strokes(real):
    assert len(real.cells) == 20
    assert [c.index for c in real.cells] == list(range(1, 21))
    assert all(c.nrows == c.ncols == 1 for c in real.cells)
    assert real.grid.ppi == pytest.approx(400, rel=0.02)  # the scan's resolution
    for size, images in real.images.items():
        assert images.shape == (20, *size)
        # Paper either side of a square cell, as in the artist's arrays.
        left = (size[1] - size[0]) // 2
        assert images[:, :, :left].min() == 1.0 and images[:, :, left + size[0]:].min() == 1.0


def test_real_sheet_has_no_printed_index_left(real):
    """Before clean-up every cell has the index's ink in its corner; after, every cell has
    lost about one index's worth, and a cell whose corner held only the index has none."""
    for size in real.images:
        clean = _corner_ink(real.images[size], real.cells)
        raw = _corner_ink(real.raw[size], real.cells)
        total = np.array([_ink(a).sum() for a in _areas(real.images[size], real.cells)])
        print(f"\n{size}: corner ink before / after clean-up (px of full ink): "
              + " ".join(f"{r:.2f}/{c:.2f}" for r, c in zip(raw, clean)))
        index_ink = np.median(raw)
        assert index_ink > 0.1 * (size[0] / 16) ** 2  # the index is there to remove
        assert (raw - clean).min() >= 0.4 * index_ink  # every cell lost its index
        only_index = raw <= 1.5 * index_ink  # no stroke reaches into the corner
        assert only_index.sum() >= 15
        assert (clean[only_index] <= 0.05 * raw[only_index]).all()
        assert (clean[only_index] / total[only_index]).max() <= 0.001


def test_real_sheet_has_no_grid_line_left(real):
    for size in real.images:
        assert _edge_darkening(real.raw[size], real.cells) > 0.02  # lines before clean-up
        after = _edge_darkening(real.images[size], real.cells)
        assert after <= 0.01, f"{size}: a cell edge is {after:.3f} darker than inside"
