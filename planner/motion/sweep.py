"""How far the arm sweeps along a straight joint-space edge, and collision checks built on it.

Every transfer is a chain of straight joint-space edges q(s) = q0 + s dq, s in [0, 1], so
validating a transfer means validating edges. All bounds use the scene's own collision
geometry (bounding-box corners of each shape, hull vertices of a mesh: the farthest
points of a shape are among them), so they describe exactly what the checker checks.
(The verifier's `postprocess.verify.sweep` is an independent twin on purpose: see there.)

Global bound (`Sweep.levers`, `Sweep.bound`): a point at distance r from axis i moves by
at most r |dq_i| when joint i turns by dq_i, so along an edge no point moves more than
sum_i lever_i |dq_i|, with lever_i: the exact largest distance from axis i of the shapes
rigid with link i, and for later links m the chain length from an anchor on axis i to
joint m (the next joint's origin when it lies on axis i, as joint 2's lies on axis 1)
plus the shape's reach from joint m's origin.

Local bound (`Sweep.advance`), per body at the current pose, through joints lo+1.. (lo = 0
against the environment, else the joint of the other body of a robot-robot pair): a
point's velocity along the edge is v = sum_i dq_i u_i x (p - o_i) (axes u_i through
origins o_i), computed exactly at s; its derivative is bounded, using the Jacobi identity,
by M = sum_i |dq_i| L_i (2 sum_{j<i} |dq_j| + |dq_i|), L_i the body's largest distance
from axis i. So a point moves at most v h + M h^2 / 2 over a step h, provided the L_i
hold over the step: a first-order cap keeps every body within GROWTH * within of where it
was, and L_i gets that much added (nothing for the body's own last joint, whose distance
never changes).

Static bodies (the environment and the robot's base) lie below the plane of their top, so
a body whose lowest shape point is above that top (plus the pair's padding) is clear of
it until that point has sunk so far: against each static body a step may take the larger
of the full-speed bound above and the same bound on the body's downward speed alone.
Hovering over the canvas, the brush moves fast sideways but hardly down, so a hop between
strokes needs about 40% fewer queries (12 -> 7 on a 12 cm hop).

`check_edge` first samples the edge every COARSE * `max_step` of global sweep, then every
`max_step` between samples that do not clear the wider step, and asks the scene's
clearance bound (`cell.clearance_bound`) for each set of samples at once, and Drake's
clearance for the few samples the bound leaves: where every gap exceeds its step, the edge
is free (nearly every transfer edge). Otherwise it walks the edge by conservative advancement
(`walk_edge`), from the start of the first coarse interval the samples leave unproven (a
lift-over blocked at 40 % of its way used to be walked from 0 %: 36 walks took 1.35 s for
portrait_250's transfers, 0.74 s now): at each pose it asks the scene for
every body pair closer than `within` (gap = distance minus padding) and steps as far as no
gap can close, pairs not reported counting as `within`; but never less than `max_step` of
global sweep. Where gaps are large it needs few checks; near surfaces it samples every
`max_step` (3 mm), so every point of the path is within 1.5 mm of a checked pose, less
than the scene's environment paddings (2 mm bristles, 5 mm the rest).
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass, replace

import numpy as np

from cell.clearance_bound import geometry_points
from cell.kinematics import cross
from cell.contact import NO_CONTACT, Contact
from cell.scene import Clearance, Scene

MAX_STEP = 0.003  # m of sweep between checks where gaps are small
COARSE = 4  # check_edge's first samples are COARSE * max_step of sweep apart
WITHIN = 0.03  # m, the influence distance of clearance queries
GROWTH = 4.0  # a step may move bodies by up to GROWTH * within (it bounds the lever growth)
ANCHOR_STRIDE = 8  # `free_along`: one row in this many gets the clearance bound
ANCHOR_MARGIN = 0.02  # m: its gaps under this are tightened (they prove more rows)


def _taylor(v, M, g):
    """Largest step h with v h + M h^2 / 2 <= g: how far a point starting at speed v, with
    acceleration at most M, may go before it covers the gap g."""
    return 2.0 * g / (v + np.sqrt(v * v + 2.0 * M * g) + 1e-300)


def body_points(scene: Scene, context, body) -> np.ndarray:
    """(n, 3) geometry_points of every collision shape of a body, in the robot base frame."""
    from pydrake.geometry import Role

    plant = scene.plant
    inspector = scene.diagram.scene_graph().model_inspector()
    frame = plant.GetBodyFrameIdIfExists(body.index())
    X_BBody = np.linalg.inv(np.asarray(scene.cell.X_WB)) @ \
        plant.EvalBodyPoseInWorld(context, body).GetAsMatrix4()
    out = [np.zeros((0, 3))]
    for g in inspector.GetGeometries(frame, Role.kProximity) if frame else ():
        X = X_BBody @ inspector.GetPoseInFrame(g).GetAsMatrix4()
        out.append(geometry_points(inspector, g) @ X[:3, :3].T + X[:3, 3])
    return np.concatenate(out)


class Sweep:
    """Lever arms of the six joints, globally and per body at a configuration; and the
    top (highest base z) and bounding box of every environment body, for planners that
    lift over them."""

    def __init__(self, scene: Scene):
        plant, arm = scene.plant, scene.cell.arm
        self.arm = arm
        context = plant.CreateDefaultContext()
        plant.SetPositions(context, scene.arm_instance, np.zeros(6))
        joints = [plant.GetJointByName(f"joint_{k}", scene.arm_instance).index()
                  for k in range(1, 7)]
        affected = [set(plant.GetBodiesKinematicallyAffectedBy([j])) for j in joints]
        o = np.cumsum(arm.joint_origins, axis=0)  # joint origins in the base at q = 0
        names, chain, points = [], [], []
        for index in plant.GetBodyIndices(scene.arm_instance):
            body = plant.get_body(index)
            k = max([i + 1 for i in range(6) if index in affected[i]], default=0)
            # At q = 0 every joint frame is the base frame moved to the joint's origin.
            p = body_points(scene, context, body) - (o[k - 1] if k else 0.0)
            if len(p):
                names.append(body.name())
                chain.append(k)
                points.append(p)
        self.body = {name: b for b, name in enumerate(names)}  # robot body -> row
        self.chain = np.array(chain)  # per body: 0 (base) .. 6, the last joint moving it
        self._points = np.concatenate(points)  # in the frame of the body's last joint
        self._owner = np.repeat(np.arange(len(names)), [len(p) for p in points])
        self._counts = np.array([len(p) for p in points])
        self._starts = np.concatenate([[0], np.cumsum(self._counts)[:-1]])
        self._moved = np.arange(6)[None, :] < self.chain[:, None]  # (bodies, 6) joint moves body
        self._point_chain = self.chain[self._owner]
        self._point_moved = self._moved[self._owner]
        self._grows = np.arange(6)[None, :] < self.chain[:, None] - 1  # distance to axis can grow
        self.levers = self._global_levers(arm, points)
        env = {name: body_points(scene, context, body) for name, body in scene.bodies.env.items()}
        self.tops = {name: float(p[:, 2].max(initial=-np.inf)) for name, p in env.items()}
        #: per environment body with shapes, its box in the base: (x0, y0, z0, x1, y1, z1)
        self.boxes = {name: np.concatenate([p.min(axis=0), p.max(axis=0)])
                      for name, p in env.items() if len(p)}
        self._plane = [[(1, 2), (2, 0), (0, 1)][int(np.argmax(axis))] for axis in arm.joint_axes]
        self._offsets = arm.joint_origins.tolist()
        # Static bodies (the environment's and the robot's base): their tops, and the
        # checker's padding between each robot body (row) and each of them (column).
        static = {name: top for name, top in self.tops.items() if name in self.boxes}
        static.update({name: float(p[:, 2].max()) for name, k, p in zip(names, chain, points)
                       if k == 0})
        self._static = {name: col for col, name in enumerate(static)}
        self._static_top = np.array(list(static.values()))
        robot = {body.name(): body for body in map(plant.get_body,
                                                   plant.GetBodyIndices(scene.arm_instance))}
        others = {**scene.bodies.env, **robot}
        self._static_pad = np.array([[scene.checker.GetPaddingBetween(
            robot[name].index(), others[other].index()) for other in static] for name in names])
        # (body, lo) pairs of two moving robot bodies that can be in a pair: lo = the joint
        # of the upstream body; used for the pairs the scene does not report.
        los = sorted(set(self.chain) - {0})
        combos = [(b, lo) for b in range(len(names)) for lo in los if lo < self.chain[b]]
        self._combo = tuple(np.array(combos).T)
        self._combo_index = {c: i for i, c in enumerate(combos)}

    def _key(self, robot_body: str, other_body: str) -> tuple[int, int] | None:
        """(moving body, lo) of a pair of two moving robot bodies: the gap shrinks only by
        the motion of the body further down the chain through joints lo+1.. (pairs with a
        static body are `_static_pair`'s)."""
        b, other = self.body.get(robot_body), self.body.get(other_body)
        if b is None or other is None:
            return None  # a body without collision shapes cannot be in a pair
        lo, hi = sorted((int(self.chain[b]), int(self.chain[other])))
        return (b if self.chain[b] == hi else other, lo) if hi > lo > 0 else None

    def _global_levers(self, arm, points) -> np.ndarray:
        reach = np.zeros(7)
        own = [np.zeros((0, 3)) for _ in range(7)]
        for k, p in zip(self.chain, points):
            reach[k] = max(reach[k], np.linalg.norm(p, axis=1).max())
            own[k] = np.concatenate([own[k], p])
        offset = np.linalg.norm(arm.joint_origins, axis=1)
        levers = np.zeros(6)
        for i in range(6):
            axis = arm.joint_axes[i]
            radial = own[i + 1] - np.outer(own[i + 1] @ axis, axis)
            lever = float(np.linalg.norm(radial, axis=1).max(initial=0.0))
            on_axis = i < 5 and np.linalg.norm(np.cross(arm.joint_origins[i + 1], axis)) < 1e-12
            first = i + 2 if on_axis else i + 1  # joint whose origin anchors the chain bound
            for m in range(i + 2, 7):
                lever = max(lever, offset[first:m].sum() + reach[m])
            levers[i] = lever
        return levers

    def advance(self, q: np.ndarray, dq: np.ndarray, pairs, within: float) -> float:
        """The fraction of edge dq that may follow q before any body pair could close its
        gap (`pairs`: those closer than `within`, as the scene reports them; the rest are
        at least `within` apart). See the module notes for the bounds."""
        Rs, o = self._frames(q)  # joint frames in the base
        u = np.einsum("kij,kj->ki", Rs, self.arm.joint_axes)  # joint axes in the base
        k = self._point_chain
        R = np.concatenate([np.eye(3)[None], Rs])[k]
        t = np.concatenate([np.zeros((1, 3)), o])[k]
        p = np.einsum("nij,nj->ni", R, self._points) + t  # shape points in the base
        rel = p[:, None, :] - o[None]  # (n, 6, 3)
        axial = np.einsum("nkj,kj->nk", rel, u)
        # Velocity per unit s of point p via joints lo..hi-1 (hi: its body's last joint):
        # w x p - c, with w, c the differences of the prefix sums of u_i dq_i and
        # u_i dq_i x o_i (the twist of the body relative to link lo).
        wq = u * dq[:, None]
        W = np.zeros((7, 3))
        C = np.zeros((7, 3))
        np.cumsum(wq, axis=0, out=W[1:])
        np.cumsum(cross(wq, o), axis=0, out=C[1:])
        w, c = W[k][:, None, :] - W[None], C[k][:, None, :] - C[None]  # (n, 7, 3)
        v = cross(w, p[:, None, :]) - c
        per_point = np.concatenate([np.einsum("nkj,nkj->nk", rel, rel) - axial**2,
                                    np.einsum("nlj,nlj->nl", v, v)], axis=1)
        per_body = np.sqrt(np.maximum(np.maximum.reduceat(per_point, self._starts, axis=0), 0))
        L = per_body[:, :6] * self._moved  # distance to each axis (bodies, 6)
        V = per_body[:, 6:]  # speed via joints lo.. (bodies, 7 values of lo)
        a = np.abs(dq)
        # Growth cap: no body moves more than G (first order, levers + growth), so no
        # distance in L grows by more than G during the step.
        G = GROWTH * within
        Lg = L + G * self._grows
        step = G / max(float((Lg @ a).max()), 1e-300)
        # Bound on the second derivative of the motion via joints lo.., for every lo:
        # M[b, lo] = sum_{i >= lo} a_i Lg_bi (2 sum_{lo <= j < i} a_j + a_i).
        am = a * self._moved
        wl = am * Lg
        before = np.zeros((len(L), 7))  # sum_{j < i} a_j
        np.cumsum(am, axis=1, out=before[:, 1:])
        tails = np.zeros((2, len(L), 7))  # sums over i >= lo
        np.cumsum(np.stack([wl * (2.0 * before[:, :6] + am), wl])[:, :, ::-1], axis=2,
                  out=tails[:, :, 5::-1])
        M = tails[0] - 2.0 * before * tails[1]
        gaps = {}  # (body, lo) -> smallest reported gap between two moving bodies
        static_gap = np.full((len(L), len(self._static)), within)  # moving body x static body
        for pair in pairs:
            hit = self._static_pair(pair.robot_body, pair.other_body)
            if hit is not None:
                static_gap[hit] = min(static_gap[hit], max(pair.distance, 0.0))
                continue
            key = self._key(pair.robot_body, pair.other_body)
            if key is not None:
                gaps[key] = min(gaps.get(key, within), max(pair.distance, 0.0))
        b, lo = self._combo
        g = np.full(len(b), within)
        for key, gap in gaps.items():
            g[self._combo_index[key]] = gap
        step = min(step, float(_taylor(V[b, lo], M[b, lo], g).min()))
        # Against a static body either bound holds: the gap closing at the body's full
        # speed, or its lowest corner sinking to the static body's top (+ padding).
        z_low = np.minimum.reduceat(p[:, 2], self._starts)
        sinking = np.maximum(np.maximum.reduceat(-v[:, 0, 2], self._starts), 0.0)
        above = z_low[:, None] - self._static_top[None, :] - self._static_pad
        h_any = _taylor(V[:, :1], M[:, :1], static_gap)
        h_down = np.where(above > 0.0, _taylor(sinking[:, None], M[:, :1],
                                               np.maximum(above, 0.0)), 0.0)
        moving = self.chain > 0
        return min(step, float(np.maximum(h_any, h_down)[moving].min()))

    def _static_pair(self, robot_body: str, other_body: str) -> tuple[int, int] | None:
        """(moving body row, static column) of a pair with a static body, else None."""
        for mover, still in ((robot_body, other_body), (other_body, robot_body)):
            b, col = self.body.get(mover), self._static.get(still)
            if b is not None and col is not None and self.chain[b] > 0:
                return b, col
        return None

    def _frames(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Rotations (6, 3, 3) and origins (6, 3) of the joint frames at q, in the base
        (plain floats: a 6-link chain is too small for array operations to pay)."""
        cols = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]  # columns of R
        p = [0.0, 0.0, 0.0]
        Rs, origins = [], []
        for i, (j, k) in enumerate(self._plane):
            d = self._offsets[i]
            p = [p[r] + cols[0][r] * d[0] + cols[1][r] * d[1] + cols[2][r] * d[2] for r in range(3)]
            c, s = math.cos(q[i]), math.sin(q[i])
            cj, ck = cols[j], cols[k]
            cols = list(cols)
            cols[j] = [c * a + s * b for a, b in zip(cj, ck)]
            cols[k] = [c * b - s * a for a, b in zip(cj, ck)]
            Rs.append(cols)
            origins.append(p)
        return np.array(Rs).transpose(0, 2, 1), np.array(origins)

    def bound(self, dq: np.ndarray, joints: slice = slice(0, 6)) -> np.ndarray:
        """Largest motion (m) of any point on straight edges dq (..., 6) via `joints`."""
        dq = np.asarray(dq, dtype=float)
        return np.abs(dq[..., joints]) @ self.levers[joints]

    def samples(self, q0: np.ndarray, q1: np.ndarray, max_step: float = MAX_STEP) -> np.ndarray:
        """(n, 6) configurations along q0 -> q1 (both included), at most max_step of sweep apart."""
        q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
        n = max(1, int(np.ceil(float(self.bound(q1 - q0)) / max_step)))
        return q0 + np.linspace(0.0, 1.0, n + 1)[:, None] * (q1 - q0)


_SWEEPS: "weakref.WeakKeyDictionary[Scene, Sweep]" = weakref.WeakKeyDictionary()


def sweep_of(scene: Scene) -> Sweep:
    """The scene's Sweep, computed once per scene."""
    if scene not in _SWEEPS:
        _SWEEPS[scene] = Sweep(scene)
    return _SWEEPS[scene]


@dataclass(frozen=True)
class EdgeCheck:
    """The verdict on one edge: free, or where it is first blocked and by which bodies."""

    free: bool
    checks: int  # configurations checked (by the clearance bound or by Drake)
    s: float  # fraction of the edge where it is blocked (1.0 when free)
    q: np.ndarray | None  # the blocked configuration
    pairs: tuple[Clearance, ...]  # the colliding pairs there, worst first
    reached: float = 1.0  # [0, reached] of the edge is verified free (0 if q0 collides)

    def describe(self) -> str:
        if self.free:
            return "free"
        return f"blocked at {100 * self.s:.0f}% by {pair_text(self.pairs)}"


def pair_text(pairs) -> str:
    """The first three colliding pairs, for messages: 'link_5-obstacle:wall (-0.6 mm), ...'."""
    return ", ".join(f"{p.robot_body}-{p.other_body} ({p.distance * 1e3:+.1f} mm)"
                     for p in pairs[:3])


def free_along(scene: Scene, Q: np.ndarray, contact: Contact = NO_CONTACT,
               stride: int = ANCHOR_STRIDE) -> np.ndarray:
    """(N,) `scene.free_mask` of configurations Q (N, 6) that are consecutive samples of
    motions, with fewer queries: every stride-th row (an anchor) gets the clearance bound's
    gap of each pair, and a row is free where, for the anchor before or after it, every
    pair's gap there exceeds how far the pair's bodies can move relative to each other in
    between (`Sweep.bound` over the joints between their links, for all pairs at once);
    the rows left, and anchors the bound does not clear, are asked of `free_mask`. Rows far
    from their anchors (another motion) are simply asked."""
    Q = np.asarray(Q, dtype=float).reshape(-1, 6)
    if not len(Q):
        return np.zeros(0, bool)
    bound = scene.bound
    pairs = bound.pairs(contact)
    lo, hi = bound.link[pairs.other], bound.link[pairs.robot]  # joints lo+1..hi move a pair
    levers = sweep_of(scene).levers
    anchors = np.unique(np.append(np.arange(0, len(Q), stride), len(Q) - 1))
    gap = bound.gaps(Q[anchors], contact, refine_below=ANCHOR_MARGIN, corners_below=0.0)
    before = np.searchsorted(anchors, np.arange(len(Q)), side="right") - 1
    free = np.zeros(len(Q), bool)
    for k in (before, np.minimum(before + 1, len(anchors) - 1)):
        moved = np.cumsum(np.abs(Q - Q[anchors[k]]) * levers, axis=1)
        moved = np.hstack([np.zeros((len(Q), 1)), moved])  # moved[:, j]: via joints 1..j
        free |= np.all(gap[k] > moved[:, hi] - moved[:, lo], axis=1)
    ask = np.flatnonzero(~free)
    if len(ask):
        free[ask] = scene.free_mask(Q[ask], contact)
    return free


def check_edge(scene: Scene, sweep: Sweep, q0: np.ndarray, q1: np.ndarray,
               contact: Contact = NO_CONTACT, max_step: float = MAX_STEP,
               within: float = WITHIN) -> EdgeCheck:
    """Whether the straight edge q0 -> q1 is collision-free under `contact` (see module doc):
    every gap above h at samples h of sweep apart, h = COARSE max_step, and where two
    neighbours do not both clear it, above max_step at samples max_step apart between them
    (the clearance bound in one batch each, Drake's clearance at the samples it leaves);
    or else `walk_edge`."""
    # Every configuration between two samples h apart is within h / 2 of sweep of one of
    # them, so no gap there is smaller than at that sample less h (both bodies of a pair
    # may move).
    bound, wide = scene.bound, COARSE * max_step
    coarse = sweep.samples(q0, q1, wide)
    clear = bound.gaps(coarse, contact, refine_below=wide).min(axis=1, initial=np.inf) > wide
    gaps = np.nonzero(~(clear[:-1] & clear[1:]))[0]
    parts = [sweep.samples(coarse[k], coarse[k + 1], max_step) for k in gaps]
    fine = np.concatenate(parts) if parts else np.zeros((0, 6))
    interval = np.repeat(gaps, [len(p) for p in parts])  # the coarse interval of each
    near = bound.gaps(fine, contact, refine_below=max_step).min(axis=1, initial=np.inf) <= max_step
    checks = len(coarse) + len(fine)
    for i in np.flatnonzero(near):
        if scene.pair_distances(fine[i], contact, max_step):
            # the edge up to this coarse interval is proven free: walk from its start
            start = interval[i] / (len(coarse) - 1)
            e = walk_edge(scene, sweep, q0, q1, contact, max_step, within, start)
            return replace(e, checks=e.checks + checks)
    return EdgeCheck(True, checks, 1.0, None, ())


def walk_edge(scene: Scene, sweep: Sweep, q0: np.ndarray, q1: np.ndarray,
              contact: Contact = NO_CONTACT, max_step: float = MAX_STEP,
              within: float = WITHIN, start: float = 0.0) -> EdgeCheck:
    """`check_edge` by conservative advancement with Drake's clearance queries alone, from
    the fraction `start` of the edge on (the part before it known to be free)."""
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    dq = q1 - q0
    total = float(sweep.bound(dq))
    floor = 1.0 if total <= max_step else max_step / total
    s, last, checks = start, start, 0
    while True:
        q = q0 + s * dq
        pairs = scene.pair_distances(q, contact, within)
        checks += 1
        hits = tuple(p for p in pairs if p.distance < 0.0)
        if hits:
            return EdgeCheck(False, checks, s, q, hits, last)
        if s >= 1.0:
            return EdgeCheck(True, checks, 1.0, None, ())
        step = sweep.advance(q, dq, pairs, within)
        last, s = s, min(1.0, s + max(step, floor))
