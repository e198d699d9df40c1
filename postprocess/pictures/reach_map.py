"""The reachability map of `bristle check`: where on the canvas the vertical brush reaches.

The canvas seen from above (canvas frame, mm), each grid cell coloured by the margin of the
best arm configuration to its nearest joint limit, worst over the painting yaws (see
`cell.reach`); cells the brush cannot reach at every yaw are grey. Strokes are drawn
on top as their centrelines, the failing ones in red with their index.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from planner.motion.reach_check import CheckReport, ReachMap

MAP_INCHES = (5.75, 8.0)  # the largest map drawn, width and height
BAR_INCHES = 3.5  # the colour bar's least height (its label is about 3 in long)
MIN_WIDTH = 6.0  # inches: room for the title over a narrow map


def reach_map_png(rmap: ReachMap, path: str | Path, strokes=(), report: CheckReport | None = None,
                  title: str = "") -> Path:
    """Write the map (PNG) atomically; returns the path."""
    from common.atomic import save_figure
    from common.plotting import pyplot

    plt = pyplot()
    from matplotlib.collections import LineCollection  # after the backend is chosen

    failed = set(report.failed_strokes) if report is not None else set()
    u, v = rmap.u * 1e3, rmap.v * 1e3
    du, dv = (u[1] - u[0] if len(u) > 1 else 1.0), (v[1] - v[0] if len(v) > 1 else 1.0)
    extent = (u[0] - du / 2, u[-1] + du / 2, v[0] - dv / 2, v[-1] + dv / 2)
    fig, ax, bar = _layout(plt, (extent[3] - extent[2]) / (extent[1] - extent[0]))
    image = ax.imshow(np.degrees(rmap.margin), origin="lower", extent=extent, cmap="viridis",
                      vmin=0.0, interpolation="nearest")
    fig.colorbar(image, cax=bar, label="margin to the nearest joint limit (deg)")
    shade = np.zeros(rmap.reachable.shape + (4,))
    shade[~rmap.reachable] = (0.55, 0.55, 0.55, 1.0)
    ax.imshow(shade, origin="lower", extent=extent, interpolation="nearest")
    lines = {False: [], True: []}  # one collection each: hundreds of plot calls take a second
    for s in strokes:
        pts, _ = s.centreline(1e-3)
        bad = s.index in failed
        lines[bad].append(pts * 1e3)
        if bad:
            ax.annotate(str(s.index), pts[0] * 1e3, color="red", fontsize=8)
    ax.add_collection(LineCollection(lines[False], colors="white", linewidths=0.6, alpha=0.8))
    ax.add_collection(LineCollection(lines[True], colors="red", linewidths=1.6))
    ax.set_xlabel("canvas x (mm)")
    ax.set_ylabel("canvas y (mm)")
    reached = rmap.reachable.mean()
    fig.suptitle(title or f"vertical brush reach: {reached:.0%} of the canvas"
                 + (f", {len(failed)} stroke(s) fail" if failed else ""), y=0.99, va="top")
    return save_figure(fig, path)


def _layout(plt, aspect: float):
    """A figure with the map's axes at one scale on both axes (the canvas's height / width
    `aspect`), at most MAP_INCHES on a side and a colour bar at least BAR_INCHES tall beside
    it, placed by hand: matplotlib's constrained layout took a third of the picture's 0.3 s,
    and the picture is what `bristle check` waits for last."""
    left, right, bottom, top, gap, bar = 0.75, 0.8, 0.55, 0.45, 0.2, 0.2
    scale = min(MAP_INCHES[0], MAP_INCHES[1] / aspect)  # the map's width, inches
    map_w, map_h = scale, scale * aspect
    band = max(map_h, BAR_INCHES)  # the map centred beside a bar that holds its label
    width = max(left + map_w + gap + bar + right, MIN_WIDTH)
    height = bottom + band + top
    fig = plt.figure(figsize=(width, height))
    ax = fig.add_axes((left / width, (bottom + (band - map_h) / 2) / height, map_w / width,
                       map_h / height))
    cax = fig.add_axes(((left + map_w + gap) / width, bottom / height, bar / width,
                        band / height))
    return fig, ax, cax
