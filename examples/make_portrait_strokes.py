"""Make examples/portrait_250.csv: about 250 strokes of a portrait, in the paper's row format.

The photograph is scikit-image's bundled astronaut portrait (`skimage.data.astronaut()`).
The strokes are NOT from a learned renderer: `planner.strokes.synthetic_sets.portrait_rows` places them
coarse to fine, large strokes first and then smaller ones along the image's gradients, each
with the picture's grey under it. It is a stand-in with realistic structure until a learned
stroke-based renderer lands (see `bristle render`).

    python examples/make_portrait_strokes.py [--strokes 250] [--seed 0] [--out FILE]
                                             [--preview FILE.png]

The output is reproducible: the same arguments give the same file.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from planner.strokes.readers.paper import rows_to_strokes, write_paper_rows
from planner.strokes.raster import render_png
from planner.strokes.synthetic_sets import portrait_rows

HERE = Path(__file__).resolve().parent
PREVIEW_CANVAS = (0.25, 0.25)  # m: only for the preview picture


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--strokes", type=int, default=250)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=HERE / "portrait_250.csv")
    parser.add_argument("--preview", type=Path, help="also write a PNG of the strokes")
    args = parser.parse_args(argv)
    rows = portrait_rows(args.strokes, seed=args.seed)
    comment = (f"{len(rows)} strokes of skimage.data.astronaut(), coarse to fine, made by "
               f"examples/make_portrait_strokes.py --strokes {args.strokes} --seed {args.seed}\n"
               "a stand-in for a learned renderer: strokes placed along image gradients\n"
               "columns (planner/strokes/readers/paper.py): x = row, y = column fractions; x1, y1 "
               "relative; r0, r1 radius / canvas width; G grey 0 = black .. 1 = white")
    write_paper_rows(args.out, rows, comment=comment)
    print(f"wrote {len(rows)} strokes to {args.out}")
    if args.preview:
        render_png(args.preview, rows_to_strokes(rows, PREVIEW_CANVAS), PREVIEW_CANVAS,
                   px_per_m=2000)
        print(f"wrote {args.preview}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
