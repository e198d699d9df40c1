"""The arm's collision geometry: convex pieces that enclose the IRB 120's real links.

Every consumer of the arm's shape takes it from here: the Drake scene (`cell.scene_geometry`
registers each piece as a `Convex`), the planner's and the verifier's sweep bounds (the
pieces' vertices), the GLB export and the Meshcat animation. The pieces are stored in
`cell/irb120/<link>.obj`, one OBJ object per piece, in the link's joint frame (zero rotation
at q = 0, the frames of `cell.kinematics.link_poses`), metres. They were derived from
ROS-Industrial's IRB 120 visual meshes (Apache-2.0; see `cell/irb120/README.md`) by
`python -m cell.tools.fit_arm_pieces`, which makes every point of the real surface lie
inside a piece; the scene's padding comes on top.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from importlib import resources

import numpy as np

LINKS = ("base_link", "link_1", "link_2", "link_3", "link_4", "link_5", "link_6")


@dataclass(frozen=True, eq=False)
class ConvexPiece:
    """One convex piece of a link: its hull's vertices and triangles, in the link frame."""

    name: str  # "<link>/<k>"
    vertices: np.ndarray  # (n, 3), m
    faces: np.ndarray  # (m, 3) vertex indices, counter-clockwise seen from outside

    @functools.cached_property
    def planes(self) -> tuple[np.ndarray, np.ndarray]:
        """(unit normals (m, 3), offsets (m,)) of the hull's face planes: inside is
        normals @ p <= offsets. From Qhull, not from the stored triangles: a sliver triangle's
        own normal is noise."""
        from scipy.spatial import ConvexHull

        equations = ConvexHull(self.vertices).equations
        return equations[:, :3], -equations[:, 3]

    def depth(self, points: np.ndarray) -> np.ndarray:
        """(k,) largest face-plane excess of each point: <= 0 inside (minus the distance to
        the nearest face), > 0 outside (a lower bound of the distance to the piece)."""
        n, d = self.planes
        return (np.asarray(points) @ n.T - d).max(axis=1)


def read_pieces(text: str) -> list[ConvexPiece]:
    """The pieces of an OBJ text: `o NAME`, `v x y z` and triangular `f i j k` lines
    (indices 1-based and global, as OBJ has them)."""
    pieces, vertices, name, faces = [], [], None, []
    for number, line in enumerate(text.splitlines(), 1):
        fields = line.split()
        if not fields or fields[0].startswith("#"):
            continue
        if fields[0] == "o":
            if name is not None:
                pieces.append((name, faces))
            name, faces = fields[1], []
        elif fields[0] == "v":
            vertices.append([float(x) for x in fields[1:4]])
        elif fields[0] == "f" and len(fields) == 4 and name is not None:
            faces.append([int(x.split("/")[0]) - 1 for x in fields[1:]])
        else:
            raise ValueError(f"line {number}: expected 'o NAME', 'v x y z' or a triangle "
                             f"'f i j k' after an 'o' line, got {line!r}")
    if name is not None:
        pieces.append((name, faces))
    V = np.array(vertices, dtype=float)
    out = []
    for name, f in pieces:
        F = np.array(f, dtype=int)
        used, local = np.unique(F, return_inverse=True)
        out.append(ConvexPiece(name, V[used], local.reshape(F.shape)))
    return out


def write_pieces(pieces, header: str = "") -> str:
    """OBJ text of pieces (inverse of `read_pieces`), coordinates to 1e-9 m."""
    lines = [f"# {row}" for row in header.splitlines()]
    base = 1
    for piece in pieces:
        lines.append(f"o {piece.name}")
        lines += [f"v {x:.9f} {y:.9f} {z:.9f}" for x, y, z in piece.vertices]
        lines += [f"f {a + base} {b + base} {c + base}" for a, b, c in piece.faces]
        base += len(piece.vertices)
    return "\n".join(lines) + "\n"


@functools.cache
def arm_pieces() -> dict[str, tuple[ConvexPiece, ...]]:
    """link name -> its convex pieces (read once from the package's `irb120/` folder)."""
    folder = resources.files("cell") / "irb120"
    return {link: tuple(read_pieces((folder / f"{link}.obj").read_text())) for link in LINKS}


def link_points(link: str) -> np.ndarray:
    """(n, 3) vertices of all of a link's pieces: the points whose hull holds the link, so the
    farthest point of the link from any axis or point is among them."""
    return np.concatenate([p.vertices for p in arm_pieces()[link]])
