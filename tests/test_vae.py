"""The brushstroke VAE: shapes, loss against independent formulas, determinism, checkpoints.

Everything runs on tiny models and synthetic strokes (learn.synthetic_scans), a few
epochs each, so the file stays fast on two shared cores.
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from learn import vae_data  # noqa: E402
from learn.synthetic_scans import synthetic_strokes  # noqa: E402
from learn.vae import BrushVAE, VAEConfig, block_strides, negative_elbo  # noqa: E402
from learn.vae_checkpoint import (TrainedVAE, load_checkpoint,  # noqa: E402
                                  save_checkpoint)
from learn.model_files import ModelFileError  # noqa: E402
from learn.vae_train import (TrainConfig, _shifted, epoch_images, iwae_nll, kl_weight,  # noqa: E402
                              neg_elbo_estimate, split_for, train)

TINY = (8, 8, 8, 8, 16, 16)
FAST = TrainConfig(epochs=8, batch=8, lr=3e-3, schedule="constant", eval_samples=2,
                   iw_samples=4)
SHORT = replace(FAST, epochs=1)


@pytest.fixture(scope="module")
def strokes():
    return synthetic_strokes(40, (16, 32), seed=3)


@pytest.fixture(scope="module")
def trained(strokes):
    torch.set_num_threads(1)
    return train(strokes, VAEConfig(channels=TINY), FAST, progress=False)


@pytest.mark.parametrize("size, strides", [((16, 32), (1, 2, 1, 2, 1, 2)),
                                           ((32, 64), (1, 2, 2, 2, 1, 2))])
def test_shapes_and_strides(size, strides):
    assert block_strides(size) == strides
    model = BrushVAE(VAEConfig(input_size=size, channels=TINY)).eval()
    x = torch.rand(3, 1, *size)
    mu, logvar = model.encode(x)
    assert mu.shape == logvar.shape == (3, 8)
    assert model.decode(mu).shape == (3, 1, *size)
    assert model.config.bottleneck == (TINY[-1], 2, 4)
    # six encoder blocks, each conv + BN + LeakyReLU + a capsule with an identity skip
    assert len(model.encoder) == len(model.decoder) == 6


def test_bad_input_size_is_refused():
    with pytest.raises(ValueError, match="must halve it to 2 rows"):
        VAEConfig(input_size=(16, 30))
    with pytest.raises(ValueError, match="6 positive widths"):
        VAEConfig(channels=(4, 4, 4))


def test_loss_matches_independent_formulas():
    g = torch.Generator().manual_seed(0)
    logits = torch.randn(2, 1, 16, 32, generator=g) * 3
    x = torch.rand(2, 1, 16, 32, generator=g)
    mu, logvar = torch.randn(2, 8, generator=g), torch.randn(2, 8, generator=g)
    bce, kl, total = negative_elbo(logits, x, mu, logvar, beta=0.5)
    p = 1 / (1 + np.exp(-logits.numpy().astype(np.float64)))
    xn = x.numpy().astype(np.float64)
    ref_bce = -(xn * np.log(p) + (1 - xn) * np.log(1 - p)).reshape(2, -1).sum(1)
    q = torch.distributions.Normal(mu, torch.exp(0.5 * logvar))
    ref_kl = torch.distributions.kl_divergence(q, torch.distributions.Normal(0.0, 1.0)).sum(1)
    np.testing.assert_allclose(bce.numpy(), ref_bce, rtol=1e-5)
    np.testing.assert_allclose(kl.numpy(), ref_kl.numpy(), rtol=1e-5)
    np.testing.assert_allclose(total.numpy(), ref_bce + 0.5 * ref_kl.numpy(), rtol=1e-5)


def test_irreducible_nats_is_the_bce_of_a_perfect_prediction():
    x = np.random.default_rng(2).uniform(0, 1, (3, 1, 4, 8))
    x[0, 0, 0, :4] = 0.0  # exact paper and exact ink cost nothing
    x[1, 0, 1, :4] = 1.0
    t = torch.from_numpy(x)
    bce = torch.nn.functional.binary_cross_entropy(t, t, reduction="none").sum((1, 2, 3))
    np.testing.assert_allclose(vae_data.irreducible_nats(x), bce.numpy(), rtol=1e-9)


def test_bce_is_the_same_on_ink_or_paper_scale():
    """Modelling ink (1 - x) instead of x changes no loss value."""
    g = torch.Generator().manual_seed(1)
    logits, x = torch.randn(1, 1, 4, 4, generator=g), torch.rand(1, 1, 4, 4, generator=g)
    z = torch.zeros(1, 8)
    a = negative_elbo(logits, x, z, z)[0]
    b = negative_elbo(-logits, 1 - x, z, z)[0]
    assert float(a) == pytest.approx(float(b), rel=1e-6)


def test_data_cleaning_padding_and_split():
    img = np.full((2, 16, 32), 0.97)
    img[:, 5:9, 10:20] = 0.2
    ink = vae_data.to_ink(img, (32, 32))
    assert ink.shape == (2, 1, 32, 32) and ink.dtype == np.float32
    assert ink[0, 0, :8].max() == 0.0 and ink[0, 0, 24:].max() == 0.0  # white padding
    assert np.allclose(1 - vae_data.unpad(ink[:, 0], (16, 32)),
                       vae_data.clean_paper(img))
    assert set(np.unique(vae_data.clean_paper(img))) == {0.2, 1.0}  # paper grain removed
    tr, te = vae_data.split_indices(742, 0.2, seed=0)
    assert len(te) == 148 and len(tr) == 594 and not set(tr) & set(te)
    assert np.array_equal(te, vae_data.split_indices(742, 0.2, seed=0)[1])
    score = np.random.default_rng(0).pareto(1.0, 742)  # heavy-tailed, like ink entropy
    tr, te = vae_data.split_indices(742, 0.2, seed=0, strata=score)
    assert len(te) == 148 and len(np.union1d(tr, te)) == 742
    ranks = np.argsort(np.argsort(score))[te]  # one held-out image per group of ~5 ranks
    assert np.all(np.diff(np.sort(ranks)) <= 9)
    with pytest.raises(ValueError, match="only be padded"):
        vae_data.pad_to(img, (8, 32))
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        vae_data.clean_paper(img * 255)


def test_iwae_bound_is_tighter_than_elbo(trained, strokes):
    x = torch.from_numpy(vae_data.to_ink(strokes[:8], (16, 32)))
    elbo = neg_elbo_estimate(trained.model, x, samples=32)
    iw = iwae_nll(trained.model, x, samples=32)
    assert iw <= elbo + 1e-3
    assert iwae_nll(trained.model, x, samples=1, seed=5) == pytest.approx(
        neg_elbo_estimate(trained.model, x, samples=1, seed=5), rel=0.2)


def test_training_decreases_loss_and_reports_metrics(trained, strokes):
    losses = [h["train_loss"] for h in trained.history]
    assert len(losses) == FAST.epochs and losses[-1] < losses[0]
    untrained = train(strokes, VAEConfig(channels=TINY),
                      replace(FAST, epochs=0), progress=False)
    x = torch.from_numpy(vae_data.to_ink(strokes[trained.train_idx], (16, 32)))
    before = neg_elbo_estimate(untrained.model, x, samples=4)
    after = neg_elbo_estimate(trained.model, x, samples=4)
    assert after < 0.85 * before  # 8 epochs take a tiny model well below the mean-ink model
    m = trained.metrics
    for key in ("neg_elbo", "neg_elbo_data_pixels", "iwae_nll", "bce", "kl", "mse", "ssim",
                "seconds_per_epoch"):
        assert math.isfinite(m[key]), key
    assert m["test_count"] == 8 and m["train_count"] == 32
    assert m["neg_elbo"] == pytest.approx(m["neg_elbo_data_pixels"])  # nothing padded
    assert 0.0 <= m["mse"] <= 1.0 and -1.0 <= m["ssim"] <= 1.0


def test_kl_warmup_ramps_to_beta_and_is_refused_out_of_range():
    ramp = TrainConfig(epochs=10, beta=2.0, kl_warmup=0.4)
    assert [kl_weight(ramp, e) for e in range(5)] == [0.5, 1.0, 1.5, 2.0, 2.0]
    assert kl_weight(TrainConfig(epochs=10), 0) == 1.0  # no warm-up: the ELBO from the start
    with pytest.raises(ValueError, match="kl_warmup"):
        TrainConfig(kl_warmup=1.5)


def test_an_epoch_shows_every_image_in_its_four_mirror_images():
    x = torch.rand(5, 1, 4, 6)
    seen = epoch_images(x, TrainConfig())
    assert seen.shape == (20, 1, 4, 6)
    for i in range(5):
        for mirrored in (x[i], x[i].flip(2), x[i].flip(1), x[i].flip(1).flip(2)):
            assert sum(bool(torch.equal(mirrored, y)) for y in seen) == 1
    assert epoch_images(x, TrainConfig(flips=False)) is x


def test_shift_moves_strokes_without_pushing_ink_out():
    x = torch.zeros(3, 1, 6, 8)
    x[0, 0, 2:4, 3:5] = 0.8  # room on every side
    x[1, 0, 0, 0] = 1.0  # in the corner: may only move down and right
    x[2, 0, :, 4] = 0.5  # fills the height: only moves sideways
    g = torch.Generator().manual_seed(0)
    offsets = [set() for _ in x]
    for _ in range(200):
        y = _shifted(x, g, 2)
        for i in range(3):
            found = [(dy, dx) for dy in range(-2, 3) for dx in range(-2, 3)
                     if torch.equal(y[i], torch.roll(x[i], (dy, dx), dims=(1, 2)))]
            assert found, f"image {i} is not a shifted copy"
            offsets[i].add(found[0])
    assert len(offsets[0]) == 25
    assert offsets[1] == {(dy, dx) for dy in range(3) for dx in range(3)}  # never wrapped
    assert {dx for _, dx in offsets[2]} == set(range(-2, 3))  # (a vertical roll changes nothing)
    with pytest.raises(ValueError, match="shift"):
        TrainConfig(shift=-1)


def test_training_is_deterministic_for_a_seed(strokes):
    a = train(strokes, VAEConfig(channels=TINY), SHORT, progress=False)
    b = train(strokes, VAEConfig(channels=TINY), SHORT, progress=False)
    for (k, wa), wb in zip(a.model.state_dict().items(), b.model.state_dict().values()):
        assert torch.equal(wa, wb), k
    assert a.metrics["neg_elbo"] == b.metrics["neg_elbo"]
    assert [h["train_loss"] for h in a.history] == [h["train_loss"] for h in b.history]
    other = train(strokes, VAEConfig(channels=TINY),
                  replace(SHORT, seed=1), progress=False)
    assert not torch.equal(other.model.to_logits.weight, a.model.to_logits.weight)


def test_padded_input_counts_padding_separately(strokes):
    r = train(strokes[:24], VAEConfig(input_size=(32, 32), channels=TINY), SHORT,
              progress=False)
    m = r.metrics
    assert m["input_size"] == [32, 32] and m["data_size"] == [16, 32]
    assert m["neg_elbo"] > m["neg_elbo_data_pixels"]  # the 512 white rows cost something


def test_checkpoint_round_trip(tmp_path, trained, strokes):
    save_checkpoint(tmp_path / "m", trained.model, (16, 32), FAST, {"sha256": "x"},
                    trained.metrics)
    vae = load_checkpoint(tmp_path / "m", input_size=(16, 32), latent=8)
    before = TrainedVAE(trained.model, (16, 32))
    z = np.random.default_rng(0).standard_normal((5, 8))
    np.testing.assert_array_equal(vae.decode(z), before.decode(z))
    np.testing.assert_array_equal(vae.encode(strokes[:4]), before.encode(strokes[:4]))
    assert vae.info["training"]["epochs"] == FAST.epochs
    assert vae.decode(z).shape == (5, 16, 32)
    assert load_checkpoint(tmp_path / "m" / "config.json").latent == 8


def test_mismatched_checkpoints_are_refused(tmp_path, trained):
    good = tmp_path / "good"
    save_checkpoint(good, trained.model, (16, 32), FAST, {}, {})
    with pytest.raises(ModelFileError, match="not a bristle VAE checkpoint"):
        load_checkpoint(tmp_path)  # a folder without config.json / model.pt
    with pytest.raises(ModelFileError, match="model input is 16x32, expected 32x64"):
        load_checkpoint(good, input_size=(32, 64))
    with pytest.raises(ModelFileError, match="latent size is 8, expected 4"):
        load_checkpoint(good, latent=4)

    def variant(name, edit_config=None, weights=None):
        d = tmp_path / name
        save_checkpoint(d, trained.model, (16, 32), FAST, {}, {})
        if edit_config:
            info = json.loads((d / "config.json").read_text())
            edit_config(info)
            (d / "config.json").write_text(json.dumps(info))
        if weights is not None:
            (d / "model.pt").write_bytes(weights)
        return d

    with pytest.raises(ModelFileError, match="does not fit config.json"):
        load_checkpoint(variant("latent", lambda i: i["model"].update(latent=4)))
    with pytest.raises(ModelFileError, match="does not fit config.json"):
        load_checkpoint(variant("size", lambda i: i["model"].update(input_size=[32, 64])))
    with pytest.raises(ModelFileError, match="architecture"):
        load_checkpoint(variant("arch", lambda i: i["model"].update(architecture="mlp")))
    with pytest.raises(ModelFileError, match="'format' must be 'bristle-vae'"):
        load_checkpoint(variant("fmt", lambda i: i.update(format="something")))
    with pytest.raises(ModelFileError, match="not a bristle VAE state dict"):
        load_checkpoint(variant("junk", weights=b"not a torch file"))
    bad_json = variant("json")
    (bad_json / "config.json").write_text("{not json")
    with pytest.raises(ModelFileError, match="not a bristle VAE config"):
        load_checkpoint(bad_json)


def test_swapped_weights_file_is_refused(tmp_path, trained):
    """The input size changes no weight shape: the weights' own header catches the swap."""
    save_checkpoint(tmp_path / "a", trained.model, (16, 32), FAST, {}, {})
    other = BrushVAE(VAEConfig(input_size=(32, 64), channels=TINY))
    save_checkpoint(tmp_path / "b", other, (32, 64), FAST, {}, {})
    (tmp_path / "a" / "model.pt").write_bytes((tmp_path / "b" / "model.pt").read_bytes())
    with pytest.raises(ModelFileError, match=r"input_size \[32, 64\] vs \[16, 32\]"):
        load_checkpoint(tmp_path / "a")


def test_commands_train_sample_reconstruct_interpolate(tmp_path, strokes, capsys):
    from bristle.cli import main
    data, model = tmp_path / "strokes.npy", tmp_path / "model"
    np.save(data, strokes)
    assert main(["vae", "train", str(data), "--out", str(model), "--epochs", "1",
                 "--batch", "16", "--channels", "4,4,8,8,8,8", "--threads", "1"]) == 0
    metrics = json.loads((model / "metrics.json").read_text())
    assert len(metrics["history"]) == 1 and "neg_elbo" in metrics["metrics"]
    assert "-ELBO" in capsys.readouterr().out
    for name in ("reconstructions", "samples", "interpolation", "traversal"):
        assert (model / "pictures" / f"{name}.png").stat().st_size > 0
    info = json.loads((model / "config.json").read_text())
    assert info["data"]["sha256"] == vae_data.data_hash(strokes)
    assert main(["vae", "sample", "--model", str(model), "-n", "5",
                 "-o", str(tmp_path / "s.png")]) == 0
    assert main(["vae", "reconstruct", "--model", str(model), str(data), "-n", "4",
                 "-o", str(tmp_path / "r.png")]) == 0
    assert main(["vae", "interpolate", "--model", str(model), str(data), "--a", "0",
                 "--b", "3", "-o", str(tmp_path / "i.png")]) == 0
    for name in ("s", "r", "i"):
        assert (tmp_path / f"{name}.png").stat().st_size > 0
    capsys.readouterr()
    assert main(["vae", "interpolate", "--model", str(model), str(data), "--a", "0",
                 "--b", "99", "-o", str(tmp_path / "x.png")]) == 1
    assert "--b 99" in capsys.readouterr().err
    big = tmp_path / "big.npy"
    np.save(big, synthetic_strokes(2, (32, 64), seed=1))
    assert main(["vae", "reconstruct", "--model", str(model), str(big),
                 "-o", str(tmp_path / "x.png")]) == 1
    assert "trained on 16x32" in capsys.readouterr().err
    assert main(["vae", "sample", "--model", str(tmp_path), "-o", str(tmp_path / "x.png")]) == 1
    assert "not a bristle VAE checkpoint" in capsys.readouterr().err


def test_real_split_holds_out_a_typical_share_of_ink(shared_data):
    """On the artist's strokes a plain random split (seed 0) holds out the most ink of 200
    seeds; the stratified split's irreducible nats match the whole set's."""
    images = np.load(shared_data / "brush_strokes_16x32.npy")
    nats = vae_data.irreducible_nats(1.0 - vae_data.clean_paper(images))
    _, plain = vae_data.split_indices(len(images), 0.2, seed=0)
    train_idx, test_idx = split_for(images, TrainConfig())
    assert len(test_idx) == 148 and len(train_idx) == 594
    assert nats[plain].mean() > nats.mean() + 5.0
    assert abs(nats[test_idx].mean() - nats.mean()) < 1.0
