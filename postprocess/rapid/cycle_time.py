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
    joint_len = np.abs(np.diff(q_path, axis=0)).sum(axis=0)
    tcp_len = float(np.linalg.norm(np.diff(p_path, axis=0), axis=1).sum())
    terms = [tcp_len * 1e3 / v_tcp, float(np.max(joint_len / arm.max_velocity))]
    if linear:
        terms.append(np.degrees(angle) / v_ori)
    cruise = max(terms)
    if cruise <= 0:
        return 0.0
    v, a = joint_len / cruise, arm.max_acceleration
    full = v >= a * JERK_TIME  # the ramp reaches full acceleration
    ramp = np.where(full, v / a + JERK_TIME, 2.0 * np.sqrt(v * JERK_TIME / a))
    return cruise + 0.5 * float(ramp.max()) * (int(start_at_rest) + int(end_at_rest))
