"""What the bristles may touch during a motion: one value type for the scene, planner, post
and verifier.

A motion is collision-checked "allowing contact X": the bristles (and only they) may touch
one object of the cell, everything else counts as a collision. The contacts are: none
(transfers, hovering), the canvas (painting), one paint cup's paint and rim (dipping and
wiping at that cup), the water (washing) and the sponge (drying). `Contact` values compare
and hash by what they allow, so they key collision checkers and routine rules directly;
nothing is ever spelled as a string and parsed back.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass


class Surface(enum.Enum):
    NONE = "none"
    CANVAS = "canvas"
    PAINT = "paint"  # a paint cup: its paint and rim (which cup: Contact.cup)
    WATER = "water"
    SPONGE = "sponge"


@dataclass(frozen=True)
class Contact:
    """The one object the bristles may touch (see the module notes)."""

    surface: Surface
    cup: str = ""  # the paint cup's name, for Surface.PAINT only

    def __post_init__(self):
        if (self.surface is Surface.PAINT) != bool(self.cup):
            raise ValueError(f"a paint-cup contact names its cup, no other contact does: "
                             f"{self.surface.value} with cup {self.cup!r}")

    def __str__(self) -> str:
        return f"paint in {self.cup}" if self.cup else self.surface.value


NO_CONTACT = Contact(Surface.NONE)
CANVAS = Contact(Surface.CANVAS)
WATER = Contact(Surface.WATER)
SPONGE = Contact(Surface.SPONGE)


def paint_cup(name: str) -> Contact:
    """The contact of dipping in (and wiping on) paint cup `name`."""
    return Contact(Surface.PAINT, name)
