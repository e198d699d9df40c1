"""Collision checks of joint-space moves by conservative advancement: few queries in free space.

The verifier's own twin of `planner.motion.sweep`, kept independent on purpose (its bounds
are derived from the cell model, not from the planner's code or Drake's view of it, so an
error in one does not pass both); tests/test_verify.py ties it to Drake's edge check and
to dense sampling.

A joint move q(s) = q0 + s (q1 - q0), s in [0, 1]. A point p of robot body b on link k
moves at speed sum_{j <= k} |dq_j| dist(p, axis j) per unit s. Its own joint's term is
bounded by the body's radius about that axis (rho_axis, fixed in the body: the vertices of
the arm's convex pieces, `cell.arm_geometry`, and the corners of the tool's parts, read
from the cell model rather than from Drake's scene); for j < k,
dist(p, axis j) <= r_jk + rho_b, with rho_b the body's radius about joint k's origin o_k
and r_jk = dist(o_k, axis j) either bounded by the chain's offsets c_jk (any
configuration) or taken at the query configuration, where it grows at most at
g_jk = sum_{j < i <= k} |dq_i| c_ik; over a step h the point then moves at most
B h + A h^2 / 2 (B: the speed bound at the query, A = sum_j |dq_j| g_jk). Between two
robot bodies only the joints between them count (chain bound).

So when the clearance query (signed distance minus padding, with the contact's
filters) finds every pair of body b at least d apart, nothing can touch before s has
advanced by the h that solves B h + A h^2 / 2 = d: that step is safe without a look.
Where the bound allows less than the scene's own sampling step (EDGE_STEP), the move
advances by that step and the next query decides, which is the scene's edge check. In free
space a transfer needs an order of magnitude fewer queries than uniform sampling.
"""

from __future__ import annotations

import numpy as np

from cell.arm_geometry import LINKS, link_points
from cell.contact import Contact
from cell.kinematics import link_poses
from cell.scene import EDGE_STEP, Scene
from cell.scene_geometry import brush_parts

REACH = 0.1  # m: clearance queries look this far (farther pairs count as this far)
TIGHTEN = 0.05  # rad: below this step, also try the configuration-dependent bound
#: How far (m) a joint move may dip into the collision padding (2 mm bristles, 5 mm
#: environment) before it counts as a collision: the planner's own sweep check and this one
#: step differently and agree only to a few hundredths of a millimetre at the padding's
#: edge; the real clearance left is still the padding less this.
PADDING_TOLERANCE = 1e-4


def _corners(centre, half) -> np.ndarray:
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    return np.asarray(centre, float) + signs * np.asarray(half, float)


def _step(d: float, B: float, A: float) -> float:
    """The largest h with B h + A h^2 / 2 <= d."""
    if A <= 0:
        return d / B if B > 0 else np.inf
    return 2.0 * d / (B + np.sqrt(B * B + 2.0 * A * d))


class Sweeper:
    """Joint-move collision checks on a scene (see the module notes)."""

    def __init__(self, scene: Scene):
        from pydrake.multibody.tree import BodyIndex

        cell, plant = scene.cell, scene.plant
        self.scene, self.arm = scene, cell.arm
        self.queries = 0  # clearance queries made so far
        points = {name: link_points(name) for name in LINKS}  # in each link's joint frame
        X_6T = cell.arm.X_6F @ cell.tool.X_FT
        for name, kind, size, X_TS, _ in brush_parts(cell):
            half = np.array(size) / 2 if kind == "box" else np.array([size[0], size[0],
                                                                        size[1] / 2])
            points[name] = (X_6T[:3, :3] @ (X_TS[:3, :3] @ _corners(0, half).T + X_TS[:3, 3:])
                            + X_6T[:3, 3:]).T
        offsets = np.linalg.norm(cell.arm.joint_origins, axis=1)  # joint i+1 from joint i
        # chain[i, k]: offsets from joint i's origin to joint k's (i <= k, 1-based)
        self.chain = np.array([[offsets[i:k].sum() if i <= k else 0.0 for k in range(7)]
                               for i in range(7)])
        idx = np.arange(7)
        self._above = (idx[None, :] > idx[:, None]).astype(float)  # [j, i]: i > j
        self._below = ((idx[:, None] < idx[None, :]) & (idx[:, None] >= 1)).astype(float)
        bodies = [int(i) for i in plant.GetBodyIndices(scene.arm_instance)]
        self.row = np.full(max(plant.num_bodies(), max(bodies) + 1), -1)  # body -> row
        self.k = np.zeros(len(bodies), int)  # link of each row
        self.rho = np.zeros(len(bodies))  # radius about joint k's origin
        self.rho_axis = np.zeros(len(bodies))  # radius about axis k
        for row, index in enumerate(bodies):
            name = plant.get_body(BodyIndex(index)).name()
            k = LINKS.index(name) if name in LINKS else 6
            p = points.get(name, np.zeros((1, 3)))
            a = cell.arm.joint_axes[k - 1] if k else np.zeros(3)
            self.row[index], self.k[row] = row, k
            self.rho[row] = np.linalg.norm(p, axis=1).max()
            self.rho_axis[row] = np.linalg.norm(p - np.outer(p @ a, a), axis=1).max()
        self._pairs = self._relative_coefficients()

    def _speeds(self, ad: np.ndarray, far: np.ndarray) -> np.ndarray:
        """Per row: speed bound of the body's points, given far[j, k] >= dist(o_k, axis j)."""
        ade = np.concatenate([[0.0], ad])
        B = ((self._below * ade[:, None]) * far).sum(axis=0)  # per link k: sum_{j<k} ad_j far_jk
        S = (self._below * ade[:, None]).sum(axis=0)
        return B[self.k] + S[self.k] * self.rho + ade[self.k] * self.rho_axis

    def _relative_coefficients(self) -> np.ndarray:
        """[a, b, j]: per |dq_j|, the speed bound of the later body's points relative to the
        earlier one's (only joints between their links count)."""
        n = len(self.k)
        out = np.zeros((n, n, 6))
        for a in range(n):
            for b in range(n):
                lo, hi = sorted((a, b), key=lambda r: self.k[r])
                k0, k1 = self.k[lo], self.k[hi]
                if k1 > k0:
                    j = np.arange(k0 + 1, k1)
                    out[a, b, j - 1] = self.chain[j, k1] + self.rho[hi]
                    out[a, b, k1 - 1] = self.rho_axis[hi]
        return out

    def _at(self, q: np.ndarray, ad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(speed per row, growth A per row) from the joint origins and axes at q."""
        X = link_poses(self.arm, q)
        origin = np.vstack([np.zeros(3), X[:, :3, 3]])  # joint frames 0 (base) .. 6
        axis = np.vstack([np.zeros(3), np.einsum("kij,kj->ki", X[:, :3, :3],
                                                 self.arm.joint_axes)])
        v = origin[None, :, :] - origin[:, None, :]  # v[j, k] = o_k - o_j
        r = np.linalg.norm(v - np.einsum("jkc,jc->jk", v, axis)[..., None] * axis[:, None],
                           axis=2)
        ade = np.concatenate([[0.0], ad])
        g = (self._above * ade[None, :]) @ self.chain  # g[j, k] = sum_{j < i <= k} ad_i c_ik
        A = ((self._below * ade[:, None]) * g).sum(axis=0)
        return self._speeds(ad, r), A[self.k]

    def first_collision(self, q0: np.ndarray, q1: np.ndarray, contact: Contact) -> float | None:
        """The s in [0, 1] of the first configuration found in collision, None if free."""
        checker = self.scene.checker_for(contact)
        q0 = np.asarray(q0, float)
        dq = np.asarray(q1, float) - q0
        ad = np.abs(dq)
        norm = float(np.linalg.norm(dq))
        if norm == 0.0:
            self.queries += 1
            return None if checker.CheckConfigCollisionFree(q0) else 0.0
        standard = EDGE_STEP / norm
        speed, relative = self._speeds(ad, self.chain), self._pairs @ ad
        s = 0.0
        while True:
            q = q0 + s * dq
            c = checker.CalcRobotClearance(q, REACH)
            self.queries += 1
            d = np.asarray(c.distances())
            if len(d) and d.min() < -PADDING_TOLERANCE:
                return s
            if s >= 1.0:
                return None
            r = self.row[[int(i) for i in c.robot_indices()]]
            o = self.row[[int(i) for i in c.other_indices()]]
            env = o < 0
            self_speed = relative[r[~env], o[~env]]
            with np.errstate(divide="ignore"):
                h_self = np.min(d[~env] / self_speed, initial=np.inf)
                step = min(h_self, np.min(d[env] / speed[r[env]], initial=np.inf),
                           REACH / speed.max())
                if step * norm < TIGHTEN:  # near something: the configuration's own bound
                    v, A = self._at(q, ad)
                    tight = min([h_self, *(_step(x, v[i], A[i]) for x, i in zip(d[env], r[env])),
                                 *(_step(REACH, v[i], A[i]) for i in range(len(v)))])
                    step = max(step, tight)
            s = min(1.0, s + max(step, standard))

    def free(self, q0: np.ndarray, q1: np.ndarray, contact: Contact) -> bool:
        return self.first_collision(q0, q1, contact) is None
