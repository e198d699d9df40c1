"""What goes wrong for a user, as opposed to a bug: one base class and one diagnostic record.

`UserError` is everything a person can fix by changing their input (a stroke, cell, motion
or model file; a cell that cannot do the job; an option): the command line prints its
message without a traceback and exits non-zero. Anything else is a bug and keeps its
traceback. Subclasses also derive from the built-in error that describes them best
(ValueError for bad input, RuntimeError for a job that cannot be done), so code that
catches those keeps working.

`Diagnostic` is one problem found while checking something: a stroke the arm cannot reach,
a limit a program breaks, a line of RAPID that is wrong. What has the problem, where (a
file and a line; a point along a path and where it is; a segment and a time) and why, with
a kind for code that sorts problems. Every checker reports its findings in this one shape.
"""

from __future__ import annotations

from dataclasses import dataclass

from common.units import mm


class UserError(Exception):
    """A problem the user can fix: printed without a traceback (see the module notes)."""

    status = 1  # the command's exit status


@dataclass(frozen=True)
class Diagnostic:
    """One problem (see the module notes). `what`: the thing that has it, in words ("stroke
    17", "dip in grey10", "tcp speed"); `why`: what is wrong; `kind`: its category
    ("collision", "unreachable", "limit", "join", ...)."""

    what: str
    why: str
    kind: str = ""
    stroke: int = -1  # the stroke's index in its file
    file: str = ""
    line: int = 0
    point: int = -1  # the index along a path
    p: tuple | None = None  # where that point is, m
    frame: str = ""  # the frame of p: "canvas" or "base"
    segment: int = -1  # the program segment
    t: float | None = None  # program time, s

    @property
    def where(self) -> str:
        """"file:line", "point 3 (canvas [x, y, z] mm)", "segment 40 at t = 12.300 s", or ""."""
        if self.file:
            return f"{self.file}:{self.line}"
        parts = []
        if self.point >= 0:
            at = f" ({self.frame} {mm(self.p)} mm)" if self.p is not None else ""
            parts.append(f"point {self.point}{at}")
        if self.segment >= 0:
            parts.append(f"segment {self.segment}")
        if self.t is not None:
            parts.append(f"at t = {self.t:.3f} s")
        return " ".join(parts)

    def __str__(self) -> str:
        return ": ".join(part for part in (self.where if self.file else self.what,
                                           "" if self.file else self.where, self.why) if part)
