"""Stroke files in, `Stroke`s out: one entry point for every format bristle reads.

Formats (force one with `format=`; otherwise recognised from the extension, and for
arrays from the number of columns):

- "bristle": bristle's JSON stroke file, `.json` (`planner.strokes.stroke_file`);
- "l2p": Learning to Paint actor actions, 13 or 65 columns, `.npy`/`.csv`/`.txt`
  (`planner.strokes.readers.l2p`; options `divide`, `max_step`, `channels`);
- "paper": the paper's grayscale rows, 9 columns, `.npy`/`.csv`/`.txt`
  (`planner.strokes.readers.paper`);
- "svg": SVG drawings, `.svg` (`planner.strokes.readers.svg`; option `fit`).

Every reader returns strokes in canvas metres, in painting order, each lying on the canvas,
or raises `StrokeFileError` naming the file, the row or element and the problem.
"""

from __future__ import annotations

from pathlib import Path

from planner.strokes import stroke_file
from planner.strokes.readers import l2p, paper, svg
from planner.strokes.readers.arrays import load_table
from planner.strokes.stroke_file import StrokeFileError, check_file_size, check_on_canvas
from planner.strokes.stroke import Stroke

__all__ = ["FORMATS", "StrokeFileError", "detect_format", "read_strokes"]

FORMATS = ("bristle", "l2p", "paper", "svg")
OPTIONS = {"bristle": set(), "paper": set(), "svg": {"fit"},
           "l2p": {"divide", "max_step", "channels"}}
_ARRAY_SUFFIXES = {".npy", ".csv", ".txt"}
_COLUMNS = {9: "paper", 13: "l2p", 65: "l2p"}


def detect_format(path) -> str:
    """The format name of a stroke file, from its extension and, for arrays, its columns."""
    path = check_file_size(path)
    suffix = path.suffix.lower()
    if suffix == ".json":
        return "bristle"
    if suffix == ".svg":
        return "svg"
    if suffix in _ARRAY_SUFFIXES:
        n = load_table(path).values.shape[1]
        if n not in _COLUMNS:
            raise StrokeFileError(f"{path}: {n} columns per row: expected 9 (the paper's rows "
                                  f"x0, y0, x1, y1, x2, y2, r0, r1, G), 13 (a Learning to "
                                  f"Paint stroke) or 65 (a Learning to Paint step)")
        return _COLUMNS[n]
    raise StrokeFileError(f"{path}: unknown stroke file type {suffix or '(no extension)'!r}: "
                          f"expected .json, .svg, .npy, .csv or .txt, or give the format "
                          f"({', '.join(FORMATS)})")


def read_strokes(path, canvas_size: tuple[float, float], format: str | None = None,
                 **options) -> list[Stroke]:
    """Strokes (canvas metres, painting order) from a stroke file of any supported format.

    `options` go to the format's reader (see the module docstring); options given as None
    are ignored, so a command line can pass its unset flags through.
    """
    path = Path(path)
    fmt = format or detect_format(path)
    if fmt not in FORMATS:
        raise ValueError(f"unknown stroke format {fmt!r}: expected one of {', '.join(FORMATS)}")
    options = {k: v for k, v in options.items() if v is not None}
    extra = set(options) - OPTIONS[fmt]
    if extra:
        raise ValueError(f"option(s) {', '.join(sorted(extra))} do not apply to {fmt} stroke "
                         f"files (they take: {', '.join(sorted(OPTIONS[fmt])) or 'none'})")
    if fmt == "bristle":
        strokes, _, _ = stroke_file.read_stroke_file(path)
        check_on_canvas(path, strokes, canvas_size)
        return strokes
    if fmt == "svg":
        return svg.read_svg(path, canvas_size, **options)
    if fmt == "l2p":
        return l2p.read_l2p(path, canvas_size, **options)
    return paper.read_paper(path, canvas_size)
