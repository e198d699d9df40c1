"""Where samples come from in latent space: a Gaussian mixture fitted to the training latents.

A single Gaussian with the aggregate posterior's mean and covariance covers regions between
the motions' clusters where no training motion lies, and the decoder turns those latents
into motions the artist never made: deep presses at steep tilts that bring the brush holder
down onto the canvas, wrist turns the arm cannot follow. On the default model and
`examples/replay_cell.toml` (`benchmarks/bench_motion_replay.py`, three draws of 69), 81 to
86 % of such samples replayed at every cell of the sheet; from the mixture, 93 to 97 %
(95.2 % pooled), against 95.7 % of the 69 held-out motions.

The mixture is fitted by EM (scikit-learn's `GaussianMixture`, full covariances) to the
training motions' posterior means, with each component's covariance widened by the mean
posterior variance (so a component is a smoothed cluster of q(z|x), "ex-post density
estimation", Ghosh et al. 2020, "From variational to deterministic autoencoders"). The
number of components is the one with the lowest BIC from 1 to `MAX_COMPONENTS`; on the
artist's motions BIC and a 5-fold cross-validated likelihood both chose 3. Sampling is
numpy, seeded, and needs no scikit-learn.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MAX_COMPONENTS = 8
_RESTARTS = 3  # EM starts per component count; the best likelihood is kept


@dataclass(frozen=True)
class LatentMixture:
    weights: np.ndarray  # (K,) summing to 1
    means: np.ndarray  # (K, latent)
    covs: np.ndarray  # (K, latent, latent), positive definite

    @classmethod
    def fit(cls, mu: np.ndarray, posterior_var: float, seed: int) -> LatentMixture:
        """The lowest-BIC mixture of the posterior means `mu` (N, latent)."""
        from sklearn.mixture import GaussianMixture

        best, best_bic = None, np.inf
        for k in range(1, min(MAX_COMPONENTS, len(mu)) + 1):
            gm = GaussianMixture(k, covariance_type="full", reg_covar=posterior_var,
                                 n_init=_RESTARTS, random_state=seed).fit(mu)
            bic = gm.bic(mu)
            if bic < best_bic:
                best, best_bic = gm, bic
        return cls(best.weights_.astype(float), best.means_.astype(float),
                   best.covariances_.astype(float))

    @property
    def components(self) -> int:
        return len(self.weights)

    @property
    def dims(self) -> int:
        return self.means.shape[1]

    def sample(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """(n, latent) latents: a component by weight, then a draw from its Gaussian."""
        which = rng.choice(self.components, size=n, p=self.weights)
        z = rng.standard_normal((n, self.dims))
        chol = np.linalg.cholesky(self.covs)
        return self.means[which] + np.einsum("nij,nj->ni", chol[which], z)

    def one_gaussian(self) -> LatentMixture:
        """The single Gaussian with this mixture's mean and covariance (for comparison)."""
        mean = self.weights @ self.means
        d = self.means - mean
        cov = np.einsum("k,kij->ij", self.weights, self.covs + d[:, :, None] * d[:, None, :])
        return LatentMixture(np.ones(1), mean[None], cov[None])

    def to_dict(self) -> dict:
        return {"weights": self.weights.tolist(), "means": self.means.tolist(),
                "covs": self.covs.tolist()}

    @classmethod
    def from_dict(cls, d: dict, dims: int) -> LatentMixture:
        """Raises ValueError where the arrays do not form a mixture in `dims` dimensions."""
        w = np.array(d["weights"], dtype=float)
        means = np.array(d["means"], dtype=float)
        covs = np.array(d["covs"], dtype=float)
        k = len(w)
        if k < 1 or means.shape != (k, dims) or covs.shape != (k, dims, dims):
            raise ValueError(f"a mixture in {dims} dimensions needs weights (K,), means "
                             f"(K, {dims}) and covs (K, {dims}, {dims}); got {w.shape}, "
                             f"{means.shape}, {covs.shape}")
        if np.any(w < 0) or abs(w.sum() - 1.0) > 1e-6:
            raise ValueError(f"mixture weights must be non-negative and sum to 1, got {w}")
        if np.any(np.linalg.eigvalsh(covs) <= 0):
            raise ValueError("a mixture covariance is not positive definite")
        return cls(w / w.sum(), means, covs)  # exactly 1, as sampling needs
