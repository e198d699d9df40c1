"""How far a reconstructed motion is from the recorded one, frame by frame.

A reconstruction is a normalised motion vector (from the VAE, PCA or the mean motion);
decoded at the recorded motion's own number of frames, its frame k is compared with
recorded frame k, over every valid frame of every motion pooled (a long motion counts by
its frames): the tip path's RMS distance, and the mean geodesic angle between the
orientations (the angle of the rotation that takes one onto the other). The decoded number
of frames is scored apart, as its mean absolute error.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from learn.motion_model.representation import Normaliser, to_motions


def geodesic_angle(Ra: np.ndarray, Rb: np.ndarray) -> np.ndarray:
    """(..., 3, 3) pairs of rotations -> (...,) angles (rad) of Ra^T Rb, in [0, pi]."""
    relative = np.einsum("...ji,...jk->...ik", Ra, Rb)
    shape = relative.shape[:-2]
    return Rotation.from_matrix(relative.reshape(-1, 3, 3)).magnitude().reshape(shape)


def reconstruction_errors(truth, vectors: np.ndarray, normaliser: Normaliser) -> dict:
    """Errors of reconstructions `vectors` (N, size) of the motions `truth` (N), SI:
    tip_rms (m), orientation_mean (rad), frames_error (mean |decoded - recorded| frames)."""
    sequences, lengths = normaliser.from_vectors(vectors)
    if len(sequences) != len(truth):
        raise ValueError(f"{len(sequences)} reconstructions of {len(truth)} motions")
    squared, angles = [], []
    for seq, motion in zip(sequences, truth):
        decoded = to_motions(seq[None], [motion.frames])[0]
        squared.append(np.sum((decoded.p - motion.p) ** 2, axis=1))
        angles.append(geodesic_angle(decoded.R, motion.R))
    recorded = np.array([m.frames for m in truth])
    return {"tip_rms": float(np.sqrt(np.mean(np.concatenate(squared)))),
            "orientation_mean": float(np.mean(np.concatenate(angles))),
            "frames_error": float(np.mean(np.abs(lengths - recorded)))}


def in_report_units(errors: dict) -> dict:
    """`reconstruction_errors` in mm and degrees, for files and tables."""
    return {"tip_rms_mm": 1000.0 * errors["tip_rms"],
            "orientation_deg": float(np.degrees(errors["orientation_mean"])),
            "frames_error": errors["frames_error"]}
