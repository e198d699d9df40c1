"""Motive CSV exports written from rigid-body poses, in each format version's layout.

For generated takes only (tests and benchmarks: no raw take is public), so that the reader
meets every layout `learn.mocap.motive` describes: 1.21 with unlabelled Type, Name and ID
rows, `Frame,Time` and Error Per Marker; 1.22 with an unlabelled Name row only (an assumed
layout: no real 1.22 export was at hand, and it is the sparsest one a reader must handle);
1.23 and 1.24 with labelled Type, Name and ID rows; 1.25 adding a Parent row. Options add
the per-body marker error column (8-column rigid bodies), the rigid bodies' marker columns
and stray unlabelled markers, and (1.24 on) a TimeCode column. Cells of a hidden body are
left empty, numbers have 6 decimals as Motive writes them, and the Time column may be
rounded to the millisecond as some exports do.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from common.atomic import write_text
from learn.mocap.motive import LENGTH_UNITS


@dataclass(frozen=True)
class ExportStyle:
    version: str = "1.23"
    units: str = "Meters"
    export_rate: float = 120.0
    capture_rate: float = 120.0
    start_frame: int = 0  # the export's first frame number
    marker_error: bool = False
    markers: bool = False
    timecode: bool = False
    time_decimals: int = 6
    take_name: str = "Take 2026-01-05 03.49.50 PM"


@dataclass(frozen=True, eq=False)
class ExportBody:
    """A rigid body to write: p (T, 3) m and q (T, 4) [x, y, z, w] in the world, `hidden`
    (T,) frames left empty, `markers` (M, 3) its markers in its own frame (m)."""

    name: str
    p: np.ndarray
    q: np.ndarray
    hidden: np.ndarray
    markers: np.ndarray


def write_motive_csv(path, bodies: list[ExportBody], style: ExportStyle,
                     rng: np.random.Generator) -> None:
    """Write the bodies' poses as one Motive CSV export (atomically)."""
    from scipy.spatial.transform import Rotation

    n = len(bodies[0].p)
    scale = 1.0 / LENGTH_UNITS[style.units]
    columns: list[tuple[str, str, str, str, str]] = []  # type, name, id, component, axis
    blocks: list[np.ndarray] = []

    def add(kind, name, ident, component, axes, values, hidden):
        columns.extend((kind, name, ident, component, a) for a in axes)
        values = np.array(values, dtype=float).reshape(n, -1)
        values[hidden] = np.nan
        blocks.append(values)

    legacy = style.version == "1.21"
    for b, body in enumerate(bodies):
        ident = f"{0xA1B2C3D4 + b:08X}E5F611EDA2B34C5D6E7F8091"
        add("Rigid Body", body.name, ident, "Rotation", "XYZW", body.q, body.hidden)
        add("Rigid Body", body.name, ident, "Position", "XYZ", body.p * scale, body.hidden)
        if style.marker_error:
            add("Rigid Body", body.name, ident, "Error Per Marker" if legacy else
                "Mean Marker Error", " ", rng.uniform(1e-4, 3e-4, n) * scale, body.hidden)
        if style.markers:
            at = body.p[:, None] + np.einsum("nij,mj->nmi", Rotation.from_quat(body.q).as_matrix(),
                                             body.markers)
            for m in range(len(body.markers)):
                name = f"{body.name}_{m + 1}" if legacy else f"{body.name}:Marker{m + 1}"
                add("Rigid Body Marker", name, f'"{ident}{m:02d}"', "Position", "XYZ",
                    at[:, m] * scale, body.hidden)
                if style.marker_error:
                    add("Rigid Body Marker", name, f'"{ident}{m:02d}"', "Marker Quality", " ",
                        rng.uniform(0.97, 1.0, n), body.hidden)
    if style.markers:
        for m in range(2):  # stray reflections, seen now and then
            seen = rng.random(n) < 0.3
            add("Marker", f"Unlabeled {1000 + m}", f'"{m}:AB12CD34"', "Position", "XYZ",
                rng.uniform(-1, 1, (n, 3)) * scale, ~seen)

    values = np.concatenate(blocks, axis=1)
    text = np.char.mod("%.6f", values)
    text[np.isnan(values)] = ""
    frames = style.start_frame + np.arange(n)
    t = np.round(frames / style.export_rate, style.time_decimals)
    clock = [frames.astype(str), np.char.mod("%.6f", t)]
    lead = 2
    if style.timecode:
        clock.append(_timecode(t))
        lead = 3
    rows = np.concatenate([np.column_stack(clock), text], axis=1)
    lines = _head(style, columns, n, lead) + [",".join(r) for r in rows.tolist()]
    write_text(path, "\n".join(lines) + "\n", newline="\r\n")


def _timecode(t: np.ndarray) -> np.ndarray:
    """SMPTE-style hh:mm:ss:ff.sub at 30 timecode frames per second, from 15:26:40."""
    clock = 15 * 3600 + 26 * 60 + 40 + t
    whole = np.floor(clock).astype(int)
    frame = np.floor((clock - whole) * 30).astype(int)
    sub = np.floor(((clock - whole) * 30 - frame) * 4).astype(int)
    return np.array([f"{s // 3600:02d}:{s // 60 % 60:02d}:{s % 60:02d}:{f:02d}.{u:02d}"
                     for s, f, u in zip(whole, frame, sub)])


def _head(style: ExportStyle, columns, n: int, lead: int) -> list[str]:
    modern = style.version >= "1.23"
    pairs = [("Format Version", style.version), ("Take Name", style.take_name)]
    if modern:
        pairs.append(("Take Notes", ""))
    pairs += [("Capture Frame Rate", f"{style.capture_rate:.6f}"),
              ("Export Frame Rate", f"{style.export_rate:.6f}"),
              ("Capture Start Time", "2026-01-05 03.49.50.755 PM")]
    if modern:
        pairs.append(("Capture Start Frame", "288548"))
    pairs += [("Total Frames in Take",
               str(round((style.start_frame + n) * style.capture_rate / style.export_rate) + 40)),
              ("Total Exported Frames", str(n)), ("Rotation Type", "Quaternion"),
              ("Length Units", style.units), ("Coordinate Space", "Global")]
    head = [",".join(f"{k},{v}" for k, v in pairs), ""]
    kinds, names, ids, components, axes = (list(c) for c in zip(*columns))
    blank = [""] * (lead - 2)

    def row(label, cells):
        return ",".join(["", label] + blank + cells)

    if style.version == "1.21":
        head += [row("", kinds), row("", names), row("", ids)]
    elif style.version == "1.22":
        head += [row("", names)]
    else:
        head += [row("Type", kinds), row("Name", names), row("ID", ids)]
        if style.version >= "1.25":
            head.append(row("Parent", [""] * len(kinds)))
    head.append(row("", components))
    time_header = "Time" if style.version == "1.21" else "Time (Seconds)"
    clock = ["Frame", time_header] + (["TimeCode"] if lead == 3 else [])
    head.append(",".join(clock + [a.strip() for a in axes]))
    return head
