"""`bristle replay MOTIONS --out DIR`: the artist's recorded brush motions, replayed by the
robot on canvases, as a verified RAPID program with its report and catalogue
(`bristle.replay_job`)."""

from __future__ import annotations

from pathlib import Path

from bristle.cli.mocap_cmd import add_split_arguments


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "replay", help="recorded brush motions -> verified RAPID program that replays them",
        description="Lay MOTIONS out on the canvas as on the artist's sheet (2-inch cells, as "
                    "many as fit; a full canvas is followed by a stop for the operator to put "
                    "up the next one), replay each motion with its recorded tip path, tilt, "
                    "roll and press (timed motions keep their speed profile, slowed by one "
                    "factor s >= 1 where the joint limits need it; the paper's layout has no "
                    "time base and is replayed at the cell's paint speed), with dips, washes "
                    "and drying; write the RAPID program, verify it, and check every posted "
                    "target against its recorded pose. Motions the arm cannot replay at "
                    "their place are listed with frame and reason and left out. Writes "
                    "DIR/rapid/, DIR/report.txt, DIR/catalogue.json, DIR/replayed_motions.json, "
                    "DIR/sheets/ and DIR/footprints/.")
    p.add_argument("motions", type=Path,
                   help="bristle motion file (.json), the paper's layout (.npy) or a Motive "
                        "take (.csv, cut into strokes with the mocap split options below)")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--cell", type=Path, help="cell file (default: the embedded default cell)")
    p.add_argument("--layout", choices=["sheet"], default="sheet",
                   help="where the motions go: sheet = the artist's grid on the canvas (the "
                        "one layout so far)")
    p.add_argument("--select", metavar="LIST",
                   help="motions to replay by number in the file (from 1), e.g. 1-16,20")
    p.add_argument("--max-tilt-deg", type=float, metavar="DEG",
                   help="clamp the brush's tilt from the paper's normal to this (reported); "
                        "default: replay the recorded tilt or leave the motion out")
    p.add_argument("--max-press-mm", type=float, metavar="MM",
                   help="clamp presses deeper than this (reported; at most the brush's "
                        "press_max_mm); default: leave out motions pressed deeper than "
                        "press_max_mm")
    p.add_argument("--grey", type=float, help="paint grey to use (default: the darkest cup)")
    p.add_argument("--workers", type=int, metavar="N",
                   help="processes that time the paths and plan the transfers")
    split = p.add_argument_group("Motive takes (a .csv MOTIONS)")
    add_split_arguments(split, required=False)
    p.set_defaults(func=_replay)


def _replay(args) -> int:
    import numpy as np

    import bristle
    from bristle.cli import CommandError
    from bristle.job import JobOptions
    from bristle.replay_job import read_motions, replay, select_motions
    from planner.ordering.replay_plan import ReplayOptions

    cell = bristle.load_cell(args.cell)
    press_max = cell.tool.brush.press_max * 1e3
    if args.max_press_mm is not None and not 0 < args.max_press_mm <= press_max + 1e-9:
        raise CommandError(f"--max-press-mm {args.max_press_mm:g}: expected more than 0 and at "
                           f"most the brush's press_max_mm, {press_max:g} mm (a deeper press "
                           f"needs a brush that allows it, in the cell file)")
    if args.max_tilt_deg is not None and not 0 <= args.max_tilt_deg < 90:
        raise CommandError(f"--max-tilt-deg {args.max_tilt_deg:g}: expected 0 to 90")
    split = None
    if args.motions.suffix.lower() == ".csv":
        from bristle.cli.mocap_cmd import split_options

        split = split_options(args)
    motions, sha = read_motions(args.motions, split)
    numbers = (select_motions(args.select, len(motions)) if args.select else
               list(range(1, len(motions) + 1)))
    options = ReplayOptions(
        max_tilt=None if args.max_tilt_deg is None else float(np.radians(args.max_tilt_deg)),
        max_press=None if args.max_press_mm is None else args.max_press_mm / 1000,
        grey=args.grey)
    result = replay([motions[n - 1] for n in numbers], args.out, cell, options,
                    JobOptions(workers=args.workers), numbers, str(args.motions), sha,
                    progress=True)
    print(result.report, end="")
    print("wrote " + ", ".join(map(str, result.written[:6])) +
          (f" and {len(result.written) - 6} more" if len(result.written) > 6 else ""))
    return 0 if result.ok else 1
