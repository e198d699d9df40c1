"""The strokes of one stroke file, with where they came from: what every stage downstream of
the reader needs to know about the file, so none of them reads it again.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from planner.strokes.stroke import Stroke


@dataclass(frozen=True, eq=False)
class StrokeSet(Sequence):
    """Strokes in canvas metres and painting order (a sequence of `Stroke`), the file they
    were read from and the sha256 of its bytes as read ("" for strokes made in memory)."""

    strokes: tuple[Stroke, ...]
    source: str = ""
    sha256: str = ""

    def __post_init__(self):
        object.__setattr__(self, "strokes", tuple(self.strokes))

    def __len__(self) -> int:
        return len(self.strokes)

    def __getitem__(self, i):
        return self.strokes[i]

    def with_strokes(self, strokes) -> "StrokeSet":
        """Other strokes (quantised, restyled) from the same file."""
        return StrokeSet(tuple(strokes), self.source, self.sha256)
