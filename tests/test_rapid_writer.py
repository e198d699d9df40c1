"""The RAPID post: golden module, preflight refusals, files (encoding, CRLF, .pgf), splitting.

The golden module (tests/golden/tiny.mod) is the whole program text for a tiny program
built from the cell layout and IK only. Output changes are safety-critical: review the
diff, then regenerate deliberately with BRISTLE_REGEN_GOLDEN=1.
"""

from __future__ import annotations

import dataclasses
import os
import re
from pathlib import Path

import numpy as np
import pytest

from cell.cellfile import load_cell
from planner.motion.program import Program
from postprocess.rapid.files import write_program
from postprocess.rapid.writer import RapidOptions, RapidPostError, render_program
from cell.contact import CANVAS
from planner.motion.program import Phase
from rapid_programs import rename_cup, replace_segment, synthetic_program, tiny_program

GOLDEN = Path(__file__).parent / "golden" / "tiny.mod"
VOLATILE = ("! Generated:", "! bristle version:")


@pytest.fixture(scope="module")
def cell():
    return load_cell(None)


@pytest.fixture(scope="module")
def tiny(cell):
    return tiny_program(cell)


def canonical(lines) -> str:
    return "\n".join(line for line in lines if not line.strip().startswith(VOLATILE)) + "\n"


def test_golden_module(cell, tiny):
    (module,) = render_program(tiny, cell, RapidOptions(timestamp="2000-01-01T00:00:00"))
    text = canonical(module.lines)
    if os.environ.get("BRISTLE_REGEN_GOLDEN"):
        GOLDEN.parent.mkdir(exist_ok=True)
        GOLDEN.write_text(text)
    assert GOLDEN.is_file(), "no golden module: run with BRISTLE_REGEN_GOLDEN=1 once"
    assert text == GOLDEN.read_text(), "RAPID output changed: review, then regenerate"


def test_module_content(cell, tiny):
    (module,) = render_program(tiny, cell, RapidOptions(timestamp="T"))
    text = "\n".join(module.lines)
    for fact in ("Strokes: synthetic.json", "sha256: " + "0" * 64, cell.name,
                 "Counts: 3 strokes, 2 dips, 1 wipes, 2 washes, 2 dries",
                 f"Predicted cycle time (planner): {tiny.cycle_time:.1f} s", "bristle version"):
        assert fact in text
    main = text[text.index("PROC main()"):]
    assert main.index("ConfL \\On;") < main.index("Move") and "ConfJ \\On;" in main
    assert re.search(r"PERS tooldata tBrush := \[TRUE,\[\[0\.000,0\.000,110\.000\],", text)
    assert "PERS wobjdata wCanvas := [FALSE,TRUE,\"\",[[500.000,-125.000,120.000]," in text
    assert "PERS num nLastStroke := 0;" in text
    for name in ("Dip_grey10", "Dip_grey30", "Wipe_grey10", "Wash", "Dry", "Stroke_1",
                 "Stroke_2", "Redip_grey30", "ResumeAt", "GoEntry"):
        assert f"PROC {name}(" in text
    robtargets = re.findall(r"\[\[[-\d.]+,[-\d.]+,[-\d.]+\],\[([-\d.,]+)\],\[(-?\d+,-?\d+,-?\d+,\d)\],"
                            r"\[9E9,9E9,9E9,9E9,9E9,9E9\]\]", text)
    moves = len(re.findall(r"\bMove(L|J) \[", text))
    assert len(robtargets) >= moves > 10
    for quat, _ in robtargets:
        q = np.array(quat.split(","), dtype=float)
        assert all(len(v.split(".")[1]) >= 6 for v in quat.split(","))
        assert abs(np.linalg.norm(q) - 1) < 1e-7
    # fine at touch-down and lift-off, a zone inside the stroke
    stroke = text[text.index("PROC Stroke_1()"):text.index("ENDPROC", text.index("PROC Stroke_1"))]
    zones = re.findall(r", (\w+), tBrush", stroke)
    assert zones[0] == "fine" and zones[-1] == "fine" and "zB1_5" not in zones
    assert "z1" in zones


def test_identifier_over_32_characters_is_refused(cell, tiny):
    long = "a_cup_with_a_name_of_thirty_chars"  # Dip_ + 33 = 37 characters
    cups = tuple(dataclasses.replace(c, name=long) if c.name == "grey10" else c for c in cell.cups)
    renamed = dataclasses.replace(cell, cups=cups)
    with pytest.raises(RapidPostError, match=r"Dip_a_cup.*37 characters \(at most 32\)"):
        render_program(rename_cup(tiny, "grey10", long), renamed)


def test_bad_module_name_is_refused(cell, tiny):
    with pytest.raises(RapidPostError, match="must start with a letter"):
        render_program(tiny, cell, RapidOptions(name="1bad"))
    with pytest.raises(RapidPostError, match="reserved word"):
        render_program(tiny, cell, RapidOptions(name="Module"))


def test_target_that_disagrees_with_its_configuration_is_refused(cell, tiny):
    i = next(i for i, s in enumerate(tiny.segments) if s.phase is Phase.PAINT)
    seg = tiny.segments[i]
    moved = seg.targets[0].X_BT.copy()
    moved[2, 3] += 0.001
    t0 = dataclasses.replace(seg.targets[0], X_BT=moved)
    with pytest.raises(RapidPostError, match=rf"segment {i} \(paint\) target 0: X_BT is 1.000 mm"):
        render_program(replace_segment(tiny, i, targets=(t0, *seg.targets[1:])), cell)
    t1 = dataclasses.replace(seg.targets[0], q=seg.targets[0].q * [1, 1, 1, 1, 0, 1] + [0, 0, 0, 0, 2.5, 0])
    with pytest.raises(RapidPostError, match="outside the joint limits"):
        render_program(replace_segment(tiny, i, targets=(t1, *seg.targets[1:])), cell)


def test_paint_contact_outside_a_stroke_is_refused(cell, tiny):
    i = next(i for i, s in enumerate(tiny.segments) if s.phase is Phase.DRY)
    with pytest.raises(RapidPostError, match=f"segment {i} .*allows contact sponge only"):
        render_program(replace_segment(tiny, i, contact=CANVAS), cell)


def test_empty_program_is_refused(cell):
    with pytest.raises(RapidPostError, match="no targets"):
        render_program(Program(()), cell)


def test_irc5_files_are_latin1_crlf_with_a_pgf(cell, tiny, tmp_path):
    program = dataclasses.replace(tiny, source="Gemälde → 1.json")
    opt = RapidOptions(timestamp="T")
    pgf, mod = write_program(render_program(program, cell, opt), tmp_path, opt)
    data = mod.read_bytes()
    assert mod.suffix == ".mod" and data.count(b"\r\n") == data.count(b"\n")
    assert "Strokes: Gemälde ? 1.json" in data.decode("iso-8859-1")
    assert pgf.read_text() .replace("\r\n", "\n") == (
        '<?xml version="1.0" encoding="ISO-8859-1" ?>\n<Program>\n  <Module>Bristle.mod'
        "</Module>\n</Program>\n")


def test_omnicore_files_are_utf8_modx(cell, tiny, tmp_path):
    program = dataclasses.replace(tiny, source="Gemälde → 1.json")
    opt = RapidOptions(controller="omnicore", timestamp="T")
    pgf, mod = write_program(render_program(program, cell, opt), tmp_path, opt)
    assert mod.name == "Bristle.modx"
    assert "Strokes: Gemälde → 1.json" in mod.read_bytes().decode("utf-8")
    assert "RobotWare 7" in mod.read_text(encoding="utf-8")
    assert "<Module>Bristle.modx</Module>" in pgf.read_text()


def test_large_programs_split_under_the_line_budget(cell, tmp_path):
    program = synthetic_program(cell, 12, seed=3)
    opt = RapidOptions(line_budget=200, timestamp="T")
    modules = render_program(program, cell, opt)
    assert len(modules) > 3 and modules[0].role == "main"
    assert all(len(m.lines) <= opt.line_budget for m in modules[1:])
    main = "\n".join(modules[0].lines)
    for k, m in enumerate(modules[1:], start=1):
        assert f'Load \\Dynamic, sPartDir \\File:="{m.name}.mod";' in main
        assert f'%"Part{k:03d}"%;' in main
        assert f"PROC Part{k:03d}()" in "\n".join(m.lines)
    assert 'CONST string sPartDir := "HOME:/Bristle/";' in main
    assert "ERR_LOADED" in main
    # a later, shorter program removes the stale part modules of this one
    paths = write_program(modules, tmp_path, opt)
    assert len(paths) == len(modules) + 1
    small = render_program(synthetic_program(cell, 1), cell, opt)
    write_program(small, tmp_path, opt)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["Bristle.mod", "Bristle.pgf"]
