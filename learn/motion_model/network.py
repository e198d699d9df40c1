"""The motion VAE: a multilayer perceptron over the whole normalised motion vector.

Encoder and decoder are each `layers` fully connected layers of `hidden` units with GELU,
between the (frames x 9 + 1)-number motion vector of `representation.Normaliser` and a
Gaussian latent of `latent` numbers. A 1-D convolutional encoder and decoder (three layers
each, to and from 15 time steps) were tried on the artist's motions at the same latent size
and augmentation (500 epochs, a plain random split): held-out 4.13 mm / 7.1 deg (width 256,
108 s) and 3.84 / 8.3 (width 512, 312 s), against the perceptron's 4.25 / 4.9 (23 s): no
better on the tip, worse on the orientation, far slower, so the perceptron is the model.
Measured with the default training (1500 epochs, stratified split) and not adopted either: a
linear layer beside each perceptron (encoder and decoder) takes latent 16 to 3.52 mm / 3.13
deg held-out, past PCA's 3.80 / 3.54, where the plain perceptron stays at 3.94 / 3.49, and
leaves latent 8 as it was (5.12 / 5.84 against 5.19 / 5.79); but its samples are rough
(latent 8: median jerk 2.07 mm per frame^3 against 0.90, tilt 95th percentile 72 deg
against 48; the held-out motions' 0.89 and 48). Wider layers (512) at latent 16: 4.05 /
3.68; 3000 epochs: 3.95 / 3.53.

The decoder's likelihood is Gaussian with one variance shared by every number, set at each
step to the batch's mean squared error (the "optimal sigma" of Rybkin et al. 2021, "Simple
and effective VAE training with calibrated decoders"): that balances reconstruction against
the KL term with no hand-tuned weight; `training` keeps the training set's final value so
the held-out -ELBO is a proper likelihood.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import torch
from torch import nn

from learn.motion_model.representation import CHANNELS, FRAMES

ARCHITECTURE = "bristle-motion-vae-mlp-v1"


@dataclass(frozen=True)
class MotionVAEConfig:
    """Everything needed to rebuild the network; stored in the model file."""

    frames: int = FRAMES
    latent: int = 8
    hidden: int = 256
    layers: int = 2
    architecture: str = ARCHITECTURE

    def __post_init__(self):
        if self.frames < 2 or self.latent < 1 or self.hidden < 1 or self.layers < 1:
            raise ValueError(f"motion VAE needs frames >= 2, latent >= 1, hidden >= 1, "
                             f"layers >= 1; got {self.frames}, {self.latent}, {self.hidden}, "
                             f"{self.layers}")

    @property
    def size(self) -> int:
        """Numbers per motion vector (`representation.Normaliser.size`)."""
        return self.frames * CHANNELS + 1

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "MotionVAEConfig":
        known = {"frames", "latent", "hidden", "layers", "architecture"}
        return cls(**{k: v for k, v in d.items() if k in known})


def _perceptron(n_in: int, hidden: int, layers: int, n_out: int) -> nn.Sequential:
    widths = [n_in] + [hidden] * layers
    parts = []
    for a, b in zip(widths, widths[1:]):
        parts += [nn.Linear(a, b), nn.GELU()]
    return nn.Sequential(*parts, nn.Linear(widths[-1], n_out))


class MotionVAE(nn.Module):
    """Gaussian encoder q(z|x), standard normal prior, Gaussian decoder p(x|z)."""

    def __init__(self, config: MotionVAEConfig):
        super().__init__()
        self.config = config
        self.encoder = _perceptron(config.size, config.hidden, config.layers, 2 * config.latent)
        self.decoder = _perceptron(config.latent, config.hidden, config.layers, config.size)

    def encode(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Motion vectors (B, size) -> posterior mean and log-variance (B, latent)."""
        mu, logvar = self.encoder(x).chunk(2, dim=1)
        return mu, logvar

    def decode(self, z: torch.Tensor) -> torch.Tensor:
        """Latents (B, latent) -> mean motion vectors (B, size)."""
        return self.decoder(z)

    def forward(self, x: torch.Tensor, generator: torch.Generator | None = None):
        """One reparameterised posterior sample per motion: (reconstruction, mu, logvar)."""
        mu, logvar = self.encode(x)
        eps = torch.randn(mu.shape, generator=generator, dtype=mu.dtype)
        return self.decode(mu + eps * torch.exp(0.5 * logvar)), mu, logvar


def negative_elbo(recon, x, mu, logvar, variance, beta: float = 1.0):
    """Per motion: Gaussian negative log-likelihood (one `variance` for every number), KL
    to N(0, I), and NLL + beta KL, nats (all shape (B,))."""
    variance = torch.as_tensor(variance, dtype=x.dtype)
    nll = 0.5 * (((recon - x) ** 2) / variance + torch.log(2 * math.pi * variance)).sum(1)
    kl = 0.5 * torch.sum(mu ** 2 + logvar.exp() - 1.0 - logvar, dim=1)
    return nll, kl, nll + beta * kl
