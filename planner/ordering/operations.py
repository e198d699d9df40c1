"""The operations of a painting plan: what the brush does, in order.

Immutable records, one per action; the motion stage dispatches on their type names
(Paint, Dip, Wipe, Wash, Dry, Travel). Places are canvas points (x, y) in metres in the
canvas frame, or stations: "cup:<name>" (a paint or the water cup) and "sponge".
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

from planner.strokes.stroke import Stroke
from planner.motion.toolpath import ToolPath

Place = Union[tuple[float, float], str]
SPONGE = "sponge"


def cup_place(name: str) -> str:
    return f"cup:{name}"


@dataclass(frozen=True, eq=False)
class Paint:
    """Paint `stroke` (as painted: already reversed if `reversed`) along `toolpath`.

    source: the stroke's position in the planner's input list (`stroke.index` keeps its
    index in the file it came from). pass_index / passes: which of the parallel passes of
    an over-wide stroke, counted as painted; piece / pieces: which consecutive piece of
    that pass, where one dip of paint does not reach.
    """

    stroke: Stroke
    toolpath: ToolPath | None
    source: int
    reversed: bool = False
    pass_index: int = 0
    passes: int = 1
    piece: int = 0
    pieces: int = 1


@dataclass(frozen=True)
class Dip:
    """Load the brush in paint cup `cup` (a full budget of paint)."""

    cup: str
    grey: float


@dataclass(frozen=True)
class Wipe:
    """Wipe the brush on the rim of cup `cup` (after a dip: no drips)."""

    cup: str


@dataclass(frozen=True)
class Wash:
    """Rinse the brush in the water cup `cup`."""

    cup: str


@dataclass(frozen=True)
class Dry:
    """Dab the brush dry on the sponge."""


@dataclass(frozen=True)
class Travel:
    """A pen-up move from one place to another (the motion stage chooses the path)."""

    start: Place
    end: Place


Operation = Union[Paint, Dip, Wipe, Wash, Dry, Travel]
