"""The timed program: every operation of a plan as robot motion, end to end.

`plan_motion(plan, cell)` turns the plan's operations into one timeline:

1. each stroke becomes a `ToolMotion` (approach: hover -> touch-down, at travel speed down
   to the cell's slow_height and approach speed from there; painting: touch-down ->
   lift-off; approach: lift-off -> hover, mirrored), each dip, wipe, wash and dry the
   primitive of `planner.motion.primitives` (built once per cup and reused: they are the same
   motion each time);
2. IK along all of them in one batch (`planner.motion.path_ik`), every sample collision-checked
   with its contact set; any failure stops here with the list (stroke, point, reason);
3. each motion is timed by one TOPP-RA solve (`planner.motion.timing`) and cut into segments at
   its stops (fine points), dwells as `Hold` segments;
4. consecutive motions are joined by transfers (`planner.motion.transfer.plan_transfer`, or the
   `transfer` callable given), from and back to `home`: the brush over the canvas centre
   at travel height; none where a motion starts exactly where the last one ended (a wipe
   after its dip).

Steps 3 and 4 run in worker processes when asked (`planner.motion.pool`): each path and
each transfer is planned on its own, so the result does not depend on how many.

Targets (for the RAPID post): every tool-path pose as a linear move at its piece's speed,
`fine` at the stops (touch-down, lift-off, the slow-height and hover points, the
primitives' corners), a zone of `ZONE` (at most half the distance to the neighbouring
targets) inside a stroke; stroke targets are stated in the canvas work object, primitive
targets in the base frame.
"""

from __future__ import annotations

import hashlib
import time
from collections import Counter
from dataclasses import dataclass

import numpy as np

from cell.layout import Cell
from planner.motion import path_ik, primitives as prim, timing
from planner.motion.primitives import ToolMotion
from planner.motion.program import Program, Segment, Target
from planner.motion.toolpath import APPROACH, RETRACT, stroke_toolpath

ZONE = 0.001  # m, blend radius of the targets inside a stroke
_SAME_Q = 1e-9  # rad: consecutive motions this close need no transfer between them


class MotionError(RuntimeError):
    """Some operation cannot be executed; `failures` lists (op index, stroke index, text)."""

    def __init__(self, failures: list[tuple[int, int, str]]):
        self.failures = failures
        lines = [f"  op {op}" + (f" (stroke {s})" if s >= 0 else "") + f": {text}"
                 for op, s, text in failures[:20]]
        more = f"\n  ... and {len(failures) - 20} more" if len(failures) > 20 else ""
        super().__init__(f"{len(failures)} operation(s) cannot be executed (run `bristle "
                         "check` for the full list and a map):\n" + "\n".join(lines) + more)


@dataclass(frozen=True)
class _Job:
    """One operation's motion, with where it came from."""

    op_index: int
    stroke_index: int
    motion: ToolMotion
    canvas_frame: bool
    key: str  # equal keys: the same motion (IK and timing done once)


def stroke_motion(cell: Cell, stroke, stroke_index: int = -1, toolpath=None) -> ToolMotion:
    """A stroke's tool path (`toolpath`, else made here) as a motion: approach, painting,
    lift-off (see the module notes). With the cell's `slow_height` below its approach
    height, the approach stops that high over the touch-down point and only the rest runs
    at approach speed (the lift likewise): the brush meets and leaves the paint slowly but
    does not crawl through the air above it."""
    tp = toolpath if toolpath is not None else stroke_toolpath(stroke, cell,
                                                                stroke_index=stroke_index)
    X_CT = tp.X_CT()
    m = cell.motion
    first = int(np.argmax(tp.phase != APPROACH))
    last = len(X_CT) - 1 - int(np.argmax(tp.phase[::-1] != RETRACT))
    stops = [0, first, last, len(X_CT) - 1]
    kinds = ["approach", "painting", "approach"]
    speeds = [m.approach_speed, m.paint_speed, m.approach_speed]
    if m.slow_height is not None and m.slow_height < m.approach_height - 1e-9:
        down, up = X_CT[0].copy(), X_CT[-1].copy()
        down[2, 3] = up[2, 3] = m.slow_height
        X_CT = np.concatenate([X_CT[:1], down[None], X_CT[1:-1], up[None], X_CT[-1:]])
        stops = [0, 1, first + 1, last + 1, len(X_CT) - 2, len(X_CT) - 1]
        kinds = ["approach"] * 2 + ["painting"] + ["approach"] * 2
        speeds = [m.travel_speed] + speeds + [m.travel_speed]
    return ToolMotion(cell.canvas.X_BC @ X_CT, tuple(stops), tuple(kinds), tuple(speeds),
                      (0.0,) * len(stops), "paint", f"stroke {tp.stroke_index}")


def home(cell: Cell) -> np.ndarray:
    """TCP pose where the program starts and ends: over the canvas centre at travel height."""
    c = cell.canvas
    p = c.X_BC @ [c.width / 2, c.height / 2, cell.motion.travel_height, 1.0]
    return prim.tool_down(p[:3], 0.0)


def _jobs(plan, cell: Cell, spec: prim.PrimitiveSpec) -> list[_Job]:
    """The plan's operations that move the brush along a tool path (not travel)."""
    jobs = []
    cups = {c.name: c for c in cell.cups}
    for i, op in enumerate(plan.ops):
        kind = type(op).__name__
        if kind == "Paint":
            motion = stroke_motion(cell, op.stroke, op.stroke.index, getattr(op, "toolpath", None))
            jobs.append(_Job(i, op.stroke.index, motion, True, f"paint:{i}"))
        elif kind in ("Dip", "Wipe"):
            cup = cups[_cup_name(op)]
            make = prim.dip if kind == "Dip" else prim.wipe
            jobs.append(_Job(i, -1, make(cell, cup, spec), False, f"{kind}:{cup.name}"))
        elif kind in ("Wash", "Dry"):
            make = prim.wash if kind == "Wash" else prim.dry
            jobs.append(_Job(i, -1, make(cell, spec), False, kind))
        elif kind != "Travel":
            raise TypeError(f"plan op {i}: unknown operation {kind}")
    return jobs


def _cup_name(op) -> str:
    cup = op.cup
    return cup if isinstance(cup, str) else cup.name


def _targets(motion: ToolMotion, q: np.ndarray, canvas_frame: bool) -> list[tuple[Target, ...]]:
    """Per piece, the targets after its start pose (the previous piece's end)."""
    X = motion.X_BT
    gaps = np.linalg.norm(np.diff(X[:, :3, 3], axis=0), axis=1)
    room = 0.5 * np.minimum(np.append(gaps, np.inf), np.insert(gaps, 0, np.inf))
    out = []
    for j, (a, b) in enumerate(zip(motion.stops[:-1], motion.stops[1:])):
        out.append(tuple(
            Target(X[k].copy(), q[k].copy(), "L", motion.speeds[j],
                   None if k == b else float(min(ZONE, room[k])), in_canvas_frame=canvas_frame)
            for k in range(a + 1, b + 1)))
    return out


def _segments(cell: Cell, job: _Job, ik: path_ik.PathIK) -> list[Segment]:
    """The motion's segments with t0 = 0 from its own start (shifted by the caller)."""
    m = job.motion
    stops = [int(np.flatnonzero(ik.source == s)[0]) for s in m.stops]
    pieces = [timing.Piece(ik.q[a:b + 1], v) for a, b, v in zip(stops[:-1], stops[1:], m.speeds)]
    timed = timing.time_pieces(cell.arm, cell.tool.X_FT, pieces, label=m.label)
    q_in, X_in = ik.at_inputs()
    targets = _targets(ToolMotion(X_in, m.stops, m.kinds, m.speeds, m.dwells, m.contact), q_in,
                       job.canvas_frame)
    segs, t = [], 0.0
    for j in range(len(pieces) + 1):
        if m.dwells[j] > 0:
            segs.append(Segment(m.kinds[min(j, len(pieces) - 1)], t,
                                timing.Hold(ik.q[stops[j]].copy(), m.dwells[j]), (),
                                m.contact, job.op_index, job.stroke_index, m.label))
            t += m.dwells[j]
        if j < len(pieces):
            w = timed.window(j)
            segs.append(Segment(m.kinds[j], t, w, targets[j], m.contact, job.op_index,
                                job.stroke_index, m.label))
            t += w.duration
    return segs


def _placed(seg: Segment, t0: float, job: _Job) -> Segment:
    """A (possibly cached, shared) segment at its place in the program, for this job."""
    return Segment(seg.kind, t0, seg.trajectory, seg.targets, seg.contact, job.op_index,
                   job.stroke_index, seg.label)


def _timed_segments(state: dict, job: _Job, ik: path_ik.PathIK) -> list[Segment]:
    return _segments(state["cell"], job, ik)


def _planned_transfer(state: dict, q_a: np.ndarray, q_b: np.ndarray):
    return state["transfer"](state["scene"], q_a, q_b)


def _transfer_segment(tr, t0: float, op_index: int) -> Segment:
    """A transfer between two motions; they start and end with the brush in free space
    (hover points, above the cups), so the whole transfer runs under contact set none."""
    return Segment("travel", t0, tr.trajectory, tuple(tr.targets), "none", op_index, -1,
                   getattr(tr, "method", ""))


def _travel_ops(plan, jobs: list[_Job]) -> list[int]:
    """For each job, the op index its incoming transfer realises: the plan's Travel op just
    before it if there is one, else the job's own op."""
    kinds = [type(op).__name__ for op in plan.ops]
    return [job.op_index - 1 if job.op_index > 0 and kinds[job.op_index - 1] == "Travel"
            else job.op_index for job in jobs]


def plan_motion(plan, cell: Cell, scene=None, progress: bool = True, transfer=None,
                spec: prim.PrimitiveSpec = prim.DEFAULT_SPEC, source: str = "",
                workers: int = 1) -> Program:
    """The timed program of a plan (see the module notes). Raises MotionError listing every
    operation that cannot be executed, `timing.TimingError` if TOPP-RA fails.

    `workers` > 1 times the paths and plans the transfers in that many processes
    (`planner.motion.pool`; `transfer` must then pickle, as module-level functions do);
    the program is the same whatever the number."""
    from planner.motion.pool import MotionPool

    if scene is None:
        from cell.scene import build_scene
        scene = build_scene(cell)
    if transfer is None:
        from planner.motion.transfer import plan_transfer as transfer
    jobs = _jobs(plan, cell, spec)
    unique = {}
    for job in jobs:
        unique.setdefault(job.key, job)
    keys = list(unique)
    home_X = home(cell)
    clock = [time.perf_counter()]
    solved = path_ik.solve_paths(cell, [home_X] + [unique[k].motion.X_BT for k in keys],
                                 scene, ["none"] + [unique[k].motion.contact for k in keys])
    failures = [(unique[k].op_index, unique[k].stroke_index, str(r.failure))
                for k, r in zip(keys, solved[1:]) if not r.ok]
    if not solved[0].ok:
        failures.insert(0, (-1, -1, f"home pose: {solved[0].failure}"))
    if failures:
        raise MotionError(failures)
    ik = dict(zip(keys, solved[1:]))
    q_home = solved[0].q[0]
    clock.append(time.perf_counter())
    with MotionPool(cell, scene, transfer, workers, len(keys) + len(jobs)) as pool:
        cache = dict(zip(keys, pool.map(_timed_segments, [(unique[k], ik[k]) for k in keys],
                                        "timing", progress)))
        clock.append(time.perf_counter())
        moves = _moves(jobs, cache, q_home)
        planned = pool.map(_planned_transfer, [(q_a, q_b) for _, q_a, q_b in moves],
                           "transfers", progress)
        clock.append(time.perf_counter())
    into = {j: tr for (j, _, _), tr in zip(moves, planned)}
    travel = _travel_ops(plan, jobs) + [len(plan.ops)]
    segments: list[Segment] = []
    t = 0.0
    for j in range(len(jobs) + 1):
        if j in into:
            segments.append(_transfer_segment(into[j], t, travel[j]))
            t = segments[-1].t1
        if j < len(jobs):
            for seg in cache[jobs[j].key]:
                segments.append(_placed(seg, t + seg.t0, jobs[j]))
            t = segments[-1].t1
    sha = hashlib.sha256(open(source, "rb").read()).hexdigest() if source else ""
    methods = Counter(s.label for s in segments if s.kind == "travel")
    clock.append(time.perf_counter())
    ik_s, timing_s, transfer_s, assembly_s = np.diff(clock)
    notes = (f"transfers: {', '.join(f'{n} {m}' for m, n in sorted(methods.items()))}",
             f"transfer planning: {sum(getattr(tr, 'plan_time', 0.0) for tr in planned):.1f} s "
             f"in {len(planned)} transfers, {pool.workers} worker(s)",
             f"wall time: IK {ik_s:.1f} s, timing {timing_s:.1f} s ({len(keys)} paths; with the "
             f"workers' start), transfers {transfer_s:.1f} s, assembly {assembly_s:.1f} s")
    return Program(tuple(segments), source, sha, cell.name, notes)


def _moves(jobs: list[_Job], cache: dict, q_home: np.ndarray) -> list[tuple]:
    """The transfers the program needs: (job index it leads into, or len(jobs) for the way
    home; q_a; q_b). None where a motion starts where the last one ended (a wipe after its
    dip)."""
    moves, q = [], q_home
    for j, job in enumerate(jobs):
        local = cache[job.key]
        q_start = local[0].trajectory.eval(np.zeros(1))[0][0]
        if np.abs(q_start - q).max() > _SAME_Q:
            moves.append((j, q, q_start))
        q = local[-1].trajectory.eval(np.array([local[-1].duration]))[0][0]
    moves.append((len(jobs), q, q_home))
    return moves
