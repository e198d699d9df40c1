"""The cell file: a TOML description of the painting cell, read into a checked `Cell`.

Format (see `cell/default_cell.toml`, which `bristle cell init` writes, for every key with
comments). Units are part of each key name: `_mm` millimetres, `_deg` degrees, `_mm_s`
mm/s, `_deg_s` deg/s, `_deg_s2` deg/s^2, `_mm2` mm^2, `_kg` kilograms; plain numbers
(`grey`, `scale`) have none. Positions are in the robot base frame; orientations are
`rpy_deg = [roll, pitch, yaw]` about the fixed x, y, z axes (R = Rz Ry Rx).

    name                         text
    [robot]                      base_position_mm, base_rpy_deg (base in the world);
                                 optional 6-lists lower_deg, upper_deg, max_speed_deg_s,
                                 max_accel_deg_s2 and singularity_margin_deg (defaults:
                                 cell.arm.IRB120; limits may be narrowed, speeds lowered)
    [table]                      top_z_mm, center_xy_mm, size_mm
    [tool]                       name, tcp_position_mm, tcp_rpy_deg (TCP in the flange frame),
                                 mass_kg (> 0), cog_mm, holder_diameter_mm, holder_length_mm,
                                 adapter_diameter_mm and adapter_length_mm (optional, both
                                 or neither: the flange adapter)
    [tool.brush]                 kind ("flat" | "round"), width_mm, thickness_mm, length_mm,
                                 press_full_mm, press_max_mm, paint_per_dip_mm2
    [canvas]                     width_mm, height_mm, thickness_mm, position_mm (the frame's
                                 corner on the surface), rpy_deg
    [[cups]]                     name, kind ("paint" | "water"), grey (paint only, 0..1),
                                 position_mm (outside bottom centre), diameter_mm, depth_mm
                                 (inside), wall_mm (also the bottom's thickness), level_mm
    [sponge]                     position_mm (bottom face centre), size_mm
    [[obstacles]]                name, shape ("box" | "cylinder" | "mesh"), position_mm,
                                 rpy_deg, and size_mm (box) | radius_mm, length_mm
                                 (cylinder) | file, scale (mesh; relative to the cell file)
    [motion]                     approach_height_mm, travel_height_mm, cup_clearance_mm,
                                 paint_speed_mm_s, approach_speed_mm_s, travel_speed_mm_s,
                                 touchdown_length_mm, slow_height_mm (optional)

Checks, each reported as `CellFileError` naming the file and dotted key (`cups[2].depth_mm`,
counting from 0): unknown and missing keys, types, units, signs, non-finite values, joint
overrides beyond the data sheet, an inconsistent brush, duplicate cup names or greys, not
exactly one water cup, footprints that overlap (cups, canvas, sponge), objects sunk into the
table, missing mesh files, and anything the brush cannot reach (`cell.reach`).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import tomllib
from importlib import resources
from pathlib import Path

import numpy as np

from cell import placement
from cell.arm import IRB120
from cell.frames import rpy_matrix
from cell.layout import (BrushSpec, CanvasSpec, Cell, CupSpec, MotionSpec, ObstacleSpec,
                         SpongeSpec, TableSpec, ToolSpec)
from cell.tomlread import CellFileError, TomlTable
from common import atomic

__all__ = ["CellFileError", "load_cell", "parse_cell", "default_cell", "default_cell_text",
           "write_default_cell"]

DEFAULT_SOURCE = "<default cell>"


def default_cell_text() -> str:
    """The embedded default cell file, with its comments (what `bristle cell init` writes)."""
    return resources.files("cell").joinpath("default_cell.toml").read_text(encoding="utf-8")


@functools.lru_cache(maxsize=1)
def default_cell() -> Cell:
    """The paper's cell, parsed from the embedded default file (arrays are read-only)."""
    return parse_cell(default_cell_text(), DEFAULT_SOURCE)


def load_cell(path: str | Path | None = None) -> Cell:
    """Read and check a cell file; None gives the embedded default."""
    if path is None:
        return default_cell()
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise CellFileError(str(path), None, f"cannot read the cell file ({exc.strerror})")
    return parse_cell(text, str(path), base_dir=path.resolve().parent)


def write_default_cell(path: str | Path, force: bool = False) -> Path:
    """Write the default cell file for editing; refuses to overwrite unless `force`."""
    path = Path(path)
    if path.exists() and not force:
        raise FileExistsError(f"{path} exists; pass --force to overwrite it")
    atomic.write_text(path, default_cell_text())
    return path


def parse_cell(text: str, source: str = "<string>", base_dir: Path | None = None) -> Cell:
    """Parse cell-file text. `source` names it in errors; mesh files resolve against `base_dir`."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise CellFileError(source, None, f"not valid TOML: {exc}") from None
    top = TomlTable(data, "", source)
    name = top.text("name", default=Path(source).stem)
    arm, X_WB = _robot(top.table("robot"))
    table = _table(top.table("table"))
    tool = _tool(top.table("tool"))
    canvas = _canvas(top.table("canvas"), tool)
    cups = tuple(_cup(t) for t in top.tables("cups"))
    sponge = _sponge(top.table("sponge"))
    obstacles = tuple(_obstacle(t, base_dir or Path.cwd()) for t in top.tables("obstacles"))
    motion = _motion(top.table("motion"))
    top.finish()
    cell = Cell(name=name, arm=arm, X_WB=X_WB, table=table, tool=tool, canvas=canvas,
                cups=cups, sponge=sponge, motion=motion, obstacles=obstacles, source=source)
    _check_cups(cell)
    placement.check_layout(cell)
    from cell import reach  # the IK is only needed once the file is well formed
    reach.check_reach(cell)
    return cell


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


def _pose(t: TomlTable, position_key: str, rpy_key: str) -> np.ndarray:
    X = np.eye(4)
    X[:3, 3] = t.vector(position_key, 3)
    X[:3, :3] = rpy_matrix(t.vector(rpy_key, 3))
    return _frozen(X)


def _robot(t: TomlTable):
    X_WB = _pose(t, "base_position_mm", "base_rpy_deg")
    d = IRB120
    lower = t.vector("lower_deg", 6, default=d.lower)
    upper = t.vector("upper_deg", 6, default=d.upper)
    speed = t.vector("max_speed_deg_s", 6, sign="+", default=d.max_velocity)
    accel = t.vector("max_accel_deg_s2", 6, sign="+", default=d.max_acceleration)
    margin = t.number("singularity_margin_deg", sign="+", hi=45, default=d.singularity_margin)
    t.finish()
    eps = 1e-9
    for key, value, ok, what in (
            ("lower_deg", lower, lower >= d.lower - eps, np.degrees(d.lower)),
            ("upper_deg", upper, upper <= d.upper + eps, np.degrees(d.upper)),
            ("upper_deg", upper, upper > lower, None),
            ("max_speed_deg_s", speed, speed <= d.max_velocity + eps, np.degrees(d.max_velocity))):
        if not ok.all():
            i = int(np.argmin(ok))
            if what is None:
                raise t.error(f"{key}[{i}]", f"axis {i + 1}: the upper limit "
                              f"{math.degrees(upper[i]):g} must be above the lower limit "
                              f"{math.degrees(lower[i]):g}")
            raise t.error(f"{key}[{i}]", f"axis {i + 1}: {math.degrees(value[i]):g} is beyond "
                          f"the {d.name} data sheet ({what[i]:g}); limits may only be narrowed "
                          "and speeds only lowered")
    arm = dataclasses.replace(d, lower=lower, upper=upper, max_velocity=speed,
                              max_acceleration=accel, singularity_margin=margin)
    return arm, X_WB


def _table(t: TomlTable) -> TableSpec:
    spec = TableSpec(top_z=t.number("top_z_mm"), size=_frozen(t.vector("size_mm", 3, sign="+")),
                     center_xy=_frozen(t.vector("center_xy_mm", 2)))
    t.finish()
    return spec


def _tool(t: TomlTable) -> ToolSpec:
    X_FT = _pose(t, "tcp_position_mm", "tcp_rpy_deg")
    b = t.table("brush")
    brush = BrushSpec(kind=b.text("kind", ("flat", "round")),
                      width=b.number("width_mm", sign="+"),
                      thickness=b.number("thickness_mm", sign="+"),
                      length=b.number("length_mm", sign="+"),
                      press_full=b.number("press_full_mm", sign="+"),
                      press_max=b.number("press_max_mm", sign="+"),
                      paint_per_dip=b.number("paint_per_dip_mm2", sign="+"))
    b.finish()
    if brush.kind == "flat" and brush.thickness > brush.width:
        raise b.error("thickness_mm", "a flat brush is thinner than it is wide (width_mm)")
    if brush.press_full > brush.press_max:
        raise b.error("press_full_mm", "must not exceed press_max_mm")
    if brush.press_max >= brush.length:
        raise b.error("press_max_mm", "must be below the bristle length length_mm "
                      "(deeper would press the holder onto the canvas)")
    spec = ToolSpec(name=t.text("name"), X_FT=X_FT, mass=t.number("mass_kg", sign="+"),
                    cog=_frozen(t.vector("cog_mm", 3)),
                    holder_diameter=t.number("holder_diameter_mm", sign="+"),
                    holder_length=t.number("holder_length_mm", sign="+"), brush=brush,
                    adapter_diameter=t.number("adapter_diameter_mm", sign="+", default=0.0),
                    adapter_length=t.number("adapter_length_mm", sign="+", default=0.0))
    if t.has("adapter_diameter_mm") != t.has("adapter_length_mm"):
        key = "adapter_length_mm" if t.has("adapter_diameter_mm") else "adapter_diameter_mm"
        raise t.error(key, "the flange adapter needs both adapter_diameter_mm and "
                      "adapter_length_mm (or neither, for a holder straight from the flange)")
    t.finish()
    # Adapter, holder and bristles run along tool z from the flange face to the TCP.
    z_FT = X_FT[:3, 2]
    if z_FT[2] < 0.5:
        raise t.error("tcp_rpy_deg", "the tool z axis must point away from the flange "
                      "(within 60 deg of the flange z axis)")
    reach = X_FT[2, 3] / z_FT[2]  # flange face to TCP along tool z
    if abs(reach - spec.adapter_length - spec.holder_length - brush.length) > 1e-3:
        adapter = f"adapter ({spec.adapter_length * 1e3:g} mm) + " if spec.adapter_length else ""
        raise t.error("holder_length_mm", f"{adapter}holder ({spec.holder_length * 1e3:g} mm) + "
                      f"bristles ({brush.length * 1e3:g} mm) must add up to the TCP's distance "
                      f"from the flange face along tool z ({reach * 1e3:g} mm)")
    return spec


def _canvas(t: TomlTable, tool: ToolSpec) -> CanvasSpec:
    spec = CanvasSpec(width=t.number("width_mm", sign="+"), height=t.number("height_mm", sign="+"),
                      thickness=t.number("thickness_mm", sign="+"),
                      X_BC=_pose(t, "position_mm", "rpy_deg"))
    t.finish()
    if spec.thickness <= tool.brush.press_max:
        raise t.error("thickness_mm", f"the board must be thicker than the brush's press "
                      f"(tool.brush.press_max_mm = {tool.brush.press_max * 1e3:g}): a pressed "
                      "brush tip lies that far inside it")
    return spec


def _cup(t: TomlTable) -> CupSpec:
    kind = t.text("kind", ("paint", "water"))
    grey = t.number("grey", lo=0.0, hi=1.0) if kind == "paint" else None
    if kind == "water" and t.has("grey"):
        raise t.error("grey", "a water cup has no grey")
    spec = CupSpec(name=t.text("name"), kind=kind, grey=grey,
                   p_BO=_frozen(t.vector("position_mm", 3)),
                   diameter=t.number("diameter_mm", sign="+"), depth=t.number("depth_mm", sign="+"),
                   wall=t.number("wall_mm", sign="+"), level=t.number("level_mm", sign="0+"))
    t.finish()
    if spec.level > spec.depth:
        raise t.error("level_mm", f"the level must not exceed depth_mm ({spec.depth * 1e3:g})")
    return spec


def _check_cups(cell: Cell) -> None:
    def err(i: int, key: str, message: str) -> CellFileError:
        return CellFileError(cell.source, f"cups[{i}].{key}", message)

    names: dict[str, int] = {}
    greys: dict[float, int] = {}
    for i, cup in enumerate(cell.cups):
        if cup.name in names:
            raise err(i, "name", f"duplicate cup name {cup.name!r} (also cups[{names[cup.name]}])")
        names[cup.name] = i
        if cup.grey is not None:
            same = [j for g, j in greys.items() if abs(g - cup.grey) < 1e-6]
            if same:
                raise err(i, "grey", f"duplicate grey {cup.grey:g} (also cups[{same[0]}])")
            greys[cup.grey] = i
    water = [i for i, c in enumerate(cell.cups) if c.kind == "water"]
    if len(water) != 1:
        where = f"cups[{water[1]}].kind" if water else "cups"
        raise CellFileError(cell.source, where, f"expected exactly one cup with kind = 'water' "
                            f"(for cleaning the brush), found {len(water)}")
    if not cell.paint_cups:
        raise CellFileError(cell.source, "cups", "expected at least one cup with kind = 'paint'")


def _sponge(t: TomlTable) -> SpongeSpec:
    spec = SpongeSpec(p_BO=_frozen(t.vector("position_mm", 3)),
                      size=_frozen(t.vector("size_mm", 3, sign="+")))
    t.finish()
    return spec


def _obstacle(t: TomlTable, base_dir: Path) -> ObstacleSpec:
    shape = t.text("shape", ("box", "cylinder", "mesh"))
    kw = dict(name=t.text("name"), shape=shape, X_BO=_pose(t, "position_mm", "rpy_deg"))
    if shape == "box":
        kw["size"] = _frozen(t.vector("size_mm", 3, sign="+"))
    elif shape == "cylinder":
        kw.update(radius=t.number("radius_mm", sign="+"), length=t.number("length_mm", sign="+"))
    else:
        path = (base_dir / t.text("file")).resolve()
        kw.update(mesh_path=str(path), mesh_scale=t.number("scale", sign="+", default=1.0))
        if not path.is_file():
            raise t.error("file", f"mesh file not found: {path}")
        import trimesh
        try:
            mesh = trimesh.load(path, force="mesh")
        except Exception as exc:  # trimesh raises many kinds for unreadable files
            raise t.error("file", f"trimesh cannot read {path}: {exc}") from None
        if len(getattr(mesh, "vertices", ())) < 4:
            raise t.error("file", f"{path} holds no 3-D mesh")
    t.finish()
    return ObstacleSpec(**kw)


def _motion(t: TomlTable) -> MotionSpec:
    spec = MotionSpec(
        approach_height=t.number("approach_height_mm", sign="+"),
        travel_height=t.number("travel_height_mm", sign="+"),
        cup_clearance=t.number("cup_clearance_mm", sign="+"),
        paint_speed=t.number("paint_speed_mm_s", sign="+"),
        approach_speed=t.number("approach_speed_mm_s", sign="+"),
        travel_speed=t.number("travel_speed_mm_s", sign="+"),
        touchdown_length=t.number("touchdown_length_mm", sign="0+"),
        slow_height=t.number("slow_height_mm", sign="+", default=None))
    t.finish()
    if spec.travel_height < spec.approach_height:
        raise t.error("travel_height_mm", "must be at least approach_height_mm")
    if spec.slow_height is not None and spec.slow_height > spec.approach_height:
        raise t.error("slow_height_mm", "must be at most approach_height_mm")
    return spec
