"""The planner's cycle time beside the program as written, phase by phase, and why they differ.

Two models time one program. The planner times its own trajectories: TOPP-RA along every
path (strokes, approaches, dips, wipes, washes, dries), which limits joint speed and
acceleration and ramps at each rest as if with the jerk limit, and jerk-limited Ruckig
moves for the transfers between them. The verifier reads only what the program states
(`postprocess.rapid.cycle_time`): each move's programmed speed, S-curve ramps at every
`fine` stop, and between zoned moves the accelerations each move's joints allow, with a
look-ahead that brakes in time (but no slowing in a zone's corner). A
controller runs the program as written, its speeds, zones and stops, with its own
acceleration and jerk; bristle knows those only as the cell's assumptions (`cell.arm`), so
the as-written figure is the one that models what the controller is given, and neither is
the controller's own.

The verifier's fresh run is the program's first move (to jHome, where the program assumes
the arm starts, so 0 s) and then one move per planned target, in order; each is matched by
configuration. A dwell is a WaitTime, its planned seconds rounded as the program writes
them.

The reason given for a phase is the likely one, from how the planner times it and the sign
of the difference. On portrait_250 the cycles agree within 1.5 %: the approach reads 6 %
slower as written (S-curves at both ends of each ramp), the transfers 5 % faster (the
zones); on the astronaut of the README's job the paint reads 12 % faster (the planner
slows at the wrist's turns between moves), the cycle 3.2 %.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.motion.program import Phase, Program

_MATCH = 1e-3  # rad: a move and a planned target are the same configuration

#: Why the two models differ: the reason shown in a phase's row, and its note.
_REASONS = {
    "S-curve ramps": "at a stop the program's model ramps with the jerk limit where the "
                     "acceleration builds up and where it ends (an S-curve, as a controller "
                     "does); the planner's timing limits the jerk only where the arm leaves "
                     "or comes to rest, so on the short moves between stops it is quicker",
    "slower paths": "along a path the planner slows where joint accelerations bind (tight "
                    "turns, the wrist turning); the program's model accelerates along each "
                    "move within its joints' limits but not for the turns between moves, and "
                    "a controller has to slow there too, so for such a phase the planner's "
                    "figure is the likelier",
    "both jerk-limited": "transfers: the planner's Ruckig moves and the program's model "
                         "both ramp with the jerk limit at every stop",
    "fly-by": "transfers: through a zone the program's model keeps the TCP's speed, the "
              "planner blends with the jerk limit (and stops where its own blend would not "
              "keep the limits); a controller slows in the corner as its path planner "
              "needs, so the truth lies between",
    "as planned": "WaitTime: the planned dwell, as written",
}


@dataclass(frozen=True)
class PhaseTime:
    phase: str
    planned: float  # s, the planner's segments
    as_written: float  # s, the verifier's reading of their moves and waits
    moves: int
    stops: int  # moves that end at a fine point

    @property
    def difference(self) -> float:
        return self.as_written - self.planned


def phase_times(program: Program, moves) -> list[PhaseTime] | None:
    """Per phase (in Phase order), the planner's time and the program's as written; `moves`
    are the verifier's fresh-run moves (`VerifiedMove`, with seconds). None when they are
    not jHome and then the planned targets one by one (nothing to compare)."""
    targets = [t for seg in program.segments for t in seg.targets]
    if len(moves) != len(targets) + 1 or not all(
            _same(m.q, t.q) for m, t in zip(moves[1:], targets)):
        return None
    seconds = iter(m.seconds for m in moves[1:])
    planned = {p: 0.0 for p in Phase}
    written = {p: 0.0 for p in Phase}
    counts = {p: [0, 0] for p in Phase}
    for seg in program.segments:
        planned[seg.phase] += seg.duration
        if not seg.targets:  # a dwell, written as WaitTime with 3 decimals
            written[seg.phase] += round(seg.duration, 3)
        for t in seg.targets:
            written[seg.phase] += next(seconds)
            counts[seg.phase][0] += 1
            counts[seg.phase][1] += t.zone is None
    return [PhaseTime(p.value, planned[p], written[p], *counts[p]) for p in Phase
            if planned[p] > 0 or written[p] > 0]


def _same(q, q_planned) -> bool:
    return q is not None and float(np.abs(np.asarray(q) - q_planned).max()) < _MATCH


def phase_table(rows: list[PhaseTime]) -> str:
    """The comparison as text for the report: a row per phase with its likely reason, the
    reasons' notes, and which figure models the controller."""
    lines = [f"{'phase':14s} {'planned':>9s} {'as written':>11s} {'difference':>11s} "
             f"{'moves':>6s} {'stops':>6s}  likely reason"]
    used = []
    for r in rows:
        why = _reason(r)
        if why and why not in used:
            used.append(why)
        lines.append(f"{r.phase:14s} {r.planned:9.1f} {r.as_written:11.1f} "
                     f"{_signed(r.difference, r.planned):>11s} {r.moves:6d} {r.stops:6d}  {why}")
    planned = sum(r.planned for r in rows)
    written = sum(r.as_written for r in rows)
    lines.append(f"{'cycle':14s} {planned:9.1f} {written:11.1f} "
                 f"{_signed(written - planned, planned):>11s}")
    lines += [f"  {why}: {_REASONS[why]}" for why in used]
    lines.append("A controller runs the program as written (its speeds, zones and stops) with "
                 "its own acceleration and jerk; the as-written figure models that, with the "
                 "cell's assumed limits (cell.arm).")
    return "\n".join(lines)


def _reason(r: PhaseTime) -> str:
    if r.phase == Phase.TRAVEL.value:
        return "both jerk-limited" if r.stops == r.moves else "fly-by"
    if r.moves == 0:
        return "as planned"
    return "S-curve ramps" if r.difference > 0 else "slower paths"


def _signed(d: float, base: float) -> str:
    return f"{d:+.1f}" + (f" {100 * d / base:+.0f}%" if base > 0 else "")
