"""Fly-by at a transfer's via points: the largest zone whose corner is certified free.

What the controller does (ABB's RAPID reference, zonedata): a fly-by point's corner path
starts as soon as the TCP reaches the edge of its zone, pzone_tcp around the point, and the
reorientation and external-axis zones (pzone_ori, pzone_eax, larger in the predefined
zones) may start the wrist's part of it earlier; a zone is never more than half the move
before or after it (the controller shrinks it); in joint moves its size "may differ
somewhat from the one programmed". The corner path is a parabola.

The controller's corner. E is the configuration on the edge in where the TCP first comes
within REACH times the zonedata's largest radius of the via point V, X the one on the edge
out where it last is (of SAMPLES per edge, E is the one before and X the one after, so the
corner starts and ends between them and V). A joint-space parabola from E to X tangent to
the edges lies in the triangle E, V, X; a path that overlaps the end of the move in with the
start of the move out lies in the parallelogram V + a (E - V) + b (X - V), a, b in [0, 1],
and a shrunk zone only shrinks it. The parallelogram is covered by squares in (a, b),
halved where needed (DEPTH times at most): a square is free when at its centre every
pair's gap (the clearance bound, `cell.clearance_bound`) exceeds how far the pair's bodies
can move relative to each other within it (`Sweep.bound` over the joints between their
links, as `sweep.free_along` does), the square's joint steps being at most its half width
times |E - V| + |X - V|.

The planner's own blend (`ruckig_move.Blend`, a Ruckig move from the state at E to the one
at X) is not in that plane, so `blend_free` certifies it on its own: at samples dt apart,
each the centre of a piece of the blend whose joints move at most dt / 2 at the blend's
speed limit. Every other point of the transfer lies on the edges it checked.
"""

from __future__ import annotations

import numpy as np

from cell import kinematics as kin
from cell.contact import NO_CONTACT
from cell.scene import Scene
from planner.motion.ruckig_move import Blend, MoveChain
from planner.motion.sweep import MAX_STEP, Sweep

#: Zones tried, largest first: pzone_tcp and the largest radius of ABB's predefined
#: zonedata of that size (z20 = [FALSE, 20, 30, 30, 3, 30, 3]), m
ZONES = ((0.020, 0.030), (0.010, 0.015), (0.005, 0.008))
REACH = 2.0  # the corner is certified this many times as far out as the zone reaches
SAMPLES = 128  # TCP positions along each edge, to find E and X
DEPTH = 3  # the parallelogram's squares are halved at most this often (8 x 8)
BLEND_STEP = 4 * MAX_STEP  # m: a blend's pieces move at most this far (sweep bound)


def corner(scene: Scene, sweep: Sweep, q_before: np.ndarray, q_via: np.ndarray,
           q_after: np.ndarray) -> tuple[float, list[Blend]] | None:
    """(pzone_tcp in m, Blends to time it with, the widest first) of the largest of ZONES
    whose corner at q_via, between the straight joint edges from q_before and to q_after,
    is certified free (module doc), or None. A smaller zone's parallelogram lies inside a
    larger one's (E and X move towards V along the same edges): every zone under a
    certified one is certified with it, so all are checked in one batch, and each of them
    gives a Blend."""
    cell = scene.cell
    s = np.linspace(0.0, 1.0, SAMPLES + 1)[:, None]
    edge_in = q_before + s * (q_via - q_before)
    edge_out = q_via + s * (q_after - q_via)
    p = kin.fk_tcp(cell.arm, np.vstack([edge_in, edge_out]), cell.tool.X_FT)[:, :3, 3]
    far_in = np.linalg.norm(p[:SAMPLES + 1] - p[SAMPLES], axis=1)
    far_out = np.linalg.norm(p[SAMPLES + 1:] - p[SAMPLES], axis=1)
    ends = []
    for _, radius in ZONES:
        reach = REACH * radius
        i = max(int(np.argmax(far_in <= reach)) - 1, 0)  # the sample before the first inside
        j = min(SAMPLES - int(np.argmax(far_out[::-1] <= reach)) + 1, SAMPLES)  # after last
        ends.append((i, j))
    e = np.array([edge_in[i] - q_via for i, _ in ends])
    x = np.array([edge_out[j] - q_via for _, j in ends])
    free = parallelograms_free(scene, sweep, q_via, e, x)
    if not free.any():
        return None
    z = int(np.argmax(free))
    return ZONES[z][0], [Blend(float(s[i, 0]), float(s[j, 0]), np.abs(e[k]) + np.abs(x[k]))
                         for k, (i, j) in enumerate(ends) if k >= z]


def _free(scene: Scene, sweep: Sweep, Q: np.ndarray, steps: np.ndarray,
          refine: bool = True) -> np.ndarray:
    """(N,) True where no configuration within joint steps `steps` (N, 6) of Q (N, 6) can
    collide (no contact allowed): every pair's gap at Q exceeds its relative motion bound.
    The clearance bound's cheap terms first; with `refine`, the rows they leave get its
    tightened terms."""
    bound = scene.bound
    pairs = bound.pairs(NO_CONTACT)
    lo, hi = bound.link[pairs.other], bound.link[pairs.robot]  # joints lo+1..hi move a pair
    moved = np.hstack([np.zeros((len(Q), 1)), np.cumsum(steps * sweep.levers, axis=1)])
    need = moved[:, hi] - moved[:, lo]
    free = np.all(bound.gaps(Q, NO_CONTACT) > need, axis=1)
    ask = np.flatnonzero(~free)
    if refine and len(ask):
        free[ask] = np.all(bound.gaps(Q[ask], NO_CONTACT, float(need[ask].max()))
                           > need[ask], axis=1)
    return free


def parallelograms_free(scene: Scene, sweep: Sweep, q_via: np.ndarray, e: np.ndarray,
                        x: np.ndarray) -> np.ndarray:
    """(Z,) whether every configuration q_via + a e[z] + b x[z], a, b in [0, 1], is free
    (module doc); all Z parallelograms' squares of one size in one batch, the cheap bound
    for all but the smallest squares."""
    span = np.abs(e) + np.abs(x)  # (Z, 6)
    # (parallelogram, a, b) of 2 x 2 squares each to begin with: one square rarely proves
    # a corner, and each batch costs about a millisecond however small
    cells = np.array([[z, a, b] for z in range(len(e))
                      for a in (0.25, 0.75) for b in (0.25, 0.75)])
    free, half = np.ones(len(e), bool), 0.25
    for level in range(1, DEPTH + 1):
        z = cells[:, 0].astype(int)
        Q = q_via + cells[:, 1:2] * e[z] + cells[:, 2:3] * x[z]
        ok = _free(scene, sweep, Q, half * span[z], refine=level == DEPTH)
        cells = cells[~ok & free[z]]
        if level == DEPTH:
            free[cells[:, 0].astype(int)] = False
            break
        half /= 2
        corners = half * np.array([[-1, -1], [-1, 1], [1, -1], [1, 1]])
        cells = np.concatenate([np.repeat(cells[:, :1], 4, axis=0),
                                (cells[:, None, 1:] + corners).reshape(-1, 2)], axis=1)
        if not len(cells):
            break
    return free
def blend_free(scene: Scene, sweep: Sweep, chain: MoveChain, k: int) -> bool:
    """Whether the chain's blend around via point k is free (module doc): sampled so that
    each sample's piece moves at most BLEND_STEP of sweep at the blend's speed limit."""
    t0, t1 = next((a, b) for a, b, kind, via in chain.pieces if kind == "corner" and via == k)
    speed = np.maximum(chain.limits[k - 1].max_velocity, chain.limits[k].max_velocity)
    dt = BLEND_STEP / max(float(sweep.bound(speed)), 1e-12)
    n = max(int(np.ceil((t1 - t0) / dt)), 1)
    t = t0 + (np.arange(n) + 0.5) * (t1 - t0) / n  # centres of n pieces
    q, _, _ = chain.eval(t)
    return bool(_free(scene, sweep, q, np.tile(speed * (t1 - t0) / (2 * n), (n, 1))).all())
