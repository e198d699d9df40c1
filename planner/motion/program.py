"""The timed program: the whole painting as a timeline of robot motion segments.

This is what `bristle simulate` reports and animates, what the RAPID post writes and what
the verifier compares against. Each segment carries both the joint trajectory the timing
stage computed (for simulation and limit checks) and the targets a robot program states
(for the post): the same motion seen at two levels.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

#: Segment kinds, which are also the phases of the cycle-time breakdown.
PHASES = ("painting", "approach", "dipping", "wiping", "washing", "drying", "travel")


class JointTrajectory(Protocol):
    """A time-parameterised joint path (toppra's and ruckig's results are wrapped into this)."""

    @property
    def duration(self) -> float: ...

    def eval(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Joint positions, velocities and accelerations (len(t), 6) at times t in [0, duration]."""
        ...


@dataclass(frozen=True)
class Target:
    """One robot-program target: where the TCP goes, in which configuration, and how.

    `X_BT` is the TCP pose in the robot base frame; `q` the planned configuration (its
    confdata is stated in the program); `move` is "L" (linear TCP motion to it), "J" (joint
    interpolation) or "AbsJ" (joint target, no Cartesian pose); `speed` the TCP speed (m/s)
    for linear moves, `joint_speed_fraction` the fraction of the joint speed limits for joint
    moves; `zone` None = stop exactly (`fine`), else the blend radius in metres.
    """

    X_BT: np.ndarray
    q: np.ndarray
    move: str
    speed: float
    zone: float | None
    joint_speed_fraction: float = 1.0
    in_canvas_frame: bool = True  # state the target in the canvas work object (else base)


@dataclass(frozen=True)
class Segment:
    """A stretch of motion with one purpose and one collision-contact rule."""

    kind: str  # one of PHASES
    t0: float  # start time in the program, s
    trajectory: JointTrajectory
    targets: tuple[Target, ...]  # the program's view of this segment, in order
    contact: str = "none"  # collision-filter set allowed during it (see cell.scene)
    op_index: int = -1  # index of the plan operation it realises
    stroke_index: int = -1  # source stroke index for painting segments, else -1
    label: str = ""  # e.g. the cup name for dips, for reports and routine names

    @property
    def duration(self) -> float:
        return float(self.trajectory.duration)

    @property
    def t1(self) -> float:
        return self.t0 + self.duration


@dataclass(frozen=True)
class Program:
    """The timed painting program for one stroke file in one cell."""

    segments: tuple[Segment, ...]
    source: str = ""  # the stroke file
    source_sha256: str = ""
    cell_name: str = ""
    notes: tuple[str, ...] = field(default_factory=tuple)  # diagnostics worth keeping

    @property
    def cycle_time(self) -> float:
        return self.segments[-1].t1 - self.segments[0].t0 if self.segments else 0.0

    def breakdown(self) -> dict[str, float]:
        """Seconds spent in each phase, in PHASES order."""
        out = {phase: 0.0 for phase in PHASES}
        for seg in self.segments:
            out[seg.kind] += seg.duration
        return out
