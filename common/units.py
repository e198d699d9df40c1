"""Lengths in text: millimetres, as every report and message writes them (SI inside, mm
only where a person reads)."""

from __future__ import annotations

import numpy as np


def mm(value, decimals: int = 1) -> str:
    """A length or a point (m) in millimetres, without the unit: "12.3", "[1.0, 2.0, 3.0]"."""
    v = np.asarray(value, dtype=float) * 1e3
    if v.ndim == 0:
        return f"{float(v):.{decimals}f}"
    return "[" + ", ".join(f"{x:.{decimals}f}" for x in v.ravel()) + "]"
