"""Can the brush get everywhere the painting needs, and with how much to spare?

A reach target is a TCP position with the brush pointing straight into a surface (tool z =
-z of the surface frame) at every painting yaw. A flat brush paints the same mark turned
half a turn, so yaws over 0..180 deg cover every stroke direction and width. The margins:

* reach margin: how far the wrist centre is inside the shell the arm can reach (distance
  from the shoulder between the folded and the stretched elbow), m; the same for every
  IK branch, so it says how far an object may move before it falls out of reach;
* joint margin: for the best valid IK solution, the smallest distance of a joint from its
  limit, rad (the worst over the yaws).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell import kinematics as kin
from cell.contact import CANVAS, NO_CONTACT, SPONGE, WATER, Contact, paint_cup
from cell.frames import tool_down
from cell.layout import Cell
from cell.tomlread import CellFileError

#: Yaws of the tool x axis about the surface normal that painting needs (rad).
PAINT_YAWS = np.deg2rad(np.arange(0.0, 180.0, 30.0))
_GRID = 5  # canvas points per side


@dataclass(frozen=True)
class ReachTarget:
    """A TCP position p_B (3,) to reach with the tool z along -R_BS[:, 2], at every yaw."""

    key: str  # the cell-file key that places it, for error messages
    group: str  # the object: "canvas", "cup 'grey10'", "sponge"
    label: str
    p_B: np.ndarray
    R_BS: np.ndarray  # surface frame: the brush points along its -z
    contact: Contact  # what the bristles may touch in this pose


@dataclass(frozen=True)
class ReachMargin:
    target: ReachTarget
    reachable: bool  # a valid IK solution at every yaw
    problem: str  # why not ("" if reachable), e.g. "yaw 30 deg: joint limit (joint 5)"
    reach_margin: float  # wrist centre inside the reach shell, m (< 0: outside)
    joint_margin: float  # worst over yaws of the best solution's closest joint limit, rad
    worst_joint: int  # 1..6, the joint of `joint_margin` (0 if unreachable)
    wrist_angle: float  # smallest |q5| of the best solutions, rad (0 = wrist singularity)
    q: np.ndarray  # (Y, 6) best solution per yaw (NaN rows where none)


def reach_targets(cell: Cell) -> list[ReachTarget]:
    """Canvas grid (pressed and at travel height), cup bottoms, rims and tops, sponge top."""
    targets = []
    c, m, press = cell.canvas, cell.motion, cell.tool.brush.press_max
    R_BC, up = c.X_BC[:3, :3], np.eye(3)
    for u in np.linspace(0.0, c.width, _GRID):
        for v in np.linspace(0.0, c.height, _GRID):
            for z, contact, what in ((-press, CANVAS, "pressed"),
                                     (m.travel_height, NO_CONTACT, "travel")):
                p = c.X_BC[:3, :3] @ [u, v, z] + c.X_BC[:3, 3]
                targets.append(ReachTarget("canvas.position_mm", "canvas",
                                           f"canvas ({u * 1e3:.0f}, {v * 1e3:.0f}) mm {what}",
                                           p, R_BC, contact))
    for i, cup in enumerate(cell.cups):
        key, name = f"cups[{i}].position_mm", f"cup {cup.name!r}"
        dip = WATER if cup.kind == "water" else paint_cup(cup.name)
        bottom = cup.p_BO + [0.0, 0.0, cup.wall]
        rim_z = cup.wall + cup.depth
        targets.append(ReachTarget(key, name, f"{name} inside bottom", bottom, up, dip))
        for a in np.deg2rad([0.0, 90.0, 180.0, 270.0]):
            r = cup.diameter / 2 + cup.wall / 2
            p = cup.p_BO + [r * np.cos(a), r * np.sin(a), rim_z]
            targets.append(ReachTarget(key, name, f"{name} rim at {np.degrees(a):.0f} deg",
                                       p, up, dip))
        targets.append(ReachTarget(key, name, f"{name} above the rim",
                                   cup.p_BO + [0.0, 0.0, rim_z + m.cup_clearance], up,
                                   NO_CONTACT))
    s = cell.sponge
    for dx, dy in ((0, 0), (-1, -1), (1, -1), (1, 1), (-1, 1)):
        p = s.p_BO + [dx * s.size[0] / 4, dy * s.size[1] / 4, s.size[2] - press]
        targets.append(ReachTarget("sponge.position_mm", "sponge", f"sponge top ({dx:+d}, {dy:+d})",
                                   p, up, SPONGE))
    targets.append(ReachTarget("sponge.position_mm", "sponge", "above the sponge",
                               s.p_BO + [0.0, 0.0, s.size[2] + m.cup_clearance], up, NO_CONTACT))
    return targets


def _shell(arm) -> tuple[float, float]:
    """Closest and farthest wrist-centre distance from joint 2 over joint 3's range."""
    o = arm.joint_origins
    a, e = o[2, [0, 2]], o[3, [0, 2]] + o[4, [0, 2]]
    q3 = np.linspace(arm.lower[2], arm.upper[2], 4001)
    c, s = np.cos(q3), np.sin(q3)
    d = np.hypot(a[0] + e[0] * c + e[1] * s, a[1] - e[0] * s + e[1] * c)
    return float(d.min()), float(d.max())


def reach_margins(cell: Cell, targets: list[ReachTarget] | None = None,
                  yaws: np.ndarray = PAINT_YAWS, scene=None) -> list[ReachMargin]:
    """Margins of every target; with a `cell.scene.Scene`, colliding solutions don't count."""
    targets = reach_targets(cell) if targets is None else targets
    arm, X_FT = cell.arm, cell.tool.X_FT
    X_BT = np.concatenate([tool_down(t.p_B, yaws, t.R_BS) for t in targets])
    ik = kin.solve_ik_tcp(arm, X_BT, X_FT)
    ny = len(yaws)
    valid = ik.valid.copy()
    if scene is not None:
        for i, t in enumerate(targets):
            rows = slice(i * ny, (i + 1) * ny)
            sub = valid[rows]
            if sub.any():
                sub[sub] = scene.free_mask(ik.q[rows][sub], t.contact)
            valid[rows] = sub
    room = np.minimum(ik.q - arm.lower, arm.upper - ik.q)  # (P, S, 6)
    worst = np.where(valid, np.where(np.isnan(room), np.inf, room).min(axis=2), -np.inf)
    best = np.argmax(worst, axis=1)
    rows = np.arange(len(best))
    best_q = np.where(valid[rows, best][:, None], ik.q[rows, best], np.nan)
    best_room, best_joint = worst[rows, best], np.argmin(room[rows, best], axis=1) + 1
    X_BF = X_BT @ np.linalg.inv(X_FT)
    X_B6 = X_BF @ np.linalg.inv(arm.X_6F)
    p_BW = X_B6[:, :3, 3] - X_B6[:, :3, :3] @ arm.joint_origins[5]
    o = arm.joint_origins
    d = np.hypot(np.hypot(p_BW[:, 0], p_BW[:, 1]) - o[1, 0], p_BW[:, 2] - o[1, 2])
    d_lo, d_hi = _shell(arm)
    shell = np.minimum(d - d_lo, d_hi - d)
    out = []
    for i, t in enumerate(targets):
        r = slice(i * ny, (i + 1) * ny)
        ok = valid[r].any(axis=1)
        problem = ""
        if not ok.all():
            y = int(np.argmin(ok))
            codes = ik.reason[i * ny + y]
            if ik.valid[i * ny + y].any():
                why = "every valid IK solution collides"
            else:
                why = kin.REASONS[int(np.bincount(codes[codes != kin.UNUSED]).argmax())]
            problem = f"yaw {np.degrees(yaws[y]):.0f} deg: {why}"
        k = i * ny + int(np.argmin(best_room[r]))
        out.append(ReachMargin(t, bool(ok.all()), problem, float(shell[r].min()),
                               float(best_room[r].min()) if ok.all() else float("nan"),
                               int(best_joint[k]) if ok.all() else 0,
                               float(np.nanmin(np.abs(best_q[r, 4]), initial=np.inf))
                               if ok.all() else float("nan"), best_q[r]))
    return out


def check_reach(cell: Cell) -> None:
    """Raise `CellFileError` naming the first object the brush cannot reach, and where."""
    for m in reach_margins(cell):
        if not m.reachable:
            raise CellFileError(cell.source, m.target.key,
                                f"{m.target.label} is out of reach of the brush held vertical "
                                f"(TCP at {np.round(m.target.p_B * 1e3, 1).tolist()} mm, "
                                f"{m.problem}); move it closer to the robot or change the tool")
