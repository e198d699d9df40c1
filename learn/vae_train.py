"""Training and held-out evaluation of the brushstroke VAE, deterministic for a seed.

Loss per image = BCE summed over the pixels of the model input + beta x KL(q(z|x) || N(0, I));
the optimiser (Adam) minimises its batch mean. Evaluation always uses beta = 1 (the ELBO)
and the last epoch's model (no model selection on the held-out images).

Beyond the paper's settings (200 epochs, batch 32, lr 5e-4) three defaults are added:

* mirror images: every epoch shows each training image as it is and mirrored left-right,
  up-down and both (`epoch_images`), so an epoch is 4 x 594 images and 75 Adam steps on
  the artist's strokes. With one random mirroring per image and epoch instead (an epoch of
  594 images) the full run ended at 58.12 nats (train 58.9) in 4.8 s per epoch; with all
  four, 56.49 (train 55.7) in 18 to 20 s per epoch (20.2 on average, with other work on
  the second core): the model underfits, and the extra steps are what helps. Without any
  mirroring the held-out -ELBO sat 8 to 10 nats above the training loss by epoch 40;
* random shifts of up to 2 pixels that keep all ink in the frame (with random mirroring:
  without them the held-out -ELBO pulls away from the training loss after epoch 80 and
  ends the 200 epochs at 59.46 against 55.3; with them at 58.12 against 58.9);
* a cosine decay of the learning rate from 5e-4 to 0 over the run (not measured apart).

The split is stratified by each image's irreducible nats (`vae_data.split_indices`). For a
quicker model, `--epochs 50` takes about the time the single-mirroring default took and
ends at 58.65 nats (IWAE 56.54; 14.6 s per epoch on two threads).

Tried on the artist's strokes and not adopted: held-out -ELBO after 30 epochs (before the
shifts; that default 64.8): KL warm-up over the first 10% 65.2, free bits of 1 nat per
latent 65.5, decoder without batch norm 73.2, weights averaged over the last ~100 steps
66.5; full 200-epoch runs with single random mirroring (default 58.12): widths 48..192
58.00 at 2.1 times the time per epoch. After training, batch-norm statistics recomputed
over the whole training set changed the -ELBO by 0.04 nats, and refitting each held-out
image's posterior (decoder fixed, 300 Adam steps) took 58.29 to 56.73: the amortisation
gap is small, so neither is used.
"""

from __future__ import annotations

import contextlib
import math
import os
import time
from dataclasses import dataclass, field

import numpy as np
import torch
from tqdm import tqdm

from learn import vae_data
from learn.vae import BrushVAE, ConfigError, VAEConfig, negative_elbo

#: The seed repository's CNN VAE, final test -ELBO as its script prints it (16x32 padded to
#: 32x32; its last partial test batch counts as zero): per image its recipe scores about 69
#: on this data (benchmarks/train_vae.py rebuilds it).
REFERENCE_NEG_ELBO = 54.3


@dataclass(frozen=True)
class TrainConfig:
    epochs: int = 200
    batch: int = 32
    lr: float = 5e-4
    beta: float = 1.0
    seed: int = 0  # weights, batch order and reparameterisation noise
    split_seed: int = 0  # the fixed 80/20 split
    test_fraction: float = 0.2
    stratify: bool = True  # held-out images drawn across the range of irreducible nats
    white: float = vae_data.WHITE
    schedule: str = "cosine"  # learning rate: "constant" or "cosine" (lr -> 0 at the end)
    flips: bool = True  # augment: every epoch holds each training image in its 4 mirror images
    shift: int = 2  # augment: each training image moved up to this many pixels each way (0: off)
    kl_warmup: float = 0.0  # fraction of the epochs over which the KL weight ramps 0 -> beta
    device: str = "auto"  # "auto" = CUDA when present, else "cpu"
    eval_samples: int = 10  # posterior draws averaged in the held-out -ELBO
    iw_samples: int = 100  # importance samples of the IWAE bound

    def __post_init__(self):
        if self.shift < 0:
            raise ConfigError(f"shift {self.shift}: expected a number of pixels >= 0")
        if self.epochs < 0 or self.batch < 2 or self.lr <= 0 or self.beta < 0:
            raise ConfigError(f"training needs epochs >= 0, batch >= 2, lr > 0, beta >= 0; got "
                             f"{self.epochs}, {self.batch}, {self.lr}, {self.beta}")
        if not 0.0 <= self.kl_warmup <= 1.0:
            raise ConfigError(f"kl_warmup {self.kl_warmup}: expected a fraction in [0, 1]")
        if self.schedule not in ("constant", "cosine"):
            raise ConfigError(f"schedule {self.schedule!r}: expected 'constant' or 'cosine'")


@dataclass
class TrainResult:
    model: BrushVAE
    metrics: dict
    history: list[dict] = field(default_factory=list)
    train_idx: np.ndarray | None = None
    test_idx: np.ndarray | None = None


def split_for(images: np.ndarray, config: TrainConfig):
    """The fixed (train_idx, test_idx) split `train` uses for these images and settings."""
    strata = None
    if config.stratify:
        strata = vae_data.irreducible_nats(1.0 - vae_data.clean_paper(images, config.white))
    return vae_data.split_indices(len(images), config.test_fraction, config.split_seed, strata)


def pick_device(name: str = "auto"):
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    return torch.device(name)


@contextlib.contextmanager
def deterministic():
    """Deterministic kernels for the duration (restores the previous setting)."""
    os.environ.setdefault("CUBLAS_WORKSPACE_CONFIG", ":4096:8")  # needed by CUDA matmuls
    was = torch.are_deterministic_algorithms_enabled()
    torch.use_deterministic_algorithms(True)
    try:
        yield
    finally:
        torch.use_deterministic_algorithms(was)


def train(images: np.ndarray, model_config: VAEConfig = VAEConfig(),
          config: TrainConfig = TrainConfig(), progress: bool = True) -> TrainResult:
    """Train on the fixed training split of `images` (N, h, w; 1 = white paper) and
    evaluate the last epoch's model on the held-out split."""
    data_size = tuple(images.shape[1:])
    ink = vae_data.to_ink(images, model_config.input_size, config.white)
    train_idx, test_idx = split_for(images, config)
    device = pick_device(config.device)
    history = []
    with deterministic():
        torch.manual_seed(config.seed)
        model = BrushVAE(model_config).to(device)
        gen = torch.Generator(device=device).manual_seed(config.seed)
        x_train = torch.from_numpy(ink[train_idx]).to(device)
        x_test = torch.from_numpy(ink[test_idx]).to(device)
        with torch.no_grad():  # start from the mean ink, not from p = 0.5 everywhere
            p = x_train.mean().clamp(1e-4, 0.5)
            model.to_logits.bias.fill_(float(torch.log(p / (1 - p))))
        opt = torch.optim.Adam(model.parameters(), lr=config.lr)
        sched = (torch.optim.lr_scheduler.CosineAnnealingLR(opt, max(1, config.epochs))
                 if config.schedule == "cosine" else None)
        shown = epoch_images(x_train, config)
        bar = tqdm(range(config.epochs), desc="vae train", unit="epoch", disable=not progress)
        for epoch in bar:
            t0 = time.perf_counter()
            loss = _train_epoch(model, opt, shown, config, gen, kl_weight(config, epoch))
            if sched is not None:
                sched.step()
            seconds = time.perf_counter() - t0
            test = neg_elbo_estimate(model, x_test, samples=1, seed=epoch)
            history.append({"epoch": epoch + 1, "train_loss": loss,
                            "test_neg_elbo": test, "seconds": seconds})
            bar.set_postfix(train=f"{loss:.1f}", test=f"{test:.1f}")
        metrics = evaluate(model, x_test, data_size, config)
    metrics.update(
        seconds_per_epoch=float(np.mean([h["seconds"] for h in history])) if history else 0.0,
        device=str(device), train_count=len(train_idx), test_count=len(test_idx),
        final_train_loss=history[-1]["train_loss"] if history else math.nan)
    return TrainResult(model=model.cpu(), metrics=metrics, history=history,
                       train_idx=train_idx, test_idx=test_idx)


def kl_weight(config: TrainConfig, epoch: int) -> float:
    """KL weight of a (0-based) training epoch: beta, ramped up linearly over the first
    `kl_warmup` of the run (a training schedule only: evaluation always uses beta = 1)."""
    ramp = config.kl_warmup * config.epochs
    return config.beta * min(1.0, (epoch + 1) / ramp) if ramp >= 1 else config.beta


def _train_epoch(model, opt, x, config: TrainConfig, gen, beta: float) -> float:
    """One pass over `x` (the epoch's images, `epoch_images`) in a seeded random order;
    returns the mean loss per image (at `beta`)."""
    model.train()
    order = torch.randperm(len(x), generator=gen, device=gen.device).to(x.device)
    total = 0.0
    for start in range(0, len(x), config.batch):
        idx = order[start:start + config.batch]
        if len(idx) < 2:  # batch norm needs two images
            continue
        xb = _shifted(x[idx], gen, config.shift) if config.shift else x[idx]
        logits, mu, logvar = model(xb, generator=gen)
        _, _, loss = negative_elbo(logits, xb, mu, logvar, beta)
        opt.zero_grad()
        loss.mean().backward()
        opt.step()
        total += float(loss.detach().sum())
    return total / len(x)


def epoch_images(x, config: TrainConfig):
    """What one epoch shows (N, 1, H, W): the training images, and with `flips` also each
    mirrored left-right, up-down and both (a stroke's mirror image is a stroke the artist
    could have painted: the data holds all directions), so 4N images."""
    if not config.flips:
        return x
    return torch.cat([x, x.flip(3), x.flip(2), x.flip(2).flip(3)])


def _shifted(x, gen, most: int):
    """Each image moved by up to `most` pixels along each axis, at random but never so far
    that ink leaves the frame: the same stroke placed a little differently in its crop
    (half the artist's strokes have their ink centred within 2 pixels of the frame's centre,
    so a 2-pixel move keeps them among the others)."""
    n, _, h, w = x.shape
    ink = x[:, 0] > 0
    moves = []
    for axis, size in ((2, h), (1, w)):  # rows: any ink along the columns, and vice versa
        used = ink.any(axis)
        first = used.int().argmax(1)
        last = size - 1 - used.flip(1).int().argmax(1)
        lo = torch.clamp(-first, min=-most).where(used.any(1), 0)
        hi = torch.clamp(size - 1 - last, max=most).where(used.any(1), 0)
        u = torch.rand(n, generator=gen, device=gen.device).to(x.device)
        moves.append(torch.minimum(lo + (u * (hi - lo + 1)).long(), hi))
    rows = (torch.arange(h, device=x.device) - moves[0][:, None]) % h
    cols = (torch.arange(w, device=x.device) - moves[1][:, None]) % w
    picked = x[torch.arange(n, device=x.device)[:, None, None], 0, rows[:, :, None],
               cols[:, None, :]]
    return picked[:, None]


def neg_elbo_estimate(model, x, samples: int = 10, seed: int = 0,
                      core: tuple[int, int] | None = None) -> float:
    """Held-out -ELBO, nats per image: single-sample BCE + KL averaged over `samples`
    posterior draws per image (an unbiased estimate of the ELBO, not a tighter bound).
    `core` = (h, w): count only the central h x w pixels' BCE (the unpadded data)."""
    model.eval()
    gen = torch.Generator(device=x.device).manual_seed(seed)
    totals = []
    with torch.no_grad():
        for _ in range(samples):
            logits, mu, logvar = model(x, generator=gen)
            if core is not None:
                logits, target = vae_data.unpad(logits, core), vae_data.unpad(x, core)
            else:
                target = x
            _, _, nelbo = negative_elbo(logits, target, mu, logvar)
            totals.append(nelbo)
    return float(torch.stack(totals).mean())


def iwae_nll(model, x, samples: int = 100, seed: int = 0) -> float:
    """Importance-weighted bound on -log p(x) with `samples` draws from q(z|x): nats per
    image, never above the -ELBO (Burda et al. 2016)."""
    model.eval()
    gen = torch.Generator(device=x.device).manual_seed(seed)
    out = []
    with torch.no_grad():
        for xi in x.split(16):
            mu, logvar = model.encode(xi)
            std = torch.exp(0.5 * logvar)
            logw = []
            for _ in range(samples):
                eps = torch.randn(mu.shape, generator=gen, device=mu.device)
                z = mu + eps * std
                bce, _, _ = negative_elbo(model.decode(z), xi, mu, logvar)
                log_pz = -0.5 * (z ** 2 + math.log(2 * math.pi)).sum(1)
                log_qz = -0.5 * (eps ** 2 + logvar + math.log(2 * math.pi)).sum(1)
                logw.append(-bce + log_pz - log_qz)
            lw = torch.stack(logw)
            out.append(-(torch.logsumexp(lw, 0) - math.log(samples)))
    return float(torch.cat(out).mean())


def reconstruct(model, x) -> np.ndarray:
    """Mean reconstructions sigmoid(decode(mu)) of ink batches, as ink (N, H, W)."""
    model.eval()
    with torch.no_grad():
        mu, _ = model.encode(x)
        return torch.sigmoid(model.decode(mu))[:, 0].cpu().numpy()


def evaluate(model, x_test, data_size: tuple[int, int], config: TrainConfig) -> dict:
    """Held-out metrics. -ELBO in two conventions: summed over the model input (padded
    rows included when the input is larger than the data) and over the data pixels only.
    MSE and SSIM compare mean reconstructions with the cleaned originals, 1 = white."""
    from skimage.metrics import structural_similarity

    model.eval()
    with torch.no_grad():
        logits, mu, logvar = model(x_test, generator=torch.Generator(
            device=x_test.device).manual_seed(1))
        bce, kl, _ = negative_elbo(logits, x_test, mu, logvar)
    truth = 1.0 - vae_data.unpad(x_test[:, 0].cpu().numpy(), data_size)
    recon = 1.0 - vae_data.unpad(reconstruct(model, x_test), data_size)
    ssim = [structural_similarity(t, r, data_range=1.0) for t, r in zip(truth, recon)]
    return {
        "neg_elbo": neg_elbo_estimate(model, x_test, config.eval_samples, seed=2),
        "neg_elbo_data_pixels": neg_elbo_estimate(model, x_test, config.eval_samples,
                                                  seed=2, core=data_size),
        "iwae_nll": iwae_nll(model, x_test, config.iw_samples, seed=3),
        "bce": float(bce.mean()), "kl": float(kl.mean()),
        "mse": float(np.mean((truth - recon) ** 2)), "ssim": float(np.mean(ssim)),
        "irreducible_bce": float(vae_data.irreducible_nats(1.0 - truth).mean()),
        "input_size": list(model.config.input_size), "data_size": list(data_size),
        "elbo_estimator": f"single-sample BCE+KL averaged over {config.eval_samples} "
                          f"posterior draws; iwae_nll: {config.iw_samples} importance samples",
        "reference_neg_elbo": REFERENCE_NEG_ELBO,
    }
