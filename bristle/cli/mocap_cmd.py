"""`bristle mocap pivot` and `bristle mocap split`: the artist's strokes from a Motive take."""

from __future__ import annotations

from pathlib import Path

from bristle.cli import CommandError


def register(subparsers) -> None:
    mocap = subparsers.add_parser(
        "mocap", help="motion capture: the artist's strokes from an OptiTrack Motive take")
    sub = mocap.add_subparsers(dest="mocap_command", metavar="SUBCOMMAND", required=True)
    pivot = sub.add_parser(
        "pivot", help="the brush tip's offset from a pivot take",
        description="Least-squares pivot calibration: with the tip resting on the table, rock "
                    "the brush in a cone (at least 5 deg about two axes). Prints the tip's "
                    "offset in the brush rigid body's frame and the residual.")
    pivot.add_argument("take", type=Path, help="Motive CSV export of the pivot take")
    pivot.add_argument("--brush", required=True, metavar="NAME", help="the brush rigid body")
    pivot.set_defaults(func=_pivot)

    split = sub.add_parser(
        "split", help="cut a take into strokes: bristle's motion file",
        description="Read a Motive CSV take (formats 1.21-1.25), express the brush tip in the "
                    "Paper body's frame (origin at the sheet's lower-left corner, z out of the "
                    "paper), cut the stream where the tip is at or below the cut-off (with 1 mm "
                    "of hysteresis), keep 0.25 s of approach and lift-off around each contact, "
                    "and centre each stroke on its grid cell (numbered row-major from 1 at the "
                    "lower left). Writes bristle's motion file; --seed-layout also writes the "
                    "paper's (N, 60, 6) layout of the contact phases (resampled uniformly in "
                    "time when longer than 60 frames, padded when shorter). Nothing is written "
                    "when the take cannot be used.")
    split.add_argument("take", type=Path, help="Motive CSV export of the painting take")
    split.add_argument("--out", type=Path, required=True, metavar="MOTIONS.json")
    add_split_arguments(split, required=True)
    split.add_argument("--seed-layout", type=Path, metavar="OUT.npy",
                       help="also write the contact phases in the paper's (N, 60, 6) layout")
    split.add_argument("--allow-dropped", action="store_true",
                       help="write the strokes that could be kept even when painted strokes "
                            "were dropped (hidden, outside the grid); refused by default")
    split.set_defaults(func=_split)


def add_split_arguments(p, required: bool) -> None:
    """How a take is cut into strokes (`split_options`): bodies, tip, cut-off, grid."""
    p.add_argument("--brush", required=required, metavar="NAME", help="the brush rigid body")
    p.add_argument("--paper", required=required, metavar="NAME", help="the sheet's rigid body")
    tip = p.add_mutually_exclusive_group(required=required)
    tip.add_argument("--tip-offset-mm", metavar="X,Y,Z",
                     help="the tip in the brush body's frame, mm")
    tip.add_argument("--pivot", type=Path, metavar="PIVOT.csv",
                     help="find the tip offset from this pivot take")
    p.add_argument("--cutoff-mm", type=float, default=0.0, metavar="Z",
                   help="contact when the tip is at or below this height (default 0)")
    p.add_argument("--grid", default="4x5", metavar="COLSxROWS",
                   help="cells across and up the sheet (default 4x5)")
    p.add_argument("--cell-mm", type=float, default=50.8, help="cell side (default 50.8)")
    p.add_argument("--grid-origin-mm", default="0,0", metavar="X,Y",
                   help="the grid's lower-left corner on the sheet (default 0,0)")


def split_options(args):
    """`learn.mocap.split.SplitOptions` from the flags of `add_split_arguments` (the tip
    offset from a pivot take where one is given, its calibration printed)."""
    from learn.mocap.pivot import pivot_from_take
    from learn.mocap.split import SplitOptions

    missing = [flag for flag, value in (("--brush", args.brush), ("--paper", args.paper),
                                        ("--tip-offset-mm or --pivot",
                                         args.tip_offset_mm or args.pivot)) if not value]
    if missing:
        raise CommandError(f"a Motive take is cut into strokes with {', '.join(missing)}")
    if args.pivot:
        pivot = pivot_from_take(args.pivot, args.brush)
        _print_pivot(args.pivot, pivot)
        tip = tuple(float(v) for v in pivot.p_BT)
    else:
        tip = tuple(v / 1000 for v in _numbers(args.tip_offset_mm, 3, "--tip-offset-mm"))
    return SplitOptions(tip_offset=tip, brush=args.brush, paper=args.paper,
                        cutoff=args.cutoff_mm / 1000, grid=_grid(args))


def _numbers(text: str, count: int, flag: str) -> tuple[float, ...]:
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        values = ()
    if len(values) != count or not all(abs(v) < float("inf") for v in values):
        raise CommandError(f"{flag} {text!r}: expected {count} comma-separated numbers")
    return values


def _grid(args):
    from planner.brush_motions.sheet import Grid

    try:
        columns, rows = (int(v) for v in args.grid.lower().split("x"))
    except ValueError:
        raise CommandError(f"--grid {args.grid!r}: expected COLUMNSxROWS, e.g. 4x5") from None
    if columns < 1 or rows < 1 or not args.cell_mm > 0:
        raise CommandError(f"--grid {args.grid} --cell-mm {args.cell_mm:g}: expected at least one "
                           f"cell of positive size")
    origin = _numbers(args.grid_origin_mm, 2, "--grid-origin-mm")
    return Grid(columns=columns, rows=rows, cell=args.cell_mm / 1000,
                origin=(origin[0] / 1000, origin[1] / 1000))


def _print_pivot(path, pivot) -> None:
    x, y, z = pivot.p_BT * 1000
    print(f"{path}: tip offset in the brush body's frame: {x:.2f}, {y:.2f}, {z:.2f} mm "
          f"({(x * x + y * y + z * z) ** 0.5:.1f} mm from its origin)")
    print(f"  residual {pivot.residual_rms * 1000:.2f} mm RMS over {pivot.frames} frames; the "
          f"brush turned {', '.join(f'{a:.1f}' for a in pivot.turn_deg)} deg RMS about its "
          f"principal axes")


def _pivot(args) -> int:
    from learn.mocap.pivot import pivot_from_take

    pivot = pivot_from_take(args.take, args.brush)
    _print_pivot(args.take, pivot)
    x, y, z = pivot.p_BT * 1000
    print(f"  split with: --tip-offset-mm {x:.2f},{y:.2f},{z:.2f}")
    return 0


def _split(args) -> int:
    import numpy as np

    from common.atomic import write_text
    from learn.mocap.split import DROPPED, contact_phase, split_take, usable_motions
    from planner.brush_motions.motion_file import motion_file_text
    from planner.brush_motions.paper_layout import write_paper_motions

    if args.out.suffix.lower() != ".json":
        raise CommandError(f"--out {args.out}: expected a .json file name")
    if args.seed_layout and args.seed_layout.suffix.lower() != ".npy":
        raise CommandError(f"--seed-layout {args.seed_layout}: expected a .npy file name")
    result = split_take(args.take, split_options(args))
    for issue in result.issues:
        print(f"{'dropped' if issue.kind == DROPPED else 'note'}: {issue.why}")
    motions = usable_motions(result, args.allow_dropped)
    text = motion_file_text(motions, result.metadata())
    print(f"{'stroke':>6} {'cell':>4} {'take frames':>13} {'frames':>6} {'duration':>8} "
          f"{'contact':>7} {'tilt':>5} {'press':>5}")
    for stroke in result.strokes:
        m = stroke.motion
        i0, i1 = m.contact
        frames = result.take.frames[stroke.rows]
        press = max(0.0, -float(m.p[i0:i1 + 1, 2].min())) * 1000
        tilt = float(np.degrees(m.tilt[i0:i1 + 1].max()))
        print(f"{m.index:>6} {m.cell:>4} {frames[0]:>6}-{frames[-1]:<6} {m.frames:>6} "
              f"{m.duration:>7.2f}s {m.t[i1] - m.t[i0]:>6.2f}s {tilt:>4.0f}° {press:>3.1f}mm")
        for flag in m.flags:
            print(f"{'':>12}{flag}")
    if args.seed_layout:
        write_paper_motions(args.seed_layout, [contact_phase(m) for m in motions])
        print(f"wrote {args.seed_layout} ({len(motions)} contact phases, paper layout)")
    write_text(args.out, text)
    print(f"wrote {args.out} ({len(motions)} strokes from {result.take.name!r})")
    return 0
