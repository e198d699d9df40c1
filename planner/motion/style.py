"""How a timed program moves the brush while it paints: tilt, press and speed per stroke.

What the artist's hand carries into a painting is measured on the program itself, not on
the motions it was made from: every painting operation's painting segments are sampled at
`RATE_HZ`, the TCP pose comes from the forward kinematics of the planned joints, and per
stroke the median tilt from the canvas normal, the spread of the press (standard deviation
of the depth below the surface) and the variation of the TCP speed (standard deviation over
mean) are kept, over the stroke's core: the middle `CORE` of the time it is pressed, so the
touch-down and lift-off ramps every stroke has do not count. A plain plan holds the brush
vertical at one press and one speed there: tilt 0, spreads near 0. `motion_style` measures
recorded motions the same way (frames, not samples; speed only with a time base).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cell import kinematics as kin
from cell.layout import Cell
from planner.motion.program import Phase, Program
from planner.ordering.operations import Painting

RATE_HZ = 100.0
CORE = 0.6  # the middle share of a stroke's pressed samples that is measured


@dataclass(frozen=True)
class StrokeStyle:
    tilt: float  # rad, median over the core
    press_spread: float  # m, standard deviation of the press over the core
    speed_variation: float | None  # std / mean of the TCP speed over the core (None: untimed)


def _style(tilt: np.ndarray, press: np.ndarray, speed: np.ndarray | None) -> StrokeStyle | None:
    pressed = np.flatnonzero(press > 0)
    if len(pressed) < 5:
        return None
    cut = int(round(0.5 * (1.0 - CORE) * len(pressed)))
    core = pressed[cut:len(pressed) - cut]
    variation = None
    if speed is not None and speed[core].mean() > 0:
        variation = float(speed[core].std() / speed[core].mean())
    return StrokeStyle(float(np.median(tilt[core])), float(press[core].std()), variation)


def program_style(program: Program, cell: Cell, kinds: tuple = Painting) -> list[StrokeStyle]:
    """One StrokeStyle per painting operation of the program (of `kinds`) that presses the
    canvas."""
    X_CB = np.linalg.inv(cell.canvas.X_BC)
    out = []
    for timed in program.ops:
        if not isinstance(timed.op, kinds):
            continue
        segments = [s for s in timed.segments if s.phase is Phase.PAINT and s.duration > 0]
        if not segments:
            continue
        q = np.concatenate([s.trajectory.eval(np.linspace(
            0.0, s.duration, max(3, int(s.duration * RATE_HZ) + 1)))[0] for s in segments])
        t = np.concatenate([np.linspace(0.0, s.duration, max(3, int(s.duration * RATE_HZ) + 1))
                            + s.t0 for s in segments])
        X = X_CB @ kin.fk_tcp(cell.arm, q, cell.tool.X_FT)
        tilt = np.arccos(np.clip(-X[:, 2, 2], -1.0, 1.0))
        speed = np.linalg.norm(np.gradient(X[:, :3, 3], t, axis=0), axis=1)
        style = _style(tilt, -X[:, 2, 3], speed)
        if style is not None:
            out.append(style)
    return out


def motion_style(motions) -> list[StrokeStyle]:
    """One StrokeStyle per recorded motion that presses the paper."""
    out = []
    for m in motions:
        speed = None if m.t is None else np.linalg.norm(np.gradient(m.p, m.t, axis=0), axis=1)
        style = _style(m.tilt, -m.p[:, 2], speed)
        if style is not None:
            out.append(style)
    return out


def style_table(rows: list[tuple[str, list[StrokeStyle]]]) -> str:
    """Median over strokes of each figure, one row per source."""
    lines = [f"{'':<34} {'strokes':>7} {'tilt':>7} {'press spread':>12} {'speed var.':>10}"]
    for name, styles in rows:
        if not styles:
            lines.append(f"{name:<34} {0:>7}")
            continue
        tilt = np.degrees(np.median([s.tilt for s in styles]))
        press = np.median([s.press_spread for s in styles]) * 1e3
        speeds = [s.speed_variation for s in styles if s.speed_variation is not None]
        speed = f"{np.median(speeds):.2f}" if speeds else "untimed"
        lines.append(f"{name:<34} {len(styles):>7} {tilt:>5.1f}° {press:>9.2f} mm {speed:>10}")
    return "\n".join(lines)
