"""bristle's own stroke file (versioned JSON), and the errors and limits all stroke readers share.

Format, version 1 (UTF-8 JSON, one object)::

    {
      "format": "bristle-strokes",
      "version": 1,
      "units": "m",
      "canvas": {"width": 0.25, "height": 0.25},
      "metadata": {"made_by": "..."},
      "strokes": [
        {"kind": "bezier", "points": [[0.02, 0.20], [0.10, 0.24], [0.18, 0.20]],
         "radii": [0.004, 0.002], "grey": 0.25},
        {"kind": "polyline", "points": [[0.05, 0.05], [0.20, 0.05], [0.20, 0.10]],
         "radius": 0.003, "grey": 0.0, "source": "portrait.csv", "index": 17}
      ]
    }

- `units`: "m" or "mm"; every length in the file (canvas, points, radii) is in these units.
  The writer writes metres with Python's shortest round-trip float text, so write -> read
  gives back bit-identical strokes; "mm" is for files people write by hand.
- `canvas`: the size of the canvas the strokes were made for. Points are in the canvas frame:
  origin at the bottom-left corner seen from above, x along the width, y up along the height
  (an image's top row is at y = height). Every point of every centreline lies on the canvas.
- `strokes`, in painting order. `kind` "bezier": 3 control points of a quadratic Bezier and
  `radii` [start, end] (linear in the Bezier parameter); "polyline": N >= 2 vertices and one
  radius per vertex. `radius` (one number) may replace `radii` for a constant width.
  Radius = half the painted width, >= 0 and at most the canvas's larger side.
  `grey`: 0 = black .. 1 = white.
  Optional `source` and `index` say where the stroke came from (another file and its index
  there); without them a stroke read back gets this file and its position in it.
- `metadata`: optional free-form JSON object, returned as read.

Any reader's bad input raises `StrokeFileError` naming the file, the row or element and the
problem; files larger than `MAX_FILE_BYTES` or with more than `MAX_STROKES` strokes are refused.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from pathlib import Path

import numpy as np

from common.atomic import write_bytes
from common.errors import UserError
from planner.strokes.stroke import BEZIER, POLYLINE, Stroke
from planner.strokes.stroke_set import StrokeSet

FORMAT_NAME = "bristle-strokes"
VERSION = 1
UNITS = {"m": 1.0, "mm": 1e-3}
MAX_FILE_BYTES = 64 * 2 ** 20  # no stroke file of a painting comes near this
MAX_STROKES = 1_000_000
_ON_CANVAS_TOLERANCE = 1e-9  # m: rounding slack for points on the canvas edge


class StrokeFileError(UserError, ValueError):
    """A stroke file that cannot be read: the message names the file, where and what."""


def check_file_size(path: str | os.PathLike) -> Path:
    """The path, after refusing a missing, empty or implausibly large file."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such stroke file")
    size = path.stat().st_size
    if size == 0:
        raise StrokeFileError(f"{path}: the file is empty")
    if size > MAX_FILE_BYTES:
        raise StrokeFileError(f"{path}: {size / 2 ** 20:.0f} MiB is too large to be a stroke file "
                              f"(limit {MAX_FILE_BYTES // 2 ** 20} MiB)")
    return path


def check_stroke_count(path, n: int) -> None:
    if n == 0:
        raise StrokeFileError(f"{path}: the file holds no strokes")
    if n > MAX_STROKES:
        raise StrokeFileError(f"{path}: {n} strokes is more than a stroke file may hold "
                              f"({MAX_STROKES})")


def check_on_canvas(path, strokes: list[Stroke], canvas_size: tuple[float, float],
                    where=lambda i: f"stroke {i}") -> None:
    """Refuse strokes whose centreline leaves the canvas [0, width] x [0, height], or whose
    radius exceeds the canvas's larger side (no brush stroke; often mm written as m)."""
    size = np.asarray(canvas_size, dtype=float)
    for i, s in enumerate(strokes):
        if s.max_radius > size.max() + _ON_CANVAS_TOLERANCE:
            raise StrokeFileError(f"{path}: {where(i)}: radius {s.max_radius:g} m is larger "
                                  f"than the {size[0]:g} x {size[1]:g} m canvas")
        pts, _ = s.centreline(1e-4)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        if np.any(lo < -_ON_CANVAS_TOLERANCE) or np.any(hi > size + _ON_CANVAS_TOLERANCE):
            raise StrokeFileError(
                f"{path}: {where(i)}: centreline spans x {lo[0]:.4f}..{hi[0]:.4f}, "
                f"y {lo[1]:.4f}..{hi[1]:.4f} m, outside the {size[0]:g} x {size[1]:g} m canvas")


def write_strokes(path: str | os.PathLike, strokes: list[Stroke],
                  canvas_size: tuple[float, float], metadata: dict | None = None) -> StrokeSet:
    """Write `strokes` (canvas metres) as a version-1 bristle stroke file, atomically; the
    strokes as written, with the file and the sha256 of its bytes.

    Refuses what `read_stroke_file` would refuse (no strokes, strokes off the canvas), so
    every file written can be read back.
    """
    if not strokes:
        raise ValueError(f"{path}: no strokes to write (a stroke file holds at least one)")
    if not (canvas_size[0] > 0 and canvas_size[1] > 0):
        raise ValueError(f"{path}: canvas size must be positive, got {canvas_size!r}")
    check_on_canvas(path, strokes, canvas_size)
    doc = {
        "format": FORMAT_NAME,
        "version": VERSION,
        "units": "m",
        "canvas": {"width": float(canvas_size[0]), "height": float(canvas_size[1])},
        "metadata": dict(metadata or {}),
        "strokes": [_stroke_to_json(s) for s in strokes],
    }
    # One stroke per line: diff-friendly and still readable.
    head = json.dumps({k: v for k, v in doc.items() if k != "strokes"}, indent=2,
                      allow_nan=False)[:-2]
    body = ",\n".join("    " + json.dumps(s, allow_nan=False) for s in doc["strokes"])
    data = f'{head},\n  "strokes": [\n{body}\n  ]\n}}\n'.encode("utf-8")
    write_bytes(path, data)
    return StrokeSet(tuple(strokes), str(path), hashlib.sha256(data).hexdigest())


def _stroke_to_json(s: Stroke) -> dict:
    out = {"kind": s.kind, "points": s.points.tolist(), "radii": s.radii.tolist(),
           "grey": s.grey}
    if s.source:
        out["source"] = s.source
    if s.index >= 0:
        out["index"] = s.index
    return out


def read_stroke_file(path: str | os.PathLike) -> tuple[list[Stroke], tuple[float, float], dict]:
    """Strokes (canvas metres), the canvas size (m) and the metadata of a bristle stroke file."""
    path = check_file_size(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError as exc:
        raise StrokeFileError(f"{path}: not UTF-8 text ({exc.reason} at byte "
                              f"{exc.start})") from None
    except json.JSONDecodeError as exc:
        raise StrokeFileError(f"{path}: line {exc.lineno}, column {exc.colno}: malformed JSON: "
                              f"{exc.msg}") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT_NAME:
        raise StrokeFileError(f"{path}: not a bristle stroke file (expected a JSON object with "
                              f'"format": "{FORMAT_NAME}")')
    if doc.get("version") != VERSION:
        raise StrokeFileError(f"{path}: unknown stroke file version {doc.get('version')!r} "
                              f"(this bristle reads version {VERSION})")
    if doc.get("units") not in UNITS:
        raise StrokeFileError(f"{path}: units {doc.get('units')!r}: expected one of "
                              f"{sorted(UNITS)}")
    scale = UNITS[doc["units"]]
    canvas = doc.get("canvas")
    if not isinstance(canvas, dict):
        raise StrokeFileError(f'{path}: "canvas" must be an object with width and height')
    width = _number(path, "canvas", canvas, "width", positive=True) * scale
    height = _number(path, "canvas", canvas, "height", positive=True) * scale
    metadata = doc.get("metadata", {})
    if not isinstance(metadata, dict):
        raise StrokeFileError(f'{path}: "metadata" must be a JSON object')
    items = doc.get("strokes")
    if not isinstance(items, list):
        raise StrokeFileError(f'{path}: "strokes" must be a list')
    check_stroke_count(path, len(items))
    strokes = [_stroke_from_json(path, i, item, scale) for i, item in enumerate(items)]
    check_on_canvas(path, strokes, (width, height))
    return strokes, (width, height), metadata


def _number(path, where: str, obj: dict, key: str, positive=False) -> float:
    value = obj.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise StrokeFileError(f"{path}: {where}: {key!r} must be a finite number, got {value!r}")
    if positive and value <= 0:
        raise StrokeFileError(f"{path}: {where}: {key!r} must be > 0, got {value!r}")
    return float(value)


def _stroke_from_json(path, i: int, item, scale: float) -> Stroke:
    where = f"stroke {i}"
    if not isinstance(item, dict):
        raise StrokeFileError(f"{path}: {where}: expected an object, got {type(item).__name__}")
    kind = item.get("kind")
    if kind not in (BEZIER, POLYLINE):
        raise StrokeFileError(f"{path}: {where}: kind {kind!r}: expected 'bezier' or 'polyline'")
    points = _array(path, where, item, "points")
    n = 3 if kind == BEZIER else None
    if points.ndim != 2 or points.shape[1] != 2 or (n and len(points) != n) or len(points) < 2:
        expect = "3 [x, y] control points" if kind == BEZIER else "at least 2 [x, y] vertices"
        raise StrokeFileError(f"{path}: {where}: points: expected {expect}, got shape "
                              f"{points.shape}")
    n_radii = 2 if kind == BEZIER else len(points)
    if "radius" in item and "radii" not in item:
        radii = np.full(n_radii, _number(path, where, item, "radius"))
    else:
        radii = _array(path, where, item, "radii")
        if radii.shape != (n_radii,):
            raise StrokeFileError(f"{path}: {where}: radii: expected {n_radii} numbers, got "
                                  f"shape {radii.shape}")
    if np.any(radii < 0):
        raise StrokeFileError(f"{path}: {where}: radius {float(radii.min()):g} is negative")
    grey = _number(path, where, item, "grey")
    if not 0.0 <= grey <= 1.0:
        raise StrokeFileError(f"{path}: {where}: grey {grey!r} out of range [0, 1] "
                              f"(0 = black, 1 = white)")
    source = item.get("source", str(path))
    index = item.get("index", i)
    if not isinstance(source, str) or isinstance(index, bool) or not isinstance(index, int):
        raise StrokeFileError(f"{path}: {where}: source must be a string and index an integer")
    return Stroke(kind, points * scale, radii * scale, grey, source=source, index=index)


def _array(path, where: str, item: dict, key: str) -> np.ndarray:
    try:
        a = np.array(item.get(key), dtype=float)
    except (TypeError, ValueError):
        raise StrokeFileError(f"{path}: {where}: {key}: expected numbers, got "
                              f"{item.get(key)!r:.60}") from None
    if a.ndim == 0 or not np.all(np.isfinite(a)):
        raise StrokeFileError(f"{path}: {where}: {key}: expected finite numbers (no NaN), got "
                              f"{item.get(key)!r:.60}")
    return a
