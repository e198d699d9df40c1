"""The cycle-time chart of `bristle simulate`, and the breakdown table it prints.

Two panels: seconds per phase (bars, with the share of the cycle), and the timeline of the
whole program (one coloured span per segment, by phase) under the number of strokes
painted so far, so a reader sees where the time goes and when. The chart draws a
`Timeline`, each segment's phase and span: a few hundred kB where the program, with its
trajectories, is tens of MB, so a job hands it to its picture worker and goes on.
"""

from __future__ import annotations

from dataclasses import dataclass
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


@dataclass(frozen=True, eq=False)
class Timeline:
    """Each segment's phase and start and end in program time (s), in time order."""

    phases: tuple[Phase, ...]
    t0: np.ndarray
    t1: np.ndarray

    @classmethod
    def of(cls, program: Program) -> "Timeline":
        segments = program.segments
        return cls(tuple(s.phase for s in segments), np.array([s.t0 for s in segments]),
                   np.array([s.t1 for s in segments]))

    @property
    def cycle_time(self) -> float:
        return float(self.t1[-1] - self.t0[0]) if self.phases else 0.0

    def breakdown(self) -> dict[Phase, float]:
        """Seconds in each phase, in Phase order (as `Program.breakdown`)."""
        out = dict.fromkeys(Phase, 0.0)
        for phase, t0, t1 in zip(self.phases, self.t0, self.t1):
            out[phase] += t1 - t0
        return out


def cycle_time_chart(timeline: Timeline, path: str | Path, title: str = "") -> Path:
    """Write the chart of a program's `Timeline` (PNG) atomically; returns the path."""
    from common.plotting import pyplot

    plt = pyplot()

    from common.atomic import save_figure

    parts = timeline.breakdown()
    total = max(timeline.cycle_time, 1e-9)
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
    bars.set_title(title or f"cycle time {_clock(timeline.cycle_time)} "
                   f"({len(timeline.phases)} segments)")
    strip = line.get_xaxis_transform()  # x in minutes, y in axes fractions
    of_phase = np.array([p.value for p in timeline.phases])
    for phase in phases:  # one collection per phase: thousands of segments draw in one call
        k = of_phase == phase.value
        if k.any():
            spans = np.column_stack([timeline.t0[k], timeline.t1[k] - timeline.t0[k]]) / 60.0
            line.broken_barh(spans, (0.0, 0.08), transform=strip, color=COLOURS[phase], lw=0)
    ends = list(timeline.t1[of_phase == Phase.PAINT.value] / 60.0)
    line.step([0.0] + ends, np.arange(len(ends) + 1), where="post", color="#1a202c")
    line.set_xlim(0, total / 60.0)
    line.set_ylim(-0.1 * max(len(ends), 1), max(len(ends), 1) * 1.05)
    line.set_xlabel("program time (minutes); strip: phase of each segment")
    line.set_ylabel("strokes painted")
    fig.tight_layout()
    return save_figure(fig, path)
