"""The cell as a GLB file (binary glTF) for any 3-D viewer: every object and the arm at q.

The shapes are the collision shapes of `cell.scene` (the arm's convex pieces from
`cell.arm_geometry`), coloured like its illustration. glTF is Y-up, so the robot's z-up world is turned
(x, y, z) -> (x, z, -y) on the way out; one unit is one metre.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cell import kinematics
from common.atomic import atomic_path
from cell.layout import Cell
from cell.scene_geometry import arm_parts, brush_parts, env_objects

#: World (z up) to glTF (y up).
X_GLTF_W = np.array([[1.0, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]])


def _mesh(kind: str, size, X: np.ndarray, colour):
    import trimesh
    if kind == "box":
        mesh = trimesh.creation.box(extents=size)
    elif kind == "cylinder":
        mesh = trimesh.creation.cylinder(radius=size[0], height=size[1], sections=48)
    elif kind == "convex":  # a ConvexPiece
        mesh = trimesh.Trimesh(size.vertices, size.faces)
    else:
        mesh = trimesh.load(size[0], force="mesh").copy()
        mesh.apply_scale(size[1])
    mesh.apply_transform(X)
    mesh.visual.face_colors = (np.asarray(colour) * 255).round().astype(np.uint8)
    return mesh


def cell_meshes(cell: Cell, q: np.ndarray | None = None) -> dict:
    """name -> trimesh.Trimesh in the world frame (z up), the arm at q (default: home)."""
    q = np.zeros(6) if q is None else np.asarray(q, dtype=float)
    X_WB = np.asarray(cell.X_WB)
    meshes = {}
    for o in env_objects(cell):
        for i, (kind, size, X_BS, rgba) in enumerate(o.parts):
            meshes[f"{o.name}/{i}"] = _mesh(kind, size, X_WB @ X_BS, rgba)
    X_Bi = np.concatenate([np.eye(4)[None], kinematics.link_poses(cell.arm, q)])
    for (link, parts), X_BL in zip(arm_parts().items(), X_Bi):
        for i, (kind, size, X_LS, rgba) in enumerate(parts):
            meshes[f"{link}/{i}"] = _mesh(kind, size, X_WB @ X_BL @ X_LS, rgba)
    X_BT = kinematics.fk_tcp(cell.arm, q, cell.tool.X_FT)
    for name, kind, size, X_TS, rgba in brush_parts(cell):
        meshes[name] = _mesh(kind, size, X_WB @ X_BT @ X_TS, rgba)
    return meshes


def export_glb(cell: Cell, path: str | Path, q: np.ndarray | None = None) -> Path:
    """Write the cell with the arm at q (default: home) to a GLB file, atomically."""
    import trimesh
    scene = trimesh.Scene()
    for name, mesh in cell_meshes(cell, q).items():
        mesh.apply_transform(X_GLTF_W)
        scene.add_geometry(mesh, node_name=name, geom_name=name)
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_bytes(scene.export(file_type="glb"))
    return path
