"""The held-out figures of a trained model, beside its baselines, on the model's own split.

Reconstruction: the VAE (posterior mean, decoded), PCA with the same latent size and the
mean motion, all fitted on the model's training motions in the same normalised
representation and scored on the held-out motions (`metrics`). Generation: `samples`
motions drawn from the VAE's latent mixture, and as many from PCA's Gaussian, each against
the held-out real motions in a 1-NN two-sample test (`two_sample`, in the normalised
representation: every number of the motion vector, its length included), with samples
from the single Gaussian with the mixture's moments and from the VAE's standard N(0, I)
prior (which `generate.sample` does not use by default; see `latent_mixture`), and the
training motions against the held-out ones, as references; jerk and tilt
distributions of each (`statistics`). The dictionary is what the model file keeps and the
CLI and the benchmark print (`figures_table`).
"""

from __future__ import annotations

import numpy as np

from learn.motion_model.baselines import MeanMotion, PCAModel
from learn.motion_model.generate import sample
from learn.motion_model.metrics import in_report_units, reconstruction_errors
from learn.motion_model.statistics import motion_statistics
from learn.motion_model.trained import TrainedMotionModel
from learn.motion_model.training import held_out_neg_elbo
from learn.motion_model.two_sample import nearest_neighbour_test


def held_out_figures(model: TrainedMotionModel, motions, train_idx, test_idx,
                     samples: int | None = None, seed: int = 0,
                     permutations: int = 1000) -> dict:
    """Reconstruction and generation figures (see the module notes); `samples` defaults to
    the number of held-out motions."""
    norm = model.normaliser
    train = [motions[i] for i in train_idx]
    test = [motions[i] for i in test_idx]
    x_train, x_test = norm.encode(train), norm.encode(test)
    pca = PCAModel.fit(x_train, model.latent)
    reconstructions = {"vae": model.reconstruct_vectors(x_test),
                       "pca": pca.reconstruct(x_test),
                       "mean_motion": MeanMotion.fit(x_train).reconstruct(x_test)}
    recon = {name: in_report_units(reconstruction_errors(test, v, norm))
             for name, v in reconstructions.items()}
    recon["vae"].update(held_out_neg_elbo(model, x_test))
    recon["vae_beats_pca"] = bool(
        recon["vae"]["tip_rms_mm"] < recon["pca"]["tip_rms_mm"]
        and recon["vae"]["orientation_deg"] < recon["pca"]["orientation_deg"])

    n = samples or len(test)
    generated = {"vae": sample(model, n, seed),
                 "vae_one_gaussian": sample(model, n, seed, latents="one_gaussian"),
                 "vae_standard_prior": sample(model, n, seed, latents="standard"),
                 "pca": norm.decode(pca.sample(n, seed))}
    vectors = {name: norm.encode(ms) for name, ms in generated.items()}
    vectors["training_motions"] = x_train
    tests = {name: nearest_neighbour_test(v, x_test, permutations, seed).to_dict()
             for name, v in vectors.items()}
    stats = {name: motion_statistics(ms) for name, ms in generated.items()}
    stats["held_out_real"] = motion_statistics(test)
    return {"latent": model.latent, "train_count": len(train), "test_count": len(test),
            "reconstruction": recon,
            "generation": {"samples": n, "seed": seed, "two_sample_1nn": tests,
                           "statistics": stats}}


#: Row names of the generation figures, in table order.
SAMPLERS = {"vae": "VAE samples", "vae_one_gaussian": "VAE, one Gaussian",
            "vae_standard_prior": "VAE, N(0, I) prior",
            "pca": "PCA Gaussian samples", "training_motions": "training motions (real)",
            "held_out_real": "held-out motions (real)"}


def figures_table(figures: dict) -> list[str]:
    """`held_out_figures` as lines of text for a terminal."""
    rec, gen = figures["reconstruction"], figures["generation"]
    lines = [f"held-out reconstruction ({figures['test_count']} motions; fitted on "
             f"{figures['train_count']}; latent {figures['latent']}):",
             f"  {'':22s} {'tip RMS mm':>11s} {'orientation deg':>16s} {'frames off':>11s}"]
    for key, name in (("vae", "VAE"), ("pca", "PCA, same latent size"),
                      ("mean_motion", "mean motion")):
        r = rec[key]
        lines.append(f"  {name:22s} {r['tip_rms_mm']:11.2f} {r['orientation_deg']:16.2f} "
                     f"{r['frames_error']:11.1f}")
    v = rec["vae"]
    lines.append(f"  VAE held-out -ELBO {v['neg_elbo']:.1f} nats/motion (NLL {v['nll']:.1f} + "
                 f"KL {v['kl']:.1f}); beats PCA on both: "
                 f"{'yes' if rec['vae_beats_pca'] else 'NO'}")
    lines.append(f"generated against held-out motions ({gen['samples']} each, seed "
                 f"{gen['seed']}): 1-NN two-sample accuracy (chance; 95% of permutations):")
    for key, t in gen["two_sample_1nn"].items():
        lines.append(f"  {SAMPLERS[key]:26s} {100 * t['accuracy']:5.1f} % (chance "
                     f"{100 * t['chance']:.1f} %; {100 * t['null_low']:.0f}..."
                     f"{100 * t['null_high']:.0f} %; p = {t['p_value']:.3f})")
    lines.append(f"  {'':26s} {'jerk mm/frame^3':>19s} {'tilt deg':>22s}")
    lines.append(f"  {'':26s} {'median':>9s} {'p90':>9s} {'p5':>7s} {'median':>7s} {'p95':>7s}")
    for key, st in gen["statistics"].items():
        j, t = st["jerk_mm_per_frame3"], st["tilt_deg"]
        lines.append(f"  {SAMPLERS[key]:26s} {j['median']:9.2f} {j['p90']:9.2f} {t['p5']:7.1f} "
                     f"{t['median']:7.1f} {t['p95']:7.1f}")
    return lines
