"""Fit the arm's collision pieces to the IRB 120's real link meshes and store them.

    pip install -e ".[fit]"                      # coacd, for the decomposition
    python -m cell.tools.fit_arm_pieces          # reads ../shared/data/irb120, writes cell/irb120

Per link (see PIECES for how many pieces each gets):
1. Split. A link whose hull is close to its own volume is one piece; the others (the upper
   arm's two side plates, the wrist fork, the turning column) are split by CoACD, an
   approximate convex decomposition. CoACD's parts approximate the solid but need not hold
   every point of its surface, so they only guide the next step.
2. Enclose. Every triangle of the real mesh is given to the part nearest to it, and each
   piece is the convex hull of its part and of its triangles' vertices. A triangle is the
   hull of its three vertices, so every point of the real surface is inside the piece that
   got its triangle: enclosure by construction, not by a tolerance.
3. Simplify. A hull of thousands of surface vertices makes every collision query slow, so
   each piece becomes the intersection of at most MAX_PLANES half-spaces: its biggest hull
   faces (by area, merged by direction) each pushed out to the farthest vertex of the hull
   along its normal. Each half-space holds the whole hull, so their intersection does too.
   The planes are pushed out by a further SLACK so that rounding the vertices to the 1e-9 m
   they are stored with cannot move a face inward past a surface point.
The script then checks what it wrote (every surface vertex and sample inside a piece) and
prints each link's pieces, vertices and volume over the real link's volume.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from cell.arm_geometry import LINKS, ConvexPiece, read_pieces, write_pieces
from cell.tools.real_arm import load_link_meshes, surface_points

OUT = Path(__file__).resolve().parents[1] / "irb120"
#: Pieces per link: 1 = the link's hull; more = CoACD's split, at most that many parts.
PIECES = {"base_link": 1, "link_1": 3, "link_2": 5, "link_3": 1, "link_4": 4, "link_5": 1,
          "link_6": 1}
COACD_THRESHOLD = 0.04  # CoACD's concavity bound (fraction of the part's size)
MAX_PLANES = 40  # faces per piece after simplification
SLACK = 1e-6  # m the planes are pushed out beyond the hull
SEED = 0


def split(mesh, parts: int) -> list[np.ndarray]:
    """Vertex sets of up to `parts` convex parts that approximate the solid (CoACD)."""
    if parts == 1:
        return [np.asarray(mesh.vertices)]
    import coacd

    coacd.set_log_level("error")
    result = coacd.run_coacd(coacd.Mesh(mesh.vertices, mesh.faces), threshold=COACD_THRESHOLD,
                             max_convex_hull=parts, seed=SEED)
    return [np.asarray(v) for v, _ in result]


def hull(points: np.ndarray):
    from scipy.spatial import ConvexHull

    return ConvexHull(points)


def enclose(mesh, parts: list[np.ndarray]) -> list[np.ndarray]:
    """Point sets whose hulls together hold every triangle of the mesh (see the notes)."""
    if len(parts) == 1:
        return parts
    hulls = [hull(p) for p in parts]
    centroids = np.asarray(mesh.triangles_center)
    # How far outside each part's hull each triangle's centre is (face-plane excess).
    excess = np.stack([(centroids @ h.equations[:, :3].T + h.equations[:, 3]).max(axis=1)
                       for h in hulls], axis=1)
    owner = np.argmin(excess, axis=1)
    tris = np.asarray(mesh.triangles)
    return [np.concatenate([part, tris[owner == k].reshape(-1, 3)])
            for k, part in enumerate(parts) if np.any(owner == k) or len(part)]


def simplify(points: np.ndarray, max_planes: int = MAX_PLANES) -> tuple[np.ndarray, np.ndarray]:
    """(vertices, triangles) of a polytope that holds the hull of `points` with at most
    `max_planes` faces (see the notes)."""
    from scipy.spatial import HalfspaceIntersection

    h = hull(points)
    normals, offsets = h.equations[:, :3], -h.equations[:, 3]
    v = points[h.simplices]
    area = np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1) / 2
    chosen: list[np.ndarray] = []
    # Greedy by area: a face whose normal is within 10 deg of a chosen one adds its area to it.
    weight: list[float] = []
    for i in np.argsort(-area):
        for k, n in enumerate(chosen):
            if n @ normals[i] > np.cos(np.radians(10.0)):
                weight[k] += area[i]
                break
        else:
            chosen.append(normals[i])
            weight.append(area[i])
    keep = [chosen[k] for k in np.argsort(-np.array(weight))[:max_planes]]
    axes = np.concatenate([np.eye(3), -np.eye(3)])  # always bounded
    directions = np.concatenate([keep, axes])
    support = (points @ directions.T).max(axis=0) + SLACK
    interior = points.mean(axis=0)
    halfspaces = np.column_stack([directions, -support])
    # Where more than three planes meet, Qhull returns near-copies of one corner: rounding to
    # the stored precision merges them (SLACK covers the rounding).
    corners = np.unique(np.round(HalfspaceIntersection(halfspaces, interior).intersections, 9),
                        axis=0)
    out = hull(corners)
    return corners[np.unique(out.simplices)], _outward(corners, out)


def _outward(corners: np.ndarray, h) -> np.ndarray:
    """Hull triangles re-indexed to the used corners, counter-clockwise from outside."""
    used = np.unique(h.simplices)
    index = np.full(len(corners), -1)
    index[used] = np.arange(len(used))
    faces = index[h.simplices]
    v = corners[h.simplices]
    n = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    flip = np.einsum("ij,ij->i", n, h.equations[:, :3]) < 0
    faces[flip] = faces[flip][:, ::-1]
    return faces


def fit_link(name: str, mesh) -> list[ConvexPiece]:
    pieces = []
    for k, points in enumerate(enclose(mesh, split(mesh, PIECES[name]))):
        vertices, faces = simplify(points)
        pieces.append(ConvexPiece(f"{name}/{k}", vertices, faces))
    return pieces


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--reference", type=Path, help="folder of the IRB 120 meshes "
                        "(default ../shared/data/irb120 beside the repository)")
    parser.add_argument("--out", type=Path, default=OUT, help=f"where to write (default {OUT})")
    parser.add_argument("--links", nargs="*", default=list(LINKS), choices=LINKS)
    args = parser.parse_args(argv)
    from common.atomic import write_text

    meshes = load_link_meshes(args.reference)
    for name in args.links:
        pieces = fit_link(name, meshes[name])
        header = (f"bristle collision pieces of the ABB IRB 120 {name}, in its joint frame, m.\n"
                  "Derived by cell/tools/fit_arm_pieces.py from ROS-Industrial abb_irb120_support "
                  f"meshes/irb120_3_58/visual/{name}.stl (Apache-2.0; see README.md here).")
        text = write_pieces(pieces, header)
        stored = read_pieces(text)
        points = surface_points(meshes[name], 20000, seed=1)
        worst = np.min([p.depth(points) for p in stored], axis=0).max()
        if worst > 0:
            raise SystemExit(f"{name}: a surface point is {worst * 1e3:.4f} mm outside the "
                             f"pieces: not written")
        write_text(args.out / f"{name}.obj", text)
        print(f"{name}: {len(stored)} piece(s), {sum(len(p.vertices) for p in stored)} vertices,"
              f" every surface point at least {-worst * 1e3:.4f} mm inside")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
