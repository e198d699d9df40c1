"""The brushstroke VAE of the paper: six conv blocks with skip capsules, a latent of 8.

Each encoder block is a 2D convolution + batch norm + LeakyReLU followed by a "skip
capsule" (conv, BN, LeakyReLU, conv, BN, plus an identity skip). The decoder mirrors it
(capsule, then a transposed convolution + BN + LeakyReLU) and ends in a 3 x 3 convolution
giving Bernoulli logits (v1 used 1 x 1; with 3 x 3 each logit sees its neighbours' features:
held-out -ELBO 64.7 instead of 68.3 nats after 30 epochs, 59.5 instead of 60.3 after the
default 200, same split and seed).

The model works on INK images (0 = paper, 1 = full ink; `learn.vae_data` converts from the
artist's 1 = white convention), so that zero padding inside the convolutions is blank
paper. The summed BCE is the same number either way (BCE(x, p) = BCE(1 - x, 1 - p)).

How the six blocks downsample: `block_strides` halves the image in n = log2(H / 2) of the
blocks (spread evenly, the last block always one of them), so the feature map ends 2 rows
high (`bottleneck_rows`): 16 x 32 -> 2 x 4 (strides 1,2,1,2,1,2), 32 x 64 -> 2 x 4
(1,2,2,2,1,2). Each capsule's last batch norm starts at zero scale, so every capsule starts
as the identity (training the deep stack then starts like a shallow one and went about
twice as fast per epoch here); the output bias is set to the training set's mean ink by
`learn.vae_train`.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import torch
from torch import nn

from common.errors import UserError

ARCHITECTURE = "bristle-vae-capsule-v2"  # v2: 3 x 3 output convolution
DEFAULT_CHANNELS = (32, 32, 64, 64, 128, 128)


class ConfigError(UserError, ValueError):
    """A model or training configuration that cannot work (sizes, widths, rates)."""


def block_strides(input_size: tuple[int, int], bottleneck_rows: int = 2) -> tuple[int, ...]:
    """Stride (1 or 2) of each of the six blocks for an (H, W) input, halving it down to a
    feature map `bottleneck_rows` high; ValueError if the sides do not allow that."""
    h, w = input_size
    n = int(round(math.log2(h / bottleneck_rows))) if h >= bottleneck_rows >= 1 else -1
    if not 0 <= n <= 6 or h != bottleneck_rows * 2 ** n or w % 2 ** n:
        raise ConfigError(f"input size {h}x{w}: the six blocks must halve it to "
                         f"{bottleneck_rows} rows, so the height must be {bottleneck_rows} x 2^n "
                         f"(n <= 6) and the width a multiple of 2^n (e.g. 16x32 or 32x64)")
    halving = {6 - 1 - round(k * 6 / n) for k in range(n)}
    return tuple(2 if i in halving else 1 for i in range(6))


@dataclass(frozen=True)
class VAEConfig:
    """Everything needed to rebuild the network; stored beside every checkpoint."""

    input_size: tuple[int, int] = (16, 32)
    latent: int = 8
    channels: tuple[int, ...] = DEFAULT_CHANNELS
    negative_slope: float = 0.2
    bottleneck_rows: int = 2  # height of the last encoder feature map
    architecture: str = ARCHITECTURE

    def __post_init__(self):
        object.__setattr__(self, "input_size", tuple(int(v) for v in self.input_size))
        object.__setattr__(self, "channels", tuple(int(c) for c in self.channels))
        if len(self.input_size) != 2:
            raise ConfigError(f"input_size must be (rows, columns), got {self.input_size}")
        if len(self.channels) != 6 or min(self.channels) < 1:
            raise ConfigError(f"channels must be 6 positive widths (one per block), "
                             f"got {self.channels}")
        if self.latent < 1:
            raise ConfigError(f"latent size must be >= 1, got {self.latent}")
        block_strides(self.input_size, self.bottleneck_rows)  # validates the size

    @property
    def strides(self) -> tuple[int, ...]:
        return block_strides(self.input_size, self.bottleneck_rows)

    @property
    def bottleneck(self) -> tuple[int, int, int]:
        """(channels, rows, columns) of the last encoder feature map."""
        f = math.prod(self.strides)
        return self.channels[-1], self.input_size[0] // f, self.input_size[1] // f

    def to_dict(self) -> dict:
        d = asdict(self)
        d["input_size"] = list(self.input_size)
        d["channels"] = list(self.channels)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "VAEConfig":
        known = {"input_size", "latent", "channels", "negative_slope", "bottleneck_rows",
                 "architecture"}
        return cls(**{k: v for k, v in d.items() if k in known})


class SkipCapsule(nn.Module):
    """conv, BN, LeakyReLU, conv, BN, plus the input (identity skip)."""

    def __init__(self, ch: int, slope: float):
        super().__init__()
        self.body = nn.Sequential(
            nn.Conv2d(ch, ch, 3, padding=1, bias=False), nn.BatchNorm2d(ch),
            nn.LeakyReLU(slope),
            nn.Conv2d(ch, ch, 3, padding=1, bias=False), nn.BatchNorm2d(ch))
        nn.init.zeros_(self.body[-1].weight)  # starts as the identity: a shallow net at first

    def forward(self, x):
        return x + self.body(x)


def _encoder_block(c_in: int, c_out: int, stride: int, slope: float) -> nn.Sequential:
    return nn.Sequential(
        nn.Conv2d(c_in, c_out, 3, stride=stride, padding=1, bias=False),
        nn.BatchNorm2d(c_out), nn.LeakyReLU(slope), SkipCapsule(c_out, slope))


def _decoder_block(c_in: int, c_out: int, stride: int, slope: float) -> nn.Sequential:
    """Mirror of an encoder block: capsule first, then the (up-)convolution."""
    if stride == 2:
        up = nn.ConvTranspose2d(c_in, c_out, 4, stride=2, padding=1, bias=False)
    else:
        up = nn.Conv2d(c_in, c_out, 3, padding=1, bias=False)
    return nn.Sequential(SkipCapsule(c_in, slope), up, nn.BatchNorm2d(c_out),
                         nn.LeakyReLU(slope))


class BrushVAE(nn.Module):
    """Gaussian encoder q(z|x), standard normal prior, Bernoulli decoder p(x|z) on ink."""

    def __init__(self, config: VAEConfig):
        super().__init__()
        self.config = config
        ch, strides, slope = config.channels, config.strides, config.negative_slope
        ins = (1,) + ch[:-1]
        self.encoder = nn.Sequential(*[_encoder_block(ins[i], ch[i], strides[i], slope)
                                       for i in range(6)])
        c, h, w = config.bottleneck
        self.to_moments = nn.Linear(c * h * w, 2 * config.latent)
        self.from_latent = nn.Sequential(nn.Linear(config.latent, c * h * w),
                                         nn.LeakyReLU(slope))
        outs = ch[-2::-1] + (ch[0],)  # decoder block i undoes encoder block 5 - i
        self.decoder = nn.Sequential(*[_decoder_block(ch[5 - i], outs[i], strides[5 - i],
                                                      slope) for i in range(6)])
        self.to_logits = nn.Conv2d(ch[0], 1, 3, padding=1)

    def encode(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Ink images (B, 1, H, W) -> posterior mean and log-variance (B, latent)."""
        mu, logvar = self.to_moments(self.encoder(x).flatten(1)).chunk(2, dim=1)
        return mu, logvar

    def decode(self, z: torch.Tensor) -> torch.Tensor:
        """Latents (B, latent) -> ink logits (B, 1, H, W)."""
        c, h, w = self.config.bottleneck
        return self.to_logits(self.decoder(self.from_latent(z).view(-1, c, h, w)))

    def forward(self, x: torch.Tensor, generator: torch.Generator | None = None):
        """One reparameterised posterior sample per image: (logits, mu, logvar)."""
        mu, logvar = self.encode(x)
        eps = torch.randn(mu.shape, generator=generator, device=mu.device, dtype=mu.dtype)
        return self.decode(mu + eps * torch.exp(0.5 * logvar)), mu, logvar


def negative_elbo(logits, x, mu, logvar, beta: float = 1.0):
    """Per-image BCE summed over pixels, KL to N(0, I), and BCE + beta KL (all shape (B,))."""
    bce = nn.functional.binary_cross_entropy_with_logits(logits, x, reduction="none")
    bce = bce.flatten(1).sum(1)
    kl = 0.5 * torch.sum(mu ** 2 + logvar.exp() - 1.0 - logvar, dim=1)
    return bce, kl, bce + beta * kl
