"""The job as a Python API, the README's script, the layering of the packages, and output
folders that never hold a program that does not belong to the plan beside it."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import numpy as np
import pytest

import bristle
from bristle.cli import main
from planner.motion.planning import MotionError
from planner.strokes.stroke import POLYLINE, Stroke
from planner.strokes.stroke_file import write_strokes

REPO = Path(__file__).resolve().parents[1]
LAYERS = {"common": 0, "cell": 1, "planner": 2, "postprocess": 3, "learn": 3, "bristle": 4}


def _strokes(n: int = 3, far: bool = False) -> list[Stroke]:
    y = 0.30 if far else 0.05
    return [Stroke(POLYLINE, np.array([[0.05 + 0.05 * i, y], [0.08 + 0.05 * i, 0.20]]),
                   np.full(2, 0.003), 0.1 if i % 2 else 0.9, index=i) for i in range(n)]


@pytest.fixture
def three(tmp_path, cell) -> Path:
    path = tmp_path / "three.json"
    write_strokes(path, _strokes(), (cell.canvas.width, cell.canvas.height))
    return path


def test_the_readme_script_runs(tmp_path, monkeypatch):
    """The five lines the README shows, as written there."""
    text = (REPO / "README.md").read_text()
    script = re.search(r"```python\n(import bristle\n.*?)```", text, re.S).group(1)
    assert len(script.strip().splitlines()) <= 6
    monkeypatch.chdir(tmp_path)
    (tmp_path / "examples").symlink_to(REPO / "examples")
    namespace = {}
    exec(compile(script, "README.md", "exec"), namespace)
    result = namespace["result"]
    assert result.ok and (tmp_path / "out" / "house" / "rapid" / "Bristle.pgf").is_file()
    assert namespace["program"].cycle_time > 60


def test_run_without_an_output_folder_writes_nothing(three, tmp_path):
    before = sorted(tmp_path.rglob("*"))
    result = bristle.run(three)
    assert result.ok and result.written == () and sorted(tmp_path.rglob("*")) == before
    assert result.posted.report.strokes == 3 and "OK: every check passed" in result.report
    assert result.program.source == str(three) and len(result.program.source_sha256) == 64


def test_a_second_run_moves_the_first_program_aside_and_says_so(three, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["plan", str(three), "--out", str(out)]) == 0
    first = (out / "rapid" / "Bristle.mod").read_bytes()
    assert main(["plan", str(three), "--out", str(out), "--order", "input"]) == 0
    report = (out / "report.txt").read_text()
    assert f"moved the program of an earlier run from {out / 'rapid'} to " \
           f"{out / 'rapid.previous'}" in report
    assert (out / "rapid.previous" / "Bristle.mod").read_bytes() == first
    assert (out / "rapid" / "Bristle.pgf").is_file()


def test_a_plan_only_run_leaves_no_program(three, tmp_path, cell):
    out = tmp_path / "out"
    assert main(["plan", str(three), "--out", str(out)]) == 0
    one = tmp_path / "one.json"
    write_strokes(one, _strokes(1), (cell.canvas.width, cell.canvas.height))
    assert main(["plan", str(one), "--out", str(out), "--plan-only"]) == 0
    assert not (out / "rapid").exists() and (out / "rapid.previous").is_dir()
    assert '"source_sha256"' in (out / "plan.json").read_text()
    assert "predicted cycle time" not in (out / "report.txt").read_text()


def test_a_failed_run_leaves_no_loadable_program(three, tmp_path, cell, capsys):
    """Motion that cannot be planned: the earlier program is out of the way and none is
    written (the message says why, no traceback); a program that fails its own
    verification is rapid.rejected (test_plan_job)."""
    out = tmp_path / "out"
    assert main(["plan", str(three), "--out", str(out)]) == 0
    wall = tmp_path / "walled.toml"
    from cell.cellfile import default_cell_text

    wall.write_text(default_cell_text().replace("[motion]", '''[[obstacles]]
name = "post"
shape = "box"
position_mm = [375, 0, 300]
rpy_deg = [0, 0, 0]
size_mm = [300, 300, 20]

[motion]''', 1))
    capsys.readouterr()
    assert main(["plan", str(three), "--out", str(out), "--cell", str(wall)]) == 1
    err = capsys.readouterr().err
    assert "cannot be executed" in err and "Traceback" not in err
    assert not (out / "rapid").exists() and (out / "rapid.previous").is_dir()
    with pytest.raises(MotionError):
        bristle.run(three, out, bristle.load_cell(wall))


def test_the_api_stages_take_one_set_of_options(three):
    options = bristle.JobOptions(order="input", widths=2, workers=1)
    plan = bristle.make_plan(three, options=options)
    assert plan.summary.order == "input"
    sim = bristle.simulate(three, options=options, check_rate=50.0)
    assert sim.ok and sim.program.cycle_time > 0
    assert bristle.check(three).ok
    with pytest.raises(bristle.JobError, match="widths must be >= 1, got 0"):
        bristle.JobOptions(widths=0)


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.add(node.module.split(".")[0])
    return out & set(LAYERS)


def test_no_module_imports_from_a_layer_above_it():
    """common <- cell <- planner <- postprocess, learn beside postprocess (it may use
    planner's types), bristle on top; learn and postprocess do not import each other."""
    bad = []
    for package, level in LAYERS.items():
        for path in (REPO / package).rglob("*.py"):
            for other in _imports(path):
                beside = {package, other} == {"learn", "postprocess"}
                if LAYERS[other] > level or beside:
                    bad.append(f"{path.relative_to(REPO)} imports {other}")
    assert not bad, "\n".join(bad)
