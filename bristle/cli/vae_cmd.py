"""`bristle vae train | sample | reconstruct | interpolate` and `bristle stylize`."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from bristle.cli import CommandError


def register(subparsers) -> None:
    vae = subparsers.add_parser("vae", help="the artist's brushstroke VAE: train, sample, ...",
                                description="A variational autoencoder of one artist's "
                                            "brushstroke images (the paper's model).")
    sub = vae.add_subparsers(dest="vae_command", metavar="ACTION", required=True)

    t = sub.add_parser("train", help="train on stroke images, evaluate on a held-out 20%%")
    t.add_argument("data", help="stroke images: an (N, H, W) .npy (1 = white) or an image folder")
    t.add_argument("--out", required=True, metavar="MODEL_DIR", help="folder for the model")
    t.add_argument("--epochs", type=int, default=200,
                   help="passes over the training split, each showing every image in its four "
                        "mirror images unless --no-flips (default 200)")
    t.add_argument("--batch", type=int, default=32, help="images per Adam step (default 32)")
    t.add_argument("--lr", type=float, default=5e-4, help="Adam learning rate (default 5e-4)")
    t.add_argument("--beta", type=float, default=1.0, help="KL weight (default 1 = the ELBO)")
    t.add_argument("--latent", type=int, default=8, help="latent dimensions (default 8)")
    t.add_argument("--seed", type=int, default=0, help="seed of weights, batch order and noise (default 0)")
    t.add_argument("--split-seed", type=int, default=0, help="seed of the fixed 80/20 split (default 0)")
    t.add_argument("--input-size", metavar="HxW",
                   help="model input; the images are padded with white to it (default: theirs)")
    t.add_argument("--channels", metavar="C1,..,C6", default="32,32,64,64,128,128",
                   help="widths of the six blocks (default 32,32,64,64,128,128)")
    t.add_argument("--schedule", choices=("cosine", "constant"), default="cosine",
                   help="learning rate from --lr: cosine decay to 0 (default) or constant")
    t.add_argument("--kl-warmup", type=float, metavar="FRACTION",
                   help="ramp the KL weight from 0 to --beta over this fraction of the epochs "
                        "(evaluation always reports the beta = 1 ELBO; default: TrainConfig's)")
    t.add_argument("--no-flips", action="store_true",
                   help="no mirror images (default: each epoch shows every training image "
                        "as it is and mirrored left-right, up-down and both)")
    t.add_argument("--shift", type=int, metavar="PIXELS",
                   help="move training images up to this many pixels each way at random, "
                        "never pushing ink out of the frame (0: off; default: TrainConfig's)")
    t.add_argument("--no-stratify", action="store_true",
                   help="plain random split (default: stratified by irreducible nats)")
    t.add_argument("--device", default="auto", help="auto (CUDA when present), cpu, cuda")
    t.add_argument("--threads", type=int, help="CPU threads for torch (default: torch's)")
    t.set_defaults(func=_train)

    s = sub.add_parser("sample", help="decode strokes drawn from the prior")
    _model_arg(s)
    s.add_argument("-n", type=int, default=64, help="how many (default 64)")
    s.add_argument("-o", "--output", required=True, help="contact sheet PNG")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--strokes", metavar="OUT.json",
                   help="also trace them into a bristle stroke file laid out on the canvas")
    s.add_argument("--grey", type=float, default=0.0, help="their grey (0 = black, default)")
    s.add_argument("--cell", metavar="FILE", help="cell file whose canvas to use "
                   "(default: the embedded cell)")
    s.set_defaults(func=_sample)

    r = sub.add_parser("reconstruct", help="originals beside their reconstructions")
    _model_arg(r)
    r.add_argument("data", help="stroke images (.npy or folder)")
    r.add_argument("-o", "--output", required=True, help="PNG")
    r.add_argument("-n", type=int, default=32, help="how many, from the first (default 32)")
    r.set_defaults(func=_reconstruct)

    i = sub.add_parser("interpolate", help="decode the straight line between two strokes")
    _model_arg(i)
    i.add_argument("data", help="stroke images (.npy or folder)")
    i.add_argument("--a", type=int, required=True, help="index of the first image")
    i.add_argument("--b", type=int, required=True, help="index of the second image")
    i.add_argument("--steps", type=int, default=10)
    i.add_argument("-o", "--output", required=True, help="PNG")
    i.set_defaults(func=_interpolate)

    st = subparsers.add_parser("stylize", help="restyle strokes with the VAE's brushstrokes",
                               description="Replace each stroke's geometry by a VAE stroke of "
                                           "the same length, direction and width; grey and "
                                           "order are kept.")
    st.add_argument("strokes", help="bristle stroke file (JSON)")
    _model_arg(st)
    st.add_argument("-o", "--output", required=True, help="stylized stroke file (JSON)")
    st.add_argument("--preview", metavar="P.png", help="raw and stylized side by side")
    st.add_argument("--seed", type=int, default=0)
    st.set_defaults(func=_stylize)


def _model_arg(p) -> None:
    p.add_argument("--model", required=True, metavar="MODEL_DIR",
                   help="folder written by `bristle vae train`")


def _images(path: str) -> np.ndarray:
    from learn.stroke_images import load_stroke_images
    return load_stroke_images(path)


def _load(model: str):
    from learn.vae_checkpoint import load_checkpoint
    return load_checkpoint(model)


def _train(args: argparse.Namespace) -> int:
    import torch

    from learn import vae_data
    from learn.stroke_images import parse_size
    from learn.vae import VAEConfig
    from learn.vae_checkpoint import TrainedVAE, save_checkpoint
    from learn.vae_pictures import write_catalogue
    from learn.vae_train import TrainConfig, train
    from common.atomic import write_text

    if args.threads:
        torch.set_num_threads(args.threads)
    images = _images(args.data)
    data_size = tuple(images.shape[1:])
    size = parse_size(args.input_size) if args.input_size else data_size
    model_kw = {"input_size": size, "latent": args.latent}
    try:
        model_kw["channels"] = tuple(int(c) for c in args.channels.split(","))
    except ValueError:
        raise CommandError(f"--channels {args.channels!r}: expected 6 integers") from None
    model_config = VAEConfig(**model_kw)
    config = TrainConfig(epochs=args.epochs, batch=args.batch, lr=args.lr, beta=args.beta,
                         seed=args.seed, split_seed=args.split_seed, device=args.device,
                         schedule=args.schedule, flips=not args.no_flips,
                         stratify=not args.no_stratify,
                         **({} if args.shift is None else {"shift": args.shift}),
                         **({} if args.kl_warmup is None else {"kl_warmup": args.kl_warmup}))
    result = train(images, model_config, config)
    test_idx = result.test_idx
    data = {"path": str(args.data), "sha256": vae_data.data_hash(images),
            "count": len(images), "image_size": list(data_size),
            "test_indices": test_idx.tolist()}
    out = Path(args.out)
    save_checkpoint(out, result.model, data_size, config, data, result.metrics)
    write_text(out / "metrics.json", json.dumps({"metrics": result.metrics,
                                                 "history": result.history}, indent=2) + "\n")
    vae = TrainedVAE(result.model, data_size, config.white)
    pictures = write_catalogue(vae, images, test_idx, out / "pictures", seed=args.seed)
    _print_metrics(result.metrics)
    print(f"wrote {out}/config.json, model.pt, metrics.json and "
          f"{', '.join(p.name for p in pictures)} in {out}/pictures")
    return 0


def _print_metrics(m: dict) -> None:
    print(f"held-out ({m['test_count']} images, {m['data_size'][0]}x{m['data_size'][1]} "
          f"as {m['input_size'][0]}x{m['input_size'][1]}; {m['elbo_estimator']}):")
    print(f"  -ELBO {m['neg_elbo']:.2f} nats/image (BCE {m['bce']:.2f} + KL {m['kl']:.2f}); "
          f"over the data pixels only {m['neg_elbo_data_pixels']:.2f}; "
          f"(the seed repository's script prints {m['reference_neg_elbo']} in its own convention: "
          "see benchmarks/train_vae.py)")
    print(f"  IWAE bound -log p(x) <= {m['iwae_nll']:.2f}; no model's BCE can go below "
          f"{m['irreducible_bce']:.2f} (the images' own pixel entropy)")
    print(f"  MSE {m['mse']:.5f}, SSIM {m['ssim']:.4f}; "
          f"{m['seconds_per_epoch']:.2f} s per epoch on {m['device']}")


def _sample(args: argparse.Namespace) -> int:
    from learn.vae_pictures import sample_sheet
    vae = _load(args.model)
    if args.n < 1:
        raise CommandError(f"-n {args.n}: need at least one sample")
    images = sample_sheet(vae, args.output, args.n, args.seed, ncols=min(8, args.n))
    print(f"wrote {args.output} ({args.n} samples)")
    if args.strokes:
        from cell.cellfile import load_cell
        from learn.stylize import grid_strokes
        from planner.strokes.stroke_file import write_strokes
        if not 0.0 <= args.grey <= 1.0:
            raise CommandError(f"--grey {args.grey}: expected 0 (black) .. 1 (white)")
        canvas = load_cell(args.cell).canvas
        size = (canvas.width, canvas.height)
        strokes, skipped = grid_strokes(images, size, grey=args.grey, source=str(args.model))
        if skipped:
            print(f"{len(skipped)} of {args.n} samples hold no traceable stroke and were left "
                  f"out: {skipped}")
        if not strokes:
            raise CommandError("no sample holds a traceable stroke: is the model trained?")
        write_strokes(args.strokes, strokes, size,
                      metadata={"made_by": "bristle vae sample", "model": str(args.model),
                                "seed": args.seed})
        print(f"wrote {args.strokes} ({len(strokes)} strokes on the "
              f"{size[0]:g} x {size[1]:g} m canvas)")
    return 0


def _reconstruct(args: argparse.Namespace) -> int:
    from learn.vae_pictures import reconstruction_sheet
    vae = _load(args.model)
    images = _fit(_images(args.data), vae, args.data)[: max(1, args.n)]
    reconstruction_sheet(vae, images, args.output)
    print(f"wrote {args.output} ({len(images)} originals and reconstructions)")
    return 0


def _interpolate(args: argparse.Namespace) -> int:
    from learn.vae_pictures import interpolation_strip
    vae = _load(args.model)
    images = _fit(_images(args.data), vae, args.data)
    for name in ("a", "b"):
        k = getattr(args, name)
        if not 0 <= k < len(images):
            raise CommandError(f"--{name} {k}: {args.data} holds images 0..{len(images) - 1}")
    interpolation_strip(vae, images[args.a], images[args.b], args.output, steps=args.steps,
                        names=(f"#{args.a}", f"#{args.b}"))
    print(f"wrote {args.output}")
    return 0


def _fit(images: np.ndarray, vae, path) -> np.ndarray:
    """Refuse images of another size than the model was trained on."""
    if tuple(images.shape[1:]) != tuple(vae.data_size):
        raise CommandError(f"{path}: images are {images.shape[1]}x{images.shape[2]}, the "
                           f"model was trained on {vae.data_size[0]}x{vae.data_size[1]}")
    return images


def _stylize(args: argparse.Namespace) -> int:
    from learn.stylize import preview, stylize
    from planner.strokes.stroke_file import read_stroke_file, write_strokes
    strokes, size, meta = read_stroke_file(args.strokes)
    vae = _load(args.model)
    styled = stylize(strokes, vae, seed=args.seed, canvas_size=size)
    write_strokes(args.output, styled, size,
                  metadata={**meta, "stylized_by": "bristle stylize", "model": str(args.model),
                            "seed": args.seed})
    print(f"wrote {args.output} ({len(styled)} stylized strokes)")
    if args.preview:
        preview(strokes, styled, size, args.preview)
        print(f"wrote {args.preview} (raw left, stylized right)")
    return 0
