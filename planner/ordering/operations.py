"""The operations of a painting plan: what the brush does, in order.

Immutable records, one type per kind of work. They travel unchanged from the plan through
the timed program (`planner.motion.program.TimedOp`) to the RAPID post and back: every
stage that treats kinds differently `match`es on these types, and each type states the
contact its motion may make (`contact`). A new kind of work is a new type here.

Places are canvas points (x, y) in metres in the canvas frame, or stations off the canvas
(`Station`): a cup by name, the sponge, or home (where the program starts and ends).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import ClassVar, Union

from cell.contact import CANVAS, NO_CONTACT, SPONGE, WATER, Contact, paint_cup
from cell.layout import Cell
from planner.brush_motions.motion import BrushMotion
from planner.strokes.stroke import Stroke


class StationKind(enum.Enum):
    CUP = "cup"
    SPONGE = "sponge"
    HOME = "home"


@dataclass(frozen=True)
class Station:
    """A place off the canvas: a cup (`cup` names it), the sponge, or home."""

    kind: StationKind
    cup: str = ""

    def __str__(self) -> str:
        return f"cup {self.cup}" if self.kind is StationKind.CUP else self.kind.value


SPONGE_STATION = Station(StationKind.SPONGE)
HOME = Station(StationKind.HOME)


def cup_station(name: str) -> Station:
    return Station(StationKind.CUP, name)


Place = Union[tuple[float, float], Station]


@dataclass(frozen=True, eq=False)
class Paint:
    """Paint `stroke` (as painted: already reversed if `reversed`).

    source: the stroke's position in the planner's input list (`stroke.index` keeps its
    index in the file it came from). pass_index / passes: which of the parallel passes of
    an over-wide stroke, counted as painted; piece / pieces: which consecutive piece of
    that pass, where one dip of paint does not reach.
    """

    stroke: Stroke
    source: int
    reversed: bool = False
    pass_index: int = 0
    passes: int = 1
    piece: int = 0
    pieces: int = 1
    contact: ClassVar[Contact] = CANVAS


@dataclass(frozen=True, eq=False)
class Replay:
    """Replay a recorded brush motion with its tilt, roll and press: `motion` placed with its
    cell centre at `centre` (canvas frame, m) on canvas `sheet` (1, 2, ...). `number`: the
    motion's number in its file (from 1), the catalogue's key."""

    motion: BrushMotion
    centre: tuple[float, float]
    sheet: int
    number: int
    contact: ClassVar[Contact] = CANVAS


@dataclass(frozen=True, eq=False)
class HandPaint:
    """Paint the planned `paint` with a motion of the artist's hand: `motion` is that motion
    warped onto the stroke (`planner.brush_motions.warp`), positions absolute in the canvas
    frame; `chosen` its index in the hand's motions, `press_scale` and `twist` what the warp
    set."""

    paint: Paint
    motion: BrushMotion
    chosen: int
    press_scale: float = 1.0
    twist: float = 0.0
    contact: ClassVar[Contact] = CANVAS
    centre: ClassVar[tuple[float, float]] = (0.0, 0.0)  # the motion is placed already


@dataclass(frozen=True)
class ChangeCanvas:
    """Stop at home for the operator to put up canvas `sheet` of `sheets`."""

    sheet: int
    sheets: int
    contact: ClassVar[Contact] = NO_CONTACT


@dataclass(frozen=True)
class Dip:
    """Load the brush in paint cup `cup` (a full budget of paint)."""

    cup: str
    grey: float

    @property
    def contact(self) -> Contact:
        return paint_cup(self.cup)


@dataclass(frozen=True)
class Wipe:
    """Wipe the brush on the rim of paint cup `cup` (after a dip: no drips)."""

    cup: str

    @property
    def contact(self) -> Contact:
        return paint_cup(self.cup)


@dataclass(frozen=True)
class Wash:
    """Rinse the brush in the water cup `cup`."""

    cup: str
    contact: ClassVar[Contact] = WATER


@dataclass(frozen=True)
class Dry:
    """Dab the brush dry on the sponge."""

    contact: ClassVar[Contact] = SPONGE


@dataclass(frozen=True)
class Travel:
    """A pen-up move from one place to another (the motion stage chooses the path)."""

    start: Place
    end: Place
    contact: ClassVar[Contact] = NO_CONTACT


Operation = Union[Paint, HandPaint, Replay, Dip, Wipe, Wash, Dry, Travel, ChangeCanvas]
Painting = (Paint, HandPaint, Replay)  # the kinds that paint on the canvas: a block each


def painting_number(op: Operation) -> int:
    """What a problem report names a painting operation by: a stroke's index in its file
    (plain or with the hand), a replayed motion's number in its file."""
    match op:
        case Paint():
            return op.stroke.index
        case HandPaint():
            return op.paint.stroke.index
        case Replay():
            return op.number
    raise TypeError(f"not a painting operation: {op!r}")


def primitive_ops(cell: Cell) -> list[Operation]:
    """Every primitive the cell offers: dip and wipe at each paint cup, wash, dry."""
    out = [op for c in cell.paint_cups for op in (Dip(c.name, c.grey), Wipe(c.name))]
    return out + [Wash(cell.water_cup.name), Dry()]


def describe(op: Operation) -> str:
    """An operation in words, for messages and reports: "stroke 17", "dip in grey30"."""
    match op:
        case Paint():
            passes = f", pass {op.pass_index + 1} of {op.passes}" if op.passes > 1 else ""
            piece = f", piece {op.piece + 1} of {op.pieces}" if op.pieces > 1 else ""
            return f"stroke {op.stroke.index}{passes}{piece}"
        case HandPaint():
            return f"{describe(op.paint)} with hand motion {op.chosen}"
        case Replay():
            return f"motion {op.number} (canvas {op.sheet})"
        case ChangeCanvas():
            return f"change to canvas {op.sheet} of {op.sheets}"
        case Dip():
            return f"dip in {op.cup}"
        case Wipe():
            return f"wipe on {op.cup}"
        case Wash():
            return f"wash in {op.cup}"
        case Dry():
            return "dry on the sponge"
        case Travel():
            return f"travel from {_place_text(op.start)} to {_place_text(op.end)}"
    raise TypeError(f"not an operation: {op!r}")


def _place_text(place: Place) -> str:
    if isinstance(place, Station):
        return str(place)
    return f"({place[0] * 1e3:.1f}, {place[1] * 1e3:.1f}) mm"
