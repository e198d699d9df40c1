"""The cell in Drake: a RobotDiagram (MultibodyPlant + SceneGraph) and its collision checkers.

Bodies. The arm comes from `cell.urdf.arm_urdf` (kinematics, limits), its base welded to
the world at X_WB, with the convex pieces of `cell.arm_geometry` on its links: they enclose
the real IRB 120's links. The tool is up to three robot bodies welded to tool0: `tool_adapter`
(bolted to the flange, when the cell has one), `brush_holder` (fixture + handle) and
`bristles` (a box for a flat brush, a cylinder for a round one), so the bristles alone may
touch paint. Every environment object is its own body welded to the world, in model instance
"cell": `table`, `canvas`, `cup:<name>` (bottom disc + a ring of wall boxes, open at the top
so the brush can go in), `sponge`, `obstacle:<name>` (a mesh collides as its convex hull).
Illustration geometry is coloured (paint in its grey), so the diagram can drive a
MeshcatVisualizer (`build_scene(cell, meshcat=...)`). Links joined by a joint are not
checked against each other (Drake's filter), nor the pair in UNCHECKED_LINK_PAIRS; every
other pair of robot bodies is.

Contacts. A planner asks "is this motion free, allowing contact X?" (`cell.contact`): none
(nothing may touch), the canvas, one paint cup, the water cup, the sponge. Design: one
SceneGraphCollisionChecker per contact, each a `Clone()` of the no-contact checker (they
share the immutable diagram) with the bristles' pair with that object filtered. Nothing is switched between
queries, so sets never leak into each other. Drake keeps one context per OpenMP thread and
picks it by thread number; Python threads all look like thread 0 to it, so every Scene
call holds that checker's lock. Vectorised calls (`free_mask`, `edges_free`) let Drake
parallelise inside; for parallel Python planners, build one Scene per worker. `free_mask`
first asks the scene's clearance bound (`cell.clearance_bound`: numpy over the whole batch)
and Drake only for the configurations the bound cannot prove free.

Padding: robot-environment pairs collide below ENV_PADDING (BRISTLE_PADDING for the
bristles, so a brush tip may rest on a cup bottom as thick as the cup wall). Edges are
checked every EDGE_STEP rad of joint motion (Euclidean in q), which moves no point of the
arm or brush much more than the padding (<= ~0.9 m lever x 0.005 rad).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

import numpy as np

from cell import scene_geometry as geo
from cell.scene_geometry import EnvKind
from cell.contact import CANVAS, NO_CONTACT, SPONGE, WATER, Contact, Surface, paint_cup
from cell.layout import Cell

#: Link pairs not checked against each other besides the ones joined by a joint (which Drake
#: filters). Link 6 (the flange) cannot reach link 4 (the wrist fork): their relative pose
#: depends on q5 and q6 alone, and over q5 in +-120 deg (the data sheet's range, which a cell
#: file may only narrow) and every q6 the real meshes keep at least 13.9 mm apart
#: (tests/test_arm_geometry.py), while the enclosing pieces, a few mm fatter, touch above
#: |q5| ~ 105 deg. The tool on the flange stays checked against link 4.
UNCHECKED_LINK_PAIRS = (("link_4", "link_6"),)
ENV_PADDING = 0.005  # m
BRISTLE_PADDING = 0.002  # m, bristles-environment: soft, slow near surfaces, meant to touch
SELF_PADDING = 0.0  # m; the pieces already hold all of each real link
EDGE_STEP = 0.005  # rad


@dataclass(frozen=True, order=True)
class Clearance:
    """The closest pair of a configuration: signed distance minus padding (< 0: collision)."""

    distance: float
    robot_body: str
    other_body: str


class Scene:
    """The cell's RobotDiagram and one collision checker per contact set."""

    def __init__(self, cell: Cell, diagram, arm_instance, bodies: geo.SceneBodies, checker):
        self.cell = cell
        self.diagram = diagram
        self.plant = diagram.plant()
        self.arm_instance = arm_instance
        self.bodies = bodies
        self.contacts = (NO_CONTACT, CANVAS, WATER, SPONGE,
                         *(paint_cup(c.name) for c in cell.paint_cups))
        self._checkers = {NO_CONTACT: checker}
        self._locks = {name: threading.Lock() for name in self.contacts}
        self._build_lock = threading.Lock()
        self._bound = None
        self.exact_checks = 0  # configurations free_mask left to Drake's exact check
        from pydrake.multibody.tree import BodyIndex

        self._body_name = [self.plant.get_body(BodyIndex(i)).name()
                           for i in range(self.plant.num_bodies())]

    @property
    def checker(self):
        """The no-contact checker."""
        return self._checkers[NO_CONTACT]

    def allowed_body(self, contact: Contact) -> str | None:
        """The environment body the bristles may touch under `contact` (None for none)."""
        if contact not in self.contacts:
            raise ValueError(f"contact {contact} is not one of this cell's: "
                             f"{', '.join(map(str, self.contacts))}")
        if contact.surface is Surface.NONE:
            return None
        kind, cup = {Surface.CANVAS: (EnvKind.CANVAS, ""), Surface.SPONGE: (EnvKind.SPONGE, ""),
                     Surface.WATER: (EnvKind.CUP, self.cell.water_cup.name),
                     Surface.PAINT: (EnvKind.CUP, contact.cup)}[contact.surface]
        return next(o.name for o in self.bodies.objects.values() if o.kind is kind and o.cup == cup)

    def checker_for(self, contact: Contact):
        """The SceneGraphCollisionChecker of a contact (built on first use)."""
        other = self.allowed_body(contact)
        with self._build_lock:
            if contact not in self._checkers:
                checker = self.checker.Clone()
                checker.SetCollisionFilteredBetween(self.bodies.bristles,
                                                    self.bodies.env[other], True)
                self._checkers[contact] = checker
        return self._checkers[contact]

    def is_free(self, q: np.ndarray, contact: Contact = NO_CONTACT) -> bool:
        checker = self.checker_for(contact)
        with self._locks[contact]:
            return bool(checker.CheckConfigCollisionFree(_q(q)))

    @property
    def bound(self):
        """The cell's `ClearanceBound` (built on first use)."""
        with self._build_lock:
            if self._bound is None:
                from cell.clearance_bound import ClearanceBound
                self._bound = ClearanceBound(self)
        return self._bound

    def prepare(self) -> None:
        """Build, ahead of the first check, the clearance bound and its pairs under every
        contact (0.15 s for the default cell; the exact checkers, 35 ms each, are built
        where the bound cannot prove a configuration free)."""
        for contact in self.contacts:
            self.bound.pairs(contact)

    def free_mask(self, Q: np.ndarray, contact: Contact = NO_CONTACT) -> np.ndarray:
        """(N, 6) configurations -> (N,) bool, True where collision-free: proven by the
        clearance bound, else by Drake's exact check (its checker built only then)."""
        Q = np.asarray(Q, dtype=float).reshape(-1, 6)
        free = self.bound.free(Q, contact)
        ask = np.nonzero(~free)[0]
        if len(ask):
            free[ask] = self.drake_free_mask(Q[ask], contact)
            self.exact_checks += len(ask)
        return free

    def drake_free_mask(self, Q: np.ndarray, contact: Contact = NO_CONTACT) -> np.ndarray:
        """`free_mask` by Drake's exact check alone (the reference the bound is tested on)."""
        Q = np.asarray(Q, dtype=float).reshape(-1, 6)
        checker = self.checker_for(contact)
        with self._locks[contact]:
            return np.array(checker.CheckConfigsCollisionFree(list(Q)), dtype=bool)

    def edge_free(self, q0: np.ndarray, q1: np.ndarray, contact: Contact = NO_CONTACT) -> bool:
        """Whether the straight joint-space segment q0 -> q1 is free (checked every EDGE_STEP)."""
        checker = self.checker_for(contact)
        with self._locks[contact]:
            return bool(checker.CheckEdgeCollisionFree(_q(q0), _q(q1)))

    def edges_free(self, Q0: np.ndarray, Q1: np.ndarray, contact: Contact = NO_CONTACT) -> np.ndarray:
        """Vectorised `edge_free` over (N, 6) start and end configurations."""
        Q0, Q1 = (np.asarray(Q, dtype=float).reshape(-1, 6) for Q in (Q0, Q1))
        edges = list(zip(Q0, Q1))
        checker = self.checker_for(contact)
        with self._locks[contact]:
            return np.array(checker.CheckEdgesCollisionFree(edges), dtype=bool)

    def pair_distances(self, q: np.ndarray, contact: Contact = NO_CONTACT,
                       within: float = 0.05) -> list[Clearance]:
        """Body pairs closer than `within` (signed distance minus padding), closest first."""
        checker = self.checker_for(contact)
        with self._locks[contact]:
            c = checker.CalcRobotClearance(_q(q), within)
        name = self._body_name
        return sorted(Clearance(float(d), name[int(a)], name[int(b)]) for d, a, b in
                      zip(c.distances(), c.robot_indices(), c.other_indices()))

    def clearance(self, q: np.ndarray, contact: Contact = NO_CONTACT) -> Clearance:
        """The closest robot-environment or robot-robot pair at q (within 1 m)."""
        pairs = self.pair_distances(q, contact, 1.0)
        return pairs[0] if pairs else Clearance(float("inf"), "", "")

    def colliding_pairs(self, q: np.ndarray, contact: Contact = NO_CONTACT) -> list[Clearance]:
        """Every body pair in collision at q (distance minus padding < 0), worst first."""
        return [p for p in self.pair_distances(q, contact, 1e-6) if p.distance < 0.0]

    def set_positions(self, context, q: np.ndarray) -> None:
        """Put the arm at q in a diagram context (e.g. before publishing to Meshcat)."""
        plant_context = self.plant.GetMyMutableContextFromRoot(context)
        self.plant.SetPositions(plant_context, self.arm_instance, _q(q))


def _q(q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    if q.shape != (6,):
        raise ValueError(f"a configuration has 6 joint angles, got shape {q.shape}")
    return q


def build_scene(cell: Cell, meshcat=None, arm_parts: dict | None = None) -> Scene:
    """Build the diagram and the `none` checker; with a pydrake Meshcat, add a visualizer.
    `arm_parts` replaces the arm's geometry (`scene_geometry.arm_parts()`, the default) to
    compare shapes; planning and verification always use the default."""
    from pydrake.planning import RobotDiagramBuilder, SceneGraphCollisionChecker

    builder = RobotDiagramBuilder(time_step=0.0)
    arm_instance, bodies = geo.add_cell(builder.plant(), builder.parser(), cell, arm_parts)
    builder.plant().Finalize()
    if meshcat is not None:
        from pydrake.geometry import MeshcatVisualizer, MeshcatVisualizerParams, Role
        MeshcatVisualizer.AddToBuilder(builder.builder(), builder.scene_graph(), meshcat,
                                       MeshcatVisualizerParams(role=Role.kIllustration))
    diagram = builder.Build()
    checker = SceneGraphCollisionChecker(
        model=diagram, robot_model_instances=[arm_instance], edge_step_size=EDGE_STEP,
        env_collision_padding=ENV_PADDING, self_collision_padding=SELF_PADDING)
    checker.SetPaddingOneRobotBodyAllEnvironmentPairs(bodies.bristles.index(), BRISTLE_PADDING)
    plant = checker.plant()
    for a, b in UNCHECKED_LINK_PAIRS:
        checker.SetCollisionFilteredBetween(plant.GetBodyByName(a, arm_instance),
                                            plant.GetBodyByName(b, arm_instance), True)
    return Scene(cell, checker.model(), arm_instance, bodies, checker)
