"""Replay wall time: a 20-minute take and the 347 seed motions, beside `bristle plan` on as
many strokes, in one run.

Three jobs, each timed end to end from its file to a verified program in a scratch folder
(imports and the Drake scene built beforehand, the same scene for all):

* `bristle replay` of a generated 20-minute Motive take of about 150 strokes
  (`learn.mocap.synthetic_take.session_take`), split on the fly;
* `bristle replay` of the paper's 347 recorded motions (`../shared/data/motions_60x6.npy`;
  skipped without it), presses clamped to the brush's `press_max_mm` as a user would;
* `bristle plan` (`bristle.run`) of as many portrait strokes
  (`planner.strokes.synthetic_sets.portrait_strokes`) as each replay has motions.

It prints, per job, the motions replayed (and why the rest were left out, by reason), the
wall time and its split (split, IK check, motion, post and verification, pictures), and the
cycle time.

    python benchmarks/bench_replay.py [--minutes 20] [--strokes 150] [--workers N]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
SEED_MOTIONS = REPO.parent / "shared" / "data" / "motions_60x6.npy"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=20.0)
    parser.add_argument("--strokes", type=int, default=150)
    parser.add_argument("--workers", type=int, default=None)
    args = parser.parse_args(argv)

    import bristle
    from bristle.job import JobOptions
    from bristle.replay_job import read_motions, replay
    from cell.scene import build_scene
    from learn.mocap.split import SplitOptions
    from learn.mocap.synthetic_take import session_take
    from planner.ordering.replay_plan import ReplayOptions
    from planner.strokes.synthetic_sets import portrait_strokes

    cell = bristle.load_cell(None)
    scene = build_scene(cell)
    job = JobOptions(workers=args.workers)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        take = tmp / "take.csv"
        truth, session = session_take(take, args.minutes, args.strokes, seed=1)
        inputs = [(f"take, {args.minutes:g} min", take, SplitOptions(session.tip_offset))]
        if SEED_MOTIONS.is_file():
            inputs.append(("347 seed motions", SEED_MOTIONS, None))
        else:
            print(f"{SEED_MOTIONS} absent: the seed motions are skipped")
        for k, (label, path, split) in enumerate(inputs):
            t0 = time.perf_counter()
            motions, sha = read_motions(path, split)
            t1 = time.perf_counter()
            result = replay(motions, tmp / f"replay{k}", cell,
                            ReplayOptions(max_press=cell.tool.brush.press_max), job,
                            source=str(path), source_sha256=sha, scene=scene)
            t2 = time.perf_counter()
            reasons = Counter(d.kind for d in result.left_out)
            rows.append((f"replay: {label}", len(motions), len(result.plan.replays), t2 - t0,
                         result.program.cycle_time, result.ok,
                         f"read+split {t1 - t0:.1f} s; " + _notes(result)))
            if reasons:
                print(f"{label}: left out {dict(reasons)}")
            strokes = portrait_strokes(len(motions), (cell.canvas.width, cell.canvas.height))
            t0 = time.perf_counter()
            planned = bristle.run(strokes, tmp / f"plan{k}", cell, job, scene=scene)
            t1 = time.perf_counter()
            rows.append((f"plan: {len(strokes)} portrait strokes", len(strokes),
                         len(planned.plan.paints), t1 - t0, planned.program.cycle_time,
                         planned.ok, ""))
    print(f"{'job':<32} {'in':>5} {'done':>5} {'wall':>8} {'cycle':>9}  ok  notes")
    for label, n, done, wall, cycle, ok, notes in rows:
        print(f"{label:<32} {n:>5} {done:>5} {wall:>6.1f} s {cycle / 60:>6.1f} min  "
              f"{'yes' if ok else 'NO':<3} {notes}")
    return 0 if all(r[5] for r in rows) else 1


def _notes(result) -> str:
    """The motion stage's own split of its wall time, from the program's notes."""
    wall = next((n for n in result.program.notes if n.startswith("wall time")), "")
    return wall.replace("wall time: ", "")


if __name__ == "__main__":
    sys.exit(main())
