"""The motion VAE's default training on the artist's 347 recorded motions, against PCA and
the mean motion trained and scored in the same run on the same split.

Runs `bristle motion train` with its defaults (latent 8, 1500 epochs, fixed stratified
80/20 split) on ../shared/data/motions_60x6.npy, then prints from the model file:
- held-out reconstruction (posterior mean): tip path RMS (mm) and mean orientation error
  (deg) over every valid frame, and the frame-count error, for the VAE, PCA with the same
  latent size and the mean motion;
- generated against held-out motions, as many of each: the 1-NN two-sample accuracy with its
  chance level and the 95 % range of label permutations, for the VAE's samples (drawn from
  its latent mixture), its samples from the single Gaussian with the mixture's moments and
  from the N(0, I) prior, PCA's Gaussian samples,
  and the training motions (real against real), repeated over `--sample-seeds` seeds;
- jerk (mm per frame^3: median, 90th percentile) and tilt (deg: 5th, median, 95th
  percentile) of each against the held-out motions;
- the training and wall times.
--ablation also trains the same model without augmentation on the same split.

    python benchmarks/train_motion_model.py [--out out/motion_bench] [--threads 1]
                                            [--latent 8] [--epochs 1500] [--ablation]
                                            [--report]

--report prints the table of a finished run in --out again without training.
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import torch

from bristle.cli import main as bristle
from learn.motion_model.comparison import SAMPLERS, figures_table
from learn.motion_model.generate import sample
from learn.motion_model.metrics import in_report_units, reconstruction_errors
from learn.motion_model.model_file import load_model
from learn.motion_model.training import TrainConfig, train
from learn.motion_model.two_sample import nearest_neighbour_test
from planner.brush_motions.paper_layout import read_paper_motions

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "motions_60x6.npy"


def sample_seed_spread(model, motions, seeds: int) -> list[float]:
    """1-NN accuracies of the VAE's samples against the held-out motions, one per seed."""
    test = [motions[i] for i in model.record["split"]["test"]]
    real = model.normaliser.encode(test)
    return [nearest_neighbour_test(model.normaliser.encode(sample(model, len(test), s)), real,
                                   permutations=200, seed=s).accuracy for s in range(seeds)]


def without_augmentation(model, motions) -> tuple[dict, float]:
    """The same network trained on the same split with no augmentation: held-out errors."""
    config = replace(TrainConfig(**model.record["training"]), rotate=0.0, shift=0.0, warp=0.0)
    split = (model.record["split"]["train"], model.record["split"]["test"])
    start = time.perf_counter()
    result = train(motions, model.network.config, config, split=split, progress=False)
    seconds = time.perf_counter() - start
    test = [motions[i] for i in split[1]]
    vectors = result.model.reconstruct_vectors(result.model.normaliser.encode(test))
    return in_report_units(reconstruction_errors(test, vectors, result.model.normaliser)), seconds


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(DATA))
    ap.add_argument("--out", default="out/motion_bench", help="folder for the model")
    ap.add_argument("--threads", type=int, default=1, help="torch CPU threads (default 1)")
    ap.add_argument("--latent", type=int, default=8)
    ap.add_argument("--epochs", type=int, default=1500)
    ap.add_argument("--sample-seeds", type=int, default=5,
                    help="sample seeds of the repeated two-sample test (default 5)")
    ap.add_argument("--ablation", action="store_true",
                    help="also train without augmentation on the same split")
    ap.add_argument("--report", action="store_true", help="only print the table of --out")
    args = ap.parse_args()
    if not Path(args.data).is_file():
        print(f"skipped: {args.data} is absent (see shared/data/README.md)")
        return 0
    torch.set_num_threads(args.threads)
    model_path = Path(args.out) / "model.pt"
    wall = None
    if not args.report:
        start = time.perf_counter()
        status = bristle(["motion", "train", args.data, "--out", str(model_path),
                          "--threads", str(args.threads), "--latent", str(args.latent),
                          "--epochs", str(args.epochs)])
        wall = time.perf_counter() - start
        if status:
            return status
        print()
    model = load_model(model_path)
    motions = read_paper_motions(args.data)
    figures = model.record["figures"]
    if args.report:
        print("\n".join(figures_table(figures)))
    spread = sample_seed_spread(model, motions, args.sample_seeds)
    vae_test = figures["generation"]["two_sample_1nn"]["vae"]
    print(f"\n{SAMPLERS['vae']} over sample seeds 0..{args.sample_seeds - 1}: 1-NN accuracy "
          f"{100 * np.mean(spread):.1f} % mean, {100 * min(spread):.1f} .. "
          f"{100 * max(spread):.1f} % (chance {100 * vae_test['chance']:.1f} %)")
    if args.ablation:
        errors, seconds = without_augmentation(model, motions)
        print(f"without augmentation, same split: tip RMS {errors['tip_rms_mm']:.2f} mm, "
              f"orientation {errors['orientation_deg']:.2f} deg ({seconds:.0f} s)")
    print(f"training {figures['train_seconds']:.0f} s on {args.threads} thread(s)"
          + ("" if wall is None else f"; wall time (train, baselines, figures, picture) "
                                     f"{wall:.0f} s"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
