"""The references the motion VAE must beat, fitted on the same training motions in the same
representation (normalised motion vectors, `representation.Normaliser`).

`PCAModel`: the best linear code of the same size (principal components of the training
vectors); sampled, it draws each component from a Gaussian of its own variance.
`MeanMotion`: every motion reconstructed as the training set's mean motion (no code at all).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PCAModel:
    mean: np.ndarray  # (size,)
    components: np.ndarray  # (latent, size), orthonormal rows
    eigenvalues: np.ndarray  # (min(N, size),) training variances of every component, largest first

    @property
    def latent(self) -> int:
        return len(self.components)

    @classmethod
    def fit(cls, vectors: np.ndarray, latent: int) -> "PCAModel":
        """Principal components of (N, size) training vectors; variances divide by N."""
        vectors = np.asarray(vectors, dtype=float)
        if not 1 <= latent <= min(vectors.shape):
            raise ValueError(f"PCA of {vectors.shape[0]} vectors of {vectors.shape[1]} "
                             f"numbers cannot keep {latent} components")
        mean = vectors.mean(axis=0)
        _, s, vt = np.linalg.svd(vectors - mean, full_matrices=False)
        return cls(mean=mean, components=vt[:latent], eigenvalues=s ** 2 / len(vectors))

    def encode(self, vectors: np.ndarray) -> np.ndarray:
        return (np.asarray(vectors) - self.mean) @ self.components.T

    def decode(self, codes: np.ndarray) -> np.ndarray:
        return self.mean + np.asarray(codes) @ self.components

    def reconstruct(self, vectors: np.ndarray) -> np.ndarray:
        return self.decode(self.encode(vectors))

    def sample(self, n: int, seed: int = 0) -> np.ndarray:
        """n vectors with each kept component drawn from N(0, its training variance)."""
        rng = np.random.default_rng(seed)
        sd = np.sqrt(self.eigenvalues[:self.latent])
        return self.decode(rng.standard_normal((n, self.latent)) * sd)


@dataclass(frozen=True)
class MeanMotion:
    mean: np.ndarray  # (size,)

    @classmethod
    def fit(cls, vectors: np.ndarray) -> "MeanMotion":
        return cls(mean=np.asarray(vectors, dtype=float).mean(axis=0))

    def reconstruct(self, vectors: np.ndarray) -> np.ndarray:
        return np.tile(self.mean, (len(vectors), 1))
