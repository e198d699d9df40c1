"""The timed program: dense sampling of every segment, targets, timeline, failures.

The dense check (`planner.motion.program_check`) is the independent reference for limits and
collisions: it samples the trajectories at 250 Hz, computes the TCP speed by forward
kinematics and asks the scene's collision checker about every sample. The test programs
also show that it fails when it should (a colliding transfer, a sped-up segment).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, replace

import numpy as np
import pytest

from cell import kinematics as kin
from cell.confdata import confdata
from planner.motion.planning import TRANSFERS, ZONE, MotionError, plan_motion
from planner.motion.program import Phase, Program, TimedOp
from planner.motion.program_check import check_program
from planner.motion.timing import sample_trajectories
from planner.motion.tool_motion import SPEED_STEP
from planner.ordering.operations import Dip, Dry, Paint, Travel, Wash, Wipe
from planner.ordering.plan import Plan
from planner.strokes.synthetic_sets import portrait_strokes, random_strokes
from postprocess.pictures.cycle_time import Timeline
from transfer_stub import straight_transfer


def hand_made(ops) -> Plan:
    """A plan of given operations (no ordering, no summary): these tests pin the motion
    stage alone; test_simulate_cli runs the real planner in front of it."""
    return Plan(tuple(ops), None, (0.25, 0.25), "<test>", 0.0)


def _paint(stroke):
    return Paint(stroke, stroke.index)


@pytest.fixture(scope="module")
def strokes(cell):
    from planner.strokes.stroke import POLYLINE, Stroke

    size = (cell.canvas.width, cell.canvas.height)
    straight = Stroke(POLYLINE, np.array([[0.05, 0.12], [0.20, 0.15]]), np.full(2, 0.004), 0.7,
                      index=99)
    return portrait_strokes(250, size, seed=1)[200:203] + random_strokes(3, size, seed=2) + [
        straight]


@pytest.fixture(scope="module")
def plan(strokes):
    a, b = strokes[:3], strokes[3:]
    return hand_made((Dip("grey10", 0.1), Wipe("grey10"), *map(_paint, a[:2]),
                      Dip("grey10", 0.1), Wipe("grey10"), _paint(a[2]), Wash("water"), Dry(),
                      Dip("grey70", 0.7), Wipe("grey70"), *map(_paint, b)))


@pytest.fixture(scope="module")
def program(plan, cell, scene):
    return plan_motion(plan, cell, scene, progress=False)


def test_dense_sampling_of_every_segment_holds_every_limit(program, cell, scene):
    check = check_program(program, cell, scene, rate=250.0)
    print("\n" + str(check))
    assert check.ok, str(check)
    assert check.samples >= 250 * program.cycle_time
    assert 0.1 * check.samples < check.collision_samples < check.samples
    for kind in ("position", "velocity", "acceleration", "tcp speed"):
        assert 0.05 < check.max_ratio(kind) <= 1.0 + 1e-6, kind


def test_timeline_is_contiguous_and_follows_the_plan(program, plan):
    segs = program.segments
    assert segs[0].t0 == 0.0
    assert all(b.t0 == pytest.approx(a.t1, abs=1e-12) for a, b in zip(segs[:-1], segs[1:]))
    # ... and in space: each transfer runs from where the motion before it ends to where the
    # one after it starts (planned from their IK samples, beside their timing)
    ends = sample_trajectories([s.trajectory for s in segs for _ in (0, 1)],
                               [np.array([t]) for s in segs for t in (0.0, s.duration)])
    q0, q1 = np.array([x[0][0] for x in ends[0::2]]), np.array([x[0][0] for x in ends[1::2]])
    assert np.abs(q0[1:] - q1[:-1]).max() < 1e-12
    assert sum(program.breakdown().values()) == pytest.approx(program.cycle_time)
    chart = Timeline.of(program)  # what the cycle-time chart draws, in the picture worker
    assert chart.cycle_time == program.cycle_time
    assert chart.breakdown() == pytest.approx(program.breakdown(), abs=1e-9)
    # The plan's operations, in order, each once (transfers between them added).
    assert [t.op for t in program.ops if not isinstance(t.op, Travel)] == list(plan.ops)
    assert all(isinstance(b.op, Travel) for a, b in zip(program.ops, program.ops[1:])
               if not isinstance(a.op, Travel) and not isinstance(a.op, Dip))
    phases_of = {Paint: {Phase.PAINT, Phase.APPROACH}, Dip: {Phase.DIP}, Wipe: {Phase.WIPE},
                 Wash: {Phase.WASH}, Dry: {Phase.DRY}, Travel: {Phase.TRAVEL}}
    for timed in program.ops:
        assert {s.phase for s in timed.segments} <= phases_of[type(timed.op)]
        assert all(s.contact == timed.op.contact for s in timed.segments)
    assert {s.phase for s in segs} == set(Phase) - {Phase.CANVAS_CHANGE}  # one canvas
    dwell = [s for t in program.ops if isinstance(t.op, Dip) for s in t.segments
             if not s.targets]
    assert len(dwell) == 3 and all(s.duration == pytest.approx(0.3) for s in dwell)


def test_targets_are_fine_at_touch_down_and_lift_off_and_reproduce_their_poses(program, cell):
    m = cell.motion
    for i, seg in enumerate(program.segments):
        for t in seg.targets:
            if t.move == "L":
                dp, angle = kin.pose_error(kin.fk_tcp(cell.arm, t.q, cell.tool.X_FT), t.X_BT)
                assert dp < 1e-9 and angle < 1e-9
        if seg.phase is Phase.PAINT:
            approach, retract = program.segments[i - 1], program.segments[i + 1]
            assert approach.phase is retract.phase is Phase.APPROACH
            touch = approach.targets[-1]
            assert touch.zone is None and touch.speed == m.approach_speed
            assert abs(touch.X_BT[2, 3] - cell.canvas.X_BC[2, 3]) < 1e-9  # first contact
            assert seg.targets[-1].zone is None  # lift-off
            inner = seg.targets[:-1]
            assert all(0 < t.zone <= ZONE for t in inner)
            assert all(t.speed == m.paint_speed and t.in_canvas_frame for t in seg.targets)
            cf = confdata(cell.arm, np.array([t.q for t in seg.targets]))
            assert np.all(cf[:, 3] == cf[0, 3])  # one arm configuration per stroke
            assert retract.targets[-1].zone is None
        if seg.phase is Phase.TRAVEL:
            assert np.allclose(seg.targets[-1].q, program.segments[i + 1].trajectory.eval(
                np.zeros(1))[0][0]) if i + 1 < len(program.segments) else True


def test_the_tip_runs_at_the_paint_speed_apart_from_the_ramps(program, cell):
    """Time-optimal under the TCP speed limit: along a stroke the tip is at the paint
    speed (within 6%: x = sdot^2 is linear in s between gridpoints, and |dp/ds| is not)
    except where a joint limit binds (turning the brush at a sharp bend) and in the ramps
    at the two ends: each joint reaches the speed w that the paint speed takes along the
    path's tangent there no sooner than with its jerk limited to a / JERK_TIME: sqrt(2 w T
    / a) or w / a + T / 2 after the rest (0.05 s to spare)."""
    from cell.arm import JERK_TIME as T
    from planner.motion.program_check import tcp_speed
    from planner.motion.timing import JOINT_SAFETY, TIP_SAFETY

    v = cell.motion.paint_speed
    arm = cell.arm
    for timed in program.ops:
        seg = next((s for s in timed.segments if s.phase is Phase.PAINT), None)
        if seg is None or seg.duration < 0.4:
            continue
        t = np.arange(0.0, seg.duration, 0.002)
        q, qd, qdd = seg.trajectory.eval(t)
        speed = tcp_speed(cell, q, qd)
        assert speed.max() <= v * (1 + 1e-6)
        joint = np.maximum(np.abs(qd) / arm.max_velocity,
                           np.abs(qdd) / arm.max_acceleration).max(axis=1)
        a = arm.max_acceleration * JOINT_SAFETY
        w = np.abs(qd[[1, -1]]) / speed[[1, -1], None] * v  # at each end, at the paint speed
        ramp = np.where(w <= a * T / 2, np.sqrt(2 * w * T / a), w / a + T / 2).max(axis=1)
        inside = (t > ramp[0] + 0.05) & (t < seg.duration - ramp[1] - 0.05)
        for k in np.flatnonzero(inside & (speed < 0.94 * v)):
            near = np.abs(t - t[k]) < 0.15
            assert joint[near].max() >= 0.9 * JOINT_SAFETY, f"slow for no reason at {t[k]}"
        if timed.op.stroke.index == 99:  # the straight stroke: at speed all along
            assert np.mean(speed[inside] >= 0.95 * v) > 0.99
            assert seg.duration < np.hypot(0.15, 0.03) / (TIP_SAFETY * v) + ramp.sum()


@dataclass(frozen=True)
class Faster:
    """A trajectory played twice as fast."""

    base: object

    @property
    def duration(self):
        return self.base.duration / 2

    def eval(self, t):
        q, qd, qdd = self.base.eval(2 * np.asarray(t))
        return q, 2 * qd, 4 * qdd


def test_the_note_on_transfers_counts_each_method_and_explains_only_the_default_ones(
        plan, cell, scene, program):
    """The program's note counts the transfers by how they were planned; it says what the
    methods are only for the default planner's."""
    counted = Counter(timed.method for timed in program.ops if isinstance(timed.op, Travel))
    note = next(n for n in program.notes if n.startswith(TRANSFERS))
    listed = note.split(" (")[0][len(TRANSFERS) + 1:].split(", ")
    assert sorted(listed) == sorted(f"{n} {m}" for m, n in counted.items())
    assert "`planner.motion.transfer`: a straight joint move" in note
    stub = plan_motion(plan, cell, scene, progress=False, transfer=straight_transfer)
    stub_note = next(n for n in stub.notes if n.startswith(TRANSFERS))
    assert stub_note == f"{TRANSFERS} {sum(counted.values())} unvalidated stub"


def test_the_check_finds_collisions_and_overspeed(plan, cell, scene):
    """A transfer that is not validated (straight joint move, no collision test) drives the
    brush through things; a segment played twice as fast breaks the limits."""
    bad = plan_motion(plan, cell, scene, progress=False, transfer=straight_transfer)
    check = check_program(bad, cell, scene, rate=100.0)
    hits = [v for v in check.violations if v.kind == "collision"]
    assert hits and all(bad.segments[v.segment].phase is Phase.TRAVEL for v in hits)
    # The samples go to the scene in batches per contact; Drake's exact check of each
    # segment's samples on its own finds the same first collision in the same segments.
    from planner.motion.path_ik import thin_for_collisions
    from planner.motion.program_check import segment_times

    first = []
    for i, seg in enumerate(bad.segments):
        t = segment_times(seg, 100.0)
        keep = thin_for_collisions(seg.trajectory.eval(t)[0])
        free = scene.drake_free_mask(seg.trajectory.eval(t)[0][keep], seg.contact)
        if not free.all():
            first.append((i, seg.t0 + float(t[keep][np.argmin(free)])))
    assert [(v.segment, v.t) for v in hits] == first

    i = next(k for k, s in enumerate(bad.segments) if s.phase is Phase.PAINT)
    segs = list(bad.segments)
    segs[i] = replace(segs[i], trajectory=Faster(segs[i].trajectory))
    shift = bad.segments[i].duration / 2
    segs[i + 1:] = [replace(s, t0=s.t0 - shift) for s in segs[i + 1:]]
    owner = [t.op for t in bad.ops for _ in t.segments]
    check = check_program(Program(tuple(TimedOp(op, (s,)) for op, s in zip(owner, segs))), cell,
                          None, rate=250.0)
    kinds = {v.kind for v in check.violations if v.segment == i}
    assert "tcp speed" in kinds and check.max_ratio("tcp speed") > 1.9


def test_the_dense_check_in_chunks_and_workers_is_the_one_pass_check(plan, cell, scene,
                                                                      monkeypatch):
    """Chunks checked in two worker processes give the report of one pass exactly: the
    largest ratios and where, and every violation in order (collisions of unvalidated
    transfers, a segment played twice as fast, and the broken join after it, at a chunk's
    start)."""
    from planner.motion import pool as motion_pool, program_check

    bad = plan_motion(plan, cell, scene, progress=False, transfer=straight_transfer)
    i = next(k for k, s in enumerate(bad.segments) if s.phase is Phase.PAINT)
    segs = list(bad.segments)
    segs[i] = replace(segs[i], trajectory=Faster(segs[i].trajectory))  # the rest not moved
    owner = [t.op for t in bad.ops for _ in t.segments]
    program = Program(tuple(TimedOp(op, (s,)) for op, s in zip(owner, segs)))
    one = check_program(program, cell, scene, rate=100.0)
    assert len(segs) < program_check.CHUNK
    monkeypatch.setattr(program_check, "CHUNK", i + 1)  # segment i + 1 starts the second
    monkeypatch.setattr(motion_pool, "MIN_ITEMS_PER_WORKER", 1)
    two = check_program(program, cell, scene, rate=100.0, workers=2)
    assert {"collision", "tcp speed", "join"} <= {v.kind for v in one.violations}
    assert [v for v in one.violations if v.kind == "join"][0].segment == i + 1
    assert str(two) == str(one) and two.violations == one.violations
    assert (two.samples, two.collision_samples, two.worst) == \
        (one.samples, one.collision_samples, one.worst)


def test_unreachable_strokes_stop_the_planner_with_their_indices(cell):
    from planner.strokes.stroke import Stroke

    near = Stroke("polyline", np.array([[0.10, 0.24], [0.14, 0.24]]), np.full(2, 0.003), 0.5,
                  index=5)
    far = Stroke("polyline", np.array([[0.10, 0.01], [0.14, 0.01]]), np.full(2, 0.003), 0.5,
                 index=77)
    X = np.array(cell.canvas.X_BC)
    X[0, 3] += 0.12  # the canvas's far edge now beyond the arm's reach
    moved = replace(cell, canvas=replace(cell.canvas, X_BC=X))
    plan = hand_made((Dip("grey10", 0.1), _paint(near), _paint(far)))
    with pytest.raises(MotionError) as err:
        plan_motion(plan, moved, None, progress=False, transfer=straight_transfer)
    assert [f.stroke for f in err.value.failures] == [77]
    assert "stroke 77" in str(err.value) and "out of reach" in str(err.value)


def test_simulate_cli_writes_the_chart_the_check_and_the_animation(tmp_path, capsys, cell):
    """`bristle simulate` on a small stroke file, through the real planner."""
    from bristle.cli import main
    from planner.strokes.stroke import POLYLINE, Stroke
    from planner.strokes.stroke_file import write_strokes

    strokes = [Stroke(POLYLINE, np.array([[0.05, 0.05 + 0.03 * i], [0.15, 0.07 + 0.03 * i]]),
                      np.full(2, 0.004), grey, index=i) for i, grey in enumerate([0.9, 0.9, 0.3])]
    path = tmp_path / "three.json"
    write_strokes(path, strokes, (cell.canvas.width, cell.canvas.height))
    out = tmp_path / "sim"
    assert main(["simulate", str(path), "--out", str(out), "--fps", "5"]) == 0
    text = capsys.readouterr().out
    assert "paint" in text and "cycle" in text and "violations: 0" in text
    check = (out / "program_check.txt").read_text()
    assert "largest ratio" in check and "violations: 0" in check
    assert (out / "cycle_time.png").stat().st_size > 10_000
    html = (out / "animation.html").read_text()
    assert html.startswith("<!DOCTYPE html>") and "<script src=" not in html  # self-contained
    assert len(html) > 1_000_000  # the viewer and the recording are inlined


@pytest.mark.parametrize("workers", [1, 2])
def test_colliding_primitives_stop_the_planner_named_from_the_worker_too(cell, strokes,
                                                                         monkeypatch, workers):
    """The IK's collision checks, done in a worker a part at a time when there is one
    (forced on this small plan), find what one process finds: a bar over the grey10 cup
    makes its dip and wipe collide, and nothing else."""
    from cell.scene import build_scene
    from planner.motion import pool as motion_pool

    monkeypatch.setattr(motion_pool, "MIN_ITEMS_PER_WORKER", 1)
    cup = next(c for c in cell.paint_cups if c.name == "grey10")
    X = np.eye(4)
    X[:3, 3] = cup.p_BO + [0.0, 0.0, 0.06]
    bar = replace(cell.obstacles[0], name="bar", X_BO=X, size=np.full(3, 0.01))
    barred = replace(cell, obstacles=cell.obstacles + (bar,))
    stroke = strokes[-1]
    plan = hand_made((Dip("grey30", 0.1), _paint(stroke), Dip("grey10", 0.1), Wipe("grey10"),
                      _paint(stroke)))
    with pytest.raises(MotionError) as err:
        plan_motion(plan, barred, build_scene(barred), progress=False, workers=workers,
                    transfer=straight_transfer)
    assert [(f.what, f.kind) for f in err.value.failures] == \
        [("dip in grey10", "collision"), ("wipe on grey10", "collision")]


def test_worker_processes_plan_the_same_program(plan, cell, scene, program, monkeypatch):
    """Two worker processes (forced on this small plan) give the serial program exactly:
    every segment's timing, trajectory samples and targets."""
    from planner.motion import pool as motion_pool

    monkeypatch.setattr(motion_pool, "MIN_ITEMS_PER_WORKER", 1)
    parallel = plan_motion(plan, cell, scene, progress=False, workers=2)
    assert "2 worker(s)" in parallel.notes[1] and "1 worker(s)" in program.notes[1]
    assert len(parallel.segments) == len(program.segments)
    assert [(t.op, t.method) for t in program.ops] == [(t.op, t.method) for t in parallel.ops]
    for a, b in zip(program.segments, parallel.segments):
        assert (a.phase, a.t0, a.duration, a.contact) == (b.phase, b.t0, b.duration, b.contact)
        t = np.linspace(0.0, a.duration, 9)
        for x, y in zip(a.trajectory.eval(t), b.trajectory.eval(t)):
            assert np.array_equal(x, y)
        assert [(u.q.tolist(), u.X_BT.tolist(), u.speed, u.zone) for u in a.targets] == \
            [(v.q.tolist(), v.X_BT.tolist(), v.speed, v.zone) for v in b.targets]


def test_one_pool_of_a_job_plans_checks_and_verifies(plan, cell, scene, program, monkeypatch,
                                                     tmp_path):
    """A job's pool (`bristle.job.motion_pool`: two workers, forced on this small plan: this
    process and one spawned) serves the motion stage, the dense check and the verifier's
    share of the moves: its process starts once, and each result is the one of a serial
    run."""
    from bristle.job import JobOptions, motion_pool
    from planner.motion import pool as mp
    from postprocess.rapid.post import post_program
    from postprocess.verify import moves

    if mp.usable_cores() < 2:
        pytest.skip("one usable core: no workers")
    monkeypatch.setattr(mp, "MIN_ITEMS_PER_WORKER", 1)
    started, spawn = [], mp.spawned_workers
    monkeypatch.setattr(mp, "spawned_workers", lambda n, *a: started.append(n) or spawn(n, *a))
    helpers, check_edges = [], moves._check_edges
    monkeypatch.setattr(moves, "_check_edges", lambda *a: helpers.append(a[4]) or
                        check_edges(*a))
    with motion_pool(plan, cell, scene, JobOptions(workers=2)) as pool:
        shared = plan_motion(plan, cell, scene, progress=False, pool=pool)
        checked = check_program(shared, cell, scene, rate=100.0, pool=pool)
        posted = post_program(shared, cell, tmp_path / "pool", scene=scene, progress=False,
                              pool=pool)
    assert started == [1] and "2 worker(s)" in shared.notes[1]
    assert helpers == [pool.submit]  # the verifier's share went to the pool's workers
    assert [(a.phase, a.t0, a.duration) for a in shared.segments] == \
        [(b.phase, b.t0, b.duration) for b in program.segments]
    assert str(checked) == str(check_program(program, cell, scene, rate=100.0))
    serial = post_program(program, cell, tmp_path / "serial", scene=scene, progress=False)
    assert posted.ok and serial.ok
    assert (posted.report.queries, posted.report.exact_queries, posted.report.cycle_time) == \
        (serial.report.queries, serial.report.exact_queries, serial.report.cycle_time)
    assert [(m.line, m.seconds) for m in posted.report.moves] == \
        [(m.line, m.seconds) for m in serial.report.moves]


@pytest.mark.parametrize("cpus, affinity, load, expected", [
    (2, 2, 0.0, 2), (2, 2, 1.1, 1), (2, 2, 5.0, 1),  # a busy machine still gets one
    (64, 2, 32.0, 1), (64, 2, 8.0, 2),  # two cores of a big machine: its share of the load
    (16, 16, 0.2, 8),  # at most MAX_WORKERS
])
def test_default_workers_leave_busy_cores_alone(monkeypatch, cpus, affinity, load, expected):
    from planner.motion import pool as motion_pool

    monkeypatch.setattr(motion_pool.os, "cpu_count", lambda: cpus)
    monkeypatch.setattr(motion_pool.os, "sched_getaffinity", lambda pid: set(range(affinity)),
                        raising=False)
    monkeypatch.setattr(motion_pool.os, "getloadavg", lambda: (load, load, load))
    assert motion_pool.default_workers() == expected


def test_approach_is_slow_only_near_the_canvas(program, cell):
    """Each stroke comes down at travel speed to slow_height over its touch-down point and
    on at approach speed to the canvas without stopping where the speed changes; the lift
    mirrors it. The two targets where it changes have zones, and they lie on the vertical
    line with the touch-down's orientation, so the controller's corner path is that line.
    TCP heights and speeds from forward kinematics of the sampled trajectories."""
    from planner.motion.program_check import tcp_speed

    m = cell.motion
    assert m.slow_height < m.approach_height
    segs = program.segments
    painting = [i for i, s in enumerate(segs) if s.phase is Phase.PAINT]
    assert painting
    X_CB = np.linalg.inv(cell.canvas.X_BC)
    for i in painting:
        for seg in (segs[i - 1], segs[i + 1]):
            assert seg.phase is Phase.APPROACH
            t = np.linspace(0.0, seg.duration, int(seg.duration / 0.002) + 2)
            q, qd, _ = seg.trajectory.eval(t)
            p_C = (X_CB @ kin.fk_tcp(cell.arm, q, cell.tool.X_FT))[:, :3, 3]
            speed = tcp_speed(cell, q, qd)
            assert speed.max() <= m.travel_speed * (1 + 1e-6)
            low = p_C[:, 2] <= m.slow_height + 1e-9
            assert low.any() and speed[low].max() <= m.approach_speed * (1 + 1e-6)
            at_step = np.argmin(np.abs(p_C[:, 2] - m.slow_height))
            assert speed[at_step] > 0.5 * m.approach_speed  # moving on, not stopped there
            np.testing.assert_allclose(p_C[:, :2], np.repeat(p_C[:1, :2], len(p_C), 0),
                                       atol=2e-4)  # straight down (up)
            assert seg.targets[-1].zone is None
            X_C = X_CB @ np.array([tg.X_BT for tg in seg.targets])
            zoned = [k for k, tg in enumerate(seg.targets) if tg.zone is not None]
            np.testing.assert_allclose(sorted(X_C[zoned, 2, 3]),
                                       [m.slow_height, m.slow_height + SPEED_STEP], atol=1e-9)
            for X in X_C:  # every target on one vertical line, with one orientation
                np.testing.assert_allclose(X[:2, 3], X_C[0, :2, 3], atol=1e-9)
                np.testing.assert_allclose(X[:3, :3], X_C[0, :3, :3], atol=1e-9)


def test_dips_wipes_washes_and_dries_are_slow_only_near_their_surfaces(program, cell):
    """In the cups and on the sponge, as on the canvas: at approach speed within slow_height
    of the paint (the rim, for a wipe), the water or the sponge's top and below, at travel
    speed in the air above, and not stopping where a move crosses that height. TCP heights
    and speeds from forward kinematics of the sampled trajectories."""
    from planner.motion.program_check import tcp_speed

    m = cell.motion

    def surface(seg) -> float:
        if seg.phase is Phase.DRY:
            return cell.sponge.p_BO[2] + cell.sponge.size[2]
        cup = cell.water_cup if seg.phase is Phase.WASH else cell.cup(seg.contact.cup)
        bottom = cup.p_BO[2] + cup.wall
        return bottom + (cup.depth if seg.phase is Phase.WIPE else cup.level)

    seen = set()
    for seg in program.segments:
        if seg.phase not in (Phase.DIP, Phase.WIPE, Phase.WASH, Phase.DRY) or not seg.targets:
            continue
        t = np.linspace(0.0, seg.duration, int(seg.duration / 0.002) + 2)
        q, qd, _ = seg.trajectory.eval(t)
        z = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, 2, 3]
        speed = tcp_speed(cell, q, qd)
        slow_z = surface(seg) + m.slow_height
        assert speed.max() <= m.travel_speed * (1 + 1e-6)
        low = z <= slow_z + 1e-9
        if low.any():
            assert speed[low].max() <= m.approach_speed * (1 + 1e-6)
        crossed = np.flatnonzero(np.diff(low.astype(int)))
        for k in crossed[(crossed > 0) & (crossed < len(t) - 2)]:
            assert speed[k] > 0.5 * m.approach_speed  # moving on, not stopped
        if speed.max() > 2 * m.approach_speed:
            seen.add(seg.phase)
    assert seen == {Phase.DIP, Phase.WIPE, Phase.WASH, Phase.DRY}  # each flies in the air


def _polyline_distance(p: np.ndarray, corners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance of each point p (N, 3) to the polyline through `corners` (K, 3), and the
    lowest z of the polyline within 3 mm of it (a rounded corner's parabola lies between
    its two moves, from at most 2 mm before the corner to 2 mm after it)."""
    a, b = corners[:-1], corners[1:]
    d = b - a
    s = np.clip(np.einsum("nkj,kj->nk", p[:, None] - a, d) / np.einsum("kj,kj->k", d, d), 0, 1)
    dist = np.linalg.norm(p[:, None] - (a + s[..., None] * d), axis=2)
    n = np.maximum(np.ceil(np.linalg.norm(d, axis=1) / 5e-5), 1).astype(int)
    dense = np.concatenate([a[k] + np.linspace(0, 1, m + 1)[:, None] * d[k]
                            for k, m in enumerate(n)])
    near = np.linalg.norm(p[:, None] - dense[None], axis=2) <= 3e-3
    return dist.min(axis=1), np.where(near, dense[None, :, 2], np.inf).min(axis=1)


def test_primitive_corners_are_flown_through_close_to_the_corner(cell, program, monkeypatch):
    """A wipe, a wash and the dry's moves between dabs turn their corners without stopping,
    on a path within 0.75 mm of the sharp one and never below the sharp path within 3 mm
    of it (the wipe's depth, the dab's press); the dip's dwell and each dab's reversal stay stops. The
    timed wipe slows in its corners but never comes to rest between its ends, and the
    timed wipe and wash keep to the depth of their poses."""
    from planner.motion import primitives as prim

    cup = cell.cup("grey10")
    made = {"dip": lambda: prim.dip(cell, cup), "wipe": lambda: prim.wipe(cell, cup),
            "wash": lambda: prim.wash(cell), "dry": lambda: prim.dry(cell)}
    rounded = {k: f() for k, f in made.items()}
    monkeypatch.setattr(prim, "ROUND_TURN", 0.0)  # no corner rounded: the sharp polyline
    sharp = {k: f() for k, f in made.items()}
    stops = {k: len(m.stops) for k, m in rounded.items()}
    assert stops == {"dip": 3, "wipe": 2, "wash": 2, "dry": 2 + prim.DEFAULT_SPEC.dab_count}
    assert {k: len(m.stops) for k, m in sharp.items()} == {"dip": 3, "wipe": 5, "wash": 6,
                                                         "dry": 11}
    for k in made:
        p, corners = rounded[k].X_BT[:, :3, 3], sharp[k].X_BT[:, :3, 3]
        distance, floor = _polyline_distance(p, corners)
        assert distance.max() < 0.75e-3 and np.all(p[:, 2] >= floor - 1e-12), k
        kept = {tuple(x) for x in p[list(rounded[k].stops)]}
        assert kept <= {tuple(x) for x in corners[list(sharp[k].stops)]}, k  # exactly there
        assert {tuple(p[0]), tuple(p[-1])} <= kept, k
    from planner.motion.program_check import tcp_speed

    wipe = next(s for s in program.segments if s.phase is Phase.WIPE)
    t = np.linspace(0.0, wipe.duration, 400)[20:-20]
    q, qd, _ = wipe.trajectory.eval(t)
    assert tcp_speed(cell, q, qd).min() > 0.2 * cell.motion.approach_speed
    # the timed joint path (a spline through the IK samples) keeps to the poses' depth:
    # within 0.03 mm of the sharp path's lowest point, sampled at 5 kHz
    for phase, k in ((Phase.WIPE, "wipe"), (Phase.WASH, "wash")):
        seg = next(s for s in program.segments if s.phase is phase and s.targets)
        q = seg.trajectory.eval(np.linspace(0.0, seg.duration, int(seg.duration * 5000)))[0]
        z = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, 2, 3]
        assert z.min() > sharp[k].X_BT[:, 2, 3].min() - 3e-5, k


def test_flown_corners_state_the_speed_the_timing_gives_them(cell, program):
    """A wipe's and a dry's rounded corners: the target of each move on the parabola states
    the fastest the timed trajectory moves the TCP on that move (sampled at 5 kHz with
    forward kinematics), rounded up to the mm/s and within 5 mm/s of it, not the piece's
    travel speed, which no controller holds through a 2 mm corner; every other target keeps
    its piece's speed or profile (the program's model of the dry was 10 % faster than
    planned)."""
    from planner.motion import primitives as prim

    slower = 0
    for phase, motion in ((Phase.WIPE, prim.wipe(cell, cell.cup("grey10"))),
                          (Phase.DRY, prim.dry(cell))):
        flown = {tuple(np.round(p, 9)) for p in motion.X_BT[list(motion.flown), :3, 3]}
        assert flown
        segments = [s for s in program.segments if s.phase is phase and s.targets]
        for seg in segments[:1] if phase is Phase.WIPE else segments:  # (other cups' wipes)
            slower += _flown_targets_checked(cell, seg, flown)
    assert slower >= 40


def _flown_targets_checked(cell, seg, flown: set) -> int:
    """Checks a segment's targets against its trajectory sampled at 5 kHz (see the test
    above); the number of flown targets slower than the travel speed."""
    from planner.motion.program_check import tcp_speed

    fast, slow = cell.motion.travel_speed, cell.motion.approach_speed
    t = np.linspace(0.0, seg.duration, int(seg.duration * 5000) + 1)
    q, qd, _ = seg.trajectory.eval(t)
    p, v = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3], tcp_speed(cell, q, qd)
    at = [0]  # where the trajectory passes each target (it returns to some of them)
    for x in seg.targets:
        d = np.linalg.norm(p[at[-1]:] - x.X_BT[:3, 3], axis=1)
        first = int(np.argmax(d < 2e-4))  # 0.2 mm: at most 0.1 mm between samples
        assert d[first] < 2e-4
        at.append(at[-1] + first + int(np.argmin(d[first:first + 20])))
    slower = 0
    for target, i0, i1 in zip(seg.targets, at[:-1], at[1:]):
        peak, piece = v[i0:i1 + 1].max(), (fast, slow, round(0.5 * (fast + slow), 3))
        if tuple(np.round(target.X_BT[:3, 3], 9)) in flown:  # or the piece's, if slower
            assert target.speed <= peak + 5e-3, (seg.phase, peak, target.speed)
            assert target.speed >= peak - 1e-4 or target.speed in piece, (seg.phase, peak)
            slower += target.speed < fast - 1e-9
        else:  # the piece's speeds, or their mean on the move where the speed steps
            assert target.speed in piece, target.speed
    return slower


def test_a_flown_pose_must_lie_between_stops(cell):
    """A flown pose is the target of a move between two others: never a stop or an end."""
    from planner.motion import primitives as prim

    dry = prim.dry(cell)
    assert dry.flown and not set(dry.flown) & set(dry.stops)
    for bad in ((dry.stops[1],), (0,), (len(dry.X_BT) - 1,)):
        with pytest.raises(ValueError, match="flown poses"):
            replace(dry, flown=bad)
