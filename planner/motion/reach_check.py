"""Before a session: can the arm paint every stroke and do every dip, wipe, wash and dry?

`check_strokes(strokes, cell, scene)` runs the motion planner's own IK along every stroke's
tool path (`planner.motion.planning.tool_motion`, over-wide strokes split into their passes
as the plan does) and along every primitive, with the same rules (`planner.motion.path_ik`):
reachable, inside the joint limits, away from the singularities by the arm's margins, one
arm configuration per path without jumps, and every sample collision-free with the path's
contact. Each failure names the stroke (its index in the stroke file), the point
(index along its tool path, and where it is on the canvas) and the reason.

When strokes are out of reach (not merely colliding), `suggest_canvas_move` searches a grid
of canvas translations in the canvas plane, smallest first, for the smallest one that makes
every stroke point reachable (IK valid at the point for some configuration), and a cup or
sponge that fails gets the same search for its position. `reach_map` samples the canvas for
the picture: at each point, whether the vertical brush reaches it at every painting yaw and
the margin to the nearest joint limit (`cell.reach`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from itertools import chain

import numpy as np

from cell import kinematics as kin
from cell import reach
from cell.contact import CANVAS
from cell.layout import Cell
from common.errors import Diagnostic
from planner.motion import path_ik, primitives as prim
from planner.motion.planning import (operation_problem, place_of, tool_motion,
                                     tool_motion_batch)
from planner.ordering.operations import Operation, Paint, describe, primitive_ops
from planner.strokes.passes import split_into_passes
from planner.strokes.stroke import POLYLINE, Stroke

SEARCH_STEP = 0.01  # m between the canvas / cup offsets tried
SEARCH_RADIUS = 0.2  # m, the largest offset tried
_POINTS_PER_STROKE = 4  # stroke points kept per stroke in the offset search (plus failures)


@dataclass(frozen=True)
class CheckReport:
    failures: tuple[Diagnostic, ...]  # one per path: a stroke's pass, or a primitive
    n_strokes: int
    n_paths: int
    n_samples: int
    wrist_angle: float  # smallest |q5| over every sample that passed, rad
    joint_margin: float  # smallest distance of a joint 1-5 from its limit, rad
    suggestions: tuple[str, ...]

    @property
    def ok(self) -> bool:
        return not self.failures

    @property
    def failed_strokes(self) -> list[int]:
        return sorted({f.stroke for f in self.failures if f.stroke >= 0})

    def __str__(self) -> str:
        lines = [f"checked {self.n_strokes} strokes and the primitives: {self.n_paths} tool "
                 f"paths, {self.n_samples} arm configurations",
                 f"smallest wrist angle |q5| {np.degrees(self.wrist_angle):.1f} deg, "
                 f"smallest joint margin {np.degrees(self.joint_margin):.1f} deg"]
        if self.ok:
            lines.append("OK: everything is reachable, inside the limits and collision-free")
        else:
            lines.append(f"FAILED: {len(self.failures)} path(s); strokes "
                         f"{', '.join(map(str, self.failed_strokes)) or 'none'}")
            lines += [f"  {f}" for f in self.failures]
        lines += [f"suggestion: {s}" for s in self.suggestions]
        return "\n".join(lines)


def canvas_strokes(cell: Cell, step: float) -> list[Stroke]:
    """Short strokes on a grid over the canvas (both directions), for `check --canvas`."""
    c = cell.canvas
    r = 0.25 * cell.tool.brush.width
    out = []
    for u in np.linspace(0.0, c.width, max(int(round(c.width / step)), 1) + 1):
        for v in np.linspace(0.0, c.height, max(int(round(c.height / step)), 1) + 1):
            a = np.array([u, v])
            b = np.clip(a + [step / 2, step / 2], 0.0, [c.width, c.height])
            out.append(Stroke(POLYLINE, np.array([a, b if np.any(b != a) else a - step / 2]),
                              np.full(2, r), 0.5, "<canvas grid>", len(out)))
    return out


def check_strokes(strokes, cell: Cell, scene=None, suggest: bool = True,
                  spec: prim.PrimitiveSpec = prim.DEFAULT_SPEC) -> CheckReport:
    """Check every stroke and primitive (see the module notes); scene None: no collisions."""
    ops = check_ops(strokes, cell)
    motions = tool_motions(cell, ops, spec)
    solved = path_ik.solve_paths(cell, [m.X_BT for m in motions], scene,
                                 [m.contact for m in motions])
    return check_report(len(strokes), ops, motions, solved, cell, suggest)


def check_ops(strokes, cell: Cell) -> list[Operation]:
    """What `check_strokes` checks: each stroke's passes, as the plan paints them, then
    every primitive."""
    return [Paint(part, i) for i, s in enumerate(strokes)
            for part in split_into_passes(s, cell.tool.brush)] + primitive_ops(cell)


def tool_motions(cell: Cell, ops: list[Operation], spec: prim.PrimitiveSpec = prim.DEFAULT_SPEC,
                 pool=None) -> list:
    """The operations' tool motions (`planner.motion.planning.tool_motion`), in `pool` (a
    `planner.motion.pool.MotionPool`) where given."""
    if pool is None:
        return [tool_motion(cell, op, spec) for op in ops]
    made = pool.map(tool_motion_batch, [([op], spec) for op in ops], "tool paths", False)
    return list(chain.from_iterable(made))


def prepare_job(state: dict) -> None:
    """A pool job: the worker's scene prepared for checks (`cell.scene.Scene.prepare`)."""
    state["scene"].prepare()


def check_report(n_strokes: int, ops: list[Operation], motions: list, solved: list,
                 cell: Cell, suggest: bool = True) -> CheckReport:
    """`check_strokes`'s report of operations (`check_ops`), their tool motions
    (`tool_motions`) and the IK along them (`path_ik.solve_paths`)."""
    failures = []
    for op, r in zip(ops, solved):
        if r.ok:
            continue
        failures.append(operation_problem(op, r.failure, cell))
    good = [r.q for r in solved if r.ok]
    q = np.concatenate(good) if good else np.zeros((0, 6))
    arm = cell.arm
    margin = np.minimum(q[:, :5] - arm.lower[:5], arm.upper[:5] - q[:, :5])
    suggestions = _suggestions(cell, ops, motions, solved) if suggest and failures else ()
    return CheckReport(tuple(failures), n_strokes, len(motions), len(q),
                       float(np.abs(q[:, 4]).min(initial=np.pi)),
                       float(margin.min(initial=np.pi)), suggestions)


def _reachable(cell: Cell, X_BT: np.ndarray) -> np.ndarray:
    """(N,) some IK candidate is valid at each pose."""
    return kin.solve_ik_tcp(cell.arm, X_BT, cell.tool.X_FT).valid.any(axis=1)


def _offsets(directions: np.ndarray) -> np.ndarray:
    """Offsets (n, 3) along two in-plane directions, on a grid, smallest first."""
    k = np.arange(-SEARCH_RADIUS, SEARCH_RADIUS + 1e-12, SEARCH_STEP)
    a, b = np.meshgrid(k, k)
    d = np.column_stack([a.ravel(), b.ravel()])
    d = d[np.argsort(np.hypot(d[:, 0], d[:, 1]), kind="stable")]
    return d @ directions


def smallest_offset(cell: Cell, X_BT: np.ndarray, directions: np.ndarray,
                    batch: int = 24) -> np.ndarray | None:
    """The smallest translation (3,) of the poses X_BT, on the search grid in the plane of
    `directions` (2, 3), that makes all of them reachable; None if none within the radius."""
    offsets = _offsets(directions)
    for k in range(0, len(offsets), batch):
        chunk = offsets[k:k + batch]
        X = np.repeat(X_BT[None], len(chunk), axis=0)
        X[:, :, :3, 3] += chunk[:, None, :]
        ok = _reachable(cell, X.reshape(-1, 4, 4)).reshape(len(chunk), -1).all(axis=1)
        if ok.any():
            return chunk[int(np.argmax(ok))]
    return None


def _suggestions(cell: Cell, ops, motions, solved) -> tuple[str, ...]:
    out = []
    unreachable = [i for i, r in enumerate(solved) if not r.ok and
                   r.failure.kind != "collision"]
    strokes = [i for i in unreachable if isinstance(ops[i], Paint)]
    if strokes:
        rng = np.random.default_rng(0)
        keep = [motions[i].X_BT for i in strokes]
        for i, op in enumerate(ops):  # the strokes that work must keep working
            if isinstance(op, Paint) and solved[i].ok:
                X = motions[i].X_BT
                keep.append(X[rng.choice(len(X), min(_POINTS_PER_STROKE, len(X)), replace=False)])
        R = cell.canvas.X_BC[:3, :3]
        d = smallest_offset(cell, np.concatenate(keep), R[:, :2].T)
        if d is None:
            out.append(f"no canvas translation within {SEARCH_RADIUS * 1e3:.0f} mm brings every "
                       "stroke into reach: the painting is larger than the arm's reach; split "
                       "it or use a smaller canvas")
        else:
            moved = cell.canvas.X_BC[:3, 3] + d
            out.append(f"move the canvas by [{', '.join(f'{v * 1e3:.0f}' for v in d)}] mm in "
                       f"the base frame (canvas.position_mm = [{', '.join(f'{v * 1e3:.0f}' for v in moved)}]) "
                       "to bring every stroke into reach")
    for i in unreachable:
        if not isinstance(ops[i], Paint):
            d = smallest_offset(cell, motions[i].X_BT, np.eye(3)[:2])
            out.append(f"{describe(ops[i])}: " + (
                f"no move within {SEARCH_RADIUS * 1e3:.0f} mm makes it reachable" if d is None
                else f"move the {place_of(ops[i], end=False)} by [{d[0] * 1e3:.0f}, "
                     f"{d[1] * 1e3:.0f}, 0] mm in the base frame"))
    return tuple(dict.fromkeys(out))


@dataclass(frozen=True)
class ReachMap:
    """Canvas grid (canvas frame, m) of the vertical brush's reach at every painting yaw."""

    u: np.ndarray  # (nu,) canvas x
    v: np.ndarray  # (nv,) canvas y
    reachable: np.ndarray  # (nv, nu) bool
    margin: np.ndarray  # (nv, nu) smallest joint margin over the yaws, rad (NaN unreachable)


def reach_map(cell: Cell, step: float = 0.01, yaws: np.ndarray = reach.PAINT_YAWS) -> ReachMap:
    """Sample the canvas every `step` at the painting press (see `cell.reach`)."""
    c = cell.canvas
    u = np.linspace(0.0, c.width, max(int(round(c.width / step)), 1) + 1)
    v = np.linspace(0.0, c.height, max(int(round(c.height / step)), 1) + 1)
    uu, vv = np.meshgrid(u, v)
    press = 0.5 * (cell.tool.brush.press_full + cell.tool.brush.press_max)
    p = (c.X_BC @ np.stack([uu.ravel(), vv.ravel(), np.full(uu.size, -press),
                            np.ones(uu.size)]))[:3].T
    targets = [reach.ReachTarget("canvas.position_mm", "canvas", "", pt, c.X_BC[:3, :3], CANVAS)
               for pt in p]
    margins = reach.reach_margins(cell, targets, yaws)
    ok = np.array([m.reachable for m in margins]).reshape(uu.shape)
    jm = np.array([m.joint_margin for m in margins]).reshape(uu.shape)
    return ReachMap(u, v, ok, np.where(ok, jm, np.nan))


def moved_canvas(cell: Cell, d: np.ndarray) -> Cell:
    """The cell with its canvas frame translated by d (3,) in the base frame."""
    X = np.array(cell.canvas.X_BC)
    X[:3, 3] += d
    return replace(cell, canvas=replace(cell.canvas, X_BC=X))
