"""Fly-by at a transfer's via points: the largest zone whose corner is certified free.

What the controller does (ABB's RAPID reference, zonedata): a fly-by point's corner path
starts as soon as the TCP reaches the edge of its zone, pzone_tcp around the point, and the
reorientation and external-axis zones (pzone_ori, pzone_eax, larger in the predefined
zones) may start the wrist's part of it earlier; a zone is never more than half the move
before or after it (the controller shrinks it); in joint moves its size "may differ
somewhat from the one programmed". The corner path is a parabola.

The controller's corner. E is the configuration on the edge in before which the TCP is
provably farther than REACH times the zonedata's largest radius from its place at the via
point V, X the one on the edge out after which it is (`_zone_starts`), so the corner
starts and ends between them and V. A joint-space parabola from E to X tangent to the
edges lies in the triangle E, V, X; a path that overlaps the end of the move in with the
start of the move out lies in the parallelogram V + a (E - V) + b (X - V), a, b in [0, 1],
and a shrunk zone only shrinks it. The parallelogram is covered by squares in (a, b),
2 x 2 to begin with, halved where needed (to 8 x 8): a square is free when at its centre
every pair's gap (the clearance bound, `cell.clearance_bound`) exceeds how far the pair's
bodies can move relative to each other within it (`Sweep.bound` over the joints between
their links, as `sweep.free_along` does), the square's joint steps being at most its half
width times |E - V| + |X - V|.

The planner's own blend (`ruckig_move.Blend`, a Ruckig move from the state at E to the one
at X) is not in that plane, so `blends_free` certifies it on its own: cut into pieces of
time dt, each checked at its centre, from which its joints move at most dt / 2 at the
blend's speed limit (the same per-pair bound). Every other point of the transfer lies on
the edges it checked.
"""

from __future__ import annotations

import numpy as np

from cell import kinematics as kin
from cell.contact import NO_CONTACT
from cell.scene import Scene
from planner.motion.ruckig_move import Blend
from planner.motion.sweep import MAX_STEP, Sweep

#: Zones tried, largest first: pzone_tcp and the largest radius of ABB's predefined
#: zonedata of that size (z20 = [FALSE, 20, 30, 30, 3, 30, 3]), m
ZONES = ((0.020, 0.030), (0.010, 0.015), (0.005, 0.008))
REACH = 2.0  # the corner is certified this many times as far out as the zone reaches
COARSE_SAMPLES, FINE_SAMPLES = 16, 48  # TCP positions along an edge, to find E and X
DEPTH = 3  # the parallelogram's squares are halved down to 2^DEPTH a side
BLEND_STEP = 16 * MAX_STEP  # m: a blend's pieces move at most this far (sweep bound)


def corners(scene: Scene, sweep: Sweep, triples) -> list[tuple[float, list[Blend]] | None]:
    """Per (q_before, q_via, q_after) of `triples`, (pzone_tcp in m, Blends to time it with,
    the widest first) of the largest of ZONES whose corner at q_via, between the straight
    joint edges from q_before and to q_after, is certified free (module doc), or None. A
    smaller zone's parallelogram lies inside a larger one's (E and X move towards V along
    the same edges): every zone under a certified one is certified with it, and each gives
    a Blend. All corners' parallelograms of one zone are checked together, largest first."""
    if not len(triples):
        return []
    W = np.asarray(triples, dtype=float)  # (C, 3, 6)
    before, via, after = W[:, 0], W[:, 1], W[:, 2]
    reach = REACH * np.array([radius for _, radius in ZONES])
    s_in = _zone_starts(scene, sweep, before, via, reach)  # (Z, C) along before -> via
    s_out = 1.0 - _zone_starts(scene, sweep, after, via, reach)  # along via -> after
    e = before[None] + s_in[..., None] * (via - before)[None] - via[None]  # (Z, C, 6)
    x = s_out[..., None] * (after - via)[None]
    free = np.zeros(s_in.shape, bool)
    left = np.arange(len(W))  # the largest zone first; a smaller one only where none is free
    for z in range(len(ZONES)):
        free[z, left] = parallelograms_free(scene, sweep, via[left], e[z, left], x[z, left])
        left = left[~free[z, left]]
    out = []
    for c in range(len(W)):
        if not free[:, c].any():
            out.append(None)
            continue
        z = int(np.argmax(free[:, c]))
        out.append((ZONES[z][0], [Blend(float(s_in[k, c]), float(s_out[k, c]),
                                        np.abs(e[k, c]) + np.abs(x[k, c]))
                                  for k in range(z, len(ZONES))]))
    return out


def _zone_starts(scene: Scene, sweep: Sweep, q_far: np.ndarray, q_via: np.ndarray,
                 reach: np.ndarray) -> np.ndarray:
    """(R, C) per reach and edge q_far[c] -> q_via[c], the fraction s of the edge before which
    the TCP is provably farther than the reach from q_via's TCP (the edge's first sample
    within the reach plus its sweep to the next sample: no point between two samples is
    farther than that from either). Coarse samples first, then fine ones from there on."""
    cell, n = scene.cell, len(q_via)
    p_via = kin.fk_tcp(cell.arm, q_via, cell.tool.X_FT)[:, :3, 3]
    sweep_len = sweep.bound(q_via - q_far)  # (C,) no point moves farther along an edge
    lo, hi = np.zeros((len(reach), n)), np.ones((len(reach), n))
    for samples in (COARSE_SAMPLES, FINE_SAMPLES):
        s = lo[..., None] + (hi - lo)[..., None] * np.linspace(0.0, 1.0, samples + 1)  # (R, C, S)
        Q = q_far[None, :, None] + s[..., None] * (q_via - q_far)[None, :, None]
        p = kin.fk_tcp(cell.arm, Q.reshape(-1, 6), cell.tool.X_FT)[:, :3, 3].reshape(*s.shape, 3)
        step = (sweep_len[None] * (hi - lo) / samples)[..., None]  # (R, C, 1)
        near = np.linalg.norm(p - p_via[None, :, None], axis=3) <= reach[:, None, None] + step
        lo = np.take_along_axis(s, np.argmax(near, axis=2)[..., None], axis=2)[..., 0]
    return lo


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
    """(Z,) whether every configuration q_via[z] + a e[z] + b x[z], a, b in [0, 1], is free
    (module doc); all parallelograms' squares of one size in one batch, the cheap bound for
    all but the smallest squares."""
    q_via = np.broadcast_to(q_via, e.shape)
    span = np.abs(e) + np.abs(x)  # (Z, 6)
    # (parallelogram, a, b) of 2 x 2 squares each to begin with: one square rarely proves
    # a corner, and each batch costs about a millisecond however small
    cells = np.array([[z, a, b] for z in range(len(e))
                      for a in (0.25, 0.75) for b in (0.25, 0.75)]).reshape(-1, 3)
    free, half = np.ones(len(e), bool), 0.25
    for level in range(1, DEPTH + 1):
        z = cells[:, 0].astype(int)
        Q = q_via[z] + cells[:, 1:2] * e[z] + cells[:, 2:3] * x[z]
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


def blends_free(scene: Scene, sweep: Sweep, items) -> list[bool]:
    """Per (chain, k) of `items`, whether the chain's blend around via point k is free
    (module doc): cut into pieces whose joints move at most BLEND_STEP of sweep at the
    blend's speed limit, checked at their centres, and those the cheap bound leaves cut in
    four and checked again; all blends' pieces in one batch."""
    if not items:
        return []
    t, owner, dt, speed = [], [], [], []
    for n, (chain, k) in enumerate(items):
        t0, t1 = next((a, b) for a, b, kind, via in chain.pieces
                      if kind == "corner" and via == k)
        v = np.maximum(chain.limits[k - 1].max_velocity, chain.limits[k].max_velocity)
        m = max(int(np.ceil((t1 - t0) * float(sweep.bound(v)) / BLEND_STEP)), 1)
        t.append(t0 + (np.arange(m) + 0.5) * (t1 - t0) / m)  # piece centres
        owner.append(np.full(m, n))
        dt.append(np.full(m, (t1 - t0) / m))
        speed.append(np.tile(v, (m, 1)))
    t, owner, dt, speed = (np.concatenate(a) for a in (t, owner, dt, speed))
    ok = np.ones(len(items), bool)
    for refine in (False, True):
        # (owner stays sorted, so the samples come out blend by blend as t lists them)
        q = np.concatenate([items[n][0].eval(t[owner == n])[0] for n in np.unique(owner)])
        free = _free(scene, sweep, q, speed * dt[:, None] / 2, refine)
        if refine or free.all():
            ok[owner[~free]] = False
            return ok.tolist()
        keep = ~free
        dt = np.repeat(dt[keep] / 4, 4)
        t = (t[keep, None] + dt.reshape(-1, 4) * np.array([-1.5, -0.5, 0.5, 1.5])).ravel()
        owner, speed = np.repeat(owner[keep], 4), np.repeat(speed[keep], 4, axis=0)
    return ok.tolist()
