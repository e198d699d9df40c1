"""The one form of every brush motion that is not a transfer: strokes and primitives alike.

A `ToolMotion` is a polyline of TCP poses, split into pieces at stops (fine points) where
the arm comes to rest, each piece with its TCP speed and phase, and optionally a dwell at a
stop. The motion planner solves IK along the whole motion at once (one arm configuration
for it), times it with one TOPP-RA problem and cuts it into program segments at the stops.
Strokes become tool motions in `planner.motion.toolpath`, dips, wipes, washes and dries in
`planner.motion.primitives`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell.contact import Contact
from planner.motion.program import Phase


@dataclass(frozen=True)
class ToolMotion:
    """TCP poses (M, 4, 4) in the base frame, in order; the arm rests at `stops` (indices,
    first and last included); piece j runs from stops[j] to stops[j + 1] at `speeds[j]` in
    `phases[j]`; `dwells[j]` seconds are spent standing at stops[j]; the bristles may make
    `contact` throughout."""

    X_BT: np.ndarray
    stops: tuple[int, ...]
    phases: tuple[Phase, ...]
    speeds: tuple[float, ...]
    dwells: tuple[float, ...]
    contact: Contact

    def __post_init__(self) -> None:
        n = len(self.stops) - 1
        if (n < 1 or self.stops[0] != 0 or self.stops[-1] != len(self.X_BT) - 1
                or np.any(np.diff(self.stops) < 1) or len(self.phases) != n
                or len(self.speeds) != n or len(self.dwells) != n + 1):
            raise ValueError(f"inconsistent tool motion: stops {self.stops}, "
                             f"{len(self.phases)} phases, {len(self.speeds)} speeds, "
                             f"{len(self.dwells)} dwells for {len(self.X_BT)} poses")
