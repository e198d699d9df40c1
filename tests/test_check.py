"""`bristle check`: exactly the unreachable strokes, a suggestion that works, exit codes.

The test cell extends the default canvas away from the robot, past the arm's reach. Which
strokes must fail is decided here from the arm's geometry alone (the wrist centre of the
vertical brush farther from the shoulder than the stretched arm), with strokes kept well
clear of the boundary either way, so the check is compared with a reference it does not use.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from cell.cellfile import default_cell_text, load_cell
from planner.motion.reach_check import check_ops, check_strokes, moved_canvas, reach_map
from planner.strokes.stroke import BEZIER, Stroke
from planner.strokes.stroke_file import write_strokes

FAR_X = 0.65  # base x of the test canvas's far edge (default: 0.5)
HEIGHT = 0.40  # test canvas height (default 0.25): it spans base x 0.65 .. 0.25


@pytest.fixture(scope="module")
def big_cell():
    cell = load_cell(None)
    X = np.array(cell.canvas.X_BC)
    X[0, 3] = FAR_X
    stand = cell.obstacles[0]
    X_s = np.array(stand.X_BO)
    X_s[0, 3] = FAR_X - HEIGHT / 2
    return replace(cell, canvas=replace(cell.canvas, height=HEIGHT, X_BC=X),
                   obstacles=(replace(stand, X_BO=X_s, size=np.array([HEIGHT, 0.25, 0.1])),))


def _stroke(i, x, y0, y1, r=0.003):
    return Stroke(BEZIER, np.array([[x, y0], [x + 0.01, (y0 + y1) / 2], [x, y1]]),
                  np.array([r, r]), 0.5, index=i)


def _reference_unreachable(cell, stroke) -> bool:
    """Some point of the painted centreline has the vertical brush's wrist centre beyond
    the stretched arm (independent of the IK)."""
    pts, _ = stroke.centreline(1e-4)
    p = (cell.canvas.X_BC @ np.column_stack([pts, np.full(len(pts), -0.005),
                                             np.ones(len(pts))]).T)[:3].T
    o = cell.arm.joint_origins
    wrist = p + [0.0, 0.0, cell.tool.X_FT[2, 3] + o[5, 0]]
    reach = np.linalg.norm(o[2]) + np.hypot(o[3, 0] + o[4, 0], o[3, 2] + o[4, 2])
    d = np.hypot(np.hypot(wrist[:, 0], wrist[:, 1]) - o[1, 0], wrist[:, 2] - o[1, 2])
    return bool(d.max() > reach)


@pytest.fixture(scope="module")
def strokes():
    # canvas y small = far from the robot (base x = FAR_X - y)
    return [_stroke(0, 0.12, 0.20, 0.25), _stroke(1, 0.12, 0.01, 0.05),
            _stroke(2, 0.05, 0.30, 0.36), _stroke(3, 0.20, 0.02, 0.20),
            _stroke(4, 0.03, 0.15, 0.20), _stroke(5, 0.22, 0.005, 0.03),
            _stroke(6, 0.15, 0.12, 0.18)]


def test_reports_exactly_the_unreachable_strokes(big_cell, strokes):
    from cell.scene import build_scene

    expected = [s.index for s in strokes if _reference_unreachable(big_cell, s)]
    assert expected == [1, 3, 5]  # the fixture's own sanity: some of each
    report = check_strokes(strokes, big_cell, build_scene(big_cell))
    print("\n" + str(report))
    assert report.failed_strokes == expected
    assert not report.ok
    for f in report.failures:
        assert f.stroke in expected and "reach" in f.why
        assert 0.0 <= f.p[1] <= 0.08  # the failing point lies in the far strip
    assert len(report.suggestions) == 1 and "move the canvas" in report.suggestions[0]


def test_the_suggested_canvas_move_brings_every_stroke_into_reach(big_cell, strokes):
    report = check_strokes(strokes, big_cell, None)
    text = report.suggestions[0]
    d = np.array([float(v) for v in text.split("[")[1].split("]")[0].split(",")]) * 1e-3
    assert d[0] < 0 and d[2] == 0  # toward the robot, in the canvas plane
    assert np.linalg.norm(d) <= 0.1
    moved = check_strokes(strokes, moved_canvas(big_cell, d), None, suggest=False)
    assert moved.ok, str(moved)
    # and it is the smallest on the search grid: one step less fails
    shorter = check_strokes(strokes, moved_canvas(big_cell, d * (1 - 0.01 / np.linalg.norm(d))),
                            None, suggest=False)
    assert not shorter.ok


def test_a_cup_out_of_reach_fails_its_dip_and_gets_a_move(strokes):
    cell = load_cell(None)
    cups = list(cell.cups)
    cups[0] = replace(cups[0], p_BO=np.array([0.05, 0.60, 0.0]))
    report = check_strokes(strokes[:1], replace(cell, cups=tuple(cups)), None)
    assert {f.what for f in report.failures} == {"dip in grey10", "wipe on grey10"}
    assert report.failed_strokes == []
    assert any(s.startswith("dip in grey10: move the cup grey10 by [") for s in report.suggestions)


def test_reach_map_agrees_with_the_arm_geometry(big_cell):
    rmap = reach_map(big_cell, step=0.02)
    assert rmap.reachable[-1].all() and not rmap.reachable[0].any()  # near row ok, far row not
    assert np.all(np.isnan(rmap.margin) == ~rmap.reachable)
    assert np.nanmin(rmap.margin) > 0.0
    default = reach_map(load_cell(None), step=0.025)
    assert default.reachable.all()


def test_cli_exit_codes_and_report(tmp_path, big_cell, strokes, monkeypatch, capsys):
    """Exit 1 and the failing strokes on the big canvas, exit 0 on a good file; the cell
    file's own reach test is switched off here (it rejects the big canvas at load, see
    the report to the lead)."""
    from bristle.cli import main
    from cell import reach

    text = default_cell_text()
    text = text.replace("height_mm = 250", f"height_mm = {HEIGHT * 1e3:.0f}")
    text = text.replace("position_mm = [500, -125, 120]", f"position_mm = [{FAR_X * 1e3:.0f}, -125, 120]")
    text = text.replace("position_mm = [375, 0, 50]     # centre of the box",
                        f"position_mm = [{(FAR_X - HEIGHT / 2) * 1e3:.0f}, 0, 50]")
    text = text.replace("size_mm = [250, 250, 100]", f"size_mm = [{HEIGHT * 1e3:.0f}, 250, 100]")
    cell_file = tmp_path / "big.toml"
    cell_file.write_text(text)
    monkeypatch.setattr(reach, "check_reach", lambda cell: None)
    bad = tmp_path / "bad.json"
    write_strokes(bad, strokes, (0.25, HEIGHT))
    assert main(["check", str(bad), "--cell", str(cell_file), "--out", str(tmp_path / "o")]) == 1
    out = capsys.readouterr().out
    assert "FAILED" in out and "strokes 1, 3, 5" in out
    assert (tmp_path / "o" / "reach_map.png").stat().st_size > 10_000
    good = tmp_path / "good.json"
    write_strokes(good, [s for s in strokes if s.index in (0, 4, 6)], (0.25, 0.25))
    # on the default cell these strokes lie on the canvas and are reachable
    assert main(["check", str(good)]) == 0
    assert "OK" in capsys.readouterr().out


def test_the_reach_map_drawn_in_a_worker_is_the_one_drawn_here(tmp_path, strokes, monkeypatch):
    """`bristle.check` draws the map in a worker process where a second core is usable: the
    same picture and report as in this process."""
    import bristle
    from planner.motion import pool

    if pool.usable_cores() < 2:
        pytest.skip("one usable core: the check never starts a worker")
    cell = load_cell(None)
    few = [s for s in strokes if s.index in (0, 4, 6)]
    there = bristle.check(few, tmp_path / "worker", cell, map_step=0.02)
    monkeypatch.setattr(pool, "usable_cores", lambda: 1)
    here = bristle.check(few, tmp_path / "here", cell, map_step=0.02)
    assert str(there) == str(here) and there.ok
    picture = lambda d: (tmp_path / d / "reach_map.png").read_bytes()  # noqa: E731
    assert picture("worker") == picture("here")


@pytest.mark.parametrize("own_scene", [False, True])
def test_the_job_check_split_with_its_worker_gives_the_serial_report(big_cell, strokes,
                                                                     monkeypatch, tmp_path,
                                                                     own_scene):
    """`bristle.check` shares the tool motions with its worker (forced on these few
    strokes) and, without a scene of its own, has the worker check the collisions of each
    part of the IK: the same failures, at the same strokes and points, as one pass. A bar
    over the first cup makes its dip and wipe collide."""
    import bristle.job as job
    from cell.scene import build_scene
    from planner.motion import pool

    if pool.usable_cores() < 2:
        pytest.skip("one usable core: no worker")
    X = np.eye(4)
    X[:3, 3] = big_cell.paint_cups[0].p_BO + [0.0, 0.0, 0.06]
    bar = replace(big_cell.obstacles[0], name="bar", X_BO=X, size=np.full(3, 0.01))
    big_cell = replace(big_cell, obstacles=big_cell.obstacles + (bar,))
    scene = build_scene(big_cell)
    monkeypatch.setattr(pool, "MIN_ITEMS_PER_WORKER", 1)
    sent, starts = [], []
    submit, init = pool.MotionPool.submit, pool.MotionPool.__init__
    monkeypatch.setattr(pool.MotionPool, "submit",
                        lambda self, fn, *a: sent.append(fn.__name__) or submit(self, fn, *a))
    monkeypatch.setattr(pool.MotionPool, "__init__", lambda self, *a: init(self, *a) or
                        starts.append(self.workers))
    split = job.check(strokes, tmp_path, big_cell, scene if own_scene else None)
    assert starts == [2]
    assert sent.count("collision_hits_job") == (0 if own_scene else job.CHECK_PARTS)
    serial = check_strokes(strokes, big_cell, scene)
    assert split.failed_strokes == [1, 3, 5]
    assert str(split).count("collision (bristles with obstacle:bar)") == 2
    assert str(split) == str(serial)
    assert [(f.stroke, f.point, f.p) for f in split.failures] == \
        [(f.stroke, f.point, f.p) for f in serial.failures]
    assert (tmp_path / "reach_map.png").stat().st_size > 10_000
