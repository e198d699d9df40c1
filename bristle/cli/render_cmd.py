"""`bristle render IMAGE`: a photograph -> painting strokes (a bristle stroke file).

By default strokes are fitted by optimisation (`learn.sbr`, CPU, about a minute for 250
strokes); with `--l2p-actor` and `--l2p-renderer` a user-supplied Learning to Paint model
paints instead (`learn.l2p_runner`). Either way the strokes are quantised to the cell's
paint greys and brush widths, and a preview shows target | painted canvas | residual.
"""

from __future__ import annotations

from pathlib import Path

from bristle.cli import CommandError


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "render", help="turn an image into painting strokes (stroke-based rendering)",
        description="Fit grayscale, opaque brush strokes to IMAGE, coarse to fine, and write "
                    "them as a bristle stroke file for `bristle plan`. The picture is cropped "
                    "to the canvas's aspect. Strokes are quantised to the cell's paint greys "
                    "and --widths brush widths. With --l2p-actor/--l2p-renderer a Learning to "
                    "Paint model (Huang et al. 2019; weights from that project) paints "
                    "instead, run as its test script runs it (--actions keeps its actions).")
    p.add_argument("image", type=Path, help="picture to paint (PNG, JPEG, ...)")
    p.add_argument("-o", "--out", type=Path, required=True, help="stroke file to write (.json)")
    p.add_argument("--strokes", type=int,
                   help="number of strokes (default 250; Learning to Paint: set by --max-step "
                        "and --divide)")
    p.add_argument("--preview", type=Path, help="also write target | painted | residual (PNG)")
    p.add_argument("--size", type=int, default=128,
                   help="working image size along the canvas's longer side, px (default 128)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--cell", type=Path, help="cell file (default: the embedded default cell)")
    p.add_argument("--widths", type=int, default=4, help="brush width levels (default 4)")
    p.add_argument("--no-quantise", action="store_true",
                   help="keep continuous greys and widths")
    p.add_argument("--device", help="torch device (default: cuda when present, else cpu)")
    l2p = p.add_argument_group("Learning to Paint (instead of the optimiser)")
    l2p.add_argument("--l2p-actor", type=Path, help="actor checkpoint (actor.pkl)")
    l2p.add_argument("--l2p-renderer", type=Path, help="neural renderer checkpoint (renderer.pkl)")
    l2p.add_argument("--max-step", type=int, default=40,
                     help="actor steps of 5 strokes, as the test script's --max_step (default 40)")
    l2p.add_argument("--divide", type=int, default=4,
                     help="paint d x d patches after the whole canvas, as the script (default 4)")
    l2p.add_argument("--actions", type=Path,
                     help="also write the raw actions, one stroke of 13 numbers per row in "
                          "the order the model painted them (.npy or .csv)")
    p.set_defaults(func=_render)


def _render(args) -> int:
    from cell.cellfile import load_cell
    from learn.sbr import psnr
    from learn.sbr_image import write_preview
    from planner.strokes.raster import rasterize
    from planner.strokes.stroke_file import write_strokes

    if not args.image.is_file():
        raise CommandError(f"{args.image}: no such image file")
    if args.out.suffix.lower() != ".json":
        raise CommandError(f"-o {args.out}: expected a .json stroke file name")
    if (args.strokes is not None and args.strokes < 1) or args.size < 8 or args.widths < 1:
        raise CommandError("--strokes and --widths must be >= 1 and --size >= 8")
    cell = load_cell(args.cell)
    canvas_size = (cell.canvas.width, cell.canvas.height)
    if (args.l2p_actor is None) != (args.l2p_renderer is None):
        raise CommandError("Learning to Paint needs both --l2p-actor and --l2p-renderer")
    if args.l2p_actor is not None:
        if args.strokes is not None:
            raise CommandError("--strokes: Learning to Paint paints 5 strokes per step; set "
                               "the count with --max-step and --divide")
        strokes, target, meta = _learning_to_paint(args, cell, canvas_size)
    else:
        strokes, target, meta = _optimise(args, cell, canvas_size)
    write_strokes(args.out, strokes, canvas_size, meta)
    if args.preview:
        painted = write_preview(args.preview, strokes, target, canvas_size)
        print(f"wrote {args.preview} (target | painted | residual, mid-grey = exact)")
    else:
        painted = rasterize(strokes, canvas_size, shape=target.shape)
    print(f"wrote {args.out}: {len(strokes)} strokes, PSNR {psnr(painted, target):.2f} dB "
          f"against the {target.shape[1]} x {target.shape[0]} px target")
    return 0


def _optimise(args, cell, canvas_size):
    from learn.sbr_image import render

    r = render(args.image, args.strokes or 250, canvas_size, cell=cell, size=args.size,
               seed=args.seed, quantised=not args.no_quantise, n_widths=args.widths,
               device=args.device)
    if r.summary is not None:
        print(r.summary)
    meta = {"generator": "bristle render (stroke-based rendering by optimisation)",
            "image": str(args.image), "seed": args.seed, "size": list(r.target.shape),
            "fit_seconds": round(r.fit.seconds, 2)}
    return r.strokes, r.target, meta


def _learning_to_paint(args, cell, canvas_size):
    import cv2
    import numpy as np

    from learn.l2p_model import load_actor, load_renderer
    from learn.model_files import ModelFileError
    from learn.l2p_runner import run_l2p
    from learn.sbr import psnr
    from learn.sbr_image import LUMA_RGB, load_grey
    from planner.strokes.quantise import quantise
    from planner.strokes.readers.l2p import actions_to_strokes

    if abs(canvas_size[0] - canvas_size[1]) > 1e-9:
        raise CommandError(f"Learning to Paint paints a square picture; the cell's canvas is "
                           f"{canvas_size[0]:g} x {canvas_size[1]:g} m")
    if args.max_step < 1 or args.divide < 1:
        raise CommandError("--max-step and --divide must be >= 1")
    try:
        actor = load_actor(args.l2p_actor, args.device or "cpu")
        renderer = load_renderer(args.l2p_renderer, args.device or "cpu")
    except ModelFileError as exc:
        raise CommandError(str(exc)) from None
    image = cv2.imread(str(args.image), cv2.IMREAD_COLOR)
    if image is None:
        raise CommandError(f"{args.image}: not an image OpenCV can read")
    run = run_l2p(image, actor, renderer, args.max_step, args.divide, device=args.device)
    if args.actions:
        _write_actions(args.actions, run.actions.reshape(-1, 13))
        print(f"wrote {args.actions} ({len(run.actions) * 5} strokes x 13 numbers)")
    strokes = actions_to_strokes(run.actions, canvas_size, args.divide, args.max_step,
                                 channels="bgr", source=str(args.l2p_actor))
    if not args.no_quantise:
        strokes, summary = quantise(strokes, canvas_size, cell.greys, n_widths=args.widths)
        print(summary)
    # The script squeezes the whole picture into its square canvas (no crop): so does this.
    side = 128 * args.divide
    target = cv2.resize(load_grey(args.image).astype(np.float32), (side, side),
                        interpolation=cv2.INTER_AREA)
    neural = run.canvas @ LUMA_RGB[::-1]  # BGR -> grey
    print(f"the neural renderer's own canvas: PSNR {psnr(neural, target):.2f} dB")
    meta = {"generator": "Learning to Paint (bristle render --l2p-actor)",
            "image": str(args.image), "actor": str(args.l2p_actor),
            "renderer": str(args.l2p_renderer), "max_step": args.max_step,
            "divide": args.divide}
    return strokes, target, meta


def _write_actions(path: Path, actions) -> None:
    import numpy as np

    from common.atomic import atomic_path, write_text

    if path.suffix.lower() == ".npy":
        with atomic_path(path) as tmp:
            np.save(tmp, actions)
    elif path.suffix.lower() in (".csv", ".txt"):
        lines = [",".join(f"{v:.6f}" for v in row) for row in actions]
        write_text(path, "\n".join(lines) + "\n")
    else:
        raise CommandError(f"--actions {path}: expected a .npy or .csv file name")
