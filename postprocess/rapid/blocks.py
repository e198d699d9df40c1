"""The timed program seen as a RAPID program sees it: operations, routines and resume blocks.

A RAPID routine is also a contact rule: the verifier allows the bristles to touch the
canvas only inside stroke routines, a cup only inside that cup's Dip/Wipe routine, and so
on (`rapid.symbols.routine_contact`). So the post groups consecutive segments into
operations by `op_index` (a transfer is always an operation of its own, even where it
shares the index of the operation it leads to), and puts every operation into the routine
whose contact set it needs; transfers (contact `none`) stay in the runner between calls.

Block j is everything from the end of stroke j-1 to the end of stroke j (j = 1..N; the
gap holds the transfers, dips, wipes, washes and dries in between); the tail is what
follows the last stroke. Blocks are the unit of resuming: block j runs only while the
persistent counter says stroke j is not painted yet.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell.layout import Cell
from planner.motion.program import Program, Segment, Target

#: Operation kind of a segment kind; the first kind present in an operation wins.
_KIND_OF_PHASE = (("painting", "stroke"), ("dipping", "dip"), ("wiping", "wipe"),
                  ("washing", "wash"), ("drying", "dry"))
ATTACHED = "approach"  # approach-only operations belong to the stroke next to them


@dataclass(frozen=True, eq=False)
class Op:
    """One operation of the program: the segments that realise one plan operation."""

    kind: str  # "stroke", "dip", "wipe", "wash", "dry" or "travel"
    segments: tuple[Segment, ...]
    cup: str = ""  # dip/wipe: that cup; stroke: the cup it was last dipped in; wash: water
    number: int = 0  # strokes: 1..N in painting order

    @property
    def targets(self) -> tuple[Target, ...]:
        return tuple(t for seg in self.segments for t in seg.targets)

    @property
    def contact(self) -> str:
        """The contact set its routine allows (see the module notes)."""
        return {"stroke": "paint", "dip": f"dip:{self.cup}", "wipe": f"dip:{self.cup}",
                "wash": "water", "dry": "sponge"}.get(self.kind, "none")

    def q_start(self) -> np.ndarray:
        """The configuration the operation starts from (its first trajectory at t = 0)."""
        q, _, _ = self.segments[0].trajectory.eval(np.zeros(1))
        return np.asarray(q, dtype=float)[0]

    @property
    def stroke_index(self) -> int:
        return next((s.stroke_index for s in self.segments if s.kind == "painting"), -1)


@dataclass(frozen=True, eq=False)
class Block:
    number: int  # 1..N for stroke blocks, N + 1 for the tail
    gap: tuple[Op, ...]  # operations before the stroke (transfers included)
    stroke: Op | None  # None for the tail

    @property
    def leading_travel(self) -> tuple[Op, ...]:
        """The transfers before the gap's first non-travel operation."""
        k = next((i for i, op in enumerate(self.gap) if op.kind != "travel"), len(self.gap))
        return self.gap[:k]

    @property
    def has_dip(self) -> bool:
        return any(op.kind == "dip" for op in self.gap)


class BlockError(ValueError):
    """A program whose segments do not form RAPID routines (names the segment)."""


def _kind(segments: list[Segment]) -> str:
    kinds = {s.kind for s in segments}
    return next((k for phase, k in _KIND_OF_PHASE if phase in kinds), "travel")


def _cup_of(seg: Segment, cell: Cell, index: int) -> str:
    names = {c.name for c in cell.cups}
    if seg.label in names:
        return seg.label
    if seg.contact.startswith("dip:") and seg.contact[4:] in names:
        return seg.contact[4:]
    raise BlockError(f"segment {index} ({seg.kind}): cannot tell which cup it is at: label "
                     f"{seg.label!r} and contact {seg.contact!r} name no cup of the cell")


def _operations(program: Program, cell: Cell) -> list[Op]:
    groups: list[list[int]] = []
    for i, seg in enumerate(program.segments):
        last = program.segments[groups[-1][-1]] if groups else None
        if last is not None and last.op_index == seg.op_index and (
                last.kind == "travel") == (seg.kind == "travel"):
            groups[-1].append(i)
        else:
            groups.append([i])
    ops = []
    for idx in groups:
        segs = [program.segments[i] for i in idx]
        kind = _kind(segs)
        cup = ""
        if kind in ("dip", "wipe"):
            cup = _cup_of(next(s for s in segs if s.kind in ("dipping", "wiping")), cell, idx[0])
        elif kind == "wash":
            cup = cell.water_cup.name
        ops.append(Op(kind, tuple(segs), cup))
    return _attach_approaches(ops)


def _attach_approaches(ops: list[Op]) -> list[Op]:
    """Merge approach-only operations into the stroke they lead into (or out of)."""
    out: list[Op] = []
    pending: list[Segment] = []
    for op in ops:
        only_approach = op.kind == "travel" and all(s.kind == ATTACHED for s in op.segments)
        if only_approach and out and out[-1].kind == "stroke" and not pending:
            out[-1] = Op("stroke", out[-1].segments + op.segments)
        elif only_approach:
            pending.extend(op.segments)
        elif op.kind == "stroke":
            out.append(Op("stroke", tuple(pending) + op.segments))
            pending = []
        else:
            if pending:  # approaches that lead nowhere near a stroke stay transfers
                out.append(Op("travel", tuple(pending)))
                pending = []
            out.append(op)
    if pending:
        out.append(Op("travel", tuple(pending)))
    return out


def program_blocks(program: Program, cell: Cell) -> list[Block]:
    """Blocks 1..N (one per stroke, in painting order) and the tail (number N + 1)."""
    blocks, gap, cup, number = [], [], "", 0
    index = {id(s): i for i, s in enumerate(program.segments)}
    for op in _operations(program, cell):
        for seg in op.segments:
            if seg.contact not in ("none", op.contact):
                raise BlockError(
                    f"segment {index[id(seg)]} ({seg.kind}, contact {seg.contact!r}) belongs "
                    f"to a {op.kind} operation, whose routine allows contact {op.contact!r} only")
        if op.kind == "dip":
            cup = op.cup
        if op.kind == "stroke":
            number += 1
            blocks.append(Block(number, tuple(gap), Op("stroke", op.segments, cup, number)))
            gap = []
        else:
            gap.append(op)
    blocks.append(Block(number + 1, tuple(gap), None))
    return blocks
