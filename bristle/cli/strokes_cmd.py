"""`bristle strokes extract`: stroke images from a scanned data-collection sheet."""

from __future__ import annotations

import json
from pathlib import Path

from bristle.cli import CommandError


def register(subparsers) -> None:
    strokes = subparsers.add_parser("strokes", help="stroke images: extract them from scanned sheets")
    sub = strokes.add_subparsers(dest="strokes_command", metavar="SUBCOMMAND", required=True)
    p = sub.add_parser(
        "extract", help="cut a scanned stroke sheet into cleaned stroke images",
        description="Find the printed grid of a scanned sheet, crop each cell (2 in squares and "
                    "merged 2 in x 4 in rectangles), remove grid lines and printed indices, "
                    "white-balance (paper 1.0, ink 0.0) and save the strokes in the artist "
                    "arrays' convention. Without --size both 16x32 and 32x64 are written, as "
                    "OUT_16x32.npy and OUT_32x64.npy; a JSON of the cells goes beside them.")
    p.add_argument("sheet", type=Path, help="scanned sheet (JPEG, PNG, TIFF)")
    p.add_argument("--out", type=Path, required=True, help="output .npy (stroke images)")
    p.add_argument("--size", choices=["16x32", "32x64"],
                   help="write only this size, to OUT itself")
    p.add_argument("--contact", type=Path, help="also write a contact-sheet PNG (raw crop | cleaned)")
    p.add_argument("--ppi", type=float,
                   help="pixels per inch of the scan (default: from the 2 in scale bars, "
                        "else from the grid, taking its cells as 2 in)")
    p.set_defaults(func=_extract)


def _extract(args) -> int:
    from common.atomic import write_text
    from learn.contact_sheet import contact_sheet
    from learn.sheets import SIZES, extract_sheet
    from learn.stroke_images import parse_size, save_stroke_array

    if not args.sheet.is_file():
        raise CommandError(f"{args.sheet}: no such sheet image")
    if args.out.suffix.lower() != ".npy":
        raise CommandError(f"--out {args.out}: expected a .npy file name")
    sizes = (parse_size(args.size),) if args.size else SIZES
    ex = extract_sheet(args.sheet, sizes=sizes, ppi=args.ppi)
    if args.size:
        outputs = {sizes[0]: args.out}
    else:
        outputs = {s: args.out.with_name(f"{args.out.stem}_{s[0]}x{s[1]}.npy") for s in sizes}
    for size, path in outputs.items():
        save_stroke_array(path, ex.images[size])
        print(f"wrote {path} ({len(ex.cells)} strokes, {size[0]}x{size[1]})")
    meta = args.out.with_name(f"{args.out.stem}_cells.json")
    write_text(meta, json.dumps(ex.metadata(), indent=1) + "\n")
    print(f"wrote {meta}")
    if args.contact:
        big = max(sizes)
        labels = [f"{c.index:02d}" + (f" {c.nrows}x{c.ncols}" if c.nrows * c.ncols > 1 else "")
                  for c in ex.cells]
        contact_sheet(ex.raw[big], args.contact, ncols=4, labels=labels, pairs=ex.images[big],
                      title=f"{args.sheet.name}: {len(ex.cells)} strokes, {ex.grid.ppi:.0f} ppi "
                            f"({ex.grid.ppi_source}); raw crop | cleaned")
        print(f"wrote {args.contact}")
    print(f"{args.sheet}: {len(ex.cells)} strokes from a {len(ex.grid.rows) - 1}x"
          f"{len(ex.grid.cols) - 1} grid at {ex.grid.ppi:.1f} ppi ({ex.grid.ppi_source})")
    return 0
