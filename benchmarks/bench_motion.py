"""Stroke file -> timed program, against a numerical-IK baseline; cycle time against two peers.

For portrait stroke sets (`planner.strokes.synthetic_sets.portrait_strokes`) of about 250 and 4,250
strokes, in one run:

* time from the stroke file to the timed program (read, quantise, order, schedule, then
  `planner.motion.planning.plan_motion`: IK, TOPP-RA, transfers), warm (imports and the Drake scene
  built beforehand), with the IK share measured on its own;
* the baseline: the same pipeline with Drake's numerical InverseKinematics (seeded with the
  previous waypoint's solution, as a path follower would) for every waypoint instead of
  the closed-form batch IK. Drake is timed on a sample of waypoints and extrapolated to all
  of them (printed as such);
* predicted cycle time of bristle's program against (a) a HAL / Robots-style inline program
  of the same plan: every waypoint a `MoveL ... fine` at one speed, the paint speed, with
  the same joint limits: strokes and the dip, wipe, wash and dry motions re-timed by the
  same TOPP-RA with a rest at every waypoint (strokes on a sample, extrapolated), pen-up
  travel as straight lines up to travel height, across and down at that speed without
  ramps (a lower bound of its time); and (b) a schedule that dips (and wipes) before every
  stroke: the
  extra dips' own time from the program, their detours (stroke -> cup -> next stroke
  instead of stroke -> next stroke) planned with the real transfer planner on a sample of
  strokes and extrapolated (printed as such).

With --library-time the motion stage is run once more in this process alone, with the time
spent inside the solvers clocked: TOPP-RA's passes (`planner.motion.reachability.solve`, for
a batch of paths at once, after bristle has built the stages) and Drake's collision queries
(clearance, batched collision checks). Divided by the cores, that is a floor on the motion stage's wall time
that no change to bristle's own code lowers, only fewer or cheaper solves and queries.

    python benchmarks/bench_motion.py [--sizes 250 4250] [--drake-waypoints 300] [--workers N]
                                      [--library-time]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from collections import defaultdict
from contextlib import ExitStack, contextmanager
from pathlib import Path
from unittest import mock

import numpy as np

from cell.cellfile import load_cell
from cell.scene import build_scene
from planner.motion import path_ik, timing
from planner.motion.brush_turns import mirrored_strokes
from planner.motion.planning import plan_motion, tool_motion
from planner.motion.pool import default_workers, usable_cores


def drake_ik_time(cell, X_BT: np.ndarray, q_seed: np.ndarray) -> tuple[float, float]:
    """Seconds per waypoint of Drake's InverseKinematics + Solve along one pose sequence
    (each seeded with the previous solution), and the share solved to 1e-6 m / 1e-4 rad."""
    from pydrake.math import RotationMatrix
    from pydrake.multibody.inverse_kinematics import InverseKinematics
    from pydrake.solvers import Solve

    scene = build_scene(cell)
    plant = scene.plant
    context = plant.CreateDefaultContext()
    world, tcp = plant.world_frame(), plant.GetBodyByName("bristles").body_frame()
    q, ok, elapsed = np.asarray(q_seed, float), 0, 0.0
    for X in X_BT:
        start = time.perf_counter()
        ik = InverseKinematics(plant, context)
        ik.AddPositionConstraint(tcp, np.zeros(3), world, X[:3, 3] - 1e-7, X[:3, 3] + 1e-7)
        ik.AddOrientationConstraint(world, RotationMatrix(X[:3, :3]), tcp, RotationMatrix(), 1e-5)
        result = Solve(ik.prog(), q)
        elapsed += time.perf_counter() - start
        if result.is_success():
            q = result.GetSolution(ik.q())
            ok += 1
    return elapsed / len(X_BT), ok / len(X_BT)


BATCHED = "Drake batched checks"  # spread over the cores by Drake itself


@contextmanager
def library_clock():
    """{what: [calls, seconds, items]} spent inside TOPP-RA's passes and Drake's collision
    queries during the block, in this process (items: gridpoints, configurations). The
    Scene methods also hold the small conversion of Drake's answer (a few pairs sorted)."""
    from cell.scene import Scene
    from planner.motion import reachability

    totals = defaultdict(lambda: [0, 0.0, 0])
    wrapped = [(reachability, "solve", "TOPP-RA passes",
                lambda problems: sum(len(p.g) for p in problems)),
               (Scene, "pair_distances", "Drake clearance queries", lambda *a: 1),
               (Scene, "is_free", "Drake collision checks", lambda *a: 1),
               (Scene, "free_mask", BATCHED, lambda _, Q, *a: len(Q))]

    def clocked(fn, what, items):
        def call(*args, **kwargs):
            start = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                entry = totals[what]
                entry[0] += 1
                entry[1] += time.perf_counter() - start
                entry[2] += items(*args)
        return call

    with ExitStack() as patches:
        for owner, name, what, items in wrapped:
            patches.enter_context(mock.patch.object(
                owner, name, clocked(getattr(owner, name), what, items)))
        yield totals


def print_library_time(n: int, plan, cell) -> None:
    """The motion stage of `plan` in this process, with the libraries' share (module notes),
    on a scene of its own (a used one remembers the edges it has validated); the floor is
    for the cores this process may use, Drake's batched checks already spread over them."""
    cores = usable_cores()
    scene = build_scene(cell)
    start = time.perf_counter()
    with library_clock() as totals:
        plan_motion(plan, cell, scene, progress=False, workers=1)
    total = time.perf_counter() - start
    inside = sum(seconds for _, seconds, _ in totals.values())
    spread = totals[BATCHED][1]
    print(f"{n} strokes, motion stage in one process: {total:.1f} s, of which inside the "
          f"libraries {inside:.1f} s ({inside / total:.0%}); on this machine's {cores} core(s) "
          f"that is at least {(inside - spread) / cores + spread:.1f} s of wall time")
    for what, (calls, seconds, items) in sorted(totals.items()):
        per = "gridpoints" if what.startswith("TOPP") else "configurations"
        print(f"  {what:26s} {calls:>7} calls {items:>9} {per:14s} {seconds:>7.2f} s "
              f"({1e3 * seconds / max(calls, 1):.2f} ms per call)")


def stop_every_point(cell, motion, ik, speed: float) -> float:
    """Duration of a motion with a rest (fine point) at every waypoint, at one TCP speed
    (waypoints closer than a spline knot gap to the previous stop count as the same)."""
    from cell import kinematics as kin
    from planner.motion.joint_path import JOINT_LENGTH, MIN_KNOT_GAP

    stops = [0]
    p = kin.fk_tcp(cell.arm, ik.q, cell.tool.X_FT)[:, :3, 3]
    for i in np.flatnonzero(ik.source >= 0)[1:]:
        a = stops[-1]
        if np.hypot(np.linalg.norm(p[i] - p[a]),
                    JOINT_LENGTH * np.linalg.norm(ik.q[i] - ik.q[a])) > 2 * MIN_KNOT_GAP:
            stops.append(int(i))
    stops[-1] = len(ik.q) - 1
    pieces = [timing.Piece(ik.q[a:b + 1], speed) for a, b in zip(stops[:-1], stops[1:])]
    return timing.time_pieces(cell.arm, cell.tool.X_FT, pieces).duration + sum(motion.dwells)


def paint_motions(plan, cell) -> list:
    """The tool motions of a plan's painted strokes (`planner.motion.planning.tool_motion`),
    each brush turned the way the planner turns it (`planner.motion.brush_turns`)."""
    mirrored = mirrored_strokes(plan.ops, cell)
    return [tool_motion(cell, op, mirrored=i in mirrored) for i, op in enumerate(plan.ops)
            if type(op).__name__ == "Paint"]


def _station(op):
    """The primitive an operation is (a dip in one cup, a wash...), or None."""
    from planner.ordering.operations import Dip, Dry, Wash, Wipe

    return (type(op), getattr(op, "cup", None)) if isinstance(op, (Dip, Wipe, Wash, Dry)) \
        else None


def inline_program_time(program, plan, cell, motions, solved, sample: int) -> float:
    """Cycle time of the same plan as a HAL / Robots-style inline program: every waypoint a
    MoveL ... fine at the paint speed, travel included (see the module notes)."""
    from cell import kinematics as kin
    from planner.motion.program import Phase
    from planner.ordering.operations import primitive_ops

    v = cell.motion.paint_speed
    pick = np.linspace(0, len(motions) - 1, min(sample, len(motions))).astype(int)
    strokes = sum(stop_every_point(cell, motions[i], solved[i], v) for i in pick)
    strokes *= len(motions) / len(pick)
    prims = primitive_ops(cell)
    prim_motions = [tool_motion(cell, op) for op in prims]
    prim_ik = path_ik.solve_paths(cell, [m.X_BT for m in prim_motions])
    per_station = {_station(op): stop_every_point(cell, m, r, v)
                   for op, m, r in zip(prims, prim_motions, prim_ik)}
    stations = sum(per_station[_station(op)] for op in plan.ops if _station(op) is not None)
    lift = 2 * (cell.motion.travel_height - cell.motion.approach_height)
    travel = 0.0
    for seg in program.segments:
        if seg.phase is Phase.TRAVEL:
            q = seg.trajectory.eval(np.array([0.0, seg.duration]))[0]
            p = kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3]
            travel += (np.linalg.norm(p[1] - p[0]) + lift) / v  # no ramps: a lower bound
    return strokes + stations + travel


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[250, 4250])
    parser.add_argument("--drake-waypoints", type=int, default=300)
    parser.add_argument("--stop-sample", type=int, default=400,
                        help="strokes re-timed for (a) before extrapolating")
    parser.add_argument("--detour-sample", type=int, default=40,
                        help="strokes whose dip detour (b) is planned before extrapolating")
    parser.add_argument("--workers", type=int, default=default_workers(),
                        help="processes of the motion stage (default: this machine's cores)")
    parser.add_argument("--library-time", action="store_true",
                        help="also clock the motion stage's time inside TOPP-RA and Drake")
    args = parser.parse_args()
    from planner.strokes.readers.paper import write_paper_rows
    from planner.strokes.synthetic_sets import portrait_rows
    from planner.motion.transfer import plan_transfer

    cell = load_cell(None)
    scene = build_scene(cell)
    rows = []
    for n in args.sizes:
        path = Path(tempfile.mkdtemp()) / f"portrait_{n}.csv"
        write_paper_rows(path, portrait_rows(n, seed=0), f"portrait, {n} strokes")
        _plan_file(path, cell)  # warm-up (imports, caches)
        start = time.perf_counter()
        plan = _plan_file(path, cell)
        t_plan = time.perf_counter() - start
        program = plan_motion(plan, cell, scene, progress=True, workers=args.workers)
        total = time.perf_counter() - start
        motions = paint_motions(plan, cell)
        start = time.perf_counter()
        solved = path_ik.solve_paths(cell, [m.X_BT for m in motions])
        t_ik = time.perf_counter() - start
        waypoints = sum(len(m.X_BT) for m in motions)
        sample = np.concatenate([m.X_BT for m in motions])[:args.drake_waypoints]
        t_drake, drake_ok = drake_ik_time(cell, sample, solved[0].q[0])
        baseline = total - t_ik + waypoints * t_drake
        k = min(args.stop_sample, len(motions))
        cycle_a = inline_program_time(program, plan, cell, motions, solved, k)
        # (b) dip before every stroke
        cycle_b, n_extra = _dip_every_stroke(program, plan, cell, scene, plan_transfer,
                                              args.detour_sample)
        rows.append((n, len(motions), total, t_ik, waypoints, t_drake, drake_ok, baseline,
                     program.cycle_time, cycle_a, cycle_b, n_extra, k))
        print(f"{n} strokes: plan stage {t_plan:.1f} s, motion stage {total - t_plan:.1f} s "
              f"({'; '.join(program.notes)})")
        if args.library_time:
            print_library_time(n, plan, cell)
    print(f"\n{'strokes':>8}{'paths':>7}{'total':>9}{'IK':>8}{'waypts':>8}"
          f"{'Drake IK/wp':>13}{'baseline':>10}{'speed-up':>9}")
    for n, p, total, t_ik, wp, t_dr, ok, base, *_ in rows:
        print(f"{n:>8}{p:>7}{total:>8.1f}s{t_ik:>7.2f}s{wp:>8}{t_dr * 1e3:>10.2f} ms"
              f"{base:>9.1f}s{base / total:>8.1f}x   (Drake solved {ok:.0%} of "
              f"{args.drake_waypoints} sampled waypoints; baseline extrapolated)")
    print(f"\n{'strokes':>8}{'bristle':>11}{'(a) stop every point':>22}{'ratio':>7}"
          f"{'(b) dip every stroke':>22}{'ratio':>7}")
    for n, p, *_, cycle, a, b, extra, k in rows:
        print(f"{n:>8}{cycle / 60:>9.1f} min{a / 60:>18.1f} min{a / cycle:>7.2f}"
              f"{b / 60:>18.1f} min{b / cycle:>7.2f}   ((a) from {k} re-timed strokes, "
              f"(b) {extra} extra dips, detours from {args.detour_sample} sampled strokes)")


def _dip_every_stroke(program, plan, cell, scene, plan_transfer, sample: int):
    """Cycle time if every stroke had its own dip and wipe (see the module notes)."""
    from planner.ordering.operations import Dip, Paint, Wipe

    ops = program.ops
    n_dips = sum(isinstance(t.op, Dip) for t in ops)
    dip_time = sum(t.t1 - t.t0 for t in ops if isinstance(t.op, (Dip, Wipe))) / max(n_dips, 1)
    paint = [t for t in ops if isinstance(t.op, Paint)]
    n_extra = len(paint) - n_dips
    rng = np.random.default_rng(0)
    pick = rng.choice(len(paint) - 1, min(sample, len(paint) - 1), replace=False)
    above = next(t for t in ops if isinstance(t.op, Dip)).q_start()
    detour = 0.0
    for i in pick:
        q_end, q_next = paint[i].q_end(), paint[i + 1].q_start()
        direct = (plan_transfer(scene, q_end, q_next).duration
                  if np.abs(q_end - q_next).max() > 1e-9 else 0.0)  # as plan_motion does
        detour += (plan_transfer(scene, q_end, above).duration
                   + plan_transfer(scene, above, q_next).duration - direct)
    detour /= max(len(pick), 1)
    print(f"(b): {dip_time:.2f} s per dip and wipe, {detour:.2f} s extra travel per dip")
    return program.cycle_time + n_extra * (dip_time + detour), n_extra


def _plan_file(path: Path, cell):
    """The plan of a stroke file by `bristle plan`'s stages."""
    from bristle.job import make_plan
    return make_plan(path, cell)


if __name__ == "__main__":
    main()
