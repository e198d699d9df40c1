"""Pictures of a plan: the painting as planned beside the input, and the order of work.

* `write_preview`: two rasters side by side (`planner.strokes.raster`), left the input strokes as
  given (their own greys and widths, input order), right the plan's pieces in plan order
  (cup greys, passes and budget pieces as painted).
* `write_order_plot`: every piece's centreline coloured by when it is painted, the pen-up
  moves on the canvas as thin lines, and a marker where each colour change begins.
"""

from __future__ import annotations

import os
from typing import Sequence

import numpy as np

from common.atomic import save_figure
from planner.ordering.operations import Dip, Paint, Station, Travel
from planner.ordering.plan import Plan
from planner.strokes.raster import grid_shape, rasterize, write_png
from planner.strokes.stroke import Stroke

PREVIEW_PX_PER_M = 2000  # 0.5 mm pixels
_GAP_PX = 8


def preview_image(strokes: Sequence[Stroke], plan: Plan,
                  px_per_m: float = PREVIEW_PX_PER_M) -> np.ndarray:
    """Grey image: the input strokes | a white gap | the painting as planned."""
    shape = grid_shape(plan.canvas_size, px_per_m)
    left = rasterize(strokes, plan.canvas_size, shape=shape)
    right = rasterize([op.stroke for op in plan.paints], plan.canvas_size, shape=shape)
    gap = np.full((shape[0], _GAP_PX), 1.0)
    return np.hstack([left, gap, right])


def write_preview(path: str | os.PathLike, strokes: Sequence[Stroke], plan: Plan,
                  px_per_m: float = PREVIEW_PX_PER_M) -> np.ndarray:
    image = preview_image(strokes, plan, px_per_m)
    write_png(path, image)
    return image


def write_order_plot(path: str | os.PathLike, plan: Plan) -> None:
    """The order of work as a PNG (see the module notes)."""
    from common.plotting import pyplot

    plt = pyplot()
    from matplotlib.collections import LineCollection  # after the backend is chosen

    w, h = plan.canvas_size
    paints = plan.paints
    lines = [op.stroke.centreline(5e-4)[0] for op in paints]
    moves = [np.array([op.start, op.end]) for op in plan.ops
             if isinstance(op, Travel) and not isinstance(op.start, Station)
             and not isinstance(op.end, Station)]
    starts, cup, change = [], None, False  # the first stroke after each change of cup
    for op in plan.ops:
        if isinstance(op, Dip):
            change, cup = op.cup != cup, op.cup
        elif isinstance(op, Paint) and change:
            starts.append(op.stroke.start)
            change = False
    fig, ax = plt.subplots(figsize=(7.5, 6.2 * h / w + 0.4), dpi=120)
    ax.add_patch(plt.Rectangle((0, 0), w, h, fill=False, lw=0.8, color="0.3"))
    ax.add_collection(LineCollection(moves, colors="0.55", linewidths=0.3, label="pen-up moves"))
    strokes = LineCollection(lines, cmap="viridis", linewidths=1.2)
    strokes.set_array(np.arange(len(lines)))
    ax.add_collection(strokes)
    if starts:
        p = np.array(starts)
        ax.scatter(p[:, 0], p[:, 1], s=14, marker="o", facecolors="none", edgecolors="crimson",
                   linewidths=0.8, label=f"a new grey starts ({len(starts) - 1} changes)",
                   zorder=3)
    fig.colorbar(strokes, ax=ax, fraction=0.04, pad=0.02, label="painting order (piece)")
    s = plan.summary.planned
    ax.set_title(f"{plan.summary.order} order: {len(paints)} pieces, {s.colour_changes} colour "
                 f"changes, {s.travel_canvas:.2f} m pen-up on the canvas", fontsize=9)
    ax.set_xlim(-0.03 * w, 1.03 * w)
    ax.set_ylim(-0.03 * h, 1.03 * h)
    ax.set_aspect("equal")
    ax.set_xlabel("canvas x (m)")
    ax.set_ylabel("canvas y (m)")
    ax.legend(loc="upper right", fontsize=7, framealpha=0.8)
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
