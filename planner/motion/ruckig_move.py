"""Jerk-limited joint moves with Ruckig: rest-to-rest, phase-synchronised, chained, blended.

Phase synchronisation makes every joint follow the same normalised profile, so a move is
the straight joint-space segment between its ends: the edge the collision check validated
is the path the arm takes (and the path an ABB controller takes for `MoveAbsJ ... fine`,
whose axes start and stop together).

Multi-waypoint moves are chains of rest-to-rest segments (the free Ruckig plans no
intermediate waypoints offline). Where a via point flies by (`Blend`: its corner is
certified free, `planner.motion.corners`), the chain leaves the edge in before the via
point and joins the edge out after it by one Ruckig move between the two states, time-
rather than phase-synchronised, so it is not straight: it is kept only inside the box its
corner was certified for, and the transfer certifies it on its own too. A stop costs a
few tenths of a second; a blend saves 0.1-0.2 s of it.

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
    result = _calculate(inp, trajectory)
    if result not in (ruckig.Result.Working, ruckig.Result.Finished):
        raise ValueError(f"Ruckig found no move from {np.round(q0, 4).tolist()} to "
                         f"{np.round(q1, 4).tolist()} under {limits}: {result}")
    return trajectory


def _calculate(inp, trajectory):
    """Ruckig's calculate; a result code its Python binding's enum lacks (0.19.4: -101, the
    duration out of range) is returned as that number instead of raised as a ValueError."""
    import ruckig

    try:
        return ruckig.Ruckig(6).calculate(inp, trajectory)
    except ValueError as exc:
        if "is not a valid Result" not in str(exc):
            raise
        return int(str(exc).split()[0])


#: rad: a blend's farthest point is often where it leaves or joins an edge, at the box's
#: edge, which the arithmetic puts up to a few 1e-15 rad outside (well under the 1e-9 that
#: `transfer`'s check of the samples allows, so a blend kept here passes it)
BOX_ROUNDING = 1e-12


@dataclass(frozen=True)
class Blend:
    """A fly-by at a via point: the chain leaves the edge in at fraction s_in of it and
    joins the edge out at fraction s_out, and may go no farther from the via point than
    `half` (rad, per joint: the box its corner was certified for)."""

    s_in: float
    s_out: float
    half: np.ndarray


class MoveChain:
    """A JointTrajectory made of Ruckig moves through `waypoints`, under `limits` (one
    MoveLimits per segment): rest-to-rest segments, and where a via point has a Blend that
    paid off, a move from the state at s_in on the edge in to the state at s_out on the edge
    out instead of the stop (`move_chain`). It pickles as waypoints, limits and blends
    (Ruckig's trajectories do not pickle) and is planned again, identically, when unpickled:
    that is how transfers planned in worker processes come back.

    pieces: (t0, t1, kind, k) in time order, kind "edge" (on edge k, waypoints k -> k + 1)
    or "corner" (the blend around via point k). starts: the time of each waypoint, where the
    chain is at rest on it; for a blended via point, when its corner piece starts."""

    def __init__(self, waypoints: np.ndarray, limits: Sequence[MoveLimits], blends: Sequence,
                 pieces: Sequence):
        self.waypoints = np.array(waypoints, dtype=float)
        self.waypoints.setflags(write=False)
        self.limits, self.blends = tuple(limits), tuple(blends)
        spans = [t_to - t_from for _, t_from, t_to, _, _ in pieces]
        t0 = np.concatenate([[0.0], np.cumsum(spans)])
        self.pieces = tuple((float(a), float(b), kind, k)
                            for a, b, (_, _, _, kind, k) in zip(t0[:-1], t0[1:], pieces))
        starts, rest = [0.0], [0]
        for t_a, t_b, kind, k in self.pieces:
            if kind == "corner":
                starts.append(t_a)
            elif not (k + 1 < len(self.waypoints) - 1 and self.blends[k]):
                starts.append(t_b)
                rest.append(k + 1)
        self.starts = np.array(starts)
        self._rest = np.array(rest)  # the waypoints the chain stops at
        self._rest_t = self.starts[self._rest]
        self._phases = _phase_table(pieces, t0)

    @property
    def duration(self) -> float:
        return float(self.pieces[-1][1]) if self.pieces else 0.0

    def eval(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Positions, velocities, accelerations (len(t), 6); exact waypoints, at rest, where
        the chain stops. From Ruckig's own phase tables: constant jerk in each phase."""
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
        q, qd, qdd = q.T, qd.T, qdd.T
        at_rest = np.isin(t, self._rest_t)
        q[at_rest] = self.waypoints[self._rest[np.searchsorted(self._rest_t, t[at_rest])]]
        qd[at_rest] = qdd[at_rest] = 0.0
        return q, qd, qdd

    def __reduce__(self):
        return move_chain, (self.waypoints, self.limits, self.blends)


def rest_to_rest_moves(waypoints: np.ndarray, limits: Sequence[MoveLimits]) -> list:
    """`rest_to_rest` along every segment of (K, 6) waypoints, one MoveLimits each."""
    return [rest_to_rest(a, b, lim) for a, b, lim in zip(waypoints[:-1], waypoints[1:], limits)]


def move_chain(waypoints: np.ndarray, limits: MoveLimits | Sequence[MoveLimits],
               blends: Sequence[Blend | None] = (), segments: Sequence | None = None
               ) -> MoveChain:
    """Moves through (K, 6) waypoints; one MoveLimits, or one per segment. `blends`: per via
    point (K - 2 of them, or none), a Blend or None. A blend is kept where Ruckig's move
    between its two states (`_corner`'s limits) stays in its box (Ruckig's exact position
    extrema) and takes less time than the stop; else the
    chain stops there (the Blend is then None in `MoveChain.blends`). `segments`: the
    `rest_to_rest_moves` of these waypoints and limits, when already made."""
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
    vias = max(len(waypoints) - 2, 0)
    blends = list(blends) or [None] * vias
    if len(blends) != vias:
        raise ValueError(f"{len(waypoints)} waypoints have {vias} via points, got "
                         f"{len(blends)} blends")
    segments = segments or rest_to_rest_moves(waypoints, per_segment)
    corners = [None] * vias
    for k, blend in enumerate(blends):
        if blend is not None:
            corners[k] = _corner(waypoints[k + 1], segments[k], segments[k + 1],
                                 per_segment[k], per_segment[k + 1], blend)
    for k in range(1, vias):  # two corners may not share an edge's time
        if corners[k - 1] and corners[k] and corners[k - 1][2] > corners[k][1]:
            corners[k] = None
    pieces, t_from = [], 0.0
    for k, seg in enumerate(segments):
        after = corners[k] if k < vias else None
        t_to = after[1] if after else seg.duration
        pieces.append((seg, t_from, t_to, "edge", k))
        if after:
            pieces.append((after[0], 0.0, after[0].duration, "corner", k + 1))
        t_from = after[2] if after else 0.0
    kept = [blend if corner else None for blend, corner in zip(blends, corners)]
    return MoveChain(waypoints, per_segment, kept, pieces)


def between_states(start, end, limits: MoveLimits):
    """The time-synchronised Ruckig move from state `start` to state `end` (each position,
    velocity and acceleration, 6 values apiece) under `limits`, or None where Ruckig refuses
    a state or finds no move."""
    import ruckig

    inp = ruckig.InputParameter(6)
    inp.current_position, inp.current_velocity, inp.current_acceleration = (
        [float(x) for x in v] for v in start)
    inp.target_position, inp.target_velocity, inp.target_acceleration = (
        [float(x) for x in v] for v in end)
    inp.max_velocity = limits.max_velocity.tolist()
    inp.max_acceleration = limits.max_acceleration.tolist()
    inp.max_jerk = limits.max_jerk.tolist()
    inp.synchronization = ruckig.Synchronization.Time
    move = ruckig.Trajectory(6)
    try:
        result = _calculate(inp, move)
    except ruckig.RuckigError:
        return None
    return move if result in (ruckig.Result.Working, ruckig.Result.Finished) else None


def _corner(v: np.ndarray, into, out_of, lim_in: MoveLimits, lim_out: MoveLimits,
            blend: Blend):
    """(Ruckig's move, time it leaves `into`, time it joins `out_of`) for a Blend at via
    point v, or None where Ruckig has none (a stop there instead), it would leave the box
    or save no time."""
    t_in = _time_at(into, blend.s_in)
    t_out = _time_at(out_of, blend.s_out)
    (p0, v0, a0), (p1, v1, a1) = into.at_time(t_in), out_of.at_time(t_out)
    # The slower segment's speeds (those keep the TCP under its cap along that edge), but
    # a joint's own segment's where a state moves it faster; a state at the limit must not
    # read as over it (1e-9: far under the checks' 1e-6).
    cap = np.minimum(lim_in.max_velocity, lim_out.max_velocity)
    cap = np.where(np.abs(v0) > cap, lim_in.max_velocity, cap)
    cap = np.where(np.abs(v1) > cap, np.maximum(cap, lim_out.max_velocity), cap)
    move = between_states((p0, v0, a0), (p1, v1, a1), MoveLimits(
        cap * (1.0 + 1e-9), np.minimum(lim_in.max_acceleration, lim_out.max_acceleration),
        np.minimum(lim_in.max_jerk, lim_out.max_jerk)))
    if move is None or move.duration >= into.duration - t_in + t_out:
        return None
    if any(prof.brake.duration > 0.0 or prof.accel.duration > 0.0 for prof in move.profiles[0]):
        return None
    reach = np.array([max(v[d] - b.min, b.max - v[d]) for d, b in enumerate(move.position_extrema)])
    return (move, t_in, t_out) if np.all(reach <= blend.half + BOX_ROUNDING) else None


def _time_at(move, s: float) -> float:
    """When a phase-synchronised rest-to-rest move is at fraction s of its way (its joint
    that moves farthest decides)."""
    p0, p1 = (np.array(move.at_time(t)[0]) for t in (0.0, move.duration))
    d = int(np.argmax(np.abs(p1 - p0)))
    t = move.get_first_time_at_position(d, float(p0[d] + s * (p1[d] - p0[d])))
    if t is None:
        raise RuntimeError(f"a rest-to-rest move never reaches {s:.3f} of its way")
    return float(t)


def _phase_table(pieces: Sequence, t0: np.ndarray):
    """Per joint, every constant-jerk phase of every piece (Ruckig move, from, to) in time
    order: start time, position, velocity and acceleration there, and jerk, each (6,
    phases); a piece placed at t0 shows its move's [from, to]. A phase cut at `from` starts
    there with its state at that time; phases outside [from, to] start with the piece (before
    it) or with the next one (after it), so the phase that follows them at the same start
    time is the one evaluated. A move with brake or pre-acceleration phases (Ruckig adds
    those only when a move starts outside the limits) would be evaluated wrongly, so it is
    refused."""
    if not pieces:
        return (np.zeros((6, 1)),) * 5
    out = [[], [], [], [], []]
    for at, (move, t_from, t_to, _, _) in zip(t0, pieces):
        profiles = move.profiles[0]
        if any(prof.brake.duration > 0.0 or prof.accel.duration > 0.0 for prof in profiles):
            raise RuntimeError("a Ruckig move has a brake or pre-acceleration phase")
        T = np.array([prof.t for prof in profiles])  # (6, 7)
        p, v, a = (np.array([getattr(prof, n)[:-1] for prof in profiles]) for n in "pva")
        j = np.array([prof.j for prof in profiles])
        end = np.cumsum(T, axis=1)
        begin = end - T
        tau = np.clip(t_from - begin, 0.0, T)  # into the phase where `from` falls
        out[0].append(at + (np.clip(begin, t_from, t_to) - t_from))  # the cut phase at `at`
        out[1].append(p + tau * (v + tau * (a / 2 + tau * j / 6)))
        out[2].append(v + tau * (a + tau * j / 2))
        out[3].append(a + tau * j)
        out[4].append(j)
    return tuple(np.concatenate(x, axis=1) for x in out)
