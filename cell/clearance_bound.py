"""A conservative lower bound on every checked gap, for many configurations in one batch.

Drake's exact queries cost about 0.1 ms per configuration (`CheckConfigsCollisionFree`) and
0.2 ms per clearance query, one configuration at a time. Most configurations of a painting
program are far from everything but the surface the bristles touch, where a bound made of
numpy arithmetic over all configurations at once already proves them free; the exact
query is left for the configurations the bound cannot clear.

The bound is read from the checker itself: its bodies' proximity shapes, its collision
filters (so a contact's allowed pair is skipped) and its paddings. Each shape of a body
that moves with the arm is enclosed in a capsule (a segment swept by a sphere: a cylinder's
axis and radius; for a box or a convex piece the hull's principal axis, with the radius
that holds every hull vertex, so the capsule holds the hull, the r-neighbourhood of a
segment being convex). Each shape of a static body (the environment and the robot's base)
is enclosed in a convex polytope of face planes n . x <= d (a box's six faces, a
cylinder's circumscribed 16-sided prism, the faces of Drake's hull of a convex shape, each
moved out to the hull's farthest vertex). Then, per pair:

- capsule (a, b, r) against a polytope: every point of the polytope has n . x <= d for
  each face, so the gap is at least max over faces of (min(n . a, n . b) - d) - r; first
  against the static body's axis-aligned box (three axes), then shape by shape only where
  that comes within the margin, and where it still does, the moving shape's polytope
  (its vertices) in place of the capsule;
- capsule against capsule: the exact distance between the two segments, less both radii;
  where that comes within the margin, the gap along each face normal of either shape's
  polytope (a cylinder's prism, a box, a convex piece's hull).

Every term is a distance the true gap cannot be below, so a configuration whose every
checked pair clears its padding is collision-free; `tests/test_clearance_bound.py` holds the
bound under Drake's exact signed distances pair by pair on random and planned
configurations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell.contact import NO_CONTACT, Contact
from cell.kinematics import link_poses

PRISM_SIDES = 16  # faces of the prism circumscribing a static cylinder
CHUNK = 256  # configurations per batch
ONE_JOINT_STEP = np.radians(1.0)  # sampling of a pair whose relative pose is one joint
#: Float slack (m) taken off every bound: the arithmetic (float32 in the cheap level, some
#: 1e-7 m at the cell's size), not the geometry.
ROUNDING = 1e-5


@dataclass(frozen=True)
class Capsule:
    """Segment a -> b swept by a sphere of radius r, in the frame of the link moving it."""

    a: np.ndarray
    b: np.ndarray
    r: float


def fit_capsule(points: np.ndarray) -> Capsule:
    """A capsule holding every point (and so their hull): along the principal axis, the
    radius of the farthest point from that axis, the segment as short as that radius
    allows."""
    points = np.asarray(points, float)
    centre = points.mean(axis=0)
    rel = points - centre
    axis = np.linalg.svd(rel, full_matrices=False)[2][0]
    t = rel @ axis
    perp = np.linalg.norm(rel - np.outer(t, axis), axis=1)
    r = float(perp.max())
    slack = np.sqrt(np.maximum(r * r - perp * perp, 0.0))
    t0, t1 = float((t + slack).min()), float((t - slack).max())
    if t0 > t1:
        t0 = t1 = 0.5 * (t0 + t1)
    a, b = centre + t0 * axis, centre + t1 * axis
    return Capsule(a, b, float(segment_distance(points, points, a, b).max()))


def segment_distance(a1, b1, a2, b2) -> np.ndarray:
    """Exact distance between segments a1-b1 and a2-b2, broadcast over leading axes (the
    closest-point parameters of Ericson, Real-Time Collision Detection, 5.1.9)."""
    d1, d2, r = b1 - a1, b2 - a2, a1 - a2
    a = np.einsum("...i,...i->...", d1, d1)
    e = np.einsum("...i,...i->...", d2, d2)
    f = np.einsum("...i,...i->...", d2, r)
    c = np.einsum("...i,...i->...", d1, r)
    b = np.einsum("...i,...i->...", d1, d2)
    tiny = 1e-18
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = a * e - b * b
        s = np.where(denom > tiny * np.maximum(a * e, tiny), np.clip((b * f - c * e) / denom,
                                                                     0.0, 1.0), 0.0)
        t = np.where(e > tiny, (b * s + f) / e, 0.0)
        s_lo = np.where(a > tiny, np.clip(-c / a, 0.0, 1.0), 0.0)
        s_hi = np.where(a > tiny, np.clip((b - c) / a, 0.0, 1.0), 0.0)
    s = np.where(e > tiny, np.where(t < 0.0, s_lo, np.where(t > 1.0, s_hi, s)), s_lo)
    t = np.clip(t, 0.0, 1.0)
    gap = (a1 + s[..., None] * d1) - (a2 + t[..., None] * d2)
    return np.sqrt(np.einsum("...i,...i->...", gap, gap))


def _polytope(shape, inspector, geometry, X: np.ndarray):
    """(normals (m, 3), offsets (m,), points (k, 3)) of a convex polytope holding a shape
    posed at X, n . x <= d inside; the points' hull holds it too."""
    R, p = X[:3, :3], X[:3, 3]
    if type(shape).__name__ == "Cylinder":
        r, h = shape.radius(), shape.length() / 2
        angles = 2 * np.pi * np.arange(PRISM_SIDES) / PRISM_SIDES
        n = np.vstack([np.column_stack([np.cos(angles), np.sin(angles), np.zeros(PRISM_SIDES)]),
                       [0, 0, 1], [0, 0, -1]])
        d = np.concatenate([np.full(PRISM_SIDES, r), [h, h]])
        corner = r / np.cos(np.pi / PRISM_SIDES)
        ring = corner * np.column_stack([np.cos(angles + np.pi / PRISM_SIDES),
                                         np.sin(angles + np.pi / PRISM_SIDES)])
        local = np.vstack([np.column_stack([ring, np.full(PRISM_SIDES, z)]) for z in (-h, h)])
    else:
        local = geometry_points(inspector, geometry)
        if type(shape).__name__ in _PRIMITIVES:
            half = local.max(axis=0)
            n, d = np.vstack([np.eye(3), -np.eye(3)]), np.concatenate([half, half])
        else:  # a mesh: the faces of Drake's hull, each pushed out to the farthest vertex
            hull = inspector.GetConvexHull(geometry)
            n = np.array([hull.face_normal(f) for f in range(hull.num_faces())])
            d = (local @ n.T).max(axis=0)
    normals = n @ R.T
    return normals, d + normals @ p, local @ R.T + p


_PRIMITIVES = ("Box", "Cylinder", "Capsule", "Sphere", "Ellipsoid")


def geometry_points(inspector, geometry) -> np.ndarray:
    """Points whose convex hull holds a scene geometry, in its own frame: a primitive's
    bounding-box corners, a mesh's hull vertices (so the farthest points of the shape from
    any axis or point are among them)."""
    shape = inspector.GetShape(geometry)
    kind = type(shape).__name__
    if kind not in _PRIMITIVES:
        hull = inspector.GetConvexHull(geometry)
        return np.array([hull.vertex(i) for i in range(hull.num_vertices())])
    if kind == "Box":
        half = np.array([shape.width(), shape.depth(), shape.height()]) / 2
    elif kind in ("Cylinder", "Capsule"):
        r = shape.radius()
        half = np.array([r, r, shape.length() / 2 + (r if kind == "Capsule" else 0.0)])
    elif kind == "Sphere":
        half = np.full(3, shape.radius())
    else:
        half = np.array([shape.a(), shape.b(), shape.c()])
    signs = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T
    return signs * half


def _capsule(shape, inspector, geometry) -> Capsule:
    """A capsule holding a moving shape, in the shape's own frame."""
    kind = type(shape).__name__
    if kind in ("Cylinder", "Capsule"):
        h = np.array([0.0, 0.0, shape.length() / 2])
        return Capsule(-h, h, shape.radius())
    if kind == "Sphere":
        return Capsule(np.zeros(3), np.zeros(3), shape.radius())
    return fit_capsule(geometry_points(inspector, geometry))


@dataclass(frozen=True)
class _Pairs:
    """A checker's checked pairs, as index arrays for the batched bound."""

    robot: np.ndarray  # (P,) body index of the moving body of each pair
    other: np.ndarray  # (P,) the other body
    padding: np.ndarray  # (P,)
    # capsule-static terms: capsule, static column, pair; sorted by pair
    cs_cap: np.ndarray
    cs_col: np.ndarray
    cs_start: np.ndarray  # first term of each static pair
    cs_pairs: np.ndarray  # the pairs (columns of the result) these groups fill
    cs_pad: np.ndarray  # each term's padding
    # capsule-capsule terms, likewise
    cc_a: np.ndarray
    cc_b: np.ndarray
    cc_start: np.ndarray
    cc_pairs: np.ndarray
    cc_pad: np.ndarray


class ClearanceBound:
    """Lower bounds on the gaps (distance minus padding) of a scene's checked body pairs."""

    def __init__(self, scene):
        from pydrake.geometry import Role
        from pydrake.multibody.tree import BodyIndex

        plant, arm = scene.plant, scene.cell.arm
        self.arm = arm
        inspector = scene.diagram.scene_graph().model_inspector()
        context = plant.CreateDefaultContext()
        plant.SetPositions(context, scene.arm_instance, np.zeros(6))
        X_BW = np.linalg.inv(np.asarray(scene.cell.X_WB))
        joints = [plant.GetJointByName(f"joint_{k}", scene.arm_instance).index()
                  for k in range(1, 7)]
        affected = [set(plant.GetBodiesKinematicallyAffectedBy([j])) for j in joints]
        origins = np.vstack([np.zeros(3), np.cumsum(arm.joint_origins, axis=0)])  # at q = 0
        self.link = np.full(plant.num_bodies(), -1)  # per body: its joint frame; 0 static
        caps, polytopes, self._geometries = [], {}, {}
        for i in range(plant.num_bodies()):
            body = plant.get_body(BodyIndex(i))
            frame = plant.GetBodyFrameIdIfExists(body.index())
            geometries = inspector.GetGeometries(frame, Role.kProximity) if frame else []
            if not geometries:
                continue
            k = max([j + 1 for j in range(6) if body.index() in affected[j]], default=0)
            self.link[i] = k
            self._geometries[i] = list(geometries)
            X_LBody = X_BW @ plant.EvalBodyPoseInWorld(context, body).GetAsMatrix4()
            X_LBody[:3, 3] -= origins[k]  # joint frame k at q = 0: the base moved to o_k
            for g in geometries:
                X = X_LBody @ inspector.GetPoseInFrame(g).GetAsMatrix4()
                shape = inspector.GetShape(g)
                if k:
                    c = _capsule(shape, inspector, g)
                    caps.append((i, X[:3, :3] @ c.a + X[:3, 3], X[:3, :3] @ c.b + X[:3, 3], c.r,
                                 _polytope(shape, inspector, g, X)))
                else:
                    polytopes.setdefault(i, []).append(_polytope(shape, inspector, g, X))
        self.cap_body = np.array([c[0] for c in caps])
        self.cap_link = self.link[self.cap_body]
        self.cap_a = np.array([c[1] for c in caps])
        self.cap_b = np.array([c[2] for c in caps])
        self.cap_r = np.array([c[3] for c in caps])
        self.cap_hull = [c[4] for c in caps]  # (normals, offsets, vertices) in the link frame
        self._by_link = [(k, np.nonzero(self.cap_link == k)[0]) for k in np.unique(self.cap_link)]
        self.static = np.array(sorted(polytopes))  # static bodies with shapes, by column
        corners = [np.vstack([p[2] for p in polytopes[s]]) for s in self.static]
        self.static_lo = np.array([c.min(axis=0) for c in corners])
        self.static_hi = np.array([c.max(axis=0) for c in corners])
        self.planes = [[(n, d) for n, d, _ in polytopes[s]] for s in self.static]
        self._static_lo32 = self.static_lo.T.astype(np.float32)  # (3, S)
        self._static_hi32 = self.static_hi.T.astype(np.float32)
        self._pairs: dict[Contact, _Pairs] = {}
        self._one_joint: dict[tuple[int, int], float] = {}
        self._scene = scene

    def filtered(self, contact: Contact) -> np.ndarray:
        """The body pairs a contact's checker skips (Drake's filtered-collision matrix:
        the scene's, with the bristles' pair with the allowed body filtered too), made
        without building that checker."""
        F = np.array(self._scene.checker.GetFilteredCollisionMatrix())
        other = self._scene.allowed_body(contact)
        if other is not None:
            b, o = self._scene.bodies.bristles.index(), self._scene.bodies.env[other].index()
            F[int(b), int(o)] = F[int(o), int(b)] = 1
        return F

    def pairs(self, contact: Contact) -> _Pairs:
        """The pairs checked under a contact (filters and paddings), computed once."""
        if contact not in self._pairs:
            checker = self._scene.checker
            F = self.filtered(contact)
            has = self.link >= 0
            i, j = np.nonzero((F == 0) & has[:, None] & has[None, :])
            keep = (i < j) & ((self.link[i] > 0) | (self.link[j] > 0))
            a, b = i[keep], j[keep]
            swap = self.link[a] < self.link[b]  # the moving (or later) body first
            a, b = np.where(swap, b, a), np.where(swap, a, b)
            padding = np.asarray(checker.GetPaddingMatrix())[a, b]
            keep = np.array([self._one_joint_gap(int(x), int(y)) <= p
                             for x, y, p in zip(a, b, padding)], bool)
            a, b, padding = a[keep], b[keep], padding[keep]
            column = {int(s): c for c, s in enumerate(self.static)}
            cs, cc = [], []
            for p, (ra, rb) in enumerate(zip(a, b)):
                ga = np.nonzero(self.cap_body == ra)[0]
                if int(rb) in column:
                    cs += [(g, column[int(rb)], p) for g in ga]
                else:
                    cc += [(g, h, p) for g in ga for h in np.nonzero(self.cap_body == rb)[0]]
            cs, cc = np.array(cs, int).reshape(-1, 3), np.array(cc, int).reshape(-1, 3)
            self._pairs[contact] = _Pairs(a, b, padding, cs[:, 0], cs[:, 1], *_groups(cs[:, 2]),
                                      padding[cs[:, 2]], cc[:, 0], cc[:, 1],
                                      *_groups(cc[:, 2]), padding[cc[:, 2]])
        return self._pairs[contact]

    def _one_joint_gap(self, a: int, b: int) -> float:
        """A lower bound, over every configuration, of the distance between two bodies whose
        relative pose is one joint's angle (the tool and link 5: joint 6), or -inf for other
        pairs: Drake's exact distance every ONE_JOINT_STEP over the joint's range (one turn
        at most), less the most the gap can close between samples (the moving body's
        radius about the axis times half a step). Such a pair that clears its padding there
        needs no bound."""
        if self.link[a] - self.link[b] != 1 or self.link[b] < 1:
            return -np.inf
        if (a, b) not in self._one_joint:
            j = int(self.link[a]) - 1  # the joint between them, 0-based
            lo = self.arm.lower[j]
            hi = min(self.arm.upper[j], lo + 2 * np.pi)
            angles = np.linspace(lo, hi, int(np.ceil((hi - lo) / ONE_JOINT_STEP)) + 1)
            axis = self.arm.joint_axes[j]
            points = np.vstack([self.cap_hull[g][2] for g in np.nonzero(self.cap_body == a)[0]])
            radius = np.linalg.norm(points - np.outer(points @ axis, axis), axis=1).max()
            scene = self._scene
            context = scene.diagram.CreateDefaultContext()
            scene_graph = scene.diagram.scene_graph()
            worst = np.inf
            for angle in angles:
                q = np.zeros(6)
                q[j] = angle
                scene.set_positions(context, q)
                query = scene_graph.get_query_output_port().Eval(
                    scene_graph.GetMyContextFromRoot(context))
                worst = min([worst, *(query.ComputeSignedDistancePairClosestPoints(x, y).distance
                                      for x in self._geometries[a]
                                      for y in self._geometries[b])])
            self._one_joint[(a, b)] = worst - radius * (angles[1] - angles[0]) / 2
        return self._one_joint[(a, b)]

    def gaps(self, Q: np.ndarray, contact: Contact = NO_CONTACT, refine_below: float = 0.0,
             corners_below: float | None = None) -> np.ndarray:
        """(N, P) lower bounds of distance minus padding of the P pairs checked under a
        contact (`pairs(contact)`) at configurations Q (N, 6). A cheap bound (a capsule's box
        against a static body's box, the spheres around two capsules) is tightened (shape
        by shape, the exact segment distance) where it gives less than `refine_below`, and
        with the shapes' polytopes (costlier) where it still gives less than
        `corners_below` (default: refine_below)."""
        Q = np.asarray(Q, float).reshape(-1, 6)
        pairs = self.pairs(contact)
        corners = refine_below if corners_below is None else min(corners_below, refine_below)
        out = np.empty((len(Q), len(pairs.robot)))
        for start in range(0, len(Q), CHUNK):  # chunks that stay in the CPU's cache
            out[start:start + CHUNK] = self._chunk(Q[start:start + CHUNK], pairs, refine_below,
                                                   corners)
        return out

    def _chunk(self, Q: np.ndarray, pairs: _Pairs, refine_below: float,
               corners_below: float) -> np.ndarray:
        near = refine_below + ROUNDING  # a term at most this is tightened
        nearer = corners_below + ROUNDING  # and at most this, with the polytopes
        X = link_poses(self.arm, Q)  # (N, 6, 4, 4)
        A = np.empty((len(Q), len(self.cap_r), 3))  # capsule ends in the base
        B = np.empty_like(A)
        for k, caps in self._by_link:
            R, t = X[:, k - 1, :3, :3], X[:, k - 1, None, :3, 3]
            A[:, caps] = self.cap_a[caps] @ R.transpose(0, 2, 1) + t
            B[:, caps] = self.cap_b[caps] @ R.transpose(0, 2, 1) + t
        out = np.full((len(Q), len(pairs.robot)), np.inf)
        r = self.cap_r
        if len(pairs.cs_cap):
            g, col = pairs.cs_cap, pairs.cs_col
            # every capsule's box against every static box, in float32 (the cheap level:
            # several times faster, its rounding far under ROUNDING), axes first
            lo = np.ascontiguousarray((np.minimum(A, B) - r[:, None]).astype(np.float32)
                                      .transpose(2, 0, 1))
            hi = np.ascontiguousarray((np.maximum(A, B) + r[:, None]).astype(np.float32)
                                      .transpose(2, 0, 1))
            apart = np.maximum(self._static_lo32[:, None, None, :] - hi[..., None],
                               lo[..., None] - self._static_hi32[:, None, None, :])
            apart = np.maximum(np.maximum(apart[0], apart[1]), apart[2])  # (N, G, S)
            term = apart.reshape(len(Q), -1)[:, g * len(self.static) + col].astype(float)
            rows, cols = np.nonzero(term - pairs.cs_pad <= near)
            for c in np.unique(col[cols]):  # the capsules against the static shapes
                sel = col[cols] == c
                i, k = rows[sel], cols[sel]
                term[i, k] = np.maximum(term[i, k], self._shapes(A[i, g[k]], B[i, g[k]], c)
                                        - r[g[k]])
            rows, cols = np.nonzero(term - pairs.cs_pad <= nearer)
            for k in np.unique(cols):  # where still near, the moving shape's own corners
                i = rows[cols == k]
                term[i, k] = np.maximum(term[i, k], self._corners(X[i], g[k], col[k]))
            out[:, pairs.cs_pairs] = np.minimum.reduceat(term, pairs.cs_start, axis=1)
        if len(pairs.cc_a):
            ga, gb = pairs.cc_a, pairs.cc_b
            # first the spheres around both capsules (float32, axes first)
            mid = np.ascontiguousarray(((A + B) / 2).astype(np.float32).transpose(2, 0, 1))
            half = (np.linalg.norm(B - A, axis=-1) / 2 + r).astype(np.float32)
            d = mid[:, :, ga] - mid[:, :, gb]
            term = (np.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - half[:, ga]
                    - half[:, gb]).astype(float)
            i, k = np.nonzero(term - pairs.cc_pad <= near)
            term[i, k] = segment_distance(A[i, ga[k]], B[i, ga[k]], A[i, gb[k]],
                                          B[i, gb[k]]) - r[ga[k]] - r[gb[k]]
            i, k = np.nonzero(term - pairs.cc_pad <= nearer)
            for c in np.unique(k):  # then the shapes' own faces, where still near
                rows = i[k == c]
                term[rows, c] = np.maximum(term[rows, c],
                                           self._separation(X[rows], ga[c], gb[c]))
            out[:, pairs.cc_pairs] = np.minimum.reduceat(term, pairs.cc_start, axis=1)
        return out - pairs.padding - ROUNDING

    def _separation(self, X: np.ndarray, g: int, h: int) -> np.ndarray:
        """(m,) a lower bound of the distance between moving shapes g and h at link poses X
        (m, 6, 4, 4): the gap along each face normal of either (the other's vertices beyond
        that face's plane)."""
        best = np.full(len(X), -np.inf)
        for one, other in ((g, h), (h, g)):
            n, d, _ = self.cap_hull[one]
            V = self.cap_hull[other][2]
            Ra, ta = X[:, self.cap_link[one] - 1, :3, :3], X[:, self.cap_link[one] - 1, :3, 3]
            Rb, tb = X[:, self.cap_link[other] - 1, :3, :3], X[:, self.cap_link[other] - 1, :3, 3]
            normals = n @ Ra.transpose(0, 2, 1)  # (m, faces, 3) in the base
            offsets = d + np.einsum("mfi,mi->mf", normals, ta)
            points = V @ Rb.transpose(0, 2, 1) + tb[:, None, :]  # (m, vertices, 3)
            gap = np.einsum("mfi,mvi->mfv", normals, points).min(axis=2) - offsets
            best = np.maximum(best, gap.max(axis=1))
        return best

    def _corners(self, X: np.ndarray, g: int, col: int) -> np.ndarray:
        """(m,) a lower bound of the distance between moving shape g (its polytope's
        vertices, at link poses X (m, 6, 4, 4)) and static body `col`'s nearest shape,
        by the separation along each shape's face normals."""
        V = self.cap_hull[g][2]
        R, t = X[:, self.cap_link[g] - 1, :3, :3], X[:, self.cap_link[g] - 1, :3, 3]
        points = V @ R.transpose(0, 2, 1) + t[:, None, :]  # (m, vertices, 3)
        best = np.full(len(X), np.inf)
        for normals, d in self.planes[col]:
            best = np.minimum(best, ((points @ normals.T).min(axis=1) - d).max(axis=1))
        return best

    def _shapes(self, a: np.ndarray, b: np.ndarray, col: int) -> np.ndarray:
        """(k,) the nearest of static body `col`'s shapes to segments a-b, bounded by
        separation along each shape's face normals."""
        best = np.full(len(a), np.inf)
        for normals, d in self.planes[col]:
            best = np.minimum(best, np.minimum(a @ normals.T - d, b @ normals.T - d).max(axis=1))
        return best

    def free(self, Q: np.ndarray, contact: Contact = NO_CONTACT) -> np.ndarray:
        """(N,) True where the bound proves the configuration collision-free (False: not
        proven, ask Drake)."""
        return self.gaps(Q, contact).min(axis=1, initial=np.inf) > 0.0


def _groups(owner: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(start of each run, its value) of a sorted array of pair numbers."""
    if not len(owner):
        return np.zeros(0, int), np.zeros(0, int)
    start = np.nonzero(np.diff(owner, prepend=-1))[0]
    return start, owner[start]
