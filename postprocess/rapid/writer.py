"""The RAPID post-processor: a timed `Program` in, RAPID modules (lines of text) out.

Pure text: no files, no encodings (that is `postprocess.rapid.files`). A preflight checks
the program first (every target's pose matches its configuration, inside the joint limits,
every identifier legal and unique, every string short enough) and a program with errors
produces no code at all (`RapidPostError` lists them).

Layout. The main module holds the data (tooldata tBrush, wobjdata wCanvas, speeddata,
zonedata, jHome, the persistent counter), `main`, and the shared routines (Dip_<cup>,
Wipe_<cup>, Wash, Dry, Redip_<cup>, ResumeAt, GoEntry). Every stroke is a routine
Stroke_<j>; runner routines Part<k> call them in order, with the transfers between them
inline. A program over the line budget puts each runner and its strokes into a module of
its own, which main loads, calls by late binding and unloads in turn. Targets are inline
literals (no CONST per target: 4,250 strokes would need some 10^5 names).

Resume. `PERS num nLastStroke` counts the strokes painted to the end. Block j (see
`postprocess.rapid.blocks`) runs only while nLastStroke < j. When main starts with
nLastStroke > 0 it sets bResume, goes to jHome, skips the finished blocks, and the first
block left re-enters from home: if its gap holds a dip, at the gap's first operation
(ResumeAt), else through a re-dip in the stroke's cup (Redip_<cup>) and a vertical descent
onto the stroke's start (GoEntry). A completed program resets the counter to 0.
"""

from __future__ import annotations

import datetime
from dataclasses import dataclass

import numpy as np

from cell.confdata import confdata
from cell.kinematics import fk_tcp, pose_error
from cell.layout import Cell
from common.errors import UserError
from planner.motion.program import Program, TimedOp
from planner.ordering.operations import (ChangeCanvas, Dip, Dry, HandPaint, Paint, Replay, Travel,
                                         Wash, Wipe)
from postprocess.rapid import data as rd
from postprocess.rapid.blocks import Block, BlockError, program_blocks
from postprocess.rapid.layout import IND, RapidModule, assemble
from postprocess.rapid.symbols import (MAX_STRING, Names, SpeedTable, block_routine, routine_base,
                                       sanitise, zone_name)

CONTROLLERS = {"irc5": ("IRC5 (RobotWare 6)", ".mod"), "omnicore": ("OmniCore (RobotWare 7)", ".modx")}


@dataclass(frozen=True)
class RapidOptions:
    name: str = "Bristle"  # main module (and file) name; parts are <name>_P001, ...
    controller: str = "irc5"  # "irc5" (.mod + .pgf, ISO-8859-1) or "omnicore" (.modx, UTF-8)
    line_budget: int = 5000  # lines per module before the program is split
    load_path: str = ""  # where the controller finds the part modules; "" = HOME:/<name>/
    timestamp: str | None = None  # header date; None = now
    version: str = ""  # the bristle version that wrote it, for the header (bristle.post sets it)

    @property
    def part_dir(self) -> str:
        return self.load_path or f"HOME:/{self.name}/"

    @property
    def extension(self) -> str:
        return CONTROLLERS[self.controller][1]


class RapidPostError(UserError, ValueError):
    """The preflight found errors: nothing was generated."""

    def __init__(self, problems: list[str]):
        self.problems = problems
        super().__init__("RAPID post refused the program:\n  " + "\n  ".join(problems))


def _preflight_targets(program: Program, cell: Cell) -> list[str]:
    """Each target: its pose is fk of its configuration, q inside the limits, speed > 0."""
    rows = [(i, k, t) for i, s in enumerate(program.segments) for k, t in enumerate(s.targets)]
    if not rows:
        return ["the program has no targets"]
    Q = np.array([t.q for _, _, t in rows], dtype=float)
    problems = []
    bad_q = ~np.all(np.isfinite(Q), axis=1) | ~cell.arm.within_limits(
        np.nan_to_num(Q)).all(axis=1)
    cart = np.array([t.move != "AbsJ" for _, _, t in rows])
    X = np.array([t.X_BT if t.move != "AbsJ" else np.eye(4) for _, _, t in rows])
    dp, da = pose_error(fk_tcp(cell.arm, np.nan_to_num(Q), cell.tool.X_FT), X)
    bad_pose = cart & ~bad_q & ((dp > rd.POSE_TOL) | (da > rd.ANGLE_TOL))
    for r in np.flatnonzero(bad_q | bad_pose)[:20]:
        i, k, t = rows[r]
        why = ("configuration not finite or outside the joint limits" if bad_q[r] else
               f"X_BT is {dp[r] * 1e3:.3f} mm / {np.degrees(da[r]):.4f} deg from fk(q)")
        problems.append(f"segment {i} ({program.segments[i].phase.value}) target {k}: {why}")
    for i, seg in enumerate(program.segments):
        if not seg.targets and seg.duration > 0:
            q, _, _ = seg.trajectory.eval(np.array([0.0, seg.duration]))
            if np.abs(q[1] - q[0]).max() > 1e-9:
                problems.append(f"segment {i} ({seg.phase.value}) moves but states no targets")
    for i, k, t in rows:
        if t.move not in ("L", "J", "AbsJ"):
            problems.append(f"segment {i} target {k}: move {t.move!r} is not 'L', 'J' or 'AbsJ'")
        elif t.move == "L" and not t.speed > 0:
            problems.append(f"segment {i} target {k}: a linear move needs a speed > 0")
    return problems


class _Writer:
    """Builds the text of one program; `problems` collects what the preflight refuses."""

    def __init__(self, program: Program, cell: Cell, options: RapidOptions, blocks: list[Block]):
        self.program, self.cell, self.opt = program, cell, options
        self.names = Names()
        self.problems: list[str] = []
        if options.controller not in CONTROLLERS:
            self.problems.append(f"controller {options.controller!r}: expected one of "
                                 f"{sorted(CONTROLLERS)}")
        self.X_WB = cell.X_WB
        self.X_CW = np.linalg.inv(cell.X_WB @ cell.canvas.X_BC)
        for name, what in (("main", "entry routine"), ("tBrush", "tooldata"),
                           ("wCanvas", "wobjdata"), ("jHome", "start configuration"),
                           ("nLastStroke", "resume counter"), ("bResume", "resume flag"),
                           ("ResumeAt", "resume routine"), ("GoEntry", "resume routine"),
                           ("sPartDir", "part module folder")):
            self.names.add(name, what)
        self.names.add(options.name, "main module")
        self.speeds = SpeedTable(program, cell, self.names)
        targets = [t for seg in program.segments for t in seg.targets]
        Q = np.array([t.q for t in targets], dtype=float)
        self.cf = dict(zip(map(id, targets), confdata(cell.arm, Q)))  # planned confdata
        self.robtargets = self._robtarget_texts(targets)
        self.entries = self._entry_arguments(blocks)
        self.zones: dict[str, str] = {}
        self.routines: dict[str, list[str]] = {}  # shared routines, by name
        self._shared: dict[tuple[str, tuple[str, ...]], str] = {}

    def _robtarget_texts(self, targets) -> dict[int, str]:
        """id -> robtarget text of every target that is not a jointtarget, in its work
        object (the canvas frame or wobj0): all of them in one batch."""
        cartesian = list({id(t): t for t in targets if t.move != "AbsJ"}.values())
        if not cartesian:
            return {}
        X_W = self.X_WB @ np.array([t.X_BT for t in cartesian])
        canvas = np.array([t.in_canvas_frame for t in cartesian])
        X_W[canvas] = self.X_CW @ X_W[canvas]
        texts = rd.robtarget_texts(X_W, np.array([self.cf[id(t)] for t in cartesian]))
        return dict(zip(map(id, cartesian), texts))

    # -- moves ----------------------------------------------------------------------
    def move_lines(self, timed: TimedOp, depth: int) -> list[str]:
        lines = []
        for seg in timed.segments:
            if not seg.targets and seg.duration > 0:  # a dwell: stand still at the last target
                lines.append(f"{IND * depth}WaitTime \\InPos, {rd.fmt(seg.duration, 3)};")
                continue
            for t in seg.targets:
                speed = self.speeds.name(t, seg.phase)
                zone, decl = zone_name(t.zone)
                if decl:
                    self.zones.setdefault(zone, decl)
                if t.move == "AbsJ":
                    lines.append(f"{IND * depth}MoveAbsJ {rd.jointtarget_text(t.q)}, {speed}, "
                                 f"{zone}, tBrush;")
                    continue
                wobj = "wCanvas" if t.in_canvas_frame else "wobj0"
                lines.append(f"{IND * depth}Move{t.move} {self.robtargets[id(t)]}, {speed}, "
                             f"{zone}, tBrush \\WObj:={wobj};")
        return lines

    def call(self, timed: TimedOp) -> str:
        """The shared routine of a dip/wipe/wash/dry operation (one per distinct content)."""
        base = routine_base(timed.op)
        body = tuple(self.move_lines(timed, 2))
        key = (base, body)
        if key not in self._shared:
            name = self.names.fresh(base, f"{type(timed.op).__name__.lower()} routine")
            self._shared[key] = name
            self.routines[name] = [f"{IND}PROC {name}()", *body, f"{IND}ENDPROC"]
        return self._shared[key]

    def gap_lines(self, ops: tuple[TimedOp, ...], depth: int) -> list[str]:
        lines = []
        for timed in ops:
            match timed.op:
                case Travel():
                    lines += self.move_lines(timed, depth)
                case Dip() | Wipe() | Wash() | Dry():
                    lines.append(f"{IND * depth}{self.call(timed)};")
                case ChangeCanvas(sheet=k, sheets=n):
                    d = IND * depth
                    lines += [f'{d}TPWrite "This canvas is painted.";',
                              f'{d}TPWrite "Put up canvas {k} of {n} (if not up yet), '
                              f'press PLAY.";', f"{d}Stop;"]
                case other:
                    raise BlockError(f"no RAPID routine for {type(other).__name__} between "
                                     "strokes")
        return lines

    # -- resume ---------------------------------------------------------------------
    def redip(self, cup: str, dips: dict[str, tuple[TimedOp, ...]]) -> str:
        name = f"Redip_{sanitise(cup)}"
        if name not in self.routines:
            self.names.add(name, f"resume re-dip in {cup!r}")
            ops = dips[cup]
            body = [f"{IND * 2}! resume: dip in {cup} from jHome, as the program's first dip there",
                    f"{IND * 2}MoveAbsJ jHome, {self.speeds.resume_joint}, fine, tBrush;",
                    f"{IND * 2}MoveAbsJ {rd.jointtarget_text(ops[0].q_start())}, "
                    f"{self.speeds.resume_joint}, fine, tBrush;",
                    *self.gap_lines(ops, 2),
                    f"{IND * 2}MoveAbsJ jHome, {self.speeds.resume_joint}, fine, tBrush;"]
            self.routines[name] = [f"{IND}PROC {name}()", *body, f"{IND}ENDPROC"]
        return name

    def resume_lines(self, block: Block, dips, depth: int) -> tuple[list[str], list[str], tuple]:
        """(THEN lines, ELSE lines, the gap operations after the IF) of a block's resume IF
        at `depth` (see the module notes)."""
        d = IND * (depth + 1)
        first = next((t for t in block.gap if not isinstance(t.op, Travel)), None)
        if first is not None and (block.has_dip or block.stroke is None):
            lead = block.leading_travel
            return ([f"{d}ResumeAt {rd.jointtarget_text(first.q_start())};"],
                    self.gap_lines(lead, depth + 1), block.gap[len(lead):])
        if block.stroke is None:  # a tail of transfers only: resume from home
            return [f"{d}ResumeAt jHome;"], self.gap_lines(block.gap, depth + 1), ()
        then = [f"{d}{self.redip(block.cup, dips)};"] if block.cup else []
        then.append(f"{d}GoEntry {self.entries[id(block.stroke)]};")
        return then, self.gap_lines(block.gap, depth + 1), ()

    def _entry_arguments(self, blocks: list[Block]) -> dict[int, str]:
        """id(stroke) -> GoEntry's arguments for re-entering each block's stroke: its start
        as a robtarget in the canvas work object and the lift (mm) up to travel height
        before the descent onto it; all in one batch (one at a time was 2.5 s of 7.3 s at
        4,250 strokes)."""
        strokes = [b.stroke for b in blocks if b.stroke is not None]
        if not strokes:
            return {}
        q = np.array([s.q_start() for s in strokes])
        X_C = self.X_CW @ self.X_WB @ fk_tcp(self.cell.arm, q, self.cell.tool.X_FT)
        lift = np.maximum(0.0, self.cell.motion.travel_height - X_C[:, 2, 3]) * 1e3
        texts = rd.robtarget_texts(X_C, confdata(self.cell.arm, q))
        return {id(s): f"{text}, {rd.fmt(h, 3)}" for s, text, h in zip(strokes, texts, lift)}

    def resume_if(self, block: Block, dips, depth: int) -> list[str]:
        then, other, rest = self.resume_lines(block, dips, depth)
        d = IND * depth
        branch = [f"{d}ELSE", *other] if other else []
        return [f"{d}IF bResume THEN", *then, *branch, f"{d}ENDIF", *self.gap_lines(rest, depth)]

    def block_lines(self, block: Block, dips) -> list[str]:
        s = block.stroke
        if s is None:
            return [f"{IND * 2}! after the last stroke", *self.resume_if(block, dips, 2),
                    f"{IND * 2}nLastStroke := 0;"]
        n = block.number
        name = self.names.add(block_routine(s.op, n), f"stroke {n}")
        grey = f", {block.cup}" if block.cup else ""
        d = IND * 3
        match s.op:
            case Paint():
                what = f"source stroke {s.op.stroke.index}"
            case HandPaint():
                what = f"source stroke {s.op.paint.stroke.index}, hand motion {s.op.chosen}"
            case Replay():
                what = f"motion {s.op.number}, canvas {s.op.sheet}"
        return [f"{IND * 2}! stroke {n}: {what}{grey}",
                f"{IND * 2}IF nLastStroke < {n} THEN", *self.resume_if(block, dips, 3),
                f"{d}{name};", f"{d}nLastStroke := {n};", f"{IND * 2}ENDIF"]

    def stroke_routine(self, block: Block) -> list[str]:
        return [f"{IND}PROC {block_routine(block.stroke.op, block.number)}()",
                *self.move_lines(block.stroke, 2), f"{IND}ENDPROC"]


def _first_dips(blocks: list[Block]) -> dict[str, tuple[TimedOp, ...]]:
    """Per cup, its first dip and what follows it up to a wipe at the same cup (if next)."""
    ops = [t for b in blocks for t in b.gap]
    out = {}
    for i, timed in enumerate(ops):
        op = timed.op
        if not isinstance(op, Dip) or op.cup in out:
            continue
        j = i + 1
        while j < len(ops) and isinstance(ops[j].op, Travel):
            j += 1
        wipe = j < len(ops) and isinstance(ops[j].op, Wipe) and ops[j].op.cup == op.cup
        out[op.cup] = tuple(ops[i:j + 1]) if wipe else (timed,)
    return out


def render_program(program: Program, cell: Cell,
                   options: RapidOptions = RapidOptions()) -> list[RapidModule]:
    """The RAPID modules of a timed program: [main, part 1, part 2, ...] (see module notes)."""
    problems = _preflight_targets(program, cell)
    if problems:
        raise RapidPostError(problems)
    try:
        blocks = program_blocks(program)
    except BlockError as exc:
        raise RapidPostError([str(exc)]) from None
    w = _Writer(program, cell, options, blocks)
    dips = _first_dips(blocks)
    body = [(w.block_lines(b, dips), w.stroke_routine(b) if b.stroke else []) for b in blocks]
    modules = assemble(w, body, blocks, _header_facts(program, cell, blocks, options))
    for text in (options.part_dir, *(m.name + options.extension for m in modules)):
        if len(text) > MAX_STRING or not text.isascii() or '"' in text:
            w.problems.append(f"string {text!r} must be ASCII without quotes and at most "
                              f"{MAX_STRING} characters")
    problems = w.problems + w.names.problems
    if problems:
        raise RapidPostError(problems)
    return modules


def _header_facts(program: Program, cell: Cell, blocks: list[Block],
                  options: RapidOptions) -> list[str]:
    counts = {kind: sum(isinstance(t.op, kind) for b in blocks for t in b.gap)
              for kind in (Dip, Wipe, Wash, Dry)}
    n_moves = sum(len(s.targets) for s in program.segments)
    stamp = options.timestamp or datetime.datetime.now().isoformat(timespec="seconds")
    t = program.cycle_time
    base = rd.pose_text(cell.X_WB)
    return [f"Strokes: {program.source or '(not from a file)'}",
            f"Stroke file sha256: {program.source_sha256 or '-'}",
            f"Cell: {cell.name} ({cell.source})",
            f"Counts: {len(blocks) - 1} strokes, {counts[Dip]} dips, {counts[Wipe]} wipes, "
            f"{counts[Wash]} washes, {counts[Dry]} dries, {n_moves} moves",
            f"Predicted cycle time (planner): {t:.1f} s ({t / 60:.1f} min)",
            f"Controller: {CONTROLLERS.get(options.controller, ('?',))[0]}; robot base in "
            f"the world (set in the controller): {base}",
            f"Generated: {stamp}",
            f"bristle version: {options.version or 'unknown'}"]
