"""Transfers: Ruckig moves, the direct / lift-over / RRT strategy in cells that force each,
contact at the ends, and the diagnostics; every result checked independently at 250 Hz."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from cell.contact import CANVAS, NO_CONTACT, paint_cup
from cell import kinematics as kin
from cell.scene import build_scene
from planner.motion.rrt import RRTOptions
from planner.motion.sweep import check_edge, sweep_of
from planner.motion.ruckig_move import Blend, MoveLimits, move_chain, rest_to_rest
from planner.motion.transfer import (TransferError, _edge_limits, _tip_crosses_box,
                                      plan_transfer)
from transfer_cells import (CELL, LOW_WALL, TALL_WALL, brush_at, in_cup, independent_check,
                            over_canvas)

LIMITS = MoveLimits.for_arm(CELL.arm)


@pytest.fixture(scope="module")
def scene():
    return build_scene(CELL)


def test_single_joint_move_is_time_optimal():
    """A long joint-1 move reaches the speed limit; its duration has a closed form:
    distance / v + v / a + a / j for the jerk-limited rest-to-rest profile."""
    v, a, j = (float(x[0]) for x in (LIMITS.max_velocity, LIMITS.max_acceleration,
                                     LIMITS.max_jerk))
    q0, q1 = np.zeros(6), np.array([2.5, 0, 0, 0, 0, 0])
    assert rest_to_rest(q0, q1, LIMITS).duration == pytest.approx(2.5 / v + v / a + a / j,
                                                                  rel=1e-9)


def test_phase_synchronised_moves_are_straight_and_within_limits():
    rng = np.random.default_rng(3)
    w = rng.uniform(CELL.arm.lower * 0.6, CELL.arm.upper * 0.6, (4, 6))
    chain = move_chain(w, LIMITS)
    t = np.linspace(0.0, chain.duration, 2001)
    q, qd, qdd = chain.eval(t)
    seg = np.clip(np.searchsorted(chain.starts, t, side="right") - 1, 0, 2)
    d = w[seg + 1] - w[seg]
    sigma = np.einsum("ij,ij->i", q - w[seg], d) / np.einsum("ij,ij->i", d, d)
    assert np.abs(q - w[seg] - sigma[:, None] * d).max() < 1e-12  # on the segment
    assert sigma.min() >= -1e-12 and sigma.max() <= 1 + 1e-12
    np.testing.assert_array_equal(chain.eval(chain.starts)[0], w)  # exact at every waypoint
    np.testing.assert_array_equal(chain.eval(chain.starts)[1], 0.0)  # at rest there
    assert np.all(np.abs(qd) <= LIMITS.max_velocity * (1 + 1e-9))
    assert np.all(np.abs(qdd) <= LIMITS.max_acceleration * (1 + 1e-9))
    jerk = np.abs(np.diff(qdd, axis=0)) / np.diff(t)[:, None]
    assert np.all(jerk <= LIMITS.max_jerk * (1 + 1e-9))
    assert np.abs(qd).max(axis=0)[0] > 0.5 * LIMITS.max_velocity[0]  # not trivially slow
    with pytest.raises(ValueError, match="max_jerk"):
        MoveLimits(LIMITS.max_velocity, LIMITS.max_acceleration, np.zeros(6))
    back = pickle.loads(pickle.dumps(chain))  # how worker processes return transfers
    for x, y in zip(chain.eval(t), back.eval(t)):
        np.testing.assert_array_equal(x, y)


def test_chain_evaluation_matches_ruckig_at_time():
    """MoveChain evaluates from Ruckig's phase tables in one pass; Ruckig's own at_time is
    the reference, at random times and exactly at the phase boundaries (a repeated
    waypoint gives a zero-length segment)."""
    rng = np.random.default_rng(7)
    w = rng.uniform(CELL.arm.lower * 0.6, CELL.arm.upper * 0.6, (5, 6))
    w[2] = w[1]
    chain = move_chain(w, LIMITS)
    segments = [rest_to_rest(a, b, LIMITS) for a, b in zip(w[:-1], w[1:])]
    phase_ends = [t0 + np.cumsum(prof.t) for t0, seg in zip(chain.starts, segments)
                  for prof in seg.profiles[0]]
    t = np.concatenate([rng.uniform(0.0, chain.duration, 500), *phase_ends])
    q, qd, qdd = chain.eval(t)
    for n, time in enumerate(t):
        k = min(int(np.searchsorted(chain.starts, time, side="right")) - 1, len(segments) - 1)
        ref = segments[k].at_time(min(time - chain.starts[k], segments[k].duration))
        for got, want in zip((q[n], qd[n], qdd[n]), ref):
            np.testing.assert_allclose(got, want, rtol=0, atol=1e-11)
    np.testing.assert_array_equal(move_chain(w[:1], LIMITS).eval([0.0, 1.0])[0], w[[0, 0]])


def test_a_blended_chain_matches_ruckig_keeps_its_limits_and_pickles():
    """A blend at a via point: Ruckig's own at_time of the edge moves and of the blend is
    the reference for the cut phase tables; finite differences at 1 kHz keep every limit
    (across the pieces' joins too); the blend stays in its box, saves time against the stop
    and comes back identical from a pickle."""
    w = np.radians([[71.0, 48.84, 9.86, 0.0, 31.3, 40.04], [71.0, 35.95, 9.6, 0.0, 44.45, 40.04],
                    [-0.85, 29.65, 25.45, 0.0, 34.9, 117.0]])
    stop = move_chain(w, LIMITS)
    blend = Blend(0.6, 0.1, np.radians([8.0, 8.0, 2.0, 0.1, 8.0, 8.0]))
    chain = move_chain(w, LIMITS, [blend])
    assert chain.blends == (blend,) and chain.duration < stop.duration - 0.05
    (_, t_in, edge, _), (t0, t1, kind, via), (t_out, _, _, _) = chain.pieces
    assert (edge, kind, via) == ("edge", "corner", 1) and t_in == t0 and t1 == t_out
    into, out_of = (rest_to_rest(a, b, LIMITS) for a, b in zip(w[:-1], w[1:]))
    s_in = into.get_first_time_at_position(1, w[0, 1] + 0.6 * (w[1, 1] - w[0, 1]))
    s_out = out_of.get_first_time_at_position(1, w[1, 1] + 0.1 * (w[2, 1] - w[1, 1]))
    t = np.linspace(0.0, chain.duration, 1001)
    q, qd, qdd = chain.eval(t)
    for n, time in enumerate(t):
        if time < t0:
            ref = into.at_time(time)
        elif time > t1:
            ref = out_of.at_time(min(time - t1 + s_out, out_of.duration))
        else:
            continue
        for got, want in zip((q[n], qd[n], qdd[n]), ref):
            np.testing.assert_allclose(got, want, rtol=0, atol=1e-10)
    # the blend starts from the state where the move in is and ends in the move out's
    for got, want in zip(chain.eval([t0]), into.at_time(s_in)):
        np.testing.assert_allclose(got[0], want, atol=1e-10)
    for got, want in zip(chain.eval([t1]), out_of.at_time(s_out)):
        np.testing.assert_allclose(got[0], want, atol=1e-10)
    corner = (t >= t0) & (t <= t1)
    assert np.all(np.abs(q[corner] - w[1]) <= blend.half + 1e-12)
    dt = t[1] - t[0]
    v, a = np.diff(q, axis=0) / dt, np.diff(q, 2, axis=0) / dt ** 2
    jerk = np.diff(q, 3, axis=0) / dt ** 3
    assert np.all(np.abs(v) <= LIMITS.max_velocity * 1.001)
    assert np.all(np.abs(a) <= LIMITS.max_acceleration * 1.01)
    assert np.all(np.abs(jerk) <= LIMITS.max_jerk * 1.05)
    back = pickle.loads(pickle.dumps(chain))
    for x, y in zip(chain.eval(t), back.eval(t)):
        np.testing.assert_array_equal(x, y)
    tight = move_chain(w, LIMITS, [Blend(0.6, 0.1, blend.half / 10)])  # leaves its box
    assert tight.blends == (None,) and tight.duration == stop.duration


def test_a_blend_that_leaves_from_its_box_edge_is_kept(monkeypatch):
    """A lift-over of the portrait's: joints 1 and 6 move on the edge out only, so the
    blend's farthest point in them is where it leaves the edge in, on its box's edge
    (|e| + |x| as `corners` gives it), which the arithmetic put 1.7e-16 rad outside: 746
    such blends were refused on the README job. Kept, inside the box to 1e-12 rad."""
    import planner.motion.ruckig_move as rm

    w = np.array([[1.2392569284441919, 0.8524503825386192, 0.17213927569683518, 0.0,
                   0.5462066685594422, 0.6987633650719802],
                  [1.2392569284441919, 0.6274668524246376, 0.16754384629568309, 0.0,
                   0.7757856280745759, 0.6987633650719802],
                  [-0.01480148072694698, 0.5175488720484358, 0.4441434298961817, 0.0,
                   0.6091040248502795, 2.0419545557273686]])
    speeds = [[4.363323129985824, 1.1446697319051797, 0.023380595628226628, 5.585053606381854,
               1.1680503275334064, 7.3303828583761845],
              [1.160844079737386, 0.10174776218018332, 0.2560398995232499, 5.585053606381854,
               0.15429213734306618, 1.2433516096417583]]
    limits = [LIMITS.with_velocity(np.array(v)) for v in speeds]
    s_in, s_out = 0.34375, 0.125
    half = np.abs(w[0] + s_in * (w[1] - w[0]) - w[1]) + np.abs(s_out * (w[2] - w[1]))
    chain = move_chain(w, limits, [Blend(s_in, s_out, half)])
    assert chain.blends[0] is not None
    assert chain.duration < move_chain(w, limits).duration - 0.05
    t0, t1 = chain.pieces[1][:2]
    q = chain.eval(np.linspace(t0, t1, 2001))[0]
    assert np.all(np.abs(q - w[1]) <= half + 1e-12)
    monkeypatch.setattr(rm, "BOX_ROUNDING", 0.0)
    assert move_chain(w, limits, [Blend(s_in, s_out, half)]).blends[0] is None


def test_a_blended_chain_is_on_its_edge_from_the_first_instant_after_the_blend():
    """A lift-over of the held-out 4,250 strokes: the edge after the blend starts exactly
    where the corner piece ends; the phase that starts it must be the edge's cut phase, not
    the blend's last (Ruckig reaches its target to a few nanoradians, off the edge)."""
    w = np.array([[0.8725521811743775, 0.8524985078035439, 0.1720460028948425, 0.0,
                   0.5462518160965106, -2.584530011530862],
                  [0.8725521811743775, 0.627524934703247, 0.1674505486143416, 0.0,
                   0.7758208434773084, -2.584530011530862],
                  [0.0704676963848958, 0.8617235756513129, -0.13329523290360745, 0.0,
                   0.8423679840471907, 2.6645220561456364]])
    speeds = [[4.363323129985824, 1.144619394370324, 0.023380728780346294, 5.585053606381854,
               1.1680001231506703, 7.3303828583761845],
              [1.016252208035207, 0.2967329383572159, 0.38104909186107433, 5.585053606381854,
               0.08431615350385727, 6.650622041726798]]
    half = np.array([0.05013028029934261, 0.05418355095579067, 0.019604406042616124, 0.0,
                     0.044513126879898474, 0.3280657542297811])
    chain = move_chain(w, [LIMITS.with_velocity(np.array(v)) for v in speeds],
                       [Blend(0.82421875, 0.0625, half)])
    assert [kind for _, _, kind, _ in chain.pieces] == ["edge", "corner", "edge"]
    t_join = chain.pieces[2][0]
    q = chain.eval(np.array([t_join, np.nextafter(t_join, np.inf)]))[0]
    d = w[2] - w[1]
    sigma = (q - w[1]) @ d / (d @ d)
    np.testing.assert_allclose(q, w[1] + sigma[:, None] * d, rtol=0, atol=1e-12)


def test_a_blend_ruckig_cannot_time_is_a_stop():
    """A lift whose joint 6 moves by 1e-16 rad (IK rounding) capped that joint at 1e-9 rad/s,
    and the blend into the next edge, which turns it by 0.045 rad, made Ruckig answer -101
    (trajectory duration out of its range), which its Python binding raised as ValueError
    and stopped the planner. Refused: the chain stops there."""
    w = np.array([[-0.3014927099126603, 0.26337142133199354, 0.868835558720074, 0.0,
                   0.43858934674282857, -0.5806225764599607],
                  [-0.3014927099126603, 0.22765051816123982, 0.8655600515624058, 0.0,
                   0.4775857570712505, -0.5806225764599606],
                  [-0.2880392056747878, 0.22445654179966024, 0.8697163028375788, 0.0,
                   0.4766234821576569, -0.535614233676496]])
    speeds = [[4.363323129985824, 1.7475823341305674, 0.16024842419846438, 5.585053606381854,
               1.907830758329032, 1e-09],
              [1.7905686737536552, 0.4250962363883327, 0.5531683940473943, 5.585053606381854,
               0.12807215765906158, 5.990300164233118]]
    limits = [LIMITS.with_velocity(np.array(v)) for v in speeds]
    half = np.array([0.013453504237872504, 0.0389148795323333, 0.007431758432841384, 0.0,
                     0.03995868524201551, 0.045008342783464994])
    chain = move_chain(w, limits, [Blend(0.0, 1.0, half)])
    assert chain.blends == (None,) and chain.duration == move_chain(w, limits).duration


def test_a_move_ruckig_cannot_time_names_its_ends():
    """A rest-to-rest move Ruckig answers -101 for (a joint capped at 1e-12 rad/s that must
    turn 1 rad) says which move and why, not only the binding's "-101 is not a valid
    Result"."""
    speeds = LIMITS.max_velocity.copy()
    speeds[5] = 1e-12
    with pytest.raises(ValueError, match=r"(?s)Ruckig found no move from .* -101"):
        rest_to_rest(np.zeros(6), np.array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0]),
                     LIMITS.with_velocity(speeds))


def test_a_joint_that_moves_by_rounding_noise_is_not_capped(scene):
    """`_edge_limits` caps each joint's speed in proportion to its share of the edge (phase
    synchronised, that keeps the TCP under its cap); a joint the edge moves by 1e-16 rad
    gets the arm's limit, as one it does not move at all, not 1e-9 rad/s, which no blend
    into the next edge could turn it at."""
    cell, limits = scene.cell, MoveLimits.for_arm(scene.cell.arm)
    q0 = over_canvas(0.05, 0.05, 0.015, 0.3)
    q1 = q0 + np.array([0.0, -0.03, 0.01, 0.0, 0.02, 0.0])
    still = _edge_limits(cell, limits, q0, q1, cell.motion.travel_speed)
    q1[5] = np.nextafter(q1[5], np.inf)
    noisy = _edge_limits(cell, limits, q0, q1, cell.motion.travel_speed)
    np.testing.assert_array_equal(noisy.max_velocity, still.max_velocity)
    assert still.max_velocity[5] == limits.max_velocity[5]
    assert np.all(still.max_velocity[1:3] < limits.max_velocity[1:3])


def test_direct_transfer_between_strokes(scene):
    q0, q1 = over_canvas(0.05, 0.05, 0.015, 0.3), over_canvas(0.12, 0.10, 0.015, 1.4)
    tr = plan_transfer(scene, q0, q1)
    assert tr.method == "direct" and len(tr.waypoints) == 2 and tr.notes == ()
    ratios = independent_check(scene, tr, q0, q1)
    assert tr.ratios["tcp_speed"] == pytest.approx(ratios["tcp_speed"], rel=0.02)
    (target,) = tr.targets
    assert target.move == "AbsJ" and target.zone is None and not target.in_canvas_frame
    np.testing.assert_array_equal(target.q, q1)
    np.testing.assert_allclose(target.X_BT, kin.fk_tcp(CELL.arm, q1, CELL.tool.X_FT))
    assert 0.0 < target.joint_speed_fraction <= 1.0
    assert target.joint_speed_fraction == pytest.approx(ratios["velocity"], rel=1e-3)
    assert tr.contacts == ((0.0, tr.duration, NO_CONTACT),)
    again = plan_transfer(scene, q0, q1)  # the first call also builds the scene's Sweep
    np.testing.assert_array_equal(again.waypoints, tr.waypoints)
    print(f"direct transfer: {again.plan_time * 1e3:.1f} ms, {again.checks} clearance queries")
    still = plan_transfer(scene, q1, q1)  # nothing to do: no motion, one target
    assert still.duration == 0.0 and len(still.targets) == 1
    np.testing.assert_array_equal(still.trajectory.eval(np.array([0.0, 1.0]))[0], [q1, q1])


def test_cup_to_canvas_lifts_only_the_cup_end(scene):
    """Above a cup (lower than the canvas on its stand) to a hover point over the canvas:
    the direct move would cut the canvas edge, so the lift-over comes first, raising only
    the cup end (one via point, one stop fewer than raising both)."""
    cup = CELL.paint_cups[0]
    q0 = in_cup(0, cup.depth + CELL.motion.cup_clearance)
    q1 = over_canvas(0.2, 0.15, CELL.motion.approach_height)
    assert _tip_crosses_box(scene, sweep_of(scene), q0, q1) == "canvas"
    tr = plan_transfer(scene, q0, q1)
    assert tr.method == "lift-over" and len(tr.waypoints) == 3, tr.notes
    assert "tried after the lift-over" in tr.notes[0] and len(tr.notes) == 1
    independent_check(scene, tr, q0, q1)
    blocked = check_edge(scene, sweep_of(scene), q0, q1)
    assert not blocked.free and "canvas" in blocked.describe()
    back = plan_transfer(scene, q1, q0)
    assert back.method == "lift-over" and len(back.waypoints) == 3
    np.testing.assert_array_equal(back.waypoints[1], tr.waypoints[1])  # the same raised cup end
    independent_check(scene, back, q1, q0)


def test_low_wall_forces_the_lift_over():
    scene = build_scene(LOW_WALL)
    q0, q1 = over_canvas(0.2, 0.05, 0.04), in_cup(0, CELL.paint_cups[0].depth + 0.02)
    tr = plan_transfer(scene, q0, q1)
    assert tr.method == "lift-over"
    assert "tried after the lift-over" in tr.notes[0] and "obstacle:low wall" in tr.notes[0]
    blocked = check_edge(scene, sweep_of(scene), q0, q1)  # the direct move really is blocked
    assert not blocked.free and "obstacle:low wall" in blocked.describe()
    independent_check(scene, tr, q0, q1)
    top = kin.fk_tcp(CELL.arm, tr.waypoints[1:-1], CELL.tool.X_FT)[:, 2, 3]
    assert np.all(top >= 0.25 + CELL.motion.travel_height - 1e-9)  # over the wall
    assert all(t.move == "AbsJ" for t in tr.targets) and tr.targets[-1].zone is None
    # the via points fly by where their corners are certified (tests/test_corners.py)
    assert any(t.zone is not None for t in tr.targets[:-1])


@pytest.fixture(scope="module")
def tall_wall():
    return build_scene(TALL_WALL)


def test_tall_wall_forces_the_rrt(tall_wall):
    scene = tall_wall
    q0, q1 = over_canvas(0.2, 0.05, 0.04), in_cup(0, CELL.paint_cups[0].depth + 0.02)
    tr = plan_transfer(scene, q0, q1)
    assert tr.method == "rrt"
    assert [n.split(":")[0] for n in tr.notes[:2]] == ["direct", "lift-over at z = 160 mm"]
    assert any("no IK for the raised" in n for n in tr.notes)  # too tall to lift over
    independent_check(scene, tr, q0, q1)
    print(f"rrt transfer: {tr.plan_time:.2f} s, {len(tr.waypoints)} waypoints, "
          f"{tr.duration:.2f} s long")


def test_leaving_and_entering_contact(scene):
    """From the brush in a paint cup to the brush pressed on the canvas: lifted out and
    set down along the brush axis, contact allowed only on those end moves."""
    q0 = in_cup(1, CELL.paint_cups[1].level - 0.004)
    c = CELL.canvas
    q1 = brush_at(c.X_BC[:3, :3] @ [0.1, 0.1, -0.002] + c.X_BC[:3, 3], 0.5, c.X_BC[:3, :3])
    assert not scene.is_free(q0) and not scene.is_free(q1)
    tr = plan_transfer(scene, q0, q1, contact_start=paint_cup("grey30"), contact_goal=CANVAS)
    independent_check(scene, tr, q0, q1)
    (s0, s1, start), (_, _, middle), (g0, g1, goal) = tr.contacts
    assert (start, middle, goal) == (paint_cup("grey30"), NO_CONTACT, CANVAS)
    assert s0 == 0.0 and g1 == tr.duration
    X = kin.fk_tcp(CELL.arm, tr.waypoints[[0, 1, -2, -1]], CELL.tool.X_FT)
    for a, b in ((0, 1), (3, 2)):  # the end moves run along the brush axis
        d = X[b, :3, 3] - X[a, :3, 3]
        assert np.linalg.norm(np.cross(d, X[a, :3, 2])) < 1e-9 and d @ X[a, :3, 2] < 0
    approach = CELL.motion.approach_speed  # slow while the brush may touch
    assert tr.targets[0].speed <= approach * 1.001 and tr.targets[-1].speed <= approach * 1.001
    assert max(t.speed for t in tr.targets) > 2 * approach
    with pytest.raises(TransferError, match="start configuration collides"):
        plan_transfer(scene, q0, q1, contact_goal=CANVAS)  # the dip needs its contact set


def test_bad_input_and_failure_diagnostics(scene):
    q0 = over_canvas(0.1, 0.1, 0.04)
    bad = q0.copy()
    bad[4] = np.deg2rad(130)
    with pytest.raises(ValueError, match="q_goal: joint 5 at 130.00 deg is outside"):
        plan_transfer(scene, q0, bad)
    with pytest.raises(ValueError, match="6 finite"):
        plan_transfer(scene, q0, np.full(6, np.nan))
    with pytest.raises(ValueError, match="contact paint in water is not one of this cell's"):
        plan_transfer(scene, q0, q0, contact_goal=paint_cup("water"))
    with pytest.raises(TransferError, match="collides even with contact canvas allowed.*bristles"):
        plan_transfer(scene, over_canvas(0.1, 0.1, -0.03), q0, contact_start=CANVAS)


def test_failure_lists_what_each_method_ran_into(tall_wall):
    q0, q1 = over_canvas(0.2, 0.05, 0.04), in_cup(0, CELL.paint_cups[0].depth + 0.02)
    with pytest.raises(TransferError) as err:
        plan_transfer(tall_wall, q0, q1, rrt=RRTOptions(max_iterations=3))
    text = str(err.value)
    assert "direct: edge 1 of 1 blocked" in text and "obstacle:tall wall" in text
    assert "lift-over at z = 160 mm: edge" in text and "no IK for the raised start" in text
    assert "RRT: no path after 3 iterations" in text
