"""`bristle mocap pivot` and `bristle mocap split`: the files they write, and for bad input a
message naming the line or column, a non-zero exit and nothing written."""

from __future__ import annotations

import re

import numpy as np
import pytest

from bristle.cli import main
from learn.mocap.synthetic_take import Session, write_pivot_take, write_take
from planner.brush_motions.motion_file import read_motion_file
from planner.brush_motions.paper_layout import read_paper_motions
from tests.mocap_takes import TIP, painted_take, still_take

TIP_MM = ",".join(f"{v * 1000:g}" for v in TIP)


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    path = tmp_path_factory.mktemp("cli") / "take.csv"
    painted_take(path, seed=31, strokes=5, session=Session(gap_in_contact=(1,)))
    return path


def split(take, out, *extra):
    return main(["mocap", "split", str(take), "--out", str(out), "--brush", "Brush",
                 "--paper", "Paper", *extra])


def test_split_writes_the_motions_and_the_seed_layout(tmp_path, take, capsys):
    out, seed = tmp_path / "motions.json", tmp_path / "seed.npy"
    assert split(take, out, "--tip-offset-mm", TIP_MM, "--seed-layout", str(seed)) == 0
    printed = capsys.readouterr().out
    motions, metadata = read_motion_file(out)
    assert len(motions) == 5 == len(read_paper_motions(seed))
    assert metadata["tip_offset_mm"] == pytest.approx([4, -3, -165])
    assert metadata["grid"] == {"columns": 4, "rows": 5, "cell_mm": 50.8, "origin_mm": [0, 0]}
    rows = re.findall(r"^\s+(\d+)\s+(\d+)\s+\d+-\d+\s+(\d+)\s+([\d.]+)s\s+([\d.]+)s\s+(\d+)°"
                      r"\s+([\d.]+)mm$", printed, re.M)
    assert [int(r[1]) for r in rows] == [m.cell for m in motions]
    assert "Brush hidden for 0.1" in printed and f"wrote {out} (5 strokes" in printed


def test_split_with_a_pivot_take(tmp_path, take, capsys):
    pivot = tmp_path / "pivot.csv"
    write_pivot_take(pivot, Session(), seed=2)
    assert split(take, tmp_path / "m.json", "--pivot", str(pivot)) == 0
    assert "tip offset in the brush body's frame" in capsys.readouterr().out
    assert len(read_motion_file(tmp_path / "m.json")[0]) == 5


def test_pivot_prints_the_offset(tmp_path, capsys):
    pivot = tmp_path / "pivot.csv"
    write_pivot_take(pivot, Session(), seed=3)
    assert main(["mocap", "pivot", str(pivot), "--brush", "Brush"]) == 0
    printed = capsys.readouterr().out
    found = re.search(r"frame: ([-\d.]+), ([-\d.]+), ([-\d.]+) mm", printed)
    assert np.linalg.norm(np.array(found.groups(), float) - [4, -3, -165]) < 0.5
    assert re.search(r"residual 0\.\d\d mm RMS over \d+ frames", printed)


def broken(tmp_path, kind):
    """A take of each kind of bad input."""
    path = tmp_path / f"{kind}.csv"
    if kind in ("hidden stroke", "truncated", "nan", "units"):
        painted_take(path, seed=4, strokes=3,
                     session=Session(hidden_strokes=(1,) if kind == "hidden stroke" else ()))
    if kind == "no contact":
        write_take(path, [], [], Session(), seed=1)
    if kind == "missing body":
        still_take(path)
    text = path.read_text()
    if kind == "truncated":
        path.write_text(text[:len(text) * 2 // 3])
    if kind == "nan":
        path.write_text(re.sub(r"\n(40,[^,]*,[^,]*),[^,]*,", r"\n\1,nan,", text))
    if kind == "units":
        path.write_text(text.replace("Length Units,Meters", "Length Units,Feet"))
    return path


@pytest.mark.parametrize("kind, message", [
    ("truncated", r"line \d+: \d+ cells, expected \d+ as in the header \(line 7\): the file ends "
                  r"mid-row \(truncated\)"),
    ("missing body", r"no rigid body 'Paper' in the Name row: the file has rigid bodies 'Brush'"),
    ("nan", r"line 48, column 4 \(\w+ \w+ \w\): 'nan' is not a number"),
    ("units", r"line 1: Length Units 'Feet': expected Meters, Millimeters or Centimeters"),
    ("no contact", r"no contact: the tip never reached the cut-off of 0 mm"),
    ("hidden stroke", r"1 painted stroke\(s\) could not be kept \(allow dropped strokes to keep "
                      r"the other 2\):\n  a stroke may be hidden at frames \d+-\d+, lines \d+-\d+"),
])
def test_bad_input_exits_non_zero_and_writes_nothing(tmp_path, capsys, kind, message):
    path = broken(tmp_path, kind)
    if kind == "missing body":
        path.write_text(path.read_text().replace("Paper", "Sheet"))
    out, seed = tmp_path / "out" / "m.json", tmp_path / "out" / "seed.npy"
    assert split(path, out, "--tip-offset-mm", TIP_MM, "--seed-layout", str(seed)) == 1
    assert re.search(message, capsys.readouterr().err)
    assert not out.exists() and not seed.exists()
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_dropped_strokes_can_be_allowed(tmp_path, capsys):
    path = broken(tmp_path, "hidden stroke")
    assert split(path, tmp_path / "m.json", "--tip-offset-mm", TIP_MM, "--allow-dropped") == 0
    assert capsys.readouterr().out.startswith("dropped: a stroke may be hidden at frames")
    assert len(read_motion_file(tmp_path / "m.json")[0]) == 2


@pytest.mark.parametrize("args, message", [
    (["--tip-offset-mm", "4,-3"], "--tip-offset-mm '4,-3': expected 3 comma-separated numbers"),
    (["--tip-offset-mm", TIP_MM, "--grid", "4by5"], "--grid '4by5': expected COLUMNSxROWS"),
    (["--tip-offset-mm", "0,0,0"], "the tip must lie at least 1 mm from the brush rigid body's "
                                   "origin"),
])
def test_bad_options_are_named(tmp_path, take, capsys, args, message):
    assert split(take, tmp_path / "m.json", *args) == 1
    assert message in capsys.readouterr().err
    assert not (tmp_path / "m.json").exists()
