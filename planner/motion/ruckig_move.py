"""Jerk-limited joint moves with Ruckig: rest-to-rest, phase-synchronised, chained.

Phase synchronisation makes every joint follow the same normalised profile, so a move is
the straight joint-space segment between its ends: the edge the collision check validated
is the path the arm takes (and the path an ABB controller takes for `MoveAbsJ ... fine`,
whose axes start and stop together).

Multi-waypoint moves are chains of rest-to-rest segments (the free Ruckig plans no
intermediate waypoints offline). We chose stops over via velocities on purpose: a
segment that starts or ends moving cannot be phase-synchronised in general (its boundary
velocity is not along the segment), so it would leave the validated edge and the path
between waypoints would be whatever the timing produced; and blending at via points in
the robot program would let the controller cut corners on a path nobody checked. The
cost is one stop per via point (a few tenths of a second); only the fallbacks of
`planner.motion.transfer` have via points, and shortcutting keeps them few.

Limits: the arm's joint speeds and accelerations (`cell.arm`; the accelerations are our
conservative assumption, ABB publishes none) and a jerk that builds the full acceleration
in `cell.arm.JERK_TIME` (also an assumption, deliberately gentle).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Sequence

import numpy as np

from cell.arm import JERK_TIME, ArmModel


@dataclass(frozen=True)
class MoveLimits:
    """Per-joint limits of a move: speed (rad/s), acceleration (rad/s^2), jerk (rad/s^3)."""

    max_velocity: np.ndarray
    max_acceleration: np.ndarray
    max_jerk: np.ndarray

    def __post_init__(self) -> None:
        for name in ("max_velocity", "max_acceleration", "max_jerk"):
            value = np.array(getattr(self, name), dtype=float)
            if value.shape != (6,) or not np.all(np.isfinite(value)) or np.any(value <= 0):
                raise ValueError(f"MoveLimits.{name} must be 6 positive finite numbers, "
                                 f"got {getattr(self, name)!r}")
            value.setflags(write=False)
            object.__setattr__(self, name, value)

    @classmethod
    def for_arm(cls, arm: ArmModel, velocity_fraction: float = 1.0,
                acceleration_fraction: float = 1.0, jerk_time: float = JERK_TIME) -> "MoveLimits":
        """The arm's limits scaled by fractions in (0, 1]; jerk from `jerk_time` (s)."""
        for name, value in (("velocity_fraction", velocity_fraction),
                            ("acceleration_fraction", acceleration_fraction)):
            if not 0.0 < value <= 1.0:
                raise ValueError(f"{name} must be in (0, 1], got {value}")
        if not jerk_time > 0.0:
            raise ValueError(f"jerk_time must be > 0 s, got {jerk_time}")
        acceleration = arm.max_acceleration * acceleration_fraction
        return cls(arm.max_velocity * velocity_fraction, acceleration, acceleration / jerk_time)

    def with_velocity(self, max_velocity: np.ndarray) -> "MoveLimits":
        return replace(self, max_velocity=max_velocity)


def rest_to_rest(q0: np.ndarray, q1: np.ndarray, limits: MoveLimits):
    """The time-optimal phase-synchronised ruckig.Trajectory from rest at q0 to rest at q1."""
    import ruckig

    inp = ruckig.InputParameter(6)
    inp.current_position, inp.target_position = list(map(float, q0)), list(map(float, q1))
    inp.max_velocity = limits.max_velocity.tolist()
    inp.max_acceleration = limits.max_acceleration.tolist()
    inp.max_jerk = limits.max_jerk.tolist()
    inp.synchronization = ruckig.Synchronization.Phase
    trajectory = ruckig.Trajectory(6)
    result = ruckig.Ruckig(6).calculate(inp, trajectory)
    if result not in (ruckig.Result.Working, ruckig.Result.Finished):
        raise ValueError(f"Ruckig found no move from {np.round(q0, 4).tolist()} to "
                         f"{np.round(q1, 4).tolist()} under {limits}: {result}")
    return trajectory


class MoveChain:
    """A JointTrajectory made of rest-to-rest Ruckig segments through `waypoints`, under
    `limits` (one MoveLimits per segment). It pickles as waypoints and limits (Ruckig's
    trajectories do not pickle) and is planned again, identically, when unpickled: that is
    how transfers planned in worker processes come back."""

    def __init__(self, waypoints: np.ndarray, segments: Sequence,
                 limits: Sequence[MoveLimits]):
        self.waypoints = np.array(waypoints, dtype=float)
        self.waypoints.setflags(write=False)
        if not len(segments) == len(limits) == len(self.waypoints) - 1:
            raise ValueError(f"{len(self.waypoints)} waypoints need {len(self.waypoints) - 1} "
                             f"segments and limits, got {len(segments)} and {len(limits)}")
        self.limits = tuple(limits)
        self.segment_durations = np.array([s.duration for s in segments], dtype=float)
        self.starts = np.concatenate([[0.0], np.cumsum(self.segment_durations)])
        self._phases = _phase_table(segments, self.starts)

    @property
    def duration(self) -> float:
        return float(self.starts[-1])

    def eval(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Positions, velocities, accelerations (len(t), 6); exact waypoints, at rest, at
        the segment ends. From Ruckig's own phase tables: constant jerk in each phase."""
        t = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.duration)
        start, p, v, a, j = self._phases
        k = np.empty((6, len(t)), dtype=int)
        for d in range(6):
            k[d] = np.searchsorted(start[d], t, side="right") - 1
        rows = np.arange(6)[:, None]
        tau = t[None] - start[rows, k]
        p, v, a, j = p[rows, k], v[rows, k], a[rows, k], j[rows, k]
        q = p + tau * (v + tau * (a / 2 + tau * j / 6))
        qd = v + tau * (a + tau * j / 2)
        qdd = a + tau * j
        at_end = np.flatnonzero(np.isin(t, self.starts))
        q, qd, qdd = q.T, qd.T, qdd.T
        q[at_end] = self.waypoints[np.searchsorted(self.starts, t[at_end])]
        qd[at_end] = qdd[at_end] = 0.0
        return q, qd, qdd

    def __reduce__(self):
        return move_chain, (self.waypoints, self.limits)


def move_chain(waypoints: np.ndarray, limits: MoveLimits | Sequence[MoveLimits]) -> MoveChain:
    """Rest-to-rest moves through (K, 6) waypoints; one MoveLimits, or one per segment."""
    waypoints = np.asarray(waypoints, dtype=float)
    if waypoints.ndim != 2 or waypoints.shape[1] != 6 or len(waypoints) < 1:
        raise ValueError(f"waypoints must have shape (K >= 1, 6), got {waypoints.shape}")
    if not np.all(np.isfinite(waypoints)):
        raise ValueError("waypoints must be finite")
    per_segment = ([limits] * (len(waypoints) - 1) if isinstance(limits, MoveLimits)
                   else list(limits))
    if len(per_segment) != len(waypoints) - 1:
        raise ValueError(f"{len(waypoints) - 1} segments need as many MoveLimits, "
                         f"got {len(per_segment)}")
    return MoveChain(waypoints, [rest_to_rest(a, b, lim) for a, b, lim
                                 in zip(waypoints[:-1], waypoints[1:], per_segment)],
                     per_segment)


def _phase_table(segments: Sequence, starts: np.ndarray):
    """Per joint, every constant-jerk phase of every segment in time order: start time,
    position, velocity and acceleration there, and jerk, each (6, phases). Rest-to-rest
    moves have no brake or pre-acceleration phases (Ruckig adds those only when a move
    starts outside the limits); one that had would be evaluated wrongly, so it is refused."""
    if not segments:
        return (np.zeros((6, 1)),) * 5
    start, p, v, a, j = ([[] for _ in range(6)] for _ in range(5))
    for t0, seg in zip(starts, segments):
        for d, prof in enumerate(seg.profiles[0]):
            if prof.brake.duration > 0.0 or prof.accel.duration > 0.0:
                raise RuntimeError("a rest-to-rest Ruckig move has a brake or pre-acceleration "
                                   "phase")
            start[d] += list(t0 + np.concatenate([[0.0], np.cumsum(prof.t[:-1])]))
            p[d] += list(prof.p[:-1])
            v[d] += list(prof.v[:-1])
            a[d] += list(prof.a[:-1])
            j[d] += list(prof.j)
    return tuple(np.array(x, dtype=float) for x in (start, p, v, a, j))
