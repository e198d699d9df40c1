"""Which way each stroke turns the flat brush: the choice against brute force, its end yaws
against the tool paths, and the planned program's joint 6 between two strokes."""

from __future__ import annotations

import itertools
from dataclasses import replace

import numpy as np
import pytest

from planner.motion import brush_turns as bt
from planner.motion import planning
from planner.motion import toolpath as tp
from planner.motion.planning import plan_motion
from planner.motion.program import Phase
from planner.ordering.operations import Dip, Paint, Travel, Wipe
from planner.ordering.plan import Plan
from planner.strokes.centreline import Centreline, end_headings, half_turn
from planner.strokes.stroke import BEZIER, POLYLINE, Stroke
from transfer_stub import straight_transfer


def _line(start, heading_deg, width, index, length=0.04):
    """A straight stroke of one width (m) from `start` (canvas m)."""
    h = np.radians(heading_deg)
    end = np.asarray(start) + length * np.array([np.cos(h), np.sin(h)])
    return Stroke(POLYLINE, np.array([start, end]), np.full(2, width / 2), 0.5, index=index)


STROKES = [
    Stroke(BEZIER, np.array([[0.02, 0.03], [0.08, 0.05], [0.14, 0.07]]), np.array([0.003, 0.005]),
           0.5),
    Stroke(BEZIER, np.array([[0.05, 0.05], [0.06, 0.15], [0.07, 0.05]]),
           np.array([0.002, 0.0055]), 0.5),
    Stroke(POLYLINE, np.array([[0.02, 0.02], [0.06, 0.05], [0.10, 0.03], [0.14, 0.08]]),
           np.array([0.002, 0.004, 0.003, 0.005]), 0.4),
    Stroke(BEZIER, np.array([[0.05, 0.05], [0.05, 0.05], [0.09, 0.08]]),  # B' = 0 at its start
           np.array([0.002, 0.004]), 0.5),
]
DOTS = [Stroke(POLYLINE, np.array([[0.1, 0.1], [0.1, 0.1]]), np.array([0.003, 0.003]), 0.4),
        Stroke(BEZIER, np.array([[0.1, 0.1]] * 3), np.array([0.002, 0.004]), 0.4)]


@pytest.mark.parametrize("m", [2, 3, 5, 8])
def test_the_chosen_ways_cost_what_brute_force_finds_least(m):
    rng = np.random.default_rng(m)
    for _ in range(20):
        cost = rng.uniform(0.0, 1.0, (m - 1, 2, 2))
        cost[rng.uniform(size=cost.shape) < 0.2] = 0.0  # ties too

        def total(ways):
            return sum(cost[k, ways[k], ways[k + 1]] for k in range(m - 1))

        best = min(total(w) for w in itertools.product((0, 1), repeat=m))
        ways = bt._cheapest(cost)
        assert len(ways) == m and total(ways) == pytest.approx(best, abs=1e-12)
    assert bt._cheapest(np.zeros((m - 1, 2, 2))) == [0] * m  # nothing to gain: all plain


def test_end_headings_are_the_centrelines_own():
    for stroke in STROKES:
        line = Centreline(stroke, 1e-4, 0.006)
        _, heading, radius = line.eval(np.array([0.0, 1.0 if stroke.kind == BEZIER
                                                 else line.length]))
        got_heading, got_radius = end_headings(stroke, 0.006)
        np.testing.assert_allclose(half_turn(got_heading - heading), 0.0, atol=1e-12)
        np.testing.assert_allclose(got_radius, radius, atol=1e-15)
        if stroke.kind == POLYLINE:  # and against the end segments' own directions
            d = np.diff(stroke.points, axis=0)[[0, -1]]
            np.testing.assert_allclose(half_turn(got_heading - np.arctan2(d[:, 1], d[:, 0])),
                                       0.0, atol=1e-12)
            np.testing.assert_allclose(got_radius, stroke.radii[[0, -1]], atol=1e-15)


def test_end_yaws_are_where_the_tool_paths_hold_the_brush(cell):
    yaws = bt.end_yaws(STROKES + DOTS, cell)
    for stroke, (plain, mirrored) in zip(STROKES + DOTS, yaws):
        for ends, way in ((plain, False), (mirrored, True)):
            path = tp.stroke_toolpath(stroke, cell, mirrored=way)
            np.testing.assert_allclose(half_turn(path.yaw[[0, -1]] - ends), 0.0, atol=1e-9)
    # a stroke painted at an angle turns the brush the other way; a full-width one cannot
    assert np.all(np.abs(half_turn(yaws[:, 0] - yaws[:, 1])) > np.radians(5))
    full = _line([0.1, 0.1], 0.0, cell.tool.brush.width, 0)
    np.testing.assert_allclose(np.diff(bt.end_yaws([full], cell)[0], axis=0), 0.0, atol=1e-12)


def test_a_mirrored_stroke_paints_the_same_widths_turned_the_other_way(cell):
    from cell.brush import mark_width

    stroke = _line([0.1, 0.1], 30.0, 0.007, 0)
    brush = cell.tool.brush
    for way, sign in ((False, 1.0), (True, -1.0)):
        path = tp.stroke_toolpath(stroke, cell, mirrored=way)
        on = path.phase == tp.PAINT
        rel = half_turn(path.yaw[on] - np.pi / 2 - np.radians(30.0))
        assert np.all(sign * rel > np.radians(20))  # the face turned that way off the path
        np.testing.assert_allclose(mark_width(brush, rel, path.press[on]), 0.007, rtol=1e-6)


def _plan(ops):
    return Plan(tuple(ops), None, (0.25, 0.25), "<test>", 0.0)


def _pair(cell):
    """Two strokes painted one after the other whose plain ways turn the brush 90 deg
    between them (a rel_yaw of 45 deg each, headings 90 deg apart) and mirrored 0."""
    brush = cell.tool.brush
    width = brush.thickness + (brush.width - brush.thickness) * np.cos(np.radians(45.0))
    a, b = _line([0.10, 0.10], 0.0, width, 0), _line([0.16, 0.08], 90.0, width, 1)
    ops = [Dip("grey10", 0.1), Wipe("grey10"), Paint(a, 0), Travel((0.14, 0.10), (0.16, 0.08)),
           Paint(b, 1)]
    return ops


def _hop_turns(program) -> np.ndarray:
    """Joint 6's turns (rad) on the transfers between strokes, in order."""
    segs = program.segments
    out = []
    for i in range(1, len(segs) - 1):
        if segs[i].phase is Phase.TRAVEL and segs[i - 1].phase is segs[i + 1].phase \
                is Phase.APPROACH:
            q = segs[i].trajectory.eval(np.array([0.0, segs[i].duration]))[0]
            out.append(abs(q[1, 5] - q[0, 5]))
    return np.array(out)


def test_strokes_painted_one_after_the_other_turn_joint_6_the_short_way(cell, scene):
    ops = _pair(cell)
    assert len(bt.mirrored_strokes(ops, cell)) == 1
    assert bt.mirrored_strokes(ops[:3] + [Dip("grey10", 0.1)] + ops[3:], cell) == frozenset()
    program = plan_motion(_plan(ops), cell, scene, progress=False, transfer=straight_transfer)
    assert program.notes[-1].startswith(planning.TURNED + " on 1 of 2 strokes")
    assert _hop_turns(program)[0] < np.radians(10)  # plain both: about 90 deg (below)


def test_the_turn_between_strokes_is_the_yaw_change_less_joint_1s(cell, scene, monkeypatch):
    """The model's joint-6 turn of each hop against the one IK gives the planned program
    (every stroke plain)."""
    rng = np.random.default_rng(3)
    brush = cell.tool.brush
    strokes = [_line(rng.uniform(0.05, 0.2, 2), rng.uniform(0, 180),
                     rng.uniform(brush.thickness, brush.width), k, 0.02) for k in range(6)]
    ops = [Dip("grey10", 0.1), Wipe("grey10")]
    for a, b in zip(strokes, strokes[1:]):
        ops += [Paint(a, a.index), Travel(tuple(a.points[-1]), tuple(b.points[0]))]
    ops.append(Paint(strokes[-1], strokes[-1].index))
    monkeypatch.setattr(planning, "mirrored_strokes", lambda ops, cell: frozenset())
    plain = plan_motion(_plan(ops), cell, scene, progress=False, transfer=straight_transfer)
    ends = bt.end_yaws(strokes, cell)[:, 0] - bt._bearings(strokes, cell)
    model = np.abs(half_turn(ends[1:, 0] - ends[:-1, 1]))
    turns = _hop_turns(plain)
    assert len(turns) == 5 and model.max() > np.radians(20)
    np.testing.assert_allclose(np.abs(half_turn(turns)), model, atol=np.radians(0.2))


def test_a_mirrored_stroke_that_fails_is_painted_plainly(cell, scene, monkeypatch):
    """Where the mirrored path is out of reach (here: moved 2 m away) the plain one, which
    `bristle check` checks, is planned instead: the same program as all plain, every
    path's joint-6 turn carried on from the one before."""
    ops = _pair(cell)
    c = _line([0.18, 0.14], 20.0, 0.006, 2)
    ops += [Travel((0.16, 0.12), (0.18, 0.14)), Paint(c, 2)]
    assert len(bt.mirrored_strokes(ops, cell)) >= 1
    made = planning.stroke_motion

    def far_when_mirrored(cell, stroke, mirrored=False):
        motion = made(cell, stroke, mirrored)
        if not mirrored:
            return motion
        X = motion.X_BT.copy()
        X[:, 0, 3] += 2.0
        return replace(motion, X_BT=X)

    monkeypatch.setattr(planning, "stroke_motion", far_when_mirrored)
    program = plan_motion(_plan(ops), cell, scene, progress=False, transfer=straight_transfer)
    monkeypatch.setattr(planning, "mirrored_strokes", lambda ops, cell: frozenset())
    plain = plan_motion(_plan(ops), cell, scene, progress=False, transfer=straight_transfer)
    assert program.notes[-1].startswith(planning.TURNED + " on 0 of 3 strokes")
    assert program.cycle_time == pytest.approx(plain.cycle_time, abs=1e-9)
    np.testing.assert_allclose(_hop_turns(program), _hop_turns(plain), atol=1e-12)
    assert _hop_turns(program)[0] > np.radians(80)
