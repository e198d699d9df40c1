"""Human demonstration to robot replay as library calls: recorded brush motions in, a
verified RAPID program that replays them on canvases, a report and a catalogue out.

    import bristle
    motions, sha = bristle.read_motions("../shared/data/motions_60x6.npy")
    result = bristle.replay(motions, out="out/replay", numbers=range(1, 17))
    print(result.report)

The stages: the motions are laid out on the canvas (`planner.ordering.replay_plan`: the
sheet layout, press and tilt limits), each placed motion's path is solved with the motion
planner's own IK and collision rules (one arm configuration per motion, the canvas contact
allowed to the bristles only), those the arm cannot follow are left out with the reason
(stroke, frame, why), the rest are planned (`planner.motion.planning.plan_motion`: the
recorded speed profile scaled by s >= 1 where needed, dips, washes, canvas changes),
posted as RAPID and verified by replaying the files (`bristle.job.post_verified`). Last,
every target the program states in a Replay routine is read back from the files and held
against the recorded pose it is meant to be (`PoseCheck`).

DIR holds rapid/, report.txt, catalogue.json (each replayed motion: routine, canvas, cell,
footprint picture, timing, tilt, press, and its index in replayed_motions.json, a bristle
motion file of the motions as replayed), sheets/ (each canvas as the robot will paint it)
and footprints/ (each motion alone).
"""

from __future__ import annotations

import hashlib
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from bristle.job import (DEFAULTS, JobError, JobOptions, clear_previous, motion_pool,
                        post_verified)
from cell.cellfile import load_cell
from common.errors import Diagnostic, UserError
from planner.brush_motions.motion import BrushMotion
from planner.ordering.replay_plan import Placement, ReplayOptions, ReplayPlan, place_motions, \
    replay_plan

POSE_TOL = 1e-4  # m: a posted target within this of its recorded frame
ANGLE_TOL = np.radians(0.1)
CATALOGUE_FORMAT = "bristle-catalogue"
CATALOGUE_VERSION = 1


class ReplayError(UserError, RuntimeError):
    """No selected motion can be replayed: the message lists why, motion by motion."""


def read_motions(path, split=None) -> tuple[list[BrushMotion], str]:
    """The motions of a bristle motion file (.json), a paper-layout array (.npy) or a Motive
    take (.csv, cut into strokes with `split`: `learn.mocap.split.SplitOptions`), and the
    sha256 of the file's bytes."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such motion file")
    sha = hashlib.sha256(path.read_bytes()).hexdigest()
    suffix = path.suffix.lower()
    if suffix == ".json":
        from planner.brush_motions.motion_file import read_motion_file

        return read_motion_file(path)[0], sha
    if suffix == ".npy":
        from planner.brush_motions.paper_layout import read_paper_motions

        return read_paper_motions(path), sha
    if suffix == ".csv":
        from learn.mocap.split import split_take, usable_motions

        if split is None:
            raise JobError(f"{path}: a Motive take needs the split options (the brush and "
                           f"paper bodies, the tip offset)")
        return usable_motions(split_take(path, split)), sha
    raise JobError(f"{path}: expected a bristle motion file (.json), the paper's layout (.npy) "
                   f"or a Motive take (.csv)")


def select_motions(text: str, count: int) -> list[int]:
    """Motion numbers (1..count) from a selection like "1-16,20,30-34", in that order."""
    numbers = []
    for part in text.split(","):
        m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", part)
        if not m:
            raise JobError(f"--select {text!r}: expected numbers and ranges such as 1-16,20")
        a, b = int(m[1]), int(m[2] or m[1])
        if not 1 <= a <= b <= count:
            raise JobError(f"--select {text!r}: {part.strip()} is not a range inside 1-{count} "
                           f"(the file holds {count} motions)")
        numbers += range(a, b + 1)
    if len(set(numbers)) != len(numbers):
        raise JobError(f"--select {text!r}: a motion is selected twice")
    return numbers


@dataclass(frozen=True)
class PoseCheck:
    """The program's Replay targets against the recorded poses placed on the canvas: the
    largest position and angle error over every recorded frame (frame k against the k-th
    target after the routine's descent, in order), and the frames without a target within
    the tolerances. A flat brush may be turned half a turn about its axis (it paints the same
    mark; the motion planner picks the joint-6 turn), so angles are taken modulo it."""

    frames: int
    worst_position: float  # m
    worst_angle: float  # rad
    missing: tuple[str, ...]  # "motion 5 frame 12: 0.31 mm, 0.02 deg"

    @property
    def ok(self) -> bool:
        return not self.missing

    def __str__(self) -> str:
        head = (f"{self.frames} recorded frames against the program's targets: worst "
                f"{self.worst_position * 1e3:.4f} mm, {np.degrees(self.worst_angle):.4f} deg "
                f"(tolerance {POSE_TOL * 1e3:g} mm, {np.degrees(ANGLE_TOL):g} deg)")
        return head + "".join(f"\n  NOT POSTED: {m}" for m in self.missing[:20])


def check_posted_poses(path, program, cell) -> PoseCheck:
    """Read the program at `path` back and compare (see `PoseCheck`)."""
    from cell.kinematics import pose_error
    from planner.motion.path_ik import flip_allowed
    from planner.motion.replay_motion import placed_poses
    from postprocess.verify.targets import routine_targets

    posted = routine_targets(path)
    turns = [np.eye(4)] + ([np.diag([-1.0, -1.0, 1.0, 1.0])] if flip_allowed(cell) else [])
    frames, worst_p, worst_a, missing = 0, 0.0, 0.0, []
    for timed, routine in replay_routines(program):
        op = timed.op
        targets = np.array(posted.get(routine.upper(), np.zeros((0, 4, 4))))
        X = placed_poses(op.motion, op.centre)
        # the routine moves to the descent's stops, then to every frame in order, then up
        start = int(np.argmin([np.linalg.norm(t[:3, 3] - X[0, :3, 3]) for t in targets[:3]])) \
            if len(targets) else 0
        frames += len(X)
        n = max(0, min(len(X), len(targets) - start))
        missing += [f"motion {op.number} frame {k}: its routine has no target for it "
                    f"({len(targets)} targets)" for k in range(n, len(X))]
        if not n:
            continue
        T = targets[start:start + n]
        dp = pose_error(T, X[:n])[0]
        angle = np.min([pose_error(T, X[:n] @ turn)[1] for turn in turns], axis=0)
        worst_p, worst_a = max(worst_p, float(dp.max())), max(worst_a, float(angle.max()))
        missing += [f"motion {op.number} frame {k}: target {start + k} is {dp[k] * 1e3:.3f} "
                    f"mm, {np.degrees(angle[k]):.3f} deg from it"
                    for k in np.flatnonzero((dp > POSE_TOL) | (angle > ANGLE_TOL))]
    return PoseCheck(frames, float(worst_p), float(worst_a), tuple(missing))


def unreplayable(placement: Placement, cell, scene) -> dict[int, Diagnostic]:
    """Motion number -> why the arm cannot follow the placed motion
    (`unfollowable_motions`: its whole path, approach and lift-off included), with the
    recorded frame where it fails."""
    return {placement.replays[i].number: at_frame(placement.replays[i], cell, problem)
            for i, problem in unfollowable_motions(cell, placement.replays, scene).items()}


def unfollowable_motions(cell, ops, scene) -> dict[int, Diagnostic]:
    """Position in `ops` (Replays or HandPaints) -> why the arm cannot follow its motion: the
    motion planner's path rules (`planner.motion.path_ik`: one configuration per path,
    collision-checked with the canvas contact), then the verifier's own rule for the
    controller's linear moves between its targets (`postprocess.verify.paths.linear_paths`:
    one configuration all the way, no flip), which a tilted brush turning near the wrist
    singularity can break between the planner's samples."""
    from planner.motion import path_ik
    from planner.motion.planning import operation_problem, tool_motion
    from planner.ordering.operations import describe, painting_number
    from postprocess.verify.paths import linear_paths

    if not ops:
        return {}
    motions = [tool_motion(cell, op) for op in ops]
    solved = path_ik.solve_paths(cell, [m.X_BT for m in motions], scene,
                                 [m.contact for m in motions])
    out = {}
    for k, (op, result) in enumerate(zip(ops, solved)):
        if not result.ok:
            out[k] = operation_problem(op, result.failure, cell)
            continue
        q, X = result.at_inputs()
        moves = linear_paths(cell, list(zip(q[:-1], q[1:])))
        bad = next((j for j, r in enumerate(moves) if r is not None and r.problem), None)
        if bad is not None:
            X_C = np.linalg.inv(cell.canvas.X_BC) @ X[bad + 1]
            out[k] = Diagnostic(describe(op), f"the controller's linear move to it: "
                                f"{moves[bad].problem}", "linear move",
                                stroke=painting_number(op), point=bad + 1,
                                p=tuple(X_C[:3, 3]), frame="canvas")
    return out


def at_frame(op, cell, problem: Diagnostic) -> Diagnostic:
    """A path failure of a Replay or HandPaint with the recorded frame it is at."""
    from planner.motion.replay_motion import painted_piece, replay_motion

    motion = replay_motion(cell, op)
    frame = problem.point - motion.stops[painted_piece(motion)]
    where = (f"frame {frame}" if 0 <= frame < op.motion.frames else
             "the approach" if frame < 0 else "the lift-off")
    return replace(problem, why=f"{where}: {problem.why}")


@dataclass(frozen=True, eq=False)
class ReplayResult:
    """What `replay` did: the plan, the timed program, its post and verification, the check
    of the posted poses, every motion left out with why, the report and the files."""

    plan: ReplayPlan
    program: object
    posted: object
    poses: PoseCheck | None
    left_out: tuple[Diagnostic, ...]
    report: str
    written: tuple[Path, ...] = field(default_factory=tuple)

    @property
    def ok(self) -> bool:
        return self.posted.ok and (self.poses is None or self.poses.ok)


def replay(motions: Sequence[BrushMotion], out=None, cell=None,
           options: ReplayOptions = ReplayOptions(), job: JobOptions = DEFAULTS,
           numbers: Sequence[int] | None = None, source: str = "", source_sha256: str = "",
           scene=None, progress: bool = False) -> ReplayResult:
    """Replay `motions` (the whole job, see the module notes); `numbers`: the motions' own
    numbers (1-based, in their file) for the report and catalogue, default 1..N; `out` None
    keeps nothing (the program is posted and verified in a temporary folder)."""
    from planner.motion.planning import plan_motion
    from postprocess.pictures.cycle_time import breakdown_table

    started = time.perf_counter()
    cell = load_cell(None) if cell is None else cell
    if scene is None:
        from cell.scene import build_scene
        scene = build_scene(cell)
    numbers = list(range(1, len(motions) + 1)) if numbers is None else list(numbers)
    if len(numbers) != len(motions):
        raise JobError(f"{len(numbers)} motion numbers for {len(motions)} motions")
    placement = place_motions(motions, cell, options, numbers)
    problems = unreplayable(placement, cell, scene)
    left_out = tuple(sorted([*placement.refused, *problems.values()], key=lambda d: d.stroke))
    plan = replay_plan(placement, cell, options, source, source_sha256, frozenset(problems))
    if not plan.replays:
        raise ReplayError(f"none of the {len(motions)} motions can be replayed:\n  " +
                          "\n  ".join(map(str, left_out[:20])))
    out = None if out is None else Path(out)
    notes = clear_previous(out) if out is not None else []
    with motion_pool(plan, cell, scene, job) as pool:
        program = plan_motion(plan, cell, scene, progress=progress, pool=pool)
        report = _head(plan, motions, cell, source, left_out, notes)
        report += ["", "predicted cycle time by phase (the operator's canvas changes not "
                       "counted):", breakdown_table(program)]
        written: list[Path] = []
        posted = post_verified(program, out, cell, scene, job, report, written, progress, pool)
    poses = None
    if out is not None:
        rapid = posted.paths[0] if posted.ok else out / "rapid.rejected" / posted.paths[0].name
        poses = check_posted_poses(rapid, program, cell)
        report += ["", "posted poses:", str(poses)]
        written += _write_outputs(out, plan, program, cell, source, rapid)
    report += ["", _table(plan, program), "", f"total time {time.perf_counter() - started:.1f} s"]
    text = "\n".join(report) + "\n"
    if out is not None:
        from common.atomic import write_text

        write_text(out / "report.txt", text)
        written.append(out / "report.txt")
    return ReplayResult(plan, program, posted, poses, left_out, text, tuple(written))


def _head(plan: ReplayPlan, motions, cell, source: str, left_out, notes) -> list[str]:
    p = plan.placement
    replays = plan.replays
    lines = [f"bristle replay: {source or 'motions in memory'} ({len(motions)} motions, cell "
             f"{cell.source})", *notes, "",
             f"layout: {p.grid.columns} x {p.grid.rows} cells of {p.grid.cell * 1e3:.1f} mm per "
             f"canvas, {p.sheets} canvas(es); paint from {plan.cup}",
             f"replayed: {len(replays)} of {len(motions)}; left out: {len(left_out)}"]
    lines += [f"  {d}" for d in left_out]
    clamps = [(n, c) for n, cs in p.clamps.items() for c in cs]
    if clamps:
        lines += ["clamped, as asked:"] + [f"  motion {n}: {c}" for n, c in clamps]
    if replays:
        tilt = max(float(np.degrees(op.motion.tilt.max())) for op in replays)
        lines.append(f"largest tilt replayed: {tilt:.1f} deg")
    return lines


def replay_routines(program):
    """Each Replay of the program (its TimedOp) and the routine the post writes it as."""
    from planner.ordering.operations import Painting, Replay
    from postprocess.rapid.symbols import block_routine

    painting = [t for t in program.ops if isinstance(t.op, Painting)]
    for number, timed in enumerate(painting, start=1):  # the resume blocks' numbers
        if isinstance(timed.op, Replay):
            yield timed, block_routine(timed.op, number)


def _rows(plan: ReplayPlan, program):
    """Per replayed motion: (op, routine, recorded s or None, replayed s, slowdown)."""
    from planner.motion.program import Phase

    for timed, routine in replay_routines(program):
        painted = sum(s.duration for s in timed.segments if s.phase is Phase.PAINT)
        yield timed.op, routine, timed.op.motion.duration, painted, timed.slowdown


def _table(plan: ReplayPlan, program) -> str:
    from planner.brush_motions.limits import press_depth

    lines = [f"{'motion':>6} {'canvas':>6} {'slot':>4} {'routine':<11} {'recorded':>9} "
             f"{'replayed':>9} {'s':>5} {'tilt':>6} {'press':>7}"]
    for op, routine, recorded, replayed, s in _rows(plan, program):
        slot = plan.placement.grid.cell_at(op.centre)
        rec = f"{recorded:.2f} s" if recorded is not None else "untimed"
        lines.append(f"{op.number:>6} {op.sheet:>6} {slot:>4} {routine:<11} {rec:>9} "
                     f"{replayed:>7.2f} s {s:>5.2f} {np.degrees(op.motion.tilt.max()):>4.1f}° "
                     f"{press_depth(op.motion).max() * 1e3:>4.1f} mm")
    return "\n".join(lines)


def _write_outputs(out: Path, plan: ReplayPlan, program, cell, source: str,
                   program_file: Path) -> list[Path]:
    """The catalogue, the replayed motions, the sheet and footprint pictures."""
    import json

    from common.atomic import write_text
    from planner.brush_motions.limits import press_depth
    from planner.brush_motions.motion_file import write_motion_file
    from postprocess.pictures import replay_sheet as pictures

    rows = list(_rows(plan, program))
    ops = [r[0] for r in rows]
    written = [write_motion_file(out / "replayed_motions.json", [op.motion for op in ops],
                                 {"made_by": "bristle replay", "source": source})]
    brush, p = cell.tool.brush, plan.placement
    sheets = [[(op.motion, op.centre) for op in ops if op.sheet == k]
              for k in range(1, p.sheets + 1)]
    size = (cell.canvas.width, cell.canvas.height)
    written += pictures.write_sheet_previews(out / "sheets", sheets, size, brush, p.grid)
    images = pictures.write_stroke_images(out / "footprints", [op.motion for op in ops], brush,
                                          p.grid.cell, [op.number for op in ops])
    entries = []
    for k, ((op, routine, recorded, replayed, s), image) in enumerate(zip(rows, images)):
        entries.append({
            "number": op.number, "routine": routine, "canvas": op.sheet,
            "cell": p.grid.cell_at(op.centre), "centre_mm": [c * 1e3 for c in op.centre],
            "footprint": str(image.relative_to(out)), "motion": k,
            "duration_recorded_s": recorded, "duration_replayed_s": round(replayed, 4),
            "slowdown": round(s, 4),
            "max_tilt_deg": round(float(np.degrees(op.motion.tilt.max())), 3),
            "max_press_mm": round(float(press_depth(op.motion).max() * 1e3), 3),
            "clamps": [str(c) for c in p.clamps.get(op.number, ())]})
    doc = {"format": CATALOGUE_FORMAT, "version": CATALOGUE_VERSION, "source": source,
           "program": str(program_file.relative_to(out)), "motions": "replayed_motions.json",
           "entries": entries}
    write_text(out / "catalogue.json", json.dumps(doc, indent=1) + "\n")
    return written + images + [out / "catalogue.json"]
