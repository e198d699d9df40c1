"""The plan: same picture as planned, exact JSON round trip, summary, `bristle plan`.

Picture: the plan's pieces (passes and budget pieces) rasterised in plan order against the
passes of the strokes in input order; identical images, also with a budget small enough to
cut many passes into pieces. A Bezier that is cut becomes its polyline within SPLIT_TOL
(0.01 mm) first (test_schedule: the pieces' union is exactly that polyline), so for those
the reference is that polyline: the rasteriser draws a Bezier through its own polyline
(within 1/8 pixel), which a different polyline can cross at a pixel centre.
"""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from bristle.cli import main
from cell.cellfile import load_cell
from planner.ordering.operations import Dip, Paint, Station, Travel
from planner.ordering.plan import make_plan
from planner.ordering.plan_file import PlanFileError, plan_from_json, plan_to_json, read_plan, write_plan
from planner.ordering.schedule import SPLIT_TOL
from planner.strokes.canvas_trim import trim_to_canvas
from planner.strokes.passes import split_into_passes
from planner.strokes.quantise import quantise
from planner.strokes.raster import rasterize
from planner.strokes.stroke import POLYLINE, Stroke
from planner.strokes.stroke_file import write_strokes
from planner.strokes.synthetic_sets import portrait_strokes, random_strokes


@pytest.fixture(scope="module")
def cell():
    return load_cell(None)


def _strokes(cell, n, seed, random=False):
    size = (cell.canvas.width, cell.canvas.height)
    raw = random_strokes(n, size, seed) if random else portrait_strokes(n, size, seed)
    return quantise(raw, size, cell.greys)[0]


@pytest.fixture(scope="module")
def small_plan(cell):
    strokes = _strokes(cell, 40, 5)
    return strokes, make_plan(strokes, cell)


@pytest.mark.parametrize("budget_mm2, random", [(2000, False), (2000, True), (400, True)])
def test_plan_paints_the_input_picture(cell, budget_mm2, random):
    brush = replace(cell.tool.brush, paint_per_dip=budget_mm2 * 1e-6)
    cell = replace(cell, tool=replace(cell.tool, brush=brush))
    strokes = _strokes(cell, 200, 7, random)
    plan = make_plan(strokes, cell)
    size = plan.canvas_size
    cut = {(op.source, op.pass_index) for op in plan.paints if op.pieces > 1}
    whole = [p for s in strokes for p in split_into_passes(s, brush)]
    passes = [(i, k, p) for i, s in enumerate(strokes)
              for k, p in enumerate(piece for q in split_into_passes(s, brush)
                                    for piece in trim_to_canvas(q, size))]
    cut_beziers = [p for i, k, p in passes if (i, k) in cut and p.kind != POLYLINE]
    reference = [p if p.kind == POLYLINE or (i, k) not in cut
                 else Stroke(POLYLINE, *p.centreline(SPLIT_TOL), p.grey) for i, k, p in passes]
    planned = [op.stroke for op in plan.paints]
    assert np.array_equal(rasterize(reference, size, px_per_m=1000),
                          rasterize(planned, size, px_per_m=1000))
    assert plan.summary.planned.colour_changes * 3 <= plan.summary.input.colour_changes
    # Trimming at the canvas edge loses paint only within a brush radius of the edge
    # (compared on polyline passes: a trimmed Bezier is flattened, which moves edge pixels).
    polys = [p for p in whole if p.kind == POLYLINE]
    lost = rasterize(polys, size, px_per_m=1000) != rasterize(
        [q for p in polys for q in trim_to_canvas(p, size)], size, px_per_m=1000)
    rows, cols = np.nonzero(lost)
    assert len(rows) > 0  # the sets do reach past the edge: the trim is exercised
    reach = max(p.max_radius for p in polys) * 1000 + 1
    near_edge = ((rows < reach) | (rows >= lost.shape[0] - reach)
                 | (cols < reach) | (cols >= lost.shape[1] - reach))
    assert near_edge.all()
    if budget_mm2 == 400:
        assert plan.summary.budget_splits > 10 and cut_beziers


def test_summary_before_and_after(small_plan):
    strokes, plan = small_plan
    s = plan.summary
    assert s.input.strokes == s.planned.strokes == len(strokes)
    assert s.input.paint_ops == s.planned.paint_ops == len(plan.paints)
    assert s.planned.painted_length == pytest.approx(s.input.painted_length, rel=1e-12)
    assert s.planned.colour_changes < s.input.colour_changes
    assert s.planned.dips == sum(isinstance(op, Dip) for op in plan.ops)
    assert s.planned.washes == s.planned.colour_changes + 1  # each change, and at the end
    assert "colour changes" in s.table() and "optimised order" in s.table()


def test_json_round_trip_is_exact(small_plan, tmp_path):
    _, plan = small_plan
    text = plan_to_json(plan)
    back = plan_from_json(json.loads(text))
    assert plan_to_json(back) == text
    assert back.summary == plan.summary
    assert len(back.ops) == len(plan.ops)
    for a, b in zip(plan.ops, back.ops):
        assert type(a) is type(b)
        if isinstance(a, Paint):
            assert (a.source, a.reversed, a.pass_index, a.passes, a.piece, a.pieces) == \
                (b.source, b.reversed, b.pass_index, b.passes, b.piece, b.pieces)
            assert np.array_equal(a.stroke.points, b.stroke.points)
            assert np.array_equal(a.stroke.radii, b.stroke.radii)
            assert (a.stroke.kind, a.stroke.grey, a.stroke.source, a.stroke.index) == \
                (b.stroke.kind, b.stroke.grey, b.stroke.source, b.stroke.index)
        else:
            assert a == b
    assert (back.source, back.source_sha256) == (plan.source, plan.source_sha256)
    assert any(isinstance(op, Travel) and isinstance(op.end, Station) for op in back.ops)
    write_plan(tmp_path / "plan.json", plan)
    assert plan_to_json(read_plan(tmp_path / "plan.json")) == text


def test_a_version_2_plan_reads_as_the_same_plan(small_plan):
    """Version 2 wrote every paint field, every stroke's source and all its radii."""
    plan = small_plan[1]
    doc = json.loads(plan_to_json(plan))
    ops = []
    for item in doc["operations"]:
        if item["op"] == "paint":
            stroke = dict(item["stroke"])
            if "radius" in stroke:
                stroke["radii"] = [stroke.pop("radius")] * len(stroke["points"])
            stroke.setdefault("source", doc["source"])
            item = {"op": "paint", "source": item["source"], "reversed": False, "pass": 0,
                    "passes": 1, "piece": 0, "pieces": 1,
                    **{k: v for k, v in item.items() if k not in ("op", "source", "stroke")},
                    "stroke": stroke}
        ops.append(item)
    old = plan_from_json({**doc, "version": 2, "operations": ops}, "v2.json")
    assert plan_to_json(old) == plan_to_json(plan)
    assert any(isinstance(op, Paint) and op.passes > 1 for op in plan.ops)


def test_bad_plan_files(small_plan, tmp_path):
    doc = json.loads(plan_to_json(small_plan[1]))
    cases = [({**doc, "version": 7}, "version 7"),
             ({**doc, "version": 1}, "plan version 1: this bristle reads versions 2, 3"),
             ({**doc, "format": "x"}, "not a bristle plan"),
             ({**doc, "operations": doc["operations"][:3] + [{"op": "fly"}]},
              "operation 3: unknown"),
             ({**doc, "operations": [{"op": "dip", "cup": "grey10"}]}, r"operation 0 \(dip\)"),
             ({**doc, "operations": []}, "non-empty")]
    for bad, message in cases:
        with pytest.raises(PlanFileError, match=message):
            plan_from_json(bad, "bad.json")
    (tmp_path / "x.json").write_text("{not json")
    with pytest.raises(PlanFileError, match="x.json: not a JSON plan"):
        read_plan(tmp_path / "x.json")


def test_input_order_plan(cell):
    strokes = _strokes(cell, 30, 2)
    plan = make_plan(strokes, cell, "input")
    sources = [op.source for op in plan.paints]
    assert sources == sorted(sources)
    assert plan.summary.input == plan.summary.planned


def test_bristle_plan_command(cell, tmp_path, capsys):
    size = (cell.canvas.width, cell.canvas.height)
    path = tmp_path / "strokes.json"
    write_strokes(path, portrait_strokes(30, size, seed=4), size)
    out = tmp_path / "out"
    assert main(["plan", str(path), "--out", str(out), "--plan-only"]) == 0
    printed = capsys.readouterr().out
    assert "colour changes" in printed and "quantised 30 strokes" in printed
    for name in ("plan.json", "report.txt", "preview.png", "order.png"):
        assert (out / name).stat().st_size > 0
    import cv2

    preview = cv2.imread(str(out / "preview.png"), cv2.IMREAD_GRAYSCALE)
    rows, cols = preview.shape
    assert cols > 2 * rows  # input | planned, side by side
    assert read_plan(out / "plan.json").summary.planned.strokes == 30
    assert main(["plan", str(tmp_path / "missing.json"), "--out", str(out)]) == 1
    assert "no such stroke file" in capsys.readouterr().err
