"""Replay of recorded brush motions: the layout, the limits, the speed profile, and the whole
job from a motion file or a Motive take to a verified program whose targets are the
recorded poses."""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from bristle.cli import main
from bristle.replay_job import check_posted_poses, read_motions, replay, select_motions
from cell import kinematics as kin
from cell.frames import tool_down
from common.errors import UserError
from planner.brush_motions.limits import clamp_press, clamp_tilt
from planner.brush_motions.motion import BrushMotion
from planner.brush_motions.motion_file import write_motion_file
from planner.brush_motions.sheet import fit_grid
from planner.motion import path_ik, timing
from planner.ordering.operations import ChangeCanvas, Dip, Dry, Wash
from planner.ordering.replay_plan import ReplayOptions, place_motions, replay_plan
from tests.mocap_takes import TIP, painted_take

DOWN = np.diag([1.0, -1.0, -1.0])  # the brush held straight down (tool z into the paper)


def drag(length=0.03, press=0.003, tilt_deg=20.0, frames=30, t=None) -> BrushMotion:
    """A straight drag along x through the cell centre, pressed `press`, leaning `tilt_deg`
    about the brush's width axis (x), lowered and raised over its first and last 5 frames."""
    s = np.linspace(-length / 2, length / 2, frames)
    z = -press * np.clip(np.minimum(np.arange(frames), frames - 1 - np.arange(frames)) / 5, 0, 1)
    z = z + 0.002 * (np.arange(frames) == 0) + 0.002 * (np.arange(frames) == frames - 1)
    R = Rotation.from_euler("x", np.radians(tilt_deg)).as_matrix() @ DOWN
    return BrushMotion(np.column_stack([s, np.zeros(frames), z]), np.tile(R, (frames, 1, 1)), t)


def test_the_grid_fits_the_canvas_centred():
    grid = fit_grid(0.25, 0.25)
    assert (grid.columns, grid.rows) == (4, 4)
    assert grid.origin == pytest.approx((0.0234, 0.0234))
    assert grid.centre(1) == pytest.approx([0.0234 + 0.0254] * 2)
    assert grid.cell_at(grid.centre(6)) == 6
    with pytest.raises(ValueError, match="holds no"):
        fit_grid(0.04, 0.3)


def test_a_press_clamp_raises_only_the_deep_frames():
    m = drag(press=0.009)
    clamped, clamp = clamp_press(m, 0.006)
    assert clamp.frames == int((m.p[:, 2] < -0.006).sum()) and clamp.worst == pytest.approx(0.009)
    assert clamped.p[:, 2].min() == pytest.approx(-0.006)
    keep = m.p[:, 2] >= -0.006
    assert np.array_equal(clamped.p[keep], m.p[keep]) and np.array_equal(clamped.R, m.R)
    assert clamp_press(m, 0.01) == (m, None)


def test_a_tilt_clamp_keeps_the_lean_direction_and_the_roll():
    lean = Rotation.from_euler("ZX", [35.0, 50.0], degrees=True).as_matrix() @ DOWN
    m = BrushMotion(np.zeros((3, 3)), np.tile(lean, (3, 1, 1)))
    clamped, clamp = clamp_tilt(m, np.radians(30.0))
    assert np.degrees(clamped.tilt) == pytest.approx([30.0] * 3)
    assert np.degrees(clamp.worst) == pytest.approx(50.0)
    azimuth = lambda a: np.degrees(np.arctan2(a[1], a[0]))  # noqa: E731
    assert azimuth(clamped.axis[0]) == pytest.approx(azimuth(m.axis[0]))
    # the brush's width axis stays horizontal when it was (a lean across its face)
    assert m.R[0, 2, 0] == pytest.approx(0.0, abs=1e-12)
    assert clamped.R[0, :, 0] == pytest.approx(m.R[0, :, 0], abs=1e-12)


def test_motions_fill_the_canvas_row_by_row_then_the_next(cell):
    motions = [drag() for _ in range(18)]
    placement = place_motions(motions, cell, numbers=range(101, 119))
    grid = placement.grid
    assert placement.sheets == 2 and not placement.refused
    assert [r.sheet for r in placement.replays] == [1] * 16 + [2] * 2
    assert [grid.cell_at(r.centre) for r in placement.replays] == [*range(1, 17), 1, 2]
    assert [r.number for r in placement.replays] == list(range(101, 119))
    plan = replay_plan(placement, cell)
    kinds = [type(op) for op in plan.ops if not type(op).__name__ == "Travel"]
    change = kinds.index(ChangeCanvas)
    assert kinds[:1] == [Dip] and kinds[change - 2:change] == [Wash, Dry]
    assert kinds[change + 1] is Dip and kinds[-2:] == [Wash, Dry]
    assert plan.ops[plan.ops.index(next(op for op in plan.ops if isinstance(op, ChangeCanvas)))
                  ] == ChangeCanvas(2, 2)


def test_a_press_deeper_than_the_brush_is_refused_unless_clamped(cell):
    deep = drag(press=cell.tool.brush.press_max + 0.002)
    placement = place_motions([drag(), deep], cell)
    assert [r.number for r in placement.replays] == [1]
    (problem,) = placement.refused
    assert problem.what == "motion 2" and "frame" in problem.why and "press_max_mm" in problem.why
    clamped = place_motions([drag(), deep], cell, ReplayOptions(max_press=0.005))
    assert len(clamped.replays) == 2 and clamped.clamps[2][0].what == "press"
    # the empty slot stays empty: motion 3 keeps slot 3
    three = place_motions([drag(), deep, drag()], cell)
    assert [fit_grid(0.25, 0.25).cell_at(r.centre) for r in three.replays] == [1, 3]


def test_a_stroke_off_the_canvas_is_refused(cell):
    wide = drag(length=0.12)
    placement = place_motions([wide], cell)
    assert not placement.replays and "off the 250 x 250 mm canvas" in placement.refused[0].why


def test_selection_text():
    assert select_motions("1-3, 7,9-10", 12) == [1, 2, 3, 7, 9, 10]
    for bad in ("0-2", "5-3", "1-13", "a", "1,1"):
        with pytest.raises(UserError, match="--select"):
            select_motions(bad, 12)


def test_a_speed_profile_is_followed_and_never_exceeded(cell, scene):
    """TOPP-RA with a per-sample TCP speed limit: the TCP speed, from the forward kinematics
    of the dense trajectory, stays under the profile at its place on the path and reaches
    it where the arm has room to accelerate."""
    c = cell.canvas
    s = np.linspace(0.0, 0.1, 41)
    p_C = np.column_stack([0.075 + s, np.full_like(s, 0.125), np.zeros_like(s)])
    X_B = c.X_BC @ tool_down(p_C, 0.0)
    (ik,) = path_ik.solve_paths(cell, [X_B])
    assert ik.ok
    q_in, _ = ik.at_inputs()
    profile = 0.02 + 1.3 * s  # 20 .. 150 mm/s
    traj = timing.time_pieces(cell.arm, cell.tool.X_FT,
                              [timing.Piece(q_in, float(profile.max()), profile)])
    t = np.linspace(0.0, traj.duration, 4001)
    q, _, _ = traj.eval(t)
    p = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3]
    v = np.linalg.norm(np.diff(p, axis=0), axis=1) / np.diff(t)
    along = np.linalg.norm(0.5 * (p[1:] + p[:-1]) - p[0], axis=1)
    limit = np.interp(along, s, profile)
    assert np.all(v <= limit * 1.01 + 1e-4)
    middle = (along > 0.02) & (along < 0.08)
    assert np.median(v[middle] / limit[middle]) > 0.95
    # a profile of the wrong length is refused
    with pytest.raises(ValueError, match="one positive TCP speed per sample"):
        timing.time_pieces(cell.arm, cell.tool.X_FT, [timing.Piece(q_in, 0.1, profile[:-1])])


@pytest.fixture(scope="module")
def two_canvases(tmp_path_factory, cell, scene):
    """Five drags on canvases of four cells (0.1 m cells), as a motion file, replayed."""
    folder = tmp_path_factory.mktemp("replay")
    tilts = [0.0, 15.0, 30.0, 20.0, 10.0]
    path = write_motion_file(folder / "motions.json", [drag(tilt_deg=a) for a in tilts])
    motions, sha = read_motions(path)
    result = replay(motions, folder / "out", cell, ReplayOptions(cell_size=0.1),
                    source=str(path), source_sha256=sha, scene=scene)
    return folder, result


def test_the_replay_is_verified_and_posts_the_recorded_poses(two_canvases):
    folder, result = two_canvases
    assert result.ok and not result.left_out
    assert result.posted.report.ok
    assert result.poses.frames == 5 * 30 and result.poses.worst_position < 1e-5
    rapid = (folder / "out" / "rapid" / "Bristle.mod").read_text(encoding="latin-1")
    assert [f"PROC Replay_{k}()" in rapid for k in range(1, 6)] == [True] * 5
    assert rapid.count("Stop;") == 1 and 'TPWrite "Put up canvas 2' in rapid
    catalogue = json.loads((folder / "out" / "catalogue.json").read_text())
    assert [e["routine"] for e in catalogue["entries"]] == [f"Replay_{k}" for k in range(1, 6)]
    assert [e["canvas"] for e in catalogue["entries"]] == [1, 1, 1, 1, 2]
    for e in catalogue["entries"]:
        assert (folder / "out" / e["footprint"]).is_file()
    replayed, _ = read_motions(folder / "out" / catalogue["motions"])
    assert np.degrees(replayed[2].tilt.max()) == pytest.approx(30.0)
    assert (folder / "out" / "sheets" / "sheet_02.png").is_file()


def test_a_posted_pose_that_is_not_the_recorded_one_is_caught(two_canvases, cell, tmp_path):
    """Negative control of the pose check: one robtarget moved by 0.3 mm in the file."""
    import re
    import shutil

    folder, result = two_canvases
    copy = tmp_path / "rapid"
    shutil.copytree(folder / "out" / "rapid", copy)
    mod = copy / "Bristle.mod"
    text = mod.read_text(encoding="latin-1")
    proc = text.index("PROC Replay_3()")
    m = re.compile(r"MoveL \[\[([-\d.]+),").search(text, proc + text[proc:].index("MoveL") + 300)
    x = float(m[1])
    text = text[:m.start(1)] + f"{x + 0.3:.3f}" + text[m.end(1):]
    mod.write_text(text, encoding="latin-1")
    check = check_posted_poses(copy / "Bristle.pgf", result.program, cell)
    assert not check.ok and check.missing[0].startswith("motion 3 frame")


def test_a_motion_the_arm_cannot_follow_is_left_out_with_its_frame(cell, scene, tmp_path):
    steep = drag(tilt_deg=40.0, press=0.006)  # the holder comes down onto the canvas
    result = replay([drag(), steep], None, cell, scene=scene)
    assert [op.number for op in result.plan.replays] == [1] and result.ok
    (problem,) = result.left_out
    assert problem.what.startswith("motion 2") and "frame" in problem.why


def test_a_motive_take_is_split_and_replayed_from_the_command_line(tmp_path, capsys):
    take = tmp_path / "take.csv"
    painted_take(take, seed=5, strokes=4)
    out = tmp_path / "out"
    status = main(["replay", str(take), "--out", str(out), "--brush", "Brush", "--paper",
                   "Paper", "--tip-offset-mm", ",".join(f"{v * 1e3:g}" for v in TIP),
                   "--max-press-mm", "6", "--workers", "1"])
    printed = capsys.readouterr().out
    assert status == 0, printed
    catalogue = json.loads((out / "catalogue.json").read_text())
    entries = catalogue["entries"]
    assert entries and all(e["duration_recorded_s"] > 0 for e in entries)
    # a timed motion keeps its timing, slowed by s, plus the rests at its ends
    for e in entries:
        assert e["slowdown"] >= 1.0
        assert e["duration_replayed_s"] >= e["duration_recorded_s"] * e["slowdown"] * 0.99


def test_bad_input_names_the_problem_and_writes_nothing(tmp_path, capsys):
    out = tmp_path / "out"
    other = tmp_path / "strokes.txt"
    other.write_text("1 2 3\n")
    assert main(["replay", str(other), "--out", str(out)]) == 1
    assert "expected a bristle motion file (.json)" in capsys.readouterr().err
    take = tmp_path / "take.csv"
    take.write_text("Format Version,1.23\n")
    assert main(["replay", str(take), "--out", str(out)]) == 1
    assert "--brush, --paper, --tip-offset-mm or --pivot" in capsys.readouterr().err
    motions = write_motion_file(tmp_path / "m.json", [drag()])
    assert main(["replay", str(motions), "--out", str(out), "--select", "2"]) == 1
    assert "the file holds 1 motions" in capsys.readouterr().err
    assert main(["replay", str(motions), "--out", str(out), "--max-press-mm", "8"]) == 1
    assert "at most the brush's press_max_mm, 6 mm" in capsys.readouterr().err
    assert not out.exists()


def test_no_replayable_motion_is_an_error_naming_each(cell, scene):
    with pytest.raises(UserError, match="none of the 1 motions can be replayed:\n  motion 1"):
        replay([drag(press=0.02)], None, cell, scene=scene)



def test_the_readme_example_replays_and_is_reproducible(tmp_path):
    """examples/take_motions.json (remade the same by its script) replays on
    examples/replay_cell.toml, as the README promises."""
    import subprocess
    import sys

    from conftest import REPO

    remade = tmp_path / "motions.json"
    subprocess.run([sys.executable, str(REPO / "examples" / "make_take_motions.py"), "--out",
                    str(remade)], check=True, cwd=REPO, capture_output=True)
    assert remade.read_bytes() == (REPO / "examples" / "take_motions.json").read_bytes()
    out = tmp_path / "out"
    assert main(["replay", str(REPO / "examples" / "take_motions.json"), "--out", str(out),
                 "--cell", str(REPO / "examples" / "replay_cell.toml"), "--workers", "1"]) == 0
    catalogue = json.loads((out / "catalogue.json").read_text())
    assert len(catalogue["entries"]) >= 6


def test_a_timed_motion_keeps_its_recorded_speed(cell, scene):
    """A drag recorded at 60 mm/s: the planned TCP speed (forward kinematics of the dense
    trajectory) along its frames is the recorded speed divided by s, never more, and the
    program's targets ask the controller for it."""
    frames = 41
    m = drag(length=0.04, frames=frames, press=0.003, tilt_deg=15.0)
    t = np.linspace(0.0, 0.04 / 0.06, frames)
    timed = BrushMotion(m.p, m.R, t)
    result = replay([timed], None, cell, scene=scene)
    assert result.ok
    (op,) = [o for o in result.program.ops if type(o.op).__name__ == "Replay"]
    s = op.slowdown
    assert s >= 1.0
    (paint,) = [seg for seg in op.segments if seg.phase.value == "paint"]
    tt = np.linspace(0.0, paint.duration, 2001)
    q, _, _ = paint.trajectory.eval(tt)
    p = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3]
    v = np.linalg.norm(np.diff(p, axis=0), axis=1) / np.diff(tt)
    recorded = np.linalg.norm(np.gradient(timed.p, t, axis=0), axis=1)
    assert v.max() <= recorded.max() / s * 1.02 + 1e-4
    middle = slice(len(v) // 4, 3 * len(v) // 4)
    assert np.median(v[middle]) == pytest.approx(np.median(recorded) / s, rel=0.05)
    speeds = np.array([target.speed for target in paint.targets])
    assert np.median(speeds) == pytest.approx(np.median(recorded) / s, rel=0.05)


def test_a_speed_profile_never_beats_the_bound_at_the_programs_speeds(cell, scene):
    """A drag recorded speeding up from about 20 to 80 mm/s: its targets state the profile's
    mean per move, to the mm/s, and no segment of the replay is faster than the cycle bound
    taken at those speeds (`planner.motion.cycle_bound`)."""
    from planner.motion.cycle_bound import segment_bounds

    frames = 41
    m = drag(length=0.04, frames=frames, press=0.003, tilt_deg=15.0)
    speed = np.linspace(0.02, 0.08, frames - 1)  # m/s between frames
    t = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(m.p, axis=0), axis=1) / speed)])
    result = replay([BrushMotion(m.p, m.R, t)], None, cell, scene=scene)
    assert result.ok
    (op,) = [o for o in result.program.ops if type(o.op).__name__ == "Replay"]
    paint = [seg for seg in op.segments if seg.phase.value == "paint"]
    assert len({target.speed for seg in paint for target in seg.targets}) > 5  # a profile
    for seg in result.program.segments:
        plain, at_speeds = segment_bounds(seg, cell)
        assert plain <= at_speeds <= seg.duration * (1 + 1e-6) + 1e-9, seg.phase
