"""Training the motion VAE on a fixed split, deterministic for a seed.

The split (`split_for`) holds out `test_fraction` of the motions, stratified by tip path
length (the recorded paths run from about 11 to 307 mm, heavy-tailed, so a plain random
split can hold out most of the long strokes); its indices go into the model file. The
normaliser is fitted on the training motions only. Every epoch shows each training motion
once, as a fresh random variant (`augmentation`), in a seeded random order; Adam with a
cosine decay of the learning rate to 0; the last epoch's model is kept (no model selection
on the held-out motions). Loss per motion: Gaussian NLL with the batch's own mean squared
error as the variance (`network`) + KL. `kl_warmup` ramps the KL weight up from 0; it is
off by default: over the first 20 % of 500 epochs it gave 5.30 mm / 5.30 deg held-out
against 5.22 / 5.65 without, no clear gain. 1500 epochs rather than 500: the same held-out
errors (5.19 / 5.79 against 5.22 / 5.65), but the decoder's frame-to-frame ripple settles,
so sampled paths are as smooth as the recorded ones (median jerk 0.90 mm per frame^3 against
1.63 after 500 epochs; the held-out motions' 0.89).

Same seed, same data, same thread count: the same weights (torch's deterministic
algorithms; weights, batch order and reparameterisation noise from `seed`, the augmentation
from a numpy generator seeded with it too). CPU only: the model is small (0.42 M
weights); the default 1500 epochs on the artist's motions take 77 s on one thread.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import torch
from tqdm import tqdm

from learn.motion_model.augmentation import augment
from learn.motion_model.latent_mixture import LatentMixture
from learn.motion_model.network import MotionVAE, MotionVAEConfig, negative_elbo
from learn.motion_model.representation import Normaliser, to_sequences
from learn.motion_model.trained import TrainedMotionModel
from learn.vae_data import split_indices
from learn.vae_train import deterministic


@dataclass(frozen=True)
class TrainConfig:
    epochs: int = 1500
    batch: int = 32
    lr: float = 1e-3
    seed: int = 0  # weights, batch order, noise and augmentation
    split_seed: int = 0  # the fixed held-out split
    test_fraction: float = 0.2
    rotate: float = math.radians(30.0)  # augment: turns about the paper normal, rad
    shift: float = 0.005  # augment: moves in the paper plane, m
    warp: float = 0.3  # augment: re-timing strength (0: off)
    kl_warmup: float = 0.0  # fraction of the epochs over which the KL weight ramps 0 -> 1
    eval_samples: int = 10  # posterior draws averaged in the held-out -ELBO

    def __post_init__(self):
        if self.epochs < 0 or self.batch < 1 or self.lr <= 0:
            raise ValueError(f"training needs epochs >= 0, batch >= 1, lr > 0; got "
                             f"{self.epochs}, {self.batch}, {self.lr}")
        if self.rotate < 0 or self.shift < 0 or not 0 <= self.warp < 1:
            raise ValueError(f"augmentation needs rotate >= 0, shift >= 0, 0 <= warp < 1; "
                             f"got {self.rotate}, {self.shift}, {self.warp}")
        if not 0.0 <= self.kl_warmup <= 1.0:
            raise ValueError(f"kl_warmup {self.kl_warmup}: expected a fraction in [0, 1]")


@dataclass
class TrainResult:
    model: TrainedMotionModel
    history: list[dict] = field(default_factory=list)
    train_idx: np.ndarray | None = None
    test_idx: np.ndarray | None = None


def path_lengths(motions) -> np.ndarray:
    """(N,) tip path lengths, m."""
    return np.array([np.linalg.norm(np.diff(m.p, axis=0), axis=1).sum() for m in motions])


def split_for(motions, config: TrainConfig) -> tuple[np.ndarray, np.ndarray]:
    """The fixed (train_idx, test_idx) split, stratified by tip path length."""
    return split_indices(len(motions), config.test_fraction, config.split_seed,
                         strata=path_lengths(motions))


def kl_weight(config: TrainConfig, epoch: int) -> float:
    """KL weight of a (0-based) epoch: 1, ramped up linearly over the first `kl_warmup`."""
    ramp = config.kl_warmup * config.epochs
    return min(1.0, (epoch + 1) / ramp) if ramp >= 1 else 1.0


def train(motions, model_config: MotionVAEConfig = MotionVAEConfig(),
          config: TrainConfig = TrainConfig(), split=None,
          progress: bool = True) -> TrainResult:
    """Train on the training part of `motions` (BrushMotions) and keep the last epoch's
    model. `split` = (train_idx, test_idx) reuses a stored split; default `split_for`."""
    train_idx, test_idx = split if split is not None else split_for(motions, config)
    train_idx, test_idx = np.asarray(train_idx, dtype=int), np.asarray(test_idx, dtype=int)
    if len(train_idx) < 2 or len(np.intersect1d(train_idx, test_idx)):
        raise ValueError("the split needs at least 2 training motions and no motion in both "
                         "parts")
    sequences, lengths = to_sequences([motions[i] for i in train_idx], model_config.frames)
    normaliser = Normaliser.fit(sequences, lengths)
    rng = np.random.default_rng(config.seed)
    history = []
    with deterministic():
        torch.manual_seed(config.seed)
        network = MotionVAE(model_config)
        gen = torch.Generator().manual_seed(config.seed)
        opt = torch.optim.Adam(network.parameters(), lr=config.lr)
        sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, max(1, config.epochs))
        bar = tqdm(range(config.epochs), desc="motion train", unit="epoch",
                   disable=not progress)
        for epoch in bar:
            t0 = time.perf_counter()
            varied = augment(sequences, rng, config.rotate, config.shift, config.warp)
            shown = torch.as_tensor(normaliser.to_vectors(varied, lengths), dtype=torch.float32)
            loss = _train_epoch(network, opt, shown, config, gen, kl_weight(config, epoch))
            sched.step()
            history.append({"epoch": epoch + 1, "train_loss": loss,
                            "seconds": time.perf_counter() - t0})
            bar.set_postfix(loss=f"{loss:.1f}")
        x_train = torch.as_tensor(normaliser.to_vectors(sequences, lengths), dtype=torch.float32)
        variance = sample_mse(network, x_train, config.eval_samples, seed=1)
        latents = fit_latents(network, x_train, config.seed)
    model = TrainedMotionModel(network=network, normaliser=normaliser, variance=variance,
                               latents=latents)
    return TrainResult(model=model, history=history, train_idx=train_idx, test_idx=test_idx)


def _train_epoch(network, opt, x, config: TrainConfig, gen, beta: float) -> float:
    """One pass over `x` in a seeded random order; the mean loss per motion (at `beta`)."""
    network.train()
    order = torch.randperm(len(x), generator=gen)
    total = 0.0
    for start in range(0, len(x), config.batch):
        xb = x[order[start:start + config.batch]]
        recon, mu, logvar = network(xb, generator=gen)
        variance = ((recon - xb) ** 2).mean().detach()
        _, _, loss = negative_elbo(recon, xb, mu, logvar, variance, beta)
        opt.zero_grad()
        loss.mean().backward()
        opt.step()
        total += float(loss.detach().sum())
    return total / len(x)


def sample_mse(network, x, samples: int, seed: int) -> float:
    """Mean squared error per number of single-posterior-sample reconstructions of `x`,
    averaged over `samples` draws: the decoder variance that maximises their ELBO."""
    network.eval()
    gen = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        return float(np.mean([float(((network(x, generator=gen)[0] - x) ** 2).mean())
                              for _ in range(max(1, samples))]))


def fit_latents(network, x, seed: int) -> LatentMixture:
    """The Gaussian mixture `TrainedMotionModel` samples from, fitted to the posteriors
    q(z|x) of the motions `x` (`latent_mixture`)."""
    network.eval()
    with torch.no_grad():
        mu, logvar = (t.numpy().astype(np.float64) for t in network.encode(x))
    return LatentMixture.fit(mu, float(np.exp(logvar).mean()), seed)


def held_out_neg_elbo(model: TrainedMotionModel, vectors: np.ndarray, samples: int = 10,
                      seed: int = 2) -> dict:
    """Held-out -ELBO per motion (nats; Gaussian NLL at the training variance + KL),
    averaged over `samples` posterior draws, with its two parts."""
    x = torch.as_tensor(vectors, dtype=torch.float32)
    gen = torch.Generator().manual_seed(seed)
    model.network.eval()
    parts = []
    with torch.no_grad():
        for _ in range(max(1, samples)):
            recon, mu, logvar = model.network(x, generator=gen)
            nll, kl, _ = negative_elbo(recon, x, mu, logvar, model.variance)
            parts.append((float(nll.mean()), float(kl.mean())))
    nll, kl = np.mean(parts, axis=0)
    return {"neg_elbo": float(nll + kl), "nll": float(nll), "kl": float(kl)}
