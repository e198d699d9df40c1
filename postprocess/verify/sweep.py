"""Collision checks of joint-space moves by conservative advancement: few queries in free space.

The verifier's own twin of `planner.motion.sweep`, kept independent on purpose (its motion
bounds are derived from the cell model, not from the planner's code or Drake's view of it,
so an error in one does not pass both); tests/test_verify.py ties it to Drake's edge check
and to dense sampling. The gaps it steps by come from the cell's clearance bound
(`cell.clearance_bound`, shared with the planner and held under Drake's exact distances by
its own tests) and from Drake's exact clearance where that bound comes near a collision:
only Drake's query ever finds a collision.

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

So when every pair of body b is at least d apart (signed distance minus padding, with the
contact's filters), nothing can touch before s has advanced by the h that solves
B h + A h^2 / 2 = d: that step is safe without a look. Where the bound allows less than the
scene's own sampling step (EDGE_STEP), the move advances by that step and the next query
decides, which is the scene's edge check. In free space a transfer needs an order of
magnitude fewer queries than uniform sampling, and all moves of a program advance
together, one batch of configurations per round.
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
#: Below this bound on a configuration's smallest gap (m), Drake's exact clearance decides.
EXACT_WITHIN = 0.002
#: Gaps (m) under this are bounded with the shapes' polytopes (`ClearanceBound.gaps`).
CORNERS_WITHIN = 0.01
#: A fly-by corner's squares are halved at most this often (`Sweeper.parallelogram_free`)
CORNER_DEPTH = 4


def _corners(centre, half) -> np.ndarray:
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    return np.asarray(centre, float) + signs * np.asarray(half, float)


def _step(d, B, A):
    """The largest h with B h + A h^2 / 2 <= d (elementwise; d < 0 counts as 0)."""
    d = np.maximum(d, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = 2.0 * d / (B + np.sqrt(B * B + 2.0 * A * d))
    return np.where(B + A > 0, h, np.inf)


class Sweeper:
    """Joint-move collision checks on a scene (see the module notes)."""

    def __init__(self, scene: Scene):
        from pydrake.multibody.tree import BodyIndex

        cell, plant = scene.cell, scene.plant
        self.scene, self.arm = scene, cell.arm
        self.queries = 0  # configurations checked so far (by the bound or by Drake)
        self.exact_queries = 0  # of those, the ones Drake's exact clearance answered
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
        """(M, rows): speed bound of each body's points per move, given the moves' |dq|
        (M, 6) and far[..., j, k] >= dist(o_k, axis j) ((7, 7), or (M, 7, 7) per move)."""
        ade = np.concatenate([np.zeros((len(ad), 1)), ad], axis=1)
        B = (self._below * ade[:, :, None] * far).sum(axis=1)  # sum_{j<k} ad_j far_jk
        S = ade @ self._below
        return B[:, self.k] + S[:, self.k] * self.rho + ade[:, self.k] * self.rho_axis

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

    def _closing(self, ad: np.ndarray, pairs) -> tuple[np.ndarray, np.ndarray]:
        """(speed bound per row (M, rows), how fast each pair's gap can close (M, P)) for
        moves with |dq| ad (M, 6), any configuration (the chain bound)."""
        r_p, o_p = self.row[pairs.robot], self.row[pairs.other]  # o_p < 0: environment
        speed = self._speeds(ad, self.chain)
        relative = np.einsum("abj,mj->mab", self._pairs, ad)
        return speed, np.where(o_p < 0, speed[:, r_p], relative[:, r_p, np.maximum(o_p, 0)])

    def tool_speed(self, ad: np.ndarray, row: int) -> np.ndarray:
        """(M,) how far any point of robot body `row` can move along straight moves with
        joint steps ad (M, 6), any configuration (the chain bound)."""
        return self._speeds(np.atleast_2d(ad), self.chain)[:, row]

    def parallelograms_free(self, v: np.ndarray, e: np.ndarray, x: np.ndarray,
                            contact: Contact) -> np.ndarray:
        """(C,) whether every configuration v[c] + a e[c] + b x[c], a, b in [0, 1], is free
        under `contact` (fly-by corners, see `postprocess.verify.moves`): squares in (a, b),
        halved up to CORNER_DEPTH times where needed, each free when at its centre every
        pair's gap exceeds how far the pair can close within it (a straight move from the
        centre with joint steps of at most the square's half width times |e| + |x|). The
        squares of one size of all corners in one batch of the clearance bound's cheap
        terms; its tightened terms, then Drake's exact clearance, for the smallest squares
        those leave."""
        bound = self.scene.bound
        pairs = bound.pairs(contact)
        span = np.abs(e) + np.abs(x)  # (C, 6)
        cells = np.array([[c, 0.5, 0.5] for c in range(len(v))]).reshape(-1, 3)
        free, half = np.ones(len(v), bool), 0.5
        for level in range(CORNER_DEPTH + 1):
            c = cells[:, 0].astype(int)
            Q = v[c] + cells[:, 1:2] * e[c] + cells[:, 2:3] * x[c]
            _, closing = self._closing(half * span[c], pairs)
            self.queries += len(Q)
            left = ~np.all(bound.gaps(Q, contact) > closing, axis=1)  # the cheap terms
            if level == CORNER_DEPTH:  # tightened terms, then Drake's exact clearance
                ask = np.flatnonzero(left)
                tight = bound.gaps(Q[ask], contact, REACH, CORNERS_WITHIN)
                for i in ask[~np.all(tight > closing[ask], axis=1)]:
                    if free[c[i]] and not np.all(self._exact_gaps(Q[i], contact, pairs)
                                                 > closing[i]):
                        free[c[i]] = False
                return free
            cells, half = cells[left], half / 2
            corners = half * np.array([[-1, -1], [-1, 1], [1, -1], [1, 1]])
            cells = np.concatenate([np.repeat(cells[:, :1], 4, axis=0),
                                    (cells[:, None, 1:] + corners).reshape(-1, 2)], axis=1)
        return free

    def _exact_gaps(self, q: np.ndarray, contact: Contact, pairs) -> np.ndarray:
        """(P,) Drake's clearance of each pair at q, at most REACH (pairs it does not report
        are at least that far apart)."""
        c = self.scene.checker_for(contact).CalcRobotClearance(q, REACH)
        self.exact_queries += 1
        column = {(int(a), int(b)): k for k, (a, b) in enumerate(zip(pairs.robot, pairs.other))}
        out = np.full(len(pairs.robot), REACH)
        for dist, a, b in zip(c.distances(), c.robot_indices(), c.other_indices()):
            k = column.get((int(a), int(b)), column.get((int(b), int(a))))
            if k is not None:
                out[k] = min(dist, REACH)
        return out

    def _at(self, Q: np.ndarray, ad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(speed per row, growth A per row), each (M, rows), from the joint origins and
        axes at configurations Q (M, 6) of moves with |dq| ad (M, 6)."""
        X = link_poses(self.arm, Q)
        m = len(Q)
        origin = np.concatenate([np.zeros((m, 1, 3)), X[:, :, :3, 3]], axis=1)  # frames 0..6
        axis = np.concatenate([np.zeros((m, 1, 3)), np.einsum("mkij,kj->mki", X[:, :, :3, :3],
                                                               self.arm.joint_axes)], axis=1)
        v = origin[:, None, :, :] - origin[:, :, None, :]  # v[m, j, k] = o_k - o_j
        along = np.einsum("mjkc,mjc->mjk", v, axis)
        r = np.linalg.norm(v - along[..., None] * axis[:, :, None, :], axis=3)
        ade = np.concatenate([np.zeros((m, 1)), ad], axis=1)
        g = (self._above[None] * ade[:, None, :]) @ self.chain  # sum_{j < i <= k} ad_i c_ik
        A = np.einsum("jk,mj,mjk->mk", self._below, ade, g)
        return self._speeds(ad, r), A[:, self.k]

    def first_collisions(self, q0: np.ndarray, q1: np.ndarray,
                         contact: Contact) -> list[float | None]:
        """Per joint move q0[i] -> q1[i] (arrays (M, 6), one contact): the s in [0, 1] of the
        first configuration found in collision, None if the move is free. All moves advance
        together: each round proves its configurations' gaps with the scene's clearance
        bound in one batch and asks Drake's exact clearance only where the bound comes
        within EXACT_WITHIN of a collision."""
        q0, q1 = np.asarray(q0, float).reshape(-1, 6), np.asarray(q1, float).reshape(-1, 6)
        scene = self.scene
        bound = scene.bound
        pairs = bound.pairs(contact)
        r_p, o_p = self.row[pairs.robot], self.row[pairs.other]  # rows; o_p < 0: environment
        env = o_p < 0
        column = {(int(a), int(b)): p for p, (a, b) in enumerate(zip(pairs.robot, pairs.other))}
        column.update({(b, a): p for (a, b), p in list(column.items())})
        dq = q1 - q0
        ad = np.abs(dq)
        norm = np.linalg.norm(dq, axis=1)
        standard = EDGE_STEP / np.maximum(norm, 1e-300)
        speed, closing = self._closing(ad, pairs)
        with np.errstate(divide="ignore"):  # a move of no length: one check, at s = 0
            reach_step = REACH / speed.max(axis=1)
        s = np.zeros(len(q0))
        out: list[float | None] = [None] * len(q0)
        active = np.arange(len(q0))
        while len(active):
            q = q0[active] + s[active, None] * dq[active]
            d = np.minimum(bound.gaps(q, contact, REACH, CORNERS_WITHIN), REACH)  # (m, P)
            self.queries += len(active)
            hit = np.zeros(len(active), bool)
            for i in np.nonzero(d.min(axis=1, initial=REACH) <= EXACT_WITHIN)[0]:
                c = scene.checker_for(contact).CalcRobotClearance(q[i], REACH)
                self.exact_queries += 1
                exact = np.asarray(c.distances())
                if len(exact) and exact.min() < -PADDING_TOLERANCE:
                    hit[i] = True
                    out[active[i]] = float(s[active[i]])
                    continue
                d[i] = REACH  # pairs Drake does not report are at least REACH apart
                for x, a, b in zip(exact, c.robot_indices(), c.other_indices()):
                    p = column.get((int(a), int(b)))
                    if p is not None:
                        d[i, p] = min(x, REACH)
            done = hit | (s[active] >= 1.0)
            active, d, q = active[~done], d[~done], q[~done]
            if not len(active):
                break
            with np.errstate(divide="ignore", invalid="ignore"):  # 0 / 0: a move of no length
                h = np.where(closing[active] > 0, d / closing[active], np.inf)
                h_self = h[:, ~env].min(axis=1, initial=np.inf)
                step = np.minimum(h.min(axis=1, initial=np.inf), reach_step[active])
                near = np.nonzero(step * norm[active] < TIGHTEN)[0]
            if len(near):  # near something: the configuration's own bound
                v, A = self._at(q[near], ad[active[near]])
                tight = np.minimum(h_self[near], _step(REACH, v, A).min(axis=1))
                if env.any():
                    tight = np.minimum(tight, _step(d[near][:, env], v[:, r_p[env]],
                                                    A[:, r_p[env]]).min(axis=1))
                step[near] = np.maximum(step[near], tight)
            s[active] = np.minimum(1.0, s[active] + np.maximum(step, standard[active]))
        return out

    def first_collision(self, q0: np.ndarray, q1: np.ndarray, contact: Contact) -> float | None:
        """The s in [0, 1] of the first configuration found in collision, None if free."""
        return self.first_collisions(q0, q1, contact)[0]

    def free(self, q0: np.ndarray, q1: np.ndarray, contact: Contact) -> bool:
        return self.first_collision(q0, q1, contact) is None
