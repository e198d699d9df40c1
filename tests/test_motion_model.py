"""The motion VAE, its baselines, metrics and tests of generated motions, on synthetic
motions (`learn.motion_model.synthetic`) and tiny models, each against an independent
reference or a negative control."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

torch = pytest.importorskip("torch")

from learn.motion_model.baselines import MeanMotion, PCAModel  # noqa: E402
from learn.motion_model.comparison import figures_table, held_out_figures  # noqa: E402
from learn.motion_model.generate import interpolate, reconstruct, sample  # noqa: E402
from learn.motion_model.metrics import geodesic_angle, reconstruction_errors  # noqa: E402
from learn.motion_model.network import MotionVAEConfig  # noqa: E402
from learn.motion_model.representation import Normaliser, to_sequences  # noqa: E402
from learn.motion_model.statistics import jerk_per_frame, motion_statistics  # noqa: E402
from learn.motion_model.synthetic import synthetic_motions  # noqa: E402
from learn.motion_model.training import (TrainConfig, kl_weight, path_lengths,  # noqa: E402
                                         split_for, train)
from learn.motion_model.two_sample import chance_accuracy, nearest_neighbour_test  # noqa: E402
from planner.brush_motions.motion import BrushMotion  # noqa: E402

pytestmark = pytest.mark.usefixtures("torch_one_thread")

TINY = MotionVAEConfig(frames=20, latent=4, hidden=32)
FAST = TrainConfig(epochs=200, batch=16, lr=3e-3, eval_samples=2)


@pytest.fixture(scope="module")
def motions():
    return synthetic_motions(60, seed=5)


@pytest.fixture(scope="module")
def trained(motions):
    torch.set_num_threads(1)
    return train(motions, TINY, FAST, progress=False)


def test_geodesic_angle_of_known_rotations():
    rng = np.random.default_rng(0)
    R = Rotation.random(50, random_state=1).as_matrix()
    theta = rng.uniform(0.0, np.pi, 50)
    axes = rng.normal(size=(50, 3))
    turn = Rotation.from_rotvec(theta[:, None] * axes / np.linalg.norm(axes, axis=1)[:, None])
    np.testing.assert_allclose(geodesic_angle(R, R @ turn.as_matrix()), theta, atol=1e-9)
    np.testing.assert_allclose(geodesic_angle(R, turn.as_matrix() @ R), theta, atol=1e-9)
    assert geodesic_angle(R[0], R[0]) == pytest.approx(0.0, abs=1e-7)


def test_reconstruction_errors_measure_a_known_offset_and_turn():
    """Every tip 3 mm off and every brush turned by 5 deg: the metric says 3 mm and 5 deg."""
    motions = synthetic_motions(8, seed=2, frames=(20, 20))
    norm = Normaliser.fit(*to_sequences(motions, 20))
    turn = Rotation.from_rotvec([0.0, np.radians(5.0), 0.0]).as_matrix()
    moved = [BrushMotion(p=m.p + [0.0, 0.003, 0.0], R=m.R @ turn) for m in motions]
    errors = reconstruction_errors(motions, norm.encode(moved), norm)
    assert errors["tip_rms"] == pytest.approx(0.003, rel=1e-9)
    assert np.degrees(errors["orientation_mean"]) == pytest.approx(5.0, rel=1e-6)
    assert errors["frames_error"] == 0.0


def test_pca_error_is_the_sum_of_the_dropped_eigenvalues():
    x = np.random.default_rng(1).normal(size=(40, 12)) @ np.diag(np.linspace(3.0, 0.1, 12))
    eigenvalues = np.linalg.eigvalsh(np.cov(x.T, bias=True))[::-1]
    for k in (1, 4, 11):
        pca = PCAModel.fit(x, k)
        np.testing.assert_allclose(pca.eigenvalues, eigenvalues, rtol=1e-9)
        residual = np.mean(np.sum((pca.reconstruct(x) - x) ** 2, axis=1))
        assert residual == pytest.approx(eigenvalues[k:].sum(), rel=1e-9)
    draws = PCAModel.fit(x, 2).sample(20000, seed=0)
    codes = PCAModel.fit(x, 2).encode(draws)
    np.testing.assert_allclose(codes.var(axis=0), eigenvalues[:2], rtol=0.05)
    np.testing.assert_allclose(MeanMotion.fit(x).reconstruct(x[:3]), np.tile(x.mean(0), (3, 1)))
    with pytest.raises(ValueError, match="cannot keep 13"):
        PCAModel.fit(x, 13)


def test_split_is_fixed_stratified_by_path_length_and_stored(motions, trained):
    train_idx, test_idx = split_for(motions, FAST)
    np.testing.assert_array_equal(trained.test_idx, test_idx)
    assert len(test_idx) == 12 and not set(train_idx) & set(test_idx)
    assert set(train_idx) | set(test_idx) == set(range(60))
    lengths = np.sort(path_lengths(motions))
    held = np.sort(path_lengths([motions[i] for i in test_idx]))
    # one held-out motion from each fifth-of-the-data stratum: spans short to long
    assert held[0] <= lengths[5] and held[-1] >= lengths[-5]
    other = split_for(motions, replace(FAST, split_seed=1))[1]
    assert not np.array_equal(other, test_idx)


def test_training_is_deterministic_for_a_seed_and_reuses_a_given_split(motions, trained):
    short = replace(FAST, epochs=3)
    a = train(motions, TINY, short, progress=False)
    b = train(motions, TINY, short, split=(a.train_idx, a.test_idx), progress=False)
    for (k, wa), wb in zip(a.model.network.state_dict().items(),
                           b.model.network.state_dict().values()):
        assert torch.equal(wa, wb), k
    assert [h["train_loss"] for h in a.history] == [h["train_loss"] for h in b.history]
    np.testing.assert_array_equal(a.model.latents.covs, b.model.latents.covs)
    c = train(motions, TINY, replace(short, seed=1), progress=False)
    assert not torch.equal(c.model.network.decoder[0].weight, a.model.network.decoder[0].weight)
    given = (np.arange(10, 60), np.arange(10))
    d = train(motions, TINY, short, split=given, progress=False)
    np.testing.assert_array_equal(d.test_idx, np.arange(10))
    with pytest.raises(ValueError, match="no motion in both"):
        train(motions, TINY, short, split=(np.arange(20), np.arange(10)), progress=False)


def test_a_briefly_trained_model_beats_the_mean_motion_on_held_out_motions(motions, trained):
    assert trained.history[-1]["train_loss"] < trained.history[0]["train_loss"]
    figures = held_out_figures(trained.model, motions, trained.train_idx, trained.test_idx,
                               permutations=50)
    rec = figures["reconstruction"]
    assert rec["vae"]["tip_rms_mm"] < 0.8 * rec["mean_motion"]["tip_rms_mm"]
    assert rec["vae"]["orientation_deg"] < 0.8 * rec["mean_motion"]["orientation_deg"]
    assert np.isfinite(rec["vae"]["neg_elbo"]) and rec["vae"]["kl"] > 0
    assert figures["generation"]["samples"] == 12
    text = "\n".join(figures_table(figures))
    assert "PCA, same latent size" in text and "chance" in text and "jerk" in text


def test_sample_reconstruct_interpolate_give_brush_motions(motions, trained):
    model = trained.model
    made = sample(model, 5, seed=3)
    assert len(made) == 5 and all(isinstance(m, BrushMotion) and m.t is None for m in made)
    lo, hi = model.normaliser.lengths
    assert all(lo <= m.frames <= hi for m in made)
    again = sample(model, 5, seed=3)
    np.testing.assert_array_equal(made[2].p, again[2].p)
    assert not np.array_equal(sample(model, 5, seed=4)[2].p, made[2].p)
    rebuilt = reconstruct(model, motions[:4])
    assert [m.frames for m in rebuilt] == [m.frames for m in motions[:4]]
    line = interpolate(model, motions[0], motions[1], steps=5)
    assert len(line) == 5
    ends = model.decode(model.encode(motions[:2]))
    np.testing.assert_allclose(line[0].p, ends[0].p, atol=1e-7)  # float32 batches of 5 and 2
    np.testing.assert_allclose(line[-1].R, ends[1].R, atol=1e-5)
    with pytest.raises(ValueError, match="at least one"):
        sample(model, 0)
    with pytest.raises(ValueError, match="at least 2 steps"):
        interpolate(model, motions[0], motions[1], steps=1)


def test_the_latent_mixture_has_the_training_latents_moments(motions, trained):
    """Whatever EM's responsibilities, a mixture's weighted means give the data's mean and
    its covariances (each widened by the posterior variance) the data's covariance."""
    model = trained.model
    z = model.encode([motions[i] for i in trained.train_idx])
    with torch.no_grad():
        x = torch.as_tensor(model.normaliser.encode([motions[i] for i in trained.train_idx]),
                            dtype=torch.float32)
        widen = float(torch.exp(model.network.encode(x)[1]).mean())
    whole = model.latents.one_gaussian()
    np.testing.assert_allclose(whole.means[0], z.mean(axis=0), atol=1e-5)
    np.testing.assert_allclose(whole.covs[0], np.cov(z.T, bias=True) + widen * np.eye(z.shape[1]),
                               atol=1e-5)
    single = sample(model, 5, seed=3, latents="one_gaussian")
    by_hand = model.decode(whole.sample(5, np.random.default_rng(3)))
    np.testing.assert_array_equal(single[2].p, by_hand[2].p)
    with pytest.raises(ValueError, match="latents must be one of"):
        sample(model, 5, latents="uniform")


def test_latent_mixture_finds_separated_clusters_and_samples_their_weights():
    """Three clusters drawn with known weights, means and spreads: BIC picks three, EM finds
    them, and samples come back in those proportions."""
    pytest.importorskip("sklearn")
    from learn.motion_model.latent_mixture import LatentMixture

    rng = np.random.default_rng(0)
    weights = np.array([0.5, 0.3, 0.2])
    centres = np.array([[0.0, 0, 0, 0], [8, 0, 0, 0], [0, 8, 0, 0]])
    counts = (600 * weights).astype(int)
    z = np.vstack([c + 0.5 * rng.standard_normal((n, 4)) for c, n in zip(centres, counts)])
    mixture = LatentMixture.fit(z, 1e-6, seed=0)
    assert mixture.components == 3
    order = [int(np.argmin(np.linalg.norm(mixture.means - c, axis=1))) for c in centres]
    np.testing.assert_allclose(mixture.weights[order], weights, atol=0.01)
    np.testing.assert_allclose(mixture.means[order], centres, atol=0.15)
    np.testing.assert_allclose(mixture.covs[order], np.broadcast_to(0.25 * np.eye(4), (3, 4, 4)),
                               atol=0.08)
    drawn = mixture.sample(30_000, np.random.default_rng(1))
    nearest = np.argmin(np.linalg.norm(drawn[:, None] - centres[None], axis=2), axis=1)
    np.testing.assert_allclose(np.bincount(nearest) / len(drawn), weights, atol=0.01)
    whole = mixture.one_gaussian()
    np.testing.assert_allclose(whole.means[0], drawn.mean(axis=0), atol=0.1)
    np.testing.assert_allclose(whole.covs[0], np.cov(drawn.T), atol=0.3)
    back = LatentMixture.from_dict(mixture.to_dict(), 4)
    for name in ("weights", "means", "covs"):
        np.testing.assert_array_equal(getattr(back, name), getattr(mixture, name))
    with pytest.raises(ValueError, match="in 3 dimensions"):
        LatentMixture.from_dict(mixture.to_dict(), 3)
    flat = {**mixture.to_dict(), "covs": np.zeros((3, 4, 4)).tolist()}
    with pytest.raises(ValueError, match="not positive definite"):
        LatentMixture.from_dict(flat, 4)


def test_kl_warmup_ramps_to_one():
    config = replace(FAST, epochs=10, kl_warmup=0.5)
    assert [kl_weight(config, e) for e in range(6)] == [0.2, 0.4, 0.6, 0.8, 1.0, 1.0]
    assert kl_weight(FAST, 0) == 1.0
    with pytest.raises(ValueError, match="kl_warmup"):
        TrainConfig(kl_warmup=2.0)


def test_two_sample_test_is_at_chance_for_one_distribution_and_near_one_for_two():
    rng = np.random.default_rng(0)
    same = [nearest_neighbour_test(rng.normal(size=(60, 5)), rng.normal(size=(60, 5)),
                                   permutations=200, seed=s) for s in range(10)]
    accuracy = np.mean([r.accuracy for r in same])
    assert abs(accuracy - 0.5) < 0.06
    assert sum(r.p_value < 0.05 for r in same) <= 2
    assert same[0].chance == pytest.approx(59 / 119) and same[0].null_low < 0.5 < same[0].null_high
    apart = nearest_neighbour_test(rng.normal(size=(60, 5)), rng.normal(3.0, 1.0, size=(60, 5)),
                                   permutations=200)
    assert apart.accuracy > 0.95 and apart.p_value < 0.01


def test_two_sample_test_on_motions_tells_an_upright_brush_off_centre_from_the_artists():
    """In the normalised motion vectors the brush's roll (drawn at random) spreads the
    orientations widely, so the positive control differs in lean and in place."""
    leaning = synthetic_motions(40, seed=1)
    norm = Normaliser.fit(*to_sequences(leaning))
    also_leaning = synthetic_motions(40, seed=2)
    upright = [BrushMotion(p=m.p + [0.03, 0.0, 0.0], R=m.R)
               for m in synthetic_motions(40, seed=3, lean_deg=(0.0, 3.0))]
    same = nearest_neighbour_test(norm.encode(also_leaning), norm.encode(leaning), 200)
    apart = nearest_neighbour_test(norm.encode(upright), norm.encode(leaning), 200)
    assert same.null_low <= same.accuracy <= same.null_high
    assert apart.accuracy > 0.95 and apart.p_value < 0.01


def test_chance_level_is_the_permutation_mean():
    rng = np.random.default_rng(3)
    result = nearest_neighbour_test(rng.normal(size=(15, 3)), rng.normal(size=(45, 3)),
                                    permutations=4000)
    assert result.chance == pytest.approx(chance_accuracy(15, 45))
    assert result.chance == pytest.approx((15 * 14 + 45 * 44) / (60 * 59))
    assert result.null_low <= result.chance <= result.null_high


def test_jerk_of_a_cubic_path_is_six_times_its_coefficient_and_tilt_is_measured():
    n = 30
    k = np.arange(n, dtype=float)
    c = np.array([2e-6, -1e-6, 0.5e-6])
    tilt = np.radians(30.0)
    R = Rotation.from_rotvec([0.0, tilt, 0.0]).as_matrix() @ Rotation.from_euler(
        "x", np.pi).as_matrix()
    motion = BrushMotion(p=np.outer(k ** 3, c), R=np.tile(R, (n, 1, 1)))
    np.testing.assert_allclose(jerk_per_frame(motion), 6 * np.linalg.norm(c), rtol=1e-9)
    stats = motion_statistics([motion])
    assert stats["jerk_mm_per_frame3"]["median"] == pytest.approx(6e3 * np.linalg.norm(c))
    assert stats["tilt_deg"]["median"] == pytest.approx(30.0)
