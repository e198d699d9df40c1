"""`bristle verify`: round trip of every target, corrupted programs named by line, restarts.

The programs come from tests/rapid_programs.py (targets from the cell layout and IK) and,
end to end, from the motion planner. The verifier shares no code with the writer beyond the
data-literal formats: it recomputes configurations from the program text with the IK and
confdata of `cell`, and collisions with the Drake scene.
"""

from __future__ import annotations

import logging
import re
from pathlib import Path

import numpy as np
import pytest

import pydrake.common  # noqa: F401  (the "drake" logger)
from cell.arm import JERK_TIME
from cell.contact import NO_CONTACT
from bristle.cli import main as cli_main
from postprocess.rapid import data as rd
from postprocess.rapid.files import write_program
from postprocess.rapid.interp import Machine, Stop
from postprocess.rapid.post import post_program
from postprocess.rapid.load import read_program
from postprocess.rapid.cycle_time import move_time
from postprocess.rapid.writer import RapidOptions, render_program
from postprocess.verify.phase_times import phase_table, phase_times
from postprocess.verify.replay import verify_program
from rapid_programs import synthetic_program, tiny_program

logging.getLogger("drake").setLevel(logging.WARNING)
OPT = RapidOptions(timestamp="T")


@pytest.fixture(scope="module")
def tiny(cell):
    return tiny_program(cell)


@pytest.fixture
def written(cell, tiny, tmp_path):
    return write_program(render_program(tiny, cell, OPT), tmp_path, OPT)


def _moves_match(program, report) -> None:
    """Every target of the program is what the verifier reads back, in order."""
    targets = [t for s in program.segments for t in s.targets]
    moves = report.moves[1:]  # the first is main's MoveAbsJ jHome
    assert len(moves) == len(targets)
    for t, m in zip(targets, moves):
        assert m.instr == {"L": "MoveL", "J": "MoveJ", "AbsJ": "MoveAbsJ"}[t.move]
        assert m.q is not None, f"{m.file}:{m.line} unresolved"
        if t.move != "AbsJ":
            assert np.abs(m.X_BT[:3, 3] - t.X_BT[:3, 3]).max() < 1e-5  # 0.01 mm
            np.testing.assert_allclose(rd.quaternion_of(m.X_BT[:3, :3]),
                                       rd.quaternion_of(t.X_BT[:3, :3]), atol=1e-5)
        if t.move == "L":
            assert m.v_tcp == pytest.approx(t.speed * 1e3, abs=0.05)
        # the confdata written selects the planned configuration (branch and joint-6 turn)
        np.testing.assert_allclose(m.q, t.q, atol=1e-4)
        assert m.zone == (None if t.zone is None else pytest.approx(t.zone * 1e3, abs=0.005))


def test_round_trip_of_every_target(cell, scene, tiny, tmp_path):
    result = post_program(tiny, cell, tmp_path, OPT, scene, progress=False)
    assert result.ok and result.paths[0].suffix == ".pgf" and result.lines > 100
    report = result.report
    assert report.ok, report.summary()
    _moves_match(tiny, report)
    assert report.strokes == 3 and report.resume_runs == 3
    # the timing model of the program as written, next to the plan's (a different model)
    assert 0.5 * tiny.cycle_time < report.cycle_time < 2.0 * tiny.cycle_time


def test_split_program_verifies_and_reads_back_the_same(cell, scene, tmp_path):
    program = synthetic_program(cell, 5, seed=4)
    opt = RapidOptions(line_budget=150, timestamp="T")
    paths = write_program(render_program(program, cell, opt), tmp_path, opt)
    assert len(paths) > 3
    report = verify_program(paths[0], cell, scene, progress=False)
    assert report.ok, report.summary()
    _moves_match(program, report)
    assert {Path(m.file).name for m in report.moves} >= {p.name for p in paths[2:]}


def _edit(path: Path, change) -> int:
    """Apply change(lines) -> 1-based line number it edited, to a CRLF Latin-1 module."""
    lines = path.read_bytes().decode("iso-8859-1").split("\r\n")
    number = change(lines)
    path.write_bytes("\r\n".join(lines).encode("iso-8859-1"))
    return number


def _line_of(lines, pattern: str, after: str | None = None) -> int:
    start = 0 if after is None else next(i for i, s in enumerate(lines) if after in s)
    return next(i for i in range(start, len(lines)) if re.search(pattern, lines[i]))


def _problems(path, cell, scene, resume=False) -> list[str]:
    report = verify_program(path, cell, scene, resume=resume, progress=False)
    assert not report.ok
    return [str(i) for i in report.issues]


def _flipped_confdata(lines, routine: str) -> int:
    """Flip cfx of the routine's first paint target; the 1-based line edited."""
    i = _line_of(lines, r"vPaint", after=f"PROC {routine}()")
    lines[i] = re.sub(r"\],\[(-?\d+),(-?\d+),(-?\d+),(\d)\],\[9E9",
                      lambda m: f"],[{m[1]},{m[2]},{m[3]},{int(m[4]) ^ 1}],[9E9", lines[i], 1)
    return i + 1


def test_changed_confdata_is_rejected_at_its_line(cell, scene, written):
    n = _edit(written[1], lambda lines: _flipped_confdata(lines, "Stroke_1"))
    problems = _problems(written[0], cell, scene)
    assert any(p.startswith(f"{written[1]}:{n}: MoveL in Stroke_1:") and "configuration" in p
               for p in problems), problems


def _into_a_cup(cell, lines) -> int:
    """Move Part001's first MoveJ target into the grey30 cup; the 1-based line edited."""
    cup = next(c for c in cell.cups if c.name == "grey30")
    inside = cup.p_BO + [0.0, 0.0, cup.wall + cup.level - 0.005]
    i = _line_of(lines, r"MoveJ \[\[", after="PROC Part001()")
    lines[i] = re.sub(r"MoveJ \[\[[-\d.]+,[-\d.]+,[-\d.]+\]",
                      "MoveJ [[" + ",".join(f"{v * 1e3:.3f}" for v in inside) + "]", lines[i])
    return i + 1


def _too_deep_and_off_the_canvas(lines) -> int:
    """Press Stroke_1's first paint target 8 mm into the canvas and move Stroke_3's off
    it; the 1-based line of the first edit."""
    i = _line_of(lines, r"vPaint", after="PROC Stroke_1()")
    lines[i] = re.sub(r"MoveL \[\[([-\d.]+),([-\d.]+),[-\d.]+\]",
                      r"MoveL [[\1,\2,-8.000]", lines[i])
    j = _line_of(lines, r"vPaint", after="PROC Stroke_3()")
    lines[j] = re.sub(r"MoveL \[\[[-\d.]+,", "MoveL [[262.000,", lines[j])
    return i + 1


def test_target_moved_into_a_cup_is_rejected_at_its_line(cell, scene, written):
    n = _edit(written[1], lambda lines: _into_a_cup(cell, lines))
    problems = _problems(written[0], cell, scene)
    # the joint move there sweeps through the grey10 cup first: the first collision is named
    assert any(re.match(rf"{re.escape(str(written[1]))}:{n}: MoveJ in Part001: collision at "
                        r"\d+% of the move: bristles hits cup:grey\d0", p) for p in problems), problems


def test_moves_checked_partly_in_a_second_process_give_the_same_report(cell, scene, written,
                                                                       monkeypatch):
    """A scene helper (forced on this small program) resolves and checks parts of the
    targets and moves (`pool.share`): the same problems at the same lines (a joint move
    through a cup, a press too deep, paint off the canvas, a confdata that selects another
    configuration), counts, times and moves."""
    from planner.motion import pool
    from postprocess.verify import moves, replay

    if pool.usable_cores() < 2:
        pytest.skip("one usable core: the verifier never starts a helper")
    monkeypatch.setattr(replay, "HELPER_MIN_MOVES", 0)
    helped = []
    checked = moves._check_edges
    monkeypatch.setattr(moves, "_check_edges", lambda *a: helped.append(a[4]) or checked(*a))
    def change(lines):
        _too_deep_and_off_the_canvas(lines)
        _flipped_confdata(lines, "Stroke_2")
        return _into_a_cup(cell, lines)
    _edit(written[1], change)
    one = verify_program(written[0], cell, scene, progress=False)
    two = verify_program(written[0], cell, scene, progress=False, workers=2)
    assert helped[0] is None and helped[1] is not None  # one pass here, one with a helper
    kinds = " ".join(map(str, one.issues))
    assert "collision" in kinds and "presses" in kinds and "outside" in kinds
    assert "confdata" in kinds
    assert [str(i) for i in two.issues] == [str(i) for i in one.issues]
    assert (two.queries, two.exact_queries, two.cycle_time) == \
        (one.queries, one.exact_queries, one.cycle_time)
    assert [(m.line, m.seconds, m.q is None) for m in two.moves] == \
        [(m.line, m.seconds, m.q is None) for m in one.moves]


def test_missing_endproc_is_rejected_at_its_line(cell, scene, written):
    def change(lines):
        i = _line_of(lines, r"^  ENDPROC", after="PROC Stroke_1()")
        del lines[i]
        return _line_of(lines, r"^  PROC Stroke_2\(\)") + 1
    n = _edit(written[1], change)
    (problem,) = _problems(written[0], cell, scene)
    assert problem.startswith(f"{written[1]}:{n}: PROC Stroke_1 (line ")
    assert "has no ENDPROC" in problem


def test_identifier_of_33_characters_is_rejected_at_its_line(cell, scene, written):
    long = "Stroke_" + "x" * 26  # 33 characters

    def change(lines):
        for i, s in enumerate(lines):
            lines[i] = s.replace("Stroke_2;", f"{long};").replace("PROC Stroke_2(", f"PROC {long}(")
        return _line_of(lines, long) + 1
    n = _edit(written[1], change)
    (problem,) = _problems(written[0], cell, scene)
    assert problem == (f"{written[1]}:{n}: identifier {long!r} has 33 characters (RAPID allows "
                       "at most 32)")


def test_non_unit_quaternion_is_rejected_at_its_line(cell, scene, written):
    def change(lines):
        i = _line_of(lines, r"vPaint", after="PROC Stroke_2()")
        lines[i] = re.sub(r"\],\[[-\d.]+,[-\d.]+,[-\d.]+,[-\d.]+\],\[(-?\d)",
                          r"],[0.1,0.9,0.4,0.1],[\1", lines[i], 1)
        return i + 1
    n = _edit(written[1], change)
    problems = _problems(written[0], cell, scene)
    assert any(p.startswith(f"{written[1]}:{n}: MoveL argument 1 (robtarget): robtarget "
                            "orientation [0.1,0.9,0.4,0.1] is not a unit quaternion") for p in
               problems), problems


def test_press_too_deep_and_paint_off_the_canvas_are_rejected(cell, scene, written):
    n = _edit(written[1], _too_deep_and_off_the_canvas)
    problems = _problems(written[0], cell, scene)
    text = "\n".join(problems)
    assert re.search(rf"{re.escape(str(written[1]))}:{n}: MoveL in Stroke_1: the brush presses "
                     r"[67]\.\d\d mm into the canvas .* deeper than press_max 6 mm", text), text
    assert re.search(r"MoveL in Stroke_3: a painted point \[26\d\.\d, [-\d.]+\] mm \(canvas frame\) "
                     "lies outside the 250 x 250 mm canvas", text), text


def test_configuration_monitoring_off_is_rejected(cell, scene, written):
    def change(lines):
        i = _line_of(lines, r"ConfL \\On")
        lines[i] = "    ConfL \\Off;"
        return i + 1
    _edit(written[1], change)
    problems = _problems(written[0], cell, scene)
    assert any(re.match(rf"{re.escape(str(written[1]))}:\d+: MoveL with configuration "
                        "monitoring off", p) for p in problems), problems


def test_restart_that_would_paint_a_stroke_twice_is_rejected(cell, scene, written):
    def change(lines):
        i = _line_of(lines, r"IF nLastStroke < 2 THEN")
        lines[i] = lines[i].replace("< 2", "< 3")
        return i + 1
    _edit(written[1], change)
    problems = _problems(written[0], cell, scene, resume=True)
    assert any("a restart after stroke 2 paints Stroke_2" in p for p in problems), problems


@pytest.mark.parametrize("joint_zone, refused", [("z10", False), ("z200", True)])
def test_a_zone_where_the_path_bends_is_rejected(cell, scene, written, joint_zone, refused):
    """The edge checks cover the programmed paths; a zone at a bend lets the controller cut
    the corner, so only a path's own small blends (1 mm) may bend: not a 5 mm zone at the
    wipe's last move, where the path turns into the next. Between two joint moves the corner itself is checked: z10 on the
    first transfer's via point is free, z200 (its corner may start 300 mm out: the whole
    move over the canvas) is not. (Zones on one straight line, the planner's speed steps,
    pass: test_planned_program_end_to_end; corners against dense sampling:
    tests/test_corners.py.)"""
    def change(lines):
        i = _line_of(lines, r"vWipe, fine", after="PROC Wipe_grey10()")
        j = _line_of(lines, r"^\s+MoveJ .*, fine,", after="PROC Part001()")
        lines[i] = lines[i].replace("vWipe, fine", "vWipe, z5")
        lines[j] = lines[j].replace(", fine,", f", {joint_zone},")
        return i + 1, j + 1
    wipe, joint = _edit(written[1], change)
    problems = _problems(written[0], cell, scene)
    assert any(p.startswith(f"{written[1]}:{wipe}: MoveL in Wipe_grey10: zone of 5 mm where "
                            "the path bends") for p in problems), problems
    told = [p for p in problems if p.startswith(f"{written[1]}:{joint}: MoveJ in Part001:")]
    assert bool(told) is refused, problems
    if refused:
        assert "zone of 200 mm where the path bends" in told[0]
        assert "its corner, out to where the TCP comes within 2 x 300 mm" in told[0]


def test_restart_without_a_redip_is_rejected(cell, scene, written):
    def change(lines):
        i = _line_of(lines, r"^\s+Redip_grey30;")
        del lines[i]
        return i + 1
    _edit(written[1], change)
    problems = _problems(written[0], cell, scene, resume=True)
    assert any("a restart after stroke 2 does not dip in 'grey30' before painting Stroke_3" in p
               for p in problems), problems


def _run(program, pers, stop_at=None, stop_in=None):
    """Run main; record the routines called; stop when nLastStroke := stop_at, or at the
    second move inside routine stop_in (mid-stroke)."""
    calls, moves = [], []

    def on_assign(name, value, file, line):
        if name.upper() == "NLASTSTROKE" and value == stop_at:
            raise Stop()

    def on_move(ev):
        moves.append(ev)
        if ev.routine == stop_in and sum(m.routine == stop_in for m in moves) == 2:
            raise Stop()

    done = Machine(program, pers, on_move=on_move, on_assign=on_assign,
                   on_call=lambda r, f, ln: calls.append(r)).run()
    return done, calls


@pytest.fixture(scope="module")
def five(cell, tmp_path_factory):
    """A five-stroke program (two greys, re-dips every two strokes) as read back."""
    folder = tmp_path_factory.mktemp("five")
    return read_program(write_program(render_program(synthetic_program(cell, 5, seed=5), cell,
                                                     OPT), folder, OPT)[0])


@pytest.mark.parametrize("k", [0, 1, 2, 3, 4])
def test_stop_after_stroke_k_and_restart_paints_the_rest_once(five, k):
    """k = 0: stopped in the middle of stroke 1; else stopped right after stroke k."""
    pers = {}
    done, first = _run(five, pers, stop_at=k if k else None, stop_in=None if k else "Stroke_1")
    assert not done and pers["NLASTSTROKE"] == k
    done, second = _run(five, pers)
    assert done and pers["NLASTSTROKE"] == 0  # a finished program starts over next time
    assert [c for c in first if c.startswith("Stroke_")] == [
        f"Stroke_{j}" for j in range(1, max(k, 1) + 1)]
    assert [c for c in second if c.startswith("Stroke_")] == [
        f"Stroke_{j}" for j in range(k + 1, 6)]
    # the restart dips before its first stroke, in the cup the plan used for that stroke
    _, fresh = _run(five, {})
    planned = [c for c in fresh[:fresh.index(f"Stroke_{k + 1}")] if c.startswith("Dip_")]
    redone = [c for c in second[:second.index(f"Stroke_{k + 1}")] if c.startswith("Dip_")]
    assert redone and redone[-1] == planned[-1]


def test_move_time_model_against_hand_numbers_and_ruckig(cell):
    """100 mm straight at 100 mm/s: 1 s cruise. Stopped at both ends, a move takes what a
    jerk-limited rest-to-rest profile takes (Ruckig, one joint, the cell's limits), for a
    slow move whose ramp never reaches full acceleration and a fast one that does."""
    from ruckig import InputParameter, Ruckig, Trajectory

    arm = cell.arm

    def ruckig_seconds(distance: float, v: float) -> float:
        inp = InputParameter(1)
        inp.current_position, inp.target_position = [0.0], [distance]
        inp.max_velocity, inp.max_acceleration = [v], [arm.max_acceleration[0]]
        inp.max_jerk = [arm.max_acceleration[0] / JERK_TIME]
        traj = Trajectory(1)
        Ruckig(1).calculate(inp, traj)
        return traj.duration

    q = np.linspace([0.0] * 6, [0.01, 0, 0, 0, 0, 0], 11)
    p = np.linspace([0.0, 0.0, 0.0], [0.1, 0.0, 0.0], 11)
    assert move_time(arm, q, p, 0.0, 100.0, 500.0, True, False, False) == pytest.approx(1.0)
    assert move_time(arm, q, p, 0.0, 100.0, 500.0, True, True, True) == pytest.approx(
        ruckig_seconds(0.01, 0.01), rel=1e-6)
    # a joint move limited by joint 1's top speed, long enough to cruise at it
    q = np.linspace([0.0] * 6, [3.0, 0, 0, 0, 0, 0], 11)
    assert move_time(arm, q, p * 0, 0.0, 100.0, 500.0, False, False, False) == pytest.approx(
        3.0 / arm.max_velocity[0])
    assert move_time(arm, q, p * 0, 0.0, 100.0, 500.0, False, True, True) == pytest.approx(
        ruckig_seconds(3.0, arm.max_velocity[0]), rel=1e-6)


def test_move_time_model_of_short_moves_and_runs_of_zoned_moves(cell):
    """A rest-to-rest move too short to reach its speed takes what Ruckig's jerk-limited
    profile takes (the model used to count a full ramp on top of the cruise). Moves joined
    by zones accelerate and brake along them: a run of four moves on one joint from rest to
    rest, at 500, 500 (1 mm), 50 and 500 mm/s, each move's time against a grid over the
    path (1e-5 m steps, the speed capped per move, raised forward and lowered backward at
    the joint's acceleration; the stopped moves add the jerk's share of their ramps, under
    half JERK_TIME): it brakes for the slow move already in the first (the 1 mm move is too
    short to). One straight move cut into 20 and 100 zoned pieces takes what Ruckig's
    rest-to-rest move takes (a stop's jerk is its whole ramp's, over many short moves)."""
    from postprocess.rapid.cycle_time import move_times
    from ruckig import InputParameter, Ruckig, Trajectory

    arm, a = cell.arm, cell.arm.max_acceleration[0]
    inp = InputParameter(1)
    inp.current_position, inp.target_position = [0.0], [0.002]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [0.2], [a], [a / JERK_TIME]
    traj = Trajectory(1)
    Ruckig(1).calculate(inp, traj)
    q = np.linspace([0.0] * 6, [0.002, 0, 0, 0, 0, 0], 5)
    p = np.linspace([0.0] * 3, [0.001, 0.0, 0.0], 5)  # 1 mm at 100 mm/s: 0.2 rad/s
    assert move_time(arm, q, p, 0.0, 100.0, 500.0, True, True, True) == pytest.approx(
        traj.duration, rel=1e-9)
    assert traj.duration < 0.01 + 0.5 * 2 * 2 * np.sqrt(0.2 * JERK_TIME / a)  # the old model

    ends, speeds = [0.0, 0.2, 0.202, 0.212, 0.5], [0.5, 0.5, 0.05, 0.5]  # rad of joint 1; m/s
    qs = [np.linspace([q0, 0, 0, 0, 0, 0], [q1, 0, 0, 0, 0, 0], 9)
          for q0, q1 in zip(ends[:-1], ends[1:])]
    ps = [np.column_stack([0.5 * q[:, 0], np.zeros(9), np.zeros(9)]) for q in qs]  # 0.5 m/rad
    got = move_times(arm, qs, ps, [0.0] * 4, [v * 1e3 for v in speeds], [500.0] * 4,
                     [True] * 4, [True, False, False, False], [False, False, False, True])
    dx, accel = 1e-5, 0.5 * a  # m of TCP path; m/s^2 (joint 1's limit at 0.5 m/rad)
    x = np.arange(0.0, 0.25 + dx / 2, dx)
    cap = np.select([x < 0.101, x < 0.106], [0.5, 0.05], 0.5)
    fwd, bwd = cap.copy(), cap.copy()
    fwd[0] = bwd[-1] = 0.0
    for i in range(1, len(x)):
        fwd[i] = min(cap[i], np.sqrt(fwd[i - 1] ** 2 + 2 * accel * dx))
    for i in range(len(x) - 2, -1, -1):
        bwd[i] = min(cap[i], np.sqrt(bwd[i + 1] ** 2 + 2 * accel * dx))
    v = np.minimum(fwd, bwd)
    step = dx / (0.5 * (v[1:] + v[:-1]))
    mid = 0.5 * (x[1:] + x[:-1])
    cuts = [0.0, 0.1, 0.101, 0.106, 0.25]
    want = [step[(mid > lo) & (mid < hi)].sum() for lo, hi in zip(cuts[:-1], cuts[1:])]
    np.testing.assert_allclose(got[1:3], want[1:3], rtol=2e-3)
    assert 0.0 < got[0] - want[0] < 0.5 * JERK_TIME and 0.0 < got[3] - want[3] < 0.5 * JERK_TIME
    assert want[0] > 0.1 / 0.5 + 0.5 / (2 * accel)  # braking for the slow move, in the first

    for distance in (0.2, 1.0):  # rad of joint 1, at 500 mm/s (0.5 m/rad): 1 rad/s
        inp.target_position, inp.max_velocity = [distance], [1.0]
        Ruckig(1).calculate(inp, traj)
        for n in (20, 100):
            q = np.linspace([0.0] * 6, [distance, 0, 0, 0, 0, 0], n + 1)
            qs = [q[k:k + 2] for k in range(n)]
            ps = [np.column_stack([0.5 * x[:, 0], np.zeros(2), np.zeros(2)]) for x in qs]
            rest = np.arange(n)
            total = move_times(arm, qs, ps, [0.0] * n, [500.0] * n, [500.0] * n, [True] * n,
                               rest == 0, rest == n - 1).sum()
            assert total == pytest.approx(traj.duration, rel=5e-3), (distance, n)


def test_a_waittime_between_zoned_moves_is_a_stop_in_the_cycle_model(cell, scene, written):
    """WaitTime \\InPos waits for the arm to stand still: the program's model stops there,
    a ramp down before it and one up after it on top of the wait, not the zoned moves
    either side flown through as one run."""
    before = verify_program(written[0], cell, scene, resume=False, progress=False).cycle_time

    def change(lines):
        i = _line_of(lines, r"vPaint, z1,")
        lines.insert(i + 1, "    WaitTime \\InPos, 1.000;")
        return i + 2
    _edit(written[-1] if len(written) > 1 else written[0], change)
    report = verify_program(written[0], cell, scene, resume=False, progress=False)
    assert report.ok, report.summary()
    assert 0.02 < report.cycle_time - before - 1.0 < 0.5


def test_cli_exit_status_and_messages(cell, written, capsys):
    assert cli_main(["verify", str(written[0]), "--quiet", "--no-restarts", "--workers", "1"]) == 0
    assert "OK: every check passed" in capsys.readouterr().out
    def change(lines):
        i = _line_of(lines, r"PERS num nLastStroke := 0;")
        lines[i] = lines[i].replace(":= 0;", ":= ;")
        return i + 1
    n = _edit(written[1], change)
    assert cli_main(["verify", str(written[1]), "--quiet"]) == 1
    out = capsys.readouterr().out
    assert f"{written[1]}:{n}: expected an expression, found ';'" in out and "FAILED" in out


def test_planned_program_end_to_end(cell, scene, tmp_path):
    """Stroke set -> planner.ordering.plan -> planner.motion.planning -> RAPID: verifies and reads back target
    by target."""
    from planner.motion.planning import plan_motion
    from planner.ordering.plan import make_plan
    from planner.strokes.quantise import quantise
    from planner.strokes.synthetic_sets import portrait_strokes

    size = (cell.canvas.width, cell.canvas.height)
    inside = [s for s in portrait_strokes(250, size, seed=1)[150:]  # clear of the edges: split
              if np.all(s.bounds()[0] > 0.01) and np.all(s.bounds()[1] < np.subtract(size, 0.01))]
    strokes, _ = quantise(inside[:6], size, cell.greys)  # passes run on past a stroke's ends
    plan = make_plan(strokes, cell, "greedy")
    program = plan_motion(plan, cell, scene, progress=False)
    paths = write_program(render_program(program, cell, OPT), tmp_path, OPT)
    report = verify_program(paths[0], cell, scene, progress=False)
    assert report.ok, report.summary()
    _moves_match(program, report)
    assert report.strokes == sum(type(op).__name__ == "Paint" for op in plan.ops)
    # one cycle-time model: the planner's and the program's read alike (74.7 and 75.7 s;
    # 69.3 s, 9 % apart, when TOPP-RA stopped without the jerk limit)
    assert report.cycle_time == pytest.approx(program.cycle_time, rel=0.03)
    # phase by phase: the rows add up to both models' cycles, every planned target matched
    rows = phase_times(program, report.moves)
    assert sum(r.planned for r in rows) == pytest.approx(program.cycle_time, rel=1e-9)
    assert sum(r.as_written for r in rows) == pytest.approx(report.cycle_time, rel=1e-9)
    paint = next(r for r in rows if r.phase == "paint")
    assert paint.stops == sum(type(op).__name__ == "Paint" for op in plan.ops)  # lift-offs
    assert {r.phase for r in rows} >= {"paint", "approach", "dip", "travel"}
    text = phase_table(rows)
    assert "S-curve ramps" in text and "as written" in text
    shuffled = report.moves[:1] + report.moves[1:][::-1]  # not the planned order
    assert phase_times(program, shuffled) is None
    assert phase_times(program, report.moves[:-1]) is None


def test_sweeper_agrees_with_drake_and_dense_sampling(cell, scene, tiny):
    """Conservative advancement against Drake's edge check (same verdict on every edge) and
    against dense sampling (0.002 rad, 2.5 times the scene's step): no edge it passes has
    a colliding sample."""
    from cell.scene import EDGE_STEP
    from postprocess.verify.sweep import Sweeper

    rng = np.random.default_rng(11)
    Q = np.array([t.q for s in tiny.segments for t in s.targets])
    edges = [(Q[i], Q[i + 1]) for i in range(0, len(Q) - 1, 3)]
    for _ in range(25):  # random moves around the program's configurations: many collide
        a = Q[rng.integers(len(Q))]
        edges.append((a, np.clip(a + rng.normal(0, 0.4, 6), cell.arm.lower, cell.arm.upper)))
    sweeper = Sweeper(scene)
    one_by_one = [sweeper.first_collision(a, b, NO_CONTACT) for a, b in edges]
    mine = np.array([s is None for s in one_by_one])
    A, B = np.array([a for a, _ in edges]), np.array([b for _, b in edges])
    assert sweeper.first_collisions(A, B, NO_CONTACT) == one_by_one  # a batch moves alike
    drake = scene.edges_free(A, B)
    assert 0.1 < 1 - drake.mean() < 0.9  # both kinds present
    np.testing.assert_array_equal(mine, drake)
    for (a, b), ok in zip(edges, mine):
        if ok:
            n = int(np.ceil(np.linalg.norm(b - a) / 0.002)) + 2
            assert scene.free_mask(np.linspace(a, b, n)).all()
    uniform = sum(np.linalg.norm(b - a) / EDGE_STEP + 1 for a, b in edges)
    assert sweeper.queries < uniform  # twice over, one by one and in a batch
    assert sweeper.exact_queries < 0.5 * sweeper.queries


def test_linear_samples_follow_the_line_and_the_slerp():
    """Batched MoveL samples against scipy's Slerp, one move at a time: positions on the
    line, orientations on the shorter geodesic, each move's count from the step limits, and
    the last sample exactly the target."""
    from scipy.spatial.transform import Rotation, Slerp

    from postprocess.verify.paths import LINEAR_STEP, LINEAR_TURN, linear_samples

    rng = np.random.default_rng(3)
    n_moves = 40
    X0 = np.tile(np.eye(4), (n_moves, 1, 1))
    X0[:, :3, :3] = Rotation.random(n_moves, random_state=4).as_matrix()
    X0[:, :3, 3] = rng.uniform(-0.4, 0.4, (n_moves, 3))
    X1 = X0.copy()
    turns = rng.normal(size=(n_moves, 3)) * rng.choice([0.0, 0.02, 0.8], n_moves)[:, None]
    X1[:, :3, :3] = (Rotation.from_matrix(X0[:, :3, :3]) * Rotation.from_rotvec(turns)).as_matrix()
    X1[:, :3, 3] += rng.normal(size=(n_moves, 3)) * rng.choice([0.0, 0.004, 0.06], n_moves)[:, None]
    X, n = linear_samples(X0, X1)
    assert len(X) == n.sum()
    for k, part in enumerate(np.split(X, np.cumsum(n)[:-1])):
        dist = np.linalg.norm(X1[k, :3, 3] - X0[k, :3, 3])
        angle = Rotation.from_rotvec(turns[k]).magnitude()  # the shorter way round
        assert n[k] == max(1, int(np.ceil(max(dist / LINEAR_STEP, angle / LINEAR_TURN))))
        s = np.arange(1, n[k] + 1) / n[k]
        slerp = Slerp([0.0, 1.0], Rotation.from_matrix(np.stack([X0[k, :3, :3],
                                                                 X1[k, :3, :3]])))
        np.testing.assert_allclose(part[:, :3, :3], slerp(s).as_matrix(), atol=1e-9)
        np.testing.assert_allclose(part[:, :3, 3], X0[k, :3, 3] + s[:, None] * (
            X1[k, :3, 3] - X0[k, :3, 3]), atol=1e-12)
        np.testing.assert_array_equal(part[-1], X1[k])


def test_canvas_rules_checked_in_one_batch(cell):
    """Each move's first broken canvas rule, with the sample it names, whatever the moves
    around it (an empty move between them included)."""
    from postprocess.verify.paths import canvas_problems

    c = cell.canvas

    def on_canvas(*uvh):
        return (c.X_BC[:3, :3] @ np.array(uvh, float).T).T + c.X_BC[:3, 3]

    clean = on_canvas([0.05, 0.05, 0.01], [0.1, 0.1, 0.0])
    sunk = on_canvas([0.05, 0.05, 0.01], [0.06, 0.07, -0.002], [0.07, 0.07, -0.003])
    deep = on_canvas([0.1, 0.1, -0.001], [0.12, 0.1, -0.0075])
    off = on_canvas([0.1, 0.1, 0.0], [c.width + 0.01, 0.1, 0.0])
    moves = [clean, sunk, np.zeros((0, 3)), deep, off, sunk]
    painting = [True, False, True, True, True, True]
    got = canvas_problems(cell, moves, painting)
    assert got[0] is None and got[2] is None
    assert got[1].startswith("the brush goes 2.00 mm below the canvas surface at [60.0, 70.0]")
    assert got[3].startswith("the brush presses 7.50 mm into the canvas at [120.0, 100.0]")
    assert got[4].startswith("a painted point [260.0, 100.0] mm (canvas frame) lies outside")
    assert got[5] is None  # painting may press, 3 mm is within press_max


def test_linear_paths_hold_the_line_or_say_where_they_fail(cell):
    """Random MoveL pairs, each result checked on its own terms: a clean path stays on the
    TCP's straight line, steps at most JUMP and ends at the target; a failing sample is on
    that line too; a reported jump is one the samples show."""
    from cell import kinematics as kin
    from postprocess.verify import paths as vp

    arm, rng = cell.arm, np.random.default_rng(3)
    moves = []
    for _ in range(600):
        q0 = rng.uniform(0.9 * arm.lower, 0.9 * arm.upper)
        step = rng.normal(0, [0.5, 0.4, 0.4, 1.0, 0.6, 1.0]) * rng.choice([0.1, 0.5, 1.5])
        moves.append((q0, np.clip(q0 + step, 0.95 * arm.lower, 0.95 * arm.upper)))
    kinds = set()
    for (q0, q1), r in zip(moves, vp.linear_paths(cell, moves)):
        p0, p1 = kin.fk_tcp(arm, np.array([q0, q1]), cell.tool.X_FT)[:, :3, 3]

        def off_line(p):
            t = np.clip((p - p0) @ (p1 - p0) / max((p1 - p0) @ (p1 - p0), 1e-18), 0, 1)
            return np.linalg.norm(p - (p0 + t[..., None] * (p1 - p0)), axis=-1)

        if r.problem is None:
            kinds.add("ok")
            p = kin.fk_tcp(arm, r.q, cell.tool.X_FT)[:, :3, 3]
            assert off_line(p).max() < 1e-6 and np.allclose(p, r.p_B)
            assert np.abs(np.diff(np.vstack([q0, r.q]), axis=0)).max() <= vp.JUMP
            assert np.abs(r.q[-1] - q1).max() <= 1e-4
        elif r.problem.startswith("the linear path fails at"):
            kinds.add("fails")
            tcp = re.search(r"TCP \[([-\d.]+),\s*([-\d.]+),\s*([-\d.]+)\]", r.problem)
            assert off_line(np.array([float(x) for x in tcp.groups()]) * 1e-3) < 1e-3
        elif r.problem.startswith("the linear path cannot keep one configuration"):
            kinds.add("jump")  # every sample found, on the line, but not one configuration
            assert off_line(kin.fk_tcp(arm, r.q, cell.tool.X_FT)[:, :3, 3]).max() < 1e-6
            steps = np.abs(np.diff(np.vstack([q0, r.q]), axis=0)).max()
            reported = float(re.search(r"jump by ([\d.]+) deg", r.problem).group(1))
            assert steps > vp.JUMP or np.abs(r.q[-1] - q1).max() > 1e-4
            assert reported == pytest.approx(np.degrees(steps), abs=0.06) or \
                np.abs(r.q[-1] - q1).max() > 1e-4
        else:
            kinds.add("branch")
            assert "cannot change the arm configuration" in r.problem
    assert kinds == {"ok", "fails", "jump", "branch"}


def test_robtargets_resolve_or_say_why_not(cell):
    """A robtarget resolves to the configuration its confdata names (forward kinematics
    gives its pose back); one whose configuration is singular says so; one out of reach
    says no configuration reaches it. Mixed in one batch, each gets its own answer."""
    from cell import kinematics as kin
    from cell.confdata import confdata
    from postprocess.verify import paths as vp

    X_FT = cell.tool.X_FT
    good = np.array([0.3, 0.2, 0.3, 0.5, 0.9, -0.4])
    singular = np.array([0.3, 0.2, 0.3, 0.5, 0.001, -0.4])
    X = kin.fk_tcp(cell.arm, np.array([good, singular, good]), X_FT)
    X[2, :3, 3] += [2.0, 0.0, 0.0]  # 2 m further out
    cf = confdata(cell.arm, np.array([good, singular, good]))
    ok, bad, far = vp.resolve_robtargets(cell, X, X_FT, cf)
    assert ok.problem is None
    assert np.allclose(kin.fk_tcp(cell.arm, ok.q, X_FT), X[0], atol=1e-9)
    assert bad.q is None and "selects is not usable" in bad.problem
    assert "singularity" in bad.problem
    assert far.q is None and "no configuration with confdata" in far.problem
