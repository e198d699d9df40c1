"""The one form of every brush motion that is not a transfer: strokes and primitives alike.

A `ToolMotion` is a polyline of TCP poses, split into pieces at stops (fine points) where
the arm comes to rest, each piece with its TCP speed (or a speed at each of its poses: a
replayed human motion's recorded speed) and phase, and optionally a dwell at a stop. The
motion planner solves IK along the whole motion at once (one arm configuration for it),
times it with one TOPP-RA problem and cuts it into program segments at the stops.
Strokes become tool motions in `planner.motion.toolpath`, replayed motions in
`planner.motion.replay_motion` (both through `canvas_motion`), dips, wipes, washes and dries
in `planner.motion.primitives`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell.contact import CANVAS, Contact
from cell.layout import Cell
from planner.motion.program import Phase

SPEED_STEP = 0.001  # m over which the approach's speed steps from travel to approach speed


@dataclass(frozen=True)
class ToolMotion:
    """TCP poses (M, 4, 4) in the base frame, in order; the arm rests at `stops` (indices,
    first and last included); piece j runs from stops[j] to stops[j + 1] at `speeds[j]` in
    `phases[j]`; `dwells[j]` seconds are spent standing at stops[j]; the bristles may make
    `contact` throughout. `profiles[j]`, where given (not None), is piece j's TCP speed
    limit at each of its poses (stops[j] .. stops[j + 1]), and speeds[j] its largest value.
    `flown`: the poses of the corners the arm flies through (`primitives._rounded`), whose
    targets state the speed the timing gives the move into them, where that is slower than
    the piece's: no controller turns a 2 mm corner at travel speed."""

    X_BT: np.ndarray
    stops: tuple[int, ...]
    phases: tuple[Phase, ...]
    speeds: tuple[float, ...]
    dwells: tuple[float, ...]
    contact: Contact
    profiles: tuple[np.ndarray | None, ...] = ()  # () = none
    flown: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        n = len(self.stops) - 1
        if (n < 1 or self.stops[0] != 0 or self.stops[-1] != len(self.X_BT) - 1
                or np.any(np.diff(self.stops) < 1) or len(self.phases) != n
                or len(self.speeds) != n or len(self.dwells) != n + 1
                or len(self.profiles) not in (0, n)):
            raise ValueError(f"inconsistent tool motion: stops {self.stops}, "
                             f"{len(self.phases)} phases, {len(self.speeds)} speeds, "
                             f"{len(self.dwells)} dwells, {len(self.profiles)} profiles for "
                             f"{len(self.X_BT)} poses")
        if any(not 0 < k < len(self.X_BT) - 1 or k in self.stops for k in self.flown):
            raise ValueError(f"tool motion: flown poses {self.flown} must lie between its "
                             f"stops {self.stops}")
        for j, v in enumerate(self.profiles):
            if v is not None and len(v) != self.stops[j + 1] - self.stops[j] + 1:
                raise ValueError(f"tool motion piece {j}: {len(v)} profile speeds for "
                                 f"{self.stops[j + 1] - self.stops[j] + 1} poses")

    def profile(self, j: int) -> np.ndarray | None:
        return self.profiles[j] if self.profiles else None


def canvas_motion(cell: Cell, X_CT: np.ndarray, first: int, last: int,
                  profile: np.ndarray | None = None) -> ToolMotion:
    """A motion on the canvas as painting needs it: X_CT (canvas frame) hovers over the start
    (pose 0), comes down at approach speed to pose `first`, paints through pose `last` (at the
    paint speed, or at `profile`, one speed per pose first .. last) and goes up again to the
    hover pose at the end. With the cell's `slow_height`, only the last slow_height down
    (and the first up) run at approach speed, the rest at travel speed, and the arm does not
    stop where the speed changes (`with_speed_steps`): the brush meets and leaves the paint
    slowly but does not crawl through the air above it."""
    m = cell.motion
    stops = (0, first, last, len(X_CT) - 1)
    phases = (Phase.APPROACH, Phase.PAINT, Phase.APPROACH)
    profiles: list = [None, profile, None]
    if m.slow_height is not None:
        X_CT, at, steps = with_speed_steps(X_CT, stops, m.slow_height, (0, 2),
                                           m.travel_speed, m.approach_speed)
        stops = tuple(int(at[s]) for s in stops)
        profiles = [steps[0], profile, steps[2]]
    speeds = (piece_speed(profiles[0], m.approach_speed), piece_speed(profile, m.paint_speed),
              piece_speed(profiles[2], m.approach_speed))
    return ToolMotion(cell.canvas.X_BC @ X_CT, stops, phases, speeds, (0.0,) * len(stops),
                      CANVAS, tuple(profiles))


def piece_speed(profile: np.ndarray | None, speed: float) -> float:
    """A piece's speed: its profile's largest value, or `speed` where it has none."""
    return speed if profile is None else float(np.max(profile))


def with_speed_steps(X: np.ndarray, stops, slow_z: float, pieces, fast: float, slow: float):
    """The poses X (M, 4, 4) with `speed_step`'s poses inserted in every move of the listed
    pieces that crosses the height slow_z (z in the poses' frame), the new index of each
    pose of X (M,), and per piece its speed profile: `fast` above slow_z, `slow` at and
    below it (None for a piece at one speed, or not listed)."""
    out, at, piece = [X[0]], [0], 0
    for k in range(len(X) - 1):
        if piece in pieces:
            out.extend(speed_step(X[k], X[k + 1], slow_z))
        out.append(X[k + 1])
        at.append(len(out) - 1)
        piece += k + 1 in stops
    out = np.array(out)
    profiles = []
    for j, (a, b) in enumerate(zip(stops[:-1], stops[1:])):
        v = np.where(out[at[a]:at[b] + 1, 2, 3] > slow_z + 1e-9, fast, slow)
        profiles.append(v if j in pieces and np.ptp(v) > 0 else None)
    return out, np.array(at), profiles


def speed_step(X_a: np.ndarray, X_b: np.ndarray, slow_z: float) -> np.ndarray:
    """The poses (K <= 2, 4, 4) to insert on the straight move X_a -> X_b where the speed
    steps between travel and approach speed, in the order of the move: where it crosses the
    height slow_z, and SPEED_STEP further on its upper side (neither where an end is). They
    lie on the move's line with its orientation, so the zones the program gives them cannot
    bend the path: the controller's corner path on a straight line is the line."""
    if (X_a[2, 3] > slow_z) == (X_b[2, 3] > slow_z):
        return np.zeros((0, 4, 4))
    if np.abs(X_a[:3, :3] - X_b[:3, :3]).max() > 1e-9:
        raise ValueError("a move through the slow height must keep the tool's orientation")
    lo, hi = (X_b, X_a) if X_a[2, 3] > X_b[2, 3] else (X_a, X_b)
    d = hi[:3, 3] - lo[:3, 3]
    length = float(np.linalg.norm(d))
    cross = length * (slow_z - lo[2, 3]) / (hi[2, 3] - lo[2, 3])  # from lo, along the move
    at = [s for s in (cross, cross + SPEED_STEP) if 1e-9 < s < length - 1e-9]
    X = np.repeat(lo[None], len(at), axis=0)
    X[:, :3, 3] = lo[:3, 3] + np.outer(np.array(at) / length, d)
    return X if lo is X_a else X[::-1]
