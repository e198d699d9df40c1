"""The timed program: the plan's operations, each with the robot motion that does it.

This is what `bristle simulate` reports and animates, what the RAPID post writes and what
the verifier compares against. A program is a sequence of `TimedOp`s: the plan's operation
(`planner.ordering.operations`, unchanged) and its segments, so every later stage knows
what each motion is for from the operation's type, never from a name. Each segment carries
both the joint trajectory the timing stage computed (for simulation and limit checks) and
the targets a robot program states (for the post): the same motion seen at two levels.
"""

from __future__ import annotations

import enum
import functools
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from cell.contact import Contact
from planner.ordering.operations import Operation


class Phase(enum.Enum):
    """What the arm does in a segment: the rows of the cycle-time breakdown and the roles of
    the program's speeds. Each operation kind has its own phase; a stroke's motion is
    painting where the brush is on the canvas and approach above it."""

    PAINT = "paint"
    APPROACH = "approach"
    DIP = "dip"
    WIPE = "wipe"
    WASH = "wash"
    DRY = "dry"
    TRAVEL = "travel"
    CANVAS_CHANGE = "canvas change"  # at home while the operator puts up a fresh canvas (0 s)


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
    """A stretch of motion with one phase and one contact rule."""

    phase: Phase
    t0: float  # start time in the program, s
    trajectory: JointTrajectory
    targets: tuple[Target, ...]  # the program's view of this segment, in order
    contact: Contact  # what the bristles may touch during it (see cell.contact)

    @property
    def duration(self) -> float:
        return float(self.trajectory.duration)

    @property
    def t1(self) -> float:
        return self.t0 + self.duration

    def at(self, t0: float) -> "Segment":
        """The same motion starting at program time t0."""
        return Segment(self.phase, t0, self.trajectory, self.targets, self.contact)


@dataclass(frozen=True, eq=False)
class TimedOp:
    """One operation of the plan (or a transfer the motion stage added: the way from and back
    home) and the segments that do it, in order."""

    op: Operation
    segments: tuple[Segment, ...]
    method: str = ""  # how a transfer was planned ("direct", "lift-over", "rrt"), for reports
    slowdown: float = 1.0  # a replay: the factor its recorded timing was stretched by (>= 1)

    @property
    def t0(self) -> float:
        return self.segments[0].t0

    @property
    def t1(self) -> float:
        return self.segments[-1].t1

    @property
    def targets(self) -> tuple[Target, ...]:
        return tuple(t for seg in self.segments for t in seg.targets)

    def q_start(self) -> np.ndarray:
        """The configuration the operation starts from (its first trajectory at t = 0)."""
        q, _, _ = self.segments[0].trajectory.eval(np.zeros(1))
        return np.asarray(q, dtype=float)[0]

    def q_end(self) -> np.ndarray:
        last = self.segments[-1]
        q, _, _ = last.trajectory.eval(np.array([last.duration]))
        return np.asarray(q, dtype=float)[0]


@dataclass(frozen=True, eq=False)
class Program:
    """The timed painting program for one stroke file in one cell."""

    ops: tuple[TimedOp, ...]
    source: str = ""  # the stroke file
    source_sha256: str = ""
    cell_name: str = ""
    notes: tuple[str, ...] = field(default_factory=tuple)  # diagnostics worth keeping
    #: wall seconds of the motion stage's parts, in order, for the job's time by stage
    stage_seconds: tuple[tuple[str, float], ...] = ()

    @functools.cached_property
    def segments(self) -> tuple[Segment, ...]:
        """Every segment of every operation, in time order."""
        return tuple(seg for timed in self.ops for seg in timed.segments)

    @property
    def cycle_time(self) -> float:
        segments = self.segments
        return segments[-1].t1 - segments[0].t0 if segments else 0.0

    def breakdown(self) -> dict[Phase, float]:
        """Seconds spent in each phase, in Phase order."""
        out = dict.fromkeys(Phase, 0.0)
        for seg in self.segments:
            out[seg.phase] += seg.duration
        return out
