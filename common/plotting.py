"""matplotlib for files, with no screen: the Agg backend, chosen before pyplot loads."""

from __future__ import annotations


def pyplot():
    """`matplotlib.pyplot` on the Agg backend (importing it takes about 0.4 s here, so the
    callers load it only when they draw)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt
