"""The cell's bodies and shapes in a MultibodyPlant: arm, brush, table, canvas, cups, sponge.

Shared by `cell.scene` (collision checking), `cell.export` (the GLB file) and anyone
building their own diagram (a simulation with a visualizer): `add_cell(plant, parser,
cell)` before `plant.Finalize()`. Every shape gets the same geometry for the proximity and
the illustration role, plus colour (paint in its grey). The arm's shapes are its convex
pieces (`cell.arm_geometry`), so what a viewer shows is what collides.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from cell.arm_geometry import LINKS, arm_pieces
from cell.layout import Cell, CupSpec

CUP_SEGMENTS = 16  # wall boxes per cup

COLOURS = {  # RGBA
    "table": (0.55, 0.42, 0.30, 1.0), "canvas": (0.96, 0.95, 0.90, 1.0),
    "cup": (0.85, 0.88, 0.92, 0.6), "water": (0.45, 0.65, 0.95, 0.7),
    "sponge": (0.95, 0.85, 0.30, 1.0), "obstacle": (0.6, 0.6, 0.65, 1.0),
    "holder": (0.55, 0.35, 0.20, 1.0), "bristles": (0.20, 0.15, 0.10, 1.0),
    "adapter": (0.35, 0.36, 0.38, 1.0), "arm": (0.93, 0.46, 0.10, 1.0),  # ABB-ish orange
}


class EnvKind(enum.Enum):
    TABLE = "table"
    CANVAS = "canvas"
    CUP = "cup"
    SPONGE = "sponge"
    OBSTACLE = "obstacle"


@dataclass(frozen=True)
class EnvObject:
    """One environment object: its body's name (in the plant and in reports: "table",
    "canvas", "cup:<name>", "sponge", "obstacle:<name>"), what it is, its shapes
    [(kind, size, X_BS, rgba)] in the base frame, and for a cup the cup's name."""

    name: str
    kind: EnvKind
    parts: list
    cup: str = ""


@dataclass(frozen=True)
class SceneBodies:
    """Bodies the collision filters refer to (pydrake RigidBody objects)."""

    holder: object
    bristles: object
    adapter: object | None  # the flange adapter, None when the tool has none
    env: dict  # environment body name -> body
    objects: dict  # environment body name -> its EnvObject


def translation(p) -> np.ndarray:
    X = np.eye(4)
    X[:3, 3] = p
    return X


def cup_parts(cup: CupSpec):
    """(kind, size, X_OS, rgba) of a cup's bottom disc, wall boxes and liquid, in the cup
    frame O (bottom centre, z up). The walls' inner faces lie on the inner diameter; the
    liquid collides too, so only a contact set that allows this cup lets the bristles in."""
    r_in, w = cup.diameter / 2, cup.wall
    height = w + cup.depth
    glass = COLOURS["cup"]
    parts = [("cylinder", (r_in + w, w), translation([0, 0, w / 2]), glass)]
    chord = 2 * (r_in + w) * np.tan(np.pi / CUP_SEGMENTS)  # outer chord: no gaps
    for k in range(CUP_SEGMENTS):
        a = 2 * np.pi * k / CUP_SEGMENTS
        X = np.eye(4)
        X[:3, :3] = [[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]]
        X[:3, 3] = [(r_in + w / 2) * np.cos(a), (r_in + w / 2) * np.sin(a), height / 2]
        parts.append(("box", (w, chord, height), X, glass))
    if cup.level > 0:
        liquid = COLOURS["water"] if cup.grey is None else (cup.grey, cup.grey, cup.grey, 1.0)
        parts.append(("cylinder", (r_in, cup.level), translation([0, 0, w + cup.level / 2]),
                      liquid))
    return parts


def arm_parts() -> dict:
    """link name -> [(kind, size, X_LS, rgba)] of the arm's convex pieces in the link frame."""
    return {link: [("convex", piece, np.eye(4), COLOURS["arm"]) for piece in arm_pieces()[link]]
            for link in LINKS}


def brush_parts(cell: Cell):
    """(body name, kind, size, X_TS, rgba) of the flange adapter (if any), the holder and the
    bristles in the tool frame T (TCP at the bristle tip, z out of the brush), stacked along
    tool z from the flange face. Flat bristles: width along x."""
    t, b = cell.tool, cell.tool.brush
    parts = []
    if t.adapter_length > 0:
        parts.append(("tool_adapter", "cylinder", (t.adapter_diameter / 2, t.adapter_length),
                      translation([0, 0, -b.length - t.holder_length - t.adapter_length / 2]),
                      COLOURS["adapter"]))
    parts.append(("brush_holder", "cylinder", (t.holder_diameter / 2, t.holder_length),
                  translation([0, 0, -b.length - t.holder_length / 2]), COLOURS["holder"]))
    if b.kind == "flat":
        shape = ("box", (b.width, b.thickness, b.length))
    else:
        shape = ("cylinder", (b.width / 2, b.length))
    return parts + [("bristles", *shape, translation([0, 0, -b.length / 2]),
                     COLOURS["bristles"])]


def env_objects(cell: Cell) -> list[EnvObject]:
    """Every environment object of the cell, with its shapes in the base frame."""
    tb, c, s = cell.table, cell.canvas, cell.sponge
    out = [EnvObject("table", EnvKind.TABLE, [
               ("box", tuple(tb.size), translation([*tb.center_xy, tb.top_z - tb.size[2] / 2]),
                COLOURS["table"])]),
           EnvObject("canvas", EnvKind.CANVAS, [
               ("box", (c.width, c.height, c.thickness),
                c.X_BC @ translation([c.width / 2, c.height / 2, -c.thickness / 2]),
                COLOURS["canvas"])])]
    for cup in cell.cups:
        X_BO = translation(cup.p_BO)
        out.append(EnvObject(f"cup:{cup.name}", EnvKind.CUP,
                             [(k, size, X_BO @ X, rgba) for k, size, X, rgba in cup_parts(cup)],
                             cup.name))
    out.append(EnvObject("sponge", EnvKind.SPONGE, [
        ("box", tuple(s.size), translation(s.p_BO + [0, 0, s.size[2] / 2]), COLOURS["sponge"])]))
    for o in cell.obstacles:
        size = {"box": lambda: tuple(o.size), "cylinder": lambda: (o.radius, o.length),
                "mesh": lambda: (o.mesh_path, o.mesh_scale)}[o.shape]()
        out.append(EnvObject(f"obstacle:{o.name}", EnvKind.OBSTACLE,
                             [(o.shape, size, o.X_BO, COLOURS["obstacle"])]))
    return out


def _shape(kind: str, size):
    from pydrake.geometry import Box, Convex, Cylinder, Mesh
    if kind == "box":
        return Box(*size), Box(*size)
    if kind == "cylinder":
        return Cylinder(*size), Cylinder(*size)
    if kind == "convex":  # a ConvexPiece
        shape = Convex(np.asarray(size.vertices, float).T.copy(), size.name)
        return shape, shape
    import trimesh
    from pydrake.common import MemoryFile
    from pydrake.geometry import InMemoryMesh
    mesh = trimesh.load(size[0], force="mesh")  # any format trimesh reads, handed over as OBJ
    data = MemoryFile(mesh.export(file_type="obj"), ".obj", size[0])
    return (Convex(InMemoryMesh(mesh_file=data), size[1]),
            Mesh(InMemoryMesh(mesh_file=data), size[1]))


def _register(plant, body, name: str, kind: str, size, X, colour) -> None:
    from pydrake.math import RigidTransform
    from pydrake.multibody.plant import CoulombFriction
    collision, visual = _shape(kind, size)
    X = RigidTransform(np.asarray(X))
    plant.RegisterCollisionGeometry(body, X, collision, name, CoulombFriction(0.5, 0.5))
    plant.RegisterVisualGeometry(body, X, visual, name + "_visual", np.array(colour))


def add_cell(plant, parser, cell: Cell, arm: dict | None = None):
    """Add the arm (welded at X_WB; its shapes `arm`, default `arm_parts()`), the brush and
    the environment; returns (arm model instance, SceneBodies). Call before
    plant.Finalize()."""
    from pydrake.math import RigidTransform
    from pydrake.multibody.tree import RotationalInertia, SpatialInertia

    from cell.urdf import arm_urdf
    (instance,) = parser.AddModelsFromString(arm_urdf(cell.arm), "urdf")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", instance),
                     RigidTransform(np.asarray(cell.X_WB)))
    for link, parts in (arm or arm_parts()).items():
        body = plant.GetBodyByName(link, instance)
        for i, (kind, size, X_LS, rgba) in enumerate(parts):
            _register(plant, body, f"{link}/{i}", kind, size, X_LS, rgba)
    tool0 = plant.GetFrameByName("tool0", instance)
    X_TF = np.linalg.inv(cell.tool.X_FT)
    brush = {}
    for name, kind, size, X_TS, rgba in brush_parts(cell):
        inertia = SpatialInertia.Zero() if name != "brush_holder" else \
            SpatialInertia.MakeFromCentralInertia(  # the whole tool as a point mass at its cog
                cell.tool.mass, (X_TF @ [*cell.tool.cog, 1.0])[:3], RotationalInertia(0, 0, 0))
        body = plant.AddRigidBody(name, instance, inertia)
        plant.WeldFrames(tool0, body.body_frame(), RigidTransform(np.asarray(cell.tool.X_FT)))
        _register(plant, body, name, kind, size, X_TS, rgba)
        brush[name] = body
    env_instance = plant.AddModelInstance("cell")
    env = {}
    X_WB = np.asarray(cell.X_WB)
    objects = {o.name: o for o in env_objects(cell)}
    for name, o in objects.items():
        body = plant.AddRigidBody(name, env_instance, SpatialInertia.Zero())
        plant.WeldFrames(plant.world_frame(), body.body_frame(), RigidTransform(X_WB))
        for i, (kind, size, X_BS, rgba) in enumerate(o.parts):
            _register(plant, body, f"{name}/{i}", kind, size, X_BS, rgba)
        env[name] = body
    return instance, SceneBodies(brush["brush_holder"], brush["bristles"],
                                 brush.get("tool_adapter"), env, objects)
