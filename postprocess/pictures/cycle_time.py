"""The cycle-time chart of `bristle simulate`, and the breakdown table it prints.

Two panels: seconds per phase (bars, with the share of the cycle), and the timeline of the
whole program (one coloured span per segment, by phase) under the number of strokes
painted so far, so a reader sees where the time goes and when.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from planner.motion.program import Phase, Program

COLOURS = {Phase.PAINT: "#2b6cb0", Phase.APPROACH: "#63b3ed", Phase.DIP: "#dd6b20",
           Phase.WIPE: "#f6ad55", Phase.WASH: "#38a169", Phase.DRY: "#d69e2e",
           Phase.TRAVEL: "#a0aec0", Phase.CANVAS_CHANGE: "#4a5568"}


def breakdown_table(program: Program) -> str:
    """Phase, seconds, share and segment count, one line each, then the total."""
    parts = program.breakdown()
    counts = dict.fromkeys(Phase, 0)
    for s in program.segments:
        counts[s.phase] += 1
    total = program.cycle_time
    lines = [f"{'phase':<10}{'time':>12}{'share':>8}{'segments':>10}"]
    for p in Phase:
        share = parts[p] / total if total > 0 else 0.0
        lines.append(f"{p.value:<10}{_clock(parts[p]):>12}{share:>8.1%}{counts[p]:>10}")
    lines.append(f"{'cycle':<10}{_clock(total):>12}{1:>8.0%}{len(program.segments):>10}")
    return "\n".join(lines)


def _clock(seconds: float) -> str:
    m, s = divmod(seconds, 60.0)
    h, m = divmod(m, 60.0)
    return f"{int(h)}:{int(m):02d}:{s:04.1f}" if h else f"{int(m)}:{s:04.1f}"


def cycle_time_chart(program: Program, path: str | Path, title: str = "") -> Path:
    """Write the chart (PNG) atomically; returns the path."""
    from common.plotting import pyplot

    plt = pyplot()

    from common.atomic import save_figure

    parts = program.breakdown()
    total = max(program.cycle_time, 1e-9)
    fig, (bars, line) = plt.subplots(2, 1, figsize=(9, 6.5), height_ratios=[1.1, 1])
    phases = list(Phase)
    y = np.arange(len(phases))
    values = [parts[p] / 60.0 for p in phases]
    bars.barh(y, values, color=[COLOURS[p] for p in phases])
    for i, p in enumerate(phases):
        bars.text(values[i], i, f"  {_clock(parts[p])} ({parts[p] / total:.0%})", va="center")
    bars.set_yticks(y, [p.value for p in phases])
    bars.invert_yaxis()
    bars.set_xlabel("minutes")
    bars.set_xlim(0, max(values) * 1.35 + 1e-9)
    bars.set_title(title or f"cycle time {_clock(program.cycle_time)} "
                   f"({len(program.segments)} segments)")
    strip = line.get_xaxis_transform()  # x in minutes, y in axes fractions
    for phase in phases:  # one collection per phase: thousands of segments draw in one call
        spans = [(s.t0 / 60.0, (s.t1 - s.t0) / 60.0) for s in program.segments
                 if s.phase is phase]
        if spans:
            line.broken_barh(spans, (0.0, 0.08), transform=strip, color=COLOURS[phase], lw=0)
    ends = [s.t1 / 60.0 for s in program.segments if s.phase is Phase.PAINT]
    line.step([0.0] + ends, np.arange(len(ends) + 1), where="post", color="#1a202c")
    line.set_xlim(0, total / 60.0)
    line.set_ylim(-0.1 * max(len(ends), 1), max(len(ends), 1) * 1.05)
    line.set_xlabel("program time (minutes); strip: phase of each segment")
    line.set_ylabel("strokes painted")
    fig.tight_layout()
    return save_figure(fig, path)
