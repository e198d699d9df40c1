"""The painting job as library calls: each stage on its own, and `run` for all of them.

    import bristle
    strokes = bristle.read_strokes("examples/house.json")   # the default cell's canvas
    plan = bristle.make_plan(strokes)                        # quantise, order, schedule
    program = bristle.plan_motion(plan)                      # IK, timing, transfers
    result = bristle.post(program, "out/house/rapid")        # RAPID written and verified
    print(program.cycle_time, result.ok)

Every stage takes `cell=None` (the embedded default cell) and `options=JobOptions()`, the
job's settings with their defaults defined once here. `run(strokes, out=DIR)` is what
`bristle plan` does: the stages, the report and the pictures, and success only for a
program that passed its own replay. A run writes nothing it does not own into DIR: a
program from an earlier run is moved to DIR/rapid.previous before anything is written, a
plan-only run leaves no program, and a program that fails verification is moved to
DIR/rapid.rejected. `simulate` and `check` take the same inputs and options.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Future, wait
from dataclasses import dataclass, field
from pathlib import Path

from cell.cellfile import load_cell
from common.errors import UserError
from planner.ordering.precedence import DEFAULT_MARGIN
from planner.strokes.stroke_set import StrokeSet

__all__ = ["JobError", "JobOptions", "JobResult", "Simulation", "check", "load_cell",
           "make_plan", "plan_motion", "post", "read_strokes", "run", "simulate", "verify"]

ORDERS = ("input", "greedy", "optimised")
PICTURE_NICENESS = 10  # plan and simulate: the picture worker below the job (Unix nice)
CHECK_PARTS = 4  # parts of `check`'s IK: the worker checks one's collisions as the next is solved
CONTROLLERS = ("irc5", "omnicore")


class JobError(UserError, ValueError):
    """Options or an output folder the job cannot work with."""


@dataclass(frozen=True)
class JobOptions:
    """How the job plans: the painting order, brush width levels, washes, the precedence
    margin (m), the controller and module size of the RAPID program, whether to go past the
    plan, and the worker processes of the motion stage (None: the cores not already busy,
    `planner.motion.pool.default_workers`; the program is the same for any number)."""

    order: str = "optimised"
    widths: int = 4
    wash_every: int | None = None
    margin: float = DEFAULT_MARGIN
    controller: str = "irc5"
    line_budget: int = 5000
    motion: bool = True
    workers: int | None = None

    def __post_init__(self):
        checks = [(self.order in ORDERS, f"order {self.order!r}: expected one of "
                                         f"{', '.join(ORDERS)}"),
                  (self.widths >= 1, f"widths must be >= 1, got {self.widths}"),
                  (self.wash_every is None or self.wash_every >= 1,
                   f"wash_every must be >= 1, got {self.wash_every}"),
                  (self.margin >= 0, f"margin must be >= 0 m, got {self.margin}"),
                  (self.controller in CONTROLLERS, f"controller {self.controller!r}: expected "
                                                   f"one of {', '.join(CONTROLLERS)}"),
                  (self.line_budget >= 500, f"line_budget must be >= 500, got "
                                            f"{self.line_budget}"),
                  (self.workers is None or self.workers >= 1,
                   f"workers must be >= 1, got {self.workers}")]
        problems = [text for ok, text in checks if not ok]
        if problems:
            raise JobError("; ".join(problems))

    def rapid(self):
        """The RAPID post's options (`postprocess.rapid.writer.RapidOptions`)."""
        from bristle import __version__
        from postprocess.rapid.writer import RapidOptions

        return RapidOptions(controller=self.controller, line_budget=self.line_budget,
                            version=__version__)

    def worker_count(self) -> int:
        from planner.motion.pool import default_workers

        return default_workers() if self.workers is None else self.workers


DEFAULTS = JobOptions()


def _cell(cell):
    return load_cell(None) if cell is None else cell


def read_strokes(path, cell=None, format: str | None = None, fit: str | None = None,
                 **options) -> StrokeSet:
    """The strokes of a stroke file of any format, on the cell's canvas
    (`planner.strokes.readers`; `fit` when the file's canvas differs from the cell's)."""
    from planner.strokes.readers import read_strokes as read

    c = _cell(cell).canvas
    return read(path, (c.width, c.height), format=format, fit=fit, **options)


def _stroke_set(strokes, cell) -> StrokeSet:
    """A stroke file's path or strokes in memory, as a StrokeSet."""
    if isinstance(strokes, StrokeSet):
        return strokes
    if isinstance(strokes, (str, Path)):
        return read_strokes(strokes, cell)
    if isinstance(strokes, Sequence):
        return StrokeSet(tuple(strokes))
    raise TypeError(f"strokes: expected a stroke file's path or a sequence of Stroke, got "
                    f"{type(strokes).__name__}")


def _quantised(strokes: StrokeSet, cell, options: JobOptions):
    from planner.strokes.quantise import quantise

    size = (cell.canvas.width, cell.canvas.height)
    quantised, summary = quantise(strokes, size, cell.greys, n_widths=options.widths)
    return strokes.with_strokes(quantised), summary


def _plan(strokes: StrokeSet, cell, options: JobOptions, progress: bool):
    from planner.ordering.plan import make_plan as plan_of

    return plan_of(strokes, cell, options.order, margin=options.margin,
                   wash_every=options.wash_every, progress=progress, source=strokes.source,
                   source_sha256=strokes.sha256)


def make_plan(strokes, cell=None, options: JobOptions = DEFAULTS, progress: bool = False):
    """The plan (`planner.ordering.plan.Plan`) of strokes (a path, a StrokeSet or Strokes):
    quantised to the cell's greys and brush widths, ordered, scheduled."""
    cell = _cell(cell)
    quantised, _ = _quantised(_stroke_set(strokes, cell), cell, options)
    return _plan(quantised, cell, options, progress)


def plan_motion(plan, cell=None, scene=None, options: JobOptions = DEFAULTS,
                progress: bool = False, pool=None):
    """The timed program (`planner.motion.program.Program`) of a plan; raises
    `planner.motion.planning.MotionError` (a UserError) listing what cannot be done.
    `pool`: the job's workers (`motion_pool`), else the options' number are started."""
    from planner.motion.planning import plan_motion as timed

    return timed(plan, _cell(cell), scene, progress=progress, workers=options.worker_count(),
                 pool=pool)


def motion_pool(plan, cell, scene, options: JobOptions = DEFAULTS, strokes: int | None = None):
    """The worker processes (`planner.motion.pool.MotionPool`, a context manager) that plan
    the motion of `plan`, then verify its program or check it densely: started once for
    the job, they build their scenes while the motion stage makes the tool paths. With
    `strokes` (a count) in place of a plan (None), sized for that many strokes
    (`planner.motion.planning.stroke_items`), to start before the strokes are ordered:
    they build their scenes meanwhile."""
    from planner.motion.planning import pool_items, stroke_items
    from planner.motion.pool import MotionPool
    from planner.motion.transfer import plan_transfer

    items = pool_items(plan) if strokes is None else stroke_items(strokes)
    return MotionPool(cell, scene, plan_transfer, options.worker_count(), items)


def post(program, out_dir, cell=None, scene=None, options: JobOptions = DEFAULTS,
         verify: bool = True, progress: bool = False, pool=None):
    """Write the program as RAPID into `out_dir` and verify what was written
    (`postprocess.rapid.post.PostResult`; `ok` False when the replay found problems), with
    the job's `pool` (`motion_pool`) where given."""
    from postprocess.rapid.post import post_program

    return post_program(program, _cell(cell), out_dir, options.rapid(), scene=scene,
                        verify=verify, progress=progress, workers=options.worker_count(),
                        pool=pool)


def verify(path, cell=None, scene=None, restarts: bool = True, progress: bool = False,
           options: JobOptions = DEFAULTS):
    """Read a RAPID program back and replay it through the cell model
    (`postprocess.verify.replay.VerifyReport`)."""
    from postprocess.verify.replay import verify_program

    return verify_program(path, _cell(cell), scene, resume=restarts, progress=progress,
                          workers=options.worker_count())


@dataclass(frozen=True, eq=False)
class JobResult:
    """What `run` did: the plan, the program (None for a plan-only run), its post and
    verification, the report (also written to DIR/report.txt) and the files written."""

    strokes: StrokeSet
    plan: object
    program: object | None
    posted: object | None
    report: str
    written: tuple[Path, ...] = field(default_factory=tuple)

    @property
    def ok(self) -> bool:
        return self.posted is None or self.posted.ok


def clear_previous(out: Path) -> list[str]:
    """Move a program of an earlier run out of the way before anything is written."""
    if out.exists() and not out.is_dir():
        raise JobError(f"{out}: exists and is not a folder")
    notes = []
    rapid, previous, rejected = out / "rapid", out / "rapid.previous", out / "rapid.rejected"
    if rejected.exists():
        shutil.rmtree(rejected)
        notes.append(f"removed {rejected}, the rejected program of an earlier run")
    if rapid.exists():
        shutil.rmtree(previous, ignore_errors=True)
        rapid.rename(previous)
        notes.append(f"moved the program of an earlier run from {rapid} to {previous}: it does "
                     f"not belong to this plan")
    return notes


def run(strokes, out=None, cell=None, options: JobOptions = DEFAULTS, scene=None,
        progress: bool = False, hand=None, target=None) -> JobResult:
    """The whole job (see the module notes): strokes (a path, a StrokeSet or Strokes) to a
    verified RAPID program, with report and pictures in `out` (None: nothing is kept, the
    program is posted and verified in a temporary folder). `hand`
    (`planner.ordering.hand_plan.Hand`): paint every stroke with the artist's motions
    (`bristle.hand`); `target`: the picture the strokes were rendered from (grey, 0..1), the
    reference of the hand's fidelity figures (default: the strokes as given)."""
    from common.atomic import write_text
    from planner.motion.cycle_bound import bound_text
    from planner.motion.planning import TRANSFERS, TURNED
    from postprocess.pictures.cycle_time import Timeline, breakdown_table, cycle_time_chart

    clock = _Stopwatch()
    cell = _cell(cell)
    strokes = _stroke_set(strokes, cell)
    out = None if out is None else Path(out)
    notes = clear_previous(out) if out is not None else []
    with contextlib.ExitStack() as stack:  # closed: the workers stop, the pictures finish
        submit = stack.enter_context(_beside(out is not None and options.motion,
                                             PICTURE_NICENESS))
        pool = None
        if scene is None and (options.motion or hand is not None):
            from cell.scene import build_scene
            scene = build_scene(cell)
        if options.motion:  # its workers start while the strokes are ordered
            pool = stack.enter_context(motion_pool(None, cell, scene, options, len(strokes)))
        quantised, q_summary = _quantised(strokes, cell, options)
        plan = _plan(quantised, cell, options, progress)
        clock.lap("scene, read and ordered")
        name = strokes.source or "strokes in memory"
        report = [f"bristle: {name} ({len(strokes)} strokes, cell {cell.source})", *notes, "",
                  str(q_summary), "", plan.summary.table()]
        written: list[Path] = []
        if out is not None:
            from planner.ordering.plan_file import write_plan

            write_plan(out / "plan.json", plan)
            pictures = submit(_plan_pictures, out, strokes, plan)  # beside motion and verify
            written += [out / "plan.json", out / "preview.png", out / "order.png"]
            clock.lap("plan file")
        program = posted = None
        to_paint = plan
        if hand is not None:
            from bristle.hand import hand_plan

            to_paint, lines = hand_plan(plan, hand, cell, scene)
            report += ["", *lines]
            clock.lap("the artist's hand")
        if options.motion:
            program = plan_motion(to_paint, cell, scene, options, progress, pool)
            clock.lap("motion", program.stage_seconds)
            if out is not None:
                chart = submit(cycle_time_chart, Timeline.of(program), out / "cycle_time.png",
                               f"{Path(name).name}: cycle time by phase")
                written.append(out / "cycle_time.png")
            report += ["", "predicted cycle time by phase:", breakdown_table(program),
                       bound_text(program, cell),
                       *(n for n in program.notes if n.startswith((TRANSFERS, TURNED)))]
            clock.lap("cycle bounds")
            posted = post_verified(program, out, cell, scene, options, report, written,
                                   progress, pool)
            clock.lap("RAPID written", seconds=posted.write_seconds)
            clock.lap("verification", posted.report.stage_seconds)
            if out is not None:
                chart.result()
        if hand is not None:
            from bristle.hand import hand_figures

            report += ["", *hand_figures(strokes, plan, to_paint, program, cell, target, out,
                                         written)]
        if out is not None:
            pictures.result()
    report += ["", clock.table(), f"\ntotal time {clock.total():.1f} s"]
    text = "\n".join(report) + "\n"
    if out is not None:
        write_text(out / "report.txt", text)
        written.append(out / "report.txt")
    return JobResult(strokes, plan, program, posted, text, tuple(written))


class _Stopwatch:
    """A job's stages and their wall seconds, for its report: where the time went."""

    def __init__(self):
        self.start = self.last = time.perf_counter()
        self.laps: list[tuple[str, float, tuple]] = []  # (stage, s, its parts (name, s))

    def lap(self, stage: str, parts: tuple = (), seconds: float | None = None) -> None:
        """The time since the last lap (or the `seconds` of it that `stage` took)."""
        took = time.perf_counter() - self.last if seconds is None else seconds
        self.laps.append((stage, took, tuple(parts)))
        self.last += took

    def total(self) -> float:
        return time.perf_counter() - self.start

    def table(self) -> str:
        rest = self.total() - sum(s for _, s, _ in self.laps)
        rows = [*self.laps, ("the rest: pictures, report", rest, ())]
        return "\n".join(["time by stage (s):"] + [
            f"  {stage:<28}{s:>7.1f}" + ("  " + ", ".join(f"{n} {t:.1f}" for n, t in parts)
                                         if parts else "") for stage, s, parts in rows])


def post_verified(program, out: Path | None, cell, scene, options: JobOptions, report: list[str],
                  written: list[Path], progress: bool = False, pool=None):
    """Post and verify a program into out/rapid (a scratch folder when out is None), adding
    the verification to `report`; a program that fails it is moved to out/rapid.rejected.
    The post's result (`postprocess.rapid.post.PostResult`)."""
    from postprocess.verify.phase_times import phase_table, phase_times

    with tempfile.TemporaryDirectory() as scratch:
        rapid = out / "rapid" if out is not None else Path(scratch) / "rapid"
        posted = post(program, rapid, cell, scene, options, progress=progress, pool=pool)
    report += ["", "verification of the program as written:", posted.report.summary()]
    rows = phase_times(program, posted.report.moves)
    if rows:
        report += ["", "cycle time by phase, planned and as written (s):", phase_table(rows)]
    if out is not None:
        if posted.ok:
            written.append(posted.paths[0])
        else:
            rapid.rename(out / "rapid.rejected")
    if not posted.ok:
        where = f"moved to {out / 'rapid.rejected'}; " if out is not None else ""
        report.append(f"\nTHE PROGRAM FAILED VERIFICATION: {where}do not load it.")
    elif out is not None:
        report += ["", f"RAPID program: {posted.paths[0]} ({len(posted.paths) - 1} "
                       f"module(s), {posted.lines} lines); load it on the controller."]
    return posted


@dataclass(frozen=True, eq=False)
class Simulation:
    """What `simulate` found: the plan, the timed program, the dense check of every limit
    and contact rule (`planner.motion.program_check.ProgramCheck`), the files written."""

    plan: object
    program: object
    check: object
    written: tuple[Path, ...]

    @property
    def ok(self) -> bool:
        return self.check.ok


def simulate(strokes, out=None, cell=None, options: JobOptions = DEFAULTS, scene=None,
             check_rate: float = 250.0, animation: bool = True, fps: float = 15.0,
             progress: bool = False) -> Simulation:
    """Plan and time strokes, check the timed program densely at `check_rate` Hz; in `out`
    the cycle-time chart, the check's report and (unless animation is False) an HTML
    animation of the robot painting."""
    from common.atomic import write_text
    from planner.motion.program_check import check_program
    from postprocess.pictures.cycle_time import Timeline, cycle_time_chart

    cell = _cell(cell)
    strokes = _stroke_set(strokes, cell)
    if scene is None:
        from cell.scene import build_scene
        scene = build_scene(cell)
    written = []
    with (motion_pool(None, cell, scene, options, len(strokes)) as pool,
          _beside(out is not None, PICTURE_NICENESS) as submit):
        plan = make_plan(strokes, cell, options, progress)  # while the workers start
        if out is not None:
            submit(_load_pyplot)  # during the motion stage, ahead of the chart
        program = plan_motion(plan, cell, scene, options, progress, pool)
        if out is not None:
            out = Path(out)
            name = Path(strokes.source).name if strokes.source else "strokes"
            chart = submit(cycle_time_chart, Timeline.of(program), out / "cycle_time.png",
                           f"{name}: cycle time by phase")
            written.append(out / "cycle_time.png")
        result = check_program(program, cell, scene, rate=check_rate, progress=progress,
                               workers=options.worker_count(), pool=pool)
    if out is not None:
        chart.result()
        write_text(out / "program_check.txt", str(result) + "\n")
        written.append(out / "program_check.txt")
        if animation:
            from postprocess.pictures.animation import record_html

            write_text(out / "animation.html",
                       record_html(program, cell, fps=fps, progress=progress))
            written.append(out / "animation.html")
    return Simulation(plan, program, result, tuple(written))


def check(strokes=None, out=None, cell=None, scene=None, map_step: float = 0.005):
    """Can the arm paint every stroke and do every dip, wipe, wash and dry
    (`planner.motion.reach_check.CheckReport`)? strokes None: the cell alone, on a grid of
    short strokes over the canvas. In `out`, the reach map and the report. The collisions
    are checked in `scene` where given (here; a worker still builds its own, unused).

    For enough strokes (or a picture to draw) and a second core, a worker process builds
    its scene while this one splits the strokes into passes, then shares the tool motions
    with it; this process solves the IK a part at a time and the worker checks each part's
    collisions while this one solves the next (then makes the reach map while the worker
    loads matplotlib to draw it). So this process never loads Drake (about 0.4 s) or
    matplotlib."""
    from cell.scene import build_scene
    from common.atomic import write_text
    from planner.motion import path_ik
    from planner.motion.planning import stroke_items
    from planner.motion.pool import (MIN_ITEMS_PER_WORKER, MotionPool, done_future, pool_size,
                                     usable_cores)
    from planner.motion.reach_check import (canvas_strokes, check_ops, check_report,
                                            prepare_job, reach_map, tool_motions)
    from postprocess.pictures.reach_map import reach_map_png

    cell = _cell(cell)
    given = strokes is not None
    strokes = _stroke_set(strokes, cell) if given else canvas_strokes(cell, 0.025)
    # the reach map's picture is worth a worker by itself (matplotlib and the drawing, ~1 s)
    items = stroke_items(len(strokes)) + (2 * MIN_ITEMS_PER_WORKER if out is not None else 0)
    workers = pool_size(min(2, usable_cores()), items)
    here = scene if scene is not None or workers > 1 else build_scene(cell)
    with MotionPool(cell, here, None, workers, items) as pool:
        ops = check_ops(strokes, cell)
        motions = tool_motions(cell, ops, pool=pool)
        if here is None:
            pool.submit(prepare_job)  # while this process solves the first part
        solved, hits = path_ik.solve_paths_beside(
            cell, [m.X_BT for m in motions], [m.contact for m in motions],
            pool.submit if here is None else lambda fn, *a: done_future(fn({"scene": here}, *a)),
            CHECK_PARTS)
        if out is not None:
            pool.submit(_plain, _load_pyplot)  # in the worker, after its collision checks
        rmap = reach_map(cell, map_step) if out is not None else None
        solved = path_ik.with_collisions(solved, [h for f in hits for h in f.result()])
        report = check_report(len(strokes), ops, motions, solved, cell)
        if out is not None:
            out = Path(out)
            picture = pool.submit(_plain, reach_map_png, rmap, out / "reach_map.png",
                                  list(strokes) if given else [], report)
            write_text(out / "check.txt", str(report) + "\n")
            picture.result()
    return report


@contextlib.contextmanager
def _beside(wanted: bool, niceness: int) -> Iterator[Callable[..., Future]]:
    """`submit(fn, *args)` for the job's pictures, drawn beside its own work: where wanted
    and a second core is usable, in a spawned worker (`niceness` below this process: a
    worker whose pictures nobody waits for draws in the time the job leaves a core idle);
    else here, at once. The worker starts at its first job and runs them in order
    (`_load_pyplot` first loads matplotlib ahead of the pictures). Everything submitted is
    finished on leaving, even when the job fails."""
    from planner.motion.pool import spawned_workers, usable_cores

    if not wanted or usable_cores() < 2:
        yield _here
        return
    submitted: list[Future] = []
    with spawned_workers(1, _start_picture_worker, (niceness,)) as worker:
        def submit(fn, *args) -> Future:
            submitted.append(worker.submit(fn, *args))
            return submitted[-1]

        try:
            yield submit
        finally:
            wait(submitted)


def _start_picture_worker(niceness: int) -> None:
    """The worker's priority lowered."""
    if niceness and hasattr(os, "nice"):
        os.nice(niceness)


def _plain(state: dict, fn: Callable, *args):
    """fn(*args) as a `planner.motion.pool.MotionPool` job (which is given the state)."""
    return fn(*args)


def _load_pyplot() -> None:
    """matplotlib loaded (about 0.4 s), ahead of a picture to come."""
    from common.plotting import pyplot

    pyplot()


def _here(fn, *args) -> Future:
    """fn(*args) called now, as a finished future (the worker's `submit`, in this process)."""
    from planner.motion.pool import done_future

    return done_future(fn(*args))


def _plan_pictures(out: Path, strokes, plan) -> None:
    """The plan's preview and order of work, in `out`."""
    from postprocess.pictures.preview import write_order_plot, write_preview

    write_preview(out / "preview.png", strokes, plan)
    write_order_plot(out / "order.png", plan)
