"""The arm's collision pieces: they enclose the IRB 120's real links, Drake and every other
consumer use exactly them, and self-collision is checked where the real arm can collide.

Tests marked with the `real_arm` fixture read ROS-Industrial's meshes from
../shared/data/irb120 and skip when that folder is absent; the rest use the stored pieces.
"""

from __future__ import annotations

import numpy as np
import pytest

from cell import kinematics as kin
from cell.arm_geometry import LINKS, ConvexPiece, arm_pieces, link_points, read_pieces, write_pieces
from cell.scene import UNCHECKED_LINK_PAIRS
from conftest import SHARED_DATA

SURFACE_POINTS = 20_000  # per link, plus every vertex of the real mesh
CONFIGURATIONS = 200


@pytest.fixture(scope="module")
def real_arm():
    """link -> the real visual mesh (trimesh), from ../shared/data/irb120; skips if absent."""
    from cell.tools.real_arm import load_link_meshes

    folder = SHARED_DATA / "irb120"
    if not folder.is_dir():
        pytest.skip(f"the IRB 120 reference meshes are not in {folder} (see shared/data/README.md)")
    return load_link_meshes(folder)


def _query(scene, q):
    """Drake's geometry query object with the arm at q, and its inspector."""
    context = scene.diagram.CreateDefaultContext()
    scene.set_positions(context, q)
    sg = scene.diagram.scene_graph()
    query = sg.get_query_output_port().Eval(sg.GetMyContextFromRoot(context))
    return query, query.inspector()


def test_every_point_of_the_real_surface_is_inside_its_links_collision_geometry(real_arm, cell,
                                                                                scene):
    """Points on the real meshes, placed by bristle's own FK at 200 random configurations,
    against Drake's signed distance to the link's registered geometry (<= 0: inside)."""
    from cell.tools.real_arm import surface_points

    rng = np.random.default_rng(13)
    Q = rng.uniform(cell.arm.lower, cell.arm.upper, (CONFIGURATIONS, 6))
    points = {link: surface_points(real_arm[link], SURFACE_POINTS, seed=3) for link in LINKS}
    worst = dict.fromkeys(LINKS, -np.inf)
    for k, q in enumerate(Q):
        query, inspector = _query(scene, q)
        X = np.concatenate([np.eye(4)[None], kin.link_poses(cell.arm, q)])
        X_WB = np.asarray(cell.X_WB)
        for i, link in enumerate(LINKS):
            p_L = points[link][k::CONFIGURATIONS]  # every point, each in one configuration
            p_W = p_L @ (X_WB @ X[i])[:3, :3].T + (X_WB @ X[i])[:3, 3]
            for p in p_W:
                mine = [r.distance for r in query.ComputeSignedDistanceToPoint(p, 0.05)
                        if scene.plant.GetBodyFromFrameId(inspector.GetFrameId(r.id_G)).name()
                        == link]
                worst[link] = max(worst[link], min(mine, default=np.inf))
    print("largest distance of a real surface point outside its link's pieces (mm): "
          + ", ".join(f"{link} {max(d, 0.0) * 1e3:.1f}" for link, d in worst.items()))
    assert all(d <= 0.0 for d in worst.values()), worst
    assert sum(len(p) for p in points.values()) >= 7 * SURFACE_POINTS


def test_the_pieces_enclose_the_real_links_with_no_point_outside_in_the_link_frame(real_arm):
    """The same claim by plain half-space arithmetic on the stored pieces, for more points."""
    from cell.tools.real_arm import surface_points

    for link in LINKS:
        p = surface_points(real_arm[link], 4 * SURFACE_POINTS, seed=5)
        depth = np.min([piece.depth(p) for piece in arm_pieces()[link]], axis=0)
        assert depth.max() <= 0.0, (link, depth.max())
        # Negative control: the pieces shrunk by 2 % about their centre leave points out.
        shrunk = [ConvexPiece(q.name, 0.98 * (q.vertices - c) + c, q.faces)
                  for q in arm_pieces()[link] for c in [q.vertices.mean(axis=0)]]
        assert np.min([q.depth(p) for q in shrunk], axis=0).max() > 1e-4, link


def test_the_wrist_fork_and_the_flange_never_meet_on_the_real_arm(real_arm, cell):
    """Why link_4-link_6 is not checked: their relative pose depends on q5 and q6 only, and
    over the whole range the real meshes stay apart (python-fcl's exact mesh distance),
    while the enclosing pieces touch near the limits (so checking them would only give up
    reach). Negative control: the same pieces are reported colliding at |q5| = 120 deg."""
    trimesh = pytest.importorskip("trimesh")
    pytest.importorskip("fcl")
    assert UNCHECKED_LINK_PAIRS == (("link_4", "link_6"),)

    def manager(meshes):
        m = trimesh.collision.CollisionManager()
        for name, mesh in meshes.items():
            m.add_object(name, mesh)
        return m

    real = manager({"link_4": real_arm["link_4"], "link_6": real_arm["link_6"]})
    pieces = {f"{link}/{i}": trimesh.Trimesh(p.vertices, p.faces)
              for link in ("link_4", "link_6") for i, p in enumerate(arm_pieces()[link])}
    fat = manager(pieces)
    closest, pieces_touch = np.inf, False
    for q5 in np.radians(np.arange(-120.0, 120.01, 2.0)):
        for q6 in np.radians(np.arange(0.0, 360.0, 30.0)):
            X = kin.link_poses(cell.arm, np.array([0, 0, 0, 0, q5, q6]))
            real.set_transform("link_4", X[3])
            real.set_transform("link_6", X[5])
            closest = min(closest, real.min_distance_internal())
            for name in pieces:
                fat.set_transform(name, X[3] if name.startswith("link_4") else X[5])
            hit, names = fat.in_collision_internal(return_names=True)
            pieces_touch |= any({a[:6], b[:6]} == {"link_4", "link_6"} for a, b in names)
    print(f"real link_4-link_6 distance over q5 +-120 deg: at least {closest * 1e3:.1f} mm")
    assert closest > 0.010
    assert pieces_touch


def test_the_pieces_are_convex_closed_and_hold_what_drake_registered(scene):
    plant = scene.plant
    inspector = scene.diagram.scene_graph().model_inspector()
    from pydrake.geometry import Role

    for link in LINKS:
        pieces = arm_pieces()[link]
        assert 1 <= len(pieces) <= 6
        body = plant.GetBodyByName(link, scene.arm_instance)
        ids = inspector.GetGeometries(plant.GetBodyFrameIdIfExists(body.index()), Role.kProximity)
        assert len(ids) == len(pieces)
        for piece, g in zip(pieces, ids):
            V, F = piece.vertices, piece.faces
            assert len(V) - 3 * len(F) // 2 + len(F) == 2  # Euler: a closed polyhedron
            assert np.all(piece.depth(V) <= 1e-9)  # every vertex on or inside every plane
            hull = inspector.GetConvexHull(g)
            drake = np.array([hull.vertex(i) for i in range(hull.num_vertices())])
            d = np.linalg.norm(drake[:, None] - V[None], axis=2)
            assert d.min(axis=1).max() < 1e-9 and d.min(axis=0).max() < 1e-9
            assert np.allclose(inspector.GetPoseInFrame(g).GetAsMatrix4(), np.eye(4))


def test_the_obj_file_round_trip_and_its_errors():
    pieces = arm_pieces()["link_2"]
    back = read_pieces(write_pieces(pieces, "a header\nof two lines"))
    assert [p.name for p in back] == [p.name for p in pieces]
    for a, b in zip(pieces, back):
        np.testing.assert_array_equal(a.vertices, b.vertices)
        np.testing.assert_array_equal(a.faces, b.faces)
    with pytest.raises(ValueError, match=r"line 3: expected 'o NAME', 'v x y z' or a triangle"):
        read_pieces("o a\nv 0 0 0\nf 1 2 3 4\n")


def test_a_point_is_inside_a_piece_exactly_when_its_depth_says_so():
    """ConvexPiece.depth against a unit cube (independent reference: the coordinates)."""
    import trimesh

    cube = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    piece = ConvexPiece("cube/0", cube.vertices, cube.faces)
    p = np.random.default_rng(1).uniform(-1, 1, (2000, 3))
    inside = np.all(np.abs(p) <= 0.5, axis=1)
    assert np.array_equal(piece.depth(p) <= 0, inside)
    np.testing.assert_allclose(piece.depth(np.array([[0.2, 0.1, 0.0]])), [-0.3])


def test_every_consumer_takes_the_arm_from_the_pieces(cell, scene):
    """The verifier's sweeper, the planner's sweep and the GLB export all see the pieces."""
    from cell.export import cell_meshes
    from planner.motion.sweep import sweep_of
    from postprocess.verify.sweep import Sweeper

    sweeper = Sweeper(scene)
    sweep = sweep_of(scene)
    for link in LINKS[1:]:
        P = link_points(link)
        row = sweeper.row[scene.plant.GetBodyByName(link, scene.arm_instance).index()]
        assert sweeper.rho[row] == pytest.approx(np.linalg.norm(P, axis=1).max())
        # The planner's points: Drake's hull vertices of the pieces, in the link's joint frame.
        own = sweep._points[sweep._owner == sweep.body[link]]
        assert len(own) == len(P)
        assert np.linalg.norm(own[:, None] - P[None], axis=2).min(axis=1).max() < 1e-9
    meshes = cell_meshes(cell)
    for link in LINKS:
        volume = sum(meshes[f"{link}/{i}"].volume for i in range(len(arm_pieces()[link])))
        expected = sum(trimesh_volume(p) for p in arm_pieces()[link])
        assert volume == pytest.approx(expected, rel=1e-9)


def trimesh_volume(piece: ConvexPiece) -> float:
    import trimesh

    return trimesh.Trimesh(piece.vertices, piece.faces).volume


def test_self_collision_is_checked_for_every_pair_but_neighbours_and_the_wrist_fork(scene):
    plant, checker = scene.plant, scene.checker
    names = [*LINKS, "tool_adapter", "brush_holder", "bristles"]
    bodies = {n: plant.GetBodyByName(n, scene.arm_instance) for n in names}
    neighbours = {frozenset(LINKS[i:i + 2]) for i in range(6)}
    tool = {"tool_adapter", "brush_holder", "bristles"}
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            pair = frozenset((a, b))
            expected = (pair in neighbours or pair <= tool | {"link_6"}
                        or pair == frozenset(UNCHECKED_LINK_PAIRS[0]))
            assert checker.IsCollisionFilteredBetween(bodies[a], bodies[b]) == expected, pair


def test_the_elbow_folded_onto_the_rear_of_the_base_is_a_collision(scene):
    """The upper arm leant fully back and the elbow folded down: on the real arm link 3 runs
    into the rear of the base (python-fcl on the real meshes: they intersect), the kind of
    pair the earlier envelope shapes missed by up to 41 mm. Leant back 10 deg less, free."""
    q = np.radians([0.0, -110.0, -90.0, 0.0, 0.0, 0.0])
    by_pair = {frozenset((p.robot_body, p.other_body)): p.distance
               for p in scene.colliding_pairs(q)}
    assert by_pair[frozenset(("base_link", "link_3"))] < -0.040
    assert scene.is_free(np.radians([0.0, -95.0, -90.0, 0.0, 0.0, 0.0]))
