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


@dataclass(frozen=True)
class ToolMotion:
    """TCP poses (M, 4, 4) in the base frame, in order; the arm rests at `stops` (indices,
    first and last included); piece j runs from stops[j] to stops[j + 1] at `speeds[j]` in
    `phases[j]`; `dwells[j]` seconds are spent standing at stops[j]; the bristles may make
    `contact` throughout. `profiles[j]`, where given (not None), is piece j's TCP speed
    limit at each of its poses (stops[j] .. stops[j + 1]), and speeds[j] its largest value."""

    X_BT: np.ndarray
    stops: tuple[int, ...]
    phases: tuple[Phase, ...]
    speeds: tuple[float, ...]
    dwells: tuple[float, ...]
    contact: Contact
    profiles: tuple[np.ndarray | None, ...] = ()  # () = none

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
    hover pose at the end. With the cell's `slow_height` below its approach height, the
    approach stops that high over the touch-down point and only the rest runs at approach
    speed (the lift likewise): the brush meets and leaves the paint slowly but does not crawl
    through the air above it."""
    m = cell.motion
    paint = m.paint_speed if profile is None else float(np.max(profile))
    stops = [0, first, last, len(X_CT) - 1]
    phases = [Phase.APPROACH, Phase.PAINT, Phase.APPROACH]
    speeds = [m.approach_speed, paint, m.approach_speed]
    profiles = [None, profile, None]
    if m.slow_height is not None and m.slow_height < m.approach_height - 1e-9:
        down, up = X_CT[0].copy(), X_CT[-1].copy()
        down[2, 3] = up[2, 3] = m.slow_height
        X_CT = np.concatenate([X_CT[:1], down[None], X_CT[1:-1], up[None], X_CT[-1:]])
        stops = [0, 1, first + 1, last + 1, len(X_CT) - 2, len(X_CT) - 1]
        phases = [Phase.APPROACH] * 2 + [Phase.PAINT] + [Phase.APPROACH] * 2
        speeds = [m.travel_speed] + speeds + [m.travel_speed]
        profiles = [None] + profiles + [None]
    return ToolMotion(cell.canvas.X_BC @ X_CT, tuple(stops), tuple(phases), tuple(speeds),
                      (0.0,) * len(stops), CANVAS,
                      tuple(profiles) if profile is not None else ())
