"""bristle's motion file (versioned JSON): recorded brush motions, as replay reads them.

Format, version 1 (UTF-8 JSON, one object; units in the key names)::

    {
      "format": "bristle-motions",
      "version": 1,
      "metadata": {"made_by": "bristle mocap split", "take": "...", "grid": {...}},
      "motions": [
        {"cell": 7, "centre_mm": [127.0, 76.2], "contact": [30, 141],
         "flags": ["Brush hidden for 0.150 s (...): not interpolated"],
         "source": "take.csv", "index": 0,
         "t_s": [0.0, 0.008333, ...],
         "p_mm": [[x, y, z], ...],
         "q_wxyz": [[w, x, y, z], ...]}
      ]
    }

One entry per `planner.brush_motions.motion.BrushMotion`: `p_mm` the tip in the sheet frame relative
to the cell centre `centre_mm` (mm), `q_wxyz` the brush orientation R_ST as a unit
quaternion, scalar first (written with w >= 0), `t_s` seconds from the first frame or null
when the motion has no time base; `cell`, `contact` (first and last frame at or below the
cut-off) may be null; `flags`, `source`, `index` may be left out. `metadata`: optional
free-form object, returned as read.

Lengths are written in millimetres with Python's shortest round-trip float text and
orientations as quaternions, so write -> read gives the motions back to float64 rounding
(one rounding of the m <-> mm scaling, about 1e-19 m; one of the matrix <-> quaternion
conversion, about 1e-16), not bit for bit. Read errors raise `MotionFileError` naming the
file and the JSON path of the bad field (`motions[3].p_mm[12][2]`).
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np

from common.atomic import write_text
from planner.brush_motions.motion import BrushMotion
from planner.brush_motions.paper_layout import MotionFileError

FORMAT_NAME = "bristle-motions"
VERSION = 1
MAX_FILE_BYTES = 512 * 2 ** 20
UNIT_QUATERNION_TOLERANCE = 1e-3  # hand-edited files; bristle writes them to 1e-16


def motion_file_text(motions: list[BrushMotion], metadata: dict | None = None) -> str:
    """The file's text (one motion per line), for writing once everything else has worked."""
    if not motions:
        raise ValueError("no motions to write (a motion file holds at least one)")
    head = json.dumps({"format": FORMAT_NAME, "version": VERSION,
                       "metadata": dict(metadata or {})}, indent=2, allow_nan=False)[:-2]
    body = ",\n".join("    " + json.dumps(_to_json(m), allow_nan=False) for m in motions)
    return f'{head},\n  "motions": [\n{body}\n  ]\n}}\n'


def write_motion_file(path: str | os.PathLike, motions: list[BrushMotion],
                      metadata: dict | None = None) -> Path:
    """Write motions as a version-1 bristle motion file, atomically."""
    write_text(path, motion_file_text(motions, metadata))
    return Path(path)


def _to_json(m: BrushMotion) -> dict:
    from scipy.spatial.transform import Rotation

    q = Rotation.from_matrix(m.R).as_quat()[:, [3, 0, 1, 2]]
    q[q[:, 0] < 0] *= -1
    return {"cell": m.cell, "centre_mm": (m.centre * 1000).tolist(),
           "contact": list(m.contact) if m.contact is not None else None,
           "flags": list(m.flags), "source": m.source, "index": m.index,
           "t_s": m.t.tolist() if m.t is not None else None,
           "p_mm": (m.p * 1000).tolist(), "q_wxyz": q.tolist()}


def read_motion_file(path: str | os.PathLike) -> tuple[list[BrushMotion], dict]:
    """The motions (SI) and the metadata of a bristle motion file."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such motion file")
    if path.stat().st_size > MAX_FILE_BYTES:
        raise MotionFileError(f"{path}: larger than {MAX_FILE_BYTES // 2 ** 20} MiB: not a "
                              f"motion file")
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError as exc:
        raise MotionFileError(f"{path}: not UTF-8 text ({exc.reason} at byte "
                              f"{exc.start})") from None
    except json.JSONDecodeError as exc:
        raise MotionFileError(f"{path}: line {exc.lineno}, column {exc.colno}: malformed JSON: "
                              f"{exc.msg}") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT_NAME:
        raise MotionFileError(f'{path}: not a bristle motion file (expected a JSON object with '
                              f'"format": "{FORMAT_NAME}")')
    if doc.get("version") != VERSION:
        raise MotionFileError(f"{path}: version: {doc.get('version')!r}: this bristle reads "
                              f"motion file version {VERSION}")
    metadata = doc.get("metadata", {})
    if not isinstance(metadata, dict):
        raise MotionFileError(f"{path}: metadata: expected a JSON object")
    items = doc.get("motions")
    if not isinstance(items, list) or not items:
        raise MotionFileError(f"{path}: motions: expected a non-empty list of motions")
    return [_from_json(path, i, item) for i, item in enumerate(items)], metadata


def _from_json(path: Path, i: int, item) -> BrushMotion:
    from scipy.spatial.transform import Rotation

    where = f"motions[{i}]"
    if not isinstance(item, dict):
        raise MotionFileError(f"{path}: {where}: expected an object, got {type(item).__name__}")
    p = _numbers(path, f"{where}.p_mm", item.get("p_mm"), 3) / 1000
    q = _numbers(path, f"{where}.q_wxyz", item.get("q_wxyz"), 4)
    if len(q) != len(p):
        raise MotionFileError(f"{path}: {where}.q_wxyz: {len(q)} orientations for {len(p)} "
                              f"positions: expected one per frame")
    norm = np.linalg.norm(q, axis=1)
    off = np.flatnonzero(np.abs(norm - 1) > UNIT_QUATERNION_TOLERANCE)
    if len(off):
        raise MotionFileError(f"{path}: {where}.q_wxyz[{off[0]}]: norm {norm[off[0]]:.4g}: "
                              f"expected a unit quaternion [w, x, y, z]")
    t = item.get("t_s")
    if t is not None:
        t = _numbers(path, f"{where}.t_s", t, None)
    centre = _numbers(path, f"{where}.centre_mm", item.get("centre_mm", [0.0, 0.0]), None) / 1000
    cell, contact, index = item.get("cell"), item.get("contact"), item.get("index", i)
    if cell is not None and not _whole(cell, 1):
        raise MotionFileError(f"{path}: {where}.cell: {cell!r}: expected a cell number >= 1 or "
                              f"null")
    if contact is not None and not (isinstance(contact, list) and len(contact) == 2
                                    and all(_whole(c, 0) for c in contact)):
        raise MotionFileError(f"{path}: {where}.contact: {contact!r}: expected [first, last] "
                              f"frame indices or null")
    flags, source = item.get("flags", []), item.get("source", str(path))
    if not (isinstance(flags, list) and all(isinstance(f, str) for f in flags)):
        raise MotionFileError(f"{path}: {where}.flags: expected a list of strings")
    if not isinstance(source, str) or not _whole(index, -1):
        raise MotionFileError(f"{path}: {where}: source must be a string and index an integer")
    try:
        return BrushMotion(p=p, R=Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix(), t=t,
                           centre=centre, cell=cell, contact=tuple(contact) if contact else None,
                           flags=tuple(flags), source=source, index=index)
    except ValueError as exc:
        raise MotionFileError(f"{path}: {where}: {exc}") from None


def _whole(value, least: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= least


def _numbers(path: Path, where: str, value, width: int | None) -> np.ndarray:
    """A list of numbers (width None) or of `width`-number rows, all finite."""
    expect = "a list of numbers" if width is None else f"a list of [{width} numbers] rows"
    rows = value if isinstance(value, list) else None
    if rows is None or not rows:
        raise MotionFileError(f"{path}: {where}: expected {expect}, got {value!r:.60}")
    for k, row in enumerate(rows):
        cells = [row] if width is None else row
        if width is not None and not (isinstance(row, list) and len(row) == width):
            raise MotionFileError(f"{path}: {where}[{k}]: expected {width} numbers, got "
                                  f"{row!r:.60}")
        for j, v in enumerate(cells):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                at = f"{where}[{k}]" + ("" if width is None else f"[{j}]")
                raise MotionFileError(f"{path}: {at}: {v!r}: expected a finite number")
    return np.array(rows, dtype=float)
