"""One entry point for recorded motions, whatever their source, chosen by the file's suffix.

`.json` bristle's motion file, `.npy` the paper's (N, 60, 6) layout, `.csv` a Motive take,
split here with `SplitOptions` given as keyword arguments (a take that dropped painted
strokes is refused unless `allow_dropped`). Lives in learn, not planner, because a take
needs the motion capture code and planner never imports learn.
"""

from __future__ import annotations

import os
from pathlib import Path

from planner.brush_motions.motion import BrushMotion
from planner.brush_motions.paper_layout import MotionFileError

SUFFIXES = (".json", ".npy", ".csv")


def read_motions(path: str | os.PathLike, allow_dropped: bool = False,
                 **split_options) -> list[BrushMotion]:
    """The motions in `path` (see the module notes)."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".json":
        from planner.brush_motions.motion_file import read_motion_file

        return read_motion_file(path)[0]
    if suffix == ".npy":
        from planner.brush_motions.paper_layout import read_paper_motions

        return read_paper_motions(path)
    if suffix == ".csv":
        from learn.mocap.split import SplitOptions, split_take, usable_motions

        return usable_motions(split_take(path, SplitOptions(**split_options)), allow_dropped)
    raise MotionFileError(f"{path}: unknown motion file type {path.suffix!r}: expected one of "
                          f"{', '.join(SUFFIXES)}")
