"""`bristle paint IMAGE --out DIR`: a picture -> strokes -> a verified RAPID program.

Stroke-based rendering (`learn.sbr_image`, needs torch) turns the picture into strokes in
the cell's greys and brush widths; the job (`bristle.run`) plans, times, posts and verifies
them. IMAGE is a file, or `skimage:NAME` for a photograph that ships with
scikit-image (e.g. `skimage:astronaut`, `skimage:camera`).
"""

from __future__ import annotations

from pathlib import Path

from bristle.cli import CommandError
from bristle.cli.job_options import add_hand_argument, add_job_arguments, hand_of, job_options
from bristle.cli.plan_cmd import print_result

PACKAGED = "skimage:"


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "paint", help="picture -> strokes -> verified RAPID program, in one go",
        description="Render IMAGE as brush strokes (optimisation on the CPU, a GPU when "
                    "present), then plan, time, post and verify them like `bristle plan`. "
                    "Writes DIR/strokes.json and DIR/render.png (target | painted | residual) "
                    "besides what `bristle plan` writes.")
    p.add_argument("image", help="picture file, or skimage:NAME (e.g. skimage:astronaut)")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--strokes", type=int, default=250, help="number of strokes (default 250)")
    p.add_argument("--size", type=int, default=128,
                   help="working resolution of the fit, px on the longer side (default 128)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--device", help="torch device (default: cuda when present, else cpu)")
    add_job_arguments(p)
    add_hand_argument(p)
    p.set_defaults(func=_paint)


def load_picture(name: str):
    """A file path, or the array of a photograph shipped with scikit-image."""
    if not name.startswith(PACKAGED):
        path = Path(name)
        if not path.is_file():
            raise CommandError(f"{path}: no such image file")
        return path
    import skimage.data

    key = name[len(PACKAGED):]
    loader = getattr(skimage.data, key, None)
    if loader is None or key.startswith("_") or not callable(loader):
        raise CommandError(f"{name}: scikit-image ships no photograph called {key!r} "
                           "(try skimage:astronaut or skimage:camera)")
    return loader()


def _paint(args) -> int:
    try:
        import torch  # noqa: F401  (the renderer needs it; say how to get it)
    except ImportError:
        raise CommandError("bristle paint renders with torch, which is not installed: "
                           "pip install -e '.[learn]'") from None
    import bristle
    from learn.sbr_image import render, write_preview
    from planner.strokes.stroke_file import write_strokes

    if args.strokes < 1 or args.size < 8:
        raise CommandError("--strokes must be >= 1 and --size >= 8")
    options = job_options(args)
    hand = hand_of(args)  # read before the rendering: a bad file costs nothing
    picture = load_picture(args.image)
    cell = bristle.load_cell(args.cell)
    size = (cell.canvas.width, cell.canvas.height)
    r = render(picture, args.strokes, size, cell=cell, size=args.size, seed=args.seed,
               n_widths=options.widths, device=args.device)
    strokes_path = args.out / "strokes.json"
    strokes = write_strokes(strokes_path, r.strokes, size,
                            {"generator": "bristle paint", "image": args.image,
                             "seed": args.seed})
    write_preview(args.out / "render.png", r.strokes, r.target, size)
    print(f"rendered {args.image} as {len(r.strokes)} strokes: {strokes_path}, "
          f"{args.out / 'render.png'}")
    return print_result(bristle.run(strokes, args.out, cell, options, progress=True, hand=hand,
                                    target=r.target))
