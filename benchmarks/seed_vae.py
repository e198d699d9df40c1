"""The seed repository's CNN VAE recipe, rebuilt here as the baseline of `train_vae.py`.

The seed repository (github.com/Ardibid/ArtisticStyleRoboticPainting, python_files/) reports
a final test -ELBO of 54.3 nats per image on the artist's 16 x 32 strokes, and the goal of
bristle's VAE is stated against that figure. This module trains the same recipe on
bristle's fixed split, so that the two models are compared on the same held-out images
with the same estimator. The recipe, as the seed's scripts describe it:

- images padded with 8 white rows above and below to 32 x 32, pixels above 0.9 set to
  white, read through an 8-bit grey image (so quantised down to multiples of 1/255), each
  mirrored left-right at random every time it is drawn, in training and in the test;
- encoder: 3 x 3 convolutions 1 -> 16 (stride 1) -> 32 -> 64 (stride 2), each followed by a
  LeakyReLU (slope 0.2), then linear 4096 -> 512 -> 256 (LeakyReLU) -> mean and log-variance;
- decoder: linear latent -> 256 -> 512 (each LeakyReLU, then batch norm) -> 4096
  (LeakyReLU) as 64 x 8 x 8; batch norm, 4 x 4 transposed convolution to 32 channels at
  16 x 16, LeakyReLU, batch norm, the same to 16 channels at 32 x 32, LeakyReLU, batch norm,
  1 x 1 convolution to logits; convolution weights N(0, 0.02), batch-norm scales N(1, 0.02);
- loss: BCE summed over the 1,024 pixels plus KL, both averaged over the batch; Adam at
  1e-3, the last partial batch dropped, 250 epochs; the last epoch counts;
- batch size and latent size: not recorded (the scripts take them as arguments); 32 here
  (only a batch of 32 or more reproduces the printed 54.3, see the benchmark) and 16 (what
  the scripts' comments say).

Its script prints the test loss as the sum over the test loader's full batches of batch
mean x batch size, divided by all held-out images, with the last partial batch dropped:
the images of that batch count as zero. `seed_baseline` scores the model both ways.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn
from tqdm import tqdm

from learn import vae_data
from learn.vae import negative_elbo
from learn.vae_train import neg_elbo_estimate

INPUT = (32, 32)
LATENT = 16
EPOCHS = 250
BATCH = 32
LR = 1e-3


class SeedVAE(nn.Module):
    """The seed's ConvVAE (module notes), with bristle's model interface: ink in (1 = ink),
    ink logits out. The seed's network sees white paper as 1, so the input is flipped on
    the way in and the logits on the way out (BCE(l, x) = BCE(-l, 1 - x): the same model)."""

    def __init__(self, latent: int = LATENT):
        super().__init__()
        act = nn.LeakyReLU(0.2)
        self.features = nn.Sequential(
            nn.Conv2d(1, 16, 3, 1, 1), act, nn.Conv2d(16, 32, 3, 2, 1), act,
            nn.Conv2d(32, 64, 3, 2, 1), act, nn.Flatten(),
            nn.Linear(4096, 512), act, nn.Linear(512, 256), act)
        self.mu, self.logvar = nn.Linear(256, latent), nn.Linear(256, latent)
        self.expand = nn.Sequential(
            nn.Linear(latent, 256), act, nn.BatchNorm1d(256),
            nn.Linear(256, 512), act, nn.BatchNorm1d(512), nn.Linear(512, 4096), act)
        self.draw = nn.Sequential(
            nn.BatchNorm2d(64), nn.ConvTranspose2d(64, 32, 4, 2, 1), act,
            nn.BatchNorm2d(32), nn.ConvTranspose2d(32, 16, 4, 2, 1), act,
            nn.BatchNorm2d(16), nn.Conv2d(16, 1, 1))
        for m in self.modules():
            if isinstance(m, (nn.Conv2d, nn.ConvTranspose2d)):
                nn.init.normal_(m.weight, 0.0, 0.02)
            elif isinstance(m, (nn.BatchNorm1d, nn.BatchNorm2d)):
                nn.init.normal_(m.weight, 1.0, 0.02)
                nn.init.zeros_(m.bias)

    def encode(self, x):
        h = self.features(1.0 - x)
        return self.mu(h), self.logvar(h)

    def decode(self, z):
        return -self.draw(self.expand(z).view(-1, 64, 8, 8))

    def forward(self, x, generator: torch.Generator | None = None):
        mu, logvar = self.encode(x)
        eps = torch.randn(mu.shape, generator=generator, dtype=mu.dtype)
        return self.decode(mu + eps * torch.exp(0.5 * logvar)), mu, logvar


def quantised(ink: torch.Tensor) -> torch.Tensor:
    """Ink as the seed's loader delivers it: the white-is-1 grey floored to 8 bits."""
    return 1.0 - torch.floor((1.0 - ink) * 255.0) / 255.0


def mirrored(x: torch.Tensor, gen: torch.Generator) -> torch.Tensor:
    """Each image mirrored left-right with probability 1/2."""
    flip = torch.rand(len(x), generator=gen) < 0.5
    return torch.where(flip[:, None, None, None], x.flip(-1), x)


def printed_test_loss(model, x_test: torch.Tensor, gen: torch.Generator,
                      batch: int = BATCH) -> float:
    """The seed script's test figure (module notes): full batches only, over all images."""
    model.eval()
    x = mirrored(quantised(x_test), gen)
    total = 0.0
    with torch.no_grad():
        for i in range(0, len(x) - batch + 1, batch):
            logits, mu, logvar = model(x[i:i + batch], generator=gen)
            total += float(negative_elbo(logits, x[i:i + batch], mu, logvar)[2].mean()) * batch
    return total / len(x)


def seed_baseline(images: np.ndarray, train_idx, test_idx, epochs: int = EPOCHS,
                  latent: int = LATENT, seed: int = 0, progress: bool = True) -> dict:
    """Train the seed's recipe on images[train_idx] (N, 16, 32; 1 = white) and score its
    last epoch on images[test_idx]: as its script prints, and per image by bristle's
    estimator on the 32 x 32 input and on the 16 x 32 data pixels."""
    data_size = tuple(images.shape[1:])
    ink = torch.from_numpy(vae_data.to_ink(images, INPUT))
    x_train, x_test = quantised(ink[train_idx]), ink[test_idx]
    torch.manual_seed(seed)
    gen = torch.Generator().manual_seed(seed)
    model = SeedVAE(latent)
    opt = torch.optim.Adam(model.parameters(), lr=LR)
    for _ in tqdm(range(epochs), desc="seed recipe", unit="epoch", disable=not progress):
        model.train()
        shown = mirrored(x_train[torch.randperm(len(x_train), generator=gen)], gen)
        for i in range(0, len(shown) - BATCH + 1, BATCH):
            x = shown[i:i + BATCH]
            logits, mu, logvar = model(x, generator=gen)
            bce, kl, _ = negative_elbo(logits, x, mu, logvar)
            loss = bce.mean() + kl.mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
    return {"printed": printed_test_loss(model, x_test, gen),
            "neg_elbo": neg_elbo_estimate(model, x_test, 10, seed=2),
            "neg_elbo_data_pixels": neg_elbo_estimate(model, x_test, 10, seed=2, core=data_size),
            "epochs": epochs, "latent": latent, "test_count": len(test_idx)}
