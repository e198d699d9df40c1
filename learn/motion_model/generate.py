"""New motions from a trained model: sampled, reconstructed, interpolated; BrushMotions out.

Every output has t = None: the training motions have no time base (the paper layout
undersampled its longer strokes at random), so the model learns paths and orientations
frame by frame, and its number of frames, but no speed; a replay gives them the cell's
paint speed, as it does the recorded ones. Positions are relative to a cell centre at the
origin; `source` names the model file when there is one.
"""

from __future__ import annotations

import numpy as np

from learn.motion_model.representation import to_motions
from learn.motion_model.trained import TrainedMotionModel
from planner.brush_motions.motion import BrushMotion


#: Where `sample` draws latents from: the model's mixture, the single Gaussian with the
#: mixture's mean and covariance, or the VAE's N(0, I) prior (the last two for comparison).
LATENTS = ("mixture", "one_gaussian", "standard")


def sample(model: TrainedMotionModel, n: int, seed: int = 0,
           latents: str = "mixture") -> list[BrushMotion]:
    """n motions decoded from latents drawn (numpy, seeded) from `latents` (`LATENTS`)."""
    if n < 1:
        raise ValueError(f"cannot sample {n} motions: need at least one")
    rng = np.random.default_rng(seed)
    if latents == "standard":
        z = rng.standard_normal((n, model.latent))
    elif latents in LATENTS:
        mixture = model.latents if latents == "mixture" else model.latents.one_gaussian()
        z = mixture.sample(n, rng)
    else:
        raise ValueError(f"latents must be one of {', '.join(LATENTS)}, got {latents!r}")
    return model.decode(z, source=_source(model))


def reconstruct(model: TrainedMotionModel, motions) -> list[BrushMotion]:
    """Each motion encoded to its posterior mean and decoded, at its own number of frames
    (the decoded frame count is scored apart, in `metrics`)."""
    motions = list(motions)
    sequences, _ = model.normaliser.from_vectors(model.decode_vectors(model.encode(motions)))
    return to_motions(sequences, [m.frames for m in motions], source=_source(model))


def interpolate(model: TrainedMotionModel, a: BrushMotion, b: BrushMotion,
                steps: int = 8) -> list[BrushMotion]:
    """`steps` motions decoded along the straight line from a's latent to b's (both ends
    included: the reconstructions of a and b)."""
    if steps < 2:
        raise ValueError(f"interpolation needs at least 2 steps (the two ends), got {steps}")
    za, zb = model.encode([a, b])
    t = np.linspace(0.0, 1.0, steps)[:, None]
    return model.decode((1 - t) * za + t * zb, source=_source(model))


def _source(model: TrainedMotionModel) -> str:
    return str(model.record.get("path", "motion model"))
