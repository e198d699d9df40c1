"""Cutting a take into strokes: contact by a height cut-off, one motion per stroke on its cell.

Contact is the tip at or below the cut-off (`cutoff`, default 0: the paper surface; z is
the tip's height in the sheet frame, negative when the bristles are pressed), found with
hysteresis: contact begins at the first frame at or below the cut-off and holds until the
tip rises more than `HYSTERESIS_M` (1 mm, several times the smoothed tip noise) above it,
so noise at the surface does not split a stroke. The contact's last frame is then the last
one at or below the cut-off, so both ends are exact cut-off crossings. Touches shorter than
`MIN_CONTACT_S` are not strokes (noted). A hidden stretch leaves the contact state as it
was, so a long gap inside a stroke keeps it whole; its frames are dropped from the motion
and the stroke is flagged.

Each stroke keeps up to `APPROACH_S` before and `LIFT_S` after its contact (0.25 s, 30
frames at 120 fps), never past half-way to the neighbouring stroke nor across a hidden
stretch. Its cell is where the centre of its contact path's bounding box falls on the grid
(`planner.brush_motions.sheet.Grid`: columns x rows of square cells from `origin`, the
grid's lower-left corner in S, numbered row-major from 1 at the lower left); all 347 of the
paper's recorded motions have that point in their own cell, where the median of the
contact points would put 10 of them in a neighbour. Positions are relative to that cell's centre.

A stretch where the tip could not be placed (brush or paper hidden), outside any contact,
may hide a whole stroke: when the tip went out of sight heading down fast enough to reach
the cut-off within the stretch, came back rising as if from it, and was at most
`LOST_STROKE_HEIGHT_M` (20 mm) above it at both ends. Such a stretch is reported as a
dropped stroke, like a stroke whose contact lies outside the grid. A take without any
contact is an error.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

from common.errors import Diagnostic
from learn.mocap.motive import MocapFileError, MotiveTake, read_motive_csv
from learn.mocap.tip import TipPath, tip_path
from learn.mocap.track import pose_track, runs
from planner.brush_motions.motion import BrushMotion
from planner.brush_motions.sheet import Grid

HYSTERESIS_M = 1e-3
MIN_CONTACT_S = 0.05
APPROACH_S = 0.25
LIFT_S = 0.25
LOST_STROKE_HEIGHT_M = 20e-3
DROPPED = "dropped"  # the kind of a problem that costs a painted stroke


@dataclass(frozen=True)
class SplitOptions:
    """What `split_take` needs besides the take: the tip offset p_BT (m, in the Brush body's
    frame), the rigid bodies' names, the cut-off height (m) and the sheet's grid."""

    tip_offset: tuple[float, float, float]
    brush: str = "Brush"
    paper: str = "Paper"
    cutoff: float = 0.0
    grid: Grid = field(default_factory=Grid)


@dataclass(frozen=True, eq=False)
class SplitStroke:
    """One stroke's motion and, for each of its frames, the take row it came from."""

    motion: BrushMotion
    rows: np.ndarray


@dataclass(frozen=True, eq=False)
class SplitResult:
    take: MotiveTake
    options: SplitOptions
    strokes: tuple[SplitStroke, ...]
    # kind "dropped": a painted stroke not in the output ("ignored": a touch too short to be one)
    issues: tuple[Diagnostic, ...]

    @property
    def motions(self) -> list[BrushMotion]:
        return [s.motion for s in self.strokes]

    def metadata(self) -> dict:
        """Take metadata for bristle's motion file."""
        g = self.options.grid
        return {
            "made_by": "bristle mocap split",
            "take": self.take.name,
            "take_file": self.take.path.name,
            "format_version": self.take.version,
            "brush": self.options.brush,
            "paper": self.options.paper,
            "tip_offset_mm": [v * 1000 for v in self.options.tip_offset],
            "cutoff_mm": self.options.cutoff * 1000,
            "grid": {"columns": g.columns, "rows": g.rows, "cell_mm": g.cell * 1000,
                     "origin_mm": [v * 1000 for v in g.origin]},
            "take_frames": [[int(self.take.frames[s.rows[0]]), int(self.take.frames[s.rows[-1]])]
                            for s in self.strokes],
        }


def split_take(path: str | os.PathLike, options: SplitOptions) -> SplitResult:
    """Read a Motive take and cut it into strokes."""
    take = read_motive_csv(path, [options.brush, options.paper])
    tracks = {name: pose_track(name, take.t, b.p, b.q, take.frame_time)
              for name, b in take.bodies.items()}
    tip = tip_path(take.t, tracks[options.paper], tracks[options.brush],
                   np.asarray(options.tip_offset, dtype=float))
    return split_tip_path(take, tip, options)


def usable_motions(result: SplitResult, allow_dropped: bool = False) -> list[BrushMotion]:
    """The motions of a split, refusing one that dropped painted strokes unless allowed."""
    dropped = [i.why for i in result.issues if i.kind == DROPPED]
    where = result.take.path
    if not result.strokes:
        raise MocapFileError(f"{where}: no stroke could be kept:\n  " + "\n  ".join(dropped))
    if dropped and not allow_dropped:
        raise MocapFileError(f"{where}: {len(dropped)} painted stroke(s) could not be kept "
                             f"(allow dropped strokes to keep the other {len(result.strokes)}):"
                             f"\n  " + "\n  ".join(dropped))
    return result.motions


def contact_phase(motion: BrushMotion) -> BrushMotion:
    """The motion from its first to its last contact frame: what the paper's layout kept."""
    i0, i1 = motion.contact
    return BrushMotion(p=motion.p[i0:i1 + 1], R=motion.R[i0:i1 + 1],
                       t=motion.t[i0:i1 + 1] - motion.t[i0], centre=motion.centre,
                       cell=motion.cell, contact=(0, i1 - i0), flags=motion.flags,
                       source=motion.source, index=motion.index)


def contact_runs(z: np.ndarray, valid: np.ndarray, cutoff: float) -> list[tuple[int, int]]:
    """(first, last) frames of each contact, by the cut-off with hysteresis (module notes)."""
    event = np.where(valid & (z <= cutoff), 1, np.where(valid & (z > cutoff + HYSTERESIS_M), -1, 0))
    last_event = np.maximum.accumulate(np.where(event != 0, np.arange(len(z)), -1))
    state = (last_event >= 0) & (event[np.maximum(last_event, 0)] == 1)
    below = valid & (z <= cutoff)
    return [(int(a), int(a + np.flatnonzero(below[a:b + 1])[-1])) for a, b in runs(state)]


def split_tip_path(take: MotiveTake, tip: TipPath, options: SplitOptions) -> SplitResult:
    z = tip.p[:, 2]
    dt = take.frame_time

    def where(a: int, b: int) -> str:
        return f"frames {take.frames[a]}-{take.frames[b]}, lines {take.lines[a]}-{take.lines[b]}"

    if not (tip.valid & (z <= options.cutoff)).any():
        low = int(np.nanargmin(np.where(tip.valid, z, np.inf)))
        raise MocapFileError(f"{take.path}: no contact: the tip never reached the cut-off of "
                             f"{options.cutoff * 1000:g} mm (lowest {z[low] * 1000:.1f} mm, at "
                             f"line {take.lines[low]}): expected strokes painted on the sheet")
    issues, contacts = [], []
    for a, e in contact_runs(z, tip.valid, options.cutoff):
        if take.t[e] - take.t[a] < MIN_CONTACT_S:
            issues.append(Diagnostic("touch", f"touch of {take.t[e] - take.t[a]:.3f} s at "
                                     f"{where(a, e)} ignored: shorter than {MIN_CONTACT_S:g} s",
                                     "ignored"))
        else:
            contacts.append((a, e))
    issues += _hidden_strokes(take, tip, contacts, options.cutoff, where)
    strokes = []
    for k, (a, e) in enumerate(contacts):
        lo = (contacts[k - 1][1] + a) // 2 + 1 if k else 0
        hi = (e + contacts[k + 1][0]) // 2 if k + 1 < len(contacts) else len(z) - 1
        first = _extend(tip.valid, a, -1, max(lo, a - int(round(APPROACH_S / dt))))
        last = _extend(tip.valid, e, +1, min(hi, e + int(round(LIFT_S / dt))))
        touched = tip.p[a:e + 1][tip.valid[a:e + 1], :2]
        xy = (touched.min(axis=0) + touched.max(axis=0)) / 2
        cell = options.grid.cell_at(xy)
        if cell is None:
            issues.append(Diagnostic("stroke", f"stroke at {where(a, e)}: contact at "
                                     f"({xy[0] * 1000:.1f}, {xy[1] * 1000:.1f}) mm on the sheet "
                                     f"lies outside the {options.grid.columns}x"
                                     f"{options.grid.rows} grid", DROPPED))
            continue
        rows = np.arange(first, last + 1)[tip.valid[first:last + 1]]
        flags = [f"{g.body} hidden for {(g.last - g.first + 1) * dt:.3f} s "
                 f"({where(g.first, g.last)}): not interpolated"
                 for g in tip.gaps if g.first <= e and g.last >= a]
        if first == a and a > 0 and not tip.valid[a - 1]:
            flags.append(f"touch-down hidden: the tip could not be placed just before line "
                         f"{take.lines[a]}")
        if last == e and e < len(z) - 1 and not tip.valid[e + 1]:
            flags.append(f"lift-off hidden: the tip could not be placed just after line "
                         f"{take.lines[e]}")
        centre = options.grid.centre(cell)
        motion = BrushMotion(
            p=tip.p[rows] - np.append(centre, 0.0), R=tip.R[rows], t=take.t[rows] - take.t[rows[0]],
            centre=centre, cell=cell, contact=(int(np.searchsorted(rows, a)),
                                               int(np.searchsorted(rows, e))),
            flags=tuple(flags), source=str(take.path), index=len(strokes))
        strokes.append(SplitStroke(motion=motion, rows=rows))
    return SplitResult(take=take, options=options, strokes=tuple(strokes), issues=tuple(issues))


def _extend(valid: np.ndarray, start: int, step: int, limit: int) -> int:
    """The farthest frame from `start` towards `limit` reached through valid frames only."""
    k = start
    while k != limit and valid[k + step]:
        k += step
    return k


def _hidden_strokes(take, tip: TipPath, contacts, cutoff: float, where) -> list[Diagnostic]:
    z = tip.p[:, 2] - cutoff
    dt = take.frame_time
    issues = []
    for first, last in runs(~tip.valid):
        if (first < 3 or last > len(z) - 4 or not tip.valid[first - 3] or not tip.valid[last + 3]
                or any(a <= last and e >= first for a, e in contacts)):
            continue
        hidden = (last - first + 1) * dt
        between = hidden + dt  # from the last frame seen to the next one
        down = (z[first - 1] - z[first - 3]) / (2 * dt)
        up = (z[last + 3] - z[last + 1]) / (2 * dt)
        if (max(z[first - 1], z[last + 1]) <= LOST_STROKE_HEIGHT_M
                and z[first - 1] + down * between <= 0 and z[last + 1] - up * between <= 0):
            issues.append(Diagnostic(
                "stroke", f"a stroke may be hidden at {where(first, last)}: the tip could not be "
                f"placed for "
                f"{hidden:.3f} s; it went out of sight {z[first - 1] * 1000:.1f} mm above the "
                f"cut-off going down at {-down * 1000:.0f} mm/s and came back "
                f"{z[last + 1] * 1000:.1f} mm above it rising at {up * 1000:.0f} mm/s", DROPPED))
    return issues
