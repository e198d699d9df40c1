"""The moves of replayed RAPID runs, checked through the cell model (see `verify`).

Each distinct target is resolved once (batched IK) and each distinct move (same start
configuration, same instruction and target, same contact) is checked once, however many
runs or calls execute it: a restart shares everything but its first few moves with the
fresh run. Collision queries are batched per contact.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell import kinematics as kin
from cell.confdata import confdata
from cell.contact import CANVAS, NO_CONTACT, Contact
from cell.layout import Cell
from postprocess.rapid import data as rd
from postprocess.verify import paths as vp
from postprocess.rapid.interp import MoveEvent
from postprocess.rapid.symbols import RoutineRules
from postprocess.rapid.cycle_time import move_times
from postprocess.verify.sweep import Sweeper

#: mm: the largest zone a path's own blends may have where it bends (`_bent_zones`)
BLEND = 1.0
#: rad: a turn of the path or the tool below this counts as straight (robtargets are written
#: to 1 um, which turns a 1 mm move by up to 1e-3 rad)
BENT_ANGLE = 3e-3
#: Moves the controller interpolates in joint space: straight between their configurations
JOINT_MOVES = ("MoveJ", "MoveAbsJ")
#: A corner between joint moves is checked this many times as far out as its zone reaches,
#: with the TCP's distance sampled at this many points of each move, twice (`_out_of_reach`)
CORNER_REACH, CORNER_SAMPLES = 2.0, 40
#: Parts the moves and the robtargets are cut into where a helper takes some of them
#: (`_check_edges`, `_resolve`)
EDGE_PARTS = 16


@dataclass(frozen=True)
class VerifiedMove:
    """One move of the fresh run, as read back: the pose and configuration the robot gets."""

    instr: str
    file: str
    line: int
    routine: str
    contact: Contact
    X_BT: np.ndarray | None  # TCP pose in the base frame (robtargets as written, float32)
    q: np.ndarray | None  # the configuration its confdata selects (None: unreachable)
    cf: np.ndarray | None
    v_tcp: float  # mm/s
    zone: float | None  # mm; None = fine
    seconds: float = 0.0  # its predicted duration (`rapid.cycle_time.move_time`)


@dataclass
class _Target:
    X_BT: np.ndarray | None
    cf: np.ndarray | None
    q: np.ndarray | None = None
    problem: str | None = None


@dataclass
class _Edge:
    q0: np.ndarray
    q1: np.ndarray
    linear: bool
    contact: Contact
    problem: str | None = None
    q_path: np.ndarray | None = None  # samples after q0, the end included
    p_path: np.ndarray | None = None


class _Frames:
    """tooldata and wobjdata values, converted and checked against the cell once each."""

    def __init__(self, cell: Cell):
        self.cell = cell
        self._seen: dict = {}

    def get(self, value, kind: str):
        key = (kind, value)
        if key not in self._seen:
            try:
                if kind == "tool":
                    tool = rd.as_tooldata(value)
                    self._seen[key] = (tool.X_FT, self._tool_problem(tool))
                else:
                    X = rd.as_wobjdata(value)
                    self._seen[key] = (X, self._wobj_problem(X))
            except rd.RapidDataError as exc:
                self._seen[key] = (None, str(exc))
        return self._seen[key]

    def _tool_problem(self, tool: rd.ToolData) -> str | None:
        t = self.cell.tool
        dp, da = kin.pose_error(tool.X_FT, t.X_FT)
        if dp > rd.POSE_TOL or da > rd.ANGLE_TOL:
            return (f"tooldata TCP is {dp * 1e3:.3f} mm / {np.degrees(da):.4f} deg away from "
                    f"the cell's tool {t.name!r}")
        if abs(tool.mass - t.mass) > 1e-3 or np.abs(tool.cog - t.cog).max() > 1e-5:
            return f"tooldata load differs from the cell's tool {t.name!r} ({t.mass:g} kg)"
        return None

    def _wobj_problem(self, X_WU: np.ndarray) -> str | None:
        for X in (np.eye(4), self.cell.X_WB @ self.cell.canvas.X_BC):
            dp, da = kin.pose_error(X_WU, X)
            if dp <= rd.POSE_TOL and da <= rd.ANGLE_TOL:
                return None
        return "its work object is neither wobj0 nor the cell's canvas frame"


def _key(ev: MoveEvent):
    return (ev.instr == "MoveAbsJ", ev.target, ev.wobj)


def _resolve(cell: Cell, events: list[MoveEvent], issues, frames: _Frames,
             helper=None) -> dict:
    """key -> _Target for every distinct target of the events; with a helper
    (`_check_edges`), the robtargets' IK is shared with it."""
    X_BW = np.linalg.inv(cell.X_WB)
    out, rob, joint, written = {}, [], [], []
    firsts = {}  # the robtargets, converted in one batch
    for ev in events:
        if ev.instr != "MoveAbsJ":
            firsts.setdefault(_key(ev), ev.target)
    converted = dict(zip(firsts, rd.robtargets(list(firsts.values()))))
    for ev in events:
        _, problem = frames.get(ev.tool, "tool")
        if problem:
            issues.add(ev.file, ev.line, f"{ev.instr}: {problem}")
        key = _key(ev)
        if key in out:
            continue
        try:
            if ev.instr == "MoveAbsJ":
                q = rd.as_jointtarget(ev.target)
                res = vp.resolve_joints(cell, q)
                out[key] = _Target(None, None, res.q, res.problem)
                joint.append((key, q))
                continue
            rt = converted[key]
            if isinstance(rt, rd.RapidDataError):
                raise rt
            X_WU, problem = frames.get(ev.wobj, "wobj")
        except rd.RapidDataError as exc:
            out[key] = _Target(None, None, None, str(exc))
            continue
        if problem:
            issues.add(ev.file, ev.line, f"{ev.instr}: {problem}")
        out[key] = _Target(None, rt.cf, None,
                           "its work object is not valid" if X_WU is None else None)
        if X_WU is not None:
            rob.append(key)
            written.append((rt, X_BW @ X_WU))
    if written:  # the robtargets' poses in the base frame, in one batch
        X_U = rd.poses(np.array([rt.p for rt, _ in written]),
                       np.array([rt.quat for rt, _ in written]))
        for k, (_, X_BU), X in zip(rob, written, X_U):
            out[k].X_BT = X_BU @ X
    if joint:  # a jointtarget's pose and confdata: what the robot gets there
        Q = np.array([q for _, q in joint])
        for (k, _), X, cf in zip(joint, kin.fk_tcp(cell.arm, Q, cell.tool.X_FT),
                                 confdata(cell.arm, Q)):
            out[k].X_BT, out[k].cf = X, cf
    if rob:  # the IK, in parts shared with the helper
        from planner.motion.pool import share

        X = np.array([out[k].X_BT for k in rob])
        cf = np.array([out[k].cf for k in rob])
        _, parts = share(helper, _robtargets_resolved, {"cell": cell},
                         [(X[part], cf[part]) for part in _parts(len(rob))])
        for k, q, problem in zip(rob, np.concatenate([q for q, _ in parts]),
                                 (problem for _, problems in parts for problem in problems)):
            out[k].q, out[k].problem = (None, problem) if problem else (q, None)
    return out


def _parts(n: int) -> list[slice]:
    """EDGE_PARTS consecutive slices of n items (fewer where n is smaller)."""
    size = max(1, -(-n // EDGE_PARTS))
    return [slice(i, i + size) for i in range(0, n, size)]


def _robtargets_resolved(state: dict, X_BT: np.ndarray, cf: np.ndarray):
    """`paths.resolve_robtargets` of a part of `_resolve`'s robtargets, here or in its
    helper: the configurations (N, 6) (NaN where a target fails) and each one's problem or
    None (two objects to pickle, not N)."""
    cell = state["cell"]
    resolved = vp.resolve_robtargets(cell, X_BT, cell.tool.X_FT, cf)
    q = np.array([np.full(6, np.nan) if r.q is None else r.q for r in resolved]).reshape(-1, 6)
    return q, [r.problem for r in resolved]


def _check_edges(cell: Cell, scene, edges: list[_Edge], progress: bool, helper=None,
                 meanwhile=lambda: (0, 0)) -> tuple[int, int]:
    """Check the moves in place (their `problem`); the numbers of configurations checked,
    all and those Drake's exact query answered (`meanwhile`'s, run here first, included).
    With a `planner.motion.pool.scene_helper`, the moves are cut into EDGE_PARTS parts
    shared with it (`pool.share`: it takes them from the front while this process runs
    `meanwhile` and then takes them from the back; each move is checked on its own, so the
    verdicts do not depend on who checks it)."""
    from tqdm import tqdm

    from planner.motion.pool import share

    if helper is None or len(edges) < 2:
        return tuple(a + b for a, b in zip(meanwhile(), _checked(cell, scene, edges, progress)))
    parts = [edges[part] for part in _parts(len(edges))]
    with tqdm(total=len(edges), desc="verify: moves", unit="move", disable=not progress,
              leave=False) as bar:
        first, done = share(helper, _edges_checked, {"cell": cell, "scene": scene},
                            [([(e.q0, e.q1, e.linear, e.contact) for e in part],)
                             for part in parts], meanwhile,
                            lambda k: bar.update(len(parts[k])))
    counts = [first]
    for part, (results, part_counts) in zip(parts, done):
        for e, (problem, q_path, p_path) in zip(part, results):
            e.problem, e.q_path, e.p_path = problem, q_path, p_path
        counts.append(part_counts)
    return tuple(int(sum(c)) for c in zip(*counts))


def _edges_checked(state: dict, moves: list[tuple]):
    """The checks of moves (q0, q1, linear, contact), each (problem, q_path, p_path), and
    the numbers of configurations checked (`_checked`): a part of `_check_edges`, here or
    in its helper."""
    edges = [_Edge(*move) for move in moves]
    counts = _checked(state["cell"], state["scene"], edges, False)
    return [(e.problem, e.q_path, e.p_path) for e in edges], counts


def _checked(cell: Cell, scene, edges: list[_Edge], progress: bool) -> tuple[int, int]:
    """`_check_edges` in this process. Linear moves are sampled (`paths.linear_paths`) and
    the samples checked in one batch; joint moves advance together by conservative
    advancement (`Sweeper.first_collisions`), one batch per contact."""
    from tqdm import tqdm

    linear = [e for e in edges if e.linear]
    joint = [e for e in edges if not e.linear]
    bar = tqdm(total=len(linear), desc="verify: linear moves", unit="move",
               disable=not progress, leave=False)
    for lo in range(0, len(linear), 5000):
        chunk = linear[lo:lo + 5000]
        for e, r in zip(chunk, vp.linear_paths(cell, [(e.q0, e.q1) for e in chunk])):
            e.problem, e.q_path, e.p_path = r.problem, r.q, r.p_B
        bar.update(len(chunk))
    samples = [vp.joint_samples(e.q0, e.q1) for e in joint]
    if joint:
        P = kin.fk_tcp(cell.arm, np.concatenate(samples), cell.tool.X_FT)[:, :3, 3]
        for e, q, p in zip(joint, samples, np.split(P, np.cumsum([len(q) for q in samples])[:-1])):
            e.q_path, e.p_path = q, p
    unchecked = [e for e in edges if e.problem is None]
    for e, problem in zip(unchecked, vp.canvas_problems(
            cell, [e.p_path for e in unchecked], [e.contact == CANVAS for e in unchecked])):
        e.problem = problem
    queries, exact_before = 0, scene.exact_checks
    for contact in dict.fromkeys(e.contact for e in edges):
        lin = [e for e in edges if e.contact == contact and e.problem is None and e.linear]
        if lin:
            Q = np.concatenate([e.q_path for e in lin])
            free = scene.free_mask(Q, contact)
            queries += len(Q)
            ends = np.cumsum([len(e.q_path) for e in lin])
            for e, ok in zip(lin, np.split(free, ends[:-1])):
                if not ok.all():
                    e.problem = _collision(scene, e.q_path[int(np.argmin(ok))], contact,
                                           (int(np.argmin(ok)) + 1) / len(ok))
    bar.close()
    sweeper = Sweeper(scene)
    for contact in dict.fromkeys(e.contact for e in joint):
        moves = [e for e in joint if e.contact == contact and e.problem is None]
        if not moves:
            continue
        found = sweeper.first_collisions(np.array([e.q0 for e in moves]),
                                         np.array([e.q1 for e in moves]), contact)
        for e, s in zip(moves, found):
            if s is not None:
                e.problem = _collision(scene, e.q0 + s * (e.q1 - e.q0), e.contact, s)
    return (queries + sweeper.queries,
            scene.exact_checks - exact_before + sweeper.exact_queries)


def _collision(scene, q: np.ndarray, contact: Contact, at: float) -> str:
    pairs = scene.colliding_pairs(q, contact)
    what = (f"{pairs[0].robot_body} hits {pairs[0].other_body} ({-pairs[0].distance * 1e3:.1f} "
            "mm into the padding)" if pairs else "a collision")
    allowed = "" if contact == NO_CONTACT else f"; this routine may touch only {contact}"
    return f"collision at {100 * at:.0f}% of the move: {what}{allowed}"


def check_moves(cell: Cell, scene, runs, issues, progress: bool = True, helper=None):
    """Check every move of every run; (moves of the fresh run, predicted cycle time, number
    of configurations collision-checked and of those Drake's exact query answered). With a
    scene `helper`, parts of the targets' IK and of the moves are done there (`_resolve`,
    `_check_edges`)."""
    frames = _Frames(cell)
    contact_of = RoutineRules(cell).contact

    events = [ev for run in runs for ev in run.items if isinstance(ev, MoveEvent)]
    targets = _resolve(cell, events, issues, frames, helper)
    edges: dict = {}
    told = set()  # (target or move, file, line) already reported: once, for the first run
    plan = []  # per run: [(event, target, edge or None)]
    for run in runs:
        prev, steps = None, []
        for item in run.items:
            if not isinstance(item, MoveEvent):
                steps.append((item, None, None))
                continue
            ev, t = item, targets[_key(item)]
            contact = contact_of(ev.routine)
            if t.problem and (id(t), ev.file, ev.line) not in told:
                told.add((id(t), ev.file, ev.line))
                issues.add(ev.file, ev.line, f"{ev.instr} in {ev.routine}: target {t.problem}"
                                             f"{run.label}")
            if not ev.conf[0 if ev.instr == "MoveL" else 1] and ev.instr != "MoveAbsJ":
                issues.add(ev.file, ev.line, f"{ev.instr} with configuration monitoring off "
                                             "(ConfL/ConfJ \\On expected before it)")
            edge = None
            if prev is not None and t.q is not None:
                key = (prev.tobytes(), _key(ev), contact)
                if key not in edges:
                    edges[key] = _Edge(prev, t.q, ev.instr == "MoveL", contact)
                edge = edges[key]
            steps.append((ev, t, edge))
            prev = t.q
        plan.append((run, steps))
    zones = _Converted(rd.as_zonedata)
    queries = _check_edges(cell, scene, list(edges.values()), progress, helper,  # all, Drake
                           lambda: _bent_zones(cell, scene, plan, issues, contact_of, zones))
    for run, steps in plan:
        for ev, t, edge in steps:
            if edge is not None and edge.problem and (id(edge), ev.file, ev.line) not in told:
                told.add((id(edge), ev.file, ev.line))
                issues.add(ev.file, ev.line, f"{ev.instr} in {ev.routine}: {edge.problem}"
                                             f"{run.label}")
    moves, cycle = _fresh_moves(cell, plan[0][1], contact_of, zones)
    return moves, cycle, queries


class _Converted:
    """A RAPID value's conversion (`rapid.data`) made once per value as written: a program
    names few speeds and zones among thousands of moves. Keyed by the value's text: as
    tuples FALSE equals 0 and TRUE 1, so equality would let a value the conversion rejects
    pass as an earlier one it accepted."""

    def __init__(self, convert):
        self.convert, self.done = convert, {}

    def __call__(self, value):
        key = repr(value)
        if key not in self.done:
            self.done[key] = self.convert(value)
        return self.done[key]


def _bent_zones(cell: Cell, scene, plan, issues, contact_of,
                zones: _Converted) -> tuple[int, int]:
    """Zones the edge checks do not cover. The moves are checked along their programmed
    paths; where a move ends in a zone the controller blends into the next one, and its
    corner path is the programmed one only where the two are linear moves on one straight
    line with one tool orientation. Where two joint moves meet at a bend, the corner is
    checked here (`_corner_free`). The one exception taken on trust: a path's own blends
    in what its routine may touch (a stroke on the canvas, a swirl in the water: linear
    moves, zone at most BLEND mm, inside the scene's paddings of 2 mm and more). Any other
    zone where the path bends is reported. Each distinct corner (the targets before, at and
    after it) is worked out once, all in one batch. Returns the configurations checked, all
    and those Drake's exact query answered."""
    corners = {}  # (target before, zone move, target after) -> (event, event after, targets)
    for _, steps in plan:
        moves = [(ev, t) for ev, t, _ in steps if t is not None and t.q is not None]
        for (_, a), (ev, b), (nxt, c) in zip(moves, moves[1:], moves[2:]):
            if ev.zone is not None:
                corners.setdefault((id(a), ev.file, ev.line, id(c)), (ev, nxt, (a, b, c)))
    if not corners:
        return 0, 0
    found = list(corners.values())
    X = kin.fk_tcp(cell.arm, np.array([t.q for *_, abc in found for t in abc]),
                   cell.tool.X_FT).reshape(len(found), 3, 4, 4)
    a, b = X[:, 1, :3, 3] - X[:, 0, :3, 3], X[:, 2, :3, 3] - X[:, 1, :3, 3]
    turn = np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.einsum("ij,ij->i", a, b))
    twist = np.maximum(*kin.pose_error(X[:, :2], X[:, 1:])[1].T)
    linear = np.array([ev.instr == nxt.instr == "MoveL" for ev, nxt, _ in found])
    joint = np.array([ev.instr in JOINT_MOVES and nxt.instr in JOINT_MOVES
                      for ev, nxt, _ in found])
    straight = linear & (turn < BENT_ANGLE) & (twist < BENT_ANGLE)  # turn: pi if it reverses
    reaches = _Converted(rd.zone_reach)
    bent = np.flatnonzero(~straight)
    check = [k for k in bent if joint[k]]
    sweeper = Sweeper(scene)
    certified = dict(zip(check, _corners_free(cell, sweeper, [found[k] for k in check],
                                              reaches, contact_of)))
    for k in bent:
        ev, angle = found[k][0], turn[k]
        zone = zones(ev.zone)
        if linear[k] and contact_of(ev.routine) != NO_CONTACT and zone <= BLEND:
            continue
        if joint[k]:
            if not certified[k]:
                issues.add(ev.file, ev.line,
                           f"{ev.instr} in {ev.routine}: zone of {zone:g} mm where the path "
                           f"bends ({np.degrees(angle):.1f} deg): its corner, out to where "
                           f"the TCP comes within {CORNER_REACH:g} x {reaches(ev.zone):g} mm "
                           "of the point, cannot be shown free (make it fine or smaller)")
            continue
        issues.add(ev.file, ev.line, f"{ev.instr} in {ev.routine}: zone of {zone:g} mm "
                                     f"where the path bends ({np.degrees(angle):.1f} deg): "
                                     "its corner path is not the checked path (only a "
                                     "path's blends in what its routine may touch, up to "
                                     f"{BLEND:g} mm, and corners between joint moves, "
                                     "checked, may bend; elsewhere a zone must lie "
                                     "on a straight line, or the move end fine)")
    return sweeper.queries, sweeper.exact_queries


def _corners_free(cell: Cell, sweeper: Sweeper, corners: list, reaches, contact_of) -> list:
    """Per corner (zone move, move after, its targets before, at and after) between two
    joint moves, whether the controller's corner is free. It starts where the TCP reaches
    the zone (the zonedata's largest radius, `rd.zone_reach`; in joint moves the controller
    may make it "somewhat" larger, so CORNER_REACH times that) and ends where the TCP leaves
    it; whether a parabola or the end of one move overlapped with the start of the next, it
    lies in the parallelogram V + a (E - V) + b (X - V), a, b in [0, 1], E and X the
    configurations on the two moves' straight joint paths outside which the TCP is
    provably out of reach (`_out_of_reach`). The sweeper checks those, a batch per contact."""
    if not corners:
        return []
    before, via, after = (np.array([abc[i].q for *_, abc in corners]) for i in range(3))
    reach = CORNER_REACH * np.array([reaches(ev.zone) for ev, *_ in corners]) * 1e-3
    tool = sweeper.row[int(sweeper.scene.bodies.bristles.index())]  # the TCP is their tip
    e = before + _out_of_reach(cell, sweeper, tool, before, via, reach)[:, None] * (via - before)
    x = after + _out_of_reach(cell, sweeper, tool, after, via, reach)[:, None] * (via - after)
    contacts = [contact_of(ev.routine) for ev, *_ in corners]
    free = np.zeros(len(corners), bool)
    for contact in dict.fromkeys(contacts):
        k = np.array([c == contact for c in contacts])
        free[k] = sweeper.parallelograms_free(via[k], e[k] - via[k], x[k] - via[k], contact)
    return free.tolist()


def _out_of_reach(cell: Cell, sweeper: Sweeper, tool: int, q_far: np.ndarray,
                  q_via: np.ndarray, reach: np.ndarray) -> np.ndarray:
    """(C,) per straight joint move q_far -> q_via, the fraction s before which the TCP is
    farther than `reach` (m) from where it is at q_via: the first of CORNER_SAMPLES whose TCP
    is nearer than the reach plus how far the tool can move to the next sample (the
    sweeper's chain bound), so none between two samples can be nearer than the reach;
    first along the whole move, then as many again from there to q_via."""
    p_via = kin.fk_tcp(cell.arm, q_via, cell.tool.X_FT)[:, :3, 3]
    start = np.zeros(len(q_via))
    for _ in range(2):
        s = start[:, None] + (1.0 - start)[:, None] * np.linspace(0.0, 1.0, CORNER_SAMPLES + 1)
        Q = q_far[:, None] + s[..., None] * (q_via - q_far)[:, None]
        p = kin.fk_tcp(cell.arm, Q.reshape(-1, 6), cell.tool.X_FT)[:, :3, 3].reshape(*s.shape, 3)
        step = sweeper.tool_speed(np.abs(q_via - q_far) * ((1.0 - start) / CORNER_SAMPLES)[:, None],
                                  tool)
        near = np.linalg.norm(p - p_via[:, None], axis=2) <= (reach + step)[:, None]
        start = s[np.arange(len(s)), np.argmax(near, axis=1)]
    return start


def _fresh_moves(cell: Cell, steps, contact_of, zones: _Converted):
    """The fresh run's moves as read back, and its predicted duration (rapid.cycle_time)."""
    moved = [edge for _, t, edge in steps if t is not None and edge is not None
             and edge.q_path is not None]
    turn = {}
    if moved:
        X = kin.fk_tcp(cell.arm, np.array([q for e in moved for q in (e.q0, e.q1)]),
                       cell.tool.X_FT)
        _, angle = kin.pose_error(X[0::2], X[1::2])
        turn = {id(e): (x0[:3, 3], a) for e, x0, a in zip(moved, X[0::2], angle)}
    # Each move's speed, zone and whether it starts at rest (the program start, or after a
    # fine point), then the times of all moves with a path in one batch.
    rows, timed, at_rest = [], [], True
    speeds = _Converted(rd.as_speeddata)
    for ev, t, edge in steps:
        moved = t is not None and id(edge) in turn
        if not moved and timed:  # a WaitTime (\InPos) or a move without a path: a stop
            timed[-1][-1] = True
            at_rest = True
        if t is None:
            continue
        v_tcp, v_ori = speeds(ev.speed)
        zone = None if ev.zone is None else zones(ev.zone)
        if moved:
            timed.append([len(rows), edge, v_tcp, v_ori, at_rest, zone is None])
        rows.append((ev, t, v_tcp, zone))
        at_rest = zone is None or not moved
    seconds = np.zeros(len(rows))
    if timed:
        index, edges, v_tcp, v_ori, start, end = zip(*timed)
        seconds[list(index)] = move_times(
            cell.arm, [np.vstack([e.q0, e.q_path]) for e in edges],
            [np.vstack([turn[id(e)][0], e.p_path]) for e in edges],
            [turn[id(e)][1] for e in edges], v_tcp, v_ori, [e.linear for e in edges], start,
            end)
    moves = [VerifiedMove(ev.instr, ev.file, ev.line, ev.routine, contact_of(ev.routine),
                          t.X_BT, t.q, t.cf, v_tcp, zone, float(s))
             for (ev, t, v_tcp, zone), s in zip(rows, seconds)]
    total = sum(float(ev) for ev, t, _ in steps if t is None) + float(seconds.sum())
    return moves, total
