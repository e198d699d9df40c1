"""Dense-sampling check of a timed program: every limit, every contact rule, every join.

Timing stages enforce limits at their own discretisation (TOPP-RA at gridpoints, Ruckig
analytically); this check trusts none of them. It samples every segment at `rate` Hz (and
at its ends) and measures, independently of how the segment was made:

* joint positions against the limits, as |q - centre| / half range (<= 1 inside);
* joint velocities and accelerations against the arm's limits (ratio per joint);
* TCP speed (from forward kinematics of q and q-dot) against the speed the segment's
  targets state (paint speed on painting segments, approach speed on the linear moves of
  approaches and primitives); joint moves are not limited by a TCP speed;
* collisions with the scene, allowing only the segment's contact, on the samples thinned to
  one per `planner.motion.path_ik.COLLISION_STEP` of motion of the fastest joint (about
  2 mm of any point of the arm, within the scene's paddings): slow painting moves are
  checked every few samples, fast transfers at every sample (`planner.motion.sweep.
  free_along`: the clearance bound at every eighth proves most of those between; 6.3 s
  instead of 10.0 s for portrait_250's check in one process);
* continuity: each segment starts where the previous one ended, when it ended.

`ProgramCheck` keeps the largest ratio of each kind (where it occurred) and a list of
violations; `str()` is the report `bristle simulate` writes to program_check.txt.
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass, field

import numpy as np

from cell import kinematics as kin
from cell.layout import Cell
from common.errors import Diagnostic
from planner.motion.path_ik import thin_for_collisions
from planner.motion.program import Program, Segment
from planner.motion.sweep import free_along
from planner.motion.timing import sample_trajectories
from planner.ordering.operations import describe

RATIO_KINDS = ("position", "velocity", "acceleration", "tcp speed")
_TOL = 1e-6  # ratios above 1 + _TOL are violations (floating-point slack only)
_JOIN_TOL = 1e-6  # rad between the end of one segment and the start of the next
_MAX_LISTED = 50  # violations listed in the report (all are counted)
CHUNK = 512  # segments checked together (sampled in one batch), in one worker
_LIMIT, _JOIN, _COLLISION = range(3)  # a segment's violations are listed in this order


@dataclass(frozen=True)
class Worst:
    """The largest ratio of one kind and where it occurred."""

    ratio: float = 0.0
    segment: int = -1
    joint: int = 0  # 1..6, 0 if not per joint
    t: float = 0.0


@dataclass(frozen=True)
class ProgramCheck:
    rate: float
    samples: int
    worst: dict = field(default_factory=dict)  # RATIO_KINDS entry -> Worst
    violations: tuple[Diagnostic, ...] = ()  # kind: a RATIO_KINDS entry, "collision", "join"
    collision_samples: int = 0  # samples checked against the scene

    @property
    def ok(self) -> bool:
        return not self.violations

    def max_ratio(self, kind: str) -> float:
        return self.worst[kind].ratio

    def __str__(self) -> str:
        lines = [f"dense check at {self.rate:g} Hz: {self.samples} samples, "
                 f"{self.collision_samples} collision-checked",
                 f"{'limit':<14}{'largest ratio':>14}  where"]
        for kind in RATIO_KINDS:
            w = self.worst[kind]
            where = (f"segment {w.segment}" + (f", joint {w.joint}" if w.joint else "")
                     + f", t = {w.t:.3f} s") if w.segment >= 0 else "-"
            lines.append(f"{kind:<14}{w.ratio:>14.4f}  {where}")
        lines.append(f"violations: {len(self.violations)}"
                     + ("" if self.ok else " (first listed below)"))
        lines += [f"  {v}" for v in self.violations[:_MAX_LISTED]]
        return "\n".join(lines)


def segment_times(seg: Segment, rate: float) -> np.ndarray:
    """Sample times inside one segment (local time, both ends included)."""
    n = max(int(np.ceil(seg.duration * rate)), 1)
    return np.linspace(0.0, seg.duration, n + 1)


def tcp_speed(cell: Cell, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """|TCP velocity| (m/s) from q and q-dot, by a central difference of forward kinematics."""
    h = 1e-5
    X_FT = cell.tool.X_FT
    p = kin.fk_tcp(cell.arm, np.concatenate([q + h * qd, q - h * qd]), X_FT)[:, :3, 3]
    n = len(q)
    return np.linalg.norm(p[:n] - p[n:], axis=1) / (2 * h)


def _speed_limit(seg: Segment) -> float | None:
    """The TCP speed a linear segment's targets state (the largest), None for joint moves."""
    speeds = [t.speed for t in seg.targets if t.move == "L"]
    return max(speeds) if speeds else None


def _sampled(segments, speed_limits, cell: Cell, rate: float):
    """(index, segment, times, (q, qd, qdd), its TCP speed limit and TCP speed, or None and
    None) of every segment of a chunk: their trajectories in one `sample_trajectories` call
    and the TCP speeds of those with a speed limit in one forward-kinematics batch."""
    times = [segment_times(seg, rate) for seg in segments]
    sampled = sample_trajectories([seg.trajectory for seg in segments], times)
    limited = [k for k, limit in enumerate(speed_limits) if limit is not None]
    speeds = dict.fromkeys(range(len(segments)))
    if limited:
        q = np.concatenate([sampled[k][0] for k in limited])
        qd = np.concatenate([sampled[k][1] for k in limited])
        ends = np.cumsum([len(times[k]) for k in limited])
        speeds.update(zip(limited, np.split(tcp_speed(cell, q, qd), ends[:-1])))
    for k, seg in enumerate(segments):
        yield k, seg, times[k], sampled[k], speed_limits[k], speeds[k]


class _CollisionBatches:
    """The dense check's collision samples, gathered per contact and asked of the scene in
    batches of BATCH configurations (a query per segment costs more in its fixed overhead
    than in the samples: 7,426 of them were 14 of 17 s at 250 strokes)."""

    BATCH = 65536

    def __init__(self, scene, owner, first: int, violations: list):
        self.scene, self.owner, self.first, self.violations = scene, owner, first, violations
        self.pending: dict = {}  # contact -> [(segment index, segment, q (n, 6), t (n,))]
        self.count: dict = {}  # contact -> configurations pending

    def add(self, i: int, seg: Segment, q: np.ndarray, t: np.ndarray) -> None:
        self.pending.setdefault(seg.contact, []).append((i, seg, q, t))
        self.count[seg.contact] = self.count.get(seg.contact, 0) + len(q)
        if self.count[seg.contact] >= self.BATCH:
            self._check(seg.contact)

    def flush(self) -> None:
        for contact in list(self.pending):
            self._check(contact)

    def _check(self, contact) -> None:
        waiting = self.pending.pop(contact, [])
        self.count[contact] = 0
        if not waiting:
            return
        free = free_along(self.scene, np.concatenate([w[2] for w in waiting]), contact)
        ends = np.cumsum([len(w[2]) for w in waiting])
        for (i, seg, q, t), ok in zip(waiting, np.split(free, ends[:-1])):
            if ok.all():
                continue
            k = int(np.argmin(ok))
            pairs = self.scene.colliding_pairs(q[k], contact)
            what = ", ".join(f"{c.robot_body} with {c.other_body} ({c.distance * 1e3:.1f} mm)"
                             for c in pairs[:3]) or "within the padding"
            self.violations.append((i, _COLLISION, Diagnostic(
                "collision", f"{seg.phase.value} in {describe(self.owner[i - self.first])}, "
                f"contact {contact}: {what}", "collision", segment=i, t=float(t[k]))))


def check_program(program: Program, cell: Cell, scene=None, rate: float = 250.0,
                  progress: bool = False, workers: int = 1, pool=None) -> ProgramCheck:
    """Sample every segment at `rate` Hz; see the module notes. Without a scene, no
    collision check (the report says 0 collision-checked samples). The segments are checked
    CHUNK at a time, in `workers` processes (`planner.motion.pool`), or in `pool`, a
    `MotionPool` already started for `scene`, unless it has fewer workers than this check
    would start (it was sized for the motion stage's fewer items); the report is the same
    for any number."""
    from planner.motion.pool import MotionPool, pool_size

    # the workers need no targets but the speed limit they state (a third of the pickle)
    segments = [Segment(s.phase, s.t0, s.trajectory, (), s.contact) for s in program.segments]
    limits = [_speed_limit(s) for s in program.segments]
    owner = [timed.op for timed in program.ops for _ in timed.segments]
    chunks = [(lo, segments[lo:lo + CHUNK], limits[lo:lo + CHUNK], owner[lo:lo + CHUNK], rate,
               scene is not None) for lo in range(0, len(segments), CHUNK)]
    with contextlib.ExitStack() as stack:
        if pool is None or pool.workers < pool_size(workers, len(segments)):
            pool = stack.enter_context(MotionPool(cell, scene, None, workers, len(segments)))
        parts = pool.map(_check_chunk, chunks, "dense check", progress)
    worst = {k: Worst() for k in RATIO_KINDS}
    violations = []  # (segment, order within it, what)
    for k, part in enumerate(parts):
        for kind, w in part.worst.items():
            if w.ratio > worst[kind].ratio:  # the first of equal ratios, as in one pass
                worst[kind] = w
        violations += part.violations
        if k:
            join = _join(chunks[k][0], part.first, parts[k - 1].last)
            violations += [join] if join else []
    violations.sort(key=lambda v: v[:2])
    return ProgramCheck(rate, sum(p.samples for p in parts), worst,
                        tuple(v for *_, v in violations), sum(p.collision_samples for p in parts))


@dataclass(frozen=True)
class _Part:
    """One chunk's check: its largest ratios, violations, sample counts, and the (q, t) it
    starts and ends at (for the joins between chunks)."""

    worst: dict
    violations: list
    samples: int
    collision_samples: int
    first: tuple
    last: tuple


def _join(i: int, start: tuple, prev_end: tuple):
    """The join violation of segment i, which starts at (q, t), after one ending at
    `prev_end`; None where they meet."""
    gap, t_gap = np.abs(start[0] - prev_end[0]).max(), abs(start[1] - prev_end[1])
    if gap > _JOIN_TOL or t_gap > 1e-9:
        return (i, _JOIN, Diagnostic(
            "join", f"starts {gap:.2e} rad and {t_gap:.2e} s away from where segment "
            f"{i - 1} ended", "join", segment=i, t=start[1]))
    return None


def _check_chunk(state: dict, first: int, segments, speed_limits, owner, rate: float,
                 collisions: bool) -> _Part:
    """The check of segments first, first + 1, ... (a `MotionPool` job)."""
    cell, scene = state["cell"], state["scene"] if collisions else None
    arm = cell.arm
    centre, half = (arm.upper + arm.lower) / 2, (arm.upper - arm.lower) / 2
    worst = {k: Worst() for k in RATIO_KINDS}
    violations: list = []  # (segment, order within it, what)
    total = checked = 0
    start = prev_end = None
    batches = _CollisionBatches(scene, owner, first, violations)
    for i, seg, t, (q, qd, qdd), limit, speed in _sampled(segments, speed_limits, cell, rate):
        i += first
        total += len(t)
        ratios = {"position": np.abs(q - centre) / half,
                  "velocity": np.abs(qd) / arm.max_velocity,
                  "acceleration": np.abs(qdd) / arm.max_acceleration}
        if limit is not None:
            ratios["tcp speed"] = (speed / limit)[:, None]
        for kind, r in ratios.items():
            k = np.unravel_index(np.argmax(r), r.shape)
            value = float(r[k])
            w = Worst(value, i, int(k[1]) + 1 if r.shape[1] == 6 else 0, seg.t0 + float(t[k[0]]))
            if value > worst[kind].ratio:
                worst[kind] = w
            if value > 1 + _TOL:
                what = f"joint {w.joint} at {value:.4f} x its limit" if w.joint else \
                    f"{value * limit * 1e3:.1f} mm/s, limit {limit * 1e3:.1f} mm/s"
                violations.append((i, _LIMIT, Diagnostic(kind, what, kind, segment=i, t=w.t)))
        if prev_end is None:
            start = (q[0], seg.t0)
        else:
            join = _join(i, (q[0], seg.t0), prev_end)
            violations += [join] if join else []
        prev_end = (q[-1], seg.t1)
        if scene is not None:
            keep = thin_for_collisions(q)
            batches.add(i, seg, q[keep], seg.t0 + t[keep])
            checked += len(keep)
    batches.flush()
    return _Part(worst, violations, total, checked, start, prev_end)
