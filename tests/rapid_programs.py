"""Small timed programs for the RAPID tests, built without the motion planner.

Every target comes from IK of a pose the cell layout defines (closed-form IK, continuity by
nearest solution), so targets and configurations agree; trajectories are piecewise-linear
in joint space through the targets at a fraction of the joint speeds (timing realism is not
what these tests are about). Layout of the operations, like the planner's: transfers are
joint moves over a safe height; strokes approach, touch down, paint and lift off with fine
stops at contact; dips, wipes, washes and dries go down into their cup or onto the sponge.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from cell import frames
from cell import kinematics as kin
from cell.contact import CANVAS, NO_CONTACT, SPONGE, WATER, Contact, paint_cup
from cell.layout import Cell
from planner.motion.program import Phase, Program, Segment, Target, TimedOp
from planner.motion.toolpath import LIFTOFF, TOUCHDOWN, stroke_toolpath
from planner.ordering.operations import (HOME, SPONGE_STATION, Dip, Dry, Paint, Travel, Wash,
                                         Wipe, cup_station)
from planner.strokes.stroke import BEZIER, POLYLINE, Stroke

SAFE_Z = 0.19  # m in the base frame: transfers cross above everything at this height
Q_REF = np.array([0.0, 0.2, 0.3, 0.0, 1.0, 0.0])


class Linear:
    """A piecewise-linear joint trajectory through knots (K, 6) at times (K,)."""

    def __init__(self, knots: np.ndarray, times: np.ndarray):
        self.knots, self.times = np.asarray(knots, float), np.asarray(times, float)

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    def eval(self, t):
        t = np.clip(np.asarray(t, float), 0.0, self.duration)
        q = np.stack([np.interp(t, self.times, self.knots[:, j]) for j in range(6)], axis=1)
        k = np.clip(np.searchsorted(self.times, t, side="right") - 1, 0, len(self.times) - 2)
        dt = np.maximum(np.diff(self.times), 1e-9)
        qd = (np.diff(self.knots, axis=0) / dt[:, None])[k] if len(self.times) > 1 else 0 * q
        return q, qd, np.zeros_like(q)


def tool_down(p_B, yaw: float = 0.0, R_BS: np.ndarray | None = None) -> np.ndarray:
    """One TCP pose at p_B with the brush pointing along -z of R_BS (default: straight down)."""
    return frames.tool_down(p_B, yaw, np.eye(3) if R_BS is None else R_BS)[0]


class Builder:
    """Appends operations to a program, keeping the robot's configuration continuous."""

    def __init__(self, cell: Cell):
        self.cell = cell
        self.ops: list[TimedOp] = []
        self.t = 0.0
        self.place = HOME
        c = cell.canvas
        centre = c.X_BC[:3, :3] @ [c.width / 2, c.height / 2, 0.0] + c.X_BC[:3, 3]
        self.q = self.ik(tool_down([centre[0], centre[1], SAFE_Z]), Q_REF)
        self.home = self.q.copy()

    def ik(self, X_BT: np.ndarray, q_ref: np.ndarray) -> np.ndarray:
        result = kin.solve_ik_tcp(self.cell.arm, X_BT, self.cell.tool.X_FT, q_hint=q_ref)
        q, _ = kin.nearest_solution(result, q_ref)
        assert np.all(np.isfinite(q)), f"no IK solution at {X_BT[:3, 3]}"
        return q[0]

    def segment(self, phase: Phase, poses, moves, speeds, zones, contact: Contact = NO_CONTACT,
                in_canvas=False) -> Segment:
        targets, knots, times = [], [self.q], [0.0]
        for X, move, v, zone in zip(poses, moves, speeds, zones):
            q = self.ik(X, self.q if not targets else targets[-1].q)
            X_BT = kin.fk_tcp(self.cell.arm, q, self.cell.tool.X_FT)
            dq = np.abs(q - knots[-1]) / (0.3 * self.cell.arm.max_velocity)
            dp = np.linalg.norm(X_BT[:3, 3] - kin.fk_tcp(self.cell.arm, knots[-1],
                                                         self.cell.tool.X_FT)[:3, 3])
            times.append(times[-1] + max(dq.max(), dp / v if move == "L" else 0.0, 1e-3))
            knots.append(q)
            targets.append(Target(X_BT, q, move, v, zone, 0.3, in_canvas))
        seg = Segment(phase, self.t, Linear(np.array(knots), np.array(times)), tuple(targets),
                      contact)
        self.t += times[-1]
        self.q = knots[-1]
        return seg

    def add(self, op, segments, place) -> None:
        self.ops.append(TimedOp(op, tuple(segments)))
        self.place = place

    def travel(self, X_goal: np.ndarray, to=HOME):
        """Up to SAFE_Z, across, down to the goal: AbsJ, J, then AbsJ at the goal, each
        fine (a zone where a path bends is not what the verifier checked)."""
        here = kin.fk_tcp(self.cell.arm, self.q, self.cell.tool.X_FT)
        up = here.copy()
        up[2, 3] = max(SAFE_Z, here[2, 3])
        over = X_goal.copy()
        over[2, 3] = max(SAFE_Z, X_goal[2, 3])
        seg = self.segment(Phase.TRAVEL, [up, over, X_goal], ["AbsJ", "J", "AbsJ"],
                           [0.5, 0.5, 0.5], [None, None, None])
        self.add(Travel(self.place, to), [seg], to)

    def stroke(self, stroke: Stroke, index: int):
        path = stroke_toolpath(stroke, self.cell)
        X = self.cell.canvas.X_BC @ path.X_CT()
        m = self.cell.motion
        self.travel(X[0], tuple(stroke.start))
        first = path.phase_range(TOUCHDOWN).start
        last = path.phase_range(LIFTOFF).stop - 1
        n = len(X)
        zones = [None if i in (first, last) else 0.0005 for i in range(1, n)]
        zones[-1] = None
        speeds = [m.paint_speed if first < i <= last else m.approach_speed for i in range(1, n)]
        kinds = np.where(np.arange(1, n) <= first, 0, np.where(np.arange(1, n) <= last, 1, 2))
        segs = []
        for k, phase in enumerate((Phase.APPROACH, Phase.PAINT, Phase.APPROACH)):
            sel = np.flatnonzero(kinds == k)
            segs.append(self.segment(phase, X[1:][sel], ["L"] * len(sel), [speeds[i] for i in sel],
                                     [zones[i] for i in sel], CANVAS, in_canvas=True))
        self.add(Paint(stroke, index), segs, tuple(stroke.end))

    def line_stroke(self, p0_C, p1_C, press: float, yaw: float, index: int, grey: float):
        """A straight stroke from canvas point p0 to p1 at a constant press, without the
        planner's tool paths: hover, touch down, ramp in, paint, ramp out, lift off, hover."""
        m = self.cell.motion
        p0, p1 = np.array([*p0_C, 0.0]), np.array([*p1_C, 0.0])
        d = (p1 - p0) / np.linalg.norm(p1 - p0)
        ramp = m.touchdown_length * d
        pts = [p0 + [0, 0, m.approach_height], p0, p0 + ramp - [0, 0, press],
               (p0 + p1) / 2 - [0, 0, press], p1 - ramp - [0, 0, press], p1,
               p1 + [0, 0, m.approach_height]]
        R_BC = self.cell.canvas.X_BC[:3, :3]
        X = [tool_down(R_BC @ p + self.cell.canvas.X_BC[:3, 3], yaw, R_BC) for p in pts]
        stroke = Stroke(POLYLINE, [p0_C, p1_C], [0.003, 0.003], grey, "synthetic.json", index)
        self.travel(X[0], tuple(stroke.start))
        a, v = m.approach_speed, m.paint_speed
        segs = [self.segment(Phase.APPROACH, X[1:2], ["L"], [a], [None], CANVAS, in_canvas=True),
                self.segment(Phase.PAINT, X[2:6], ["L"] * 4, [v] * 4, [0.001, 0.001, 0.001, None],
                             CANVAS, in_canvas=True),
                self.segment(Phase.APPROACH, X[6:], ["L"], [a], [None], CANVAS, in_canvas=True)]
        self.add(Paint(stroke, index), segs, tuple(stroke.end))

    def cup_visit(self, cup, depth_in: float):
        """Down into a cup to `depth_in` below its liquid level and up again: a dip in a
        paint cup, a wash (with a swirl) in the water."""
        rim = cup.p_BO[2] + cup.wall + cup.depth
        above = tool_down(cup.p_BO + [0, 0, 0], 0.0)
        above[2, 3] = rim + self.cell.motion.cup_clearance
        self.travel(above, cup_station(cup.name))
        down = above.copy()
        down[2, 3] = cup.p_BO[2] + cup.wall + cup.level - depth_in
        poses = [down]
        water = cup.kind == "water"
        if water:
            r = 0.25 * cup.diameter / 2
            for a in np.linspace(0, 2 * np.pi, 7)[1:]:
                swirl = down.copy()
                swirl[:2, 3] += r * np.array([np.cos(a), np.sin(a)]) - [r, 0]
                poses.append(swirl)
        poses.append(above)
        v = self.cell.motion.approach_speed
        phase, contact = (Phase.WASH, WATER) if water else (Phase.DIP, paint_cup(cup.name))
        seg = self.segment(phase, poses, ["L"] * len(poses), [v] * len(poses),
                           [None] * len(poses), contact)
        self.add(Wash(cup.name) if water else Dip(cup.name, cup.grey), [seg],
                 cup_station(cup.name))

    def wipe(self, cup):
        """Across the rim: down onto the wall, towards the centre brushing the rim, up."""
        rim = cup.p_BO[2] + cup.wall + cup.depth
        r = cup.diameter / 2 + cup.wall / 2
        start = tool_down(cup.p_BO + [r, 0, 0])
        start[2, 3] = rim - 0.001
        end = start.copy()
        end[0, 3] -= 0.6 * r
        over_start, over_end = start.copy(), end.copy()
        over_start[2, 3] = over_end[2, 3] = rim + self.cell.motion.cup_clearance
        self.travel(over_start, cup_station(cup.name))
        v = self.cell.motion.approach_speed
        seg = self.segment(Phase.WIPE, [start, end, over_end], ["L"] * 3, [v] * 3,
                           [None, 0.001, None], paint_cup(cup.name))
        self.add(Wipe(cup.name), [seg], cup_station(cup.name))

    def dry(self):
        s = self.cell.sponge
        top = s.p_BO[2] + s.size[2]
        above = tool_down(s.p_BO + [0, 0, 0])
        above[2, 3] = top + self.cell.motion.cup_clearance
        self.travel(above, SPONGE_STATION)
        press = above.copy()
        press[2, 3] = top - 0.003
        v = self.cell.motion.approach_speed
        seg = self.segment(Phase.DRY, [press, above, press, above], ["L"] * 4, [v] * 4,
                           [None] * 4, SPONGE)
        self.add(Dry(), [seg], SPONGE_STATION)

    def program(self) -> Program:
        home = kin.fk_tcp(self.cell.arm, self.home, self.cell.tool.X_FT)
        self.travel(home)
        return Program(tuple(self.ops), source="synthetic.json", source_sha256="0" * 64,
                       cell_name=self.cell.name)


def line_strokes(cell: Cell, n: int, seed: int = 0) -> list[Stroke]:
    """n short Bezier strokes inside the canvas, alternating between two greys every 2."""
    rng = np.random.default_rng(seed)
    w, h = cell.canvas.width, cell.canvas.height
    out = []
    for i in range(n):
        p0 = rng.uniform([0.2 * w, 0.2 * h], [0.8 * w, 0.8 * h])
        d = rng.normal(size=2)
        p2 = p0 + 0.03 * d / np.linalg.norm(d)
        p1 = (p0 + p2) / 2 + rng.normal(scale=0.003, size=2)
        grey = cell.paint_cups[(i // 2) % 2].grey
        out.append(Stroke(BEZIER, np.array([p0, p1, p2]), np.array([0.004, 0.003]), grey,
                          "synthetic.json", i))
    return out


def synthetic_program(cell: Cell, n_strokes: int = 3, seed: int = 0, wipe: bool = True,
                      redip_every: int = 2) -> Program:
    """Strokes with a dip (+ wipe) at each colour's start and every `redip_every` strokes,
    a wash and a dry at each colour change and at the end, and transfers in between."""
    b = Builder(cell)
    cup = None
    since_dip = 0
    for i, stroke in enumerate(line_strokes(cell, n_strokes, seed)):
        new = cell.cup_for_grey(stroke.grey)
        if cup is not None and new.name != cup.name:
            b.cup_visit(cell.water_cup, 0.005)
            b.dry()
        if cup is None or new.name != cup.name or since_dip >= redip_every:
            b.cup_visit(new, 0.005)
            if wipe:
                b.wipe(new)
            cup, since_dip = new, 0
        b.stroke(stroke, i)
        since_dip += 1
    b.cup_visit(cell.water_cup, 0.005)
    b.dry()
    return b.program()


def tiny_program(cell: Cell) -> Program:
    """Three straight strokes in two greys (the last one without a dip of its own), with
    every kind of operation once or twice; built
    from the cell layout and IK only (the golden RAPID module's program)."""
    b = Builder(cell)
    cups = cell.paint_cups
    b.cup_visit(cups[0], 0.005)
    b.wipe(cups[0])
    b.line_stroke([0.08, 0.10], [0.14, 0.12], 0.004, 0.3, 0, cups[0].grey)
    b.cup_visit(cell.water_cup, 0.005)
    b.dry()
    b.cup_visit(cups[1], 0.005)
    b.line_stroke([0.15, 0.16], [0.10, 0.18], 0.004, 1.9, 1, cups[1].grey)
    b.line_stroke([0.12, 0.06], [0.16, 0.03], 0.005, -0.4, 2, cups[1].grey)
    b.cup_visit(cell.water_cup, 0.005)
    b.dry()
    return b.program()


def replace_segment(program: Program, i: int, **changes) -> Program:
    """The program with its i-th segment (counted over the whole program) changed."""
    ops, k = [], 0
    for timed in program.ops:
        segs = list(timed.segments)
        for j in range(len(segs)):
            if k == i:
                segs[j] = dataclasses.replace(segs[j], **changes)
            k += 1
        ops.append(dataclasses.replace(timed, segments=tuple(segs)))
    return dataclasses.replace(program, ops=tuple(ops))


def rename_cup(program: Program, old: str, new: str) -> Program:
    """The program with cup `old` called `new` in its operations, places and contacts."""
    def place(p):
        return cup_station(new) if p == cup_station(old) else p

    def op_of(op):
        if isinstance(op, (Dip, Wipe, Wash)) and op.cup == old:
            return dataclasses.replace(op, cup=new)
        if isinstance(op, Travel):
            return Travel(place(op.start), place(op.end))
        return op

    def contact(c):
        return paint_cup(new) if c == paint_cup(old) else c

    ops = tuple(TimedOp(op_of(t.op), tuple(dataclasses.replace(s, contact=contact(s.contact))
                                          for s in t.segments), t.method) for t in program.ops)
    return dataclasses.replace(program, ops=ops)
