"""The motion model's representation: BrushMotion -> features -> BrushMotion, checked against
independent constructions; the artist's 347 motions when ../shared/data is there."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from learn.motion_model.augmentation import augment
from learn.motion_model.representation import (FRAMES, Normaliser, gram_schmidt, six_d,
                                               to_motions, to_sequences)
from learn.motion_model.synthetic import synthetic_motions
from planner.brush_motions.motion import BrushMotion, resample_frames


def _rotation_errors(R):
    orthogonality = np.abs(np.einsum("...ji,...jk->...ik", R, R) - np.eye(3)).max()
    return orthogonality, np.abs(np.linalg.det(R) - 1.0).max()


def test_a_full_length_motion_round_trips_exactly_through_features_and_vectors():
    motions = synthetic_motions(6, seed=1, frames=(FRAMES, FRAMES))
    sequences, lengths = to_sequences(motions)
    assert sequences.shape == (6, FRAMES, 9) and lengths.tolist() == [FRAMES] * 6
    norm = Normaliser.fit(sequences, lengths)
    back = norm.decode(norm.encode(motions))
    for m, b in zip(motions, back):
        assert b.frames == m.frames and b.t is None
        np.testing.assert_allclose(b.p, m.p, rtol=0, atol=1e-15)
        np.testing.assert_allclose(b.R, m.R, rtol=0, atol=1e-14)


def test_resampling_is_exact_for_a_path_linear_in_frame_index():
    """Uniform resampling of a straight, evenly timed path held at one orientation changes
    nothing, whatever the number of frames: the shorter motions' round trip."""
    R = Rotation.from_euler("xyz", [3.0, 0.4, -1.2]).as_matrix()
    for n in (10, 23, 59):
        p = np.outer(np.arange(n), [0.001, -0.0005, 0.0002]) + [0.01, 0.0, -0.003]
        motion = BrushMotion(p=p, R=np.tile(R, (n, 1, 1)))
        sequences, lengths = to_sequences([motion])
        (back,) = to_motions(sequences, lengths)
        assert back.frames == n
        np.testing.assert_allclose(back.p, p, atol=1e-15)
        np.testing.assert_allclose(back.R, motion.R, atol=1e-14)


def test_resampling_keeps_ends_and_interpolates_rotations_on_the_geodesic():
    n = 11
    angles = np.linspace(0.0, 1.0, n)  # a turn about a fixed axis at a constant rate
    axis = np.array([1.0, 2.0, 2.0]) / 3.0
    R = Rotation.from_rotvec(angles[:, None] * axis).as_matrix()
    p = np.random.default_rng(0).normal(size=(n, 3))
    p_out, R_out = resample_frames(p, R, 31)
    np.testing.assert_array_equal(p_out[[0, -1]], p[[0, -1]])
    expected = Rotation.from_rotvec(np.linspace(0.0, 1.0, 31)[:, None] * axis).as_matrix()
    np.testing.assert_allclose(R_out, expected, atol=1e-12)


def test_any_six_numbers_decode_to_rotations_and_six_d_inverts_gram_schmidt():
    x = np.random.default_rng(2).normal(size=(500, 6))
    R = gram_schmidt(x)
    assert max(_rotation_errors(R)) < 1e-12
    np.testing.assert_allclose(gram_schmidt(six_d(R)), R, atol=1e-14)
    # the first column is the first three numbers' direction, the second stays in their plane
    np.testing.assert_allclose(R[:, :, 0], x[:, :3] / np.linalg.norm(x[:, :3], axis=1)[:, None],
                               atol=1e-14)
    normal = np.cross(x[:, :3], x[:, 3:])
    assert np.abs(np.einsum("ij,ij->i", R[:, :, 1], normal)).max() < 1e-12


def test_decoded_frame_counts_are_rounded_and_stay_inside_the_training_range():
    motions = synthetic_motions(20, seed=3, frames=(12, 40))
    norm = Normaliser.fit(*to_sequences(motions))
    assert norm.lengths == (min(m.frames for m in motions), max(m.frames for m in motions))
    vectors = norm.encode(motions[:3])
    vectors[0, -1] = 50.0  # far beyond the longest
    vectors[1, -1] = -50.0
    _, n = norm.from_vectors(vectors)
    assert n[0] == norm.lengths[1] and n[1] == norm.lengths[0] and n[2] == motions[2].frames
    assert Normaliser.from_dict(norm.to_dict()).to_dict() == norm.to_dict()


def test_augmented_motions_are_turned_moved_and_retimed_rigidly():
    motions = synthetic_motions(5, seed=4, frames=(FRAMES, FRAMES))
    sequences, _ = to_sequences(motions)
    rng = np.random.default_rng(0)
    turned = augment(sequences, rng, rotate=0.5)
    # a turn about z keeps heights, xy distances from the centre and unit 6-D columns
    np.testing.assert_allclose(turned[..., 2], sequences[..., 2], atol=1e-15)
    np.testing.assert_allclose(np.hypot(turned[..., 0], turned[..., 1]),
                               np.hypot(sequences[..., 0], sequences[..., 1]), atol=1e-15)
    R = gram_schmidt(turned[..., 3:])
    np.testing.assert_allclose(np.linalg.norm(turned[..., 3:6], axis=-1), 1.0, atol=1e-12)
    # the same turn for the path and the brush: the tilt does not change
    np.testing.assert_allclose(R[..., 2, 2], gram_schmidt(sequences[..., 3:])[..., 2, 2],
                               atol=1e-12)
    moved = augment(sequences, rng, shift=0.004)
    offset = moved[..., :2] - sequences[..., :2]
    assert np.abs(offset - offset[:, :1]).max() < 1e-15 and np.abs(offset).max() <= 0.004
    np.testing.assert_array_equal(moved[..., 2:], sequences[..., 2:])
    retimed = augment(sequences, rng, warp=0.5)
    np.testing.assert_allclose(retimed[:, [0, -1]], sequences[:, [0, -1]], atol=1e-15)
    with pytest.raises(ValueError, match="warp"):
        augment(sequences, rng, warp=1.0)


def test_the_artists_motions_represent_closely_and_pca_keeps_their_variance(shared_data):
    """The 347 recorded motions: resampled to 60 frames and back within 0.5 mm and 0.1 deg
    (only the 190 shorter ones are resampled); PCA's training error is the sum of the
    eigenvalues it drops."""
    from learn.motion_model.baselines import PCAModel
    from learn.motion_model.metrics import reconstruction_errors
    from planner.brush_motions.paper_layout import read_paper_motions

    motions = read_paper_motions(shared_data / "motions_60x6.npy")
    assert len(motions) == 347
    sequences, lengths = to_sequences(motions)
    assert lengths.min() == 10 and lengths.max() == 60 and np.sum(lengths == 60) == 157
    norm = Normaliser.fit(sequences, lengths)
    vectors = norm.to_vectors(sequences, lengths)
    errors = reconstruction_errors(motions, vectors, norm)
    assert errors["tip_rms"] < 0.5e-3 and np.degrees(errors["orientation_mean"]) < 0.1
    assert errors["frames_error"] == 0.0
    assert max(_rotation_errors(gram_schmidt(sequences[..., 3:]))) < 1e-12
    pca = PCAModel.fit(vectors, 8)
    residual = np.mean(np.sum((pca.reconstruct(vectors) - vectors) ** 2, axis=1))
    assert residual == pytest.approx(pca.eigenvalues[8:].sum(), rel=1e-9)
