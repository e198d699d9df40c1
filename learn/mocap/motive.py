"""OptiTrack Motive CSV exports (format versions 1.21 to 1.25), read by their labels.

Layout, as real exports show it (lines are 1-based):

- line 1: key,value pairs: Format Version, Take Name, Capture Frame Rate, Export Frame Rate,
  Capture Start Time, Total Exported Frames, Rotation Type, Length Units (Meters,
  Millimeters or Centimeters), Coordinate Space, and others that vary by version;
- a blank line;
- label rows, one cell per data column. From 1.23 on they are labelled in column 2: Type
  (Rigid Body, Rigid Body Marker, Marker, ...), Name, ID, and from 1.25 Parent. A 1.21 export
  leaves them unlabelled (Type, Name and ID rows in that order, column 2 empty); some
  exports have a Name row only. Unlabelled rows are told apart by their content: the row of
  asset types is the Type row, the first other one the Name row;
- the component row (Rotation, Position, Mean Marker Error or, in 1.21, Error Per Marker,
  Marker Quality), directly above
- the header: `Frame,Time (Seconds)` (1.21: `Frame,Time`), from 1.24 optionally a TimeCode
  column, then X,Y,Z,W for a rotation (quaternion, scalar last) and X,Y,Z for a position;
- one row per exported frame. Frame numbers start where the export started; an occluded
  body leaves its cells empty; the Time column is seconds from the take's start (some
  exports round it to the millisecond), at the export rate, which may differ from the
  capture rate.

A rigid body takes 7 columns (8 with its marker error), found by its name in the Name row.
Nothing is found by counting rows or columns. Positions come back in metres; the world's
up axis (Y by default in Motive, Z in many labs) is not recorded in the file and nothing
here needs it: the sheet's own rigid body gives the frame everything is expressed in.
"""

from __future__ import annotations

import csv
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from common.errors import UserError

SUPPORTED_VERSIONS = ("1.21", "1.22", "1.23", "1.24", "1.25")
LENGTH_UNITS = {"Meters": 1.0, "Centimeters": 1e-2, "Millimeters": 1e-3}
TIME_HEADERS = ("Time (Seconds)", "Time")
LABELS = ("Type", "Name", "ID", "Parent")
ASSET_TYPES = {"Rigid Body", "Rigid Body Marker", "Marker", "Bone", "Bone Marker", "Skeleton",
               "Trained Markerset", "Trained Markerset Marker", "Force Plate", "Device"}
RIGID_BODY = "Rigid Body"
QUATERNION_AXES = ("X", "Y", "Z", "W")
POSITION_AXES = ("X", "Y", "Z")
UNIT_QUATERNION_TOLERANCE = 1e-2  # Motive writes 6 decimals; anything further off is not a rotation


class MocapFileError(UserError, ValueError):
    """A take that cannot be read or used: the message names the file and the line, column
    or frames, and what was expected."""


@dataclass(frozen=True, eq=False)
class RawBody:
    """One rigid body's samples as exported: p (T, 3) metres in the world, q (T, 4) unit
    quaternions [x, y, z, w]; rows where the body was occluded (any cell empty) are NaN."""

    name: str
    p: np.ndarray
    q: np.ndarray
    columns: tuple[int, ...]  # 1-based columns: rotation X, Y, Z, W, position X, Y, Z

    @property
    def valid(self) -> np.ndarray:
        return np.isfinite(self.p[:, 0])


@dataclass(frozen=True, eq=False)
class MotiveTake:
    """A Motive export: its first-row settings, the frame clock and the chosen rigid bodies."""

    path: Path
    settings: dict[str, str]
    frames: np.ndarray  # (T,) frame numbers as exported
    t: np.ndarray  # (T,) seconds from the take's start (the Time column)
    lines: np.ndarray  # (T,) 1-based line of each frame's row, for messages
    bodies: dict[str, RawBody] = field(default_factory=dict)
    rigid_bodies: tuple[str, ...] = ()  # every rigid body in the file

    @property
    def version(self) -> str:
        return self.settings["Format Version"]

    @property
    def name(self) -> str:
        return self.settings.get("Take Name", self.path.stem)

    @property
    def frame_time(self) -> float:
        """Seconds per exported frame, from the Time column over the whole take (robust to
        Time values rounded to the millisecond)."""
        return float((self.t[-1] - self.t[0]) / (self.frames[-1] - self.frames[0]))


def read_motive_csv(path: str | os.PathLike, bodies: list[str] | tuple[str, ...]) -> MotiveTake:
    """The frame clock and the named rigid bodies of a Motive CSV export."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such take file")
    try:
        lines = path.read_text(encoding="utf-8-sig").splitlines()
    except UnicodeDecodeError as exc:
        raise MocapFileError(f"{path}: not UTF-8 text ({exc.reason} at byte {exc.start}): "
                             f"expected a Motive CSV export") from None
    if not lines:
        raise MocapFileError(f"{path}: the file is empty: expected a Motive CSV export")
    settings = _settings(path, lines[0])
    header_at = next((i for i, line in enumerate(lines) if line.startswith("Frame,")), None)
    if header_at is None:
        raise MocapFileError(f"{path}: no header row starting 'Frame,Time (Seconds)' in its "
                             f"{len(lines)} lines: the file is truncated or not a Motive export")
    header = next(csv.reader([lines[header_at]]))
    if header[1] not in TIME_HEADERS:
        raise MocapFileError(f"{path}: line {header_at + 1}, column 2: {header[1]!r}: expected "
                             f"'Time (Seconds)'")
    labels = _label_rows(path, lines[1:header_at], header_at, len(header))
    columns = {name: _body_columns(path, labels, header, header_at, name) for name in bodies}
    rows = _data_rows(path, lines, header_at, header, settings,
                      max((c for cols in columns.values() for c in cols), default=1))
    frames, t = _clock(path, rows, header_at)
    scale = LENGTH_UNITS[settings["Length Units"]]
    raw = {name: _body(path, rows, header_at, header, labels, name, cols, scale)
           for name, cols in columns.items()}
    return MotiveTake(path=path, settings=settings, frames=frames, t=t,
                      lines=np.arange(len(rows)) + header_at + 2, bodies=raw,
                      rigid_bodies=_rigid_body_names(labels, header))


def _settings(path: Path, first: str) -> dict[str, str]:
    cells = next(csv.reader([first]))
    if not cells or cells[0] != "Format Version":
        raise MocapFileError(f"{path}: line 1 starts {first[:40]!r}: expected 'Format Version,"
                             f"1.2x,...' (the first row of a Motive CSV export)")
    settings = {cells[i].strip(): cells[i + 1].strip() for i in range(0, len(cells) - 1, 2)
                if cells[i].strip()}
    version = settings.get("Format Version")
    if version not in SUPPORTED_VERSIONS:
        raise MocapFileError(f"{path}: line 1: Format Version {version!r}: expected one of "
                             f"{', '.join(SUPPORTED_VERSIONS)}")
    units = settings.get("Length Units")
    if units not in LENGTH_UNITS:
        raise MocapFileError(f"{path}: line 1: Length Units {units!r}: expected Meters, "
                             f"Millimeters or Centimeters")
    rotation = settings.get("Rotation Type", "Quaternion")
    if rotation != "Quaternion":
        raise MocapFileError(f"{path}: line 1: Rotation Type {rotation!r}: expected Quaternion "
                             f"(export the take with quaternion rotations)")
    return settings


def _label_rows(path: Path, rows: list[str], header_at: int, width: int) -> dict[str, list[str]]:
    """Type, Name, ID, Parent and Component rows, each padded to the header's width."""
    parsed = [(i + 2, next(csv.reader([row]))) for i, row in enumerate(rows) if row.strip(", ")]
    if not parsed or parsed[-1][0] != header_at:
        raise MocapFileError(f"{path}: line {header_at}: expected the Rotation/Position row "
                             f"directly above the header (line {header_at + 1})")

    def pad(cells: list[str]) -> list[str]:
        return (cells + [""] * width)[:width]

    labels = {"Component": pad(parsed[-1][1])}
    unlabelled = []
    for line, cells in parsed[:-1]:
        cells = pad(cells)
        label = cells[1] or cells[0]
        if label in LABELS:
            labels[label] = cells
        elif label:
            raise MocapFileError(f"{path}: line {line}: row labelled {label!r}: expected one of "
                                 f"{', '.join(LABELS)} (or an unlabelled row, as in 1.21)")
        else:
            unlabelled.append(cells)
    for cells in unlabelled:
        kinds = {c for c in cells[2:] if c}
        if "Type" not in labels and kinds and kinds <= ASSET_TYPES:
            labels["Type"] = cells
        elif "Name" not in labels:
            labels["Name"] = cells
    if "Name" not in labels:
        raise MocapFileError(f"{path}: no Name row above the header (line {header_at + 1}): "
                             f"expected a row labelled Name in column 2, or the rigid body "
                             f"names in an unlabelled row as in format 1.21")
    return labels


def _rigid_body_names(labels: dict[str, list[str]], header: list[str]) -> tuple[str, ...]:
    names = []
    for c, name in enumerate(labels["Name"]):
        is_body = labels["Type"][c] == RIGID_BODY if "Type" in labels else True
        if (name and is_body and labels["Component"][c] == "Rotation" and header[c] == "W"
                and name not in names):
            names.append(name)
    return tuple(names)


def _body_columns(path: Path, labels, header, header_at: int, name: str) -> tuple[int, ...]:
    """0-based columns of a rigid body's rotation X, Y, Z, W and position X, Y, Z."""
    found = {}
    for c, cell in enumerate(labels["Name"]):
        if cell != name or ("Type" in labels and labels["Type"][c] != RIGID_BODY):
            continue
        key = (labels["Component"][c], header[c])
        if key in found:
            raise MocapFileError(f"{path}: rigid body {name!r} has two {key[0]} {key[1]} "
                                 f"columns ({found[key] + 1} and {c + 1}): expected one")
        found[key] = c
    wanted = [("Rotation", a) for a in QUATERNION_AXES] + [("Position", a) for a in POSITION_AXES]
    missing = [f"{k} {a}" for k, a in wanted if (k, a) not in found]
    if len(missing) == len(wanted):
        known = _rigid_body_names(labels, header)
        listing = ", ".join(repr(n) for n in known) if known else "none"
        raise MocapFileError(f"{path}: no rigid body {name!r} in the Name row: the file has "
                             f"rigid bodies {listing}")
    if missing:
        raise MocapFileError(f"{path}: rigid body {name!r} has no {', '.join(missing)} column "
                             f"in the header (line {header_at + 1}): expected rotation X, Y, Z, W "
                             f"and position X, Y, Z")
    return tuple(found[key] for key in wanted)


def _data_rows(path: Path, lines: list[str], header_at: int, header, settings,
               last: int) -> list[list[str]]:
    """The data rows' cells up to column `last` (0-based; the rest of a row stays in one
    string), after checking every row's width against the header."""
    body = lines[header_at + 1:]
    while body and not body[-1].strip():
        body.pop()
    if not body:
        raise MocapFileError(f"{path}: no frames after the header (line {header_at + 1}): the "
                             f"file is truncated")
    width = len(header)
    for i, line in enumerate(body):
        cells = line.count(",") + 1
        if cells != width and (cells < width or line.rstrip(", ").count(",") >= width):
            where = f"{path}: line {header_at + 2 + i}: {cells} cells, expected {width} as in " \
                    f"the header (line {header_at + 1}):"
            if cells < width and i == len(body) - 1:
                raise MocapFileError(f"{where} the file ends mid-row (truncated)")
            raise MocapFileError(f"{where} the header does not match the data")
    declared = settings.get("Total Exported Frames")
    if declared and declared.isdigit() and int(declared) != len(body):
        cause = "the file is truncated" if int(declared) > len(body) else "the rows do not match"
        raise MocapFileError(f"{path}: line 1 says Total Exported Frames {declared}, the file has "
                             f"{len(body)} frame rows (lines {header_at + 2}-"
                             f"{header_at + 1 + len(body)}): {cause}")
    return [line.split(",", last + 1) for line in body]


def _numbers(path: Path, rows: list[list[str]], c: int, header_at: int, what: str,
             empty_ok: bool) -> np.ndarray:
    """Column `c` as floats (NaN where empty, when allowed); text that is not a finite
    number is an error naming its line and column."""
    column = [row[c] for row in rows]
    try:
        values = np.array([float(cell) if cell else np.nan for cell in column])
    except ValueError:
        values = np.array([_to_float(cell) for cell in column])
    for i in np.flatnonzero(~np.isfinite(values)):
        if column[i] or not empty_ok:
            problem = (f"{column[i]!r} is not a number: expected a number, or an empty cell "
                       f"where the body was occluded") if column[i] else "empty: expected a number"
            raise MocapFileError(f"{path}: line {header_at + 2 + i}, column {c + 1} ({what}): "
                                 f"{problem}")
    return values


def _to_float(s: str) -> float:
    try:
        return float(s)
    except ValueError:
        return np.nan


def _clock(path: Path, rows, header_at: int) -> tuple[np.ndarray, np.ndarray]:
    frames = _numbers(path, rows, 0, header_at, "Frame", empty_ok=False)
    t = _numbers(path, rows, 1, header_at, "Time", empty_ok=False)
    if np.any(frames != np.round(frames)):
        i = int(np.argmax(frames != np.round(frames)))
        raise MocapFileError(f"{path}: line {header_at + 2 + i}, column 1 (Frame): "
                             f"{rows[i][0]!r}: expected a whole frame number")
    for values, what, c in ((frames, "Frame", 1), (t, "Time", 2)):
        back = np.flatnonzero(np.diff(values) <= 0)
        if len(back):
            i = int(back[0]) + 1
            raise MocapFileError(f"{path}: line {header_at + 2 + i}, column {c} ({what}): "
                                 f"{rows[i][c - 1]} does not follow {rows[i - 1][c - 1]}: "
                                 f"expected increasing values")
    if len(frames) < 2:
        raise MocapFileError(f"{path}: one frame after the header (line {header_at + 1}): "
                             f"expected a take of at least 2 frames")
    return frames.astype(np.int64), t


def _body(path: Path, rows, header_at: int, header, labels, name: str,
          cols: tuple[int, ...], scale: float) -> RawBody:
    values = np.column_stack([
        _numbers(path, rows, c, header_at, f"{name} {labels['Component'][c]} {header[c]}",
                 empty_ok=True) for c in cols])
    occluded = np.isnan(values).any(axis=1)
    values[occluded] = np.nan
    q, p = values[:, :4], values[:, 4:] * scale
    norm = np.linalg.norm(q, axis=1)
    off = np.flatnonzero(np.abs(norm[~occluded] - 1.0) > UNIT_QUATERNION_TOLERANCE)
    if len(off):
        i = int(np.flatnonzero(~occluded)[off[0]])
        raise MocapFileError(f"{path}: line {header_at + 2 + i}, columns {cols[0] + 1}-"
                             f"{cols[3] + 1} ({name} Rotation): quaternion of norm {norm[i]:.3f}: "
                             f"expected a unit quaternion X, Y, Z, W")
    return RawBody(name=name, p=p, q=q / norm[:, None], columns=tuple(c + 1 for c in cols))

