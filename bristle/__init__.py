"""bristle: brush strokes in, verified ABB RAPID painting programs out.

The job as a library (`bristle.job`): `read_strokes`, `load_cell`, `make_plan`,
`plan_motion`, `post`, `verify`, `run`, `simulate`, `check`, `JobOptions`; the replay of
recorded brush motions (`bristle.replay_job`): `read_motions`, `replay`; painting with the
artist's hand (`bristle.hand`): `load_hand`, then `run(..., hand=...)`. They are loaded
on first use, so `import bristle` (and `bristle --help`) stays quick.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("bristle")
except PackageNotFoundError:  # running from a source tree without install
    __version__ = "0.0.0+src"

_API = ("JobError", "JobOptions", "JobResult", "Simulation", "check", "load_cell", "make_plan",
        "plan_motion", "post", "read_strokes", "run", "simulate", "verify")
_REPLAY = ("ReplayResult", "read_motions", "replay")
_HAND = ("load_hand",)
__all__ = ["__version__", *_API, *_REPLAY, *_HAND]


def __getattr__(name: str):
    if name in _API:
        from bristle import job

        return getattr(job, name)
    if name in _REPLAY:
        from bristle import replay_job

        return getattr(replay_job, name)
    if name in _HAND:
        from bristle import hand

        return getattr(hand, name)
    raise AttributeError(f"module 'bristle' has no attribute {name!r}")
