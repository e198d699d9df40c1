"""The arm as data: joint geometry, limits and singularity margins of the ABB IRB 120.

One `ArmModel` feeds forward kinematics, the closed-form inverse kinematics, RAPID confdata
and the URDF that Drake loads, so the planner and the collision checker see the same arm.
Variants (a shorter axis 5 range, slower joints) are made with `dataclasses.replace`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


def _rot_y(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _pose(R: np.ndarray) -> np.ndarray:
    X = np.eye(4)
    X[:3, :3] = R
    return X


# Flange frame F (ABB tool0, ROS-Industrial `tool0`) in the joint-6 frame: R_y(+90 deg), so
# F's z points out of the flange (+x of the base at q = 0) and F's x points down at q = 0.
X_6F = _pose(_rot_y(np.pi / 2))

_AXES = np.array([[0, 0, 1], [0, 1, 0], [0, 1, 0], [1, 0, 0], [0, 1, 0], [1, 0, 0]], float)


@dataclass(frozen=True)
class ArmModel:
    """A six-axis arm with a spherical wrist (axes z, y, y, x, y, x in zero-rotation frames).

    joint_origins[i]: origin of joint i in the frame of joint i-1 (base frame for joint 1), m;
    all joint frames have zero rotation at q = 0. The kinematics in `cell.kinematics` need
    the IRB 120's structure: axes +z, +y, +y, +x, +y, +x, no sideways (y) offsets, and joints
    5 and 6 on axis 4 (a spherical wrist); `__post_init__` checks this.

    max_acceleration: ABB publishes no joint acceleration limits for the IRB 120. The defaults
    are an assumption of ours, chosen to be conservative: each joint reaches its top speed in
    0.25 s (1000 deg/s^2 on axes 1-3, 1280 on 4-5, 1680 on 6). Replace them with measured
    values where you have them. Jerk is assumed too: full acceleration builds up in
    JERK_TIME (the planner's moves and the program's cycle-time model both use it).

    singularity_margin: |q5| below it counts as too close to the wrist singularity, rad.
    shoulder_margin: wrist centre closer than this to axis 1 is the shoulder singularity, m.
    elbow_margin: the two elbow solutions closer than twice this (arm nearly stretched) is
    the elbow singularity, rad.
    """

    name: str
    joint_origins: np.ndarray  # (6, 3), m
    joint_axes: np.ndarray  # (6, 3) unit vectors
    lower: np.ndarray  # (6,), rad
    upper: np.ndarray  # (6,), rad
    max_velocity: np.ndarray  # (6,), rad/s
    max_acceleration: np.ndarray  # (6,), rad/s^2 (our assumption, see above)
    singularity_margin: float = np.deg2rad(5.0)
    shoulder_margin: float = 0.02
    elbow_margin: float = np.deg2rad(5.0)
    X_6F: np.ndarray = field(default_factory=lambda: X_6F.copy())

    def __post_init__(self) -> None:
        for name, shape in (("joint_origins", (6, 3)), ("joint_axes", (6, 3)), ("lower", (6,)),
                            ("upper", (6,)), ("max_velocity", (6,)), ("max_acceleration", (6,)),
                            ("X_6F", (4, 4))):
            value = np.array(getattr(self, name), dtype=float)  # own copy, made read-only
            if value.shape != shape or not np.all(np.isfinite(value)):
                raise ValueError(f"ArmModel {self.name!r}: {name} must be a finite array of "
                                 f"shape {shape}, got {value.shape}")
            value.setflags(write=False)
            object.__setattr__(self, name, value)
        if not np.allclose(self.joint_axes, _AXES):
            raise ValueError(f"ArmModel {self.name!r}: joint_axes must be z, y, y, x, y, x "
                             f"(the IRB 120 layout), got {self.joint_axes.tolist()}")
        o = self.joint_origins
        if np.any(o[1:, 1] != 0.0) or np.any(o[4:, 1:] != 0.0):
            raise ValueError(f"ArmModel {self.name!r}: joint_origins must have no y offsets "
                             "and joints 5, 6 on axis 4 (spherical wrist)")
        if np.any(self.lower >= self.upper):
            bad = int(np.argmax(self.lower >= self.upper)) + 1
            raise ValueError(f"ArmModel {self.name!r}: joint {bad} lower limit must be below "
                             f"its upper limit")
        if np.any(self.max_velocity <= 0) or np.any(self.max_acceleration <= 0):
            raise ValueError(f"ArmModel {self.name!r}: max_velocity and max_acceleration "
                             "must be positive")
        for name in ("singularity_margin", "shoulder_margin", "elbow_margin"):
            if not np.isfinite(getattr(self, name)) or getattr(self, name) < 0:
                raise ValueError(f"ArmModel {self.name!r}: {name} must be >= 0")
        if np.any(self.upper[:5] - self.lower[:5] > 2 * np.pi):
            raise ValueError(f"ArmModel {self.name!r}: joints 1-5 may span at most 360 deg "
                             "(only joint 6 has turn variants)")

    def within_limits(self, q: np.ndarray, tol: float = 1e-12) -> np.ndarray:
        """(..., 6) -> (..., 6) bool: each joint inside [lower - tol, upper + tol]."""
        q = np.asarray(q, dtype=float)
        return (q >= self.lower - tol) & (q <= self.upper + tol)


#: s from zero to full acceleration, each joint: max_jerk = max_acceleration / JERK_TIME (an
#: assumption, deliberately gentle; ABB publishes no jerk limits either).
JERK_TIME = 0.1


def ramp_time(v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Time from rest to speed v with acceleration a and jerk a / JERK_TIME (elementwise):
    v / a + JERK_TIME where it reaches full acceleration, else 2 sqrt(v JERK_TIME / a)."""
    return np.where(v >= a * JERK_TIME, v / a + JERK_TIME, 2.0 * np.sqrt(v * JERK_TIME / a))


def rest_to_rest_time(d: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Shortest times over distances d from rest to rest with speed v, acceleration a and
    jerk a / JERK_TIME (elementwise): cruising, reaching a without cruising, or not even a
    (the closed form Ruckig's one-joint profiles follow)."""
    T, j = JERK_TIME, a / JERK_TIME
    with np.errstate(divide="ignore", invalid="ignore"):
        t_v = ramp_time(v, a)  # from rest to v
        peak_a = 0.5 * a * (np.sqrt(T * T + 4.0 * d / a) - T)  # the top speed, reaching a
        out = np.where(d >= v * t_v, d / v + t_v,
                       np.where(d >= 2.0 * a * T * T, 2.0 * (peak_a / a + T),
                                4.0 * np.cbrt(d / (2.0 * j))))
    return np.where(d > 0, out, 0.0)


_DEG = np.pi / 180.0
_VMAX = np.array([250, 250, 250, 320, 320, 420], float) * _DEG

# ABB IRB 120-3/0.58, data-sheet values as encoded in ROS-Industrial's abb_irb120_support
# (see shared/DESIGN.md). Axis 5 is +-120 deg here; some ABB documents give +-115 deg.
IRB120 = ArmModel(
    name="ABB IRB 120-3/0.58",
    joint_origins=np.array([[0, 0, 0], [0, 0, 0.290], [0, 0, 0.270], [0, 0, 0.070],
                            [0.302, 0, 0], [0.072, 0, 0]], float),
    joint_axes=_AXES,
    lower=np.array([-165, -110, -110, -160, -120, -400], float) * _DEG,
    upper=np.array([165, 110, 70, 160, 120, 400], float) * _DEG,
    max_velocity=_VMAX,
    max_acceleration=_VMAX / 0.25,
)
