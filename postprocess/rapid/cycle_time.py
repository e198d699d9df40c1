"""How long a RAPID program as written takes: a simple model of the controller's moves.

Not the controller's path planner, only its main terms, so a program can be compared with
the plan it came from:

* cruise time of a move: the largest of TCP path length / v_tcp, tool rotation / v_ori
  (linear moves; joint moves ignore v_ori), and for each joint its path length / its top
  speed;
* a move that starts and ends at rest (after or at a `fine` point, or at the program start)
  takes, for its slowest joint, the shortest jerk-limited (S-curve) rest-to-rest time over
  its path length at its share of the cruise speed (its length / the cruise time), its
  acceleration and jerk limits (the closed form Ruckig's one-joint profiles follow): cruise
  plus a full ramp where the move reaches its speed, less where it is too short to;
* moves joined by zones are a run: the TCP speed is continuous from one to the next, each
  move speeds up and slows down at most as its joints allow (its progress at the smallest
  a_j over joint j's path length on it) within its cruise speed, and a look-ahead pass over
  the run brakes in time for slower moves and for the stop at its end. Each stopped end
  of a run adds the jerk's share of its ramp (half the S-curve ramp over half the
  constant-acceleration one, at the top speed the ramp reaches, over however many moves).
  A move without TCP motion (a turn of the tool in place) joins no other: ABB's controller
  makes no corner between it and a TCP move, so a run's end that joins none is a stop;
* a move alone with one stopped end (its other end not at rest but joining nothing, as
  `move_time` of one move) cruises and adds half a ramp at the stop;
* WaitTime adds its time.

Joint speeds and accelerations are the cell's arm limits, and the jerk `cell.arm.JERK_TIME`
(accelerations and jerk are assumptions, see cell.arm); the controller's own dynamic model
will differ, and it also slows in a zone's corner, which this model does not.
"""

from __future__ import annotations

import math

import numpy as np

from cell.arm import ArmModel, ramp_time, rest_to_rest_time

_STILL_TCP = 1e-6  # m: a move whose TCP moves less than this turns the tool in place


def move_time(arm: ArmModel, q_path: np.ndarray, p_path: np.ndarray, angle: float,
              v_tcp: float, v_ori: float, linear: bool, start_at_rest: bool,
              end_at_rest: bool) -> float:
    """Seconds for one move along joint samples q_path (n + 1, 6, the start first) with TCP
    positions p_path (n + 1, 3, m), turning the tool by `angle` (rad); v_tcp in mm/s,
    v_ori in deg/s. An end not at rest is taken at the move's cruise speed."""
    return float(move_times(arm, [q_path], [p_path], [angle], [v_tcp], [v_ori], [linear],
                            [start_at_rest], [end_at_rest])[0])


def move_times(arm: ArmModel, q_paths, p_paths, angles, v_tcp, v_ori, linear, start_at_rest,
               end_at_rest) -> np.ndarray:
    """`move_time` of many moves in one batch, in program order: per move its samples
    (lists of arrays) and one value of each other argument; a move that does not end at
    rest and the next, which does not start at rest, are joined (a zone). (M,) seconds."""
    counts = np.array([len(q) for q in q_paths])
    starts = np.cumsum(counts) - counts
    joint_step = np.abs(np.diff(np.concatenate(q_paths), axis=0))
    tcp_step = np.linalg.norm(np.diff(np.concatenate(p_paths), axis=0), axis=1)
    # A move's steps are rows starts .. starts + counts - 2 of the differences (the row
    # after them joins it to the next move).
    joint_sum = np.vstack([np.zeros(6), np.cumsum(joint_step, axis=0)])
    tcp_sum = np.concatenate([[0.0], np.cumsum(tcp_step)])
    last = starts + counts - 1
    joint_len = joint_sum[last] - joint_sum[starts]  # (M, 6)
    tcp_len = tcp_sum[last] - tcp_sum[starts]
    cruise = np.maximum(tcp_len * 1e3 / np.asarray(v_tcp, float),
                        (joint_len / arm.max_velocity).max(axis=1))
    cruise = np.where(linear, np.maximum(cruise, np.degrees(angles) / np.asarray(v_ori, float)),
                      cruise)
    moving = cruise > 0
    start, end = np.asarray(start_at_rest, bool), np.asarray(end_at_rest, bool)
    tcp_moves = (tcp_len >= _STILL_TCP) & joint_len.any(axis=1) & moving
    joined = ~end[:-1] & ~start[1:] & tcp_moves[:-1] & tcp_moves[1:]
    v = joint_len / np.where(moving, cruise, 1.0)[:, None]  # each joint's cruise speed
    a = arm.max_acceleration
    s_curve = rest_to_rest_time(joint_len, v, a).max(axis=1)  # both ends at rest, alone
    stops = start.astype(int) + end
    seconds = np.where(start & end, s_curve, cruise + 0.5 * _ramp(v, a) * stops)
    after, before = np.append(joined, False), np.insert(joined, 0, False)
    run = after | before
    if run.any():  # a run's ends that join no move are stops (no corner: see the notes)
        start, end = start | (run & ~before), end | (run & ~after)
        alpha = np.min(np.where(joint_len > 0, a / np.where(joint_len > 0, joint_len, 1.0),
                                np.inf), axis=1)  # progress (0 .. 1 of the move) per s^2
        accel = tcp_len * np.where(np.isfinite(alpha), alpha, 0.0)
        speed = tcp_len / np.where(moving, cruise, 1.0)  # TCP cruise speed, m/s
        timed, top = _runs(tcp_len, speed, accel, joined, start, end)
        v_top = v * (top / np.where(speed > 0, speed, 1.0))[:, None]  # where it is fastest
        jerk = 0.5 * (_ramp(v_top, a) - (v_top / a).max(axis=1))  # beyond the trapezoid's
        leave, arrive = _ramp_peaks(top, speed, joined)
        extra = np.where(start, jerk[leave], 0.0) + np.where(end, jerk[arrive], 0.0)
        seconds[run] = (timed + extra)[run]
    return np.where(moving, seconds, 0.0)


def _ramp_peaks(top: np.ndarray, speed: np.ndarray,
                joined: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per move, the move whose top speed the ramp out of its start reaches and the one the
    ramp into its end comes from: a stop's jerk is that of its whole ramp, which may span
    many short moves. The ramp runs on through the joined moves that stay below their cruise
    speed while the top speed does not fall (out of the start; likewise back from the end)."""
    n = len(top)
    leave, arrive = np.arange(n), np.arange(n)
    t, link, short = top.tolist(), joined.tolist(), (top < speed).tolist()
    for i in range(n - 2, -1, -1):
        if link[i] and short[i] and t[i + 1] >= t[i]:
            leave[i] = leave[i + 1]
    for i in range(1, n):
        if link[i - 1] and short[i] and t[i - 1] >= t[i]:
            arrive[i] = arrive[i - 1]
    return leave, arrive


def _ramp(v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """(M,) the longest time a joint takes from rest to its speed v (M, 6) (`ramp_time`)."""
    return ramp_time(v, a).max(axis=1)


def _runs(length, speed, accel, joined, start, end) -> tuple[np.ndarray, np.ndarray]:
    """Per move along runs of joined moves, its seconds without the jerk and its top TCP
    speed (m/s): TCP length (m), cruise speed (m/s) and acceleration
    (m/s^2) per move; the speed where two moves join is at most both cruise speeds and what
    each move's acceleration reaches from the move before (forward pass) and brakes to for
    the move after (backward pass)."""
    entry = np.where(start, 0.0, speed).tolist()  # a run's first move enters at rest or
    exit_ = np.where(end, 0.0, speed).tolist()  # cruising (lists: a loop of scalars)
    reach = np.sqrt(2.0 * accel * length)
    v, r = speed.tolist(), reach.tolist()
    at = np.flatnonzero(joined).tolist()
    for i in at:  # forward: as fast as the move before allows
        exit_[i] = entry[i + 1] = min(v[i], v[i + 1], math.hypot(entry[i], r[i]))
    for i in reversed(at):  # backward: slow enough to brake for what follows
        exit_[i] = entry[i + 1] = min(entry[i + 1], math.hypot(exit_[i + 1], r[i + 1]))
    entry, exit_ = np.array(entry), np.array(exit_)
    top = np.minimum(np.sqrt(0.5 * (reach ** 2 + entry ** 2 + exit_ ** 2)), speed)
    with np.errstate(divide="ignore", invalid="ignore"):  # (moves without TCP motion)
        ramping = (2.0 * top ** 2 - entry ** 2 - exit_ ** 2) / (2.0 * accel)  # metres
        seconds = (2.0 * top - entry - exit_) / accel + (length - ramping) / speed
    return np.where(length > 0, seconds, 0.0), np.where(length > 0, top, 0.0)
