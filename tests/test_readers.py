"""Stroke readers: Learning to Paint against its reference rasteriser, the paper's rows, SVG,
bristle JSON round trips, and a clear error for each kind of bad file."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import cv2
import numpy as np
import pytest

import planner.strokes.stroke_file as stroke_file
from planner.strokes.raster import footprint, rasterize
from planner.strokes.readers import StrokeFileError, detect_format, read_strokes
from planner.strokes.readers.l2p import actions_to_strokes
from planner.strokes.readers.paper import rows_to_strokes
from planner.strokes.stroke_file import read_stroke_file, write_strokes
from planner.strokes.stroke import Stroke

CANVAS = (0.25, 0.25)
EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


# -- Learning to Paint: the reference convention, re-implemented from DESIGN.md --------------

WIDTH = 128  # the reference's output raster; it draws strokes on a 2 x WIDTH raster


def reference_stroke(action: np.ndarray, width: int = WIDTH, shrink: bool = True) -> np.ndarray:
    """Coverage of one stroke as the reference draws it: the quadratic Bezier through the
    (relative) middle point, sampled at t = 0, 0.01, .., 0.99; a filled circle of the
    interpolated integer radius 1 + floor(64 z) at each sample, on a 2*width raster with u
    at pixel u * (2 width - 1) (x = row, y = column); then shrunk to width x width."""
    n = 2 * width
    x0, y0, x1, y1, x2, y2, z0, z2 = action[:8]
    x1, y1 = x0 + (x2 - x0) * x1, y0 + (y2 - y0) * y1
    X0, X1, X2, Y0, Y1, Y2 = (int(u * (n - 1) + 0.5) for u in (x0, x1, x2, y0, y1, y2))
    R0, R2 = int(1 + z0 * width // 2), int(1 + z2 * width // 2)
    raster = np.zeros((n, n), np.float32)
    for i in range(100):
        t = i / 100
        row = int((1 - t) ** 2 * X0 + 2 * t * (1 - t) * X1 + t * t * X2)
        col = int((1 - t) ** 2 * Y0 + 2 * t * (1 - t) * Y1 + t * t * Y2)
        cv2.circle(raster, (col, row), int((1 - t) * R0 + t * R2), 1.0, -1)
    return cv2.resize(raster, (width, width)) if shrink else raster


def bgr_grey(action: np.ndarray) -> float:
    return 0.114 * action[10] + 0.587 * action[11] + 0.299 * action[12]


def paint(canvas: np.ndarray, action: np.ndarray) -> np.ndarray:
    alpha = reference_stroke(action)  # opaque: the opacity numbers w0, w2 are ignored
    return canvas * (1 - alpha) + alpha * bgr_grey(action)


def test_l2p_strokes_land_where_the_reference_draws_them(tmp_path):
    actions = np.random.default_rng(1).uniform(0, 1, (40, 13))
    np.save(tmp_path / "actions.npy", actions)
    strokes = read_strokes(tmp_path / "actions.npy", CANVAS)
    assert len(strokes) == 40 and [s.index for s in strokes] == list(range(40))
    # Per stroke, at the reference's own 256 px raster: intersection over union.
    iou = []
    for a, s in zip(actions, strokes):
        ref = reference_stroke(a, shrink=False) > 0.5
        ours = np.zeros_like(ref)
        rs, cs, mask = footprint(s, CANVAS, ref.shape)
        ours[rs, cs] = mask
        iou.append((ref & ours).sum() / (ref | ours).sum())
    # Measured: mean 0.969, min 0.837 (the smallest strokes: radius 1-2 px).
    assert np.mean(iou) > 0.95 and np.min(iou) > 0.8
    # The composite picture at the reference's 128 px output.
    ref = np.ones((WIDTH, WIDTH))
    for a in actions:
        ref = paint(ref, a)
    diff = np.abs(ref - rasterize(strokes, CANVAS, shape=(WIDTH, WIDTH)))
    assert diff.mean() < 0.01  # measured 0.0054 (anti-aliased edges of the reference)
    # The same actions read with rows and columns swapped are far off: the test can fail.
    swapped = actions.copy()
    swapped[:, [0, 1, 2, 3, 4, 5]] = actions[:, [1, 0, 3, 2, 5, 4]]
    wrong = rasterize(actions_to_strokes(swapped, CANVAS), CANVAS, shape=(WIDTH, WIDTH))
    assert np.abs(ref - wrong).mean() > 5 * diff.mean()


def test_l2p_divide_2_assembles_patches_like_the_reference(tmp_path):
    d, max_step = 2, 4  # the reference halves max_step: 2 whole-canvas steps, 2 patch steps
    steps = max_step // 2
    rows = np.random.default_rng(2).uniform(0, 1, (steps + steps * d * d, 65))
    np.savetxt(tmp_path / "divided.csv", rows, delimiter=",", fmt="%.6f")
    rows = np.loadtxt(tmp_path / "divided.csv", delimiter=",")
    strokes = read_strokes(tmp_path / "divided.csv", CANVAS, divide=d, max_step=max_step)
    assert len(strokes) == 5 * steps * (1 + d * d)
    # Reference: paint the whole canvas, enlarge it, cut it into patches (index = row block
    # * d + column block), paint each patch step (stroke k of every patch, then k + 1), and
    # put the patches back together.
    canvas = np.ones((WIDTH, WIDTH))
    for a in rows[:steps].reshape(-1, 13):
        canvas = paint(canvas, a)
    big = cv2.resize(canvas, (WIDTH * d, WIDTH * d))
    patches = [big[(p // d) * WIDTH:(p // d + 1) * WIDTH, (p % d) * WIDTH:(p % d + 1) * WIDTH]
               for p in range(d * d)]
    patch_actions = rows[steps:].reshape(steps, d * d, 5, 13)
    for step in range(steps):
        for k in range(5):
            for p in range(d * d):
                patches[p] = paint(patches[p], patch_actions[step, p, k])
    ref = np.block([[patches[0], patches[1]], [patches[2], patches[3]]])
    ours = rasterize(strokes, CANVAS, shape=ref.shape)
    diff = np.abs(ref - ours).mean()
    # Measured 0.0148: edges, plus wide patch strokes that the reference clips at the patch
    # border and a brush does not.
    assert diff < 0.025
    # Patch strokes, within their own patch, against the reference's patch raster.
    iou = []
    first_patch = 5 * steps
    for s in strokes[first_patch:]:
        step, p, k = np.unravel_index(s.index - first_patch, (steps, d * d, 5))
        ref_mask = reference_stroke(patch_actions[step, p, k], shrink=False) > 0.5
        full = np.zeros((2 * WIDTH * d,) * 2, bool)
        rs, cs, mask = footprint(s, CANVAS, full.shape)
        full[rs, cs] = mask
        n = 2 * WIDTH
        ours_patch = full[(p // d) * n:(p // d + 1) * n, (p % d) * n:(p % d + 1) * n]
        iou.append((ref_mask & ours_patch).sum() / (ref_mask | ours_patch).sum())
    assert np.mean(iou) > 0.95 and np.min(iou) > 0.8  # measured: mean 0.976, min 0.902
    # Patch index read column-major instead would put strokes in the wrong patches.
    transposed = rows.copy()
    body = rows[steps:].reshape(steps, d, d, 65).transpose(0, 2, 1, 3).reshape(-1, 65)
    transposed[steps:] = body
    wrong = rasterize(actions_to_strokes(transposed.reshape(-1, 13), CANVAS, divide=d),
                      CANVAS, shape=ref.shape)
    assert np.abs(ref - wrong).mean() > 2 * diff


def test_l2p_13_and_65_columns_and_channels(tmp_path):
    rows = np.random.default_rng(3).uniform(0, 1, (4, 65))
    np.save(tmp_path / "a65.npy", rows)
    np.save(tmp_path / "a13.npy", rows.reshape(-1, 13))
    s65 = read_strokes(tmp_path / "a65.npy", CANVAS)
    s13 = read_strokes(tmp_path / "a13.npy", CANVAS)
    assert all(np.array_equal(a.points, b.points) and a.grey == b.grey for a, b in zip(s65, s13))
    blue = np.array([[0.2, 0.2, 0.5, 0.5, 0.8, 0.8, 0.0, 1.0, 1, 1, 1.0, 0.0, 0.0]])
    (bgr,) = actions_to_strokes(blue, CANVAS)
    (rgb,) = actions_to_strokes(blue, CANVAS, channels="rgb")
    assert bgr.grey == pytest.approx(0.114) and rgb.grey == pytest.approx(0.299)
    assert bgr.radii * 256 / CANVAS[0] == pytest.approx([1, 65])


def test_l2p_layout_errors(tmp_path):
    np.save(tmp_path / "a.npy", np.full((7, 65), 0.5))
    with pytest.raises(StrokeFileError, match=r"a\.npy: 35 strokes do not fit divide=2"):
        read_strokes(tmp_path / "a.npy", CANVAS, divide=2)
    with pytest.raises(StrokeFileError, match="max_step=4 lays out 2 whole-canvas steps"):
        read_strokes(tmp_path / "a.npy", CANVAS, divide=2, max_step=4)
    with pytest.raises(StrokeFileError, match="max_step=6 gives 5 x 6 = 30"):
        read_strokes(tmp_path / "a.npy", CANVAS, max_step=6)


# -- the paper's rows ---------------------------------------------------------------------

def test_paper_rows_geometry_csv_and_npy(tmp_path):
    row = [0.25, 0.5, 0.5, 0.25, 0.75, 0.9, 0.1, 0.05, 0.2]
    (tmp_path / "p.csv").write_text("# a comment\nx0,y0,x1,y1,x2,y2,r0,r1,G\n"
                                    + ",".join(map(str, row)) + "\n")
    np.save(tmp_path / "p.npy", np.array([row]))
    (s,) = read_strokes(tmp_path / "p.csv", (0.4, 0.2))
    (t,) = read_strokes(tmp_path / "p.npy", (0.4, 0.2))
    # x = row (from the top), y = column; middle point relative to start and end.
    assert s.points == pytest.approx(np.array([[0.5 * 0.4, 0.75 * 0.2],
                                               [(0.5 + 0.4 * 0.25) * 0.4, 0.5 * 0.2],
                                               [0.9 * 0.4, 0.25 * 0.2]]))
    assert s.radii == pytest.approx([0.04, 0.02]) and s.grey == 0.2
    assert np.array_equal(s.points, t.points) and s.source.endswith("p.csv")


def test_paper_and_l2p_agree_on_placement():
    """The same stroke in both formats lands within the reference's pixel-centre shift."""
    rng = np.random.default_rng(4)
    a = rng.uniform(0, 1, (20, 13))
    rows = np.column_stack([a[:, :6], (1 + np.floor(64 * a[:, 6:8])) / 256, a[:, 10]])
    for l2p, paper in zip(actions_to_strokes(a, CANVAS), rows_to_strokes(rows, CANVAS)):
        assert np.abs(l2p.points - paper.points).max() <= 0.5 / 256 * CANVAS[0] + 1e-12
        assert l2p.radii == pytest.approx(paper.radii)


# -- SVG --------------------------------------------------------------------------------------

def svg(body: str, head: str = 'viewBox="0 0 100 100"') -> str:
    return f'<svg xmlns="http://www.w3.org/2000/svg" {head}>{body}</svg>'


def read_svg_text(tmp_path, text: str, **options) -> list[Stroke]:
    (tmp_path / "d.svg").write_text(text)
    return read_strokes(tmp_path / "d.svg", CANVAS, **options)


def test_svg_absolute_and_relative_path_commands_agree(tmp_path):
    absolute = ("M 10 10 L 50 10 H 90 V 50 Q 90 90 50 90 T 10 50 "
                "C 10 30 20 20 30 15 S 50 10 60 12 Z M 20 80 L 30 85")
    relative = ("m 10 10 l 40 0 h 40 v 40 q 0 40 -40 40 t -40 -40 "
                "c 0 -20 10 -30 20 -35 s 20 -5 30 -3 z m 10 70 l 10 5")
    a = read_svg_text(tmp_path, svg(f'<path d="{absolute}" stroke="black"/>'))
    b = read_svg_text(tmp_path, svg(f'<path d="{relative}" stroke="black"/>'))
    assert len(a) == len(b) == 2
    for s, t in zip(a, b):
        assert s.kind == t.kind == "polyline" and s.points == pytest.approx(t.points)
    # Closed: the first subpath ends where it began; the T and S reflections hold.
    assert a[0].points[-1] == pytest.approx(a[0].points[0])


def test_svg_curves_are_within_tolerance(tmp_path):
    (quad,) = read_svg_text(tmp_path, svg('<path d="M0 100 Q 50 0 100 100" stroke="#000"/>'))
    assert quad.kind == "bezier"
    assert quad.points == pytest.approx(np.array([[0, 0], [0.125, 0.25], [0.25, 0]]))
    (cubic,) = read_svg_text(tmp_path, svg('<path d="M0 100 C 0 0 100 0 100 100" stroke="#000"/>'))
    t = np.linspace(0, 1, 2001)[:, None]
    ctrl = np.array([[0, 0], [0, 0.25], [0.25, 0.25], [0.25, 0]])
    curve = ((1 - t) ** 3 * ctrl[0] + 3 * (1 - t) ** 2 * t * ctrl[1] + 3 * (1 - t) * t ** 2
             * ctrl[2] + t ** 3 * ctrl[3])
    a, b = cubic.points[:-1], cubic.points[1:]
    d = b - a
    u = np.clip(np.einsum("pkj,kj->pk", curve[:, None] - a, d) / (d * d).sum(1), 0, 1)
    dist = np.linalg.norm(curve[:, None] - (a + u[..., None] * d), axis=2).min(axis=1)
    assert dist.max() <= 1e-4  # the 0.1 mm flattening tolerance


def test_svg_transforms_widths_colours_and_inheritance(tmp_path):
    body = ('<g stroke="rgb(255, 0, 0)" stroke-width="4" transform="translate(10 20) scale(2)">'
            '<line x1="0" y1="0" x2="10" y2="0"/>'
            '<line x1="0" y1="0" x2="10" y2="0" style="stroke:#00f;stroke-width:1"/>'
            '<polyline points="0,0 10,0 10,10" stroke="grey" transform="matrix(1 0 0 1 5 5)"/>'
            '<polygon points="0,0 10,0 10,10" stroke="#fff"/>'
            '<line x1="0" y1="0" x2="10" y2="0" transform="rotate(90)" stroke="black"/>'
            '<rect x="0" y="0" width="5" height="5" stroke="none" fill="red"/></g>')
    s = read_svg_text(tmp_path, svg(body))
    k = CANVAS[0] / 100  # m per user unit
    assert len(s) == 5
    assert s[0].points == pytest.approx(np.array([[10, 80], [30, 80]]) * k)
    assert s[0].radii == pytest.approx([4 * k, 4 * k]) and s[0].grey == pytest.approx(0.299)
    assert s[1].radii[0] == pytest.approx(k) and s[1].grey == pytest.approx(0.114)
    assert s[2].points == pytest.approx(np.array([[20, 70], [40, 70], [40, 50]]) * k)
    assert s[2].grey == pytest.approx(128 / 255)
    assert len(s[3].points) == 4 and s[3].points[-1] == pytest.approx(s[3].points[0])
    assert s[4].points == pytest.approx(np.array([[10, 80], [10, 60]]) * k)


def test_svg_placement_fit_and_physical(tmp_path):
    doc = svg('<line x1="0" y1="0" x2="200" y2="100" stroke="black"/>',
              head='width="100mm" height="50mm" viewBox="0 0 200 100"')
    (fit,) = read_svg_text(tmp_path, doc)  # 200 x 100 scaled onto 0.25 x 0.25, centred
    assert fit.points == pytest.approx(np.array([[0, 0.1875], [0.25, 0.0625]]))
    (real,) = read_svg_text(tmp_path, doc, fit="none")  # 100 x 50 mm from the top-left
    assert real.points == pytest.approx(np.array([[0, 0.25], [0.1, 0.2]]))
    assert real.radii[0] == pytest.approx(0.25e-3)  # width 1 user unit = 0.5 mm


def test_svg_zero_width_and_zero_length_subpaths_paint_nothing(tmp_path):
    """SVG paints no stroke of stroke-width 0, and nothing for a zero-length subpath with
    its default butt caps: neither may become a brush mark (a Bezier no more than a line)."""
    body = ('<line x1="10" y1="10" x2="20" y2="10" stroke="black" stroke-width="0"/>'
            '<path d="M 30 30 Q 30 30 30 30 M 40 40 L 40 40" stroke="black"/>'
            '<line x1="50" y1="50" x2="60" y2="50" stroke="black"/>')
    (s,) = read_svg_text(tmp_path, svg(body))
    assert s.points == pytest.approx(np.array([[0.125, 0.125], [0.15, 0.125]]))
    with pytest.raises(StrokeFileError, match="no stroked shapes"):
        read_svg_text(tmp_path, svg('<line x2="10" stroke="black" style="stroke-width:0"/>'))


def test_svg_circles_skipped_elements_and_inkscape(tmp_path):
    body = ('<defs><path d="M0 0 L 1 1" stroke="black"/></defs><title>t</title>'
            '<sodipodi:namedview xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/'
            'sodipodi-0.dtd"/><circle cx="50" cy="50" r="20" stroke="black"/>'
            '<ellipse cx="50" cy="50" rx="30" ry="10" stroke="black" display="none"/>')
    (c,) = read_svg_text(tmp_path, svg(body))
    r = np.linalg.norm(c.points - 0.125, axis=1)
    assert r == pytest.approx(0.05, rel=3e-4)  # four cubic quarter arcs: 0.027% high at most


# -- bristle JSON -----------------------------------------------------------------------------

def test_bristle_json_round_trip_is_exact(tmp_path):
    rng = np.random.default_rng(5)
    strokes = [Stroke("bezier", rng.uniform(0, 0.2, (3, 2)), rng.uniform(0, 0.01, 2),
                      rng.uniform(), source="x.csv", index=7),
               Stroke("polyline", rng.uniform(0, 0.2, (6, 2)), rng.uniform(0, 0.01, 6), 1 / 3),
               Stroke("bezier", [[0.1, 0.1], [0.1, 0.1], [0.1, 0.1]], [0.0, 1e-300], 0.0)]
    meta = {"made_by": "test", "nested": {"k": [1, 2.5]}}
    write_strokes(tmp_path / "s.json", strokes, (0.2, 0.2 + 1e-3 / 3), meta)
    back, canvas, metadata = read_stroke_file(tmp_path / "s.json")
    assert canvas == (0.2, 0.2 + 1e-3 / 3) and metadata == meta
    for a, b in zip(strokes, back):
        assert a.kind == b.kind and np.array_equal(a.points, b.points)
        assert np.array_equal(a.radii, b.radii) and a.grey == b.grey
    assert (back[0].source, back[0].index) == ("x.csv", 7)
    assert (back[1].source, back[1].index) == (str(tmp_path / "s.json"), 1)
    assert read_strokes(tmp_path / "s.json", (0.2, 0.2 + 1e-3 / 3))[1].grey == 1 / 3


def test_writer_leaves_nothing_behind_on_error(tmp_path):
    good = [Stroke("polyline", [[0, 0], [0.1, 0.1]], [0.01, 0.01], 0.5)]
    write_strokes(tmp_path / "s.json", good, CANVAS)
    before = (tmp_path / "s.json").read_bytes()
    with pytest.raises(TypeError):
        write_strokes(tmp_path / "s.json", good, CANVAS, {"bad": object()})
    with pytest.raises(ValueError, match="no strokes"):
        write_strokes(tmp_path / "t.json", [], CANVAS)
    with pytest.raises(StrokeFileError, match="outside the 0.05 x 0.05 m canvas"):
        write_strokes(tmp_path / "t.json", good, (0.05, 0.05))
    assert (tmp_path / "s.json").read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.json"]


def test_examples_read_and_portrait_is_reproducible(tmp_path):
    house = read_strokes(EXAMPLES / "house.json", CANVAS)
    assert 10 <= len(house) <= 20 and len({s.grey for s in house}) == 5
    portrait = read_strokes(EXAMPLES / "portrait_250.csv", CANVAS)
    assert len(portrait) == 250 and detect_format(EXAMPLES / "portrait_250.csv") == "paper"
    radii = [s.max_radius for s in portrait]
    assert np.mean(radii[:25]) > 2 * np.mean(radii[-100:])  # large strokes first
    spec = importlib.util.spec_from_file_location("make_portrait",
                                                  EXAMPLES / "make_portrait_strokes.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    script.main(["--out", str(tmp_path / "again.csv")])
    assert (tmp_path / "again.csv").read_bytes() == (EXAMPLES / "portrait_250.csv").read_bytes()


def test_a_stroke_file_for_another_canvas_is_fitted_or_refused(tmp_path):
    """Drawn for 300 x 200 mm, read onto the 250 x 250 mm canvas: refused by default with
    both sizes named; `contain` scales by 250/300 and centres vertically; `none` keeps the
    coordinates, so a stroke reaching x = 300 mm is off the canvas."""
    wide = [Stroke("polyline", [[0.0, 0.0], [0.3, 0.2]], [0.002, 0.002], 0.5),
            Stroke("bezier", [[0.05, 0.05], [0.1, 0.15], [0.2, 0.05]], [0.001, 0.003], 0.2)]
    written = write_strokes(tmp_path / "wide.json", wide, (0.3, 0.2))
    with pytest.raises(StrokeFileError, match=r"wide\.json: drawn for a 300 x 200 mm canvas, the "
                                              r"cell's is 250 x 250 mm: choose fit contain"):
        read_strokes(tmp_path / "wide.json", CANVAS)
    k, dy = 0.25 / 0.3, (0.25 - 0.2 * 0.25 / 0.3) / 2
    got = read_strokes(tmp_path / "wide.json", CANVAS, fit="contain")
    for a, b in zip(wide, got):
        np.testing.assert_allclose(b.points, a.points * k + [0.0, dy], atol=1e-15)
        np.testing.assert_allclose(b.radii, a.radii * k, atol=1e-15)
    assert got.sha256 == written.sha256 and got.source == str(tmp_path / "wide.json")
    with pytest.raises(StrokeFileError, match=r"stroke 0: centreline spans x 0\.0000\.\.0\.3000"):
        read_strokes(tmp_path / "wide.json", CANVAS, fit="none")
    with pytest.raises(StrokeFileError, match="fit 'stretch': expected one of contain, none"):
        read_strokes(tmp_path / "wide.json", CANVAS, fit="stretch")
    write_strokes(tmp_path / "small.json", wide[1:], (0.2, 0.2))
    (kept,) = read_strokes(tmp_path / "small.json", CANVAS, fit="none")
    assert np.array_equal(kept.points, wide[1].points)


def test_format_override_and_options(tmp_path):
    (tmp_path / "s.dat").write_text((EXAMPLES / "house.json").read_text())
    with pytest.raises(StrokeFileError, match="unknown stroke file type '.dat'"):
        read_strokes(tmp_path / "s.dat", CANVAS)
    assert len(read_strokes(tmp_path / "s.dat", CANVAS, format="bristle")) == 17
    with pytest.raises(ValueError, match="divide do not apply to bristle"):
        read_strokes(EXAMPLES / "house.json", CANVAS, divide=2)
    with pytest.raises(ValueError, match="unknown stroke format 'gcode'"):
        read_strokes(EXAMPLES / "house.json", CANVAS, format="gcode")
    np.savetxt(tmp_path / "a.txt", np.full((2, 13), 0.5))
    with pytest.raises(StrokeFileError, match="13 columns per row: expected 9"):
        read_strokes(tmp_path / "a.txt", CANVAS, format="paper")
    with pytest.raises(StrokeFileError, match=r"outside the 0\.1 x 0\.1 m canvas"):
        read_strokes(EXAMPLES / "house.json", (0.1, 0.1), fit="none")


# -- bad files: one clear error each ----------------------------------------------------------

GOOD_STROKE = '{"kind": "polyline", "points": [[0, 0], [0.1, 0.1]], "radius": 0.01, "grey": 0.5}'


def bristle(strokes: str = GOOD_STROKE, version="1", units='"m"') -> str:
    return (f'{{"format": "bristle-strokes", "version": {version}, "units": {units},\n'
            f' "canvas": {{"width": 0.25, "height": 0.25}},\n "strokes": [{strokes}]}}')


BAD_FILES = [
    ("empty.json", "", "the file is empty"),
    ("broken.json", bristle()[:-3] + "\n\n", r"line \d+, column \d+: malformed JSON"),
    ("version.json", bristle(version="2"), "unknown stroke file version 2"),
    ("units.json", bristle(units='"furlong"'), "units 'furlong'"),
    ("format.json", '{"strokes": []}', "not a bristle stroke file"),
    ("none.json", bristle(strokes=""), "holds no strokes"),
    ("nan.json", bristle(GOOD_STROKE.replace("0.1]]", "NaN]]")), r"stroke 0: points: .*no NaN"),
    ("grey.json", bristle(GOOD_STROKE.replace('"grey": 0.5', '"grey": 1.5')),
     r"stroke 0: grey 1\.5 out of range \[0, 1\]"),
    ("kind.json", bristle(GOOD_STROKE.replace("polyline", "spline")), "kind 'spline'"),
    ("bezier.json", bristle(GOOD_STROKE.replace("polyline", "bezier")),
     "expected 3 .x, y. control points"),
    ("radius.json", bristle(GOOD_STROKE.replace('"radius": 0.01', '"radius": -1')),
     "radius -1 is negative"),
    ("off.json", bristle(GOOD_STROKE.replace("[0.1, 0.1]", "[0.1, 0.3]")),
     r"stroke 0: centreline spans .* outside the 0\.25 x 0\.25 m canvas"),
    # A radius beyond the canvas is no brush stroke (and would ask for billions of passes).
    ("huge.json", bristle(GOOD_STROKE.replace('"radius": 0.01', '"radius": 1e300')),
     r"stroke 0: radius 1e\+300 m is larger than the 0\.25 x 0\.25 m canvas"),
    ("huge.svg", svg('<line x2="10" stroke="red" stroke-width="1e9"/>'),
     r"<line> on line 1 \(stroke 0\): radius .* m is larger than the 0\.25 x 0\.25 m canvas"),
    ("nan.csv", "x0,y0,x1,y1,x2,y2,r0,r1,G\n0,0,0,0,0,0,0.1,0.1,0.5\n0,0,0,nan,0,0,0.1,0.1,0.5\n",
     r"nan\.csv: line 3, column 4 \(y1\): NaN"),
    ("range.csv", "0,0,0,0,0,0,0.1,1.1,0.5\n", r"line 1, column 8 \(r1\): 1\.1 out of range"),
    ("l2p.txt", "\n".join(" ".join(["0.5"] * 13) for _ in range(2)).replace("0.5", "-2", 1),
     r"line 1, column 1 \(x0\): -2 out of range"),
    ("l2p65.txt", " ".join(["0.5"] * 26 + ["7"] + ["0.5"] * 38) + "\n",
     r"line 1, column 27 \(x0\): 7 out of range"),
    ("cols.csv", "0,0,0,0,0,0,0,0\n", "8 columns per row: expected 9"),
    ("ragged.csv", "0,0,0,0,0,0,0,0,0\n0,0,0\n", "line 2: 3 columns, expected 9 as on line 1"),
    ("word.csv", "0,0,0,0,0,0,0,0,0\n0,0,0,0,x,0,0,0,0\n", "line 2: 'x' is not a number"),
    # A typo in the first row is an error, not a header line skipped with its stroke.
    ("typo.csv", "0,0,0,0,0,0,0.1,0.1,0.5x\n0,0,0,0,0,0,0.1,0.1,0.5\n",
     "line 1: '0.5x' is not a number"),
    ("comments.csv", "# nothing here\n\n", "holds no rows of numbers"),
    ("bad.svg", "<svg><path d='M 0 0'></svg>", r"line 1, column \d+: malformed XML"),
    ("text.svg", svg('<text x="1" y="1">hi</text>'), r"<text> on line 1: unsupported SVG element"),
    ("path.svg", svg('<path id="p1" d="M 0 0 L 10" stroke="black"/>'),
     r"<path id='p1'> on line 1: character 6: 'L' needs 2 numbers"),
    ("arc.svg", svg('<path d="M 0 0 A 5 5 0 0 1 10 10" stroke="black"/>'),
     "arc commands .A. are not supported"),
    ("junk.svg", svg('<path d="M 0 0 L 10 10 %" stroke="black"/>'), "unexpected '%'"),
    ("colour.svg", svg('<line x2="1" stroke="url(#g)"/>'), r"colour 'url\(#g\)' not understood"),
    ("transform.svg", svg('<line x2="1" stroke="red" transform="shear(2)"/>'),
     "transform 'shear.2.'.* not understood"),
    ("size.svg", '<svg xmlns="http://www.w3.org/2000/svg"><line x2="1" stroke="red"/></svg>',
     "needs a viewBox, or a width and a height"),
    ("unstroked.svg", svg('<line x2="1" fill="red"/>'), r"no stroked shapes \(1 shapes"),
    ("root.svg", "<html/>", "the root element is <html>"),
    ("entity.svg", '<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaaaaaaaa">'
     '<!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;">]><svg>&b;</svg>', "entity declaration 'a' refused"),
    ("what.xyz", "1 2 3", "unknown stroke file type '.xyz'"),
    ("deep.svg", svg("<g>" * 300 + "</g>" * 300), "elements nested deeper than 200"),
    ("zero.svg", svg('<line x2="1" stroke="red"/>', head='viewBox="0 0 0 10"'),
     "size 0 x 10 must be positive"),
]


@pytest.mark.parametrize("name, content, message", BAD_FILES, ids=[b[0] for b in BAD_FILES])
def test_bad_file_gets_a_clear_error(tmp_path, name, content, message):
    path = tmp_path / name
    path.write_text(content)
    with pytest.raises(StrokeFileError, match=message) as info:
        read_strokes(path, CANVAS)
    assert str(path) in str(info.value)
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]  # nothing written


def test_bad_npy_files(tmp_path):
    np.save(tmp_path / "cube.npy", np.zeros((2, 3, 9)))
    with pytest.raises(StrokeFileError, match=r"a 2-D array of rows, got shape \(2, 3, 9\)"):
        read_strokes(tmp_path / "cube.npy", CANVAS)
    np.save(tmp_path / "obj.npy", np.array([{"a": 1}], dtype=object), allow_pickle=True)
    with pytest.raises(StrokeFileError, match="not a readable .npy array"):
        read_strokes(tmp_path / "obj.npy", CANVAS)
    (tmp_path / "junk.npy").write_bytes(b"not numpy at all")
    with pytest.raises(StrokeFileError, match="not a readable .npy array"):
        read_strokes(tmp_path / "junk.npy", CANVAS)


def test_too_large_and_too_many(tmp_path, monkeypatch):
    big = tmp_path / "big.csv"
    with open(big, "wb") as f:
        f.truncate(stroke_file.MAX_FILE_BYTES + 1)  # sparse: costs no disk
    with pytest.raises(StrokeFileError, match="too large to be a stroke file"):
        read_strokes(big, CANVAS)
    monkeypatch.setattr(stroke_file, "MAX_STROKES", 5)
    np.savetxt(tmp_path / "many.csv", np.full((6, 9), 0.1), delimiter=",")
    with pytest.raises(StrokeFileError, match="6 strokes is more than a stroke file may hold"):
        read_strokes(tmp_path / "many.csv", CANVAS)
    with pytest.raises(FileNotFoundError, match="no such stroke file"):
        read_strokes(tmp_path / "absent.json", CANVAS)


def test_json_error_messages_name_the_file_line(tmp_path):
    text = json.dumps({"format": "bristle-strokes"}, indent=2)[:-1] + ',\n  "version": 1,,\n}'
    (tmp_path / "x.json").write_text(text)
    with pytest.raises(StrokeFileError, match=r"x\.json: line 4, column 16: malformed JSON"):
        read_stroke_file(tmp_path / "x.json")
