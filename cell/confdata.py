"""RAPID confdata [cf1, cf4, cf6, cfx] of IRB 120 configurations, and picking IK candidates by it.

A robtarget names its arm configuration by confdata; with configuration monitoring on
(ConfL/ConfJ \\On) the controller refuses a target whose confdata does not match the one it
would reach, so the planner writes the confdata of exactly the branch it planned with.

Definition (RAPID Technical reference manual, data type confdata, for six-axis arms with
cfx, as tabulated there and in ARTE's compute_configuration for the IRB 120):
- cf1, cf4, cf6: quadrant of axes 1, 4, 6, floor(angle / 90 deg) (negative below zero).
- cfx = 4 a + 2 b + c, with a = 1 if the wrist centre is behind axis 1, b = 1 if it is
  behind the lower arm, c = 1 if axis 5 is negative (q5 < 0).
  "Behind axis 1": the wrist centre has x < 0 in the joint-1 frame (x is the direction the
  arm faces, rotated with axis 1). "Behind the lower arm": it has x < 0 in the joint-2
  frame, i.e. it lies on the rear side of the line through axis 2 along the lower arm
  (towards axis 3); this test flips where the arm passes through the stretched elbow
  singularity, so it tells elbow-up (0) from elbow-down (1). On a boundary (x = 0 or
  q5 = 0) the bit is 0, as in the manual's "in front of" / "positive".
"""

from __future__ import annotations

import numpy as np

from cell.arm import ArmModel
from cell.kinematics import IKResult, joint_frames

_QUADRANT = np.pi / 2.0


def confdata(arm: ArmModel, q: np.ndarray) -> np.ndarray:
    """[cf1, cf4, cf6, cfx] of configurations q (..., 6) -> (..., 4) int (finite q only)."""
    q = np.asarray(q, dtype=float)
    if q.shape[-1:] != (6,):
        raise ValueError(f"joint configurations must have shape (..., 6), got {q.shape}")
    if not np.all(np.isfinite(q)):
        raise ValueError("confdata needs finite joint angles (got NaN or inf)")
    flat = q.reshape(-1, 6)
    (cols1, p1), (cols2, p2), _, _, (_, p_BC) = joint_frames(arm, flat, count=5)
    behind_axis1 = np.einsum("ni,ni->n", cols1[0], p_BC - p1) < 0.0  # x axes of frames 1, 2
    behind_lower_arm = np.einsum("ni,ni->n", cols2[0], p_BC - p2) < 0.0
    cfx = 4 * behind_axis1 + 2 * behind_lower_arm + (flat[:, 4] < 0.0)
    quadrants = np.floor(flat[:, [0, 3, 5]] / _QUADRANT).astype(int)
    return np.column_stack([quadrants, cfx]).reshape(q.shape[:-1] + (4,))


def confdata_matches(result: IKResult, cf: np.ndarray, valid_only: bool = True,
                     tolerance: float = 0.0) -> np.ndarray:
    """(N, S) bool: candidates whose confdata equals cf ((4,) or (N, 4)).

    Only valid candidates count unless `valid_only` is False (then any finite candidate,
    e.g. one marked singular or beyond a limit, to explain why a robtarget fails).
    `tolerance` (rad): for a pose with no exact match, also a candidate whose joint 1, 4
    and 6 angles lie within it of the stated quadrants: a target planned on a quadrant
    boundary (joint 6 passing 0 deg along a stroke) reads back a hair on either side once
    rounded to RAPID's precision.
    """
    n, s = result.q.shape[:2]
    cf = np.broadcast_to(np.asarray(cf, dtype=int), (n, 4))
    finite = np.all(np.isfinite(result.q), axis=2)
    ok = result.valid if valid_only else finite
    q = np.where(finite[..., None], result.q, 0.0)
    cand = confdata(result.arm, q)
    exact = ok & np.all(cand == cf[:, None, :], axis=2)
    if tolerance <= 0:
        return exact
    quadrant = np.radians(90.0)
    angles = q[..., [0, 3, 5]]
    lo = np.floor((angles - tolerance) / quadrant)
    hi = np.floor((angles + tolerance) / quadrant)
    want = cf[:, None, :3]
    near = ok & np.all((lo <= want) & (want <= hi), axis=2) & (cand[..., 3] == cf[:, None, 3])
    return np.where(exact.any(axis=1)[:, None], exact, near)


def match_confdata(result: IKResult, cf: np.ndarray, valid_only: bool = True,
                   tolerance: float = 0.0) -> np.ndarray:
    """The candidate with confdata cf for each pose: q (N, 6), NaN rows where none matches
    (an exact match first, then one within `tolerance` of the quadrants, see
    `confdata_matches`)."""
    matches = confdata_matches(result, cf, valid_only, tolerance)
    index = np.argmax(matches, axis=1)
    q = result.q[np.arange(len(index)), index]
    return np.where(matches.any(axis=1)[:, None], q, np.nan)


#: Quadrant tolerance the verifier allows when it reads a target back (rad): far above the
#: rounding of RAPID's mm / 6-decimal quaternions, far below any real configuration change.
READBACK_TOLERANCE = np.radians(0.05)
