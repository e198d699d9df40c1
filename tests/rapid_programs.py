"""Small timed programs for the RAPID tests, built without the motion planner.

Every target comes from IK of a pose the cell layout defines (closed-form IK, continuity by
nearest solution), so targets and configurations agree; trajectories are piecewise-linear
in joint space through the targets at a fraction of the joint speeds (timing realism is not
what these tests are about). Layout of the operations, like the planner's: transfers are
joint moves over a safe height; strokes approach, touch down, paint and lift off with fine
stops at contact; dips, wipes, washes and dries go down into their cup or onto the sponge.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell import kinematics as kin
from cell.layout import Cell
from planner.motion.program import Program, Segment, Target
from planner.strokes.stroke import BEZIER, Stroke
from planner.motion.toolpath import LIFTOFF, TOUCHDOWN, stroke_toolpath


# A plan in the shape of the planner's (operations by type name), for plan_motion.
@dataclass(frozen=True)
class Paint:
    stroke: Stroke


@dataclass(frozen=True)
class Dip:
    cup: str


@dataclass(frozen=True)
class Wipe:
    cup: str


@dataclass(frozen=True)
class Wash:
    pass


@dataclass(frozen=True)
class Dry:
    pass


@dataclass(frozen=True)
class Plan:
    ops: tuple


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
    """TCP pose at p_B with the brush pointing along -z of R_BS (default: straight down)."""
    R_BS = np.eye(3) if R_BS is None else R_BS
    c, s = np.cos(yaw), np.sin(yaw)
    X = np.eye(4)
    X[:3, :3] = R_BS @ np.array([[c, s, 0], [s, -c, 0], [0, 0, -1.0]])
    X[:3, 3] = p_B
    return X


class Builder:
    """Appends segments to a program, keeping the robot's configuration continuous."""

    def __init__(self, cell: Cell):
        self.cell = cell
        self.segments: list[Segment] = []
        self.t = 0.0
        self.op = 0
        c = cell.canvas
        centre = c.X_BC[:3, :3] @ [c.width / 2, c.height / 2, 0.0] + c.X_BC[:3, 3]
        self.q = self.ik(tool_down([centre[0], centre[1], SAFE_Z]), Q_REF)
        self.home = self.q.copy()

    def ik(self, X_BT: np.ndarray, q_ref: np.ndarray) -> np.ndarray:
        result = kin.solve_ik_tcp(self.cell.arm, X_BT, self.cell.tool.X_FT, q_hint=q_ref)
        q, _ = kin.nearest_solution(result, q_ref)
        assert np.all(np.isfinite(q)), f"no IK solution at {X_BT[:3, 3]}"
        return q[0]

    def segment(self, kind: str, poses, moves, speeds, zones, contact="none", label="",
                stroke_index=-1, in_canvas=False):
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
        self.segments.append(Segment(kind, self.t, Linear(np.array(knots), np.array(times)),
                                     tuple(targets), contact, self.op, stroke_index, label))
        self.t += times[-1]
        self.q = knots[-1]

    def travel(self, X_goal: np.ndarray):
        """Up to SAFE_Z, across, down to the goal: AbsJ, J, then AbsJ at the goal."""
        here = kin.fk_tcp(self.cell.arm, self.q, self.cell.tool.X_FT)
        up = here.copy()
        up[2, 3] = max(SAFE_Z, here[2, 3])
        over = X_goal.copy()
        over[2, 3] = max(SAFE_Z, X_goal[2, 3])
        self.op += 1
        self.segment("travel", [up, over, X_goal], ["AbsJ", "J", "AbsJ"], [0.5, 0.5, 0.5],
                     [0.01, 0.01, None])
        self.op += 1

    def stroke(self, stroke: Stroke, index: int):
        path = stroke_toolpath(stroke, self.cell)
        X = self.cell.canvas.X_BC @ path.X_CT()
        m = self.cell.motion
        self.travel(X[0])
        first = path.phase_range(TOUCHDOWN).start
        last = path.phase_range(LIFTOFF).stop - 1
        n = len(X)
        zones = [None if i in (first, last) else 0.0005 for i in range(1, n)]
        zones[-1] = None
        speeds = [m.paint_speed if first < i <= last else m.approach_speed for i in range(1, n)]
        kinds = np.where(np.arange(1, n) <= first, 0, np.where(np.arange(1, n) <= last, 1, 2))
        for k, kind in enumerate(("approach", "painting", "approach")):
            sel = np.flatnonzero(kinds == k)
            self.segment(kind, X[1:][sel], ["L"] * len(sel), [speeds[i] for i in sel],
                         [zones[i] for i in sel], "paint", stroke_index=index, in_canvas=True)
        self.op += 1

    def line_stroke(self, p0_C, p1_C, press: float, yaw: float, index: int):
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
        self.travel(X[0])
        a, v = m.approach_speed, m.paint_speed
        self.segment("approach", X[1:2], ["L"], [a], [None], "paint", stroke_index=index,
                     in_canvas=True)
        self.segment("painting", X[2:6], ["L"] * 4, [v] * 4, [0.001, 0.001, 0.001, None],
                     "paint", stroke_index=index, in_canvas=True)
        self.segment("approach", X[6:], ["L"], [a], [None], "paint", stroke_index=index,
                     in_canvas=True)
        self.op += 1

    def cup_visit(self, kind: str, cup, depth_in: float, contact: str):
        """Down into a cup to `depth_in` below its liquid level and up again (+ a swirl)."""
        rim = cup.p_BO[2] + cup.wall + cup.depth
        above = tool_down(cup.p_BO + [0, 0, 0], 0.0)
        above[2, 3] = rim + self.cell.motion.cup_clearance
        self.travel(above)
        down = above.copy()
        down[2, 3] = cup.p_BO[2] + cup.wall + cup.level - depth_in
        poses = [down]
        if kind == "washing":
            r = 0.25 * cup.diameter / 2
            for a in np.linspace(0, 2 * np.pi, 7)[1:]:
                swirl = down.copy()
                swirl[:2, 3] += r * np.array([np.cos(a), np.sin(a)]) - [r, 0]
                poses.append(swirl)
        poses.append(above)
        v = self.cell.motion.approach_speed
        self.segment(kind, poses, ["L"] * len(poses), [v] * len(poses),
                     [None] * len(poses), contact, label=cup.name)
        self.op += 1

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
        self.travel(over_start)
        v = self.cell.motion.approach_speed
        self.segment("wiping", [start, end, over_end], ["L"] * 3, [v] * 3, [None, 0.001, None],
                     f"dip:{cup.name}", label=cup.name)
        self.op += 1

    def dry(self):
        s = self.cell.sponge
        top = s.p_BO[2] + s.size[2]
        above = tool_down(s.p_BO + [0, 0, 0])
        above[2, 3] = top + self.cell.motion.cup_clearance
        self.travel(above)
        press = above.copy()
        press[2, 3] = top - 0.003
        v = self.cell.motion.approach_speed
        self.segment("drying", [press, above, press, above], ["L"] * 4, [v] * 4, [None] * 4,
                     "sponge", label="sponge")
        self.op += 1

    def program(self) -> Program:
        home = kin.fk_tcp(self.cell.arm, self.home, self.cell.tool.X_FT)
        self.travel(home)
        return Program(tuple(self.segments), source="synthetic.json",
                       source_sha256="0" * 64, cell_name=self.cell.name)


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
            b.cup_visit("washing", cell.water_cup, 0.005, "water")
            b.dry()
        if cup is None or new.name != cup.name or since_dip >= redip_every:
            b.cup_visit("dipping", new, 0.005, f"dip:{new.name}")
            if wipe:
                b.wipe(new)
            cup, since_dip = new, 0
        b.stroke(stroke, i)
        since_dip += 1
    b.cup_visit("washing", cell.water_cup, 0.005, "water")
    b.dry()
    return b.program()


def tiny_program(cell: Cell) -> Program:
    """Three straight strokes in two greys (the last one without a dip of its own), with
    every kind of operation once or twice; built
    from the cell layout and IK only (the golden RAPID module's program)."""
    b = Builder(cell)
    cups = cell.paint_cups
    b.cup_visit("dipping", cups[0], 0.005, f"dip:{cups[0].name}")
    b.wipe(cups[0])
    b.line_stroke([0.08, 0.10], [0.14, 0.12], 0.004, 0.3, 0)
    b.cup_visit("washing", cell.water_cup, 0.005, "water")
    b.dry()
    b.cup_visit("dipping", cups[1], 0.005, f"dip:{cups[1].name}")
    b.line_stroke([0.15, 0.16], [0.10, 0.18], 0.004, 1.9, 1)
    b.line_stroke([0.12, 0.06], [0.16, 0.03], 0.005, -0.4, 2)
    b.cup_visit("washing", cell.water_cup, 0.005, "water")
    b.dry()
    return b.program()
