"""The post stage of `bristle plan`: timed program -> RAPID files, read back and verified.

One call for the plan command (and any script): render (`rapid.writer`, which refuses a
program its preflight rejects), write (`rapid.files`), then verify what was written
(`verify`), so success is only ever reported for a program that passed its own replay.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

from cell.layout import Cell
from planner.motion.program import Program
from postprocess.rapid.files import write_program
from postprocess.rapid.writer import RapidOptions, render_program
from postprocess.verify.replay import VerifyReport, verify_program


@dataclass(frozen=True)
class PostResult:
    paths: tuple[Path, ...]  # the program file (.pgf) first, then the modules
    lines: int  # RAPID lines in all modules
    report: VerifyReport | None  # None when not verified
    write_seconds: float = 0.0  # wall s to render and write the modules

    @property
    def ok(self) -> bool:
        return self.report is None or self.report.ok


def post_program(program: Program, cell: Cell, out_dir: str | Path,
                 options: RapidOptions = RapidOptions(), scene=None, verify: bool = True,
                 progress: bool = True, workers: int = 1, pool=None) -> PostResult:
    """Write `program` as RAPID into `out_dir` and verify it (unless verify=False,
    `verify_program`, in `workers` processes or the job's `pool`).

    Raises rapid.writer.RapidPostError (nothing written) when the preflight fails; a
    written program that fails verification comes back with `ok` False and the report.
    """
    started = time.perf_counter()
    modules = render_program(program, cell, options)
    paths = write_program(modules, out_dir, options)
    written = time.perf_counter() - started
    report = verify_program(paths[0], cell, scene, progress=progress, workers=workers,
                            pool=pool) if verify else None
    return PostResult(tuple(paths), sum(len(m.lines) for m in modules), report, written)
