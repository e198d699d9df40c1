"""What fly-by at the hover points could still win: an estimate, before building it.

Every stroke starts and ends at rest at its hover point, approach_height above the canvas:
the transfer into it stops there before the descent, and the lift stops there before the
next transfer. For zones of --zones mm at those points this times what a corner could take
instead of the stop: a Ruckig move (jerk-limited, time-synchronised, the arm's joint limits:
`ruckig_move.MoveLimits.for_arm`) from the transfer's state where its TCP comes within the
zone of the hover point to the vertical move's state where it has gone as far (the other
way round out of a lift), the zone shrunk to half of each move as the controller shrinks
it, and no quicker than the chord between the two at the slower of their TCP speed caps (a
necessary condition of keeping them). It keeps the saving over the stop where there is one.
Not built in: the collision certificate of the corner and of the blend, and the cap along
the blend rather than over its chord, so the figures are what such zones could save at
most, give or take the blend being one of many a controller could take.

Stops are counted apart for hops (stroke to stroke) and for trips to and from the cups,
water and sponge.

The ratio to the cycle's lower bound (`planner.motion.cycle_bound`, at the program's own
speeds) is printed against today's bound and against the bound of the same program with
its hover points not at rest: each transfer bounded together with the lift before it and
the descent after it, as one stretch from rest to rest (a bound that credits the stops
fly-by removes would flatter it).

    python benchmarks/bench_hover_blend.py [--strokes examples/portrait_250.csv]
        [--zones 2 5 10] [--workers 2]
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
from planner.motion.ruckig_move import MoveLimits, between_states
from planner.ordering.operations import Painting, Travel

HERE = Path(__file__).resolve().parents[1]
SAMPLES = 200  # TCP samples along a move, to find where it comes within a zone


def _state(segment, t: float):
    q, qd, qdd = segment.trajectory.eval(np.array([t]))
    return q[0], qd[0], qdd[0]


def _tcp(cell, segment, t: np.ndarray) -> np.ndarray:
    q, _, _ = segment.trajectory.eval(t)
    return kin.fk_tcp(cell.arm, q, cell.tool.X_FT)[:, :3, 3]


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
    """A stroke's descent (first) or lift segment, or None where the op paints nothing."""
    if not isinstance(timed.op, Painting):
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


def _first_move(cell, vertical, down: bool) -> float:
    """TCP length (m) of the vertical move's move next to the hover point: from it to its
    first target (down), or from its last-but-one target to it (up); the whole segment's
    chord where it has no other target."""
    ends = _tcp(cell, vertical, np.array([0.0, vertical.duration]))
    hover = ends[0] if down else ends[1]
    targets = vertical.targets
    if len(targets) < 2:
        return float(np.linalg.norm(ends[1] - ends[0]))
    other = targets[0] if down else targets[-2]
    return float(np.linalg.norm(other.X_BT[:3, 3] - hover))


def _edge_length(cell, tr, t0: float, t1: float) -> float:
    """TCP path length (m) of the transfer between t0 and t1 (sampled)."""
    p = _tcp(cell, tr, np.linspace(t0, t1, SAMPLES + 1))
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())


def _corner(cell, limits, into, out_of, t_in: tuple, t_out: tuple, hover: np.ndarray,
            zone: float, cap: float) -> float:
    """Saving (s) of a corner of radius `zone` at `hover` between the move `into` (over its
    times t_in, ending at the hover point) and `out_of` (over t_out, starting there): from
    the last time `into` is farther than the zone to the first time `out_of` is."""
    t = np.linspace(*t_in, SAMPLES + 1)
    p = _tcp(cell, into, t)
    far = np.flatnonzero(np.linalg.norm(p - hover, axis=1) > zone)
    e = far[-1] if len(far) else 0
    t_e, p_e = float(t[e]), p[e]
    t = np.linspace(*t_out, SAMPLES + 1)
    p = _tcp(cell, out_of, t)
    far = np.flatnonzero(np.linalg.norm(p - hover, axis=1) > zone)
    x = far[0] if len(far) else SAMPLES
    t_x, p_x = float(t[x]), p[x]
    move = between_states(_state(into, t_e), _state(out_of, t_x), limits)
    if move is None:
        return 0.0
    chord = float(np.linalg.norm(p_x - p_e))
    return max(0.0, into.duration - t_e + t_x - max(move.duration, chord / cap))


def hover_savings(cell, program, zones, progress: bool = True):
    """Per hover stop, (is a hop, saving in s at each zone in m): into descents, and out of
    lifts (module doc)."""
    limits = MoveLimits.for_arm(cell.arm)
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
        cap = cell.motion.travel_speed
        if descent is not None:
            hover = _tcp(cell, descent, np.zeros(1))[0]
            half = min(_edge_length(cell, tr, t_last, tr.duration),
                       _first_move(cell, descent, down=True)) / 2
            speed = min(cap, descent.targets[0].speed) if descent.targets else cap
            into.append((hop, *(_corner(cell, limits, tr, descent, (t_last, tr.duration),
                                        (0.0, descent.duration), hover, min(z, half), speed)
                                for z in zones)))
        if lift is not None:
            hover = _tcp(cell, lift, np.array([lift.duration]))[0]
            half = min(_edge_length(cell, tr, 0.0, t_first),
                       _first_move(cell, lift, down=False)) / 2
            speed = min(cap, lift.targets[-1].speed) if lift.targets else cap
            out_of.append((hop, *(_corner(cell, limits, lift, tr, (0.0, lift.duration),
                                          (0.0, t_first), hover, min(z, half), speed)
                                  for z in zones)))
    width = 1 + len(zones)
    return np.array(into).reshape(-1, width), np.array(out_of).reshape(-1, width)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--strokes", type=Path, default=HERE / "examples" / "portrait_250.csv")
    parser.add_argument("--zones", type=float, nargs="+", default=[2.0, 5.0, 10.0],
                        help="zone radii, mm (default 2 5 10)")
    parser.add_argument("--workers", type=int, default=None)
    args = parser.parse_args()
    import bristle
    from bristle.job import JobOptions

    cell = load_cell(None)
    plan = bristle.make_plan(args.strokes)
    program = bristle.plan_motion(plan, options=JobOptions(workers=args.workers))
    into, out_of = hover_savings(cell, program, [z * 1e-3 for z in args.zones])
    cycle = program.cycle_time
    bound = sum(cycle_lower_bounds(program, cell)[1].values())
    flown = bound_without_hover_stops(cell, program)
    print(f"{args.strokes.name}: cycle {cycle:.1f} s; lower bound at own speeds {bound:.1f} s "
          f"(cycle / bound {cycle / bound:.3f}), {flown:.1f} s with the hover points not at rest")
    print(f"{'hover stops, s saved with zones of':<40}{'stops':>7}"
          + "".join(f"{f'{z:g} mm':>10}" for z in args.zones))
    for name, rows in (("transfer into a descent", into), ("lift into a transfer", out_of)):
        for kind, mask in (("hop", rows[:, 0] == 1), ("station trip", rows[:, 0] == 0)):
            print(f"{name + ', ' + kind:<40}{mask.sum():>7}"
                  + "".join(f"{rows[mask, 1 + k].sum():>10.1f}" for k in range(len(args.zones))))
    both = np.concatenate([into, out_of])
    for k, z in enumerate(args.zones):
        saved = both[:, 1 + k].sum()
        left = cycle - saved
        print(f"zones of {z:g} mm: {saved:.1f} s ({100 * saved / cycle:.1f} % of the cycle, "
              f"median {np.median(both[:, 1 + k]):.3f} s a stop); cycle / bound "
              f"{left / bound:.3f} against today's bound, {left / flown:.3f} against the "
              "bound without hover stops")


if __name__ == "__main__":
    main()
