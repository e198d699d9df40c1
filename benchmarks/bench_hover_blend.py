"""What fly-by at the hover points could still win: a ceiling, measured before building it.

Every stroke starts and ends at rest at its hover point, approach_height above the canvas:
the transfer into it stops there before the descent, and the lift stops there before the
next transfer. At each such stop this times Ruckig moves (jerk-limited, time-synchronised,
the arm's joint limits: `ruckig_move.MoveLimits.for_arm`) from a state on the move before
to a state on the move after, over a grid of times to leave and to join, and keeps the
largest saving over going through the stop (on a transfer's one edge, the blend out of the
lift must join before the blend into the descent leaves). The vertical move's side is
taken on its upper part, down to its first target (above the slow height), the
transfer's on its last edge (first, out of a lift). Nothing else binds these blends: no
collision certificate, no zone the controller's corner must keep, no TCP speed cap, so
their sum is a ceiling on what fly-by at the hover points can save.

Beside it, blends confined to a zone of --zone mm: leaving the transfer where its TCP
comes within that of the hover point and joining the vertical move where it has gone that
far (at most half of its first move, as the controller shrinks a zone), and the other way
round out of a lift.

Stops are counted apart for hops (stroke to stroke) and for trips to and from the cups,
water and sponge (whose lift-over transfers meet the vertical moves nearly in line).

The ratio to the cycle's lower bound (`planner.motion.cycle_bound`, at the program's own
speeds) is printed against today's bound and against the bound of the same program with
its hover points not at rest: each transfer bounded together with the lift before it and
the descent after it, as one stretch from rest to rest (a bound that credits the stops
fly-by removes would flatter it).

    python benchmarks/bench_hover_blend.py [--strokes examples/portrait_250.csv] [--zone 2]
        [--workers 2]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from tqdm import tqdm

from cell import kinematics as kin
from cell.cellfile import load_cell
from planner.motion.cycle_bound import cycle_lower_bounds
from planner.motion.program import Phase, Program, Segment, TimedOp
from planner.motion.ruckig_move import MoveLimits
from planner.ordering.operations import Paint, Travel

HERE = Path(__file__).resolve().parents[1]
LEAVE = np.array([0.0, 0.25, 0.5, 0.7, 0.85, 0.95, 1.0])  # fractions of the transfer's edge
JOIN = np.array([0.0, 0.25, 0.5, 0.75, 1.0])  # fractions of the vertical move's upper part
SAMPLES = 200  # TCP samples along a move, to find where it crosses a height or a distance


class Blends:
    """Ruckig moves between two states under the arm's limits (durations, None if none)."""

    def __init__(self, cell):
        import ruckig

        self._ruckig = ruckig
        self._otg = ruckig.Ruckig(6)
        self._limits = MoveLimits.for_arm(cell.arm)

    def duration(self, start, end) -> float | None:
        r, lim = self._ruckig, self._limits
        inp = r.InputParameter(6)
        inp.current_position, inp.current_velocity, inp.current_acceleration = (
            [float(x) for x in v] for v in start)
        inp.target_position, inp.target_velocity, inp.target_acceleration = (
            [float(x) for x in v] for v in end)
        inp.max_velocity = lim.max_velocity.tolist()
        inp.max_acceleration = lim.max_acceleration.tolist()
        inp.max_jerk = lim.max_jerk.tolist()
        inp.synchronization = r.Synchronization.Time
        move = r.Trajectory(6)
        try:
            result = self._otg.calculate(inp, move)
        except (r.RuckigError, ValueError):
            return None
        return move.duration if result in (r.Result.Working, r.Result.Finished) else None


def _state(segment, t: float):
    q, qd, qdd = segment.trajectory.eval(np.array([t]))
    return q[0], qd[0], qdd[0]


def _tcp(cell, segment, t: np.ndarray) -> np.ndarray:
    q, _, _ = segment.trajectory.eval(t)
    return kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3]


def _upper_part(cell, vertical, down: bool) -> float:
    """How long the vertical move spends between the hover point and its first target
    below it (down: from its start; else: up to its end)."""
    t = np.linspace(0.0, vertical.duration, SAMPLES + 1)
    z = _tcp(cell, vertical, t)[:, 2]
    target = vertical.targets[0 if down else -2].X_BT[2, 3]  # base frame, like the samples
    hover = z[0] if down else z[-1]
    below = np.flatnonzero(hover - z >= hover - target - 1e-9)
    if down:
        return float(t[below[0]]) if len(below) else vertical.duration
    return vertical.duration - (float(t[below[-1]]) if len(below) else 0.0)


def _within(cell, segment, t: np.ndarray, point: np.ndarray, r: float) -> np.ndarray:
    return np.linalg.norm(_tcp(cell, segment, t) - point, axis=1) <= r


class Stretch:
    """Consecutive segments' trajectories as one JointTrajectory."""

    def __init__(self, trajectories):
        self.parts = trajectories
        self.starts = np.cumsum([0.0] + [t.duration for t in trajectories])

    @property
    def duration(self) -> float:
        return float(self.starts[-1])

    def eval(self, t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        part = np.clip(np.searchsorted(self.starts, t, side="right") - 1, 0, len(self.parts) - 1)
        out = [np.zeros((len(t), 6)) for _ in range(3)]
        for k in np.unique(part):
            rows = part == k
            for o, x in zip(out, self.parts[k].eval(t[rows] - self.starts[k])):
                o[rows] = x
        return tuple(out)


def _hover_side(timed, first: bool):
    """A stroke's descent (first) or lift segment, or None where the op is no stroke."""
    if not isinstance(timed.op, Paint):
        return None
    seg = timed.segments[0 if first else -1]
    return seg if seg.phase is Phase.APPROACH else None


def bound_without_hover_stops(cell, program) -> float:
    """The lower bound at own speeds of the program with every transfer joined to the lift
    before it and the descent after it (module doc)."""
    ops = program.ops
    groups = [[seg] for timed in ops for seg in timed.segments]
    owner = [i for i, timed in enumerate(ops) for _ in timed.segments]
    merged, k = [], 0
    while k < len(groups):
        group = list(groups[k])
        while k + 1 < len(groups) and _joined(ops, owner[k], owner[k + 1], group[-1],
                                              groups[k + 1][0]):
            k += 1
            group += groups[k]
        merged.append(group[0] if len(group) == 1 else Segment(
            Phase.TRAVEL, group[0].t0, Stretch([g.trajectory for g in group]),
            tuple(t for g in group for t in g.targets), group[0].contact))
        k += 1
    joined = Program((TimedOp(ops[0].op, tuple(merged)),))
    return sum(cycle_lower_bounds(joined, cell)[1].values())


def _joined(ops, a: int, b: int, seg_a, seg_b) -> bool:
    """Whether two consecutive segments meet at a hover point: a stroke's lift and the
    transfer after it, or a transfer and the next stroke's descent."""
    if a == b:
        return False
    if isinstance(ops[b].op, Travel):
        return seg_a is _hover_side(ops[a], first=False)
    return isinstance(ops[a].op, Travel) and seg_b is _hover_side(ops[b], first=True)


def hover_savings(cell, program, zone: float, progress: bool = True):
    """Per hover stop, (is a hop, ceiling, zone-confined saving in s): into descents, and
    out of lifts."""
    blends = Blends(cell)
    ops = program.ops
    into, out_of = [], []
    for prev, travel, nxt in tqdm(list(zip(ops, ops[1:], ops[2:])), desc="hover points",
                                  unit="op", disable=not progress, leave=False):
        if not isinstance(travel.op, Travel) or len(travel.segments) != 1:
            continue
        tr = travel.segments[0]
        pieces = tr.trajectory.pieces
        t_first, t_last = pieces[0][1], pieces[-1][0]  # end of the first edge, start of the last
        descent, lift = _hover_side(nxt, first=True), _hover_side(prev, first=False)
        hop = descent is not None and lift is not None
        # ceiling: every (join out of the lift, leave into the descent) pair that does not overlap
        saved_in = {}
        if descent is not None:
            upper = _upper_part(cell, descent, down=True)
            for f in LEAVE:
                t_e = t_last + f * (tr.duration - t_last)
                best = 0.0
                for g in JOIN:
                    d = blends.duration(_state(tr, t_e), _state(descent, g * upper))
                    if d is not None:
                        best = max(best, tr.duration - t_e + g * upper - d)
                saved_in[t_e] = best
        saved_out = {}
        if lift is not None:
            upper = _upper_part(cell, lift, down=False)
            for f in LEAVE:
                t_x = f * t_first
                best = 0.0
                for g in JOIN:
                    t_l = lift.duration - g * upper
                    d = blends.duration(_state(lift, t_l), _state(tr, t_x))
                    if d is not None:
                        best = max(best, lift.duration - t_l + t_x - d)
                saved_out[t_x] = best
        if saved_in and saved_out:
            a, b = max(((x, e) for x in saved_out for e in saved_in if x <= e),
                       key=lambda xe: saved_out[xe[0]] + saved_in[xe[1]])
            ceiling_out, ceiling_in = saved_out[a], saved_in[b]
        else:
            ceiling_out = max(saved_out.values(), default=None)
            ceiling_in = max(saved_in.values(), default=None)
        if descent is not None:
            into.append((hop, ceiling_in, _in_zone(cell, blends, tr, descent, zone, t_last)))
        if lift is not None:
            out_of.append((hop, ceiling_out,
                           _out_of_zone(cell, blends, lift, tr, zone, t_first)))
    return np.array(into).reshape(-1, 3), np.array(out_of).reshape(-1, 3)


def _in_zone(cell, blends, tr, descent, zone: float, t_last: float) -> float:
    """The saving of a blend into the descent confined to the zone (module doc)."""
    hover = _tcp(cell, descent, np.zeros(1))[0]
    t = np.linspace(t_last, tr.duration, SAMPLES + 1)
    outside = np.flatnonzero(~_within(cell, tr, t, hover, zone))
    t_e = float(t[outside[-1]]) if len(outside) else t_last
    t_d = np.linspace(0.0, _upper_part(cell, descent, down=True), SAMPLES + 1)
    reach = min(zone, float(np.linalg.norm(_tcp(cell, descent, t_d[-1:])[0] - hover)) / 2)
    left = np.flatnonzero(~_within(cell, descent, t_d, hover, reach))
    t_x = float(t_d[left[0]]) if len(left) else float(t_d[-1])
    d = blends.duration(_state(tr, t_e), _state(descent, t_x))
    return 0.0 if d is None else max(0.0, tr.duration - t_e + t_x - d)


def _out_of_zone(cell, blends, lift, tr, zone: float, t_first: float) -> float:
    """The saving of a blend out of the lift confined to the zone (module doc)."""
    hover = _tcp(cell, lift, np.array([lift.duration]))[0]
    upper = _upper_part(cell, lift, down=False)
    t_l = np.linspace(lift.duration - upper, lift.duration, SAMPLES + 1)
    reach = min(zone, float(np.linalg.norm(_tcp(cell, lift, t_l[:1])[0] - hover)) / 2)
    outside = np.flatnonzero(~_within(cell, lift, t_l, hover, reach))
    t_e = float(t_l[outside[-1]]) if len(outside) else float(t_l[0])
    t = np.linspace(0.0, t_first, SAMPLES + 1)
    left = np.flatnonzero(~_within(cell, tr, t, hover, zone))
    t_x = float(t[left[0]]) if len(left) else t_first
    d = blends.duration(_state(lift, t_e), _state(tr, t_x))
    return 0.0 if d is None else max(0.0, lift.duration - t_e + t_x - d)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--strokes", type=Path, default=HERE / "examples" / "portrait_250.csv")
    parser.add_argument("--zone", type=float, default=2.0, help="mm (default 2)")
    parser.add_argument("--workers", type=int, default=None)
    args = parser.parse_args()
    import bristle
    from bristle.job import JobOptions

    cell = load_cell(None)
    plan = bristle.make_plan(args.strokes)
    program = bristle.plan_motion(plan, options=JobOptions(workers=args.workers))
    into, out_of = hover_savings(cell, program, args.zone * 1e-3)
    cycle = program.cycle_time
    bound = sum(cycle_lower_bounds(program, cell)[1].values())
    flown = bound_without_hover_stops(cell, program)
    print(f"{args.strokes.name}: cycle {cycle:.1f} s; lower bound at own speeds {bound:.1f} s "
          f"(cycle / bound {cycle / bound:.3f}), {flown:.1f} s with the hover points not at rest")
    zone = f"zone {args.zone:g} mm s"
    print(f"{'hover stops':<40}{'stops':>7}{'ceiling s':>11}{zone:>14}")
    for name, rows in (("transfer into a descent", into), ("lift into a transfer", out_of)):
        for kind, mask in (("hop", rows[:, 0] == 1), ("station trip", rows[:, 0] == 0)):
            print(f"{name + ', ' + kind:<40}{mask.sum():>7}{rows[mask, 1].sum():>11.1f}"
                  f"{rows[mask, 2].sum():>14.1f}")
    both = np.concatenate([into, out_of])
    for what, col in (("ceiling", 1), (f"zone {args.zone:g} mm", 2)):
        saved = both[:, col].sum()
        left = cycle - saved
        print(f"{what}: {saved:.1f} s ({100 * saved / cycle:.1f} % of the cycle, median "
              f"{np.median(both[:, col]):.3f} s a stop); cycle / bound {left / bound:.3f} "
              f"against today's bound, {left / flown:.3f} against the bound without hover stops")


if __name__ == "__main__":
    main()
