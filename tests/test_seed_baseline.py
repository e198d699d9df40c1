"""The seed repository's recipe as rebuilt for the VAE benchmark (benchmarks/seed_vae.py):
its test figure's convention, against a model whose loss is known in closed form."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import seed_vae  # noqa: E402
from learn.synthetic_scans import synthetic_strokes  # noqa: E402
from learn.vae_train import neg_elbo_estimate  # noqa: E402


class _Coin(torch.nn.Module):
    """Logits 0 everywhere and the posterior equal to the prior: every image costs exactly
    (pixels) x ln 2 nats, whatever it shows."""

    def forward(self, x, generator=None):
        z = torch.zeros(len(x), 4)
        return torch.zeros_like(x), z, z


def test_printed_figure_counts_the_dropped_batch_as_zero():
    x = torch.rand(149, 1, 32, 32)
    per_image = 32 * 32 * math.log(2.0)
    assert neg_elbo_estimate(_Coin(), x, samples=2) == pytest.approx(per_image, rel=1e-6)
    printed = seed_vae.printed_test_loss(_Coin(), x, torch.Generator().manual_seed(0))
    assert printed == pytest.approx(per_image * 128 / 149, rel=1e-6)  # 4 full batches of 32
    printed = seed_vae.printed_test_loss(_Coin(), x, torch.Generator().manual_seed(0), batch=16)
    assert printed == pytest.approx(per_image * 144 / 149, rel=1e-6)


def test_quantised_and_mirrored_like_the_seed_loader():
    # white 0.5 -> byte 127, white 0.97 -> 247, paper and full ink exact
    ink = torch.tensor([0.0, 1.0, 0.5, 0.03])
    expected = torch.tensor([255.0, 0.0, 127.0, 247.0]) / 255.0
    assert torch.allclose(1.0 - seed_vae.quantised(ink), expected, atol=1e-6)
    x = torch.rand(200, 1, 2, 5)
    out = seed_vae.mirrored(x, torch.Generator().manual_seed(1))
    same = torch.tensor([torch.equal(a, b) for a, b in zip(x, out)])
    flipped = torch.tensor([torch.equal(a.flip(-1), b) for a, b in zip(x, out)])
    assert bool((same ^ flipped).all())  # each image either as it is or mirrored
    assert 60 < int(flipped.sum()) < 140  # about half of them mirrored


def test_recipe_trains_and_scores_on_a_split():
    torch.set_num_threads(1)
    images = synthetic_strokes(40, (16, 32), seed=2)
    model = seed_vae.SeedVAE(latent=4)
    logits, mu, logvar = model(torch.zeros(3, 1, 32, 32))
    assert logits.shape == (3, 1, 32, 32) and mu.shape == logvar.shape == (3, 4)
    first = seed_vae.seed_baseline(images, np.arange(32), np.arange(32, 40), epochs=1,
                                   latent=4, progress=False)
    more = seed_vae.seed_baseline(images, np.arange(32), np.arange(32, 40), epochs=6,
                                  latent=4, progress=False)
    assert 0 < more["neg_elbo_data_pixels"] < more["neg_elbo"]  # the padding rows cost too
    assert more["neg_elbo"] < first["neg_elbo"]
    # one full batch of 32 would need 32 held-out images: with 8, the script prints 0
    assert first["printed"] == 0.0
