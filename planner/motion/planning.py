"""The timed program: every operation of a plan as robot motion, end to end.

`plan_motion(plan, cell)` turns the plan's operations into one timeline:

1. each operation that moves the brush along a path becomes a `ToolMotion`
   (`tool_motion`): a stroke its tool path (`planner.motion.toolpath.stroke_motion`, the
   flat brush turned off the path the way that turns joint 6 least between strokes,
   `planner.motion.brush_turns`), a replayed or hand-painted motion its recorded poses
   (`planner.motion.replay_motion`), a dip, wipe, wash or dry its primitive
   (`planner.motion.primitives`, planned once per cup and reused: they are the same motion
   each time); a canvas change is a stop at home;
2. IK along all of them, IK_PARTS parts in turn (`planner.motion.path_ik`), every sample
   collision-checked with its operation's contact (in a worker, a part while the next is
   solved); a mirrored stroke that fails is painted plainly instead (as `bristle check`
   checks it); any failure stops here with the list
   (operation, stroke, point, reason); a timed recorded motion's speed profile is then
   scaled by its s (`replay_motion.time_scale`, at the configurations IK found);
3. each motion is timed by one TOPP-RA solve (`planner.motion.timing`, TIMING_BATCH motions
   solved together) and cut into segments at its stops (fine points), dwells as `Hold`
   segments;
4. consecutive motions are joined by transfers (`planner.motion.transfer.plan_transfer`,
   or the `transfer` callable given), from and back to `home`: the brush over the canvas
   centre at travel height; none where a motion starts exactly where the last one ended (a
   wipe after its dip). A transfer realises the plan's Travel before the operation it leads
   into, or a Travel of its own where the plan has none (from and back home).

The program is the plan's operations in order, each a `TimedOp` with its segments. Steps 1,
3 and 4 and step 2's collision checks run in worker processes when asked
(`planner.motion.pool`: this process and the spawned ones): each tool path, check, timing
and transfer is a function of its own inputs alone, so the result does not depend on how
many.

Targets (for the RAPID post): every tool-path pose as a linear move at its piece's speed
(a piece with a speed profile: the profile's mean over the move; a move on a primitive's
rounded corner at the fastest its timing moves the TCP there, where that is slower:
`_flown_speeds`), `fine` at the stops (touch-down, lift-off, the hover points, a dip's
bottom, a dab's press), a zone of `ZONE` (at most half the distance to the neighbouring
targets) inside a piece: along a stroke, on a primitive's rounded corners (`primitives`),
and where the approach's speed steps on its straight line (`tool_motion.canvas_motion`);
stroke and replay targets are stated in the canvas work object, primitive targets in the
base frame.
"""

from __future__ import annotations

import contextlib
import itertools
import time
from collections import Counter
from dataclasses import dataclass, replace

import numpy as np

from cell.contact import NO_CONTACT
from cell.frames import tool_down
from cell.layout import Cell
from common.errors import Diagnostic, UserError
from planner.motion import path_ik, primitives as prim, timing
from planner.motion.brush_turns import mirrored_strokes
from planner.motion.joint_path import tcp_rate
from planner.motion.program import Phase, Program, Segment, Target, TimedOp
from planner.motion.tool_motion import ToolMotion
from planner.motion.toolpath import stroke_motion
from planner.motion.replay_motion import painted_piece, replay_motion, time_scale
from planner.ordering.operations import (HOME, SPONGE_STATION, ChangeCanvas, Dip, Dry, HandPaint,
                                         Operation, Paint, Painting, Place, Replay, Travel, Wash,
                                         Wipe, cup_station, describe, painting_number)

ZONE = 0.001  # m, blend radius of the targets inside a stroke
#: A flown corner's move is sampled at this many points and its fastest TCP speed stated this
#: much faster, for the speed between them (`_flown_speeds`)
FLOWN_POINTS, FLOWN_MARGIN = 17, 1.002
_SAME_Q = 1e-9  # rad: consecutive motions this close need no transfer between them
#: Paths timed together in one worker call (`timing.time_paths`): TOPP-RA's steps run for all
#: of them at once. Any number gives the same program.
TIMING_BATCH = 48
MOTION_BATCH = 64  # operations whose tool paths one worker call makes
IK_PARTS = 8  # parts of the IK: a worker checks one's collisions while the next is solved
TRANSFER_BATCH = 8  # transfers one worker call plans (their corners in shared batches)
TURNED = "brush turned the other way off the path"  # how a program's note on that begins
TRANSFERS = "transfers:"  # how the note on the transfers' methods begins


class MotionError(UserError, RuntimeError):
    """Some operations cannot be executed; `failures` lists each (`operation_problem`)."""

    def __init__(self, failures: list[Diagnostic]):
        self.failures = failures
        lines = [f"  {f}" for f in failures[:20]]
        more = f"\n  ... and {len(failures) - 20} more" if len(failures) > 20 else ""
        super().__init__(f"{len(failures)} operation(s) cannot be executed (run `bristle "
                         "check` for the full list and a map):\n" + "\n".join(lines) + more)


def operation_problem(op: Operation | None, failure: Diagnostic, cell: Cell) -> Diagnostic:
    """A path's failure (`planner.motion.path_ik`) as the operation's problem: named by the
    operation, and for a stroke placed in the canvas frame."""
    if not isinstance(op, Painting):
        return replace(failure, what=describe(op) if op is not None else "home pose")
    p_C = np.linalg.inv(cell.canvas.X_BC) @ [*failure.p, 1.0]
    return replace(failure, what=describe(op), stroke=painting_number(op), p=tuple(p_C[:3]),
                   frame="canvas")


def tool_motion(cell: Cell, op: Operation, spec: prim.PrimitiveSpec = prim.DEFAULT_SPEC,
                mirrored: bool = False) -> ToolMotion | None:
    """The path an operation moves the brush along (None for a Travel: a transfer, and for
    a canvas change: a stop at home); `mirrored`: a stroke painted with the brush turned
    the other way (`planner.motion.brush_turns`)."""
    match op:
        case Paint():
            return stroke_motion(cell, op.stroke, mirrored)
        case Replay() | HandPaint():
            return replay_motion(cell, op)
        case Dip():
            return prim.dip(cell, cell.cup(op.cup), spec)
        case Wipe():
            return prim.wipe(cell, cell.cup(op.cup), spec)
        case Wash():
            return prim.wash(cell, spec)
        case Dry():
            return prim.dry(cell, spec)
        case Travel() | ChangeCanvas():
            return None
    raise TypeError(f"no motion for operation {op!r}")


def _motion_key(index: int, op: Operation) -> tuple:
    """Equal keys: the same motion, so IK and timing are done once (every dip in one cup)."""
    match op:
        case Paint() | Replay() | HandPaint():
            return (type(op), index)
        case Dip() | Wipe():
            return (type(op), op.cup)
    return (type(op),)


def place_of(op: Operation, end: bool) -> Place:
    """Where an operation starts (end False) or ends (True): a stroke's end point, its
    station for the others."""
    match op:
        case Paint():
            p = op.stroke.points[-1 if end else 0]
            return float(p[0]), float(p[1])
        case Replay() | HandPaint():
            p = op.motion.p[-1 if end else 0]
            return float(op.centre[0] + p[0]), float(op.centre[1] + p[1])
        case ChangeCanvas():
            return HOME
        case Dip() | Wipe() | Wash():
            return cup_station(op.cup)
        case Dry():
            return SPONGE_STATION
        case Travel():
            return op.end if end else op.start
    raise TypeError(f"no place for operation {op!r}")


@dataclass(frozen=True)
class _Job:
    """One operation's motion, with where it came from (motion None: a canvas change, a
    stop at home)."""

    op_index: int
    op: Operation
    motion: ToolMotion | None
    key: tuple  # equal keys: the same motion (IK and timing done once)
    mirrored: bool = False  # a stroke painted with the brush turned the other way


def home(cell: Cell) -> np.ndarray:
    """TCP pose where the program starts and ends: over the canvas centre at travel height."""
    c = cell.canvas
    p = c.X_BC @ [c.width / 2, c.height / 2, cell.motion.travel_height, 1.0]
    return tool_down(p[:3], 0.0)


def _jobs(plan, cell: Cell, spec: prim.PrimitiveSpec, pool, progress: bool) -> list[_Job]:
    """The plan's operations that move the brush along a tool path, and the canvas changes
    (not travel), each stroke turning the brush the way `brush_turns` chooses. A repeated
    operation's motion (every dip in one cup) is made once; the motions are made in
    `pool`, MOTION_BATCH to a call."""
    ops = _job_ops(plan)
    mirrored = mirrored_strokes(plan.ops, cell)
    first = {}
    for i, op, key in ops:
        first.setdefault(key, (op, i in mirrored))
    keys = list(first)
    batches = [([first[k][0] for k in keys[i:i + MOTION_BATCH]], spec,
                [first[k][1] for k in keys[i:i + MOTION_BATCH]])
               for i in range(0, len(keys), MOTION_BATCH)]
    made = pool.map(tool_motion_batch, batches, "tool paths", progress, unit="batch")
    motions = dict(zip(keys, itertools.chain.from_iterable(made)))
    return [_Job(i, op, motions[key], key, first[key][1]) for i, op, key in ops]


def tool_motion_batch(state: dict, ops: list[Operation], spec: prim.PrimitiveSpec,
                      mirrored: list[bool] | None = None) -> list:
    """A pool job (`planner.motion.pool.MotionPool`): the operations' tool motions
    (`mirrored`: per operation, as `tool_motion` takes it; default none)."""
    return [tool_motion(state["cell"], op, spec, m)
            for op, m in zip(ops, mirrored or [False] * len(ops), strict=True)]


def _job_ops(plan) -> list[tuple[int, Operation, tuple]]:
    """(index, operation, motion key) of the plan's operations other than transfers."""
    return [(i, op, _motion_key(i, op)) for i, op in enumerate(plan.ops)
            if not isinstance(op, Travel)]


def _targets(motion: ToolMotion, q: np.ndarray, canvas_frame: bool,
             flown: dict[int, float]) -> list[tuple[Target, ...]]:
    """Per piece, the targets after its start pose (the previous piece's end); a piece with
    a speed profile moves to each target at the mean of the profile over the move, to the
    nearest mm/s (the program names one speeddata per value); a flown corner's pose k at
    `flown[k]` where that is slower."""
    X = motion.X_BT
    gaps = np.linalg.norm(np.diff(X[:, :3, 3], axis=0), axis=1)
    room = 0.5 * np.minimum(np.append(gaps, np.inf), np.insert(gaps, 0, np.inf))
    out = []
    for j, (a, b) in enumerate(zip(motion.stops[:-1], motion.stops[1:])):
        v = motion.profile(j)
        speed = ([motion.speeds[j]] * (b - a) if v is None else
                 np.maximum(np.round(0.5 * (v[:-1] + v[1:]), 3), 1e-3))
        out.append(tuple(
            Target(X[k].copy(), q[k].copy(), "L",
                   min(float(speed[k - a - 1]), flown.get(k, np.inf)),
                   None if k == b else float(min(ZONE, room[k])), in_canvas_frame=canvas_frame)
            for k in range(a + 1, b + 1)))
    return out


def _flown_speeds(cell: Cell, job: _Job, ik: path_ik.PathIK,
                  timed: timing.TimedPath) -> dict[int, float]:
    """Per flown corner pose k of the motion (`ToolMotion.flown`), the fastest the timing
    moves the TCP on the way from pose k - 1 to it: its TCP rate |dp/ds| times the path
    speed sdot (sdot^2 is linear in s between gridpoints) at FLOWN_POINTS points of the move
    and at the gridpoints on it, FLOWN_MARGIN over that for the points between, rounded up
    to the mm/s."""
    m = job.motion
    if not m.flown:
        return {}
    stops = _stops(job, ik)
    s, piece, owner = [], [], []
    for n, k in enumerate(m.flown):
        i0, i1 = _sample_of(ik, k - 1), _sample_of(ik, k)
        j = int(np.searchsorted(stops, i1)) - 1
        s0, s1 = timed.path.sample_s[j][[i0 - stops[j], i1 - stops[j]]]
        gridpoints = timed.g[(timed.g > s0) & (timed.g < s1)]
        on = np.concatenate([np.linspace(s0, s1, FLOWN_POINTS), gridpoints])
        s.append(on)
        piece.append(np.full(len(on), j))
        owner.append(np.full(len(on), n))
    s, piece, owner = map(np.concatenate, (s, piece, owner))
    rate = tcp_rate(cell.arm, cell.tool.X_FT, timed.path.eval(s, 0, piece),
                    timed.path.eval(s, 1, piece))
    v = rate * np.sqrt(np.interp(s, timed.g, timed.sd ** 2))
    peak = np.zeros(len(m.flown))
    np.maximum.at(peak, owner, v)
    return {k: float(np.ceil(x * FLOWN_MARGIN * 1e3) / 1e3) for k, x in zip(m.flown, peak)}


def _sample_profile(v: np.ndarray | None, source: np.ndarray) -> np.ndarray | None:
    """A piece's speed profile (one per input pose) at its IK samples (`source`: the input
    pose of each, -1 for samples IK inserted: interpolated between their neighbours)."""
    if v is None:
        return None
    at = np.flatnonzero(source >= 0)
    return np.interp(np.arange(len(source)), at, v[source[at] - source[at[0]]])


def _sample_of(ik: path_ik.PathIK, pose: int) -> int:
    """The IK sample of an input pose."""
    return int(np.flatnonzero(ik.source == pose)[0])


def _stops(job: _Job, ik: path_ik.PathIK) -> list[int]:
    """The IK samples of the motion's stops."""
    return [_sample_of(ik, s) for s in job.motion.stops]


def _pieces(job: _Job, ik: path_ik.PathIK) -> list[timing.Piece]:
    """The motion's pieces (rest to rest) as IK sampled them."""
    m, stops = job.motion, _stops(job, ik)
    return [timing.Piece(ik.q[a:b + 1], v, _sample_profile(m.profile(j), ik.source[a:b + 1]))
            for j, (a, b, v) in enumerate(zip(stops[:-1], stops[1:], m.speeds))]


def _segments(cell: Cell, job: _Job, ik: path_ik.PathIK,
              timed: timing.TimedPath) -> list[Segment]:
    """The motion's segments with t0 = 0 from its own start (shifted by the caller)."""
    m, stops = job.motion, _stops(job, ik)
    q_in, X_in = ik.at_inputs()
    targets = _targets(replace(m, X_BT=X_in), q_in, isinstance(job.op, Painting),
                       _flown_speeds(cell, job, ik, timed))
    segs, t = [], 0.0
    for j in range(len(stops)):
        if m.dwells[j] > 0:
            segs.append(Segment(m.phases[min(j, len(stops) - 2)], t,
                                timing.Hold(ik.q[stops[j]].copy(), m.dwells[j]), (), m.contact))
            t += m.dwells[j]
        if j < len(stops) - 1:
            w = timed.window(j)
            segs.append(Segment(m.phases[j], t, w, targets[j], m.contact))
            t += w.duration
    return segs


def _timed_batch(state: dict, batch: list[tuple[_Job, path_ik.PathIK]]) -> list[list[Segment]]:
    """The segments of each (job, IK) of a batch, its paths timed together
    (`timing.time_paths`)."""
    cell = state["cell"]
    timed = timing.time_paths(cell.arm, cell.tool.X_FT,
                              [(_pieces(job, ik), describe(job.op)) for job, ik in batch])
    return [_segments(cell, job, ik, t) for (job, ik), t in zip(batch, timed)]


def _motion_batch(state: dict, fn, batch: list) -> list:
    """A pool job of the motion stage: `_timed_batch` or `_planned_transfers` of a batch
    (both in one map, so the transfers, which need only the motions' ends, do not wait for
    the last timing)."""
    return fn(state, batch)


def _planned_transfers(state: dict, pairs: list) -> list:
    """The transfers of a batch of (q_a, q_b): the default planner's `plan_transfers`
    (their fly-by corners certified together), another `transfer` callable one by one."""
    from planner.motion.transfer import plan_transfer, plan_transfers

    if state["transfer"] is plan_transfer:
        return plan_transfers(state["scene"], pairs)
    return [state["transfer"](state["scene"], q_a, q_b) for q_a, q_b in pairs]


def _transfer(tr, t0: float, op: Travel) -> TimedOp:
    """A transfer between two motions; they start and end with the brush in free space
    (hover points, above the cups), so the whole transfer runs with no contact."""
    return TimedOp(op, (Segment(Phase.TRAVEL, t0, tr.trajectory, tuple(tr.targets),
                                NO_CONTACT),), tr.method)


def _travel_into(plan, jobs: list[_Job], j: int) -> Travel:
    """The Travel the transfer into job j (j = len(jobs): the way home) realises: the plan's
    Travel just before it if there is one, else one from the previous job's end."""
    if j < len(jobs):
        i = jobs[j].op_index
        if i > 0 and isinstance(plan.ops[i - 1], Travel):
            return plan.ops[i - 1]
        end = place_of(jobs[j].op, end=False)
    else:
        end = HOME
    return Travel(place_of(jobs[j - 1].op, end=True) if j > 0 else HOME, end)


def pool_items(plan) -> int:
    """How many items the motion stage gives its workers: each distinct motion to time, and
    a transfer into each operation (`planner.motion.pool.MotionPool`'s expected_items)."""
    ops = _job_ops(plan)
    return len(ops) + len({key for _, op, key in ops if not isinstance(op, ChangeCanvas)})


def stroke_items(strokes: int) -> int:
    """`pool_items` for a plan of that many strokes, at least: each is a motion and a transfer
    into it (for a pool started before the strokes are ordered)."""
    return 2 * strokes


def plan_motion(plan, cell: Cell, scene=None, progress: bool = True, transfer=None,
                spec: prim.PrimitiveSpec = prim.DEFAULT_SPEC, workers: int = 1,
                pool=None) -> Program:
    """The timed program of a plan (see the module notes). Raises MotionError listing every
    operation that cannot be executed, `timing.TimingError` if TOPP-RA fails.

    `workers` > 1 times the paths and plans the transfers in that many processes
    (`planner.motion.pool`; `transfer` must then pickle, as module-level functions do);
    the program is the same whatever the number. `pool`: a `MotionPool` already started
    (for `scene`, with its own `transfer`) to do that in, instead of `workers` new ones."""
    from planner.motion.pool import MotionPool

    if scene is None:
        from cell.scene import build_scene
        scene = build_scene(cell)
    if transfer is None:
        from planner.motion.transfer import plan_transfer as transfer
    with contextlib.ExitStack() as stack:
        if pool is None:  # its workers build their scenes while the tool paths and IK run here
            pool = stack.enter_context(MotionPool(cell, scene, transfer, workers,
                                                  pool_items(plan)))
        return _timed_program(plan, cell, pool, spec, progress)


def _timed_program(plan, cell: Cell, pool, spec: prim.PrimitiveSpec, progress: bool) -> Program:
    """`plan_motion`, with the collision checks, the timing and the transfers in `pool`
    (in its scenes)."""
    clock = [time.perf_counter()]
    jobs = _jobs(plan, cell, spec, pool, progress)
    unique, keys, solved = _solved(cell, jobs, pool)
    failed = {k for k, r in zip(keys, solved[1:]) if unique[k].mirrored and not r.ok}
    if failed:  # painted plainly, as `bristle check` checks them; all paths solved again,
        # in order, for the joint-6 turns and branches each path carries to the next
        jobs = [replace(job, motion=tool_motion(cell, job.op, spec), mirrored=False)
                if job.key in failed else job for job in jobs]
        unique, keys, solved = _solved(cell, jobs, pool)
    failures = [operation_problem(unique[k].op, r.failure, cell)
                for k, r in zip(keys, solved[1:]) if not r.ok]
    if not solved[0].ok:
        failures.insert(0, operation_problem(None, solved[0].failure, cell))
    if failures:
        raise MotionError(failures)
    ik = dict(zip(keys, solved[1:]))
    slowdown = _scale_replays(cell, unique, ik)
    q_home = solved[0].q[0]
    clock.append(time.perf_counter())
    items = [(unique[k], ik[k]) for k in keys]
    ends = {k: (ik[k].q[0], ik[k].q[-1]) for k in keys} | {(ChangeCanvas,): (q_home, q_home)}
    moves = _moves(jobs, ends, q_home)
    pairs = [(q_a, q_b) for _, q_a, q_b in moves]
    timing_batches = [(_timed_batch, items[i:i + TIMING_BATCH])
                      for i in range(0, len(items), TIMING_BATCH)]
    done = pool.map(_motion_batch, timing_batches + [
        (_planned_transfers, pairs[i:i + TRANSFER_BATCH])
        for i in range(0, len(pairs), TRANSFER_BATCH)],
        "timing and transfers", progress, unit="batch", most=32 // TRANSFER_BATCH)
    cache = dict(zip(keys, itertools.chain.from_iterable(done[:len(timing_batches)])))
    cache[(ChangeCanvas,)] = [Segment(Phase.CANVAS_CHANGE, 0.0, timing.Hold(q_home, 0.0), (),
                                      NO_CONTACT)]
    planned = list(itertools.chain.from_iterable(done[len(timing_batches):]))
    clock.append(time.perf_counter())
    into = {j: tr for (j, _, _), tr in zip(moves, planned)}
    ops: list[TimedOp] = []
    t = 0.0
    for j in range(len(jobs) + 1):
        if j in into:
            ops.append(_transfer(into[j], t, _travel_into(plan, jobs, j)))
            t = ops[-1].t1
        if j < len(jobs):
            segs = tuple(seg.at(t + seg.t0) for seg in cache[jobs[j].key])
            ops.append(TimedOp(jobs[j].op, segs, slowdown=slowdown.get(jobs[j].key, 1.0)))
            t = ops[-1].t1
    methods = Counter(timed.method for timed in ops if isinstance(timed.op, Travel))
    clock.append(time.perf_counter())
    ik_s, timed_s, assembly_s = np.diff(clock)
    stages = (("tool paths and IK", float(ik_s)),
              (f"timing ({len(keys)} paths) and transfers ({len(planned)})", float(timed_s)),
              ("assembly", float(assembly_s)))
    strokes = [job for job in unique.values() if isinstance(job.op, Paint)]
    turns = (f"{TURNED} on {sum(j.mirrored for j in strokes)} of {len(strokes)} strokes (the "
             "same widths, less turning between them: `planner.motion.brush_turns`)",)
    notes = (f"{TRANSFERS} {', '.join(f'{n} {m}' for m, n in sorted(methods.items()))}"
             + _transfer_methods(methods),
             f"transfer planning: {sum(tr.plan_time for tr in planned):.1f} s "
             f"in {len(planned)} transfers, {pool.workers} worker(s)",
             "wall time: " + ", ".join(f"{name} {s:.1f} s" for name, s in stages)
             ) + (turns if cell.tool.brush.kind == "flat" else ())
    return Program(tuple(ops), plan.source, plan.source_sha256, cell.name, notes, stages)


def _transfer_methods(methods) -> str:
    """What the default planner's methods mean, for the note on them (nothing for another
    transfer planner's)."""
    from planner.motion.transfer import METHODS

    if not set(methods) <= set(METHODS):
        return ""
    return (" (`planner.motion.transfer`: a straight joint move where it is free, else a lift "
            "to clear heights, else RRT-Connect; the lift is tried first where the straight "
            "move's brush tip would pass through a cup's, the canvas' or an obstacle's "
            "bounding box)")


def _solved(cell: Cell, jobs: list[_Job], pool) -> tuple[dict, list, list]:
    """The distinct motions of the jobs (key -> first job with it), their keys in order,
    and the IK along home's pose and each of them, collision-checked in `pool`."""
    unique = {}
    for job in jobs:
        if job.motion is not None:
            unique.setdefault(job.key, job)
    keys = list(unique)
    solved, hits = path_ik.solve_paths_beside(
        cell, [home(cell)] + [unique[k].motion.X_BT for k in keys],
        [NO_CONTACT] + [unique[k].motion.contact for k in keys], pool.submit, IK_PARTS)
    return unique, keys, path_ik.with_collisions(solved, [h for f in hits for h in f.result()])


def _scale_replays(cell: Cell, unique: dict, ik: dict) -> dict[tuple, float]:
    """Each timed replay's time scale s (`replay_motion.time_scale`) at the configurations
    IK found for its frames; where s > 1 its job gets the motion with the speed profile
    divided by s."""
    out = {}
    for key, job in unique.items():
        if not isinstance(job.op, (Replay, HandPaint)) or job.op.motion.t is None:
            continue
        j = painted_piece(job.motion)
        q_in, _ = ik[key].at_inputs()
        q = q_in[job.motion.stops[j]:job.motion.stops[j + 1] + 1]
        out[key] = time_scale(cell, job.op.motion, q)
        if out[key] > 1.0:
            unique[key] = replace(job, motion=replay_motion(cell, job.op, out[key]))
    return out


def _moves(jobs: list[_Job], ends: dict, q_home: np.ndarray) -> list[tuple]:
    """The transfers the program needs: (job index it leads into, or len(jobs) for the way
    home; q_a; q_b). `ends`: per motion key, its first and last IK sample, where its timed
    trajectory starts and ends (its spline passes through them; a canvas change: home).
    None where a motion starts where the last one ended (a wipe after its dip)."""
    moves, q = [], q_home
    for j, job in enumerate(jobs):
        q_start, q_end = ends[job.key]
        if np.abs(q_start - q).max() > _SAME_Q:
            moves.append((j, q, q_start))
        q = q_end
    moves.append((len(jobs), q, q_home))
    return moves
