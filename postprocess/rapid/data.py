"""RAPID data literals: robtarget, jointtarget, tooldata, wobjdata, speeddata, zonedata.

One place knows how each RAPID record is laid out, in both directions: the writer formats
SI poses as RAPID text (mm, degrees, quaternions [q1 scalar, q2, q3, q4]) and the reader
turns parsed aggregates back into checked records. RAPID's `num` is a 32-bit float (about
7 significant digits), so the reader rounds every number to float32, as the controller
stores it, and the round-trip tests measure what the robot will really get.

Quaternions are made canonical (q1 >= 0), renormalised in float64 and printed with
QUAT_DECIMALS decimals, which keeps the printed norm within 1e-7 of 1; unused external
axes are 9E9.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from cell.frames import quaternion_of, rotation_of

EAX_UNUSED = 9e9
_EAX_READ = float(np.float32(EAX_UNUSED))  # 9E9 as the reader rounds it
EAX_TEXT = "[9E9,9E9,9E9,9E9,9E9,9E9]"
MM_DECIMALS, QUAT_DECIMALS, DEG_DECIMALS = 3, 8, 4
#: |q| may differ from 1 by this much in a program (float32 parsing gives ~1e-7).
QUAT_NORM_TOL = 1e-5
#: Predefined zonedata: name -> blend radius of the TCP path (pzone_tcp), mm (z0 is 0.3 mm).
PREDEFINED_ZONES = {"z0": 0.3, **{f"z{r}": float(r) for r in
                                  (1, 5, 10, 15, 20, 30, 40, 50, 60, 80, 100, 150, 200)}}


def predefined_zonedata(pzone_tcp: float) -> tuple:
    """The controller's predefined zonedata of that pzone_tcp (mm), as ABB's manual lists
    them: z0 and z1 with reorientation and axis zones of the same size, the larger ones
    with those half as large again, rounded up to the mm (z5: 8, z15: 23), and zone_ori and
    zone_reax (degrees) a tenth of that (z10 = [FALSE, 10, 15, 15, 1.5, 15, 1.5])."""
    r = float(pzone_tcp)
    ext = r if r <= 1.0 else float(np.ceil(1.5 * r))
    return (False, r, ext, ext, ext / 10, ext, ext / 10)
#: Predefined speeddata: name -> v_tcp, mm/s (v_ori 500 deg/s, as the controller defines them).
PREDEFINED_SPEEDS = {f"v{v}": float(v) for v in
                     (5, 10, 20, 30, 40, 50, 60, 80, 100, 150, 200, 300, 400, 500, 600, 800,
                      1000, 1500, 2000, 2500, 3000, 4000, 5000, 6000, 7000)}
V_ORI_DEFAULT = 500.0  # deg/s; joint 6 tops out at 420 deg/s, so this never binds a move
#: How far two poses may differ and count as one, m and rad: the post's check of a target
#: against fk of its configuration, the verifier's of tooldata and wobjdata against the
#: cell. Written to 0.001 mm and 8 quaternion digits, read as single-precision num, a pose
#: comes back within a few um and urad; 10 um / 10 urad is well above that and well below
#: anything that moves the brush.
POSE_TOL, ANGLE_TOL = 1e-5, 1e-5


class RapidDataError(ValueError):
    """A literal that is not the RAPID record it should be; the reader adds file and line."""


def fmt(x: float, decimals: int) -> str:
    """Fixed-point text without a negative zero ("-0.000" -> "0.000")."""
    text = f"{float(x):.{decimals}f}"
    return text[1:] if text.startswith("-") and float(text) == 0.0 else text


def _list(values, decimals: int) -> str:
    return "[" + ",".join(fmt(v, decimals) for v in values) + "]"


# -- orientation ----------------------------------------------------------------------

def pose_text(X: np.ndarray) -> str:
    """`[[x,y,z],[q1,q2,q3,q4]]` of a pose in metres: the pose part of robtarget/tooldata."""
    return (f"[{_list(np.asarray(X)[:3, 3] * 1e3, MM_DECIMALS)},"
            f"{_list(quaternion_of(np.asarray(X)[:3, :3]), QUAT_DECIMALS)}]")


def poses(p: np.ndarray, quat: np.ndarray) -> np.ndarray:
    """(N, 4, 4) poses of positions (N, 3) m and quaternions (N, 4), normalised first."""
    X = np.tile(np.eye(4), (len(p), 1, 1))
    X[:, :3, :3] = rotation_of(quat)
    X[:, :3, 3] = p
    return X


# -- formatting -----------------------------------------------------------------------

def robtarget_text(X: np.ndarray, cf: np.ndarray) -> str:
    """robtarget [[x,y,z],[q],[cf1,cf4,cf6,cfx],[eax]] of a TCP pose X (m) in its frame."""
    return robtarget_texts(np.asarray(X)[None], np.asarray(cf)[None])[0]


def robtarget_texts(X: np.ndarray, cf: np.ndarray) -> list[str]:
    """`robtarget_text` of poses (N, 4, 4) with confdata (N, 4): the quaternions in one
    batch, a stroke's few hundred targets in one call."""
    X = np.asarray(X, dtype=float)
    p, quat = X[:, :3, 3] * 1e3, quaternion_of(X[:, :3, :3])
    return [f"[{_list(pi, MM_DECIMALS)},{_list(qi, QUAT_DECIMALS)},"
            f"[{','.join(str(int(c)) for c in ci)}],{EAX_TEXT}]"
            for pi, qi, ci in zip(p, quat, cf)]


def jointtarget_text(q: np.ndarray) -> str:
    """jointtarget [[j1..j6],[eax]] of a configuration in radians (printed in degrees)."""
    return f"[{_list(np.degrees(q), DEG_DECIMALS)},{EAX_TEXT}]"


def tooldata_text(X_FT: np.ndarray, mass: float, cog: np.ndarray) -> str:
    """tooldata held by the robot: TCP frame in the flange, load (kg, cog in mm, aom, inertia 0)."""
    if not mass > 0:
        raise RapidDataError(f"tooldata needs a mass > 0 kg, got {mass}")
    return (f"[TRUE,{pose_text(X_FT)},[{fmt(mass, 3)},{_list(np.asarray(cog) * 1e3, MM_DECIMALS)},"
            "[1,0,0,0],0,0,0]]")


def wobjdata_text(X_WU: np.ndarray) -> str:
    """A fixed work object (not robot-held, programmed uframe) with user frame X_WU, oframe = id."""
    return f'[FALSE,TRUE,"",{pose_text(X_WU)},[[0,0,0],[1,0,0,0]]]'


def speeddata_text(v_tcp: float, v_ori: float = V_ORI_DEFAULT) -> str:
    """speeddata [v_tcp mm/s, v_ori deg/s, v_leax mm/s, v_reax deg/s] (external axes as v100)."""
    return f"[{fmt(v_tcp, 1)},{fmt(v_ori, 1)},5000,1000]"


def zonedata_text(radius_mm: float) -> str:
    """zonedata [finep, pzone_tcp, pzone_ori, pzone_eax, zone_ori, zone_leax, zone_reax] with
    the proportions of the predefined zones (z10 = [FALSE,10,15,15,1.5,15,1.5])."""
    r = float(radius_mm)
    return (f"[FALSE,{fmt(r, 2)},{fmt(1.5 * r, 2)},{fmt(1.5 * r, 2)},{fmt(0.15 * r, 3)},"
            f"{fmt(1.5 * r, 2)},{fmt(0.15 * r, 3)}]")


# -- parsing (aggregates from the reader: nested tuples of float32-rounded numbers) --------

@dataclass(frozen=True)
class RobTarget:
    p: np.ndarray  # (3,) position in its work object, m
    cf: np.ndarray  # (4,) int confdata
    quat: np.ndarray  # (4,) as written (unit within QUAT_NORM_TOL)

    @functools.cached_property
    def X(self) -> np.ndarray:
        """4x4 pose in its work object (m): made on first use, since checking a literal
        needs none, and many are turned into poses in one batch (`poses`)."""
        return poses(self.p[None], self.quat[None])[0]


def _numbers(value, n: int, what: str) -> np.ndarray:
    if not isinstance(value, tuple) or len(value) != n or not all(
            isinstance(v, float) for v in value):
        raise RapidDataError(f"{what} must be [{n} numbers], got {_show(value)}")
    return np.array(value, dtype=float)


def _show(value) -> str:
    if isinstance(value, tuple):
        return "[" + ",".join(_show(v) for v in value) + "]"
    return repr(value) if isinstance(value, str) else f"{value:g}" if isinstance(value, float) \
        else str(value)


def _fields(value, n: int, what: str) -> tuple:
    if not isinstance(value, tuple) or len(value) != n:
        raise RapidDataError(f"{what} must be an aggregate of {n} components, got {_show(value)}")
    return value


def _quaternion(value, what: str) -> np.ndarray:
    q = _numbers(value, 4, f"{what} orientation")
    norm = math.sqrt(sum(x * x for x in value))  # plain floats: one of tens of thousands
    if abs(norm - 1.0) > QUAT_NORM_TOL:
        raise RapidDataError(f"{what} orientation {_show(value)} is not a unit quaternion "
                             f"(norm {norm:.7f}, must be 1 within {QUAT_NORM_TOL:g})")
    return q


def _pose(value, what: str) -> tuple[np.ndarray, np.ndarray]:
    trans, rot = _fields(value, 2, f"{what} pose")
    q = _quaternion(rot, what)
    p = _numbers(trans, 3, f"{what} position") * 1e-3
    return poses(p[None], q[None])[0], q


def _eax(value, what: str) -> None:
    _numbers(value, 6, f"{what} external axes")
    if any(x != _EAX_READ for x in value):
        raise RapidDataError(f"{what}: external axes must all be 9E9 (no external axes in "
                             f"this cell), got {_show(value)}")


def as_robtarget(value) -> RobTarget:
    trans, rot, conf, eax = _fields(value, 4, "robtarget")
    q = _quaternion(rot, "robtarget")
    p = _numbers(trans, 3, "robtarget position") * 1e-3
    cf = _numbers(conf, 4, "robtarget confdata")
    if not all(x.is_integer() for x in conf) or not 0 <= conf[3] <= 7:
        raise RapidDataError(f"robtarget confdata {_show(conf)} must be 4 integers with cfx "
                             "in 0..7")
    _eax(eax, "robtarget")
    return RobTarget(p, cf.astype(int), q)


def robtargets(values: list) -> list:
    """`as_robtarget` of many values: each a RobTarget or the RapidDataError it raises. A
    program has tens of thousands; the well-formed ones are checked and converted in one
    batch, the rest (and any near a tolerance) one by one, so the verdicts are the same."""
    shaped = [k for k, v in enumerate(values) if _robtarget_shaped(v)]
    out: list = [None] * len(values)
    if shaped:
        rows = np.array([[x for part in values[k] for x in part] for k in shaped])
        rows.flags.writeable = False  # the RobTargets' arrays are views of it
        p, quat, conf, eax = rows[:, :3] * 1e-3, rows[:, 3:7], rows[:, 7:11], rows[:, 11:]
        p.flags.writeable = False
        norm = np.sqrt(np.einsum("ij,ij->i", quat, quat))
        good = ((np.abs(norm - 1.0) < QUAT_NORM_TOL * (1 - 1e-9)) & np.isfinite(conf).all(axis=1)
                & (conf == np.floor(conf)).all(axis=1) & (conf[:, 3] >= 0) & (conf[:, 3] <= 7)
                & (eax == _EAX_READ).all(axis=1))
        cf = np.where(np.isfinite(conf), conf, 0).astype(int)
        cf.flags.writeable = False
        for i, k in enumerate(shaped):
            if good[i]:
                out[k] = RobTarget(p[i], cf[i], quat[i])
    for k, v in enumerate(values):
        if out[k] is None:
            try:
                out[k] = as_robtarget(v)
            except RapidDataError as exc:
                out[k] = exc
    return out


def _robtarget_shaped(value) -> bool:
    """[[3 numbers], [4], [4], [6]], as `as_robtarget` wants."""
    return (isinstance(value, tuple) and len(value) == 4
            and all(isinstance(part, tuple) and len(part) == n and all(
                isinstance(x, float) for x in part) for part, n in zip(value, (3, 4, 4, 6))))


def as_jointtarget(value) -> np.ndarray:
    """(6,) joint angles in radians."""
    robax, eax = _fields(value, 2, "jointtarget")
    _eax(eax, "jointtarget")
    return np.radians(_numbers(robax, 6, "jointtarget robax"))


@dataclass(frozen=True)
class ToolData:
    X_FT: np.ndarray
    mass: float
    cog: np.ndarray  # m


def as_tooldata(value) -> ToolData:
    robhold, tframe, load = _fields(value, 3, "tooldata")
    if robhold is not True:
        raise RapidDataError("tooldata: robhold must be TRUE (the brush is on the robot)")
    X, _ = _pose(tframe, "tooldata tframe")
    mass, cog, _aom, *_inertia = _fields(load, 6, "tooldata tload")
    if not isinstance(mass, float) or not mass > 0:
        raise RapidDataError(f"tooldata: mass must be > 0 kg, got {_show(mass)}")
    return ToolData(X, mass, _numbers(cog, 3, "tooldata cog") * 1e-3)


def as_wobjdata(value) -> np.ndarray:
    """The user frame X_WU (m) of a fixed work object whose object frame is the identity."""
    robhold, ufprog, _ufmec, uframe, oframe = _fields(value, 5, "wobjdata")
    if robhold is not False or ufprog is not True:
        raise RapidDataError("wobjdata: robhold must be FALSE and ufprog TRUE (a fixed frame)")
    X_WU, _ = _pose(uframe, "wobjdata uframe")
    X_UO, _ = _pose(oframe, "wobjdata oframe")
    return X_WU @ X_UO


def as_speeddata(value) -> tuple[float, float]:
    """(v_tcp mm/s, v_ori deg/s), both > 0."""
    v = _numbers(value, 4, "speeddata")
    if np.any(v[:2] <= 0):
        raise RapidDataError(f"speeddata {_show(value)}: v_tcp and v_ori must be > 0")
    return float(v[0]), float(v[1])


def as_zonedata(value) -> float:
    """The TCP blend radius pzone_tcp (mm) of a zonedata that is not a fine point."""
    return float(_zone_radii(value)[0])


def zone_reach(value) -> float:
    """How far from its point (mm of TCP) a zonedata's corner may start: the largest of
    pzone_tcp, pzone_ori and pzone_eax (the reorientation and external-axis zones start the
    wrist's and the axes' blend there)."""
    return float(_zone_radii(value)[:3].max())


def _zone_radii(value) -> np.ndarray:
    finep, *rest = _fields(value, 7, "zonedata")
    radii = _numbers(tuple(rest), 6, "zonedata zones")
    if finep is not False or np.any(radii < 0):
        raise RapidDataError(f"zonedata {_show(value)}: finep must be FALSE and zones >= 0")
    return radii
