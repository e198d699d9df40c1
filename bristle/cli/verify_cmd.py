"""`bristle verify PROGRAM [--cell FILE]`: read a RAPID program back and replay it."""

from __future__ import annotations

import argparse


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "verify", help="check a RAPID program against the cell",
        description="Read a RAPID program as bristle writes it (.pgf, .mod or .modx) and "
                    "replay every move through the cell model: reachability with the stated "
                    "confdata, joint limits, singularities, collisions outside the intended "
                    "contacts, the canvas rules, and restarts after every stroke. Exit status "
                    "1 on any problem, each named by file and line.")
    parser.add_argument("program", help="the program file (.pgf) or main module (.mod/.modx)")
    parser.add_argument("--cell", metavar="FILE", help="cell file (default: the embedded cell)")
    parser.add_argument("--no-restarts", action="store_true",
                        help="skip replaying the restarts after each stroke (faster)")
    parser.add_argument("--workers", type=int, metavar="N",
                        help="processes that check the moves (default: the cores this process "
                             "may use that are not busy; 1: all here)")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")
    parser.set_defaults(func=_verify)


def _verify(args: argparse.Namespace) -> int:
    import logging

    import pydrake.common  # noqa: F401  (sets up the "drake" logger)

    import bristle

    logging.getLogger("drake").setLevel(logging.WARNING)
    report = bristle.verify(args.program, bristle.load_cell(args.cell),
                            restarts=not args.no_restarts, progress=not args.quiet,
                            options=bristle.JobOptions(workers=args.workers))
    print(report.summary())
    return 0 if report.ok else 1
