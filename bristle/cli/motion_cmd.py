"""`bristle simulate` and `bristle check`: the timed program, and reachability before a session."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from bristle.cli import CommandError
from bristle.cli.job import add_workers_argument, workers_of


def register(subparsers) -> None:
    sim = subparsers.add_parser(
        "simulate", help="time the painting program: cycle time, chart, animation",
        description="Plan the stroke file, turn the plan into timed robot motion (IK, TOPP-RA, "
                    "transfers) and report the cycle time by phase. Writes DIR/cycle_time.png, "
                    "DIR/animation.html (open it in a browser) and DIR/program_check.txt (the "
                    "dense-sampling check of every limit and contact rule).")
    sim.add_argument("strokes", type=Path, help="stroke file (any format `bristle plan` reads)")
    sim.add_argument("--cell", metavar="FILE", help="cell file (default: the embedded cell)")
    sim.add_argument("--out", type=Path, required=True, metavar="DIR", help="output folder")
    sim.add_argument("--no-animation", action="store_true", help="skip animation.html")
    sim.add_argument("--fps", type=float, default=15.0, help="animation frames per second")
    sim.add_argument("--check-rate", type=float, default=250.0, metavar="HZ",
                     help="dense-check sampling rate (default 250 Hz)")
    add_workers_argument(sim)
    sim.set_defaults(func=_simulate)

    chk = subparsers.add_parser(
        "check", help="is every stroke, dip, wash and dry reachable and collision-free?",
        description="Check every stroke and every dip, wipe, wash and dry: reachable with the "
                    "brush vertical, inside the joint limits, away from the singularities, one "
                    "arm configuration per stroke, collision-free. Lists each failure (stroke "
                    "index, point, reason), suggests where to move the canvas or a cup, and "
                    "exits non-zero when anything fails. --canvas checks the cell alone.")
    chk.add_argument("strokes", type=Path, nargs="?", help="stroke file")
    chk.add_argument("--canvas", action="store_true",
                     help="no strokes: check the whole canvas and the primitives")
    chk.add_argument("--cell", metavar="FILE", help="cell file (default: the embedded cell)")
    chk.add_argument("--out", type=Path, metavar="DIR",
                     help="write DIR/reach_map.png and DIR/check.txt")
    chk.add_argument("--map-step", type=float, default=5.0, metavar="MM",
                     help="reach map grid step (default 5 mm)")
    chk.set_defaults(func=_check)


def _canvas_strokes(cell, step: float):
    """Short strokes on a grid over the canvas (both directions), for `check --canvas`."""
    import numpy as np

    from planner.strokes.stroke import POLYLINE, Stroke
    c = cell.canvas
    r = 0.25 * cell.tool.brush.width
    out = []
    for u in np.linspace(0.0, c.width, max(int(round(c.width / step)), 1) + 1):
        for v in np.linspace(0.0, c.height, max(int(round(c.height / step)), 1) + 1):
            a = np.array([u, v])
            b = np.clip(a + [step / 2, step / 2], 0.0, [c.width, c.height])
            out.append(Stroke(POLYLINE, np.array([a, b if np.any(b != a) else a - step / 2]),
                              np.full(2, r), 0.5, "<canvas grid>", len(out)))
    return out


def _check(args: argparse.Namespace) -> int:
    from common.atomic import write_text
    from cell.cellfile import load_cell
    from cell.scene import build_scene
    from planner.motion.reach_check import check_strokes, reach_map
    from planner.strokes.readers import read_strokes
    from postprocess.pictures.reach_map import reach_map_png

    if (args.strokes is None) == (not args.canvas):
        raise CommandError("give a stroke file, or --canvas to check the cell without strokes")
    cell = load_cell(args.cell)
    size = (cell.canvas.width, cell.canvas.height)
    strokes = _canvas_strokes(cell, 0.025) if args.canvas else read_strokes(args.strokes, size)
    started = time.perf_counter()
    report = check_strokes(strokes, cell, build_scene(cell))
    text = str(report) + f"\n({time.perf_counter() - started:.1f} s)"
    print(text)
    if args.out:
        rmap = reach_map(cell, args.map_step * 1e-3)
        png = reach_map_png(rmap, args.out / "reach_map.png", [] if args.canvas else strokes,
                            report)
        write_text(args.out / "check.txt", text + "\n")
        print(f"wrote {png} and {args.out / 'check.txt'}")
    return 0 if report.ok else 1


def _simulate(args: argparse.Namespace) -> int:
    from common.atomic import write_text
    from cell.cellfile import load_cell
    from cell.scene import build_scene
    from planner.motion.planning import MotionError, plan_motion
    from planner.motion.program_check import check_program
    from postprocess.pictures.cycle_time import breakdown_table, cycle_time_chart

    cell = load_cell(args.cell)
    scene = build_scene(cell)
    started = time.perf_counter()
    plan = plan_stroke_file(args.strokes, cell)
    try:
        program = plan_motion(plan, cell, scene, progress=True, source=str(args.strokes),
                              workers=workers_of(args))
    except MotionError as exc:
        raise CommandError(str(exc)) from None
    planned = time.perf_counter() - started
    print(breakdown_table(program))
    print(f"planned in {planned:.1f} s")
    out = args.out
    chart = cycle_time_chart(program, out / "cycle_time.png",
                             f"{args.strokes.name}: cycle time by phase")
    check = check_program(program, cell, scene, rate=args.check_rate, progress=True)
    write_text(out / "program_check.txt", str(check) + "\n")
    print(check)
    written = [chart, out / "program_check.txt"]
    if not args.no_animation:
        from postprocess.pictures.animation import record_html
        strokes = {i: op.stroke for i, op in enumerate(plan.ops) if type(op).__name__ == "Paint"}
        html = record_html(program, cell, strokes, fps=args.fps, progress=True)
        write_text(out / "animation.html", html)
        written.append(out / "animation.html")
    print("wrote " + ", ".join(map(str, written)))
    return 0 if check.ok else 1


def plan_stroke_file(path: Path, cell, progress: bool = True):
    """The plan of a stroke file by the main job's plan stages (`bristle.cli.job`)."""
    from bristle.cli.job import plan_strokes
    from planner.strokes.readers import read_strokes

    strokes = read_strokes(path, (cell.canvas.width, cell.canvas.height))
    return plan_strokes(strokes, cell, progress=progress)[0]
