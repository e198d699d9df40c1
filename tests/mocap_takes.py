"""Generated takes for the motion capture tests, and how a split compares with their truth."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from learn.mocap.motive_writer import ExportBody, ExportStyle, write_motive_csv
from learn.mocap.split import SplitResult
from learn.mocap.synthetic_strokes import synthetic_stroke
from learn.mocap.synthetic_take import MARKERS, Session, TakeTruth, write_take

TIP = (0.004, -0.003, -0.165)


def painted_take(path, seed: int, session: Session = Session(), contacts=None,
                 strokes: int = 20) -> TakeTruth:
    """A take of `strokes` built-in strokes (or `contacts`), one per cell in random order."""
    rng = np.random.default_rng(seed)
    contacts = contacts or [synthetic_stroke(rng) for _ in range(strokes)]
    cells = [int(c) + 1 for c in rng.permutation(session.grid.columns * session.grid.rows)]
    return write_take(path, contacts, cells[:len(contacts)], session, seed)


@dataclass(frozen=True)
class Comparison:
    """Per stroke, in take order: contact start and end errors (frames), tip RMS error (m)
    over every kept frame, whether the cell is right."""

    start: np.ndarray
    end: np.ndarray
    tip_rms: np.ndarray
    cell_right: np.ndarray


def compare(result: SplitResult, truth: TakeTruth) -> Comparison:
    assert len(result.strokes) == len(truth.strokes)
    start, end, rms, right = [], [], [], []
    for stroke, expected in zip(result.strokes, truth.strokes):
        m = stroke.motion
        start.append(stroke.rows[m.contact[0]] - expected.contact[0])
        end.append(stroke.rows[m.contact[1]] - expected.contact[1])
        error = m.p + np.append(m.centre, 0.0) - truth.p_ST[stroke.rows]
        rms.append(np.sqrt(np.mean(np.sum(error ** 2, axis=1))))
        right.append(m.cell == expected.cell)
    return Comparison(np.array(start), np.array(end), np.array(rms), np.array(right))


def still_take(path, style: ExportStyle = ExportStyle(), frames: int = 40,
               brush_z: float = 0.2) -> None:
    """A small take of a still Brush (tip `brush_z` - 0.165 m above a still Paper at the
    world origin, both unrotated), in that column order, for exact error messages."""
    n = frames
    identity = np.tile([0.0, 0.0, 0.0, 1.0], (n, 1))
    bodies = [ExportBody("Brush", np.tile([0.1, 0.1, brush_z], (n, 1)), identity,
                         np.zeros(n, bool), MARKERS),
              ExportBody("Paper", np.zeros((n, 3)), identity, np.zeros(n, bool), MARKERS)]
    write_motive_csv(path, bodies, style, np.random.default_rng(0))
