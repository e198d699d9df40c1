"""How long a RAPID program as written takes: a simple model of the controller's moves.

Not the controller's path planner, only its main terms, so a program can be compared with
the plan it came from:

* cruise time of a move: the largest of TCP path length / v_tcp, tool rotation / v_ori
  (linear moves; joint moves ignore v_ori), and for each joint its path length / its top
  speed;
* a move that starts or ends at rest (after or at a `fine` point, or at the program start)
  adds, per stopped end, half the longest time a joint needs to reach its
  cruise speed with a jerk-limited (S-curve) ramp: v/a + JERK_TIME where full acceleration
  is reached, else 2 sqrt(v JERK_TIME / a). That half is the time lost against cruising
  the ramp's distance. A move too short to reach its cruise speed is counted as if it
  did (under by at most the ramps' jerk term). A zone blends, so no stop;
* WaitTime adds its time.

Joint speeds and accelerations are the cell's arm limits, and the jerk `cell.arm.JERK_TIME`
(accelerations and jerk are assumptions, see cell.arm); the controller's own dynamic model
will differ.
"""

from __future__ import annotations

import numpy as np

from cell.arm import JERK_TIME, ArmModel


def move_time(arm: ArmModel, q_path: np.ndarray, p_path: np.ndarray, angle: float,
              v_tcp: float, v_ori: float, linear: bool, start_at_rest: bool,
              end_at_rest: bool) -> float:
    """Seconds for one move along joint samples q_path (n + 1, 6, the start first) with TCP
    positions p_path (n + 1, 3, m), turning the tool by `angle` (rad); v_tcp in mm/s,
    v_ori in deg/s."""
    return float(move_times(arm, [q_path], [p_path], [angle], [v_tcp], [v_ori], [linear],
                            [start_at_rest], [end_at_rest])[0])


def move_times(arm: ArmModel, q_paths, p_paths, angles, v_tcp, v_ori, linear, start_at_rest,
               end_at_rest) -> np.ndarray:
    """`move_time` of many moves in one batch: per move its samples (lists of arrays) and
    one value of each other argument; (M,) seconds."""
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
    v, a = joint_len / np.where(moving, cruise, 1.0)[:, None], arm.max_acceleration
    full = v >= a * JERK_TIME  # the ramp reaches full acceleration
    ramp = np.where(full, v / a + JERK_TIME, 2.0 * np.sqrt(v * JERK_TIME / a)).max(axis=1)
    stops = np.asarray(start_at_rest, int) + np.asarray(end_at_rest, int)
    return np.where(moving, cruise + 0.5 * ramp * stops, 0.0)
