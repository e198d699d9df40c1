"""A plan painted with the artist's hand: every stroke with a recorded (or generated)
motion of the artist's, warped onto it.

The plan is made as for any painting (order, dips, washes: `planner.ordering.plan`); then
each `Paint` becomes a `HandPaint` of the same stroke with the motion that fits it best
(`planner.brush_motions.warp`). The job (`bristle.hand`) turns back to plain Paints the
ones whose hand motion the arm cannot follow, and reports them.
"""

from __future__ import annotations

from dataclasses import dataclass
from cell.layout import Cell
from common.errors import UserError
from planner.brush_motions.motion import BrushMotion
from planner.brush_motions.warp import choose, motion_shape, warp_onto
from planner.ordering.operations import HandPaint, Operation, Paint
from planner.ordering.plan import Plan


class HandError(UserError, ValueError):
    """No motion of the hand touches the paper."""


@dataclass(frozen=True, eq=False)
class Hand:
    """The motions a picture is painted with (recorded, or sampled from a motion model) and
    where they came from."""

    motions: tuple[BrushMotion, ...]
    source: str


@dataclass(frozen=True, eq=False)
class HandPlan:
    """The plan's operations with its Paints painted by the hand (what `plan_motion` reads:
    `ops`, `source`, `source_sha256`), and the plain plan it came from."""

    ops: tuple[Operation, ...]
    plan: Plan
    hand: Hand

    @property
    def source(self) -> str:
        return self.plan.source

    @property
    def source_sha256(self) -> str:
        return self.plan.source_sha256

    @property
    def hand_paints(self) -> list[HandPaint]:
        return [op for op in self.ops if isinstance(op, HandPaint)]


def with_hand(plan: Plan, hand: Hand, cell: Cell) -> HandPlan:
    """`plan` with each Paint painted by the motion of the hand that fits its stroke best."""
    brush = cell.tool.brush
    motions = hand.motions
    shapes = [motion_shape(m, brush) for m in motions]
    if all(shape is None for shape in shapes):
        raise HandError(f"{hand.source or 'the hand'}: none of its {len(motions)} motions "
                        f"touches the paper (z <= 0)")
    ops = []
    for op in plan.ops:
        if isinstance(op, Paint):
            k = choose(op.stroke, shapes, brush)
            w = warp_onto(motions[k], op.stroke, brush, k)
            op = HandPaint(op, w.motion, k, w.press_scale, w.twist)
        ops.append(op)
    return HandPlan(tuple(ops), plan, hand)
