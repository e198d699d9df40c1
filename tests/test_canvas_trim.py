"""Trimming stroke centrelines at the canvas edge (planner.strokes.canvas_trim)."""

import numpy as np

from planner.strokes.canvas_trim import EDGE_MARGIN, trim_to_canvas
from planner.strokes.stroke import BEZIER, POLYLINE, Stroke

SIZE = (0.25, 0.2)


def poly(points, r=0.002):
    points = np.asarray(points, float)
    return Stroke(POLYLINE, points, np.full(len(points), r), 0.5, "t", 3)


def test_a_stroke_on_the_canvas_is_returned_unchanged():
    s = Stroke(BEZIER, [[0.05, 0.05], [0.1, 0.15], [0.2, 0.05]], [0.002, 0.004], 0.3)
    assert trim_to_canvas(s, SIZE) == [s]


def test_a_stroke_leaving_the_canvas_ends_on_its_edge():
    s = poly([[0.1, 0.1], [0.3, 0.1]], r=0.001)  # runs 50 mm past x = 0.25
    (piece,) = trim_to_canvas(s, SIZE)
    assert np.allclose(piece.points[-1], [SIZE[0] - EDGE_MARGIN, 0.1])
    assert np.allclose(piece.points[0], [0.1, 0.1])
    assert piece.grey == s.grey and piece.index == s.index


def test_radius_is_interpolated_at_the_cut():
    s = Stroke(POLYLINE, [[0.15, 0.1], [0.35, 0.1]], [0.002, 0.006], 0.5)
    (piece,) = trim_to_canvas(s, SIZE)
    t = (SIZE[0] - 0.15) / 0.2  # cut on the edge, then moved EDGE_MARGIN inwards
    assert np.isclose(piece.radii[-1], 0.002 + t * 0.004)


def test_leaving_and_coming_back_gives_two_pieces_on_the_canvas():
    s = poly([[0.1, 0.15], [0.1, 0.25], [0.2, 0.25], [0.2, 0.15]])  # out over the top edge
    pieces = trim_to_canvas(s, SIZE)
    assert len(pieces) == 2
    for p in pieces:
        assert np.all(p.points >= 0) and np.all(p.points[:, 0] <= SIZE[0])
        assert np.all(p.points[:, 1] <= SIZE[1] - EDGE_MARGIN + 1e-12)
    assert np.allclose(pieces[0].points[0], [0.1, 0.15])
    assert np.allclose(pieces[1].points[-1], [0.2, 0.15])


def test_a_stroke_wholly_off_the_canvas_has_no_pieces():
    assert trim_to_canvas(poly([[-0.1, 0.1], [-0.05, 0.1]]), SIZE) == []


def test_a_stroke_from_edge_to_edge_is_kept_between_the_edges():
    s = poly([[0.0, 0.022], [0.25, 0.022]], r=0.005)  # both ends exactly on the edges
    (piece,) = trim_to_canvas(s, SIZE)
    assert np.allclose(piece.points, [[EDGE_MARGIN, 0.022], [SIZE[0] - EDGE_MARGIN, 0.022]])


def test_a_stroke_along_the_edge_is_painted_just_inside_it():
    s = poly([[0.05, 0.0], [0.2, 0.0]])  # the centreline lies on the canvas's lower edge
    (piece,) = trim_to_canvas(s, SIZE)
    assert np.allclose(piece.points, [[0.05, EDGE_MARGIN], [0.2, EDGE_MARGIN]])
