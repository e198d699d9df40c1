"""The targets a RAPID program really moves to, by routine: what the controller will be
told, read back from the files for a comparison with what was meant.

The program is run by the verifier's interpreter (`postprocess.rapid.interp`), so every
target is taken as the controller evaluates it (late-bound part modules included); a
robtarget's pose is in its work object (the canvas for strokes and replays).
"""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import numpy as np

from postprocess.rapid import data as rd
from postprocess.rapid.interp import Machine
from postprocess.rapid.load import read_program


def routine_targets(path: str | Path) -> dict[str, list[np.ndarray]]:
    """Upper-case routine name -> the 4x4 poses (m) of its MoveL/MoveJ targets in their work
    objects, in order, from one fresh run of the program at `path`."""
    out: dict[str, list[np.ndarray]] = defaultdict(list)

    def on_move(event) -> None:
        if event.instr == "MoveAbsJ":
            return
        out[event.routine.upper()].append(rd.as_robtarget(event.target).X)

    Machine(read_program(path), on_move=on_move).run()
    return dict(out)

