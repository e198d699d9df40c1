"""Brush motions drawn so a person can judge generated ones against the artist's by eye.

One column per motion, two views: from above (the tip path on the paper, x and y in mm
from the cell centre) and from the side, looking across the stroke (the horizontal axis is
the path's main direction in the paper plane, so any stroke is seen side on; the paper
surface is the line z = 0 and the press shows below it). Every `every` frames the brush is
drawn as a line from the tip `BRUSH_MM` up its axis towards the handle, so lean and roll
changes show; the path is coloured from its first frame (dark) to its last (light).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from common.atomic import save_figure

BRUSH_MM = 12.0  # length of the drawn brush axis
PANEL_IN = 1.9  # inches per column


def motion_sheet(path, panels, title: str = "", every: int = 5,
                 columns: int | None = None) -> Path:
    """Draw `panels` = [(label, BrushMotion), ...] side by side into a PNG at `path`, in
    bands of `columns` motions (default: one band)."""
    from common.plotting import pyplot

    plt = pyplot()

    panels = list(panels)
    if not panels:
        raise ValueError("no motions to draw")
    columns = min(columns or len(panels), len(panels))
    bands = -(-len(panels) // columns)
    fig, axes = plt.subplots(2 * bands, columns, squeeze=False,
                             figsize=(PANEL_IN * columns, 2 * PANEL_IN * bands + 0.6))
    for ax in axes[:, len(panels) % columns or columns:][-2:].ravel():
        ax.set_visible(False)  # the last band's empty places
    for k, (label, motion) in enumerate(panels):
        band, column = divmod(k, columns)
        top, side = axes[2 * band, column], axes[2 * band + 1, column]
        p = motion.p * 1000.0
        handle = p - BRUSH_MM * motion.axis  # the axis points from the handle to the tip
        along = _main_direction(p[:, :2])
        views = ((top, p[:, :2], handle[:, :2], "x mm", "y mm"),
                 (side, np.column_stack([p[:, :2] @ along, p[:, 2]]),
                  np.column_stack([handle[:, :2] @ along, handle[:, 2]]), "along mm", "z mm"))
        for ax, tip, up, xlabel, ylabel in views:
            for k in range(0, motion.frames, every):
                ax.plot([tip[k, 0], up[k, 0]], [tip[k, 1], up[k, 1]], color="0.6", lw=0.7)
            ax.scatter(tip[:, 0], tip[:, 1], c=np.arange(motion.frames), cmap="viridis", s=4,
                       zorder=3)
            ax.plot(tip[:, 0], tip[:, 1], color="k", lw=0.6, zorder=2)
            ax.set_aspect("equal", adjustable="datalim")
            ax.tick_params(labelsize=6)
            ax.set_xlabel(xlabel, fontsize=6)
            ax.set_ylabel(ylabel, fontsize=6)
        side.axhline(0.0, color="tab:brown", lw=0.8)  # the paper surface
        tilt = np.degrees(np.median(motion.tilt))
        top.set_title(f"{label}\n{motion.frames} frames, tilt {tilt:.0f} deg", fontsize=7)
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return save_figure(fig, path)


def _main_direction(xy: np.ndarray) -> np.ndarray:
    """Unit vector along which the path's points spread most (x when they do not spread)."""
    centred = xy - xy.mean(axis=0)
    if not np.any(centred):
        return np.array([1.0, 0.0])
    direction = np.linalg.svd(centred, full_matrices=False)[2][0]
    return direction if direction @ (xy[-1] - xy[0]) >= 0 else -direction
