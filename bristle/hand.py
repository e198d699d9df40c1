"""Painting with the artist's hand, as library calls: where the motions come from, the plan
painted with them, and what that costs the picture and carries of the artist's style.

    hand = bristle.load_hand("../shared/data/motions_60x6.npy")   # or a motion model (.pt)
    result = bristle.run("examples/house.json", out="out/house_hand", hand=hand)

`run(..., hand=...)` plans as always, then paints each stroke with the artist's motion
that fits it (`planner.ordering.hand_plan`). A stroke whose hand motion the arm cannot
follow (IK, limits, collisions, by the motion planner's rules) is painted plainly and
listed. The report adds the fidelity of the picture (PSNR and SSIM of the painted preview
against the reference: the rendered target when there is one, else the strokes as given)
for the plain plan and for the hand, and the style carried (`planner.motion.style`, measured
on the timed program: tilt, press spread, speed variation per stroke) against the artist's
recorded motions. The plain plan holds the brush vertical at one press (tilt 0, press
spread from its touch-down ramps only).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from planner.ordering.hand_plan import Hand, HandPlan, with_hand

SAMPLED = 256  # motions drawn from a motion model for a hand
PREVIEW_PX_PER_M = 2000


def load_hand(path, count: int = SAMPLED, seed: int = 0) -> Hand:
    """The motions of a bristle motion file (.json) or the paper's layout (.npy), or `count`
    motions sampled (with `seed`) from a motion model written by `bristle motion train`."""
    path = Path(path)
    if path.suffix.lower() == ".pt":
        from learn.motion_model.generate import sample
        from learn.motion_model.model_file import load_model

        return Hand(tuple(sample(load_model(path), count, seed)),
                    f"{path} ({count} samples, seed {seed})")
    from bristle.replay_job import read_motions

    return Hand(tuple(read_motions(path)[0]), str(path))


def hand_plan(plan, hand: Hand, cell, scene) -> tuple[HandPlan, list[str]]:
    """The plan painted by the hand, strokes it cannot paint left plain; report lines."""
    from bristle.replay_job import unfollowable_motions
    from planner.ordering.operations import HandPaint

    first = with_hand(plan, hand, cell)
    at = [i for i, op in enumerate(first.ops) if isinstance(op, HandPaint)]
    problems = unfollowable_motions(cell, [first.ops[i] for i in at], scene)
    plain = frozenset(at[k] for k in problems)
    result = replace(first, ops=tuple(op.paint if i in plain else op
                                      for i, op in enumerate(first.ops)))
    painted = result.hand_paints
    scaled = [op.press_scale for op in painted if op.press_scale < 1.0]
    lines = [f"painted with the hand of {hand.source}: {len(painted)} of {len(at)} strokes "
             f"({len({op.chosen for op in painted})} different motions of "
             f"{len(hand.motions)})"]
    if scaled:
        lines.append(f"  presses scaled to the brush's press_max in {len(scaled)} strokes "
                     f"(median scale {np.median(scaled):.2f})")
    if plain:
        lines.append(f"  painted plainly, the arm cannot follow their hand motion: {len(plain)}")
        lines += [f"    {problems[k]}" for k in sorted(problems)[:20]]
    return result, lines


def hand_figures(strokes, plan, painted: HandPlan, program, cell, target, out,
                 written: list) -> list[str]:
    """Fidelity and style lines for the report; DIR/hand_preview.png (reference | plain |
    hand) when `out` is given."""
    from skimage.metrics import peak_signal_noise_ratio, structural_similarity

    from planner.motion.style import motion_style, program_style, style_table
    from planner.strokes.raster import grid_shape, rasterize, write_png
    from postprocess.pictures.replay_sheet import painted_image

    size = (cell.canvas.width, cell.canvas.height)
    shape = grid_shape(size, PREVIEW_PX_PER_M)
    if target is None:
        reference, named = rasterize(list(strokes), size, shape=shape), "the strokes as given"
    else:
        import cv2

        reference = cv2.resize(np.asarray(target, dtype=float), shape[::-1],
                               interpolation=cv2.INTER_AREA)
        named = "the rendered target"
    brush = cell.tool.brush
    plain = painted_image(plan.ops, size, brush, PREVIEW_PX_PER_M)
    hand = painted_image(painted.ops, size, brush, PREVIEW_PX_PER_M)
    lines = [f"picture fidelity against {named} (preview at {1e3 / PREVIEW_PX_PER_M:g} mm "
             f"pixels):"]
    for name, image in (("plain plan", plain), ("with the hand", hand)):
        psnr = peak_signal_noise_ratio(reference, image, data_range=1.0)
        ssim = structural_similarity(reference, image, data_range=1.0)
        lines.append(f"  {name:<14} PSNR {psnr:6.2f} dB  SSIM {ssim:.3f}")
    from planner.ordering.operations import HandPaint, Paint

    rows = [(f"the hand's {len(painted.hand.motions)} motions",
             motion_style(painted.hand.motions))]
    if program is not None:
        rows += [("program: strokes with the hand", program_style(program, cell, (HandPaint,))),
                 ("program: strokes painted plainly", program_style(program, cell, (Paint,)))]
    lines += ["style per stroke (medians over strokes):", style_table(rows),
              "  a plain plan holds the brush vertical (tilt 0) at one press and one speed"]
    if out is not None:
        gap = np.ones((shape[0], 8))
        write_png(Path(out) / "hand_preview.png", np.hstack([reference, gap, plain, gap, hand]))
        written.append(Path(out) / "hand_preview.png")
        lines.append(f"  {Path(out) / 'hand_preview.png'}: {named} | plain plan | with the hand")
    return lines

