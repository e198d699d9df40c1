"""Bidirectional RRT (RRT-Connect) in joint space on the scene's collision checker, with
shortcutting: the last resort of `planner.motion.transfer` (pydrake has no sampling planner).

Distances are sweep bounds (`planner.motion.sweep`: the most any point of the arm or brush moves,
in metres), so the extension step means the same thing at the shoulder and the wrist, and
every edge is checked with `sweep.check_edge`. Each iteration extends one tree by at most
`step` towards a random configuration, then tries to join the other tree to the new node
in one greedy edge (keeping the free part when blocked); the trees swap roles every
iteration. Random shortcuts between points on the path, then a greedy pass that drops
every via point it can, smooth the result.

Samples come from the joint limits, with joint 6 narrowed to within half a turn beyond the
start and goal: its +-400 deg range would otherwise dominate the space and invite wrist
spins that no transfer needs. The search is seeded: the same seed, scene and ends give the
same path, unless `max_time` cuts it short (time depends on the machine).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from cell.contact import NO_CONTACT, Contact
from cell.scene import Scene
from planner.motion.sweep import MAX_STEP, Sweep, check_edge, pair_text, sweep_of


@dataclass(frozen=True)
class RRTOptions:
    seed: int = 0
    max_iterations: int = 3000
    max_time: float = 20.0  # s, search only
    step: float = 0.2  # m of sweep per extension
    shortcut_iterations: int = 30
    max_step: float = MAX_STEP  # edge-check resolution (see planner.motion.sweep)

    def __post_init__(self) -> None:
        if self.max_iterations < 1 or self.shortcut_iterations < 0:
            raise ValueError(f"RRTOptions: max_iterations must be >= 1 and "
                             f"shortcut_iterations >= 0, got {self}")
        if not (self.max_time > 0 and self.step > 0 and self.max_step > 0):
            raise ValueError(f"RRTOptions: max_time, step and max_step must be > 0, got {self}")


@dataclass(frozen=True)
class RRTPath:
    """A collision-free joint path found by `plan_rrt` and its search statistics."""

    waypoints: np.ndarray  # (K, 6), start .. goal, after shortcutting
    raw_waypoints: int  # via points + 2 before shortcutting
    iterations: int
    nodes: tuple[int, int]  # tree sizes (start tree, goal tree)
    search_time: float  # s
    checks: int  # clearance queries, search + shortcuts


class RRTFailure(RuntimeError):
    """No path: the message says how far the search got."""


class _Tree:
    def __init__(self, root: np.ndarray):
        self.q = np.zeros((256, 6))
        self.parent = np.zeros(256, dtype=int)
        self.q[0], self.parent[0], self.n = root, -1, 1

    def add(self, q: np.ndarray, parent: int) -> int:
        if self.n == len(self.q):
            self.q = np.concatenate([self.q, np.zeros_like(self.q)])
            self.parent = np.concatenate([self.parent, np.zeros_like(self.parent)])
        self.q[self.n], self.parent[self.n] = q, parent
        self.n += 1
        return self.n - 1

    def nearest(self, sweep: Sweep, q: np.ndarray) -> int:
        return int(np.argmin(sweep.bound(self.q[:self.n] - q)))

    def path_to_root(self, i: int) -> list[np.ndarray]:
        out = []
        while i >= 0:
            out.append(self.q[i])
            i = self.parent[i]
        return out


def sample_box(scene: Scene, q_start: np.ndarray,
               q_goal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Joint limits, joint 6 narrowed to half a turn beyond the start and goal."""
    arm = scene.cell.arm
    lower, upper = arm.lower.copy(), arm.upper.copy()
    lower[5] = max(lower[5], min(q_start[5], q_goal[5]) - np.pi)
    upper[5] = min(upper[5], max(q_start[5], q_goal[5]) + np.pi)
    return lower, upper


def plan_rrt(scene: Scene, q_start: np.ndarray, q_goal: np.ndarray,
             contact: Contact = NO_CONTACT,
             options: RRTOptions = RRTOptions()) -> RRTPath:
    """A collision-free joint path q_start -> q_goal under `contact`, or RRTFailure."""
    sweep = sweep_of(scene)
    q_start, q_goal = np.asarray(q_start, float), np.asarray(q_goal, float)
    for name, q in (("start", q_start), ("goal", q_goal)):
        hits = scene.colliding_pairs(q, contact)
        if hits:
            raise RRTFailure(f"RRT: the {name} configuration collides: {pair_text(hits)}")
    rng = np.random.default_rng(options.seed)
    lower, upper = sample_box(scene, q_start, q_goal)
    trees = [_Tree(q_start), _Tree(q_goal)]
    checks, gap, t0 = 0, float(sweep.bound(q_goal - q_start)), time.perf_counter()

    def edge(a, b):
        nonlocal checks
        e = check_edge(scene, sweep, a, b, contact, options.max_step)
        checks += e.checks
        return e

    done = 0
    for iteration in range(1, options.max_iterations + 1):
        if time.perf_counter() - t0 > options.max_time:
            break
        done = iteration
        grow, other = trees[(iteration + 1) % 2], trees[iteration % 2]
        q_rand = rng.uniform(lower, upper)
        i = grow.nearest(sweep, q_rand)
        d = float(sweep.bound(q_rand - grow.q[i]))
        q_new = q_rand if d <= options.step else grow.q[i] + options.step / d * (q_rand - grow.q[i])
        if not edge(grow.q[i], q_new).free:
            continue
        new = grow.add(q_new, i)
        j = other.nearest(sweep, q_new)
        gap = min(gap, float(sweep.bound(q_new - other.q[j])))
        join = edge(other.q[j], q_new)
        if join.free:
            halves = [grow.path_to_root(new), other.path_to_root(j)]
            if grow is trees[1]:
                halves.reverse()
            raw = np.array(halves[0][::-1] + halves[1])
            search_time = time.perf_counter() - t0
            path, more = shortcut(scene, sweep, raw, rng, options, contact)
            return RRTPath(path, len(raw), iteration, (trees[0].n, trees[1].n), search_time,
                           checks + more)
        if join.reached > 0.0:
            other.add(other.q[j] + join.reached * (q_new - other.q[j]), j)
    elapsed = time.perf_counter() - t0
    raise RRTFailure(
        f"RRT: no path after {done} iterations in {elapsed:.1f} s (limits "
        f"{options.max_iterations} iterations, {options.max_time:g} s); trees of "
        f"{trees[0].n} and {trees[1].n} nodes came within {gap * 1e3:.0f} mm of sweep")


def shortcut(scene: Scene, sweep: Sweep, path: np.ndarray, rng: np.random.Generator,
             options: RRTOptions, contact: Contact = NO_CONTACT) -> tuple[np.ndarray, int]:
    """Random shortcuts between points on the path, then drop every via point that can
    go; returns the path and the clearance queries spent."""
    path, checks = np.array(path, dtype=float), 0
    for _ in range(options.shortcut_iterations):
        if len(path) < 3:
            break
        length = np.concatenate([[0.0], np.cumsum(sweep.bound(np.diff(path, axis=0)))])
        a, b = np.sort(rng.uniform(0.0, length[-1], 2))
        ia, ib = (int(np.clip(np.searchsorted(length, x, side="right") - 1, 0, len(path) - 2))
                  for x in (a, b))
        if ia == ib:
            continue
        pa, pb = (path[k] + (x - length[k]) / max(length[k + 1] - length[k], 1e-300)
                  * (path[k + 1] - path[k]) for k, x in ((ia, a), (ib, b)))
        e = check_edge(scene, sweep, pa, pb, contact, options.max_step)
        checks += e.checks
        if e.free:
            path = np.concatenate([path[:ia + 1], [pa, pb], path[ib + 1:]])
    keep, i = [path[0]], 0
    while i < len(path) - 1:
        for j in range(len(path) - 1, i, -1):
            if j == i + 1:
                break
            e = check_edge(scene, sweep, path[i], path[j], contact, options.max_step)
            checks += e.checks
            if e.free:
                break
        keep.append(path[j])
        i = j
    return np.array(keep), checks
