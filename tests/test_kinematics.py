"""IRB 120 kinematics against independent references: Drake's FK of the generated URDF, a
third-party FK table, ABB's home pose, and IK round trips over random configurations."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from cell.arm import IRB120, X_6F, ArmModel
from cell.kinematics import (JOINT_LIMIT, OK, OUT_OF_REACH, REASONS, UNUSED, WRIST_SINGULARITY,
                             fk, fk_tcp, link_poses, nearest_solution, pose_error, solve_ik,
                             solve_ik_tcp, wrist_centre)
from cell.urdf import arm_urdf

DEG = np.pi / 180
TOL = 1e-9


def random_q(arm: ArmModel, n: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(arm.lower, arm.upper, (n, 6))


def regular(arm: ArmModel, q: np.ndarray) -> np.ndarray:
    """Configurations away from the wrist, shoulder and elbow singularities, judged from the
    geometry of the configuration itself (not from the IK code)."""
    X = link_poses(arm, q)
    p_C = X[:, 4, :3, 3]
    lower_arm = X[:, 1, :3, 2]  # joint 2 -> joint 3 direction (the IRB 120's p3 is along z)
    forearm = p_C - X[:, 2, :3, 3]
    cos_elbow = np.einsum("ni,ni->n", lower_arm, forearm) / np.linalg.norm(forearm, axis=1)
    return ((np.abs(q[:, 4]) > arm.singularity_margin)
            & (np.hypot(p_C[:, 0], p_C[:, 1]) > arm.shoulder_margin)
            & (np.abs(cos_elbow) < np.cos(arm.elbow_margin)))


def drake_tool0(arm: ArmModel, q: np.ndarray) -> np.ndarray:
    from pydrake.multibody.parsing import Parser
    from pydrake.multibody.plant import MultibodyPlant

    plant = MultibodyPlant(0.0)
    Parser(plant).AddModelsFromString(arm_urdf(arm), "urdf")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link"))
    plant.Finalize()
    context = plant.CreateDefaultContext()
    tool0, world = plant.GetFrameByName("tool0"), plant.world_frame()
    out = np.empty((len(q), 4, 4))
    for i, qi in enumerate(q):
        plant.SetPositions(context, qi)
        out[i] = plant.CalcRelativeTransform(context, world, tool0).GetAsMatrix4()
    return out


def test_home_pose_is_abb_tool0():
    X = fk(IRB120, np.zeros(6))
    np.testing.assert_allclose(X[:3, 3], [0.374, 0.0, 0.630], atol=1e-15)
    x, y, z, w = Rotation.from_matrix(X[:3, :3]).as_quat()
    np.testing.assert_allclose([w, x, y, z], [0.707107, 0, 0.707107, 0], atol=5e-7)
    np.testing.assert_allclose(X[:3, 2], [1, 0, 0], atol=1e-15)  # flange z out along +x
    np.testing.assert_allclose(X[:3, 0], [0, 0, -1], atol=1e-15)  # flange x down
    np.testing.assert_allclose(wrist_centre(IRB120, np.zeros(6)), [0.302, 0, 0.630], atol=1e-15)
    np.testing.assert_allclose(X_6F, IRB120.X_6F)


# A public third-party IRB 120 FK test table (joint angles in degrees; flange position in mm
# and intrinsic ZYX Euler angles in degrees, printed to 3 decimals).
THIRD_PARTY = [
    ([30, -45, 20, 40, -30, 60], [96.492, 28.99, 723.337], [112.051, -18.032, 41.412]),
    ([-60, 35, -40, -70, 45, -120], [209.494, -458.536, 594.316], [-52.419, -74.149, 131.03]),
    ([90, -80, 50, 100, -60, 200], [61.407, -2.768, 557.13], [-50.859, 50.287, -79.197]),
    ([-120, 70, -70, 140, 80, -300], [-244.638, -514.881, 506.663], [110.979, -38.549, 15.287]),
    ([150, -100, 65, -150, -100, 350], [11.445, -47.546, 416.203], [165.873, -30.404, -157.744]),
]


@pytest.mark.parametrize("q_deg, p_mm, zyx_deg", THIRD_PARTY)
def test_fk_matches_third_party_table(q_deg, p_mm, zyx_deg):
    X = fk(IRB120, np.array(q_deg) * DEG)
    np.testing.assert_allclose(X[:3, 3] * 1000, p_mm, atol=6e-4)
    R_ref = Rotation.from_euler("ZYX", zyx_deg, degrees=True).as_matrix()
    X_ref = np.eye(4)
    X_ref[:3, :3] = R_ref
    assert np.degrees(pose_error(X, X_ref)[1]) < 2e-3


def test_fk_matches_drake_on_generated_urdf():
    q = random_q(IRB120, 10_000, seed=1)
    dp, dr = pose_error(fk(IRB120, q), drake_tool0(IRB120, q))
    assert dp.max() < TOL and dr.max() < TOL
    dp0, dr0 = pose_error(fk(IRB120, np.zeros(6)), drake_tool0(IRB120, np.zeros((1, 6)))[0])
    assert dp0 < TOL and dr0 < TOL


def test_fk_shapes_and_tool():
    q = random_q(IRB120, 5, seed=2)
    assert fk(IRB120, q).shape == (5, 4, 4) and fk(IRB120, q[0]).shape == (4, 4)
    assert wrist_centre(IRB120, q).shape == (5, 3)
    X_FT = np.eye(4)
    X_FT[:3, 3] = [0.01, 0.0, 0.15]
    tip = fk_tcp(IRB120, q, X_FT)[:, :3, 3]
    X = fk(IRB120, q)
    np.testing.assert_allclose(tip, X[:, :3, 3] + X[:, :3, :3] @ X_FT[:3, 3], atol=1e-15)
    with pytest.raises(ValueError, match="shape"):
        fk(IRB120, np.zeros(5))


def test_ik_round_trip():
    arm = IRB120
    q = random_q(arm, 12_000, seed=3)
    q = q[regular(arm, q)][:10_000]
    assert len(q) == 10_000
    X = fk(arm, q)
    result = solve_ik(arm, X)
    n, s = result.q.shape[:2]
    assert result.q.shape == (n, 8 * result.n_turns, 6) and result.n_turns == 3
    finite = np.all(np.isfinite(result.q), axis=2)
    assert np.array_equal(finite, np.isfinite(result.q[..., 0]))
    X_back = fk(arm, np.nan_to_num(result.q).reshape(-1, 6)).reshape(n, s, 4, 4)
    dp, dr = pose_error(X_back, X[:, None])
    assert dp[finite].max() < TOL and dr[finite].max() < TOL
    inside = np.all((result.q >= arm.lower) & (result.q <= arm.upper), axis=2)
    assert np.all(inside[result.valid])
    assert np.array_equal(result.limit_violation.any(axis=2), finite & ~inside)
    same = np.abs(result.q - q[:, None]).max(axis=2) < 1e-7
    assert np.all(same.sum(axis=1) == 1)  # the original, exactly once
    assert np.all(result.valid[same])
    assert np.all(result.reason[~finite] != OK) and set(np.unique(result.reason)) <= set(
        range(len(REASONS)))
    # Distinct candidates are distinct configurations.
    for a in range(s):
        for b in range(a + 1, s):
            both = finite[:, a] & finite[:, b]
            assert np.all(np.abs(result.q[both, a] - result.q[both, b]).max(axis=1) > 1e-6)


def test_ik_single_pose_and_tcp():
    q = np.array([20, 30, -20, 50, 40, 200]) * DEG
    X_FT = np.eye(4)
    X_FT[:3, :3] = Rotation.from_euler("x", 30, degrees=True).as_matrix()
    X_FT[:3, 3] = [0.0, 0.02, 0.18]
    result = solve_ik_tcp(IRB120, fk_tcp(IRB120, q, X_FT), X_FT)
    assert result.q.shape[0] == 1
    assert np.any(np.abs(result.q[0] - q).max(axis=1) < 1e-9)
    turns = result.q[0, ~np.isnan(result.q[0, :, 0])]
    assert np.any(np.abs(turns - (q - [0, 0, 0, 0, 0, 2 * np.pi])).max(axis=1) < 1e-9)


def test_out_of_reach():
    X = np.eye(4)
    X[:3, 3] = [0.8, 0.0, 0.3]  # wrist centre > 0.58 m from axis 2 whatever the orientation
    result = solve_ik(IRB120, X)
    assert np.all(result.reason == OUT_OF_REACH) and not result.valid.any()
    assert np.all(np.isnan(result.q)) and result.reason_text(0, 0) == "out of reach"


def test_joint_limit_names_the_joint():
    q_out = np.array([170, 20, 10, 30, 40, 50]) * DEG  # joint 1 beyond +-165 deg
    result = solve_ik(IRB120, fk(IRB120, q_out))
    hit = np.abs(result.q[0] - (q_out - [2 * np.pi, 0, 0, 0, 0, 0])).max(axis=1) < 1e-9
    hit |= np.abs(result.q[0] - q_out).max(axis=1) < 1e-9
    assert hit.sum() == 1
    assert result.reason_text(0, int(np.argmax(hit))) == "joint limit (joint 1)"
    assert result.limit_violation[0, hit][0].tolist() == [True] + [False] * 5

    q5 = np.array([10, 20, 10, 30, 118, 50]) * DEG  # fine at +-120, not at +-115 deg
    narrow = dataclasses.replace(IRB120, lower=IRB120.lower.copy() * [1, 1, 1, 1, 115 / 120, 1],
                                 upper=IRB120.upper.copy() * [1, 1, 1, 1, 115 / 120, 1])
    for arm, reason in ((IRB120, OK), (narrow, JOINT_LIMIT + 4)):
        result = solve_ik(arm, fk(arm, q5))
        match = np.abs(result.q[0] - q5).max(axis=1) < 1e-9
        assert result.reason[0, match].tolist() == [reason]
    assert REASONS[JOINT_LIMIT + 4] == "joint limit (joint 5)"


def test_wrist_singularity_keeps_hint_and_reproduces_pose():
    q = np.array([10, 20, -30, 40, 0, 50]) * DEG
    X = fk(IRB120, q)
    result = solve_ik(IRB120, X, q_hint=q)
    match = np.abs(result.q[0] - q).max(axis=1) < 1e-9
    assert match.sum() == 1 and result.reason[0, match][0] == WRIST_SINGULARITY
    assert not result.valid[0, match][0]
    home = solve_ik(IRB120, fk(IRB120, np.zeros(6)))
    at_home = np.abs(home.q[0]).max(axis=1) < 1e-12
    assert at_home.sum() == 1 and home.reason[0, at_home][0] == WRIST_SINGULARITY
    finite = np.isfinite(home.q[0, :, 0])
    dp, dr = pose_error(fk(IRB120, home.q[0, finite]), fk(IRB120, np.zeros(6)))
    assert dp.max() < TOL and dr.max() < TOL


def test_nearest_solution_follows_reference():
    q = random_q(IRB120, 3000, seed=4)
    q = q[regular(IRB120, q)]
    result = solve_ik(IRB120, fk(IRB120, q))
    noise = np.random.default_rng(5).normal(scale=0.01, size=q.shape)
    best, index = nearest_solution(result, q + noise, weights=1 / IRB120.max_velocity)
    np.testing.assert_allclose(best, q, atol=1e-9)
    assert np.all(result.valid[np.arange(len(q)), index])
    far = np.eye(4)
    far[:3, 3] = [2.0, 0, 0]
    none_q, none_i = nearest_solution(solve_ik(IRB120, far), np.zeros(6))
    assert np.all(np.isnan(none_q)) and none_i.tolist() == [-1]


def test_turn_variants_cover_joint_6_range():
    q = np.array([0, 10, 10, 0, 30, 20]) * DEG  # |q6| < 40 deg: three turns fit in +-400
    result = solve_ik(IRB120, fk(IRB120, q))
    q6 = result.q[0, result.valid[0], 5]
    for k in (-1, 0, 1):
        assert np.any(np.abs(q6 - (q[5] + 2 * np.pi * k)) < 1e-9)
    assert np.any(result.reason[0] == UNUSED)  # other branches' q6 leave room for 2 turns


def test_bad_input_is_rejected():
    with pytest.raises(ValueError, match="rigid"):
        solve_ik(IRB120, np.diag([2.0, 1.0, 1.0, 1.0]))
    with pytest.raises(ValueError, match="shape"):
        solve_ik(IRB120, np.eye(3))
    with pytest.raises(ValueError, match="joint_origins"):
        dataclasses.replace(IRB120, joint_origins=np.zeros((5, 3)))
    with pytest.raises(ValueError, match="joint 3"):
        dataclasses.replace(IRB120, lower=IRB120.lower.copy() * [1, 1, -1, 1, 1, 1])
    with pytest.raises(ValueError):
        IRB120.lower[0] = 0.0  # arrays inside the frozen model are read-only


def _drake_arm():
    from pydrake.multibody.parsing import Parser
    from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
    from pydrake.systems.framework import DiagramBuilder

    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    Parser(plant).AddModelsFromString(arm_urdf(IRB120), "urdf")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link"))
    plant.Finalize()
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    return plant, scene_graph, diagram, context


def test_urdf_limits_and_mass_read_back_from_drake():
    plant, *_ = _drake_arm()
    for i in range(6):
        joint = plant.GetJointByName(f"joint_{i + 1}")
        assert joint.position_lower_limits()[0] == IRB120.lower[i]
        assert joint.position_upper_limits()[0] == IRB120.upper[i]
        assert joint.velocity_upper_limits()[0] == IRB120.max_velocity[i]
        assert joint.acceleration_upper_limits()[0] == IRB120.max_acceleration[i]
    bodies = [plant.GetBodyByName(name) for name in
              ("base_link", "link_1", "link_2", "link_3", "link_4", "link_5", "link_6", "tool0")]
    assert sum(b.default_mass() for b in bodies) == pytest.approx(25.0)
