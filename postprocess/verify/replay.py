"""`bristle verify`: read a RAPID program back and replay it through the cell model.

What the program as written does, not what the planner meant: the text is parsed
(`rapid.reader`), its control flow interpreted (`rapid.interp`) from a fresh start and,
for every stroke k, as a restart after a stop behind stroke k (nLastStroke = k), and every
move of every run is checked (`postprocess.verify.paths`): targets reachable with their confdata, paths
collision-free with the contact its routine allows (`rapid.symbols.RoutineRules`), the
canvas rules. Restarts must paint exactly the next stroke first, after a dip in its cup,
and no stroke twice. Every problem is a `Diagnostic` naming the file and the line; the report
also predicts the cycle time of the program as written (`rapid.cycle_time`).
"""

from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass, field

from cell.layout import Cell
from common.errors import Diagnostic
from planner.ordering.operations import Dip, Painting
from postprocess.rapid.interp import Machine, MoveEvent, RapidRuntimeError, Stop
from postprocess.rapid.load import RapidProgram, read_program
from postprocess.rapid.reader import RapidSyntaxError
from postprocess.rapid.symbols import RoutineRules
from postprocess.verify.moves import VerifiedMove, check_moves
from postprocess.verify.static import check_literals

COUNTER = "NLASTSTROKE"
HELPER_MIN_MOVES = 20_000  # moves in the fresh run that pay for a second process


@dataclass
class VerifyReport:
    program: str
    issues: list[Diagnostic]
    moves: list[VerifiedMove] = field(default_factory=list)
    strokes: int = 0
    resume_runs: int = 0
    cycle_time: float = 0.0  # s, predicted for the program as written
    queries: int = 0  # configurations collision-checked along the paths
    exact_queries: int = 0  # of those, the ones Drake's exact query answered (not the bound)
    seconds: float = 0.0
    stage_seconds: tuple[tuple[str, float], ...] = ()  # reading, replays, moves: wall s

    @property
    def ok(self) -> bool:
        return not self.issues

    def summary(self, limit: int = 30) -> str:
        head = (f"{self.program}: {len(self.moves)} moves, {self.strokes} strokes, "
                f"{self.resume_runs} restarts replayed, {self.queries} collision queries "
                f"({self.exact_queries} by Drake's exact query) in {self.seconds:.1f} s; "
                f"predicted cycle time {self.cycle_time:.1f} s ({self.cycle_time / 60:.1f} min)")
        if self.ok:
            return head + "\nOK: every check passed"
        shown = [str(i) for i in self.issues[:limit]]
        more = [f"... and {len(self.issues) - limit} more"] if len(self.issues) > limit else []
        return "\n".join([head, f"FAILED: {len(self.issues)} problem(s)", *shown, *more])


class _Issues(list):
    def __init__(self):
        super().__init__()
        self._seen = set()

    def add(self, file: str, line: int, message: str) -> None:
        if (file, line, message) not in self._seen:
            self._seen.add((file, line, message))
            self.append(Diagnostic("", message, file=file, line=line))


@dataclass
class _Run:
    label: str  # "" for the fresh run, else " (restart after stroke k)"
    items: list = field(default_factory=list)  # MoveEvent or float (WaitTime seconds)
    log: list = field(default_factory=list)  # ("call", routine, file, line) | ("count", v, ..)


def _replay(program: RapidProgram, start: int | None, issues: _Issues) -> _Run:
    """Run main from a fresh start (start None) or as a restart with nLastStroke = start,
    stopping at the restart's first counter update."""
    run = _Run("" if start is None else f" (restart after stroke {start})")

    def on_assign(name, value, file, line):
        if name.upper() == COUNTER:
            run.log.append(("count", value, file, line))
            if start is not None:
                raise Stop()

    m = Machine(program, pers={} if start is None else {COUNTER: float(start)},
                on_move=run.items.append, on_wait=lambda t, f, ln: run.items.append(t),
                on_call=lambda r, f, ln: run.log.append(("call", r, f, ln)),
                on_assign=on_assign)
    try:
        m.run()
    except RapidRuntimeError as exc:
        issues.add(exc.file, exc.line, exc.message + run.label)
    return run


@dataclass(frozen=True)
class _Stroke:
    calls: tuple  # (routine, file, line) of the painting routines called for it
    cup: str | None  # the cup of the last dip before it


def _strokes(run: _Run, rules: RoutineRules) -> list[_Stroke]:
    """What each counter update closes: the painting calls since the previous one."""
    out, painting, cup = [], [], None
    for kind, value, file, line in run.log:
        if kind == "count":
            if value > 0:
                out.append(_Stroke(tuple(painting), cup))
            painting = []
            continue
        rule = rules(value)
        if rule is not None and rule.kind in Painting:
            painting.append((value, file, line))
        elif rule is not None and rule.kind is Dip:
            cup = rule.contact.cup
    if painting:
        out.append(_Stroke(tuple(painting), cup))  # painting after the last update
    return out


def _check_restart(run: _Run, k: int, strokes: list[_Stroke], rules: RoutineRules,
                   issues: _Issues, main_file: str) -> None:
    """A restart after stroke k paints stroke k + 1 first (after a dip in its cup), only it."""
    done = _strokes(run, rules)
    painted = done[0].calls if done else ()
    expected = strokes[k].calls if k < len(strokes) else ()
    where = painted[0][1:] if painted else (main_file, 1)
    if [c[0].upper() for c in painted] != [c[0].upper() for c in expected]:
        names = ", ".join(c[0] for c in painted) or "nothing"
        want = ", ".join(c[0] for c in expected) or "nothing"
        issues.add(*where, f"a restart after stroke {k} paints {names} before its first counter "
                           f"update, expected {want}")
    elif expected and strokes[k].cup and done[0].cup != strokes[k].cup:
        issues.add(*where, f"a restart after stroke {k} does not dip in {strokes[k].cup!r} "
                           f"before painting {expected[0][0]}")


def verify_program(path, cell: Cell, scene=None, resume: bool = True,
                   progress: bool = True, workers: int = 1, pool=None) -> VerifyReport:
    """Read the program at `path` (.pgf, .mod or .modx) and check it against `cell`. With
    workers > 1 and at least HELPER_MIN_MOVES moves in the fresh run, a second process
    resolves and checks parts of the targets and moves (`check_moves`), started after the
    fresh run so that it
    builds its scene during the restarts: on a smaller program starting it costs more than
    it saves (house example, 1,412 moves: 0.6 s without it, 1.65 s with it; 100 strokes,
    14,017 moves: 6.7-6.9 s and 6.5-7.2 s). `pool`: a `planner.motion.pool.MotionPool`
    already started (the job's): where it has workers, they take those parts at any size
    instead."""
    from tqdm import tqdm

    from planner.motion.pool import scene_helper

    t0 = time.perf_counter()
    issues = _Issues()
    try:
        program = read_program(path)
    except RapidSyntaxError as exc:
        issues.add(exc.file, exc.line, exc.message)
        return VerifyReport(str(path), list(issues), seconds=time.perf_counter() - t0)
    check_literals(program, issues.add)
    clock = [t0, time.perf_counter()]
    fresh = _replay(program, None, issues)
    big = sum(isinstance(item, MoveEvent) for item in fresh.items) >= HELPER_MIN_MOVES
    with contextlib.ExitStack() as stack:
        helper = (pool.submit if pool is not None and pool.workers > 1 else stack.enter_context(
            scene_helper(cell, workers > 1 and big)))
        rules = RoutineRules(cell)
        strokes = _strokes(fresh, rules)
        runs = [fresh]
        main_file = program.modules[program.static[0]].file
        has_counter = any(COUNTER in program.modules[k].decls for k in program.static)
        if resume and has_counter:
            for k in tqdm(range(1, len(strokes) + 1), desc="verify: restarts", unit="restart",
                          disable=not progress, leave=False):
                run = _replay(program, k, issues)
                _check_restart(run, k, strokes, rules, issues, main_file)
                runs.append(run)
        clock.append(time.perf_counter())
        if scene is None:
            from cell.scene import build_scene
            scene = build_scene(cell)
        moves, cycle, (queries, exact) = check_moves(cell, scene, runs, issues, progress, helper)
    clock.append(time.perf_counter())
    stages = tuple(zip(("reading", f"replays ({len(runs)})", "moves"),
                       (b - a for a, b in zip(clock, clock[1:]))))
    return VerifyReport(str(path), list(issues), moves, len(strokes), len(runs) - 1, cycle,
                        queries, exact, clock[-1] - t0, stages)
