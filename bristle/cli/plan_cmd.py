"""`bristle plan STROKES --out DIR`: a stroke file -> a verified RAPID painting program.

Reads STROKES (any format `planner.strokes.readers` knows) and runs the main job
(`bristle.cli.job`): quantise, order, schedule, timed motion, RAPID post and read-back
verification. Writes DIR/plan.json, DIR/preview.png (the input | the painting as planned),
DIR/order.png, DIR/cycle_time.png, DIR/rapid/ (the program) and DIR/report.txt (also
printed).
"""

from __future__ import annotations

from pathlib import Path

from bristle.cli import CommandError
from bristle.cli.job import add_job_arguments, job_options, run_job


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
    p.add_argument("--format", choices=["bristle", "l2p", "paper", "svg"],
                   help="stroke file format (default: from the extension and columns)")
    add_job_arguments(p)
    p.set_defaults(func=_plan)


def _plan(args) -> int:
    from cell.cellfile import load_cell
    from planner.strokes.readers import read_strokes

    if not args.strokes.is_file():
        raise CommandError(f"{args.strokes}: no such stroke file")
    options = job_options(args)
    cell = load_cell(args.cell)
    strokes = read_strokes(args.strokes, (cell.canvas.width, cell.canvas.height),
                           format=args.format)
    return run_job(strokes, args.strokes, cell, args.out, options)
