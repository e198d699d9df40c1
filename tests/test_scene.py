"""The Drake scene: collision checks against known geometry, contact sets, edges, threads,
mesh obstacles, and the GLB export."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from bristle.cli import main
from cell import kinematics as kin
from cell.cellfile import default_cell, default_cell_text, load_cell
from cell.contact import CANVAS, NO_CONTACT, SPONGE, WATER, paint_cup
from cell.frames import tool_down
from cell.reach import PAINT_YAWS, reach_margins
from cell.scene import BRISTLE_PADDING, ENV_PADDING, build_scene

CELL = default_cell()
UP = np.eye(3)


@pytest.fixture(scope="module")
def scene():
    return build_scene(CELL)


def brush_at(p_B, R_BS=UP, yaw=0.0, cell=CELL) -> np.ndarray:
    """A valid configuration with the brush tip at p_B pointing along -z of R_BS."""
    ik = kin.solve_ik_tcp(cell.arm, tool_down(p_B, yaw, R_BS),
                          cell.tool.X_FT)
    q, index = kin.nearest_solution(ik, np.zeros(6))
    assert index[0] >= 0, f"test setup: no IK solution at {p_B}"
    return q[0]


def on_canvas(u, v, h) -> np.ndarray:
    c = CELL.canvas
    return c.X_BC[:3, :3] @ [u, v, h] + c.X_BC[:3, 3]


def pairs(scene, q, contact=NO_CONTACT) -> set[tuple[str, str]]:
    return {(p.robot_body, p.other_body) for p in scene.colliding_pairs(q, contact)}


def test_home_is_free_in_every_contact_set(scene):
    assert scene.contacts == (NO_CONTACT, CANVAS, WATER, SPONGE,
                              *(paint_cup(f"grey{g}") for g in (10, 30, 50, 70, 90)))
    for contact in scene.contacts:
        assert scene.is_free(np.zeros(6), contact)
    assert scene.clearance(np.zeros(6)).distance > 0
    with pytest.raises(ValueError, match="contact paint in water is not one of this cell's"):
        scene.is_free(np.zeros(6), paint_cup("water"))


def test_brush_bodies_follow_our_fk(scene):
    """Drake's poses of the bristles (frame = TCP frame T) equal X_WB fk_tcp(q)."""
    plant = scene.plant
    context = plant.CreateDefaultContext()
    rng = np.random.default_rng(7)
    for q in rng.uniform(CELL.arm.lower, CELL.arm.upper, (20, 6)):
        plant.SetPositions(context, scene.arm_instance, q)
        for body in (scene.bodies.bristles, scene.bodies.holder):
            X = plant.EvalBodyPoseInWorld(context, body).GetAsMatrix4()
            np.testing.assert_allclose(X, CELL.X_WB @ kin.fk_tcp(CELL.arm, q, CELL.tool.X_FT),
                                       atol=1e-12)


def test_canvas_distance_is_the_height_of_the_tip(scene):
    for h in (0.004, 0.008, 0.015):
        q = brush_at(on_canvas(0.1, 0.15, h), CELL.canvas.X_BC[:3, :3], yaw=0.7)
        d = {(p.robot_body, p.other_body): p.distance for p in scene.pair_distances(q)}
        assert d[("bristles", "canvas")] == pytest.approx(h - BRISTLE_PADDING, abs=1e-9)
        holder_gap = h + CELL.tool.brush.length - ENV_PADDING
        assert d[("brush_holder", "canvas")] == pytest.approx(holder_gap, abs=1e-9)
        assert scene.is_free(q)


def test_canvas_contact_only_with_the_paint_filter(scene):
    R_BC = CELL.canvas.X_BC[:3, :3]
    for h in (0.0, -CELL.tool.brush.press_full, -CELL.tool.brush.press_max):  # touch .. press
        q = brush_at(on_canvas(0.2, 0.05, h), R_BC, yaw=1.2)
        assert not scene.is_free(q, NO_CONTACT)
        assert pairs(scene, q) == {("bristles", "canvas")}
        assert scene.is_free(q, CANVAS)
        assert not scene.is_free(q, paint_cup("grey10")) and not scene.is_free(q, SPONGE)
    # Pressed through the bristles, the holder hits the canvas even while painting.
    q = brush_at(on_canvas(0.2, 0.05, -CELL.tool.brush.length), R_BC)
    assert not scene.is_free(q, CANVAS)
    assert ("brush_holder", "canvas") in pairs(scene, q, CANVAS)
    # Pen-up travel height is free of everything.
    assert scene.is_free(brush_at(on_canvas(0.2, 0.05, CELL.motion.travel_height), R_BC))


def test_brush_into_a_cup_wall(scene):
    cup = CELL.cups[0]
    r_wall = cup.diameter / 2 + cup.wall / 2
    rim = cup.p_BO[2] + cup.wall + cup.depth
    for angle in np.radians([0, 135, 250]):
        offset = [r_wall * np.cos(angle), r_wall * np.sin(angle), 0.0]
        q = brush_at(cup.p_BO + offset + [0, 0, rim - 0.010])  # bristles 10 mm into the wall
        assert pairs(scene, q) == {("bristles", f"cup:{cup.name}")}
        assert scene.is_free(q, paint_cup(cup.name))  # wiping on this cup's rim is allowed
        assert not scene.is_free(q, paint_cup("grey30")) and not scene.is_free(q, CANVAS)
        q = brush_at(cup.p_BO + offset + [0, 0, rim - 0.030])  # holder 8 mm into the wall
        assert ("brush_holder", f"cup:{cup.name}") in pairs(scene, q, paint_cup(cup.name))
        assert not scene.is_free(q, paint_cup(cup.name))


def test_dipping_into_paint_water_and_sponge(scene):
    for cup in CELL.cups:
        contact = WATER if cup.kind == "water" else paint_cup(cup.name)
        q = brush_at(cup.p_BO + [0, 0, cup.wall + cup.level / 2])  # tip in the liquid
        assert pairs(scene, q) == {("bristles", f"cup:{cup.name}")}  # the liquid collides
        assert scene.is_free(q, contact)
        others = [c for c in scene.contacts if c not in (contact, NO_CONTACT)]
        assert not any(scene.is_free(q, c) for c in others)
    s = CELL.sponge
    q = brush_at(s.p_BO + [0.01, -0.01, s.size[2] - CELL.tool.brush.press_max])
    assert pairs(scene, q) == {("bristles", "sponge")}
    assert scene.is_free(q, SPONGE) and not scene.is_free(q, WATER)


def test_brush_into_the_table(scene):
    q = brush_at([0.40, -0.25, CELL.table.top_z - 0.010])
    for contact in (NO_CONTACT, CANVAS):
        assert not scene.is_free(q, contact)
        assert ("bristles", "table") in pairs(scene, q, contact)


def test_tip_below_the_table_is_always_a_collision(scene):
    """Independent reference: our FK puts the brush tip inside the table top."""
    rng = np.random.default_rng(11)
    Q = rng.uniform(CELL.arm.lower, CELL.arm.upper, (600, 6))
    p = kin.fk_tcp(CELL.arm, Q, CELL.tool.X_FT)[:, :3, 3]
    t = CELL.table
    inside = (p[:, 2] < t.top_z - 0.003) & np.all(np.abs(p[:, :2] - t.center_xy)
                                                   < t.size[:2] / 2, axis=1)
    assert inside.sum() > 20
    free = scene.free_mask(Q)
    assert not free[inside].any()
    assert free.any()
    # The vectorised mask agrees with one-by-one checks.
    assert [scene.is_free(q) for q in Q[:40]] == free[:40].tolist()


def test_edges(scene):
    R_BC = CELL.canvas.X_BC[:3, :3]
    up_a = brush_at(on_canvas(0.05, 0.05, CELL.motion.travel_height), R_BC)
    up_b = brush_at(on_canvas(0.20, 0.20, CELL.motion.travel_height), R_BC)
    down = brush_at(on_canvas(0.05, 0.05, -CELL.tool.brush.press_max), R_BC)
    assert scene.edge_free(up_a, up_b)
    assert not scene.edge_free(up_a, down) and scene.edge_free(up_a, down, CANVAS)
    np.testing.assert_array_equal(scene.edges_free([up_a, up_a], [up_b, down]), [True, False])
    # Free ends low on either side of the canvas stand: the swing between goes through it.
    right, left = brush_at([0.40, -0.25, 0.05]), brush_at([0.40, 0.25, 0.05])
    assert scene.is_free(right) and scene.is_free(left)
    assert not scene.edge_free(right, left)
    middle = pairs(scene, (right + left) / 2)
    assert middle & {("bristles", "obstacle:canvas stand"), ("brush_holder", "canvas")}


def test_every_reach_target_has_a_collision_free_solution(scene):
    margins = reach_margins(CELL, scene=scene)
    for m in margins:
        assert m.reachable, (m.target.label, m.problem)
        for q in m.q:  # the best solution at each yaw, checked again one by one
            assert scene.is_free(q, m.target.contact), m.target.label
    assert len(margins) * len(PAINT_YAWS) > 500


def test_threads_get_the_same_answers(scene):
    rng = np.random.default_rng(5)
    Q = rng.uniform(CELL.arm.lower, CELL.arm.upper, (200, 6))
    want = [scene.is_free(q, CANVAS) for q in Q]
    got: dict[int, list[bool]] = {}

    def worker(k: int) -> None:
        got[k] = [scene.is_free(q, CANVAS) for q in Q]

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(got[k] == want for k in range(3))


def test_mesh_obstacle_collides(tmp_path):
    import trimesh
    trimesh.creation.box(extents=(60, 60, 40)).export(tmp_path / "block.stl")
    text = default_cell_text().replace("[motion]", """[[obstacles]]
name = "block"
shape = "mesh"
file = "block.stl"
scale = 0.001
position_mm = [420, 0, 200]
rpy_deg = [0, 0, 30]

[motion]""", 1)
    (tmp_path / "cell.toml").write_text(text, encoding="utf-8")
    cell = load_cell(tmp_path / "cell.toml")
    scene = build_scene(cell)
    inside = brush_at([0.42, 0.0, 0.19], cell=cell)
    assert ("bristles", "obstacle:block") in pairs(scene, inside)
    beside = brush_at([0.42, 0.09, 0.19], cell=cell)  # 90 mm from its centre, 42 to a corner
    assert scene.is_free(beside) and scene.clearance(beside).other_body != "obstacle:block"


def test_export_glb(tmp_path, capsys):
    import trimesh
    from cell.export import X_GLTF_W, export_glb
    q = brush_at(on_canvas(0.1, 0.2, -CELL.tool.brush.press_max), CELL.canvas.X_BC[:3, :3])
    path = export_glb(CELL, tmp_path / "cell.glb", q)
    assert [p.name for p in tmp_path.iterdir()] == ["cell.glb"]  # no temporary file left
    glb = trimesh.load(path)
    meshes = glb.dump(concatenate=False) if hasattr(glb, "dump") else [glb]
    assert len(meshes) > 40
    bristles = glb.geometry["bristles"].copy()
    bristles.apply_transform(np.linalg.inv(X_GLTF_W))  # back to z up
    tip = on_canvas(0.1, 0.2, -CELL.tool.brush.press_max)
    assert bristles.bounds[0, 2] == pytest.approx(tip[2], abs=1e-6)
    assert np.all(bristles.bounds[0, :2] < tip[:2]) and np.all(bristles.bounds[1, :2] > tip[:2])
    # The CLI writes the same cell at home.
    out = tmp_path / "home.glb"
    assert main(["cell", "export", str(out)]) == 0
    assert out.stat().st_size > 10_000 and "wrote" in capsys.readouterr().out


def test_cell_show_prints_positions_and_margins(capsys):
    assert main(["cell", "show", "--no-collisions"]) == 0
    out = capsys.readouterr().out
    for words in ("canvas:  250 x 250 mm", "grey50", "water", "sponge:", "canvas corner (0, 0)",
                  "canvas corner (w, h)", "cup 'grey90'", "reach margins"):
        assert words in out, words
