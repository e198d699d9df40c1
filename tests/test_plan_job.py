"""`bristle plan` end to end: stroke file -> plan -> timed motion -> RAPID -> verified."""

from __future__ import annotations

import re

from bristle.cli import main
from common.errors import Diagnostic
from cell.cellfile import load_cell
from planner.motion.transfer import METHODS
from planner.strokes.stroke_file import write_strokes
from planner.strokes.stroke import BEZIER, POLYLINE, Stroke
from postprocess.rapid.load import read_program


def _strokes():
    return [Stroke(BEZIER, [[0.05, 0.05], [0.10, 0.12], [0.15, 0.05]], [0.003, 0.004], 0.1),
            Stroke(POLYLINE, [[0.05, 0.20], [0.20, 0.20]], [0.004, 0.004], 0.9),
            Stroke(POLYLINE, [[0.12, 0.02], [0.12, 0.23]], [0.002, 0.002], 0.1)]


def test_plan_writes_a_verified_program(tmp_path, capsys):
    cell = load_cell(None)
    src = tmp_path / "three.json"
    write_strokes(src, _strokes(), (cell.canvas.width, cell.canvas.height))
    out = tmp_path / "out"
    assert main(["plan", str(src), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "OK: every check passed" in printed and "cycle" in printed
    for name in ("plan.json", "preview.png", "order.png", "cycle_time.png", "report.txt"):
        assert (out / name).stat().st_size > 0
    assert not (out / "rapid.rejected").exists()
    program = read_program(out / "rapid" / "Bristle.pgf")
    assert program.modules  # the written program reads back
    raw = (out / "rapid" / "Bristle.mod").read_bytes()
    assert b"\r\n" in raw and b"\n" not in raw.replace(b"\r\n", b"")  # CRLF only
    # where the time went: every stage once, the parts within their stage, the sum the total
    report = (out / "report.txt").read_text()
    assert re.search(r"brush turned the other way off the path on \d+ of 3 strokes", report)
    methods = re.search(r"^transfers: (.*) \(`planner.motion.transfer`: ", report, re.M)
    counts = re.findall(r"(\d+) ([a-z-]+)", methods[1])
    assert {m for _, m in counts} <= set(METHODS)
    planned = sum(int(n) for n, _ in counts)
    assert planned == int(re.search(r"and transfers \((\d+)\)", report)[1]) > 0
    table = report.split("time by stage (s):\n")[1].split("\n\n")[0].splitlines()
    rows = {line[:30].strip(): (float(line[30:37]), line[37:].strip()) for line in table}
    assert list(rows) == ["scene, read and ordered", "plan file", "motion", "cycle bounds",
                          "RAPID written", "verification", "the rest: pictures, report"]
    total = float(report.split("total time ")[1].split(" s")[0])
    assert abs(sum(s for s, _ in rows.values()) - total) <= 0.05 * len(rows) + 0.05
    for stage in ("motion", "verification"):
        parts = [float(part.rsplit(" ", 1)[1]) for part in rows[stage][1].split(", ")]
        assert len(parts) >= 3 and sum(parts) <= rows[stage][0] + 0.05 * len(parts) + 0.05


def test_a_program_that_fails_verification_is_not_left_for_loading(tmp_path, monkeypatch):
    from postprocess.verify import replay as verify

    cell = load_cell(None)
    src = tmp_path / "three.json"
    write_strokes(src, _strokes(), (cell.canvas.width, cell.canvas.height))
    real = verify.verify_program

    def failing(*args, **kwargs):
        report = real(*args, **kwargs)
        report.issues.append(Diagnostic("", "injected failure", file="Bristle.mod", line=1))
        return report

    monkeypatch.setattr("postprocess.rapid.post.verify_program", failing)
    out = tmp_path / "out"
    assert main(["plan", str(src), "--out", str(out)]) == 1
    assert (out / "rapid.rejected").is_dir() and not (out / "rapid").exists()
    assert "FAILED VERIFICATION" in (out / "report.txt").read_text()


def test_a_command_that_needs_torch_says_how_to_get_it(monkeypatch, capsys):
    import sys

    monkeypatch.setitem(sys.modules, "torch", None)  # import torch -> ModuleNotFoundError
    assert main(["paint", "skimage:camera", "--out", "unused"]) == 1
    assert "pip install -e '.[learn]'" in capsys.readouterr().err
