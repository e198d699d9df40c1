"""Stroke files in, `Stroke`s out: one entry point for every format bristle reads.

Formats (force one with `format=`; otherwise recognised from the extension, and for
arrays from the number of columns):

- "bristle": bristle's JSON stroke file, `.json` (`planner.strokes.stroke_file`);
- "l2p": Learning to Paint actor actions, 13 or 65 columns, `.npy`/`.csv`/`.txt`
  (`planner.strokes.readers.l2p`; options `divide`, `max_step`, `channels`);
- "paper": the paper's grayscale rows, 9 columns, `.npy`/`.csv`/`.txt`
  (`planner.strokes.readers.paper`);
- "svg": SVG drawings, `.svg` (`planner.strokes.readers.svg`).

Every reader returns strokes in canvas metres, in painting order, each lying on the canvas,
or raises `StrokeFileError` naming the file, the row or element and the problem;
`read_strokes` returns them as a `StrokeSet` with the file and the sha256 of its bytes.

Fit. A bristle stroke file states the canvas it was drawn for and an SVG its own size; the
cell's canvas may differ. `fit="contain"` scales the drawing uniformly (radii too) to the
largest size that fits the cell's canvas and centres it (SVG's xMidYMid meet);
`fit="none"` keeps its coordinates (millimetres stay millimetres: an SVG at its physical
size from the canvas's top-left corner, a stroke file as drawn). The default is "contain"
for SVG, whose size is rarely the canvas's, and for a bristle stroke file a refusal naming
both sizes when they differ. Learning to Paint actions and the paper's rows are fractions
of whatever canvas they are painted on: a fit does not apply to them.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from planner.strokes import stroke_file
from planner.strokes.readers import l2p, paper, svg
from planner.strokes.readers.arrays import load_table
from planner.strokes.stroke import Stroke
from planner.strokes.stroke_file import StrokeFileError, check_file_size, check_on_canvas
from planner.strokes.stroke_set import StrokeSet

__all__ = ["FITS", "FORMATS", "StrokeFileError", "StrokeSet", "detect_format", "read_strokes"]

FORMATS = ("bristle", "l2p", "paper", "svg")
FITS = ("contain", "none")
OPTIONS = {"bristle": {"fit"}, "paper": set(), "svg": {"fit"},
           "l2p": {"divide", "max_step", "channels"}}
_SAME_SIZE = 1e-9  # m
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
                 **options) -> StrokeSet:
    """Strokes (canvas metres, painting order) from a stroke file of any supported format.

    `options` go to the format's reader (see the module docstring; `fit` for the formats
    with a size of their own); options given as None are ignored, so a command line can
    pass its unset flags through.
    """
    import hashlib

    path = Path(path)
    fmt = format or detect_format(path)
    if fmt not in FORMATS:
        raise StrokeFileError(f"{path}: unknown stroke format {fmt!r}: expected one of {', '.join(FORMATS)}")
    options = {k: v for k, v in options.items() if v is not None}
    extra = set(options) - OPTIONS[fmt]
    if extra:
        raise StrokeFileError(f"{path}: option(s) {', '.join(sorted(extra))} do not apply to {fmt} stroke "
                         f"files (they take: {', '.join(sorted(OPTIONS[fmt])) or 'none'})")
    if options.get("fit", "contain") not in FITS:
        raise StrokeFileError(f"{path}: fit {options['fit']!r}: expected one of {', '.join(FITS)}")
    sha = hashlib.sha256(check_file_size(path).read_bytes()).hexdigest()
    if fmt == "bristle":
        strokes = _fitted(path, *stroke_file.read_stroke_file(path)[:2], canvas_size,
                          options.get("fit"))
    elif fmt == "svg":
        strokes = svg.read_svg(path, canvas_size, fit=options.get("fit", "contain") == "contain")
    elif fmt == "l2p":
        strokes = l2p.read_l2p(path, canvas_size, **options)
    else:
        strokes = paper.read_paper(path, canvas_size)
    return StrokeSet(tuple(strokes), str(path), sha)


def _fitted(path, strokes: list[Stroke], drawn_for: tuple[float, float],
            canvas_size: tuple[float, float], fit: str | None) -> list[Stroke]:
    """A bristle stroke file's strokes on the cell's canvas (see the module notes)."""
    (w, h), (W, H) = drawn_for, canvas_size
    if fit == "contain":
        k = min(W / w, H / h)
        offset = np.array([(W - k * w) / 2, (H - k * h) / 2])
        strokes = [replace(s, points=s.points * k + offset, radii=s.radii * k) for s in strokes]
    elif fit is None and max(abs(w - W), abs(h - H)) > _SAME_SIZE:
        raise StrokeFileError(f"{path}: drawn for a {w * 1e3:g} x {h * 1e3:g} mm canvas, the "
                              f"cell's is {W * 1e3:g} x {H * 1e3:g} mm: choose fit contain "
                              f"(scale to fit, centred) or none (keep the coordinates)")
    check_on_canvas(path, strokes, canvas_size)
    return strokes
