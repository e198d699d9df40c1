"""`bristle motion train | sample | reconstruct | interpolate`: the artist's brush motions.

Motions are read from bristle's motion file (.json) or the paper's (N, 60, 6) layout
(.npy), and written in the one the output's name asks for: a .json is what `bristle replay`
paints and later jobs pick from.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from bristle.cli import CommandError

MIN_MOTIONS = 10  # a held-out fifth of fewer motions says nothing
OUT_HELP = "the motions: a bristle motion file (.json) or the paper's layout (.npy)"


def register(subparsers) -> None:
    motion = subparsers.add_parser(
        "motion", help="the artist's brush motions: train a generative model, sample, ...",
        description="A variational autoencoder of recorded brush motions (tip path and "
                    "brush orientation, frame by frame), scored against PCA and the mean "
                    "motion on a held-out split stored in the model file.")
    sub = motion.add_subparsers(dest="motion_command", metavar="ACTION", required=True)

    t = sub.add_parser("train", help="train on recorded motions, evaluate on a held-out 20%%")
    t.add_argument("motions", help="recorded motions: a bristle motion file (.json) or a "
                                   "paper-layout (N, 60, 6) .npy")
    t.add_argument("--out", required=True, metavar="MODEL", help="model file to write (.pt)")
    t.add_argument("--epochs", type=int, default=1500,
                   help="passes over the training motions, each a fresh random variant "
                        "(default 1500)")
    t.add_argument("--latent", type=int, default=8, help="latent dimensions (default 8)")
    t.add_argument("--hidden", type=int, default=256, help="units per layer (default 256)")
    t.add_argument("--seed", type=int, default=0,
                   help="seed of weights, batch order, noise and augmentation (default 0)")
    t.add_argument("--split-seed", type=int, default=0,
                   help="seed of the fixed held-out split (default 0)")
    t.add_argument("--picture", metavar="P.png",
                   help="generated motions beside held-out ones (default: MODEL_samples.png)")
    t.add_argument("--threads", type=int, help="CPU threads for torch (default: torch's)")
    t.set_defaults(func=_train)

    s = sub.add_parser("sample", help="new motions drawn from the model")
    _model_arg(s)
    s.add_argument("-n", "--n", type=int, default=16, help="how many (default 16)")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--out", required=True, metavar="OUT.json|OUT.npy", help=OUT_HELP)
    _picture_arg(s)
    s.set_defaults(func=_sample)

    r = sub.add_parser("reconstruct", help="motions encoded and decoded, with their errors")
    _model_arg(r)
    r.add_argument("motions", help="motion file (.json) or paper-layout .npy")
    r.add_argument("--out", required=True, metavar="OUT.json|OUT.npy", help=OUT_HELP)
    _picture_arg(r)
    r.set_defaults(func=_reconstruct)

    i = sub.add_parser("interpolate", help="motions along the latent line from A to B")
    _model_arg(i)
    i.add_argument("a", metavar="A", help="FILE[:INDEX]: motion INDEX (default 0) of a "
                                          "motion file or paper-layout .npy")
    i.add_argument("b", metavar="B", help="FILE[:INDEX], like A")
    i.add_argument("--steps", type=int, default=8,
                   help="motions from A's reconstruction to B's, both included (default 8)")
    i.add_argument("--out", required=True, metavar="OUT.json|OUT.npy", help=OUT_HELP)
    _picture_arg(i)
    i.set_defaults(func=_interpolate)


def _model_arg(p) -> None:
    p.add_argument("--model", required=True, metavar="MODEL",
                   help="model file written by `bristle motion train`")


def _picture_arg(p) -> None:
    p.add_argument("--picture", metavar="P.png",
                   help="the motions drawn (default: OUT with .png)")


def _picture_path(args) -> Path:
    return Path(args.picture) if args.picture else Path(args.out).with_suffix(".png")


def _read(path: str):
    from bristle.replay_job import read_motions

    if Path(path).suffix.lower() == ".csv":
        raise CommandError(f"{path}: a Motive take: cut it into strokes first with `bristle "
                           f"mocap split`")
    return read_motions(path)[0]


def _writer(args):
    """The writer of --out's format, checked before any work is done."""
    from planner.brush_motions.motion_file import write_motion_file
    from planner.brush_motions.paper_layout import write_paper_motions

    suffix = Path(args.out).suffix.lower()
    if suffix == ".json":
        return lambda motions: write_motion_file(
            args.out, motions, {"made_by": f"bristle motion {args.motion_command}",
                                "model": str(args.model)})
    if suffix == ".npy":
        return lambda motions: write_paper_motions(args.out, motions)
    raise CommandError(f"--out {args.out}: expected a .json (bristle motion file) or .npy "
                       f"(the paper's layout) name")


def _load(path: str):
    from learn.motion_model.model_file import load_model
    return load_model(path)


def _train(args: argparse.Namespace) -> int:
    import sklearn.mixture  # noqa: F401  (fitted after training: missing, say so before it)
    import torch

    from learn.motion_model.comparison import figures_table, held_out_figures
    from learn.motion_model.generate import sample
    from learn.motion_model.model_file import motions_hash, save_model
    from learn.motion_model.network import MotionVAEConfig
    from learn.motion_model.pictures import motion_sheet
    from learn.motion_model.training import TrainConfig, train

    if args.threads:
        torch.set_num_threads(args.threads)
    motions = _read(args.motions)
    if len(motions) < MIN_MOTIONS:
        raise CommandError(f"{args.motions} holds {len(motions)} motion(s): training needs at "
                           f"least {MIN_MOTIONS} (a fifth of them is held out)")
    model_config = MotionVAEConfig(latent=args.latent, hidden=args.hidden)
    config = TrainConfig(epochs=args.epochs, seed=args.seed, split_seed=args.split_seed)
    start = time.perf_counter()
    result = train(motions, model_config, config)
    seconds = time.perf_counter() - start
    figures = held_out_figures(result.model, motions, result.train_idx, result.test_idx,
                               seed=args.seed)
    figures["train_seconds"] = seconds
    data = {"path": str(args.motions), "count": len(motions), "sha256": motions_hash(motions)}
    out = Path(args.out)
    save_model(out, result.model, config, (result.train_idx, result.test_idx), data, figures,
               result.history)
    picture = Path(args.picture) if args.picture else out.with_name(f"{out.stem}_samples.png")
    shown = min(6, len(result.test_idx))
    real = [(f"held-out #{i}", motions[i]) for i in result.test_idx[:shown]]
    made = [(f"sample {k}", m) for k, m in enumerate(sample(result.model, shown, args.seed))]
    motion_sheet(picture, real + made, columns=shown,
                 title=f"{shown} held-out motions (above) and {shown} samples (below), "
                       f"seed {args.seed}")
    print("\n".join(figures_table(figures)))
    print(f"trained in {seconds:.0f} s; wrote {out} and {picture}")
    return 0


def _sample(args: argparse.Namespace) -> int:
    from learn.motion_model.generate import sample
    from learn.motion_model.pictures import motion_sheet
    if args.n < 1:
        raise CommandError(f"-n {args.n}: need at least one sample")
    write = _writer(args)
    model = _load(args.model)
    motions = sample(model, args.n, args.seed)
    write(motions)
    panels = [(f"sample {k}", m) for k, m in enumerate(motions[:12])]
    picture = motion_sheet(_picture_path(args), panels, columns=6,
                           title=f"samples of {args.model} (seed {args.seed})")
    print(f"wrote {args.out} ({args.n} motions) and {picture}")
    return 0


def _reconstruct(args: argparse.Namespace) -> int:
    from learn.motion_model.generate import reconstruct
    from learn.motion_model.metrics import in_report_units, reconstruction_errors
    from learn.motion_model.model_file import motions_hash
    from learn.motion_model.pictures import motion_sheet

    write = _writer(args)
    model = _load(args.model)
    motions = _read(args.motions)
    vectors = model.normaliser.encode(motions)
    rebuilt = model.reconstruct_vectors(vectors)
    groups = {f"all {len(motions)}": range(len(motions))}
    if motions_hash(motions) == model.record.get("data", {}).get("sha256"):
        held_out = model.record["split"]["test"]
        groups[f"the model's {len(held_out)} held-out"] = held_out
    for name, idx in groups.items():
        idx = list(idx)
        e = in_report_units(reconstruction_errors([motions[i] for i in idx], rebuilt[idx],
                                                  model.normaliser))
        print(f"{name} motions: tip RMS {e['tip_rms_mm']:.2f} mm, orientation "
              f"{e['orientation_deg']:.2f} deg, frame count off by {e['frames_error']:.1f}")
    out = reconstruct(model, motions)
    write(out)
    panels = [pair for k in range(min(4, len(motions)))
              for pair in ((f"#{k}", motions[k]), (f"#{k} rebuilt", out[k]))]
    picture = motion_sheet(_picture_path(args), panels, columns=4,
                           title="motions and their reconstructions")
    print(f"wrote {args.out} ({len(out)} motions) and {picture}")
    return 0


def _interpolate(args: argparse.Namespace) -> int:
    from learn.motion_model.generate import interpolate
    from learn.motion_model.pictures import motion_sheet

    if args.steps < 2:
        raise CommandError(f"--steps {args.steps}: need at least 2 (the two ends)")
    write = _writer(args)
    model = _load(args.model)
    a, b = _motion_at(args.a), _motion_at(args.b)
    motions = interpolate(model, a, b, args.steps)
    write(motions)
    panels = [(f"A = {Path(args.a).name}", a)]
    panels += [(f"t = {k / (args.steps - 1):.2f}", m) for k, m in enumerate(motions)]
    panels += [(f"B = {Path(args.b).name}", b)]
    picture = motion_sheet(_picture_path(args), panels,
                           title="A, the latent line from A's reconstruction to B's, B")
    print(f"wrote {args.out} ({args.steps} motions) and {picture}")
    return 0


def _motion_at(spec: str):
    """FILE[:INDEX] -> that motion of the file (index 0 without one)."""
    path, sep, tail = spec.rpartition(":")
    if not sep or not tail.isdigit():
        path, tail = spec, "0"
    motions = _read(path)
    k = int(tail)
    if not 0 <= k < len(motions):
        raise CommandError(f"{spec}: {path} holds motions 0..{len(motions) - 1}")
    return motions[k]
