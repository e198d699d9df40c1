"""`bristle plan STROKES --out DIR`: a stroke file -> a verified RAPID painting program.

Reads STROKES (any format `planner.strokes.readers` knows) and runs the job (`bristle.run`):
quantise, order, schedule, timed motion, RAPID post and read-back verification. Writes
DIR/plan.json, DIR/preview.png (the input | the painting as planned), DIR/order.png,
DIR/cycle_time.png, DIR/rapid/ (the program) and DIR/report.txt (also printed).
"""

from __future__ import annotations

from pathlib import Path

from bristle.cli.job_options import (add_hand_argument, add_job_arguments, add_stroke_arguments,
                                     hand_of, job_options)


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "plan", help="stroke file -> verified RAPID painting program, report and pictures",
        description="Read STROKES, quantise them to the cell's paint greys and brush widths, "
                    "order them (grouped by grey, little pen-up travel, never changing the "
                    "picture), schedule dips, wipes, washes and dries, plan collision-free "
                    "timed motion, write the RAPID program and verify it by replaying it "
                    "through the cell model.")
    p.add_argument("strokes", type=Path, help="stroke file (.json, .svg, .npy, .csv, .txt)")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    add_stroke_arguments(p)
    add_job_arguments(p)
    add_hand_argument(p)
    p.set_defaults(func=_plan)


def _plan(args) -> int:
    import bristle

    options = job_options(args)
    cell = bristle.load_cell(args.cell)
    strokes = bristle.read_strokes(args.strokes, cell, format=args.format, fit=args.fit)
    return print_result(bristle.run(strokes, args.out, cell, options, progress=True,
                                    hand=hand_of(args)))


def print_result(result) -> int:
    """Print a job's report and what it wrote; the exit status."""
    print(result.report, end="")
    print("wrote " + ", ".join(map(str, result.written)))
    return 0 if result.ok else 1
