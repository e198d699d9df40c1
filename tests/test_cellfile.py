"""The cell file: the embedded default, its round trip through `bristle cell init`, reach of
everything in it, and clear errors for bad files."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from bristle.cli import main
from cell import kinematics
from cell.arm import IRB120
from cell.cellfile import (CellFileError, default_cell, default_cell_text, load_cell,
                           parse_cell)
from cell.frames import rpy_matrix, tool_down
from cell.reach import reach_margins


def _same(a, b, path="cell") -> None:
    """Recursive equality of dataclasses, tuples and arrays (arrays to 1e-12)."""
    if dataclasses.is_dataclass(a):
        assert type(a) is type(b), path
        for f in dataclasses.fields(a):
            _same(getattr(a, f.name), getattr(b, f.name), f"{path}.{f.name}")
    elif isinstance(a, tuple):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{path}[{i}]")
    elif isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        np.testing.assert_allclose(a, b, atol=1e-12, err_msg=path)
    else:
        assert a == b, path


def test_default_cell_is_the_papers_cell():
    cell = default_cell()
    assert len(cell.paint_cups) == 5 and cell.water_cup.kind == "water"
    np.testing.assert_allclose(cell.greys, [0.1, 0.3, 0.5, 0.7, 0.9])
    np.testing.assert_allclose(cell.X_WB, np.eye(4))
    assert cell.table.top_z == 0.0
    # Flat brush held vertical: tool z = flange z, TCP a little over 0.1 m out.
    assert cell.tool.brush.kind == "flat"
    np.testing.assert_allclose(cell.tool.X_FT[:3, :3], np.eye(3))
    assert 0.1 < cell.tool.X_FT[2, 3] < 0.13 and cell.tool.mass > 0
    # Horizontal canvas, z up, about 0.25 m square, corners where the file says (mm -> m,
    # rpy [0, 0, 90]: canvas x = base +y, canvas y = base -x).
    c = cell.canvas
    assert (c.width, c.height) == (0.25, 0.25)
    np.testing.assert_allclose(c.X_BC[:3, 2], [0, 0, 1], atol=1e-15)
    far = c.X_BC @ [c.width, c.height, 0, 1]
    np.testing.assert_allclose(c.X_BC[:3, 3], [0.5, -0.125, 0.12], atol=1e-15)
    np.testing.assert_allclose(far[:3], [0.25, 0.125, 0.12], atol=1e-15)
    assert cell.arm.name == IRB120.name
    np.testing.assert_array_equal(cell.arm.lower, IRB120.lower)
    assert cell.cup_for_grey(0.34).name == "grey30"


def test_rpy_matches_drake():
    from pydrake.math import RollPitchYaw
    rng = np.random.default_rng(3)
    for rpy in rng.uniform(-np.pi, np.pi, (20, 3)):
        np.testing.assert_allclose(rpy_matrix(rpy), RollPitchYaw(rpy).ToRotationMatrix().matrix(),
                                   atol=1e-14)


def test_init_round_trip(tmp_path, capsys):
    path = tmp_path / "my_cell.toml"
    assert main(["cell", "init", str(path)]) == 0
    assert path.read_text(encoding="utf-8") == default_cell_text()
    cell = load_cell(path)
    assert cell.source == str(path)
    _same(dataclasses.replace(cell, source="x"), dataclasses.replace(default_cell(), source="x"))
    # Refuses to overwrite an edited file without --force.
    path.write_text("edited", encoding="utf-8")
    assert main(["cell", "init", str(path)]) == 1
    assert "--force" in capsys.readouterr().err
    assert path.read_text(encoding="utf-8") == "edited"
    assert main(["cell", "init", str(path), "--force"]) == 0
    assert path.read_text(encoding="utf-8") == default_cell_text()


def test_everything_in_the_default_cell_is_reachable_with_margin():
    cell = default_cell()
    margins = reach_margins(cell)
    groups = {m.target.group for m in margins}
    assert groups == {"canvas", "sponge", *(f"cup {c.name!r}" for c in cell.cups)}
    for m in margins:
        assert m.reachable, (m.target.label, m.problem)
        assert m.reach_margin > 0.05, m.target.label  # wrist centre 50 mm inside the shell
        assert m.joint_margin > np.radians(15), m.target.label
        assert m.wrist_angle > np.radians(20), m.target.label
        # The solutions are real: FK (not the IK) puts the brush tip on the target, pointing
        # straight into the surface, at every yaw.
        X = kinematics.fk_tcp(cell.arm, m.q, cell.tool.X_FT)
        want = tool_down(m.target.p_B, np.radians(np.arange(0, 180, 30)), m.target.R_BS)
        dp, da = kinematics.pose_error(X, want)
        assert dp.max() < 1e-9 and da.max() < 1e-9
        assert cell.arm.within_limits(m.q).all()


def test_joint_limits_may_be_narrowed():
    text = default_cell_text().replace(
        "# lower_deg = [-165, -110, -110, -160, -120, -400]",
        "lower_deg = [-165, -110, -110, -160, -115, -400]").replace(
        "# upper_deg = [165, 110, 70, 160, 120, 400]", "upper_deg = [165, 110, 70, 160, 115, 400]")
    arm = parse_cell(text, "narrow.toml").arm
    np.testing.assert_allclose(np.degrees(arm.lower[4]), -115)
    np.testing.assert_allclose(np.degrees(arm.upper[4]), 115)
    np.testing.assert_array_equal(arm.max_velocity, IRB120.max_velocity)


_MESH_OBSTACLE = """
[[obstacles]]
name = "clamp"
shape = "mesh"
file = "no_such_clamp.stl"
position_mm = [0, 0, 0]
rpy_deg = [0, 0, 0]
"""

# (what is wrong, replace this, with that, key in the error, words in the message)
BAD_FILES = [
    ("slow height above the approach height", "slow_height_mm = 5 ", "slow_height_mm = 20 ",
     "motion.slow_height_mm", "at most approach_height_mm"),
    ("unknown key / wrong unit", "width_mm = 250", "width_cm = 250", "canvas.width_cm",
     "did you mean 'width_mm'"),
    ("missing key", "depth_mm = 40\n", "", "cups[0].depth_mm", "missing key"),
    ("wrong type", "mass_kg = 0.12", 'mass_kg = "light"', "tool.mass_kg", "expected a number"),
    ("negative size", 'grey = 0.5\nposition_mm = [136.7, 397.1, 0]\ndiameter_mm = 50',
     'grey = 0.5\nposition_mm = [136.7, 397.1, 0]\ndiameter_mm = -50', "cups[2].diameter_mm",
     "expected a positive value in mm"),
    ("non-finite", "height_mm = 250", "height_mm = nan", "canvas.height_mm", "finite"),
    ("tool mass <= 0", "mass_kg = 0.12", "mass_kg = 0", "tool.mass_kg", "positive"),
    ("cup overlapping the canvas", "position_mm = [270.0, 321.7, 0]",
     "position_mm = [400, 150, 0]", "cups[0].position_mm", "overlaps the canvas"),
    ("cup overlapping a cup", "position_mm = [206.8, 365.5, 0]",
     "position_mm = [250, 330, 0]", "cups[1].position_mm", "overlaps cup 'grey10'"),
    ("canvas out of reach", "position_mm = [500, -125, 120]", "position_mm = [650, -125, 120]",
     "canvas.position_mm", "out of reach"),
    ("cup out of reach", "position_mm = [-14.7, 419.7, 0]", "position_mm = [-20, 600, 0]",
     "cups[4].position_mm", "out of reach"),
    ("no water cup", 'name = "water"\nkind = "water"',
     'name = "water"\nkind = "paint"\ngrey = 0.95', "cups",
     "exactly one cup with kind = 'water'"),
    ("duplicate grey", "grey = 0.3", "grey = 0.1", "cups[1].grey", "duplicate grey"),
    ("duplicate cup name", 'name = "grey30"', 'name = "grey10"', "cups[1].name",
     "duplicate cup name"),
    ("grey out of range", "grey = 0.9", "grey = 1.5", "cups[4].grey", "[0.0, 1.0]"),
    ("brush kind", 'kind = "flat"', 'kind = "fan"', "tool.brush.kind", "'flat' or 'round'"),
    ("press deeper than bristles", "press_max_mm = 6", "press_max_mm = 30",
     "tool.brush.press_max_mm", "bristle length"),
    ("holder does not reach the TCP", "holder_length_mm = 73", "holder_length_mm = 60",
     "tool.holder_length_mm", "adapter (15 mm) + holder (60 mm) + bristles (22 mm) must add up "
     "to the TCP's distance from the flange face along tool z (110 mm)"),
    ("adapter without a length", "adapter_length_mm = 15\n", "", "tool.adapter_length_mm",
     "needs both adapter_diameter_mm and adapter_length_mm"),
    ("adapter of no length", "adapter_length_mm = 15", "adapter_length_mm = 0",
     "tool.adapter_length_mm", "expected a positive value in mm, got 0"),
    ("joint limit beyond the data sheet", "# upper_deg = [165, 110, 70, 160, 120, 400]",
     "upper_deg = [165, 110, 70, 160, 130, 400]", "robot.upper_deg[4]", "data sheet"),
    ("list of the wrong length", "cog_mm = [0, 0, 45]", "cog_mm = [0, 45]", "tool.cog_mm",
     "list of 3 numbers in mm"),
    ("sunk into the table", "position_mm = [157.3, -389.4, 0]",
     "position_mm = [157.3, -389.4, -20]", "sponge.position_mm", "below the table top"),
    ("canvas thinner than the press", "thickness_mm = 20", "thickness_mm = 4",
     "canvas.thickness_mm", "thicker than the brush's press"),
    ("mesh file not found", "[motion]", _MESH_OBSTACLE + "\n[motion]", "obstacles[1].file",
     "mesh file not found"),
    ("not TOML", "[motion]", "[motion", None, "not valid TOML"),
]

@pytest.mark.parametrize("what, old, new, key, words", BAD_FILES, ids=[b[0] for b in BAD_FILES])
def test_bad_cell_file(tmp_path, what, old, new, key, words):
    text = default_cell_text()
    assert text.count(old) >= 1, f"test setup: {old!r} not in the default file"
    path = tmp_path / "bad_cell.toml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    with pytest.raises(CellFileError) as info:
        load_cell(path)
    err = info.value
    assert isinstance(err, ValueError)
    assert err.key == key, str(err)
    assert str(path) in str(err) and words in str(err), str(err)
    if key:
        assert f": {key}: " in str(err)


def test_bad_file_through_the_cli(tmp_path, capsys):
    path = tmp_path / "typo.toml"
    path.write_text(default_cell_text().replace("travel_height_mm", "travel_hieght_mm"),
                    encoding="utf-8")
    assert main(["cell", "show", "--cell", str(path), "--no-collisions"]) == 1
    err = capsys.readouterr().err
    assert "motion.travel_hieght_mm" in err and "travel_height_mm" in err


def test_mesh_obstacle_resolves_against_the_cell_file(tmp_path):
    import trimesh
    (tmp_path / "meshes").mkdir()
    trimesh.creation.box(extents=(60, 40, 30)).export(tmp_path / "meshes" / "clamp.stl")
    text = default_cell_text().replace("[motion]", _MESH_OBSTACLE.replace(
        "no_such_clamp.stl", "meshes/clamp.stl") + "scale = 0.001\n\n[motion]", 1)
    path = tmp_path / "cell.toml"
    path.write_text(text, encoding="utf-8")
    o = load_cell(path).obstacles[1]
    assert o.shape == "mesh" and Path(o.mesh_path) == (tmp_path / "meshes" / "clamp.stl").resolve()
    assert o.mesh_scale == 0.001
