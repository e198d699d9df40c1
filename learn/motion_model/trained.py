"""A trained motion model: the network with what it needs to speak in brush motions.

The network works on normalised motion vectors; `TrainedMotionModel` keeps the normaliser
fitted on its training motions, the decoder's noise variance, the latent mixture that
samples are drawn from, and the record of how it was made (training settings, seed, split,
data hash, held-out figures: what the model file stores), and turns motions into latents
and latents into motions.

Sampling latents: the training motions' posteriors do not fill the N(0, I) prior. With the
calibrated decoder the KL term is weak against the reconstruction, and the encoder spreads
the posterior means wider than the prior and correlated (default model on the artist's
motions: standard deviations 1.4 to 1.9 per dimension), so prior samples do not fall where
the motions' latents lie: a 1-NN two-sample test against the held-out motions tells 81.9 %
of them apart (chance 49.6 %), and their tilt's 95th percentile is 66 deg against the
motions' 48. Samples are therefore drawn from a Gaussian mixture fitted to the training
motions' posteriors (`latent_mixture`, where the figures are).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import torch

from learn.motion_model.latent_mixture import LatentMixture
from learn.motion_model.network import MotionVAE
from learn.motion_model.representation import Normaliser


@dataclass
class TrainedMotionModel:
    network: MotionVAE
    normaliser: Normaliser
    variance: float  # the decoder's noise variance per normalised number, from training
    latents: LatentMixture  # fitted to the training posteriors: samples come from it
    record: dict = field(default_factory=dict)

    @property
    def latent(self) -> int:
        return self.network.config.latent

    def encode_vectors(self, vectors: np.ndarray) -> np.ndarray:
        """Posterior means (N, latent) of normalised motion vectors (N, size)."""
        self.network.eval()
        with torch.no_grad():
            x = torch.as_tensor(np.atleast_2d(vectors), dtype=torch.float32)
            return self.network.encode(x)[0].numpy().astype(np.float64)

    def decode_vectors(self, z: np.ndarray) -> np.ndarray:
        """Mean normalised motion vectors (N, size) of latents (N, latent)."""
        z = np.atleast_2d(z)
        if z.shape[1] != self.latent:
            raise ValueError(f"latents must have {self.latent} columns, got {z.shape[1]}")
        self.network.eval()
        with torch.no_grad():
            x = self.network.decode(torch.as_tensor(z, dtype=torch.float32))
            return x.numpy().astype(np.float64)

    def reconstruct_vectors(self, vectors: np.ndarray) -> np.ndarray:
        """Decoded posterior means of normalised motion vectors."""
        return self.decode_vectors(self.encode_vectors(vectors))

    def encode(self, motions) -> np.ndarray:
        """Posterior means (N, latent) of BrushMotions."""
        return self.encode_vectors(self.normaliser.encode(motions))

    def decode(self, z: np.ndarray, source: str = "") -> list:
        """BrushMotions decoded from latents (N, latent)."""
        return self.normaliser.decode(self.decode_vectors(z), source=source)
