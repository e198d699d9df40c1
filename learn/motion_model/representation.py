"""Brush motions as fixed-length feature sequences, and back.

A motion becomes `frames` (default 60) frames of nine numbers: the tip position in the
sheet frame relative to the cell centre (m) and the brush orientation as its continuous 6-D
representation, the first two columns of R_ST (Zhou et al. 2019, "On the continuity of
rotation representations"; Euler angles jump at +-pi, which the recorded motions cross).
Decoding orthonormalises the two columns (Gram-Schmidt) and takes their cross product as the
third, so any network output is a rotation.

Fixed length, not padding with a mask: the recorded motions hold 10 to 60 valid frames, and
there is no time base (longer strokes were undersampled at random), so each motion is
resampled uniformly in frame index to `frames` frames (positions linearly, rotations by
spherical interpolation) and its original number of frames is kept as one more feature.
Every motion then starts at frame 0 and lifts off at the last frame, so touch-down, press
and lift-off line up across motions, no frame is padding, and no loss needs a mask; the
decoded number of frames brings a motion back to its own length. Frame index rather than
arc length, because the tip pauses (at touch-down, the brush turning in place), where arc
length would squeeze the rotation into one sample. A motion that already has `frames`
frames is not resampled, so its round trip is exact to rounding.

`Normaliser` maps the features to what the models see: the training set's mean motion
subtracted frame by frame, positions divided by one scale and the 6-D columns by another
(one per group, not per channel, so a tip error counts the same along x, y and z, as the
metric in mm does), the log of the frame count standardised, all flattened into one vector
per motion: (frames x 9) values, then the length.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.brush_motions.motion import BrushMotion, resample_frames

FRAMES = 60  # the paper layout's length: no recorded motion loses a frame
CHANNELS = 9  # tip x, y, z, then R's first column, then its second


def six_d(R: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotations -> (..., 6): the first column of R, then the second."""
    return np.concatenate([R[..., :, 0], R[..., :, 1]], axis=-1)


def gram_schmidt(x: np.ndarray) -> np.ndarray:
    """(..., 6) -> (..., 3, 3) rotations: the first three numbers normalised give the first
    column, the last three made orthogonal to it and normalised the second, their cross
    product the third."""
    a, b = x[..., :3], x[..., 3:]
    c0 = a / np.linalg.norm(a, axis=-1, keepdims=True)
    b = b - np.sum(c0 * b, axis=-1, keepdims=True) * c0
    c1 = b / np.linalg.norm(b, axis=-1, keepdims=True)
    return np.stack([c0, c1, np.cross(c0, c1)], axis=-1)


def to_sequences(motions, frames: int = FRAMES) -> tuple[np.ndarray, np.ndarray]:
    """Motions -> (N, frames, 9) sequences (m and 6-D) and (N,) original frame counts."""
    seqs, lengths = [], []
    for m in motions:
        p, R = resample_frames(m.p, m.R, frames)
        seqs.append(np.concatenate([p, six_d(R)], axis=1))
        lengths.append(m.frames)
    if not seqs:
        raise ValueError("no motions to represent")
    return np.stack(seqs), np.array(lengths, dtype=int)


def to_motions(sequences: np.ndarray, lengths, source: str = "") -> list[BrushMotion]:
    """(N, F, 9) sequences and frame counts -> BrushMotions of those lengths (t=None: the
    data has no time base; centre at the origin: positions stay relative to a cell)."""
    motions = []
    for i, (seq, n) in enumerate(zip(sequences, lengths)):
        p, R = resample_frames(seq[:, :3], gram_schmidt(seq[:, 3:]), int(n))
        motions.append(BrushMotion(p=p, R=R, source=source, index=i))
    return motions


@dataclass(frozen=True)
class Normaliser:
    """Features <-> the vectors the models see; fitted on the training motions only."""

    mean: np.ndarray  # (F, 9) the mean motion's features
    position_scale: float  # m: RMS of the centred tip coordinates
    rotation_scale: float  # RMS of the centred 6-D numbers
    log_length_mean: float
    log_length_scale: float
    lengths: tuple[int, int]  # fewest and most frames seen: decoded lengths stay inside

    @property
    def frames(self) -> int:
        return len(self.mean)

    @property
    def size(self) -> int:
        """Numbers per motion vector: frames x 9 features, then the length."""
        return self.mean.size + 1

    @classmethod
    def fit(cls, sequences: np.ndarray, lengths) -> "Normaliser":
        mean = sequences.mean(axis=0)
        centred = sequences - mean
        log_n = np.log(np.asarray(lengths, dtype=float))
        return cls(mean=mean,
                   position_scale=float(np.sqrt(np.mean(centred[..., :3] ** 2))),
                   rotation_scale=float(np.sqrt(np.mean(centred[..., 3:] ** 2))),
                   log_length_mean=float(log_n.mean()),
                   log_length_scale=float(max(log_n.std(), 1e-3)),
                   lengths=(int(np.min(lengths)), int(np.max(lengths))))

    def _scales(self) -> np.ndarray:
        return np.array([self.position_scale] * 3 + [self.rotation_scale] * 6)

    def to_vectors(self, sequences: np.ndarray, lengths) -> np.ndarray:
        """(N, F, 9) and (N,) -> (N, size) normalised vectors."""
        if sequences.shape[1:] != self.mean.shape:
            raise ValueError(f"sequences of shape {sequences.shape[1:]}: this normaliser "
                             f"expects {self.mean.shape}")
        x = ((sequences - self.mean) / self._scales()).reshape(len(sequences), -1)
        log_n = (np.log(np.asarray(lengths, dtype=float)) - self.log_length_mean)
        return np.column_stack([x, log_n / self.log_length_scale])

    def from_vectors(self, vectors: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(N, size) vectors -> (N, F, 9) sequences and (N,) frame counts, rounded and kept
        within the lengths seen in training."""
        vectors = np.atleast_2d(vectors)
        seq = vectors[:, :-1].reshape(len(vectors), *self.mean.shape) * self._scales()
        log_n = vectors[:, -1] * self.log_length_scale + self.log_length_mean
        n = np.clip(np.rint(np.exp(log_n)), *self.lengths).astype(int)
        return seq + self.mean, n

    def encode(self, motions) -> np.ndarray:
        """Motions -> (N, size) normalised vectors."""
        return self.to_vectors(*to_sequences(motions, self.frames))

    def decode(self, vectors: np.ndarray, source: str = "") -> list[BrushMotion]:
        """(N, size) vectors -> BrushMotions."""
        return to_motions(*self.from_vectors(vectors), source=source)

    def to_dict(self) -> dict:
        return {"mean": self.mean.tolist(), "position_scale": self.position_scale,
                "rotation_scale": self.rotation_scale,
                "log_length_mean": self.log_length_mean,
                "log_length_scale": self.log_length_scale, "lengths": list(self.lengths)}

    @classmethod
    def from_dict(cls, d: dict) -> "Normaliser":
        mean = np.array(d["mean"], dtype=float)
        if mean.ndim != 2 or mean.shape[1] != CHANNELS or len(mean) < 2:
            raise ValueError(f"normaliser mean of shape {mean.shape}: expected (frames, "
                             f"{CHANNELS})")
        lo, hi = (int(v) for v in d["lengths"])
        return cls(mean=mean, position_scale=float(d["position_scale"]),
                   rotation_scale=float(d["rotation_scale"]),
                   log_length_mean=float(d["log_length_mean"]),
                   log_length_scale=float(d["log_length_scale"]), lengths=(lo, hi))
