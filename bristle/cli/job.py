"""The main job, shared by `bristle plan` and `bristle paint`: strokes -> verified RAPID.

Stages, each a library call: quantise (`planner.strokes.quantise`), plan (`planner.ordering.plan`), timed
motion (`planner.motion.planning`), RAPID post + read-back verification (`postprocess.rapid.post`).
Success is reported only for a program that passed its own replay; a program that fails
verification is moved to `rapid.rejected/` beside the report, never left where a user
would load it.
"""

from __future__ import annotations

import shutil
import time
from dataclasses import dataclass
from pathlib import Path

from bristle.cli import CommandError


@dataclass(frozen=True)
class JobOptions:
    order: str = "optimised"
    widths: int = 4
    wash_every: int | None = None
    margin: float = 5e-4  # precedence margin, m
    controller: str = "irc5"
    line_budget: int = 5000
    motion: bool = True  # False: stop after the plan (no motion, no RAPID)
    workers: int = 1  # processes of the motion stage (planner.motion.pool)


def add_job_arguments(p) -> None:
    """The options of the main job, for every command that runs it."""
    p.add_argument("--cell", type=Path, help="cell file (default: the embedded default cell)")
    p.add_argument("--order", choices=["input", "greedy", "optimised"], default="optimised",
                   help="painting order (default optimised; input keeps the file's order)")
    p.add_argument("--widths", type=int, default=4, help="brush width levels (default 4)")
    p.add_argument("--wash-every", type=int, metavar="N",
                   help="also wash and dry after every N dips of one grey")
    p.add_argument("--margin-mm", type=float, default=0.5,
                   help="strokes closer than this count as overlapping (default 0.5 mm)")
    p.add_argument("--controller", choices=["irc5", "omnicore"], default="irc5",
                   help="irc5: .mod + .pgf (ISO-8859-1); omnicore: .modx (UTF-8)")
    p.add_argument("--lines-per-module", type=int, default=5000, metavar="N",
                   help="split the RAPID program into modules of at most N lines")
    p.add_argument("--plan-only", action="store_true",
                   help="stop after the plan: no motion, no RAPID program")
    add_workers_argument(p)


def add_workers_argument(p) -> None:
    p.add_argument("--workers", type=int, metavar="N",
                   help="processes that time the paths and plan the transfers (default: the "
                        "cores this process may use that are not busy, at most 8; small "
                        "jobs use one)")


def workers_of(args) -> int:
    """The --workers value, checked; the machine's default when not given."""
    from planner.motion.pool import default_workers

    if args.workers is None:
        return default_workers()
    if args.workers < 1:
        raise CommandError(f"--workers must be >= 1, got {args.workers}")
    return args.workers


def job_options(args) -> JobOptions:
    if args.widths < 1 or (args.wash_every is not None and args.wash_every < 1):
        raise CommandError("--widths and --wash-every must be >= 1")
    if not args.margin_mm >= 0:
        raise CommandError(f"--margin-mm must be >= 0, got {args.margin_mm}")
    if args.lines_per_module < 500:
        raise CommandError(f"--lines-per-module must be >= 500, got {args.lines_per_module}")
    return JobOptions(order=args.order, widths=args.widths, wash_every=args.wash_every,
                      margin=args.margin_mm * 1e-3, controller=args.controller,
                      line_budget=args.lines_per_module, motion=not args.plan_only,
                      workers=workers_of(args))


def plan_strokes(strokes, cell, options: JobOptions = JobOptions(), progress: bool = True):
    """The plan stages: quantise to the cell's greys and brush widths, order, schedule.
    Returns (plan, quantisation summary)."""
    from planner.ordering.plan import make_plan
    from planner.strokes.quantise import quantise

    size = (cell.canvas.width, cell.canvas.height)
    quantised, q_summary = quantise(strokes, size, cell.greys, n_widths=options.widths)
    plan = make_plan(quantised, cell, options.order, margin=options.margin,
                     wash_every=options.wash_every, progress=progress)
    return plan, q_summary


def run_job(strokes, source: Path, cell, out: Path, options: JobOptions) -> int:
    """Plan, time, post and verify `strokes` (read from `source`) in `cell`; write the
    plan, pictures, RAPID program and report into `out`. Returns the exit status."""
    from common.atomic import write_text
    from planner.ordering.plan_file import write_plan
    from postprocess.pictures.preview import write_order_plot, write_preview

    if out.exists() and not out.is_dir():
        raise CommandError(f"--out {out}: exists and is not a folder")
    started = time.perf_counter()
    plan, q_summary = plan_strokes(strokes, cell, options)
    report = [f"bristle: {source} ({len(strokes)} strokes, cell {cell.source})", "",
              str(q_summary), "", plan.summary.table()]
    write_plan(out / "plan.json", plan)
    write_preview(out / "preview.png", strokes, plan)
    write_order_plot(out / "order.png", plan)
    written = [out / "plan.json", out / "preview.png", out / "order.png"]
    status = 0
    if options.motion:
        status = _motion_and_rapid(plan, source, cell, out, options, report, written)
    report.append(f"\ntotal time {time.perf_counter() - started:.1f} s")
    text = "\n".join(report) + "\n"
    write_text(out / "report.txt", text)
    print(text, end="")
    print("wrote " + ", ".join(str(p) for p in written + [out / "report.txt"]))
    return status


def _motion_and_rapid(plan, source: Path, cell, out: Path, options: JobOptions,
                      report: list[str], written: list[Path]) -> int:
    from cell.scene import build_scene
    from planner.motion.planning import MotionError, plan_motion
    from postprocess.rapid.post import post_program
    from postprocess.rapid.writer import RapidOptions
    from postprocess.pictures.cycle_time import breakdown_table, cycle_time_chart

    scene = build_scene(cell)
    try:
        program = plan_motion(plan, cell, scene, progress=True, source=str(source),
                              workers=options.workers)
    except MotionError as exc:
        raise CommandError(f"{source}: the plan cannot be executed in this cell:\n{exc}\n"
                           f"(run `bristle check {source}` for a reach map and suggestions)")
    report += ["", "predicted cycle time by phase:", breakdown_table(program)]
    written.append(cycle_time_chart(program, out / "cycle_time.png",
                                    f"{source.name}: cycle time by phase"))
    rapid_dir = out / "rapid"
    rejected = out / "rapid.rejected"
    shutil.rmtree(rejected, ignore_errors=True)
    result = post_program(program, cell, rapid_dir,
                          RapidOptions(controller=options.controller,
                                       line_budget=options.line_budget),
                          scene=scene, progress=True)
    report += ["", "verification of the program as written:", result.report.summary()]
    if not result.ok:
        shutil.rmtree(rejected, ignore_errors=True)
        rapid_dir.rename(rejected)
        report.append(f"\nTHE PROGRAM FAILED VERIFICATION: moved to {rejected}; do not load it.")
        return 1
    report += ["", f"RAPID program: {result.paths[0]} ({len(result.paths) - 1} module(s), "
                   f"{result.lines} lines); load it on the controller."]
    written.append(result.paths[0])
    return 0
