"""MotionPool.map: this process and a spawned worker share the items, the results come back
in input order, and a failure is the first failing item's, as in one process. `share`: a
helper takes parts from the front, this process from the back once its own work is done."""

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


def _part(state, k, seconds):
    time.sleep(seconds)
    return k, os.getpid()


def _wait(state, seconds):
    time.sleep(seconds)


def _shared(submit, first, parts=10, seconds=0.02):
    done = []
    head, out = mp.share(submit, _part, {}, [(k, seconds) for k in range(parts)], first,
                         done.append)
    assert [k for k, _ in out] == list(range(parts)) and sorted(done) == list(range(parts))
    return head, [pid == os.getpid() for _, pid in out]


def test_share_leaves_the_parts_to_the_helper_while_this_process_is_busy(pool):
    pool.submit(_wait, 0.0).result()  # started
    head, here = _shared(pool.submit, lambda: time.sleep(1.5) or "first")
    assert head == "first" and not any(here)


def test_share_takes_the_parts_the_helper_has_not_started_from_the_back(pool):
    busy = pool.submit(_wait, 1.5)  # the helper cannot start a part for 1.5 s
    _, here = _shared(pool.submit, lambda: None)
    busy.result()
    k = here.index(True)
    assert not here[0] and all(here[k:]) and k <= 2  # a suffix: all but the queued one(s)


def test_share_without_a_helper_does_every_part_here():
    head, here = _shared(None, lambda: 7, parts=4, seconds=0.0)
    assert head == 7 and all(here)
