"""RAPID confdata: hand-worked cases from ABB's definition, and selection of IK candidates.

Hand-worked geometry (IRB 120, in the arm plane: x forward, z up, lengths in m). Joint 2 sits
0.29 above the base; the lower arm is 0.27 long; from joint 3 the wrist centre is at
e = (0.302, 0.07) rotated by R_y(theta): (0.302 cos t + 0.07 sin t, -0.302 sin t + 0.07 cos t).
- "behind axis 1": wrist centre x < 0 in the joint-1 frame.
- "behind the lower arm": wrist centre x < 0 in the joint-2 frame (rotated by q2), i.e. x of
  R_y(q3) e plus the lower arm's own x there (0).
"""

from __future__ import annotations

import numpy as np
import pytest

from cell.arm import IRB120
from cell.confdata import READBACK_TOLERANCE, confdata, confdata_matches, match_confdata
from cell.kinematics import IKResult, fk, link_poses, solve_ik

DEG = np.pi / 180

HAND_WORKED = [
    # q (deg), expected [cf1, cf4, cf6, cfx], why
    ([0, 0, 0, 0, 0, 0], [0, 0, 0, 0], "home: all quadrants 0, wrist centre at x = 0.302"),
    ([100, 0, 0, 0, 0, 0], [1, 0, 0, 0], "q1 in 90..180 deg"),
    ([-10, 0, 0, 0, 0, 0], [-1, 0, 0, 0], "q1 in -90..0 deg"),
    ([0, 0, 0, -100, 0, 370], [0, -2, 4, 0], "q4 in -180..-90; q6 = 370 in 360..450"),
    ([0, 0, 0, 0, 0, -200], [0, 0, -3, 0], "q6 in -270..-180"),
    ([0, 0, 0, 0, -30, 0], [0, 0, 0, 1], "axis 5 negative"),
    # q2 = 30, q3 = -100: joint-2 frame x = 0.302 cos(-100) + 0.07 sin(-100) = -0.121 (behind
    # the lower arm); joint-1 frame x = 0.27 sin 30 + 0.302 cos(-70) + 0.07 sin(-70) = 0.173.
    ([0, 30, -100, 0, 0, 0], [0, 0, 0, 2], "elbow down (behind lower arm), in front of axis 1"),
    # q2 = 0, q3 = -90: the lower arm is vertical, on axis 1, and the wrist centre sits at
    # x = 0.07 sin(-90) = -0.07 in both frames: behind both.
    ([0, 0, -90, 0, 0, 0], [0, 0, 0, 6], "arm straight up, wrist tipped back"),
    # q2 = -90, q3 = 0: joint-1 frame x = 0.27 sin(-90) + 0.07 sin(-90) = -0.34 (behind
    # axis 1); joint-2 frame x = 0.302 (in front of the lower arm).
    ([0, -90, 0, 0, 0, 0], [0, 0, 0, 4], "reaching behind the base, elbow up"),
    # q2 = -60, q3 = -100: joint-1 x = 0.27 sin(-60) + 0.302 cos(-160) + 0.07 sin(-160) = -0.54;
    # joint-2 x = 0.302 cos(-100) + 0.07 sin(-100) = -0.121; q5 < 0.
    ([0, -60, -100, 0, -45, 0], [0, 0, 0, 7], "behind the base, elbow down, axis 5 negative"),
]


@pytest.mark.parametrize("q_deg, expected, why", HAND_WORKED)
def test_hand_worked_cases(q_deg, expected, why):
    assert confdata(IRB120, np.array(q_deg) * DEG).tolist() == expected, why


def test_shapes_and_bad_input():
    q = np.array([case[0] for case in HAND_WORKED]) * DEG
    assert confdata(IRB120, q).tolist() == [case[1] for case in HAND_WORKED]
    assert confdata(IRB120, q.reshape(2, 5, 6)).shape == (2, 5, 4)
    with pytest.raises(ValueError, match="finite"):
        confdata(IRB120, np.full(6, np.nan))


def test_match_selects_the_branch_asked_for():
    q = np.array([0, 30, -60, 10, 40, 20]) * DEG
    result = solve_ik(IRB120, fk(IRB120, q))
    np.testing.assert_allclose(match_confdata(result, confdata(IRB120, q))[0], q, atol=1e-9)
    # The same pose with the wrist flipped needs q4 = 10 - 180 = -170 deg (beyond +-160): no
    # valid match, but the candidate exists when joint-limit violations are allowed.
    flipped = [0, -2, 2, 1]  # q4 -170 deg (quadrant -2), q6 = 20 + 180 = 200 deg (quadrant 2)
    assert np.all(np.isnan(match_confdata(result, flipped)))
    q_flip = match_confdata(result, flipped, valid_only=False)[0]
    np.testing.assert_allclose(q_flip, [*q[:3], q[3] - np.pi, -q[4], q[5] + np.pi], atol=1e-9)


def test_every_valid_candidate_is_selected_back_uniquely():
    arm = IRB120
    q = np.random.default_rng(7).uniform(arm.lower, arm.upper, (10_000, 6))
    p_C = link_poses(arm, q)[:, 4, :3, 3]
    q = q[(np.abs(q[:, 4]) > arm.singularity_margin)
          & (np.hypot(p_C[:, 0], p_C[:, 1]) > arm.shoulder_margin)]
    result = solve_ik(arm, fk(arm, q))
    n, s = result.valid.shape
    cf = confdata(arm, np.where(result.valid[..., None], result.q, 0.0))  # (N, S, 4)
    for a in range(s):  # no two valid candidates of a pose share a confdata
        same = np.all(cf == cf[:, a:a + 1], axis=2) & result.valid & result.valid[:, a:a + 1]
        assert np.all(same.sum(axis=1)[result.valid[:, a]] == 1)
    rng = np.random.default_rng(8)
    for _ in range(3):  # match_confdata returns the candidate a random valid one came from
        pick = np.argmax(rng.random((n, s)) * result.valid, axis=1)
        has = result.valid[np.arange(n), pick]
        chosen = result.q[np.arange(n), pick]
        got = match_confdata(result, cf[np.arange(n), pick])
        np.testing.assert_array_equal(got[has], chosen[has])
        assert np.all(confdata_matches(result, cf[np.arange(n), pick]).sum(axis=1)[has] == 1)
    # For the IRB 120 the candidate's arm branch is its cfx.
    branch = np.arange(s) // result.n_turns
    assert np.all((cf[..., 3] == branch)[result.valid])


def test_readback_tolerance_accepts_a_hair_across_a_quadrant_boundary():
    q = np.radians([10.0, 20.0, -30.0, 40.0, 50.0, 1e-4])  # joint 6 just above 0 deg
    ik = solve_ik(IRB120, fk(IRB120, q))
    stated = [0, 0, -1, 0]  # as if planned at -1e-4 deg: the other side of the boundary
    assert not confdata_matches(ik, stated).any()
    loose = confdata_matches(ik, stated, tolerance=READBACK_TOLERANCE)
    assert loose.sum() == 1
    assert np.allclose(match_confdata(ik, stated, tolerance=READBACK_TOLERANCE)[0], q)
    # A real configuration change (joint 6 at 1 deg, well inside quadrant 0) is not accepted.
    far = solve_ik(IRB120, fk(IRB120, q + np.radians([0, 0, 0, 0, 0, 1.0])))
    assert not confdata_matches(far, stated, tolerance=READBACK_TOLERANCE).any()


def test_an_exact_match_wins_over_one_within_the_readback_tolerance():
    """Candidates either side of joint 6's 0 deg boundary: where one has the stated
    quadrant exactly, only it counts; a pose without it takes the one a hair across."""
    above = np.radians([10.0, 20.0, -30.0, 40.0, 50.0, 1e-4])
    below = above - np.radians([0, 0, 0, 0, 0, 2e-4])
    q = np.array([[above, below], [below, below]])  # (2 poses, 2 candidates, 6)
    ik = IKResult(IRB120, q, np.ones((2, 2), bool), np.zeros((2, 2), int),
                  np.zeros((2, 2)), 1)
    stated = np.array([confdata(IRB120, above)] * 2)
    loose = confdata_matches(ik, stated, tolerance=READBACK_TOLERANCE)
    assert loose.tolist() == [[True, False], [True, True]]
    assert confdata_matches(ik, stated).tolist() == [[True, False], [False, False]]
