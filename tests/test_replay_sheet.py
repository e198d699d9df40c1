"""Replayed brush motions' pictures against hand-worked footprints: a vertical and a tilted
press, a brush above the paper, a drag's band width in pixels, the pixel mapping, and the
artist's recorded motions on a sheet."""

from __future__ import annotations

import time

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from cell.brush import press_factor
from conftest import SHARED_DATA
from planner.brush_motions.motion import BrushMotion
from planner.brush_motions.paper_layout import read_paper_motions
from planner.brush_motions.sheet import CELL_2IN, Grid
from postprocess.pictures import replay_sheet as rs

DOWN = np.diag([1.0, -1.0, -1.0])  # tool z straight down, tool x (the width) along +x
PX = 4000  # px per m: 0.25 mm pixels


@pytest.fixture(scope="module")
def brush():
    from cell.cellfile import load_cell

    return load_cell(None).tool.brush


def held(p, R) -> BrushMotion:
    p = np.atleast_2d(np.asarray(p, dtype=float))
    if len(p) == 1:
        p = np.vstack([p, p])
    return BrushMotion(p=p, R=np.repeat(np.asarray(R)[None], len(p), axis=0))


def area(poly: np.ndarray) -> float:
    x, y = poly.T
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def ink(image: np.ndarray) -> np.ndarray:
    return 1.0 - image


def test_a_vertical_full_press_is_width_by_thickness_centred_at_the_tip(brush):
    d = brush.press_full * 1.5
    assert press_factor(brush, d) == pytest.approx(1.0)
    polys = rs.footprint_polygons(held([0.003, -0.002, -d], DOWN), brush, centre=(0.1, 0.2))
    assert len(polys) == 2
    tip = np.array([0.103, 0.198])
    for poly in polys:
        assert poly.min(axis=0) == pytest.approx(tip - [brush.width / 2, brush.thickness / 2])
        assert poly.max(axis=0) == pytest.approx(tip + [brush.width / 2, brush.thickness / 2])
        assert area(poly) == pytest.approx(brush.width * brush.thickness)  # counter-clockwise


def test_a_tilt_about_the_width_axis_lengthens_the_patch_on_the_handle_side(brush):
    a, d = np.radians(30.0), brush.press_full
    R = DOWN @ Rotation.from_rotvec([a, 0.0, 0.0]).as_matrix()  # about tool x, the width
    motion = held([0.0, 0.0, -d], R)
    assert motion.tilt[0] == pytest.approx(a)
    handle = -d * np.array([0, 0, 1]) - 0.05 * R[:, 2]  # 5 cm up the brush from the tip
    side = np.sign(handle[1])
    assert handle[0] == pytest.approx(0.0) and side != 0  # the handle leans along y only
    poly = rs.footprint_polygons(motion, brush)[0]
    lo, hi = poly.min(axis=0), poly.max(axis=0)
    t = brush.thickness / 2
    assert (lo[0], hi[0]) == pytest.approx((-brush.width / 2, brush.width / 2))
    handle_end, far_end = (hi[1], lo[1]) if side > 0 else (lo[1], hi[1])
    assert abs(far_end) == pytest.approx(t)  # the side away from the handle is unchanged
    assert abs(handle_end) == pytest.approx(t + d * np.tan(a))
    assert area(poly) == pytest.approx(brush.width * (2 * t + d * np.tan(a)))


def test_the_trail_is_clipped_to_the_free_bristle_length(brush):
    a, d = np.radians(80.0), 0.01
    assert d * np.tan(a) > brush.length
    R = DOWN @ Rotation.from_rotvec([a, 0.0, 0.0]).as_matrix()
    poly = rs.footprint_polygons(held([0.0, 0.0, -d], R), brush)[0]
    extent = np.ptp(poly[:, 1])
    assert extent == pytest.approx(brush.thickness + brush.length)


def test_a_round_brush_pressed_vertically_is_a_disc(brush):
    from dataclasses import replace

    round_brush = replace(brush, kind="round", thickness=brush.width)
    poly = rs.footprint_polygons(held([0.0, 0.0, -brush.press_full], DOWN), round_brush)[0]
    assert np.linalg.norm(poly, axis=1) == pytest.approx(brush.width / 2)
    assert area(poly) == pytest.approx(np.pi * brush.width ** 2 / 4, rel=0.01)


def test_a_brush_above_the_paper_draws_nothing(brush):
    motion = held([[0.0, 0.0, 0.001], [0.01, 0.0, 0.0], [0.02, 0.0, 0.004]], DOWN)
    assert rs.footprint_polygons(motion, brush) == []
    image = rs.sheet_image([(motion, (0.025, 0.025))], (0.05, 0.05), brush,
                           Grid(1, 1, 0.05, (0.0, 0.0)), px_per_m=PX)
    assert image.min() == pytest.approx(rs.GRID_GREY)  # the cell's border only
    assert np.all(rs.stroke_image(motion, brush, 0.05, px_per_m=PX) == 1.0)


def test_a_straight_drag_paints_a_band_of_the_brush_width(brush):
    # width across the path: tool x along canvas y; 2 frames, 4 cm apart, at full press
    R = Rotation.from_rotvec([0.0, 0.0, np.pi / 2]).as_matrix() @ DOWN
    d = brush.press_max
    motion = held([[-0.02, 0.0, -d], [0.02, 0.0, -d]], R)
    image = rs.stroke_image(motion, brush, 0.06, px_per_m=PX)
    assert image.shape == (240, 240)
    middle = ink(image)[:, 90:150]  # canvas x from -7.5 to +7.5 mm
    band = middle.sum(axis=0)
    assert band == pytest.approx(brush.width * PX, abs=0.5)  # 48 px, antialiased edges
    dark = middle > 0.5
    rows = np.flatnonzero(dark.all(axis=1))
    assert (rows.min(), rows.max()) == (120 - 24, 120 + 23)  # y from +6 mm to -6 mm
    assert not dark[:120 - 25].any() and not dark[120 + 25:].any()
    along = ink(image)[120]
    painted = np.flatnonzero(along > 0.5)  # x from -20 - T/2 to 20 + T/2 mm
    half = (0.02 + brush.thickness / 2) * PX
    assert (painted.min(), painted.max()) == (round(120 - half), round(120 + half) - 1)


def test_a_mark_appears_at_its_pixel_with_y_up(brush):
    mark = held([0.0, 0.0, -brush.press_full], DOWN)
    rows, cols = np.indices((50, 100))
    # canvas (x, y) = (20, 40) mm on a 100 x 50 mm image at 1 mm pixels: column 20, row 10
    # from the top; then the same mark on an image whose lower-left corner is (5, 30) mm
    for origin, expected in (((0.0, 0.0), (20, 10)), ((0.005, 0.03), (15, 40))):
        weight = ink(rs.draw_footprints(np.ones((50, 100)), [(mark, (0.02, 0.04))], brush,
                                        origin, 1000))
        centre = np.array([(cols * weight).sum(), (rows * weight).sum()]) / weight.sum()
        # pixel centres at j + 0.5; the 4 x 4 supersampling places edges to 1/8 px
        assert centre == pytest.approx(np.array(expected) - 0.5, abs=0.15)
        assert rs.canvas_to_pixel([[0.02, 0.04]], origin, 1000, 50) == pytest.approx(
            np.array([expected], dtype=float))
    assert rs.canvas_to_pixel([[0.0, 0.0], [0.1, 0.05]], (0.0, 0.0), 1000, 50) == pytest.approx(
        np.array([[0.0, 50.0], [100.0, 0.0]]))  # lower-left and upper-right corners


def test_the_grid_lines_are_at_the_cell_borders(brush):
    image = rs.sheet_image([], (0.06, 0.04), brush, Grid(2, 1, 0.02, (0.01, 0.01)),
                           px_per_m=1000)
    grey = image < 1
    assert np.all(image[grey] == pytest.approx(rs.GRID_GREY))
    assert np.flatnonzero(grey.sum(axis=0) > 2).tolist() == [10, 30, 50]  # x = 10, 30, 50 mm
    assert np.flatnonzero(grey.sum(axis=1) > 3).tolist() == [10, 30]  # y = 30, 10 mm (top down)
    assert not grey[:10].any() and not grey[31:].any()
    assert not grey[:, :10].any() and not grey[:, 51:].any()
    nothing = held([0.0, 0.0, 0.01], DOWN)
    framed = rs.stroke_image(nothing, brush, 0.02, px_per_m=1000, margin=0.005)  # 30 mm
    assert framed.shape == (30, 30)
    assert np.flatnonzero((framed < 1).sum(axis=0) > 2).tolist() == [5, 25]  # x = -10, +10 mm


@pytest.fixture(scope="module")
def recorded():
    path = SHARED_DATA / "motions_60x6.npy"
    if not path.is_file():
        pytest.skip(f"the artist's recorded motions {path} are absent (see shared/data/README.md)")
    return read_paper_motions(path)


def test_recorded_motions_on_a_sheet_stay_near_their_cells(recorded, brush):
    motions = recorded[:16]
    cell, margin, px = CELL_2IN, 0.5 * CELL_2IN, rs.SHEET_PX_PER_M
    size = (4 * cell + 2 * margin,) * 2
    grid = Grid(4, 4, cell, (margin, margin))
    centres = [grid.centre(k) for k in range(1, 17)]
    start = time.perf_counter()
    image = rs.sheet_image(list(zip(motions, centres)), size, brush, grid)
    assert time.perf_counter() - start < 1.0
    assert (ink(image) > 0.5).mean() > 0.05  # 16 strokes painted
    rows = image.shape[0]
    reach = np.hypot(brush.width, brush.thickness) / 2 + brush.length  # a patch from its tip
    for motion, centre in zip(motions, centres):
        alone = rs.draw_footprints(np.ones(image.shape), [(motion, centre)], brush, (0, 0), px)
        i, j = np.nonzero(alone < 1.0)
        x, y = (j + 0.5) / px, (rows - i - 0.5) / px
        # every inked pixel within the cell and one cell all round, and within reach of the
        # tip's contact path
        assert np.all(np.abs(x - centre[0]) < 1.5 * cell)
        assert np.all(np.abs(y - centre[1]) < 1.5 * cell)
        tips = motion.p[motion.p[:, 2] < 0, :2] + centre
        lo, hi = tips.min(axis=0) - reach - 1 / px, tips.max(axis=0) + reach + 1 / px
        assert np.all((x > lo[0]) & (x < hi[0]) & (y > lo[1]) & (y < hi[1]))
        # the tip itself is painted at every frame in contact
        tip_px = np.floor(rs.canvas_to_pixel(tips, (0, 0), px, rows)).astype(int)
        assert np.all(alone[tip_px[:, 1], tip_px[:, 0]] < 0.5)
        # and the mark's centre lies in its own cell
        assert np.all(np.abs([x.mean(), y.mean()] - centre) < 0.5 * cell)
        assert np.all(image[i, j] <= alone[i, j] + 1e-12)  # the sheet shows the same ink


def test_the_writers_name_their_files(recorded, brush, tmp_path):
    grid = Grid(4, 4, CELL_2IN, (0.5 * CELL_2IN,) * 2)
    size = (5 * CELL_2IN,) * 2
    placed = [(m, grid.centre(k % 16 + 1)) for k, m in enumerate(recorded[:20])]
    sheets = rs.write_sheet_previews(tmp_path / "sheets", [placed[:16], placed[16:]], size,
                                     brush, grid)
    assert [p.name for p in sheets] == ["sheet_01.png", "sheet_02.png"]
    strokes = rs.write_stroke_images(tmp_path / "strokes", recorded[:3], brush,
                                     numbers=[4, 9, 10])
    assert [p.name for p in strokes] == ["stroke_0004.png", "stroke_0009.png", "stroke_0010.png"]
    import cv2

    sheet = cv2.imread(str(sheets[0]), cv2.IMREAD_GRAYSCALE)
    assert sheet.shape == (round(5 * CELL_2IN * rs.SHEET_PX_PER_M),) * 2
    stroke = cv2.imread(str(strokes[0]), cv2.IMREAD_GRAYSCALE)
    assert stroke.shape == (round(CELL_2IN * rs.STROKE_PX_PER_M),) * 2
    assert stroke.min() == 0 and stroke.max() == 255
