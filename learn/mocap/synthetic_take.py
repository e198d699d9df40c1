"""Generated Motive takes of an artist painting strokes on a sheet, with their ground truth.

No raw take is public, so tests and benchmarks paint their own. A session: the brush rests
off the sheet; for each stroke it travels at 15 to 35 mm above the paper (minimum-jerk, the
brush turning on the way) to a hover point above the stroke's start, waits, comes down in
0.3 s (a Hermite curve arriving with the stroke's touch-down velocity), paints the stroke's
contact phase in its cell, lifts in 0.3 s (leaving with its lift-off velocity), and every
`dip_every` strokes goes off the sheet to the paint cups. The sheet (the Paper body) lies
on a table at an offset and turn in a Y-up or Z-up world, optionally drifting; a third body
(a palette) sits still. Both tracked bodies get noise: `noise_mm` per axis on positions and
a random turn of RMS `noise_deg` on rotations, independently each frame. Occlusions: short
gaps (up to the filled limit) anywhere, long ones during travel, optionally a long one in
the middle of a stroke's contact or the whole contact hidden.

The truth: the noise-free tip path and brush frame in the sheet frame at every exported
frame, and per stroke its cell and contact (first and last frames with the true tip at or
below the cut-off).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from learn.mocap.motive_writer import ExportBody, ExportStyle, write_motive_csv
from learn.mocap.tip import tip_frame
from learn.mocap.track import MAX_FILLED_GAP_S, runs
from planner.brush_motions.motion import BrushMotion
from planner.brush_motions.sheet import Grid

Y_UP = np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]])  # Z-up coordinates -> Motive's Y-up
MARKERS = np.array([[0.02, 0.0, 0.01], [-0.012, 0.018, 0.0], [-0.01, -0.02, 0.015]])


@dataclass(frozen=True)
class Session:
    style: ExportStyle = field(default_factory=ExportStyle)
    up: str = "y"  # the world's up axis: "y" (Motive's default) or "z"
    noise_mm: float = 0.1
    noise_deg: float = 0.1
    tip_offset: tuple[float, float, float] = (0.004, -0.003, -0.165)  # p_BT, m
    grid: Grid = field(default_factory=Grid)
    cutoff: float = 0.0
    paper_drift_mm: float = 0.0  # the sheet slides this far along its x over the take
    short_gaps: int = 12
    travel_gaps: int = 2
    gap_in_contact: tuple[int, ...] = ()  # strokes with a 0.15 s brush gap mid-contact
    hidden_strokes: tuple[int, ...] = ()  # strokes whose whole contact is hidden
    dwell_s: tuple[float, float] = (0.1, 0.4)
    dip_every: int = 0
    brush: str = "Brush"
    paper: str = "Paper"


@dataclass(frozen=True)
class StrokeTruth:
    cell: int
    contact: tuple[int, int]  # take rows (0-based) of the first and last frame in contact


@dataclass(frozen=True, eq=False)
class TakeTruth:
    path: Path
    session: Session
    p_ST: np.ndarray  # (T, 3) true tip in the sheet frame at every exported frame, m
    R_ST: np.ndarray  # (T, 3, 3)
    strokes: tuple[StrokeTruth, ...]


def _min_jerk(u):
    return u ** 3 * (10 - 15 * u + 6 * u ** 2)


def _world(up: str) -> np.ndarray:
    if up not in ("y", "z"):
        raise ValueError(f"up axis {up!r}: expected 'y' or 'z'")
    return Y_UP if up == "y" else np.eye(3)


class _Timeline:
    """Segments of the tip's path in S, evaluated at any times."""

    def __init__(self):
        self.segments, self.end = [], 0.0

    def add(self, duration: float, at) -> tuple[float, float]:
        self.segments.append((self.end, duration, at))
        self.end += duration
        return self.end - duration, self.end

    def still(self, duration, p, R):
        return self.add(duration, lambda u: (np.tile(p, (len(u), 1)),
                                             np.repeat(R[None], len(u), 0)))

    def travel(self, duration, p_a, R_a, p_b, R_b, height):
        from scipy.spatial.transform import Rotation, Slerp

        turn = Slerp([0, 1], Rotation.from_matrix([R_a, R_b]))

        def at(u):
            s = _min_jerk(u)[:, None]
            rise = np.maximum(height - np.maximum(p_a[2], p_b[2]), 0) * np.sin(np.pi * s)
            return p_a + s * (p_b - p_a) + rise * [0, 0, 1], turn(s[:, 0]).as_matrix()
        return self.add(duration, at)

    def hermite(self, duration, p_a, v_a, p_b, v_b, R):
        def at(u):
            u = u[:, None]
            h = (2 * u ** 3 - 3 * u ** 2 + 1, u ** 3 - 2 * u ** 2 + u, -2 * u ** 3 + 3 * u ** 2,
                 u ** 3 - u ** 2)
            p = h[0] * p_a + h[1] * duration * v_a + h[2] * p_b + h[3] * duration * v_b
            return p, np.repeat(R[None], len(p), 0)
        return self.add(duration, at)

    def contact(self, motion: BrushMotion, centre):
        from scipy.spatial.transform import Rotation, Slerp

        turn = Slerp(motion.t, Rotation.from_matrix(motion.R))

        def at(u):
            t = u * motion.duration
            p = np.column_stack([np.interp(t, motion.t, motion.p[:, k]) for k in range(3)])
            return p + centre, turn(t).as_matrix()
        return self.add(motion.duration, at)

    def sample(self, t):
        p, R = np.empty((len(t), 3)), np.empty((len(t), 3, 3))
        starts = np.array([s for s, _, _ in self.segments])
        which = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(starts) - 1)
        for k in np.unique(which):
            start, duration, at = self.segments[k]
            sel = which == k
            p[sel], R[sel] = at(np.clip((t[sel] - start) / duration, 0, 1))
        return p, R


def _paint(contacts, cells, session: Session, rng):
    """The session's timeline, each stroke's (approach start, lift end) times, travels."""
    line = _Timeline()
    grid = session.grid
    size = np.array([grid.columns, grid.rows]) * grid.cell + grid.origin
    rest_p = np.array([-0.06, size[1] / 2, 0.08])
    cup_p = np.array([-0.05, 0.05, 0.05])
    rest_R = np.diag([1.0, -1.0, -1.0])  # brush held straight down
    line.still(0.5, rest_p, rest_R)
    p, R = rest_p, rest_R
    windows, travels = [], []
    for k, (m, cell) in enumerate(zip(contacts, cells)):
        centre = np.append(grid.centre(cell), 0.0)
        p0, p1 = m.p[0] + centre, m.p[-1] + centre
        v0 = (m.p[1] - m.p[0]) / (m.t[1] - m.t[0])
        v1 = (m.p[-1] - m.p[-2]) / (m.t[-1] - m.t[-2])
        hover = p0 + np.append(-0.004 * _unit(v0[:2]), rng.uniform(0.012, 0.02) - p0[2])
        travels.append(line.travel(0.4 + np.linalg.norm(hover - p) / 0.25, p, R, hover, m.R[0],
                                   rng.uniform(0.015, 0.035)))
        line.still(rng.uniform(*session.dwell_s), hover, m.R[0])
        start, _ = line.hermite(0.3, hover, np.zeros(3), p0, v0, m.R[0])
        line.contact(m, centre)
        p = p1 + np.append(0.004 * _unit(v1[:2]), rng.uniform(0.012, 0.02) - p1[2])
        _, end = line.hermite(0.3, p1, v1, p, np.zeros(3), m.R[-1])
        R = m.R[-1]
        windows.append((start, end))
        if session.dip_every and (k + 1) % session.dip_every == 0:
            line.travel(1.0, p, R, cup_p, rest_R, 0.08)
            line.still(1.5, cup_p, rest_R)
            p, R = cup_p, rest_R
    line.travel(1.0, p, R, rest_p, rest_R, 0.05)
    line.still(0.5, rest_p, rest_R)
    return line, windows, travels


def _unit(v):
    n = np.linalg.norm(v)
    return v / n if n > 1e-9 else np.zeros_like(v)


def _noisy(p, R, session: Session, rng):
    from scipy.spatial.transform import Rotation

    turn = rng.normal(0, np.radians(session.noise_deg) / np.sqrt(3), p.shape)
    q = (Rotation.from_matrix(R) * Rotation.from_rotvec(turn)).as_quat()
    return p + rng.normal(0, session.noise_mm / 1000, p.shape), q


def _hide_short(masks, count, longest, rng):
    """Hide `count` stretches of 1..`longest` frames at random, each at least 15 frames from
    any other hidden frame, so that no two merge into a longer gap."""
    n = len(masks[0])
    placed = 0
    for _ in range(50 * count):
        if placed == count:
            break
        length, first = rng.integers(1, longest + 1), rng.integers(30, n - 30 - longest)
        near = slice(first - 15, first + length + 15)
        if any(m[near].any() for m in masks):
            continue
        masks[int(rng.random() < 0.3)][first:first + length] = True  # 30 % on the paper
        placed += 1


def write_take(path, contacts: list[BrushMotion], cells: list[int], session: Session,
               seed: int) -> TakeTruth:
    """Paint `contacts` (contact phases, see `synthetic_strokes`) in `cells` and write the
    take as a Motive CSV; return its ground truth."""
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(seed)
    line, windows, travels = _paint(contacts, cells, session, rng)
    rate = session.style.export_rate
    t = np.arange(int(line.end * rate)) / rate
    p_ST, R_ST = line.sample(t)
    n = len(t)
    in_contact = runs(p_ST[:, 2] <= session.cutoff)
    strokes = []
    for k, (start, end) in enumerate(windows):
        touches = [r for r in in_contact if start * rate <= r[0] and r[1] <= end * rate]
        if len(touches) != 1:
            raise ValueError(f"generated stroke {k} touches the paper {len(touches)} times")
        strokes.append(StrokeTruth(cell=cells[k], contact=tuple(int(v) for v in touches[0])))
    C = _world(session.up)
    yaw = rng.uniform(-np.pi, np.pi)
    on_table = C @ Rotation.from_euler("z", yaw).as_matrix()
    R_WS = Rotation.from_matrix(np.repeat(on_table[None], n, 0)) \
        * Rotation.from_euler("z", (np.radians(0.5) * t / t[-1])[:, None])  # turns 0.5 deg
    p_WS = (C @ np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0.76]))[None] \
        + R_WS.apply([1.0, 0.0, 0.0]) * (session.paper_drift_mm / 1000 * t / t[-1])[:, None]
    p_BT = np.asarray(session.tip_offset)
    R_WB = R_WS * Rotation.from_matrix(R_ST @ tip_frame(p_BT).T)
    p_WB = p_WS + R_WS.apply(p_ST) - R_WB.apply(p_BT)
    hidden = {session.brush: np.zeros(n, bool), session.paper: np.zeros(n, bool)}
    margin = int(round(0.05 * rate))
    for k in session.hidden_strokes:
        a, e = strokes[k].contact
        hidden[session.brush][a - margin:e + margin + 1] = True
    for k in session.gap_in_contact:
        a, e = strokes[k].contact
        half = int(round(0.075 * rate))
        hidden[session.brush][(a + e) // 2 - half:(a + e) // 2 + half] = True
    for k, (start, end) in enumerate(travels[1:session.travel_gaps + 1]):
        mid, half = (start + end) / 2 * rate, 0.15 * rate
        hidden[(session.brush, session.paper)[k % 2]][int(mid - half):int(mid + half)] = True
    _hide_short([hidden[session.brush], hidden[session.paper]], session.short_gaps,
                int(round(MAX_FILLED_GAP_S * rate)), rng)
    bodies = []
    for name, p, R in ((session.brush, p_WB, R_WB.as_matrix()),
                       (session.paper, p_WS, R_WS.as_matrix())):
        noisy_p, noisy_q = _noisy(p, R, session, rng)
        bodies.append(ExportBody(name, noisy_p, noisy_q, hidden[name], MARKERS))
    palette = Rotation.from_euler("z", 0.3)
    bodies.append(ExportBody("Palette", np.tile(C @ [0.4, -0.3, 0.76], (n, 1)),
                             np.tile((Rotation.from_matrix(C) * palette).as_quat(), (n, 1)),
                             np.zeros(n, bool), MARKERS[::-1]))
    order = rng.permutation(len(bodies))
    write_motive_csv(path, [bodies[i] for i in order], session.style, rng)
    return TakeTruth(path=Path(path), session=session, p_ST=p_ST, R_ST=R_ST,
                     strokes=tuple(strokes))


def write_pivot_take(path, session: Session, seed: int, seconds: float = 6.0,
                     cone_deg: float = 20.0) -> None:
    """A pivot take: the brush's tip resting on the table while the artist rocks the brush
    in a cone of half-angle about `cone_deg` around the vertical, turning it about its
    axis too."""
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(seed)
    rate = session.style.export_rate
    t = np.arange(int(seconds * rate)) / rate
    C = _world(session.up)
    around = Rotation.from_euler("z", (2 * np.pi * t / 2.5)[:, None])
    cone = np.radians(cone_deg) * (1 + 0.2 * np.sin(2 * np.pi * t / 1.7))
    lean = Rotation.from_euler("x", cone[:, None])
    roll = Rotation.from_euler("z", (0.6 * np.sin(2 * np.pi * t / 3.1))[:, None])
    R_WT = Rotation.from_matrix(np.repeat(C[None], len(t), 0)) * around * lean * around.inv() \
        * Rotation.from_euler("x", np.pi) * roll  # a cone without spinning, a little roll
    p_BT = np.asarray(session.tip_offset)
    R_WB = R_WT * Rotation.from_matrix(tip_frame(p_BT).T)
    p_WB = C @ [0.2, 0.1, 0.76] - R_WB.apply(p_BT)
    hidden = np.zeros(len(t), bool)
    _hide_short([hidden, np.zeros(len(t), bool)], session.short_gaps,
                int(round(MAX_FILLED_GAP_S * rate)), rng)
    p, q = _noisy(p_WB, R_WB.as_matrix(), session, rng)
    write_motive_csv(path, [ExportBody(session.brush, p, q, hidden, MARKERS)], session.style, rng)


def session_take(path, minutes: float, strokes: int, seed: int,
                 markers: bool = True) -> tuple[TakeTruth, Session]:
    """A take like a real session, for benchmarks: `strokes` built-in strokes cycling over a
    4 x 5 sheet in `minutes`, pauses above each stroke, a trip to the paint cups every 5,
    short gaps and long ones during travel, two long gaps inside strokes."""
    from learn.mocap.synthetic_strokes import synthetic_stroke

    rng = np.random.default_rng(seed)
    contacts = [synthetic_stroke(rng) for _ in range(strokes)]
    cells = [k % 20 + 1 for k in range(strokes)]
    pause = max(0.1, minutes * 60 / strokes - 2.35)  # travel, approach, stroke, lift, cups
    session = Session(style=ExportStyle(markers=markers), dip_every=5,
                      dwell_s=(pause * 0.6, pause * 1.4), short_gaps=strokes,
                      travel_gaps=strokes // 10, gap_in_contact=(7, 70))
    return write_take(path, contacts, cells, session, seed), session
