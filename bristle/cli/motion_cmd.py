"""`bristle simulate` and `bristle check`: the timed program, and reachability before a session."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from bristle.cli import CommandError
from bristle.cli.job_options import add_job_arguments, add_stroke_arguments, job_options


def register(subparsers) -> None:
    sim = subparsers.add_parser(
        "simulate", help="time the painting program: cycle time, chart, animation",
        description="Plan the stroke file, turn the plan into timed robot motion (IK, TOPP-RA, "
                    "transfers) and report the cycle time by phase. Writes DIR/cycle_time.png, "
                    "DIR/animation.html (open it in a browser) and DIR/program_check.txt (the "
                    "dense-sampling check of every limit and contact rule).")
    sim.add_argument("strokes", type=Path, help="stroke file (any format `bristle plan` reads)")
    sim.add_argument("--out", type=Path, required=True, metavar="DIR", help="output folder")
    sim.add_argument("--no-animation", action="store_true", help="skip animation.html")
    sim.add_argument("--fps", type=float, default=15.0, help="animation frames per second")
    sim.add_argument("--check-rate", type=float, default=250.0, metavar="HZ",
                     help="dense-check sampling rate (default 250 Hz)")
    add_stroke_arguments(sim)
    add_job_arguments(sim, motion_only=True)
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
    chk.add_argument("--cell", type=Path, help="cell file (default: the embedded cell)")
    chk.add_argument("--out", type=Path, metavar="DIR",
                     help="write DIR/reach_map.png and DIR/check.txt")
    chk.add_argument("--map-step", type=float, default=5.0, metavar="MM",
                     help="reach map grid step (default 5 mm)")
    add_stroke_arguments(chk)
    chk.set_defaults(func=_check)


def _check(args: argparse.Namespace) -> int:
    import bristle

    if (args.strokes is None) == (not args.canvas):
        raise CommandError("give a stroke file, or --canvas to check the cell without strokes")
    cell = bristle.load_cell(args.cell)
    strokes = None if args.canvas else bristle.read_strokes(args.strokes, cell, args.format,
                                                            args.fit)
    started = time.perf_counter()
    report = bristle.check(strokes, args.out, cell, map_step=args.map_step * 1e-3)
    print(f"{report}\n({time.perf_counter() - started:.1f} s)")
    if args.out:
        print(f"wrote {args.out / 'reach_map.png'} and {args.out / 'check.txt'}")
    return 0 if report.ok else 1


def _simulate(args: argparse.Namespace) -> int:
    import bristle
    from planner.motion.cycle_bound import bound_text
    from postprocess.pictures.cycle_time import breakdown_table

    options = job_options(args)
    cell = bristle.load_cell(args.cell)
    strokes = bristle.read_strokes(args.strokes, cell, args.format, args.fit)
    started = time.perf_counter()
    sim = bristle.simulate(strokes, args.out, cell, options, check_rate=args.check_rate,
                           animation=not args.no_animation, fps=args.fps, progress=True)
    print(breakdown_table(sim.program))
    print(bound_text(sim.program, cell))
    print(f"planned and checked in {time.perf_counter() - started:.1f} s")
    print(sim.check)
    print("wrote " + ", ".join(map(str, sim.written)))
    return 0 if sim.ok else 1
