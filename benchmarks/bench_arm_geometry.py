"""The arm's collision pieces against the real IRB 120 and against the envelope shapes they
replace: enclosure, tightness, collision-query time, and verdicts in the default cell.

Needs the reference meshes (../shared/data/irb120) and the `fit` extra (python-fcl, through
trimesh's collision manager, for exact distances between the real non-convex meshes):

    pip install -e ".[fit]" && python benchmarks/bench_arm_geometry.py [--configs 5000]

Printed, per link, for the pieces and (same run, same points) for the primitive envelope
bristle used before (ENVELOPE below, the baseline):
- the share of the real surface more than 10 mm outside the link's own shapes, and the
  farthest real surface point outside them (0.0 mm is the bar);
- volume of the shapes (their union) over the real link's volume, both by Monte Carlo with
  the same points (inside the real link: generalised winding number > 1/2); goal <= 1.4.
Then the time of Drake's collision queries over the same random configurations for both
shape sets, and over random configurations in the default cell the verdicts of the pieces
(with the scene's padding, as the planner and verifier use them, and without) against the
real meshes and their convex hulls (each link one hull), both without padding.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from tqdm import tqdm

from cell import kinematics as kin
from cell.arm_geometry import LINKS, ConvexPiece, arm_pieces
from cell.cellfile import default_cell
from cell.export import cell_meshes
from cell.scene import UNCHECKED_LINK_PAIRS, build_scene
from cell.tools.real_arm import box_samples, inside_real, load_link_meshes, surface_points

CELL = default_cell()
ORANGE = (0.93, 0.46, 0.10, 1.0)


def _X(centre, axis: str = "z") -> np.ndarray:
    """Pose of a primitive in its link frame: at `centre`, its z axis turned onto `axis`."""
    X = np.eye(4)
    X[:3, 3] = centre
    if axis == "x":
        X[:3, :3] = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]
    elif axis == "y":
        X[:3, :3] = [[1, 0, 0], [0, 0, 1], [0, -1, 0]]
    return X


#: The baseline: the envelope estimate bristle used until the pieces (cell/urdf.py before
#: this benchmark was written): (kind, size, X_LS) per link, in the link's joint frame.
ENVELOPE = {
    "base_link": [("box", (0.18, 0.18, 0.10), _X((0, 0, 0.05)))],
    "link_1": [("cylinder", (0.08, 0.14), _X((0, 0, 0.17))),
               ("cylinder", (0.07, 0.18), _X((0, 0, 0.29), "y"))],
    "link_2": [("box", (0.10, 0.12, 0.27), _X((0, 0, 0.135))),
               ("cylinder", (0.065, 0.14), _X((0, 0, 0.27), "y"))],
    "link_3": [("cylinder", (0.065, 0.13), _X((0, 0, 0), "y")),
               ("box", (0.18, 0.11, 0.11), _X((0.01, 0, 0.07)))],
    "link_4": [("cylinder", (0.04, 0.15), _X((0.175, 0, 0), "x")),
               ("box", (0.095, 0.015, 0.08), _X((0.2875, 0.0425, 0))),
               ("box", (0.095, 0.015, 0.08), _X((0.2875, -0.0425, 0)))],
    "link_5": [("cylinder", (0.033, 0.066), _X((0, 0, 0), "y")),
               ("cylinder", (0.03, 0.062), _X((0.031, 0, 0), "x"))],
    "link_6": [("cylinder", (0.02, 0.008), _X((-0.004, 0, 0), "x"))],
}


def primitive_distance(kind: str, size, X_LS: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Exact signed distance of points p (link frame) to a box or cylinder."""
    local = (p - X_LS[:3, 3]) @ X_LS[:3, :3]
    if kind == "box":
        q = np.abs(local) - np.asarray(size) / 2
    else:
        r, length = size
        q = np.column_stack([np.hypot(local[:, 0], local[:, 1]) - r,
                             np.abs(local[:, 2]) - length / 2])
    outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
    return outside + np.minimum(q.max(axis=1), 0.0)


def piece_distance(piece: ConvexPiece, p: np.ndarray) -> np.ndarray:
    """Signed distance of points to a convex piece: exact inside (minus the distance to the
    nearest face); outside, the distance to its nearest triangle."""
    from trimesh.triangles import closest_point

    d = piece.depth(p)
    out = np.flatnonzero(d > 0)
    tri = piece.vertices[piece.faces]
    for i in out:
        near = closest_point(tri, np.repeat(p[i][None], len(tri), axis=0))
        d[i] = np.linalg.norm(near - p[i], axis=1).min()
    return d


def tightness(meshes: dict, samples: int) -> None:
    print(f"\n{'link':<10} | {'pieces':>6} {'outside>10mm':>12} {'worst out':>9} "
          f"{'vol/real':>8} | {'envelope':>8} {'outside>10mm':>12} {'worst out':>9} "
          f"{'vol/real':>8} {'holds':>6}")
    for link in LINKS:
        mesh = meshes[link]
        surface = surface_points(mesh, 20000, seed=11)
        new = np.min([piece_distance(p, surface) for p in arm_pieces()[link]], axis=0)
        old = np.min([primitive_distance(k, s, X, surface) for k, s, X in ENVELOPE[link]], axis=0)
        vertices = np.concatenate([p.vertices for p in arm_pieces()[link]])
        lo = np.minimum(mesh.bounds[0], vertices.min(axis=0)) - 0.01
        hi = np.maximum(mesh.bounds[1], vertices.max(axis=0)) + 0.01
        X = box_samples(lo, hi, samples, seed=12)
        real = inside_real(mesh, X)
        in_new = np.min([p.depth(X) for p in arm_pieces()[link]], axis=0) <= 0
        in_old = np.min([primitive_distance(k, s, T, X) for k, s, T in ENVELOPE[link]],
                        axis=0) <= 0
        print(f"{link:<10} | {len(arm_pieces()[link]):>6} {np.mean(new > 0.01):>11.0%} "
              f"{max(new.max(), 0) * 1e3:>7.1f}mm {in_new.sum() / real.sum():>8.2f} | "
              f"{len(ENVELOPE[link]):>8} {np.mean(old > 0.01):>11.0%} "
              f"{max(old.max(), 0) * 1e3:>7.1f}mm {in_old.sum() / real.sum():>8.2f} "
              f"{np.mean(in_old[real]):>6.0%}")
    print("holds: the share of the real link's volume inside the envelope shapes "
          "(the pieces hold all of it)")


def query_time(configs: np.ndarray) -> dict:
    """Seconds per configuration for batch free checks and clearance queries, both shapes."""
    envelope = {link: [(k, s, X, ORANGE) for k, s, X in parts] for link, parts in ENVELOPE.items()}
    out = {}
    for name, scene in (("pieces", build_scene(CELL)),
                        ("envelope", build_scene(CELL, arm_parts=envelope))):
        start = time.perf_counter()
        scene.free_mask(configs)
        free = (time.perf_counter() - start) / len(configs)
        start = time.perf_counter()
        for q in configs[:500]:
            scene.pair_distances(q, within=0.03)
        clearance = (time.perf_counter() - start) / min(len(configs), 500)
        out[name] = (free, clearance)
    print(f"\ncollision queries, {len(configs)} random configurations, microseconds each:")
    print(f"{'':<22}{'pieces':>10}{'envelope':>10}{'ratio':>8}")
    for i, what in enumerate(("free check (batch)", "clearance (30 mm)")):
        a, b = out["pieces"][i] * 1e6, out["envelope"][i] * 1e6
        print(f"{what:<22}{a:>10.0f}{b:>10.0f}{a / b:>8.2f}")
    return out


class RealArm:
    """The real meshes (and their convex hulls) in trimesh collision managers, with the cell's
    environment and the tool as the export builds them: exact contact, no padding. As in the
    scene, the base (welded to the world) is checked against the moving links, not against
    the table it stands on."""

    def __init__(self, meshes: dict, hulls: bool):
        import trimesh

        self.links = {link: (m.convex_hull if hulls else m) for link, m in meshes.items()}
        self.arm = trimesh.collision.CollisionManager()  # every robot body (self-collision)
        self.moving = trimesh.collision.CollisionManager()  # all but the base (environment)
        self.env = trimesh.collision.CollisionManager()
        self.tool = [n for n in ("tool_adapter", "brush_holder", "bristles")]
        home = cell_meshes(CELL, np.zeros(6))
        for link, mesh in self.links.items():
            self.arm.add_object(link, mesh)
            if link != "base_link":
                self.moving.add_object(link, mesh)
        for name in self.tool:
            self.arm.add_object(name, home[name])
            self.moving.add_object(name, home[name])
        for name, mesh in home.items():
            if name.split("/")[0] not in LINKS and name not in self.tool:
                self.env.add_object(name, mesh)
        self._X_T = {name: np.linalg.inv(kin.fk_tcp(CELL.arm, np.zeros(6), CELL.tool.X_FT))
                     for name in self.tool}
        adjacent = {frozenset(LINKS[i:i + 2]) for i in range(6)}
        tool_group = {frozenset((a, b)) for a in [*self.tool, "link_6"] for b in self.tool if a != b}
        self.skip = adjacent | tool_group | {frozenset(p) for p in UNCHECKED_LINK_PAIRS}

    def pose(self, q: np.ndarray) -> None:
        X = np.concatenate([np.eye(4)[None], kin.link_poses(CELL.arm, q)])
        X_BT = kin.fk_tcp(CELL.arm, q, CELL.tool.X_FT)
        poses = {**dict(zip(LINKS, X)), **{n: X_BT @ self._X_T[n] for n in self.tool}}
        for manager in (self.arm, self.moving):
            for name, X_B in poses.items():
                if name != "base_link" or manager is self.arm:
                    manager.set_transform(name, X_B)

    def contacts(self, q: np.ndarray) -> set[tuple[str, str]]:
        """The pairs in contact at q: (robot body, environment part) and robot-robot pairs
        that the scene checks."""
        self.pose(q)
        _, env = self.moving.in_collision_other(self.env, return_names=True)
        _, own = self.arm.in_collision_internal(return_names=True)
        own = {tuple(sorted(p)) for p in own if frozenset(p) not in self.skip}
        return {(a, b.split("/")[0]) for a, b in env} | own


def verdicts(meshes: dict, n: int) -> None:
    """Scene verdicts against the real meshes and their hulls, and where they differ."""
    from collections import Counter

    rng = np.random.default_rng(2026)
    Q = rng.uniform(CELL.arm.lower, CELL.arm.upper, (n, 6))
    padded = build_scene(CELL).free_mask(Q)
    # The same pieces without the scene's padding: what the shapes alone decide.
    bare = build_scene(CELL)
    bare.checker.SetPaddingMatrix(np.zeros_like(bare.checker.GetPaddingMatrix()))
    unpadded = bare.free_mask(Q)
    real, hull = RealArm(meshes, hulls=False), RealArm(meshes, hulls=True)
    real_pairs = [real.contacts(q) for q in tqdm(Q, desc="real meshes", unit="q")]
    hull_pairs = [hull.contacts(q) for q in tqdm(Q, desc="hulls", unit="q")]
    real_hit = np.array([bool(p) for p in real_pairs])
    hull_hit = np.array([bool(p) for p in hull_pairs])
    print(f"\n{n} random configurations in the default cell (robot-environment and "
          "self-collision, no contact allowed):")
    print(f"  real meshes collide: {real_hit.sum()}; their convex hulls collide: {hull_hit.sum()}")
    for name, free in (("pieces + padding", padded), ("pieces, no padding", unpadded)):
        print(f"  {name:<19} reject {np.sum(~free):>5}; free but real meshes collide: "
              f"{np.sum(free & real_hit)}; free but hulls collide: {np.sum(free & hull_hit)}; "
              f"rejected where the real meshes are free: {np.sum(~free & ~real_hit)}")
    only_hull = Counter(pair for k in np.flatnonzero(padded & hull_hit) for pair in hull_pairs[k])
    for (a, b), count in sorted(only_hull.items()):
        ks = [k for k in np.flatnonzero(padded & hull_hit) if (a, b) in hull_pairs[k]]
        q3 = np.degrees(Q[ks, 2])
        print(f"  free but the hulls touch: {a} - {b} in {count} configuration(s), q3 "
              f"{q3.min():.0f}..{q3.max():.0f} deg; the real meshes there: "
              f"{'free' if not any(real_pairs[k] for k in ks) else 'IN CONTACT'}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--configs", type=int, default=5000)
    parser.add_argument("--volume-samples", type=int, default=40000)
    args = parser.parse_args()
    meshes = load_link_meshes()
    tightness(meshes, args.volume_samples)
    rng = np.random.default_rng(7)
    query_time(rng.uniform(CELL.arm.lower, CELL.arm.upper, (2000, 6)))
    verdicts(meshes, args.configs)


if __name__ == "__main__":
    main()
