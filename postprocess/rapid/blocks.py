"""The timed program cut into resume blocks: the unit a RAPID program restarts by.

A RAPID routine is also a contact rule: the verifier allows the bristles to touch the
canvas only inside stroke and replay routines, a cup only inside that cup's Dip/Wipe
routine, and so on (`rapid.symbols.RoutineRules`). The program's operations already say
which is which (`planner.motion.program.TimedOp`): every Paint or Replay becomes a routine
of its own, every dip, wipe, wash and dry a call of its shared routine, and transfers and
canvas changes (no contact) stay in the runner between calls.

Block j is everything from the end of stroke j-1 to the end of stroke j (j = 1..N, a
stroke being a Paint or a Replay; the gap holds the transfers, dips, wipes, washes, dries
and canvas changes in between); the tail is what follows the last stroke. Blocks are the
unit of resuming: block j runs only while the persistent counter says stroke j is not
painted yet.
"""

from __future__ import annotations

from dataclasses import dataclass

from cell.contact import NO_CONTACT
from planner.motion.program import Program, TimedOp
from planner.ordering.operations import Dip, Painting, Travel


@dataclass(frozen=True, eq=False)
class Block:
    number: int  # 1..N for stroke blocks, N + 1 for the tail
    gap: tuple[TimedOp, ...]  # operations before the stroke (transfers included)
    stroke: TimedOp | None  # its Paint or Replay; None for the tail
    cup: str = ""  # the cup the stroke was last dipped in ("" before any dip)

    @property
    def leading_travel(self) -> tuple[TimedOp, ...]:
        """The transfers before the gap's first operation that is not one."""
        k = next((i for i, t in enumerate(self.gap) if not isinstance(t.op, Travel)),
                 len(self.gap))
        return self.gap[:k]

    @property
    def has_dip(self) -> bool:
        return any(isinstance(t.op, Dip) for t in self.gap)


class BlockError(ValueError):
    """A program whose segments do not fit its operations' routines (names the segment)."""


def program_blocks(program: Program) -> list[Block]:
    """Blocks 1..N (one per stroke, in painting order) and the tail (number N + 1)."""
    blocks, gap, cup, index = [], [], "", 0
    for timed in program.ops:
        for seg in timed.segments:
            if seg.contact not in (NO_CONTACT, timed.op.contact):
                raise BlockError(f"segment {index} ({seg.phase.value}, contact {seg.contact}) "
                                 f"belongs to {type(timed.op).__name__}, whose routine allows "
                                 f"contact {timed.op.contact} only")
            index += 1
        if isinstance(timed.op, Dip):
            cup = timed.op.cup
        if isinstance(timed.op, Painting):
            blocks.append(Block(len(blocks) + 1, tuple(gap), timed, cup))
            gap = []
        else:
            gap.append(timed)
    blocks.append(Block(len(blocks) + 1, tuple(gap), None, cup))
    return blocks
