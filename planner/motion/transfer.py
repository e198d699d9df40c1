"""Transfers: collision-free, jerk-limited joint moves between strokes, cups and sponge.

Strategy, cheapest first; each candidate is a chain of straight joint-space edges, kept
only if every edge passes `planner.motion.sweep.check_edge` (no contact allowed):

1. direct: one phase-synchronised Ruckig move, straight in joint space;
2. lift-over: raise the TCP vertically (same orientation, same arm configuration) to a
   height clear of the canvas (travel_height), the cups and sponge (cup_clearance above
   their rims; the TCP is the bristle tip, so the whole brush is then above them), then of
   each taller obstacle in turn (travel_height above its top); move across, descend. At
   each height, raising only the lower end (one stop fewer) is tried first;
3. rrt: RRT-Connect with shortcutting (`planner.motion.rrt`).

A direct move whose brush tip would cut through an obstacle's bounding box (a trip
between a cup and the canvas, which stands higher) is tried after the lift-over instead.
Edge verdicts are remembered per scene, so the lift out of a cup and the descent into it,
the same on every trip to that cup, are validated once. On a 60-stroke portrait the two cut
the clearance queries from 15,950 to 9,250 with the same cycle time.

Contact at the ends. A transfer runs under `none`: nothing may touch anything. When the
start (goal) collides with no contact allowed but is free under `contact_start` (`contact_goal`),
the brush is in the paint, water, sponge or on the canvas there: the plan first lifts it
out along its own axis (the smallest of EXIT_HEIGHTS whose IK, same configuration, is free
with no contact), and that exit edge alone is checked under the end's contact, densely,
with the rule that once the brush is out it stays out. So every transfer is `none` apart
from those short, axial exit and entry moves (`Transfer.contacts` gives the spans).

Timing: Ruckig segments (`planner.motion.ruckig_move`), rest to rest, the joint speeds
lowered per edge so that the TCP stays under the cell's travel_speed (approach_speed on the
exit and entry moves, which touch paint, water, sponge or canvas). A via point of the core
path flies by with the largest zone whose corner is certified free
(`planner.motion.corners`), and the timing blends through it where its blend keeps the
limits and is certified free too (else it stops there: slower than the controller, never
faster); the ends of the exit and entry moves stay `fine`. Before a Transfer is returned
its timed trajectory is sampled (SAMPLE_RATE and every piece's start) and checked to lie on
the validated edges (in a corner: in its certified box), to start and end exactly at
q_start and q_goal, and to keep the joint speed, acceleration and jerk limits and the TCP
speed cap.
"""

from __future__ import annotations

import time
import weakref
from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np

from cell import kinematics as kin
from cell.confdata import confdata
from cell.contact import NO_CONTACT, Contact
from cell.layout import Cell
from cell.scene import Scene
from cell.scene_geometry import EnvKind
from common.errors import UserError
from planner.motion.program import Target
from planner.motion.rrt import RRTFailure, RRTOptions, plan_rrt
from planner.motion.corners import blends_free, corners
from planner.motion.ruckig_move import MoveChain, MoveLimits, move_chain, rest_to_rest_moves
from planner.motion.sweep import MAX_STEP, Sweep, check_edge, pair_text, sweep_of

METHODS = ("direct", "lift-over", "rrt")
EXIT_HEIGHTS = (0.005, 0.01, 0.02, 0.03, 0.045, 0.06, 0.08, 0.1, 0.15)  # m along the brush
SAMPLE_RATE = 250.0  # Hz, validation of the timed trajectory
CAP_OVERSAMPLING, CAP_MARGIN = 4, 1.0 - 1e-4  # a blend's TCP speed check (`_under_cap`)
_TCP_RATE_SAMPLES = 64  # FK samples per edge to bound the TCP speed
_TCP_MARGIN = 0.98  # timing aims this far under the TCP speed cap (its FK bound is sampled)
_ON_EDGE_TOL = 1e-9  # rad
_STILL = 1e-9  # rad: a joint an edge moves by less than this is still (IK rounding)
_TIP_SAMPLES = 33  # brush-tip positions along a direct edge when ordering the candidates
#: how far around an obstacle's box the tip counts as passing through it (x, y: about the
#: brush's half width, which grazes the canvas edge first; z: the bristles' padding)
_TIP_MARGIN = np.array([0.01, 0.01, 0.002])
EDGE_MEMO = 2048  # edges whose verdict is remembered per scene


@dataclass(frozen=True)
class Transfer:
    """A validated transfer: the timed joint motion and its robot-program targets.

    targets: one per waypoint after the start, `MoveAbsJ` to it, `fine` or with its
    certified zone (module doc), with joint_speed_fraction = the segment's peak joint speed
    over the arm's speed limit (the largest over the joints: what reproduces the cruise
    speed) and speed = its peak TCP speed (m/s). contacts: (t0, t1, contact) spans
    covering the motion, `none` except for exit and entry moves. ratios: largest sampled
    value over its limit.
    """

    trajectory: MoveChain  # a JointTrajectory (Ruckig segments, blended at fly-by points)
    waypoints: np.ndarray  # (K, 6), q_start .. q_goal
    method: str  # one of METHODS
    targets: tuple[Target, ...]
    contacts: tuple[tuple[float, float, Contact], ...]
    ratios: dict  # velocity, acceleration, jerk (vs `limits`), tcp_speed (vs the cap)
    notes: tuple[str, ...] = field(default_factory=tuple)  # why cheaper methods failed
    checks: int = 0  # clearance queries spent
    plan_time: float = 0.0  # s, planning + validation

    @property
    def duration(self) -> float:
        return self.trajectory.duration


class TransferError(UserError, RuntimeError):
    """No valid transfer; the message lists what each method ran into."""


def plan_transfer(scene: Scene, q_start: np.ndarray, q_goal: np.ndarray, *,
                  contact_start: Contact = NO_CONTACT, contact_goal: Contact = NO_CONTACT,
                  limits: MoveLimits | None = None, rrt: RRTOptions = RRTOptions(),
                  max_step: float = MAX_STEP) -> Transfer:
    """The first valid transfer of METHODS from q_start to q_goal (see the module doc).

    `limits` default to the arm's (MoveLimits.for_arm); `max_step` is the sweep between
    collision checks where gaps are small (planner.motion.sweep). Raises TransferError.
    """
    return plan_transfers(scene, [(q_start, q_goal)], contact_start=contact_start,
                          contact_goal=contact_goal, limits=limits, rrt=rrt,
                          max_step=max_step)[0]


@dataclass
class _Route:
    """A transfer's validated path before its timing: waypoints, and each edge's speed cap
    and joint limits; whether it starts with an exit move and ends with an entry move."""

    waypoints: np.ndarray
    method: str
    notes: list
    checks: int
    speeds: np.ndarray
    edge_limits: list
    exits: bool
    enters: bool
    seconds: float  # spent planning it

    def via_points(self) -> list[int]:
        """The waypoints that may fly by: all but the ends and the exit and entry moves'."""
        last = len(self.waypoints) - 2
        return [k for k in range(1, last + 1)
                if not (k == 1 and self.exits) and not (k == last and self.enters)]


def plan_transfers(scene: Scene, pairs, *, contact_start: Contact = NO_CONTACT,
                   contact_goal: Contact = NO_CONTACT, limits: MoveLimits | None = None,
                   rrt: RRTOptions = RRTOptions(), max_step: float = MAX_STEP) -> list[Transfer]:
    """`plan_transfer` of each (q_start, q_goal) of `pairs`, the same transfers; the corners
    of all their via points are certified together (`planner.motion.corners`: a batch of
    the clearance bound costs about a millisecond however small)."""
    cell, sweep = scene.cell, sweep_of(scene)
    for contact in (contact_start, contact_goal):
        scene.allowed_body(contact)  # raises ValueError naming the valid sets
    limits = limits or MoveLimits.for_arm(cell.arm)
    routes = [_route(scene, sweep, q_start, q_goal, contact_start, contact_goal, limits, rrt,
                     max_step) for q_start, q_goal in pairs]
    t0 = time.perf_counter()
    vias = [(r, k) for r in routes for k in r.via_points()]
    zoned = dict(zip(((id(r), k) for r, k in vias), corners(
        scene, sweep, [r.waypoints[k - 1:k + 2] for r, k in vias])))
    timed = _timed(scene, sweep, routes, zoned, limits)
    shared = (time.perf_counter() - t0) / max(len(routes), 1)
    out = []
    for r, (chain, ratios, peaks, zones) in zip(routes, timed):
        w = r.waypoints
        X_BT = kin.fk_tcp(cell.arm, w[1:], cell.tool.X_FT)
        targets = tuple(Target(X_BT=X, q=q.copy(), move="AbsJ", speed=float(tcp), zone=zone,
                               joint_speed_fraction=float(fraction), in_canvas_frame=False)
                        for X, q, (fraction, tcp), zone in zip(X_BT, w[1:], peaks, zones))
        t_a = float(chain.starts[1]) if r.exits else 0.0
        t_b = float(chain.starts[-2]) if r.enters else chain.duration
        contacts = (((0.0, t_a, contact_start),) * r.exits + ((t_a, t_b, NO_CONTACT),)
                    + ((t_b, chain.duration, contact_goal),) * r.enters)
        out.append(Transfer(chain, w, r.method, targets, contacts, ratios, tuple(r.notes),
                            r.checks, r.seconds + shared))
    return out


def _route(scene: Scene, sweep: Sweep, q_start, q_goal, contact_start: Contact,
           contact_goal: Contact, limits: MoveLimits, rrt: RRTOptions,
           max_step: float) -> _Route:
    """The validated path of one transfer (module doc), with its edges' caps and limits."""
    t0 = time.perf_counter()
    cell = scene.cell
    q_start, q_goal = _config(cell, q_start, "q_start"), _config(cell, q_goal, "q_goal")
    q_exit = _end_move(scene, sweep, q_start, contact_start, "start", max_step)
    q_entry = _end_move(scene, sweep, q_goal, contact_goal, "goal", max_step)
    core, method, notes, checks = _core_path(
        scene, sweep, q_start if q_exit is None else q_exit,
        q_goal if q_entry is None else q_entry, rrt, max_step)
    waypoints = np.array([q_start] * (q_exit is not None) + list(core)
                         + [q_goal] * (q_entry is not None))
    speeds = np.full(len(waypoints) - 1, cell.motion.travel_speed)
    speeds[[0] * (q_exit is not None) + [-1] * (q_entry is not None)] = cell.motion.approach_speed
    edge_limits = [_edge_limits(cell, limits, a, b, v)
                   for a, b, v in zip(waypoints[:-1], waypoints[1:], speeds)]
    return _Route(waypoints, method, notes, checks, speeds, edge_limits, q_exit is not None,
                  q_entry is not None, time.perf_counter() - t0)


def _core_path(scene: Scene, sweep: Sweep, q_a: np.ndarray, q_b: np.ndarray,
               rrt: RRTOptions, max_step: float):
    """The first valid path of METHODS between free ends: (path, method, notes, queries).
    A direct move whose brush tip would pass through an obstacle's bounding box (a trip
    between the cups and the canvas, which stands higher) is tried after the lift-over
    instead of before it: validating it to where it is blocked is the costly part."""
    notes: list[str] = []
    direct = [("direct", np.array([q_a, q_b]))]
    crossed = _tip_crosses_box(scene, sweep, q_a, q_b)
    checks = 0
    if crossed is None:
        core, checks = _first_free(scene, sweep, direct, notes, max_step)
        if core is not None:
            return core, "direct", notes, checks
    else:
        notes.append(f"direct: tried after the lift-over, its brush tip would pass through "
                     f"the bounding box of {crossed}")
    for end, q in (("start", q_a), ("goal", q_b)):  # no fallback can help these
        hits = scene.colliding_pairs(q)
        if hits:
            raise TransferError(f"the {end} configuration collides: {pair_text(hits)}")
    core, more = _first_free(scene, sweep, _lift_over(scene, q_a, q_b, notes), notes, max_step)
    checks += more
    if core is not None:
        return core, "lift-over", notes, checks
    if crossed is not None:
        core, more = _first_free(scene, sweep, direct, notes, max_step)
        checks += more
        if core is not None:
            return core, "direct", notes, checks
    try:
        found = plan_rrt(scene, q_a, q_b, NO_CONTACT, rrt)
    except RRTFailure as exc:
        notes.append(str(exc))
        raise TransferError("no transfer found: " + "; ".join(notes)) from None
    core, more = _first_free(scene, sweep, [("rrt", found.waypoints)], notes, max_step)
    if core is None:
        raise RuntimeError("RRT returned a path that fails validation: " + notes[-1])
    return core, "rrt", notes, checks + found.checks + more


def _tip_crosses_box(scene: Scene, sweep: Sweep, q_a: np.ndarray, q_b: np.ndarray) -> str | None:
    """The first environment body whose bounding box the brush tip enters on the straight
    edge q_a -> q_b (sampled), or None. Only orders the candidates: every one is validated."""
    s = np.linspace(0.0, 1.0, _TIP_SAMPLES)[:, None]
    p = kin.fk_tcp(scene.cell.arm, q_a + s * (q_b - q_a), scene.cell.tool.X_FT)[:, :3, 3]
    for name, box in sweep.boxes.items():
        if np.any(np.all((p > box[:3] - _TIP_MARGIN) & (p < box[3:] + _TIP_MARGIN), axis=1)):
            return name
    return None


def _config(cell: Cell, q, name: str) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    if q.shape != (6,) or not np.all(np.isfinite(q)):
        raise ValueError(f"{name} must be 6 finite joint angles (rad), got {q!r}")
    outside = ~cell.arm.within_limits(q, tol=1e-9)
    if outside.any():
        k = int(np.argmax(outside))
        raise ValueError(f"{name}: joint {k + 1} at {np.degrees(q[k]):.2f} deg is outside its "
                         f"limits [{np.degrees(cell.arm.lower[k]):.0f}, "
                         f"{np.degrees(cell.arm.upper[k]):.0f}] deg")
    return q


def _same_branch(cell: Cell, X_BT: np.ndarray, q_ref: np.ndarray,
                 sweep: Sweep) -> np.ndarray | None:
    """IK of X_BT in q_ref's arm configuration (cfx), nearest to q_ref; None if none."""
    ik = kin.solve_ik_tcp(cell.arm, X_BT, cell.tool.X_FT, q_hint=q_ref)
    q = ik.q[0]
    finite = np.all(np.isfinite(q), axis=1)
    inside = finite & ~ik.limit_violation[0].any(axis=1) & (ik.reason[0] != kin.UNUSED)
    cfx = confdata(cell.arm, np.where(finite[:, None], q, 0.0))[:, 3]
    ok = inside & (cfx == confdata(cell.arm, q_ref)[3])
    if not ok.any():
        return None
    return q[np.argmin(np.where(ok, sweep.bound(q - q_ref), np.inf))]


def _end_move(scene: Scene, sweep: Sweep, q: np.ndarray, contact: Contact, name: str,
              max_step: float) -> np.ndarray | None:
    """The configuration the brush is lifted to, along its axis, to leave contact at an end
    (None when the end is already free under `none`)."""
    if contact == NO_CONTACT or scene.is_free(q):
        return None  # an end colliding under none is reported by _core_path
    hits = scene.colliding_pairs(q, contact)
    if hits:
        raise TransferError(f"the {name} configuration collides even with contact "
                            f"{contact} allowed: {pair_text(hits)}")
    X = kin.fk_tcp(scene.cell.arm, q, scene.cell.tool.X_FT)
    for h in EXIT_HEIGHTS:
        X_h = X.copy()
        X_h[:3, 3] -= h * X[:3, 2]  # tool z points out of the brush
        q_h = _same_branch(scene.cell, X_h, q, sweep)
        if q_h is None:
            continue
        Q = sweep.samples(q, q_h, max_step)
        if not scene.free_mask(Q, contact).all():
            continue
        out = scene.free_mask(Q)
        if out[-1] and np.all(np.diff(out.astype(int)) >= 0):  # once out, it stays out
            return q_h
    raise TransferError(f"cannot lift the brush out of contact ({contact}) at the {name}: "
                        f"no lift along its axis up to {EXIT_HEIGHTS[-1] * 1e3:.0f} mm is "
                        "free (same arm configuration)")


def _first_free(scene: Scene, sweep: Sweep, candidates, notes: list[str], max_step: float):
    """The first candidate path (label, (K, 6)) whose every edge is free under `none`, or
    None; and the clearance queries spent. Blocked candidates are described in `notes`."""
    checks = 0
    for label, path in candidates:
        for k, (a, b) in enumerate(zip(path[:-1], path[1:])):
            e, spent = _checked_edge(scene, sweep, a, b, max_step)
            checks += spent
            if not e.free:
                notes.append(f"{label}: edge {k + 1} of {len(path) - 1} {e.describe()}")
                break
        else:
            return np.asarray(path), checks
    return None, checks


_EDGE_MEMO: "weakref.WeakKeyDictionary[Scene, OrderedDict]" = weakref.WeakKeyDictionary()


def _checked_edge(scene: Scene, sweep: Sweep, a: np.ndarray, b: np.ndarray, max_step: float):
    """`check_edge` under `none`, remembered per scene for the last EDGE_MEMO edges (the
    lift out of a cup and the descent into it recur on every trip to that cup): the
    verdict and the queries spent now (0 when remembered)."""
    memo = _EDGE_MEMO.setdefault(scene, OrderedDict())
    key = (a.tobytes(), b.tobytes(), max_step)
    if key in memo:
        memo.move_to_end(key)
        return memo[key], 0
    e = check_edge(scene, sweep, a, b, NO_CONTACT, max_step)
    memo[key] = e
    if len(memo) > EDGE_MEMO:
        memo.popitem(last=False)
    return e, e.checks


def _lift_heights(scene: Scene, z_a: float, z_b: float) -> list[float]:
    """TCP heights to try, lowest first: over the canvas, cups and sponge, then over each
    taller obstacle."""
    m = scene.cell.motion
    base, over = [z_a, z_b], []
    for name, top in sweep_of(scene).tops.items():
        kind = scene.bodies.objects[name].kind
        if kind is EnvKind.OBSTACLE:
            over.append(top + m.travel_height)
        else:
            station = kind in (EnvKind.CUP, EnvKind.SPONGE)
            base.append(top + (m.cup_clearance if station else m.travel_height))
    z0 = max(base)
    return [z0] + sorted(z for z in set(over) if z > z0)


def _lift_over(scene: Scene, q_a: np.ndarray, q_b: np.ndarray, notes: list[str]):
    """Candidate lift-over paths (label, (K, 6)), lowest height first."""
    cell, sweep = scene.cell, sweep_of(scene)
    X = kin.fk_tcp(cell.arm, np.array([q_a, q_b]), cell.tool.X_FT)
    for z in _lift_heights(scene, X[0, 2, 3], X[1, 2, 3]):
        label = f"lift-over at z = {z * 1e3:.0f} mm"
        ups = []
        for name, q, X_end in (("start", q_a, X[0]), ("goal", q_b, X[1])):
            if X_end[2, 3] >= z - 1e-9:
                continue  # already this high
            X_up = X_end.copy()
            X_up[2, 3] = z
            q_up = _same_branch(cell, X_up, q, sweep)
            if q_up is None:
                notes.append(f"{label}: no IK for the raised {name} in its arm configuration")
                break
            ups.append(q_up)
        else:
            if len(ups) == 2:  # first raise only the lower end: one stop fewer
                low = int(X[1, 2, 3] < X[0, 2, 3])
                yield (f"{label}, {('start', 'goal')[low]} only",
                       np.array([q_a, ups[low], q_b]))
            if ups:
                yield label, np.array([q_a, *ups, q_b])


def _edge_limits(cell: Cell, limits: MoveLimits, q0: np.ndarray, q1: np.ndarray,
                 speed: float) -> MoveLimits:
    """Joint speed limits for edge q0 -> q1 that keep the TCP under `speed` (m/s)."""
    dq = q1 - q0
    s = np.linspace(0.0, 1.0, _TCP_RATE_SAMPLES + 1)[:, None]
    p = kin.fk_tcp(cell.arm, q0 + s * dq, cell.tool.X_FT)[:, :3, 3]
    rate = np.linalg.norm(np.diff(p, axis=0), axis=1).max() * _TCP_RATE_SAMPLES  # m per edge
    if rate <= 0.0:
        return limits
    sdot = _TCP_MARGIN * speed / rate
    capped = np.where(np.abs(dq) > _STILL, np.minimum(limits.max_velocity, sdot * np.abs(dq)),
                      limits.max_velocity)
    return limits.with_velocity(np.maximum(capped, 1e-9))


def _timed(scene: Scene, sweep: Sweep, routes: list[_Route], zoned: dict,
           limits: MoveLimits) -> list:
    """Per route, (chain, ratios, peaks, zone per waypoint after the start or None) of its
    validated timing. A via point flies by with the largest zone its corner certifies
    (`zoned`: (id(route), k) -> (zone, Blends, widest first) or None). The timing blends
    through it with the widest Blend that `move_chain` keeps, that stays under the TCP
    speed cap and that is certified free itself (`corners.blends_free`, all routes' blends
    in one batch a round); where none does, it stops there, slower than the controller's
    corner, never faster."""
    options = [[(zoned.get((id(r), k)) or (None, []))[1] for k in range(1, len(r.waypoints) - 1)]
               for r in routes]
    picks = [[0] * len(o) for o in options]
    segments = [rest_to_rest_moves(r.waypoints, r.edge_limits) for r in routes]
    chains: list = [None] * len(routes)
    proven = set()  # (route, via point, pick) whose blend was found free
    todo = range(len(routes))
    while todo:
        asked, again = [], set()
        for i in todo:
            r = routes[i]
            chosen = [o[p] if p < len(o) else None for o, p in zip(options[i], picks[i])]
            chains[i] = move_chain(r.waypoints, r.edge_limits, chosen, segments[i])
            for k, (c, b) in enumerate(zip(chosen, chains[i].blends), 1):
                if c is None or (i, k, picks[i][k - 1]) in proven:
                    continue
                if b is None or not _under_cap(scene.cell, chains[i], k, r.speeds):
                    picks[i][k - 1] += 1  # the next narrower blend, or a stop
                    again.add(i)
                else:
                    asked.append((i, k))
        for (i, k), ok in zip(asked, blends_free(scene, sweep, [(chains[i], k)
                                                                for i, k in asked])):
            if ok:
                proven.add((i, k, picks[i][k - 1]))
            else:
                picks[i][k - 1] += 1
                again.add(i)
        todo = sorted(again)
    out = []
    for r, chain in zip(routes, chains):
        ratios, peaks = _validate(scene.cell, chain, limits, r.speeds)
        zones = [(zoned.get((id(r), k)) or (None,))[0] for k in range(1, len(r.waypoints) - 1)]
        out.append((chain, ratios, peaks, zones + [None]))
    return out


def _under_cap(cell: Cell, chain: MoveChain, k: int, speeds: np.ndarray) -> bool:
    """Whether the chain's blend around via point k keeps the TCP under both edges' speed
    caps: sampled CAP_OVERSAMPLING times as often as `_validate` does and held under the cap
    by CAP_MARGIN, since the blend moves in time when another via point's changes, and
    `_validate`'s samples fall elsewhere on it."""
    t0, t1 = next((a, b) for a, b, kind, via in chain.pieces if kind == "corner" and via == k)
    q, qd, _ = chain.eval(np.append(np.arange(t0, t1, 1.0 / (CAP_OVERSAMPLING * SAMPLE_RATE)),
                                    t1))
    return bool(_tcp_speed(cell, q, qd).max() <= min(speeds[k - 1], speeds[k]) * CAP_MARGIN)


def _tcp_speed(cell: Cell, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """(N,) TCP speed (m/s) at configurations q moving at qd, by a forward difference."""
    eps = 1e-6
    p = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3]
    return np.linalg.norm(kin.fk_tcp(cell.arm, q + eps * qd, cell.tool.X_FT)[:, :3, 3] - p,
                          axis=1) / eps


def _validate(cell: Cell, chain: MoveChain, limits: MoveLimits, speeds: np.ndarray):
    """Check the timed trajectory (module doc; a corner's samples must lie in its Blend's
    box instead of on an edge). Returns the largest ratios to each limit and per segment
    (peak joint speed / arm speed limit, peak TCP speed m/s, both over the edge and the
    corner at its end)."""
    T, w = chain.duration, chain.waypoints
    t0 = np.array([p[0] for p in chain.pieces] or [0.0])
    t = np.unique(np.concatenate([np.arange(0.0, T, 1.0 / SAMPLE_RATE), t0, [T]]))
    q, qd, qdd = chain.eval(t)
    if not (np.array_equal(q[0], w[0]) and np.array_equal(q[-1], w[-1])):
        raise RuntimeError("transfer trajectory does not start and end exactly at its ends")
    piece = np.clip(np.searchsorted(t0, t, side="right") - 1, 0, len(t0) - 1)
    kinds = np.array([p[2] == "corner" for p in chain.pieces] or [False])
    index = np.array([p[3] for p in chain.pieces] or [0])
    in_corner, k = kinds[piece], index[piece]
    seg = np.where(in_corner, k - 1, k)  # a corner counts with the edge into it
    if len(w) > 1:
        d = w[seg + 1] - w[seg]
        norm2 = np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
        sigma = np.einsum("ij,ij->i", q - w[seg], d) / norm2
        off = np.linalg.norm(q - w[seg] - sigma[:, None] * d, axis=1)
        back = (np.diff(sigma) < -1e-12) & (piece[1:] == piece[:-1])
        on = ~in_corner
        if (off[on].max(initial=0.0) > _ON_EDGE_TOL or sigma[on].min(initial=0.0) < -1e-9
                or sigma[on].max(initial=1.0) > 1 + 1e-9 or back[on[1:]].any()):
            raise RuntimeError(f"transfer trajectory leaves its validated edges "
                               f"(by up to {off[on].max(initial=0.0):.2e} rad)")
        c = np.flatnonzero(in_corner)
        if len(c):
            half = np.array([np.zeros(6) if b is None else b.half for b in chain.blends])
            out = np.any(np.abs(q[c] - w[k[c]]) > half[k[c] - 1] + _ON_EDGE_TOL, axis=1)
            if out.any():
                raise RuntimeError(f"transfer trajectory leaves the certified corner at via "
                                   f"point {k[c][np.argmax(out)]}")
    dt = np.diff(t)
    inner = (piece[1:] == piece[:-1]) & (dt > 0)
    jerk = np.abs(np.diff(qdd, axis=0)[inner] / dt[inner, None]) if inner.any() else np.zeros(6)
    tcp = _tcp_speed(cell, q, qd)
    cap = speeds[seg] if len(speeds) else np.ones(len(t))
    if len(speeds):  # a corner: under both edges' caps
        cap = np.where(in_corner, np.minimum(cap, speeds[np.minimum(seg + 1, len(speeds) - 1)]),
                       cap)
    ratios = {"velocity": float((np.abs(qd) / limits.max_velocity).max()),
              "acceleration": float((np.abs(qdd) / limits.max_acceleration).max()),
              "jerk": float((jerk / limits.max_jerk).max()),
              "tcp_speed": float((tcp / cap).max())}
    if max(ratios.values()) > 1.0 + 1e-6:
        raise RuntimeError(f"transfer timing exceeds a limit: {ratios}")
    peaks = [((np.abs(qd[seg == x]) / cell.arm.max_velocity).max(initial=0.0),
              tcp[seg == x].max(initial=0.0)) for x in range(len(w) - 1)]
    return ratios, peaks
