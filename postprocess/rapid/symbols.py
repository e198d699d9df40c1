"""Names in a RAPID program: identifier rules, and the speeddata and zonedata a program uses.

RAPID identifiers start with a letter, continue with letters, digits and underscores, are
at most 32 characters long and are case-insensitive; reserved words cannot be used. The
writer registers every name it creates in a `Names` table, which reports (not repairs) the
ones that break a rule, so a program with a bad name is never generated.

Speeds are derived from the timed plan: a linear move's TCP speed is its target's speed; a
joint move gets one speeddata per phase whose v_tcp is the fastest TCP speed the planned
trajectories of that phase reach (the controller then moves the axes as fast as that and
its own axis limits allow). Zones are the targets' blend radii (`fine` for None), named
after the predefined zone when one matches.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass

import numpy as np

from cell.contact import CANVAS, NO_CONTACT, Contact
from cell.kinematics import fk_tcp
from cell.layout import Cell
from planner.motion.program import Phase, Program, Target
from planner.ordering.operations import (Dip, Dry, HandPaint, Operation, Paint, Replay, Wash,
                                         Wipe, primitive_ops)
from postprocess.rapid import data as rd

MAX_IDENTIFIER = 32
MAX_STRING = 80
IDENTIFIER = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
RESERVED = frozenset("""ALIAS AND BACKWARD CASE CONNECT CONST DEFAULT DIV DO ELSE ELSEIF ENDFOR
ENDFUNC ENDIF ENDMODULE ENDPROC ENDRECORD ENDTEST ENDTRAP ENDWHILE ERROR EXIT FALSE FOR FROM
FUNC GOTO IF INOUT LOCAL MOD MODULE NOSTEPIN NOT NOVIEW OR PERS PROC RAISE READONLY RECORD
RETRY RETURN STEP SYSMODULE TEST THEN TO TRAP TRUE TRYNEXT UNDO VAR VIEWONLY WHILE WITH
XOR""".split())
_SPEED_RATE = 50.0  # Hz: trajectory samples for the TCP speed of joint moves


def identifier_problem(name: str) -> str | None:
    """Why `name` cannot be a RAPID identifier (None if it can)."""
    if not IDENTIFIER.match(name):
        return "must start with a letter and contain only letters, digits and '_'"
    if len(name) > MAX_IDENTIFIER:
        return f"has {len(name)} characters (at most {MAX_IDENTIFIER})"
    if name.upper() in RESERVED:
        return "is a reserved word"
    return None


def sanitise(text: str) -> str:
    """A cell name made identifier-like: other characters become '_', a leading digit gets 'c'."""
    name = re.sub(r"[^A-Za-z0-9_]", "_", text) or "c"
    return name if name[0].isalpha() else "c" + name


class Names:
    """Every identifier the writer creates, with what it names; collects rule violations."""

    def __init__(self):
        self._by_key: dict[str, str] = {}
        self.problems: list[str] = []

    def add(self, name: str, what: str) -> str:
        problem = identifier_problem(name)
        if problem:
            self.problems.append(f"identifier {name!r} ({what}) {problem}")
        key = name.upper()
        if key in self._by_key:
            self.problems.append(f"identifier {name!r} ({what}) is already used for "
                                 f"{self._by_key[key]} (RAPID names are case-insensitive)")
        self._by_key[key] = what
        return name

    def fresh(self, base: str, what: str) -> str:
        """`base`, or `base_v2`, `base_v3` ... whichever is free."""
        name, k = base, 1
        while name.upper() in self._by_key:
            k += 1
            name = f"{base}_v{k}"
        return self.add(name, what)


def block_routine(op: Operation, number: int) -> str:
    """The routine of resume block `number` (1..N in painting order): Stroke_<n> paints a
    stroke (plainly or with the artist's hand), Replay_<n> replays a recorded motion."""
    match op:
        case Paint() | HandPaint():
            return f"Stroke_{number}"
        case Replay():
            return f"Replay_{number}"
    raise TypeError(f"no block routine for {op!r}")


def routine_base(op: Operation) -> str:
    """The base name of the shared routine that does a dip, wipe, wash or dry (variants of
    different content get `_v2`, ...)."""
    match op:
        case Dip():
            return f"Dip_{sanitise(op.cup)}"
        case Wipe():
            return f"Wipe_{sanitise(op.cup)}"
        case Wash():
            return "Wash"
        case Dry():
            return "Dry"
    raise TypeError(f"no shared routine for {op!r}")


@dataclass(frozen=True)
class RoutineRule:
    """What a routine of a bristle program does: the operation kind, and so its contact."""

    kind: type  # Paint, Replay, Dip, Wipe, Wash or Dry
    contact: Contact


class RoutineRules:
    """The rule of each routine of a program for one cell, from its name: the names
    `block_routine` and `routine_base` give, read back (case-insensitive; variants share
    their base's rule); None for the routines that move with no contact (the runners, the
    resume helpers). Each name is worked out once: the verifier asks for every call of
    every replayed run (50,944 times for a 4,250-stroke program)."""

    def __init__(self, cell: Cell):
        self._primitives = {routine_base(op).upper(): RoutineRule(type(op), op.contact)
                            for op in primitive_ops(cell)}
        self._known: dict[str, RoutineRule | None] = {}

    def __call__(self, routine: str) -> RoutineRule | None:
        if routine not in self._known:
            self._known[routine] = self._rule(routine)
        return self._known[routine]

    def _rule(self, routine: str) -> RoutineRule | None:
        for name in (routine.upper(), re.sub(r"_V\d+\Z", "", routine.upper())):
            if re.fullmatch(r"STROKE_\d+", name):
                return RoutineRule(Paint, CANVAS)
            if re.fullmatch(r"REPLAY_\d+", name):
                return RoutineRule(Replay, CANVAS)
            if name in self._primitives:
                return self._primitives[name]
        return None

    def contact(self, routine: str) -> Contact:
        """The contact a routine's moves may make (none for the routines without a rule)."""
        rule = self(routine)
        return NO_CONTACT if rule is None else rule.contact


def role_of(phase: Phase) -> str:
    """The word a phase's speeds are named with: vPaint, vApproach, vTravelJoint ..."""
    return phase.value.capitalize()


def zone_name(zone: float | None) -> tuple[str, str | None]:
    """(name, declaration text or None for predefined) of a target's zone."""
    return ("fine", None) if zone is None else _zone_name_mm(round(zone * 1e3, 2))


@functools.cache
def _zone_name_mm(mm: float) -> tuple[str, str | None]:
    """`zone_name` of a zone rounded to 0.01 mm, remembered: a program names some hundred
    of them among 10^5 targets."""
    for name, radius in rd.PREDEFINED_ZONES.items():
        if abs(radius - mm) < 1e-6:
            return name, None
    return "zB" + rd.fmt(mm, 2).rstrip("0").rstrip(".").replace(".", "_"), rd.zonedata_text(mm)


def _joint_speeds(program: Program, cell: Cell) -> dict[str, float]:
    """Role -> fastest TCP speed (mm/s) of the planned trajectories with joint-move targets."""
    roles, times, joints = [], [], []
    for seg in program.segments:
        if not any(t.move in ("J", "AbsJ") for t in seg.targets) or seg.duration <= 0:
            continue
        n = max(5, int(np.ceil(seg.duration * _SPEED_RATE)) + 1)
        t = np.linspace(0.0, seg.duration, n)
        roles.append(role_of(seg.phase))
        times.append(t)
        joints.append(np.asarray(seg.trajectory.eval(t)[0], float))
    if not roles:
        return {}
    p = fk_tcp(cell.arm, np.concatenate(joints), cell.tool.X_FT)[:, :3, 3]
    top: dict[str, float] = {}
    for role, t, chunk in zip(roles, times, np.split(p, np.cumsum([len(t) for t in times])[:-1])):
        v = np.linalg.norm(np.diff(chunk, axis=0), axis=1) / np.diff(t)
        top[role] = max(top.get(role, 0.0), float(v.max()) * 1e3)
    return top


class SpeedTable:
    """speeddata names of targets: per phase role and value (see the module notes)."""

    def __init__(self, program: Program, cell: Cell, names: Names):
        self.decls: list[tuple[str, str]] = []  # (name, speeddata text)
        self._names = names
        self._linear: dict[tuple[str, float], str] = {}
        self._joint: dict[str, str] = {}
        for role, v in sorted(_joint_speeds(program, cell).items()):
            self._joint[role] = self._declare(f"v{role}Joint", max(1.0, float(np.ceil(v))))
        self.resume_joint = self._declare("vResumeJ", cell.motion.travel_speed * 1e3)
        self.resume_linear = self._declare("vResumeL", cell.motion.approach_speed * 1e3)

    def _declare(self, base: str, v_tcp: float) -> str:
        name = self._names.fresh(base, f"speeddata {rd.fmt(v_tcp, 1)} mm/s")
        self.decls.append((name, rd.speeddata_text(v_tcp)))
        return name

    def name(self, target: Target, phase: Phase) -> str:
        role = role_of(phase)
        if target.move in ("J", "AbsJ"):
            if role not in self._joint:  # a joint move that does not move: any speed will do
                self._joint[role] = self._declare(f"v{role}Joint", 1.0)
            return self._joint[role]
        v = round(float(target.speed) * 1e3, 1)
        key = (role, v)
        if key not in self._linear:
            self._linear[key] = self._declare(f"v{role}", v)
        return self._linear[key]
