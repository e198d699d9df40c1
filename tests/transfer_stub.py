"""A transfer that is NOT validated: a straight joint-space move timed by a quintic.

Tests use it where the transfer planner is not what is tested (motion-stage tests that must
not depend on it) and, because it ignores obstacles, to show that the dense program check
finds collisions. Never use it for a real program.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner.motion.program import Target


@dataclass(frozen=True)
class QuinticMove:
    """Rest-to-rest q0 -> q1 along the straight joint segment, s(t) a quintic in t / T."""

    q0: np.ndarray
    q1: np.ndarray
    T: float

    @property
    def duration(self) -> float:
        return self.T

    def eval(self, t):
        u = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), 0.0, self.T) / self.T
        s = u ** 3 * (10 - 15 * u + 6 * u ** 2)
        sd = 30 * u ** 2 * (1 - u) ** 2 / self.T
        sdd = 60 * u * (1 - u) * (1 - 2 * u) / self.T ** 2
        d = self.q1 - self.q0
        return self.q0 + s[:, None] * d, sd[:, None] * d, sdd[:, None] * d


@dataclass(frozen=True)
class StubTransfer:
    trajectory: QuinticMove
    targets: tuple
    method: str = "unvalidated stub"
    plan_time: float = 0.0


def straight_transfer(scene, q_start, q_goal, **_):
    """Within the joint limits (peak speed 1.875 d / T, peak acceleration 5.78 d / T^2)."""
    arm = scene.cell.arm
    q0, q1 = np.asarray(q_start, float), np.asarray(q_goal, float)
    d = np.abs(q1 - q0)
    T = max(float(np.max(1.875 * d / (0.9 * arm.max_velocity))),
            float(np.sqrt(np.max(5.78 * d / (0.9 * arm.max_acceleration)))), 1e-3)
    return StubTransfer(QuinticMove(q0, q1, T), (Target(np.eye(4), q1, "AbsJ", 0.0, None,
                                                        in_canvas_frame=False),))
