"""Transfers: planning + validation time, and the edge check against two baselines.

Direct transfers between random brush poses over the canvas (at the approach height, where
stroke-to-stroke moves run, and at the travel height), in the default cell: `plan_transfer`
time per move and clearance queries per move, next to validating the same straight edges

* by fixed sampling every MAX_STEP (3 mm) of sweep with boolean checks (scene.free_mask),
  the plain "dense check" with the same guarantee, and
* by Drake's CheckEdgeCollisionFree (scene.edge_free, every 0.005 rad of joint motion),

with the verdicts compared. Then the fallbacks in cells with a wall between canvas and
cups: a low wall (lift-over) and a tall one (RRT, over several seeds).

    python benchmarks/bench_transfer.py [--moves 100] [--seeds 5]

Timings are wall-clock and process CPU time; on a shared machine trust the ratios.
"""

from __future__ import annotations

import argparse
import dataclasses
import time

import numpy as np
from tqdm import tqdm

from cell import kinematics as kin
from cell.cellfile import default_cell
from cell.layout import ObstacleSpec
from cell.frames import tool_down
from cell.scene import build_scene
from planner.motion.rrt import RRTOptions
from planner.motion.sweep import MAX_STEP, sweep_of
from planner.motion.transfer import plan_transfer

CELL = default_cell()


def config(p_B, yaw=0.0, R_BS=np.eye(3)) -> np.ndarray:
    X = tool_down(p_B, yaw, np.asarray(R_BS, float))
    q, index = kin.nearest_solution(kin.solve_ik_tcp(CELL.arm, X, CELL.tool.X_FT), np.zeros(6))
    assert index[0] >= 0, f"no IK at {p_B}"
    return q[0]


def over_canvas(rng, height: float) -> np.ndarray:
    c = CELL.canvas
    u, v = rng.uniform(0.02, [c.width - 0.02, c.height - 0.02])
    return config(c.X_BC[:3, :3] @ [u, v, height] + c.X_BC[:3, 3], rng.uniform(0, np.pi),
                  c.X_BC[:3, :3])


def wall(name: str, lo, hi) -> ObstacleSpec:
    X = np.eye(4)
    X[:3, 3] = (np.asarray(lo) + hi) / 2
    return ObstacleSpec(name=name, shape="box", X_BO=X, size=np.subtract(hi, lo))


def timed(fn):
    w, c = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - w, time.process_time() - c


def direct(scene, moves: int, height: float, seed: int) -> None:
    rng = np.random.default_rng(seed)
    pairs = [(over_canvas(rng, height), over_canvas(rng, height)) for _ in range(moves)]
    sweep = sweep_of(scene)
    plan_transfer(scene, *pairs[0])  # warm-up
    rows = {"plan_transfer (advancement)": [], "fixed 3 mm sweep, boolean": [],
            "Drake CheckEdgeCollisionFree": []}
    verdicts = {k: [] for k in rows}
    queries, fixed_checks = [], []
    for a, b in tqdm(pairs, desc=f"direct at {height * 1e3:.0f} mm", leave=False):
        tr, w, c = timed(lambda: plan_transfer(scene, a, b))
        rows["plan_transfer (advancement)"].append((w, c))
        verdicts["plan_transfer (advancement)"].append(tr.method == "direct")
        queries.append(tr.checks)
        Q = sweep.samples(a, b, MAX_STEP)
        free, w, c = timed(lambda: bool(scene.free_mask(Q).all()))
        rows["fixed 3 mm sweep, boolean"].append((w, c))
        verdicts["fixed 3 mm sweep, boolean"].append(free)
        fixed_checks.append(len(Q))
        free, w, c = timed(lambda: scene.edge_free(a, b))
        rows["Drake CheckEdgeCollisionFree"].append((w, c))
        verdicts["Drake CheckEdgeCollisionFree"].append(free)
    print(f"\n{moves} direct transfers over the canvas at {height * 1e3:.0f} mm "
          f"(mean queries: advancement {np.mean(queries):.1f}, fixed {np.mean(fixed_checks):.0f})")
    print(f"  {'method':32s} {'wall median':>12s} {'wall p90':>10s} {'cpu mean':>10s} {'free':>6s}")
    for name, values in rows.items():
        wall_s, cpu_s = np.array(values).T
        print(f"  {name:32s} {np.median(wall_s) * 1e3:10.2f} ms "
              f"{np.percentile(wall_s, 90) * 1e3:7.2f} ms {cpu_s.mean() * 1e3:7.2f} ms "
              f"{sum(verdicts[name]):4d}/{moves}")
    print("  (plan_transfer includes Ruckig timing and the 250 Hz trajectory validation;"
          " the baselines only check the edge)")


def fallbacks(seeds: int) -> None:
    c, cup = CELL.canvas, CELL.paint_cups[0]
    q0 = config(c.X_BC[:3, :3] @ [0.2, 0.05, 0.04] + c.X_BC[:3, 3], 0.0, c.X_BC[:3, :3])
    q1 = config(cup.p_BO + [0.0, 0.0, cup.wall + cup.depth + 0.02])
    print("\nfallbacks: brush over the canvas -> over cup grey10, a wall between them")
    for name, obstacle in (("low wall (0.25 m)", wall("low", [0.25, 0.19, 0], [0.5, 0.21, 0.25])),
                           ("tall wall (0.8 m)", wall("tall", [0.3, 0.19, 0], [0.7, 0.21, 0.8]))):
        scene = build_scene(dataclasses.replace(CELL, obstacles=CELL.obstacles + (obstacle,)))
        for seed in tqdm(range(seeds if "tall" in name else 1), desc=name, leave=False):
            tr, w, cpu = timed(lambda: plan_transfer(scene, q0, q1, rrt=RRTOptions(seed=seed)))
            print(f"  {name:18s} seed {seed}: {tr.method:9s} planned in {w:6.2f} s "
                  f"(cpu {cpu:5.2f} s), {tr.checks:5d} queries, {len(tr.waypoints)} waypoints, "
                  f"motion {tr.duration:.2f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--moves", type=int, default=100)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    scene = build_scene(CELL)
    for height in (CELL.motion.approach_height, CELL.motion.travel_height):
        direct(scene, args.moves, height, args.seed)
    fallbacks(args.seeds)


if __name__ == "__main__":
    main()
