"""Do generated brush motions replay? The motion model's samples against the held-out real
motions, at every cell of the canvas, in one run.

Trains the motion model with its defaults on ../shared/data/motions_60x6.npy (about 90 s;
or `--model` a trained one), draws as many samples as it has held-out motions for each of
`--seeds` sample seeds, from the model's latent mixture and, for comparison, from the single
Gaussian with the mixture's mean and covariance, and puts every motion, generated and real,
at each of the 16 cells of the canvas's sheet layout.
Each placement goes through what `bristle replay` checks before it plans: the brush's press
limit and the canvas edge (`planner.ordering.replay_plan`), then the motion planner's IK
with one configuration per motion and a collision check with the canvas contact
(`bristle.replay_job.unreplayable`). Printed per cell file: the share of motions that replay
at every cell, the share of (motion, cell) placements that replay, and why the others do
not, for the generated motions beside the real ones.

Two cells: the default cell with presses clamped to its brush's 6 mm (`--max-press-mm 6`),
and `examples/replay_cell.toml` (a long-bristled brush, no clamp).

    python benchmarks/bench_motion_replay.py [--model MODEL.pt] [--seeds 3]
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
DATA = REPO.parent / "shared" / "data" / "motions_60x6.npy"


def replay_shares(motions, cell, scene, options) -> tuple[float, float, Counter]:
    """(share of motions replayable at every cell, share of placements, reasons)."""
    from bristle.replay_job import unreplayable
    from planner.brush_motions.sheet import fit_grid
    from planner.ordering.replay_plan import place_motions

    cells = fit_grid(cell.canvas.width, cell.canvas.height, options.cell_size).cells
    every = [m for m in motions for _ in range(cells)]  # motion k fills canvas k
    placement = place_motions(every, cell, options)
    failed = {d.stroke: d.kind for d in placement.refused}
    failed.update({n: d.kind for n, d in unreplayable(placement, cell, scene).items()})
    bad = set(failed)
    per_motion = [all(k * cells + c + 1 not in bad for c in range(cells))
                  for k in range(len(motions))]
    return (sum(per_motion) / len(motions), 1 - len(bad) / len(every),
            Counter(failed.values()))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, help="a trained model (default: train one)")
    parser.add_argument("--seeds", type=int, default=3,
                        help="sample seeds 0..N-1, one held-out-sized draw each (default 3)")
    args = parser.parse_args(argv)
    if not DATA.is_file():
        print(f"{DATA} is absent: nothing to measure")
        return 0

    from cell.cellfile import load_cell
    from cell.scene import build_scene
    from learn.motion_model.generate import sample
    from learn.motion_model.model_file import load_model
    from learn.motion_model.training import train
    from planner.brush_motions.paper_layout import read_paper_motions
    from planner.ordering.replay_plan import ReplayOptions

    motions = read_paper_motions(DATA)
    t0 = time.perf_counter()
    if args.model:
        model = load_model(args.model)
        test = model.record["split"]["test"]
    else:
        result = train(motions, progress=False)
        model, test = result.model, result.test_idx
    print(f"model {'loaded' if args.model else 'trained'} in {time.perf_counter() - t0:.0f} s")
    real = [motions[i] for i in test]
    groups = [("real", f"{len(real)} held-out real", real)]
    for latents, label in (("mixture", "mixture"), ("one_gaussian", "one Gaussian")):
        groups += [(label, f"{len(real)} generated, {label}, seed {seed}",
                    sample(model, len(real), seed, latents=latents))
                   for seed in range(args.seeds)]
    cells = [("default cell, presses clamped to 6 mm", load_cell(None), ReplayOptions(
        max_press=0.006)), ("examples/replay_cell.toml", load_cell(REPO / "examples" /
                                                                    "replay_cell.toml"),
                         ReplayOptions())]
    print(f"{'cell':<40} {'motions':<36} {'every cell':>10} {'placements':>10}  why not")
    for name, cell, options in cells:
        scene = build_scene(cell)
        shares: dict[str, list] = {}
        for sampler, label, group in groups:
            t0 = time.perf_counter()
            every, placements, why = replay_shares(group, cell, scene, options)
            shares.setdefault(sampler, []).append((every, placements))
            print(f"{name:<40} {label:<36} {every:>9.1%} {placements:>10.1%}  {dict(why)} "
                  f"({time.perf_counter() - t0:.0f} s)", flush=True)
        for sampler, runs in shares.items():
            if len(runs) > 1:  # equal-sized draws: the pooled share is their mean
                every, placements = np.mean(runs, axis=0)
                print(f"{name:<40} {f'{sampler}, {len(runs)} seeds pooled':<36} "
                      f"{every:>9.1%} {placements:>10.1%}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
