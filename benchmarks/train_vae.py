"""The brushstroke VAE's full default training on the artist's 742 strokes, against the seed.

Runs `bristle vae train` with its defaults (200 epochs, batch 32, Adam 5e-4, latent 8, fixed
80/20 split, every training image in its four mirror images each epoch, shifted) on
../shared/data/brush_strokes_16x32.npy and prints its held-out figures beside:
- the seed repository's CNN VAE: its recorded final test figure, 54.3 (the same data padded
  with white rows to 32 x 32, pixels above 0.9 set to white, BCE summed + KL), and its
  recipe rebuilt and trained in the same run on the same split (`seed_vae.py`; --seed-epochs
  0 skips it), scored per image by bristle's estimator and as the seed's script prints.
  The two differ: its script builds the test loader with drop_last=True and divides the
  summed batch losses by all held-out images, so the last partial batch counts as zero.
  Rebuilt here, the recipe printed 54.3 to 55.0 in four runs while scoring 68.2 to 69.8
  nats per image; only a batch of 32 or more reproduces the printed 54.3 (with 16 it prints
  about 67). So 54.3 is a figure in the printed convention, and the table gives this
  model's figure in both;
- the goal of this project (0.9 x 54.3: 48.9);
- two baselines computed here on the same split: the irreducible part of the summed BCE
  (the held-out images' own pixel entropy, which no model can go below) and a model with no
  latent at all (independent Bernoulli pixels at the training set's mean ink).

    python benchmarks/train_vae.py [--epochs 200] [--threads 1] [--out out/vae_bench]
                                   [--input-size 32x32] [--seed-epochs 250] [--report]

--report prints the table of a finished run in --out again without training.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch

from bristle.cli import main as bristle
from common.atomic import atomic_path
from learn import vae_data
from learn.vae_checkpoint import load_checkpoint
from learn.vae_train import REFERENCE_NEG_ELBO
from seed_vae import printed_test_loss, seed_baseline

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "brush_strokes_16x32.npy"
GOAL = round(0.9 * REFERENCE_NEG_ELBO, 1)
#: Mean held-out pixel entropy of a random 80/20 split of the artist's strokes (measured over
#: 200 split seeds: 26.9 +- 2.2 nats); the seed repository's split was random and unrecorded.
FLOOR_RANDOM = 26.9


def baselines(images: np.ndarray, test_idx: np.ndarray) -> dict:
    """Entropy floor and the no-latent model on the held-out images, ink scale, unpadded."""
    ink = 1.0 - vae_data.clean_paper(images)
    test = ink[test_idx]
    p = np.clip(np.delete(ink, test_idx, axis=0).mean(axis=0), 1e-7, 1 - 1e-7)
    no_latent = -(test * np.log(p) + (1 - test) * np.log(1 - p)).reshape(len(test), -1).sum(1)
    return {"entropy_floor": float(vae_data.irreducible_nats(test).mean()),
            "no_latent": float(no_latent.mean())}


def printed_as_the_seed(model_dir: Path, images: np.ndarray, test_idx: np.ndarray) -> float:
    """The trained model's held-out figure in the seed script's convention (`seed_vae`):
    what its script would print for this model on the same held-out images."""
    trained = load_checkpoint(model_dir)
    x = vae_data.to_ink(images[test_idx], trained.model.config.input_size, trained.white)
    return printed_test_loss(trained.model, torch.from_numpy(x), torch.Generator().manual_seed(0))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(DATA))
    ap.add_argument("--out", default="out/vae_bench", help="model folder to write")
    ap.add_argument("--epochs", type=int, default=200)
    ap.add_argument("--threads", type=int, default=1, help="torch CPU threads (default 1)")
    ap.add_argument("--input-size", help="e.g. 32x32: pad like the seed repository did")
    ap.add_argument("--seed-epochs", type=int, default=250,
                    help="epochs of the seed's recipe trained as the baseline (0: skip it)")
    ap.add_argument("--report", action="store_true", help="only print the table of --out")
    args = ap.parse_args()
    if not Path(args.data).is_file():
        print(f"skipped: {args.data} is absent (see shared/data/README.md)")
        return 0
    images = np.load(args.data)
    torch.set_num_threads(args.threads)
    cmd = ["vae", "train", args.data, "--out", args.out, "--epochs", str(args.epochs),
           "--threads", str(args.threads)]
    if args.input_size:
        cmd += ["--input-size", args.input_size]
    wall = None
    if not args.report:
        start = time.perf_counter()
        status = bristle(cmd)
        wall = time.perf_counter() - start
        if status:
            return status
    m = json.loads((Path(args.out) / "metrics.json").read_text())["metrics"]
    info = json.loads((Path(args.out) / "config.json").read_text())
    test_idx = np.array(info["data"]["test_indices"])
    base = baselines(images, test_idx)
    seed_file = Path(args.out) / "seed_baseline.json"
    if not args.report:
        seed_file.unlink(missing_ok=True)  # a previous run's, not this model's baseline
        if args.seed_epochs > 0:
            start = time.perf_counter()
            seed = seed_baseline(images, np.setdiff1d(np.arange(len(images)), test_idx),
                                 test_idx, epochs=args.seed_epochs)
            seed["minutes"] = (time.perf_counter() - start) / 60
            with atomic_path(seed_file) as tmp:
                tmp.write_text(json.dumps(seed, indent=1))
    seed = json.loads(seed_file.read_text()) if seed_file.is_file() else None
    ours_printed = printed_as_the_seed(Path(args.out), images, test_idx)
    padded = m["input_size"] != m["data_size"]
    floor = base["entropy_floor"]

    def here(key: str, fmt: str = "{:.2f}") -> str:  # the seed's recipe, trained in this run
        return "-" if seed is None else fmt.format(seed[key])

    def met(value: float) -> str:
        return "met" if value <= GOAL else "NOT met"

    rows = [
        ("held-out -ELBO, nats/image (model input)", here("neg_elbo", "{:.2f} (32x32)"),
         f"{m['neg_elbo']:.2f} ({'x'.join(map(str, m['input_size']))})"),
        ("held-out -ELBO, data pixels only (16x32)", here("neg_elbo_data_pixels"),
         f"{m['neg_elbo_data_pixels']:.2f}"),
        ("  of which BCE / KL", "-", f"{m['bce']:.2f} / {m['kl']:.2f}"),
        ("held-out IWAE bound on -log p(x), 100 samples", "-", f"{m['iwae_nll']:.2f}"),
        ("held-out, as the seed's script prints it",
         f"{REFERENCE_NEG_ELBO:.1f} recorded; " + here("printed", "{:.2f} here"),
         f"{ours_printed:.2f} (full batches of 32 over all {len(test_idx)})"),
        *([] if seed is None else [
            ("this model against the seed's recipe", "-",
             f"{100 * (1 - m['neg_elbo'] / seed['neg_elbo']):.1f}% lower per image, "
             f"{100 * (1 - ours_printed / seed['printed']):.1f}% as printed")]),
        (f"goal: 0.9 x the printed {REFERENCE_NEG_ELBO}", f"{GOAL:.1f}",
         f"{met(m['neg_elbo'])} per image, {met(ours_printed)} as the seed's script prints"),
        ("baseline: no latent (mean-ink pixels)", "-", f"{base['no_latent']:.2f}"),
        ("floor: held-out pixel entropy (BCE >=)", f"{FLOOR_RANDOM:.1f} +- 2.2 (random split)",
         f"{floor:.2f}"),
        ("-ELBO above the floor", "-" if seed is None else f"{seed['neg_elbo'] - floor:.2f}",
         f"{m['neg_elbo'] - floor:.2f}"),
        ("reconstruction MSE / SSIM", "-", f"{m['mse']:.5f} / {m['ssim']:.4f}"),
        ("time per epoch", "-", f"{m['seconds_per_epoch']:.2f} s on {m['device']}"),
    ]
    if seed is not None:
        rows.append(("the seed's recipe here", f"{seed['epochs']} epochs, latent {seed['latent']}",
                     f"{seed['minutes']:.1f} min"))
    if wall is not None:
        rows.append(("wall time (train + evaluation + pictures)", "-", f"{wall / 60:.1f} min"))
    print()
    print(f"{'figure':48s} {'seed repository':27s} this run")
    print(f"{'':48s} {'(its recipe, same split)':27s}")
    for name, ref, ours in rows:
        print(f"{name:48s} {ref:27s} {ours}")
    if not padded:
        print("(16x32 input, no padding. As a model of the seed repository's 32x32 padded "
              "images that knows the 512 padding pixels are white, this model scores the same: "
              "the padding costs 0 nats.)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
