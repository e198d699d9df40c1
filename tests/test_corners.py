"""Fly-by corners: the planner's and the verifier's certificates against dense sampling.

The reference is Drake's own collision check (`Scene.free_mask`, with the scene's paddings)
on a dense grid of the corner's parallelogram, not the bounds the certificates use. A corner
hovering 20 mm over the canvas whose far corner dips 9 mm into it (both edges stay 5 mm
above) must be refused by both; the same corner turned upwards must pass both.
"""

from __future__ import annotations

import numpy as np
import pytest

from cell import kinematics as kin
from cell.contact import NO_CONTACT
from cell.scene import build_scene
from planner.motion import corners as pc
from planner.motion.transfer import plan_transfer
from planner.motion.sweep import sweep_of
from postprocess.rapid import data as rd
from postprocess.verify.sweep import Sweeper
from tests.transfer_cells import CELL, LOW_WALL, in_cup, over_canvas

GRID = 31  # samples per side of the parallelogram


def _dense_free(scene, v, e, x) -> bool:
    a = np.linspace(0.0, 1.0, GRID)
    A, B = (g.reshape(-1, 1) for g in np.meshgrid(a, a))
    return bool(scene.free_mask(v + A * e + B * x, NO_CONTACT).all())


def _corner(dz_mm: float):
    """(V, E - V, X - V): over the canvas at 20 mm, E 20 mm back and X 20 mm aside, each
    dz_mm up (negative: down); V + e + x lies about 2 dz_mm from V's height."""
    v = over_canvas(0.0, 0.0, 0.02)
    e = over_canvas(-0.02, 0.0, 0.02 + dz_mm * 1e-3) - v
    x = over_canvas(0.0, 0.02, 0.02 + dz_mm * 1e-3) - v
    return v, e, x


@pytest.mark.parametrize("dz_mm, free", [(-15.0, False), (15.0, True)])
def test_parallelogram_certificates_agree_with_dense_sampling(scene, dz_mm, free):
    v, e, x = _corner(dz_mm)
    # the two edges alone are free either way: a check of the programmed path misses it
    s = np.linspace(0.0, 1.0, 200)[:, None]
    assert scene.free_mask(np.vstack([v + s * e, v + s * x]), NO_CONTACT).all()
    assert _dense_free(scene, v, e, x) is free
    assert bool(pc.parallelograms_free(scene, sweep_of(scene), v, e[None], x[None])[0]) is free
    assert bool(Sweeper(scene).parallelograms_free(v[None], e[None], x[None], NO_CONTACT)[0]) \
        is free


def test_corner_zone_reaches_as_far_as_abbs_predefined_zones():
    """The planner's zones and their reach are ABB's predefined zonedata (the verifier's
    table): z20's corner may start 30 mm out, so it is certified 60 mm out."""
    for zone, radius in pc.ZONES:
        data = rd.predefined_zonedata(zone * 1e3)
        assert rd.zone_reach(data) == pytest.approx(radius * 1e3)
    assert rd.predefined_zonedata(10) == (False, 10.0, 15.0, 15.0, 1.5, 15.0, 1.5)
    assert rd.predefined_zonedata(5)[2] == 8.0 and rd.predefined_zonedata(15)[2] == 23.0
    assert rd.predefined_zonedata(1)[1:4] == (1.0, 1.0, 1.0)


def test_a_lift_over_flies_by_only_where_dense_sampling_agrees():
    """Over the low wall: each via point with a zone has its whole corner free, with E and
    X found again here by dense TCP sampling out to 2 x the zonedata's reach, and the timing
    blends there (no stop)."""
    scene = build_scene(LOW_WALL)
    q0, q1 = over_canvas(0.2, 0.05, 0.04), in_cup(0, CELL.paint_cups[0].depth + 0.02)
    tr = plan_transfer(scene, q0, q1)
    zoned = [k for k, t in enumerate(tr.targets[:-1], 1) if t.zone is not None]
    assert zoned, "no via point flies by"
    s = np.linspace(0.0, 1.0, 2001)[:, None]
    for k in zoned:
        before, v, after = tr.waypoints[k - 1:k + 2]
        reach = 2.0 * rd.zone_reach(rd.predefined_zonedata(tr.targets[k - 1].zone * 1e3)) * 1e-3
        q_in, q_out = before + s * (v - before), v + s * (after - v)
        p = kin.fk_tcp(CELL.arm, np.vstack([q_in, q_out]), CELL.tool.X_FT)[:, :3, 3]
        p_v = kin.fk_tcp(CELL.arm, v, CELL.tool.X_FT)[:3, 3]
        inside_in = np.linalg.norm(p[:2001] - p_v, axis=1) <= reach
        inside_out = np.linalg.norm(p[2001:] - p_v, axis=1) <= reach
        e = q_in[max(int(np.argmax(inside_in)) - 1, 0)] - v
        x = q_out[min(int(np.flatnonzero(inside_out)[-1]) + 1, 2000)] - v
        assert _dense_free(scene, v, e, x), f"via point {k}: its corner collides"
        # the trajectory does not stop there
        at = tr.trajectory.starts[k]
        assert np.linalg.norm(tr.trajectory.eval([at])[1]) > 0.0


def test_no_point_before_where_a_corner_may_start_is_in_reach(scene):
    """Where each side says a corner can start (the planner's `_zone_starts`, the verifier's
    `_out_of_reach`), every point of the move before it is farther than the reach from the
    via point's TCP (dense sampling, 4,001 a move, of random moves), and it is not far
    before the first point within 50 mm more than the reach."""
    from postprocess.verify.moves import _out_of_reach

    rng = np.random.default_rng(3)
    q_far = rng.uniform(CELL.arm.lower * 0.6, CELL.arm.upper * 0.6, (24, 6))
    q_via = q_far + rng.normal(0.0, 0.5, (24, 6))
    reach = np.array([0.016, 0.06, 0.2])
    planner = pc._zone_starts(scene, sweep_of(scene), q_far, q_via, reach)  # (3, 24)
    sweeper = Sweeper(scene)
    tool = sweeper.row[int(scene.bodies.bristles.index())]
    s = np.linspace(0.0, 1.0, 4001)
    p = kin.fk_tcp(CELL.arm, (q_far[:, None] + s[None, :, None] * (q_via - q_far)[:, None])
                   .reshape(-1, 6), CELL.tool.X_FT)[:, :3, 3].reshape(24, len(s), 3)
    far = np.linalg.norm(p - kin.fk_tcp(CELL.arm, q_via, CELL.tool.X_FT)[:, None, :3, 3], axis=2)
    checked = 0
    for r, found_planner in zip(reach, planner):
        found_verifier = _out_of_reach(CELL, sweeper, tool, q_far, q_via, np.full(24, r))
        for c in range(24):
            if far[c, 0] <= r + 0.05:
                continue  # starts within reach: nothing to tell
            checked += 1
            loose = s[np.argmax(far[c] <= r + 0.05)]
            for found in (found_planner[c], found_verifier[c]):
                assert np.all(far[c, s < found] > r)
                assert found >= loose - 1e-12
    assert checked > 40
