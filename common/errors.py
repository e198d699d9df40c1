"""What goes wrong for a user, as opposed to a bug: one base class and one diagnostic record.

`UserError` is everything a person can fix by changing their input (a stroke, cell, motion
or model file; a cell that cannot do the job; an option): the command line prints its
message without a traceback and exits non-zero. Anything else is a bug and keeps its
traceback. Subclasses also derive from the built-in error that describes them best
(ValueError for bad input, RuntimeError for a job that cannot be done), so code that
catches those keeps working.

`Diagnostic` is one problem found while checking something (a stroke that cannot be
reached, a collision in a program, a line of RAPID that is wrong): what kind of problem,
where (a stroke and a point along it, a file and a line, a program time) and why.
"""

from __future__ import annotations

from dataclasses import dataclass


class UserError(Exception):
    """A problem the user can fix: printed without a traceback (see the module notes)."""

    status = 1  # the command's exit status


@dataclass(frozen=True)
class Diagnostic:
    """One problem: `what` kind (a short phrase: "collision", "unreachable", "syntax"),
    `why` (the message), and where, as far as it is known."""

    what: str
    why: str
    stroke: int = -1  # the stroke's index in its file
    point: int = -1  # the index along a path
    file: str = ""
    line: int = 0
    t: float | None = None  # program time, s
    segment: int = -1  # the program segment

    @property
    def where(self) -> str:
        """"file:line", "stroke 17, point 3", "segment 40 at 12.30 s", or ""."""
        if self.file:
            return f"{self.file}:{self.line}"
        parts = []
        if self.stroke >= 0:
            parts.append(f"stroke {self.stroke}")
        if self.point >= 0:
            parts.append(f"point {self.point}")
        if self.segment >= 0:
            parts.append(f"segment {self.segment}")
        text = ", ".join(parts)
        if self.t is not None:
            text += f" at {self.t:.2f} s"
        return text.strip()

    def __str__(self) -> str:
        return f"{self.where}: {self.why}" if self.where else self.why
