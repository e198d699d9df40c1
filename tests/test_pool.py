"""MotionPool.map: this process and a spawned worker share the items, the results come back
in input order, and a failure is the first failing item's, as in one process."""

from __future__ import annotations

import os
import time

import pytest

from cell.cellfile import load_cell
from cell.scene import build_scene
from planner.motion import pool as mp


def _square(state, x):
    if x == 3:  # in the first chunk, which goes to the worker: fails late
        time.sleep(0.3)
    if x in (3, 30, 37, 80, 150):
        raise ValueError(f"item {x} fails")
    return x * x, os.getpid()


@pytest.fixture(scope="module")
def pool():
    if mp.usable_cores() < 2:
        pytest.skip("one usable core: no workers")
    cell = load_cell(None)
    with mp.MotionPool(cell, build_scene(cell), None, 2, 10_000) as started:
        yield started


def test_both_processes_take_items_and_the_results_keep_their_order(pool):
    good = [x for x in range(200) if x not in (3, 30, 37, 80, 150)]
    out = pool.map(_square, [(x,) for x in good], "", False)
    assert [v for v, _ in out] == [x * x for x in good]
    assert len({pid for _, pid in out}) == 2 and os.getpid() in {pid for _, pid in out}


def test_the_first_failing_item_is_raised(pool):
    with pytest.raises(ValueError, match="item 3 fails"):  # after this process met item 30
        pool.map(_square, [(x,) for x in range(200)], "", False)
    with pytest.raises(ValueError, match="item 37 fails"):
        pool.map(_square, [(x,) for x in range(31, 200)], "", False)
    out = pool.map(_square, [(x,) for x in range(31, 36)], "", False)  # the pool still works
    assert [v for v, _ in out] == [x * x for x in range(31, 36)]
