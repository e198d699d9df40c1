"""The sweep bounds and the edge check, against the motion of the shapes as Drake computes it."""

from __future__ import annotations

import numpy as np
import pytest

from cell.scene import Clearance, build_scene
from cell.contact import NO_CONTACT
from planner.motion.sweep import (MAX_STEP, WITHIN, body_points, check_edge, free_along,
                                   sweep_of, walk_edge)
from transfer_cells import CELL, over_canvas


@pytest.fixture(scope="module")
def scene():
    return build_scene(CELL)


class Shapes:
    """Every robot body's shape points (bounding-box corners) where Drake puts them at q."""

    def __init__(self, scene):
        self.scene, self.plant = scene, scene.plant
        self.context = self.plant.CreateDefaultContext()
        self.bodies = {self.plant.get_body(i).name(): self.plant.get_body(i)
                       for i in self.plant.GetBodyIndices(scene.arm_instance)}
        self.plant.SetPositions(self.context, scene.arm_instance, np.zeros(6))
        self.local = {}
        for name, body in self.bodies.items():
            X = self.plant.EvalBodyPoseInWorld(self.context, body).GetAsMatrix4()
            p = body_points(scene, self.context, body)
            self.local[name] = (np.linalg.inv(X) @ np.c_[p, np.ones(len(p))].T)[:3].T

    def pose(self, q, name):
        self.plant.SetPositions(self.context, self.scene.arm_instance, q)
        return self.plant.EvalBodyPoseInWorld(self.context, self.bodies[name]).GetAsMatrix4()

    def lowest(self, q, dq, h, name, n=120) -> float:
        """Lowest base z of body `name`'s shape points along q + s dq, s in [0, h]."""
        X_BW = np.linalg.inv(np.asarray(self.scene.cell.X_WB))
        return min(float(((X_BW @ self.pose(q + s * dq, name))[:3, :3] @ self.local[name].T
                          + (X_BW @ self.pose(q + s * dq, name))[:3, 3:4])[2].min())
                   for s in np.linspace(0.0, h, n))

    def moved(self, q, dq, h, name, relative_to=None, n=120):
        """Largest distance any point of body `name` gets from where it was at q, along
        q + s dq for s in [0, h] (in the frame of body `relative_to` if given)."""
        P0 = None
        worst = 0.0
        for s in np.linspace(0.0, h, n):
            X = self.pose(q + s * dq, name)
            if relative_to is not None:
                X = np.linalg.inv(self.pose(q + s * dq, relative_to)) @ X
            P = self.local[name] @ X[:3, :3].T + X[:3, 3]
            P0 = P if P0 is None else P0
            worst = max(worst, float(np.linalg.norm(P - P0, axis=1).max()))
        return worst


def test_global_levers_bound_every_point(scene):
    sweep, shapes = sweep_of(scene), Shapes(scene)
    rng = np.random.default_rng(11)
    worst = 0.0
    for _ in range(25):
        q = rng.uniform(CELL.arm.lower, CELL.arm.upper)
        dq = rng.normal(size=6) * 0.3
        bound = float(sweep.bound(dq))
        for name in ("bristles", "brush_holder", "link_3", "link_5"):
            worst = max(worst, shapes.moved(q, dq, 1.0, name, n=40) / bound)
    assert worst <= 1.0
    assert worst > 0.3  # and not hopelessly loose


def _safe_from_static(sweep, shapes, q, dq, h, body, gaps) -> tuple[bool, bool]:
    """Whether, over the step, `body` keeps clear of every static body (environment, robot
    base): it moves less than the gap (`gaps`: reported ones, else WITHIN), or its lowest
    point stays above that body's top plus padding; and whether the second was needed."""
    moved = shapes.moved(q, dq, h, body, n=60)
    low = shapes.lowest(q, dq, h, body, n=60)
    row, needed = sweep.body[body], False
    for name, col in sweep._static.items():
        if moved <= gaps.get(name, WITHIN) * (1 + 1e-9):
            continue
        if low < sweep._static_top[col] + sweep._static_pad[row, col] - 1e-12:
            return False, True
        needed = True
    return True, needed


@pytest.mark.parametrize("relative", [False, True])
def test_advance_never_lets_a_gap_close(scene, relative):
    """For a pair with gap g, no point of the body moves more than g over the step
    `advance` allows (relative to the other body for robot-robot pairs); against a static
    body it may move further only while its lowest point stays above that body's top."""
    sweep, shapes = sweep_of(scene), Shapes(scene)
    rng = np.random.default_rng(5 + relative)
    tight, above = 0.0, 0
    for _ in range(30):
        q = rng.uniform(CELL.arm.lower, CELL.arm.upper)
        dq = rng.normal(size=6) * rng.uniform(0.05, 1.5)
        body = str(rng.choice(["bristles", "brush_holder", "link_4", "link_5"]))
        other = str(rng.choice(["link_1", "link_2", "link_3"])) if relative else "table"
        g = rng.uniform(0.001, WITHIN)
        h = min(sweep.advance(q, dq, [Clearance(g, body, other)], WITHIN), 1.0)
        if relative:
            moved = shapes.moved(q, dq, h, body, other)
            assert moved <= g * (1 + 1e-9), (q, dq, body, other, g, h, moved)
            tight = max(tight, moved / g)
        else:
            safe, needed = _safe_from_static(sweep, shapes, q, dq, h, body, {other: g})
            assert safe, (q, dq, body, g, h)
            above += needed
            if not needed:
                tight = max(tight, shapes.moved(q, dq, h, body, n=60) / g)
    assert tight > 0.5
    assert relative or above > 0  # the height bound did let some steps go further


def test_advance_covers_the_pairs_not_reported(scene):
    """With no pair reported, every gap is at least `within`: no body may move that far
    relative to the bodies upstream of it, nor absolutely unless it stays above the top of
    every static body it would otherwise reach."""
    sweep, shapes = sweep_of(scene), Shapes(scene)
    rng = np.random.default_rng(9)
    for _ in range(12):
        q = rng.uniform(CELL.arm.lower, CELL.arm.upper)
        dq = rng.normal(size=6) * rng.uniform(0.05, 1.5)
        h = min(sweep.advance(q, dq, [], WITHIN), 1.0)
        for body in ("bristles", "link_5", "link_3"):
            assert _safe_from_static(sweep, shapes, q, dq, h, body, {})[0]
            assert shapes.moved(q, dq, h, body, "link_2", n=60) <= WITHIN * (1 + 1e-9)


def test_a_hop_over_the_canvas_takes_few_checks(scene):
    """Hovering 15 mm over the canvas, the bristles' gap closes only as fast as they sink,
    so a 12 cm hop needs few queries (7; 12 with the full-speed bound alone); and its true
    clearance (Drake, 1 mm of sweep apart) never goes below zero."""
    sweep = sweep_of(scene)
    q0, q1 = over_canvas(0.05, 0.05, 0.015, 0.3), over_canvas(0.15, 0.12, 0.015, 0.9)
    e = walk_edge(scene, sweep, q0, q1)
    assert e.free and e.checks <= 8, e.checks
    assert check_edge(scene, sweep, q0, q1).free  # the clearance bound proves it alone
    dense = sweep.samples(q0, q1, 0.001)
    assert min(scene.clearance(q).distance for q in dense[::5]) > 0.0


def test_check_edge_agrees_with_dense_sampling(scene):
    """Free edges: every pose 1 mm of sweep apart is free, or within max_step / 2 of free
    (the floor's promise); blocked edges: the reported pose collides, with named pairs;
    the same verdicts with and without the clearance bound; and the walk by Drake's queries
    takes far fewer than sampling every max_step."""
    sweep = sweep_of(scene)
    rng = np.random.default_rng(2)
    hover = over_canvas(0.125, 0.125, 0.03)
    verdicts, queries, fixed = set(), 0, 0
    for _ in range(16):
        q0 = np.clip(hover + rng.normal(size=6) * 0.25, CELL.arm.lower, CELL.arm.upper)
        q1 = np.clip(hover + rng.normal(size=6) * 0.25, CELL.arm.lower, CELL.arm.upper)
        if not scene.is_free(q0):
            continue
        e, walked = check_edge(scene, sweep, q0, q1), walk_edge(scene, sweep, q0, q1)
        assert e.free == walked.free  # the clearance bound proves only what is so
        verdicts.add(e.free)
        dense = sweep.samples(q0, q1, 0.001)
        if e.free:
            bad = dense[~scene.free_mask(dense)]
            for q in bad:
                assert min(p.distance for p in scene.colliding_pairs(q)) >= -MAX_STEP / 2
            queries += walked.checks
            fixed += len(sweep.samples(q0, q1, MAX_STEP))
        else:
            assert e.pairs and not scene.is_free(e.q)
            np.testing.assert_allclose(e.q, q0 + e.s * (q1 - q0))
            first = np.argmin(scene.free_mask(dense))  # no collision well before e.s
            assert first / (len(dense) - 1) >= e.reached - 1e-9
            assert "blocked at" in e.describe() and e.pairs[0].robot_body in e.describe()
    assert verdicts == {True, False}
    assert queries < fixed / 3


def test_free_along_gives_drakes_verdicts_with_fewer_queries(scene, monkeypatch):
    """Motions sampled 1 mm of sweep apart, as the dense check samples them: random moves
    around a hover over the canvas and a dive through the canvas. At every row the verdict
    is Drake's exact one (a bound 20 times too small, or one through the joints after the
    body's link instead of up to it, proves colliding rows here), and the scene's free_mask
    is asked about fewer than a third of the rows (1,041 of 3,856, 1,023 colliding)."""
    sweep = sweep_of(scene)
    rng = np.random.default_rng(5)
    hover = over_canvas(0.125, 0.125, 0.03)
    motions = [sweep.samples(over_canvas(0.1, 0.1, 0.03), over_canvas(0.14, 0.1, -0.01), 0.001)]
    for _ in range(6):
        q0, q1 = (np.clip(hover + rng.normal(size=6) * 0.25, CELL.arm.lower, CELL.arm.upper)
                  for _ in range(2))
        motions.append(sweep.samples(q0, q1, 0.001))
    Q = np.concatenate(motions)
    asked, free_mask = [], scene.free_mask
    monkeypatch.setattr(scene, "free_mask",
                        lambda Q, contact=NO_CONTACT: asked.append(len(Q)) or free_mask(Q, contact))
    got = free_along(scene, Q)
    want = scene.drake_free_mask(Q)
    assert want.any() and (~want).any()
    np.testing.assert_array_equal(got, want)
    assert sum(asked) < len(Q) / 3, (sum(asked), len(Q))
