"""The clearance bound against independent references: brute-force geometry for its pieces,
and Drake's exact signed distances and collision checks for the whole bound, pair by pair,
on random and painting configurations, for every contact and for mesh and cylinder
obstacles."""

from __future__ import annotations

import numpy as np
import pytest

from cell import kinematics as kin
from cell.cellfile import default_cell, default_cell_text, load_cell
from cell.clearance_bound import fit_capsule, segment_distance
from cell.contact import CANVAS, NO_CONTACT
from cell.frames import tool_down
from cell.scene import build_scene

CELL = default_cell()


@pytest.fixture(scope="module")
def scene():
    return build_scene(CELL)


@pytest.fixture(scope="module")
def obstacle_scene(tmp_path_factory):
    """The default cell with a tilted mesh cone over the canvas and a tilted cylinder
    beside it."""
    import trimesh
    folder = tmp_path_factory.mktemp("obstacles")
    trimesh.creation.cone(radius=35, height=60, sections=12).export(folder / "cone.stl")
    text = default_cell_text().replace("[motion]", """[[obstacles]]
name = "cone"
shape = "mesh"
file = "cone.stl"
scale = 0.001
position_mm = [400, 20, 190]
rpy_deg = [0, 160, 30]

[[obstacles]]
name = "post"
shape = "cylinder"
radius_mm = 20
length_mm = 300
position_mm = [300, 250, 150]
rpy_deg = [15, 0, 0]

[motion]""", 1)
    (folder / "cell.toml").write_text(text, encoding="utf-8")
    return build_scene(load_cell(folder / "cell.toml"))


def test_segment_distance_matches_dense_sampling():
    rng = np.random.default_rng(1)
    a1, b1, a2, b2 = rng.normal(size=(4, 400, 3))
    b2[:40] = a2[:40] + 0.7 * (b1[:40] - a1[:40])  # parallel
    b1[40:60] = a1[40:60]  # a point
    b2[50:70] = a2[50:70]
    t = np.linspace(0, 1, 801)
    p = a1[:, None] + t[None, :, None] * (b1 - a1)[:, None]
    q = a2[:, None] + t[None, :, None] * (b2 - a2)[:, None]
    dense = np.linalg.norm(p[:, :, None] - q[:, None, :], axis=-1).min(axis=(1, 2))
    exact = segment_distance(a1, b1, a2, b2)
    step = np.maximum(np.linalg.norm(b1 - a1, axis=1), np.linalg.norm(b2 - a2, axis=1)) / 800
    assert np.all(exact <= dense + 1e-12)  # never above a distance actually attained
    assert np.all(dense - exact <= step)  # and the samples come within their spacing


def test_capsule_holds_its_points():
    from cell.arm_geometry import arm_pieces

    rng = np.random.default_rng(2)
    clouds = [p.vertices for pieces in arm_pieces().values() for p in pieces]
    clouds += [rng.normal(size=(50, 3)) * [0.1, 0.02, 0.01], rng.normal(size=(8, 3)) * 1e-3]
    for points in clouds:
        c = fit_capsule(points)
        d = segment_distance(points, points, c.a, c.b)
        assert d.max() <= c.r + 1e-12
        assert c.r <= np.linalg.norm(points - points.mean(axis=0), axis=1).max() + 1e-12


def _random_configs(arm, n, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(arm.lower, arm.upper, (n, 6))


def _painting_configs(cell, n, seed):
    """Brush tips on and just above the canvas, tilted up to 30 deg."""
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(seed)
    c = cell.canvas
    out = []
    while len(out) < n:
        u, v = rng.uniform(0.02, [c.width - 0.02, c.height - 0.02])
        p = c.X_BC[:3, :3] @ [u, v, rng.uniform(-0.004, 0.03)] + c.X_BC[:3, 3]
        tilt = Rotation.from_rotvec(np.radians(30) * rng.uniform(-1, 1, 3) / np.sqrt(3))
        ik = kin.solve_ik_tcp(cell.arm, tool_down(p, rng.uniform(0, 2 * np.pi),
                                                  tilt.as_matrix()), cell.tool.X_FT)
        q, index = kin.nearest_solution(ik, np.zeros(6))
        if index[0] >= 0:
            out.append(q[0])
    return np.array(out)


def _exact_gaps(scene, contact, Q):
    """{(robot body, other body): signed distance minus padding} from Drake, per config."""
    from pydrake.multibody.tree import BodyIndex

    checker = scene.checker_for(contact)
    out = []
    for q in Q:
        c = checker.CalcRobotClearance(q, 2.0)
        out.append({frozenset((int(a), int(b))): float(d) for d, a, b in
                    zip(c.distances(), c.robot_indices(), c.other_indices())})
    return out


@pytest.mark.parametrize("which", ["default", "obstacles"])
def test_bound_never_exceeds_drakes_distance(which, scene, obstacle_scene):
    s = scene if which == "default" else obstacle_scene
    Q = np.vstack([_random_configs(s.cell.arm, 150, 3), _painting_configs(s.cell, 60, 4)])
    for contact in (NO_CONTACT, CANVAS):
        pairs = s.bound.pairs(contact)
        for refine in (0.0, 0.05):
            gaps = s.bound.gaps(Q, contact, refine_below=refine)
            exact = _exact_gaps(s, contact, Q)
            column = {frozenset((int(a), int(b))): p
                      for p, (a, b) in enumerate(zip(pairs.robot, pairs.other))}
            compared = 0
            for n, found in enumerate(exact):
                for key, d in found.items():
                    if key in column:
                        assert gaps[n, column[key]] <= d + 1e-9, (n, sorted(key), d)
                        compared += 1
                    else:  # only the pairs proven apart at every configuration are left out
                        assert d > 0.0, (n, sorted(key), d)
            assert compared > 50 * len(Q)


def test_bound_is_tight_where_it_matters(scene):
    """Painting configurations near the canvas are proven free by the bound alone."""
    Q = _painting_configs(CELL, 200, 5)
    Q = Q[scene.drake_free_mask(Q, CANVAS)]
    assert scene.bound.free(Q, CANVAS).mean() > 0.9


@pytest.mark.parametrize("which", ["default", "obstacles"])
def test_free_mask_agrees_with_drake_for_every_contact(which, scene, obstacle_scene):
    s = scene if which == "default" else obstacle_scene
    Q = np.vstack([_random_configs(s.cell.arm, 400, 6), _painting_configs(s.cell, 100, 7)])
    for contact in s.contacts:
        assert np.array_equal(s.bound.filtered(contact),
                              np.asarray(s.checker_for(contact).GetFilteredCollisionMatrix()))
        want = s.drake_free_mask(Q, contact)
        assert 0 < want.sum() < len(Q)
        assert np.array_equal(s.free_mask(Q, contact), want)
        assert not (s.bound.free(Q, contact) & ~want).any()
