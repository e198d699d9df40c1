"""The IRB 120's published link meshes (ROS-Industrial), the reference the collision pieces
must enclose: where they are, points on their surfaces, and inside/outside tests.

The meshes are ROS-Industrial's `abb_irb120_support` visual STLs (Apache-2.0), one per link
in its own link frame (the same frames as `cell.kinematics.link_poses`). They are not shipped:
they are read from `../shared/data/irb120/visual/` beside the repository, or from a folder
given explicitly. Several are not watertight (the base is 212 loose shells: screws, covers),
so "inside the real link" is decided by the generalised winding number, which is robust to
small holes and overlapping shells, not by ray parity.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cell.arm_geometry import LINKS

#: Where the repository expects the reference data: ../shared/data/irb120 beside it.
DEFAULT_REFERENCE = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "irb120"


def reference_dir(path: str | Path | None = None) -> Path:
    """The folder of the reference meshes; FileNotFoundError (with what to do) if absent."""
    folder = Path(path) if path is not None else DEFAULT_REFERENCE
    missing = [name for name in LINKS if not (folder / "visual" / f"{name}.stl").is_file()]
    if missing:
        raise FileNotFoundError(
            f"the IRB 120 reference meshes are not in {folder} (missing visual/"
            f"{missing[0]}.stl): they come from ROS-Industrial's abb_irb120_support and are "
            f"expected at ../shared/data/irb120 beside the repository (see its README)")
    return folder


def load_link_meshes(path: str | Path | None = None) -> dict:
    """link name -> trimesh.Trimesh of its visual mesh, in the link frame, metres."""
    import trimesh

    folder = reference_dir(path)
    return {name: trimesh.load(folder / "visual" / f"{name}.stl", force="mesh")
            for name in LINKS}


def surface_points(mesh, n: int, seed: int = 0) -> np.ndarray:
    """(n + vertices, 3): n points spread over the surface by area, plus every vertex (the
    extreme points of a mesh are among its vertices)."""
    from trimesh.sample import sample_surface

    points, _ = sample_surface(mesh, n, seed=seed)
    return np.concatenate([points, mesh.vertices])


def winding_number(mesh, points: np.ndarray, chunk: int = 256) -> np.ndarray:
    """Generalised winding number of each point (1 inside a closed surface, 0 outside): the
    sum of the solid angles its triangles subtend, over 4 pi (Van Oosterom and Strackee)."""
    tri = np.asarray(mesh.triangles)  # (m, 3, 3)
    out = np.empty(len(points))
    for start in range(0, len(points), chunk):
        x = points[start:start + chunk, None, None, :]
        a, b, c = (tri[None, :, k, :] - x[:, :, 0, :] for k in range(3))
        la, lb, lc = (np.linalg.norm(v, axis=-1) for v in (a, b, c))
        det = np.einsum("pmi,pmi->pm", a, np.cross(b, c))
        den = (la * lb * lc + np.einsum("pmi,pmi->pm", a, b) * lc
               + np.einsum("pmi,pmi->pm", b, c) * la + np.einsum("pmi,pmi->pm", c, a) * lb)
        out[start:start + chunk] = np.arctan2(det, den).sum(axis=1) / (2.0 * np.pi)
    return out


def inside_real(mesh, points: np.ndarray) -> np.ndarray:
    """(n,) bool: inside the real link (winding number above one half)."""
    return winding_number(mesh, points) > 0.5


def box_samples(lo: np.ndarray, hi: np.ndarray, n: int, seed: int = 0) -> np.ndarray:
    """n uniform points in the box [lo, hi] (for Monte Carlo volumes)."""
    return np.random.default_rng(seed).uniform(lo, hi, (n, 3))
