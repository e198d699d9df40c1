"""The command-line options of the job (`bristle.job`), shared by plan, paint, simulate
and check: flags in, `JobOptions` and stroke-file options out."""

from __future__ import annotations

from pathlib import Path

from bristle.job import CONTROLLERS, DEFAULTS, ORDERS, JobOptions


def add_stroke_arguments(p) -> None:
    """How to read a stroke file: its format and how it fits the cell's canvas."""
    p.add_argument("--format", choices=["bristle", "l2p", "paper", "svg"],
                   help="stroke file format (default: from the extension and columns)")
    p.add_argument("--fit", choices=["contain", "none"],
                   help="a drawing made for another canvas size: scale it to fit the cell's "
                        "canvas, centred (contain), or keep its coordinates (none). Default: "
                        "contain for SVG; a bristle stroke file of another size is refused")


def add_job_arguments(p, motion_only: bool = False) -> None:
    """The job's options (JobOptions); `motion_only` leaves out those of the RAPID post."""
    p.add_argument("--cell", type=Path, help="cell file (default: the embedded default cell)")
    p.add_argument("--order", choices=ORDERS, default=DEFAULTS.order,
                   help=f"painting order (default {DEFAULTS.order}; input keeps the file's order)")
    p.add_argument("--widths", type=int, default=DEFAULTS.widths,
                   help=f"brush width levels (default {DEFAULTS.widths})")
    p.add_argument("--wash-every", type=int, metavar="N",
                   help="also wash and dry after every N dips of one grey")
    p.add_argument("--margin-mm", type=float, default=DEFAULTS.margin * 1e3,
                   help=f"strokes closer than this count as overlapping (default "
                        f"{DEFAULTS.margin * 1e3:g} mm)")
    if not motion_only:
        p.add_argument("--controller", choices=CONTROLLERS, default=DEFAULTS.controller,
                       help="irc5: .mod + .pgf (ISO-8859-1); omnicore: .modx (UTF-8)")
        p.add_argument("--lines-per-module", type=int, default=DEFAULTS.line_budget,
                       metavar="N", help="split the RAPID program into modules of at most N "
                                         f"lines (default {DEFAULTS.line_budget})")
        p.add_argument("--plan-only", action="store_true",
                       help="stop after the plan: no motion, no RAPID program")
    p.add_argument("--workers", type=int, metavar="N",
                   help="processes that time the paths, plan the transfers and check the moves "
                        "(default: the cores this process may use that are not busy, at most "
                        "8; small jobs use one)")


def add_hand_argument(p) -> None:
    """Painting with the artist's hand (`bristle.hand`)."""
    p.add_argument("--hand", type=Path, metavar="MOTIONS|MODEL",
                   help="paint every stroke with a motion of the artist's: a motion file "
                        "(.json), the paper's layout (.npy) or a motion model (.pt, 256 "
                        "motions sampled); strokes the arm cannot paint so are painted plainly "
                        "and listed")


def hand_of(args):
    """The Hand of --hand (None without it)."""
    if args.hand is None:
        return None
    from bristle.hand import load_hand

    return load_hand(args.hand)


def job_options(args) -> JobOptions:
    """JobOptions from parsed flags (raises bristle.job.JobError on bad values)."""
    post = {}
    if hasattr(args, "controller"):
        post = dict(controller=args.controller, line_budget=args.lines_per_module,
                    motion=not args.plan_only)
    return JobOptions(order=args.order, widths=args.widths, wash_every=args.wash_every,
                      margin=args.margin_mm * 1e-3, workers=args.workers, **post)
