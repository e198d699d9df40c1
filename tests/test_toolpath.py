"""Tool paths checked against dense independent sampling, the brush model's forward
direction and a disc rasteriser; pass splitting by rasterised coverage."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from cell import brush as bm
from cell.cellfile import load_cell
from cell.layout import BrushSpec, MotionSpec
from planner.motion import toolpath as tp
from planner.strokes import passes as ps
from planner.strokes.stroke import Stroke

TOL = 1e-4
FLAT = BrushSpec(kind="flat", width=0.012, thickness=0.003, length=0.022, press_full=0.004,
                 press_max=0.006, paint_per_dip=2e-3)
MOTION = MotionSpec(approach_height=0.015, travel_height=0.04, cup_clearance=0.02,
                    paint_speed=0.1, approach_speed=0.05, travel_speed=0.5, touchdown_length=0.008)


def make_cell(brush: BrushSpec = FLAT, motion: MotionSpec = MOTION):
    """The default cell with this test's brush and motion settings."""
    cell = load_cell(None)
    return replace(cell, tool=replace(cell.tool, brush=brush), motion=motion)


def bezier(p0, p1, p2, r0=0.003, r1=0.005):
    return Stroke("bezier", np.array([p0, p1, p2], float), np.array([r0, r1]), 0.5)


STRAIGHT = bezier([0.02, 0.03], [0.08, 0.05], [0.14, 0.07])
# a tight U: the tangent turns 168 deg, radius of curvature 1 mm at the apex (a^2 / h)
TIGHT = bezier([0.05, 0.05], [0.06, 0.15], [0.07, 0.05], 0.002, 0.0055)
# a near-cusp: 6.7 um radius at the apex, far below the tolerance
HAIRPIN = bezier([0.05, 0.05], [0.10, 0.20], [0.052, 0.05], 0.003, 0.003)
_a = np.linspace(0.0, 3.2 * np.pi, 80)
SPIRAL = Stroke("polyline", np.c_[0.1 + (0.02 + 0.01 * _a) * np.cos(_a),
                                  0.1 + (0.02 + 0.01 * _a) * np.sin(_a)],
                np.linspace(0.002, 0.005, 80), 0.4)
ZIGZAG = Stroke("polyline", [[0.02, 0.02], [0.06, 0.05], [0.10, 0.03], [0.14, 0.08]],
                [0.002, 0.004, 0.003, 0.005], 0.4)
CASES = {"straight": STRAIGHT, "tight": TIGHT, "spiral": SPIRAL, "zigzag": ZIGZAG}


def dense_centreline(stroke: Stroke, n: int = 20001):
    """(points, unit tangents, radii) sampled densely, straight from the stroke definition."""
    if stroke.kind == "bezier":
        t = np.linspace(0, 1, n)[:, None]
        p0, p1, p2 = stroke.points
        pts = (1 - t) ** 2 * p0 + 2 * (1 - t) * t * p1 + t ** 2 * p2
        d = 2 * (1 - t) * (p1 - p0) + 2 * t * (p2 - p1)
        r = stroke.radii[0] + (stroke.radii[1] - stroke.radii[0]) * t[:, 0]
    else:
        seg = np.linalg.norm(np.diff(stroke.points, axis=0), axis=1)
        s = np.r_[0, np.cumsum(seg)]
        q = np.linspace(0, s[-1], n)
        pts = np.c_[np.interp(q, s, stroke.points[:, 0]), np.interp(q, s, stroke.points[:, 1])]
        k = np.clip(np.searchsorted(s, q, side="right") - 1, 0, len(seg) - 1)
        d = np.diff(stroke.points, axis=0)[k]
        r = np.interp(q, s, stroke.radii)
    return pts, d / np.linalg.norm(d, axis=1, keepdims=True), r


def point_to_polyline(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    a, b = poly[:-1], poly[1:]
    ab = b - a
    t = np.clip(np.einsum("pkj,kj->pk", points[:, None] - a, ab) / np.maximum(
        np.einsum("kj,kj->k", ab, ab), 1e-30), 0, 1)
    return np.min(np.linalg.norm(points[:, None] - (a + t[..., None] * ab), axis=2), axis=1)


def contact(path: tp.ToolPath) -> np.ndarray:
    return (path.phase > tp.APPROACH) & (path.phase < tp.RETRACT)


@pytest.mark.parametrize("name", ["straight", "tight", "zigzag"])
def test_chord_error_within_tolerance(name):
    stroke = CASES[name]
    path = tp.stroke_toolpath(stroke, make_cell(), tolerance=TOL)
    xy = path.p_C[contact(path), :2]
    curve, _, _ = dense_centreline(stroke, 5001)
    assert point_to_polyline(curve, xy).max() <= TOL * 1.001  # curve near the tool path
    assert point_to_polyline(xy, curve).max() <= 1e-5  # every pose on the curve


def test_sampling_is_adaptive():
    cell = make_cell()
    n = {name: len(tp.stroke_toolpath(s, cell).s) for name, s in CASES.items()}
    even = bezier([0.02, 0.03], [0.08, 0.05], [0.14, 0.07], 0.004, 0.004)
    assert len(tp.stroke_toolpath(even, cell).s) == 6  # hover, contact, 2 ramp ends, contact, hover
    assert n["straight"] < n["tight"]  # more poses where the width (so the yaw) changes
    assert len(tp.stroke_toolpath(TIGHT, cell, tolerance=TOL / 10).s) > n["tight"]


@pytest.mark.parametrize("name", list(CASES))
def test_yaw_continuous_and_following_the_tangent(name):
    stroke = CASES[name]
    step = np.radians(3.0)
    path = tp.stroke_toolpath(stroke, make_cell(), yaw_step=step)
    assert np.max(np.abs(np.diff(path.yaw))) <= step + 1e-9
    # the brush turns with the path: start to end it turns as much as the tangent does
    # (mod pi at each end), the tangent angle unwrapped from dense sampling
    _, tangent, _ = dense_centreline(stroke)
    heading = np.unwrap(np.arctan2(tangent[:, 1], tangent[:, 0]))
    on = contact(path)
    rel = bm.pose_for_width(FLAT, path.target_width[on]).rel_yaw
    turned = (path.yaw[on][-1] - rel[-1]) - (path.yaw[on][0] - rel[0])
    want = heading[-1] - heading[0]
    assert abs(turned - want - np.pi * np.round((turned - want) / np.pi)) < 1e-3
    assert abs(turned - want) < np.pi / 2 + 1e-3  # and not half a turn more or less


def test_tangent_turning_more_than_half_a_turn_keeps_turning():
    path = tp.stroke_toolpath(SPIRAL, make_cell())
    assert np.ptp(path.yaw) > 3 * np.pi  # a 3.2 pi spiral: no wrap back to [-pi/2, pi/2)


def test_near_cusp_turns_the_short_way():
    """At an apex far tighter than the tolerance the brush turns the short way mod pi
    (the arms need the same yaw mod pi), in small steps, instead of spinning half a turn."""
    path = tp.stroke_toolpath(HAIRPIN, make_cell())
    assert np.max(np.abs(np.diff(path.yaw))) <= np.radians(3.0) + 1e-9
    assert abs(path.yaw[-1] - path.yaw[0]) < np.radians(5.0)  # a symmetric hairpin
    apex = HAIRPIN.at(0.5)
    arms = (path.phase == tp.PAINT) & (np.linalg.norm(path.p_C[:, :2] - apex, axis=1) > 0.01)
    _, tangent, _ = dense_centreline(HAIRPIN)
    pts = dense_centreline(HAIRPIN)[0]
    nearest = np.argmin(np.linalg.norm(path.p_C[arms, None, :2] - pts[None], axis=2), axis=1)
    rel = path.yaw[arms] - np.pi / 2 - np.arctan2(tangent[nearest, 1], tangent[nearest, 0])
    np.testing.assert_allclose(bm.mark_width(FLAT, rel, path.press[arms]), 0.006, rtol=0.01)


@pytest.mark.parametrize("name", list(CASES))
def test_painted_width_matches_the_request(name):
    """Forward model at the pose's yaw relative to an independently computed tangent."""
    stroke = CASES[name]
    path = tp.stroke_toolpath(stroke, make_cell())
    pts, tangent, radius = dense_centreline(stroke)
    on = path.phase == tp.PAINT
    nearest = np.argmin(np.linalg.norm(path.p_C[on, None, :2] - pts[None], axis=2), axis=1)
    theta = np.arctan2(tangent[nearest, 1], tangent[nearest, 0])
    rel = path.yaw[on] - np.pi / 2 - theta
    painted = bm.mark_width(FLAT, rel, path.press[on])
    requested = 2 * radius[nearest]
    check = np.ones(len(rel), bool)
    if stroke.kind == "polyline":  # outside the corners, where the yaw turns (module notes)
        vertices = stroke.points[1:-1]
        seg = np.linalg.norm(np.diff(stroke.points, axis=0), axis=1)
        window = np.minimum(0.5 * FLAT.width, 0.5 * np.minimum(seg[:-1], seg[1:]))
        gap = np.linalg.norm(path.p_C[on, None, :2] - vertices[None], axis=2)
        nearest_vertex = np.argmin(gap, axis=1)
        check = gap[np.arange(len(gap)), nearest_vertex] >= window[nearest_vertex] - 1e-9
        assert check.sum() >= len(stroke.points) - 1  # at least one per segment
    np.testing.assert_allclose(painted[check], requested[check], rtol=0.01)
    assert not path.too_narrow and not path.too_wide


def test_out_of_range_widths_are_flagged_not_changed_silently():
    cell = make_cell()
    thin = tp.stroke_toolpath(bezier([0.0, 0.0], [0.05, 0.0], [0.1, 0.0], 0.001, 0.001), cell)
    assert thin.too_narrow and not thin.too_wide
    fat = tp.stroke_toolpath(bezier([0.0, 0.0], [0.05, 0.0], [0.1, 0.0], 0.01, 0.01), cell)
    assert fat.too_wide and not fat.too_narrow
    assert fat.width.max() == pytest.approx(bm.max_width(FLAT))


def test_ramps_approach_and_retract():
    path = tp.stroke_toolpath(TIGHT, make_cell())
    L, h = MOTION.touchdown_length, MOTION.approach_height
    assert path.phase.tolist() == sorted(path.phase.tolist())
    assert set(path.phase.tolist()) == set(range(5))
    first, last = path.phase_range(tp.APPROACH), path.phase_range(tp.RETRACT)
    assert first == slice(0, 1) and last == slice(len(path.s) - 1, len(path.s))
    np.testing.assert_allclose(path.p_C[0], [*TIGHT.start, h])
    np.testing.assert_allclose(path.p_C[-1], [*TIGHT.end, h])
    assert path.yaw[0] == path.yaw[1] and path.yaw[-1] == path.yaw[-2]  # vertical moves
    on = contact(path)
    s, z, length = path.s[on], path.p_C[on, 2], path.s[-1]
    assert z[0] == 0.0 and z[-1] == 0.0  # first and last contact at the surface
    nominal = bm.nominal_press(FLAT)
    ramp = np.clip(np.minimum(s, length - s) / L, 0, 1)
    np.testing.assert_allclose(-z, nominal * ramp, atol=1e-12)
    assert np.all(path.s[path.phase == tp.TOUCHDOWN] < L)
    assert np.all(path.s[path.phase == tp.LIFTOFF] > length - L)
    paint = path.phase == tp.PAINT
    np.testing.assert_allclose(path.press[paint], nominal)
    np.testing.assert_allclose(path.press, -path.p_C[:, 2])
    curve, _, _ = dense_centreline(TIGHT, 200001)
    assert length == pytest.approx(np.sum(np.linalg.norm(np.diff(curve, axis=0), axis=1)), rel=1e-6)


def test_short_stroke_is_all_ramp_and_a_dot_goes_straight_down():
    cell = make_cell()
    short = tp.stroke_toolpath(bezier([0.0, 0.0], [0.003, 0.0], [0.006, 0.0]), cell)
    # 6 mm long: both ramps 3 mm (not 8 mm), the painting press reached at the middle only
    assert short.press.max() == pytest.approx(bm.nominal_press(FLAT))
    assert short.s[short.phase == tp.PAINT] == pytest.approx([0.003])
    np.testing.assert_allclose(short.press[1:-1], bm.nominal_press(FLAT) * np.minimum(
        short.s[1:-1], 0.006 - short.s[1:-1]) / 0.003, atol=1e-12)
    dot = tp.stroke_toolpath(bezier([0.05, 0.05], [0.05, 0.05], [0.05, 0.05]), cell)
    assert dot.phase.tolist() == [0, 1, 2, 3, 4]
    np.testing.assert_allclose(dot.p_C[:, :2], 0.05)
    np.testing.assert_allclose(dot.p_C[:, 2], [0.015, 0, -bm.nominal_press(FLAT), 0, 0.015])


@pytest.mark.parametrize("name", list(CASES))
def test_tool_frame_is_vertical_and_proper(name):
    path = tp.stroke_toolpath(CASES[name], make_cell())
    X = path.X_CT()
    R = X[:, :3, :3]
    np.testing.assert_allclose(np.einsum("mji,mjk->mik", R, R), np.broadcast_to(np.eye(3), R.shape),
                               atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(R), 1.0)
    np.testing.assert_allclose(R[:, :, 2], np.broadcast_to([0, 0, -1], (len(R), 3)))
    np.testing.assert_allclose(X[:, :3, 3], path.p_C)
    np.testing.assert_allclose(X[:, 3], np.broadcast_to([0, 0, 0, 1], (len(R), 4)))


def test_full_width_puts_the_brush_width_across_the_path():
    """Tool x is the width direction: on a face-on stroke along canvas x it lies along y."""
    stroke = bezier([0.0, 0.0], [0.05, 0.0], [0.1, 0.0], 0.006, 0.006)
    X = tp.stroke_toolpath(stroke, make_cell()).X_CT()
    np.testing.assert_allclose(np.abs(X[:, :3, 0]), np.broadcast_to([0, 1, 0], (len(X), 3)),
                               atol=1e-12)


def test_yaw_rate_on_a_circle_is_its_curvature():
    a = np.linspace(0, np.pi, 181)
    arc = Stroke("polyline", np.c_[0.02 * np.cos(a), 0.02 * np.sin(a)], np.full(181, 0.004), 0.5)
    rate = tp.stroke_toolpath(arc, make_cell()).max_yaw_rate
    assert rate == pytest.approx(1 / 0.02, rel=0.02)
    even = bezier([0.02, 0.03], [0.08, 0.05], [0.14, 0.07], 0.004, 0.004)
    assert tp.stroke_toolpath(even, make_cell()).max_yaw_rate < 1e-9
    # a widening straight stroke turns the brush as its width changes: 10 mm to 6 mm
    rel = np.arccos((np.array([0.006, 0.010]) - FLAT.thickness) / (FLAT.width - FLAT.thickness))
    rate = tp.stroke_toolpath(STRAIGHT, make_cell()).max_yaw_rate
    assert rate > abs(np.diff(rel)[0]) / STRAIGHT.length


def test_a_smooth_polyline_gets_a_pose_per_vertex_and_its_yaw_between_them():
    """A polyline sampled from a smooth curve (1 deg per vertex) and then a 90 deg corner:
    the smooth vertices get one pose each (no blend poses), and the yaw a controller
    interpolates between the poses stays within half a vertex's turn of the yaw the dense
    tangent and width ask for; the corner still turns over the brush's half-width."""
    a = np.radians(np.arange(0.0, 61.0))  # 61 vertices, 1 deg apart, on a 40 mm arc
    arc = np.c_[0.05 + 0.04 * np.sin(a), 0.05 + 0.04 * (1 - np.cos(a))]
    leg = arc[-1] + np.outer(np.linspace(0.004, 0.03, 3), [-np.sin(a[-1]), np.cos(a[-1])])
    stroke = Stroke("polyline", np.vstack([arc, leg]), np.full(len(arc) + 3, 0.0045), 0.5)
    path = tp.stroke_toolpath(stroke, make_cell())
    on = path.phase == tp.PAINT
    gap = np.linalg.norm(path.p_C[on, None, :2] - stroke.points[None], axis=2).min(axis=1)
    corner = np.linalg.norm(path.p_C[on, :2] - arc[-1], axis=1) <= 0.5 * FLAT.width + 1e-9
    off_vertex = (gap > 1e-9) & ~corner
    assert off_vertex.sum() <= 2  # the two ramp ends alone
    assert corner.sum() >= 3  # the corner's window: its ends, the vertex, the turn between
    pts, tangent, radius = dense_centreline(stroke)
    s = np.r_[0, np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))]
    ramp = MOTION.touchdown_length
    check = (s > ramp) & (s < s[-1] - ramp) & \
        (np.linalg.norm(pts - arc[-1], axis=1) > 0.5 * FLAT.width)
    want = np.arctan2(tangent[:, 1], tangent[:, 0]) + np.pi / 2 + \
        bm.pose_for_width(FLAT, 2 * radius).rel_yaw
    held = np.interp(s, path.s[on], path.yaw[on])  # MoveL: yaw linear along each move
    error = np.abs((held - want + np.pi / 2) % np.pi - np.pi / 2)[check]
    assert error.max() <= np.radians(0.5) + 1e-6


def test_round_brush_keeps_its_yaw_and_sets_width_by_press():
    round_brush = replace(FLAT, kind="round", width=0.008)
    stroke = bezier([0.02, 0.03], [0.08, 0.09], [0.14, 0.03], 0.0025, 0.004)
    path = tp.stroke_toolpath(stroke, make_cell(round_brush))
    assert not path.too_narrow
    assert np.all(path.yaw == 0.0)
    paint = path.phase == tp.PAINT
    np.testing.assert_allclose(bm.mark_width(round_brush, 0.0, path.press[paint]),
                               path.target_width[paint], rtol=1e-9)


@pytest.mark.parametrize("name", list(CASES))
def test_reversed_stroke_paints_the_same_brush_poses(name):
    stroke = CASES[name]
    assert ps.can_reverse(stroke, FLAT)
    assert ps.can_reverse(stroke, replace(FLAT, kind="round"))
    cell = make_cell()
    fwd, rev = tp.stroke_toolpath(stroke, cell), tp.stroke_toolpath(stroke.reversed(), cell)
    on = rev.phase == tp.PAINT
    length = fwd.s[-1]
    at = length - rev.s[on]  # the same centreline point seen from the other end
    np.testing.assert_allclose(np.interp(at, fwd.s[1:-1], fwd.press[1:-1]), rev.press[on],
                               atol=1e-9)
    dyaw = np.interp(at, fwd.s[1:-1], fwd.yaw[1:-1]) - rev.yaw[on]
    assert np.max(np.abs(dyaw - np.pi * np.round(dyaw / np.pi))) < np.radians(3.0)


# -- passes --------------------------------------------------------------------------------

PIX = 0.25e-3


def raster(strokes, lo, shape):
    """Disc-sweep footprints on a PIX grid: a pixel centre within r of a dense centre point."""
    img = np.zeros(shape, bool)
    ix, iy = lo[0] + (np.arange(shape[0]) + 0.5) * PIX, lo[1] + (np.arange(shape[1]) + 0.5) * PIX
    for stroke in strokes:
        pts, _, r = dense_centreline(stroke, 3000)
        for (x, y), rr in zip(pts, r):
            i0, i1 = np.searchsorted(ix, [x - rr, x + rr])
            j0, j1 = np.searchsorted(iy, [y - rr, y + rr])
            img[i0:i1, j0:j1] |= (ix[i0:i1, None] - x) ** 2 + (iy[None, j0:j1] - y) ** 2 <= rr * rr
    return img


@pytest.mark.parametrize("stroke", [
    bezier([0.05, 0.05], [0.10, 0.05], [0.15, 0.05], 0.015, 0.015),
    bezier([0.05, 0.05], [0.12, 0.15], [0.20, 0.05], 0.008, 0.02),
    Stroke("polyline", [[0.05, 0.05], [0.10, 0.08], [0.15, 0.06], [0.20, 0.10]],
           [0.010, 0.012, 0.015, 0.010], 0.5),
], ids=["straight", "curved", "polyline"])
def test_passes_cover_the_footprint(stroke):
    passes = ps.split_into_passes(stroke, FLAT)
    assert len(passes) == np.ceil(2 * stroke.max_radius * (1 + ps.PASS_OVERLAP) / FLAT.width)
    assert all(2 * p.max_radius <= bm.max_width(FLAT) for p in passes)
    assert all(p.grey == stroke.grey and p.index == stroke.index for p in passes)
    lo, shape = np.array([0.0, -0.01]), (1000, 800)
    want, got = raster([stroke], lo, shape), raster(passes, lo, shape)
    assert want[0].sum() == want[-1].sum() == want[:, 0].sum() == want[:, -1].sum() == 0
    assert (want & got).sum() >= 0.99 * want.sum()
    assert (got & ~want).sum() <= 0.15 * want.sum()  # and not much beyond it


def test_a_stroke_the_brush_can_paint_is_not_split():
    assert ps.split_into_passes(STRAIGHT, FLAT) == [STRAIGHT]
