"""Worker processes for the motion stage, the dense check and the verifier's edge checks:
the same work, spread over the machine's cores.

Timing a path (TOPP-RA) and planning a transfer (collision checks) are pure functions of
their inputs, independent of each other, and spend their time in Python and in Drake calls
that hold the interpreter, so threads do not help but processes do. Each spawned worker
builds its own Drake scene from the cell once (Drake's systems do not pickle); it and this
process take the work in chunks, and results come back in input order, so a program
planned with any number of workers is the same program (`tests/test_motion.py` compares
them).

Workers start with `spawn` (a clean interpreter: forking a process that holds Drake's
threads is not safe) and build their scene before the first result (0.6 s for two of them,
measured when this process did not yet take a share), so small jobs run in this process
(`MIN_ITEMS_PER_WORKER`).

While the pool runs, Python's cyclic garbage collector is paused: the pool's helper
threads may otherwise be the ones to collect an unreachable Drake object, and Drake aborts
the process when that happens off the thread that made it (seen in the test suite). It
collects, here, before and after.
"""

from __future__ import annotations

import contextlib
import gc
import os
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from multiprocessing import get_context
from typing import Callable, Iterator, Sequence

MIN_ITEMS_PER_WORKER = 100  # fewer than this per worker: run in this process
MAX_WORKERS = 8

_worker_state: dict = {}  # in a worker process: what `_start_worker` built


def usable_cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def default_workers() -> int:
    """The cores this process may use that other work is not already using (by the
    1-minute load average, scaled to this process's share of the machine), 1 to
    MAX_WORKERS: on a machine that is half busy, two workers were slower than one."""
    cores = usable_cores()
    try:
        load = os.getloadavg()[0] * cores / max(os.cpu_count() or cores, cores)
    except (AttributeError, OSError):  # no load average on this system
        load = 0.0
    return max(1, min(cores - int(round(load)), MAX_WORKERS))


@contextlib.contextmanager
def spawned_workers(workers: int, initializer: Callable | None = None,
                    initargs: tuple = ()) -> Iterator[ProcessPoolExecutor]:
    """`workers` spawned processes, with the cyclic collector paused while they run (see the
    module notes); they are shut down, unfinished work cancelled, on leaving."""
    gc_was_enabled, executor = gc.isenabled(), None
    gc.collect()
    gc.disable()
    try:
        executor = ProcessPoolExecutor(workers, mp_context=get_context("spawn"),
                                       initializer=initializer, initargs=initargs)
        yield executor
    finally:
        if executor is not None:
            executor.shutdown(cancel_futures=True)
        if gc_was_enabled:
            gc.enable()
        gc.collect()


@contextlib.contextmanager
def scene_helper(cell, wanted: bool = True) -> Iterator[Callable | None]:
    """`submit(fn, *args)`: fn(state, *args) in one spawned process with its own scene of
    the cell (`state` as in `MotionPool`), a future back; for work split with this
    process. Started at once, so it builds its scene while this process works; None where
    not wanted or with one usable core."""
    if not wanted or usable_cores() < 2:
        yield None
        return
    with spawned_workers(1, _start_worker, (cell, None)) as executor:
        executor.submit(_call, (_ready, ()))  # the process starts at its first job
        yield lambda fn, *args: executor.submit(_call, (fn, args))


def share(submit: Callable | None, fn: Callable, state: dict, parts: Sequence[tuple],
          first: Callable[[], object] = lambda: None,
          on_done: Callable[[int], None] = lambda k: None) -> tuple[object, list]:
    """(first(), [fn(state, *part) for part in parts]) with a helper (`submit`: a
    `scene_helper`'s or `MotionPool.submit`; None: all here). Every part is offered to the
    helper at once, which takes them from the front; this process runs `first` and then
    takes parts from the back, each one the helper has not yet queued (its future still
    cancellable; an executor queues one part ahead of each worker), so however uneven the
    parts or `first`'s share, this process waits at most for the parts the helper had in
    hand. Each part is done whole in one process or the other, so a part's result does not
    depend on who did it. `on_done(k)` in this thread as part k's result is in (for a
    progress bar). Where anything raises, the parts not started are cancelled."""
    if submit is None:
        head = first()
        return head, [_done(fn(state, *part), on_done, k) for k, part in enumerate(parts)]
    futures = [submit(fn, *part) for part in parts]
    try:
        head, results = first(), [None] * len(parts)
        left = len(parts)
        while left and futures[left - 1].cancel():
            left -= 1
            results[left] = _done(fn(state, *parts[left]), on_done, left)
        for k in range(left):
            results[k] = _done(futures[k].result(), on_done, k)
    finally:
        for future in futures:
            future.cancel()
    return head, results


def _done(result, on_done: Callable[[int], None], k: int):
    on_done(k)
    return result


def _ready(state) -> None:
    """A job that does nothing (see `scene_helper`)."""


def _start_worker(cell, transfer) -> None:
    from cell.scene import build_scene

    _worker_state.update(cell=cell, scene=build_scene(cell), transfer=transfer)


def done_future(result) -> Future:
    """A finished future holding `result` (what work submitted where it runs at once gives)."""
    done = Future()
    done.set_result(result)
    return done


def _call(job):
    fn, args = job
    return fn(_worker_state, *args)


def pool_size(workers: int, expected_items: int) -> int:
    """The workers a MotionPool starts for `expected_items` items: at most `workers`, and
    one (this process) where there are too few items to pay for more."""
    return max(1, min(workers, expected_items // MIN_ITEMS_PER_WORKER))


class MotionPool:
    """Maps a function `fn(state, *args)` over argument tuples in `workers` processes: this
    one and workers - 1 spawned ones (`state` is {'cell', 'scene', 'transfer'}). This
    process takes its share of every map (a chunk at a time, between feeding the others),
    so no process sits waiting, one fewer is started, and its share needs no pickling. Use
    as a context manager. A job opens one for all its stages (motion, the verifier's or the
    dense check's share), so its workers start once, early, and not again for each stage."""

    def __init__(self, cell, scene, transfer, workers: int, expected_items: int):
        self.local = {"cell": cell, "scene": scene, "transfer": transfer}
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        self.workers = pool_size(workers, expected_items)
        self._stack, self._executor = contextlib.ExitStack(), None
        if self.workers > 1:
            self._executor = self._stack.enter_context(
                spawned_workers(self.workers - 1, _start_worker, (cell, transfer)))
            for _ in range(self.workers - 1):  # start them now: they build their scenes
                self._executor.submit(_call, (_ready, ()))

    def __enter__(self) -> "MotionPool":
        return self

    def __exit__(self, *exc) -> None:
        self._stack.close()

    def submit(self, fn: Callable, *args) -> Future:
        """fn(state, *args) in a spawned worker (here, at once, without one), a future back."""
        if self._executor is None:
            return done_future(fn(self.local, *args))
        return self._executor.submit(_call, (fn, args))

    def map(self, fn: Callable, items: Sequence[tuple], desc: str, progress: bool,
            unit: str = "op", most: int = 32) -> list:
        """[fn(state, *item) for item in items], with a progress bar. The items go out in
        chunks of at most `most` (fewer where that leaves under 8 a worker), in order; where
        one raises, no chunk after it starts, and the first failing item's error is raised
        (as in one process)."""
        from tqdm import tqdm

        size = max(1, min(most, len(items) // (8 * self.workers)))
        chunks = [items[i:i + size] for i in range(0, len(items), size)]
        results: list = [None] * len(chunks)
        pending: dict[Future, int] = {}
        failed = False
        with tqdm(total=len(items), desc=desc, unit=unit, disable=not progress) as bar:
            k = 0
            while k < len(chunks) or pending:
                while self._executor is not None and not failed and k < len(chunks) and \
                        len(pending) < 2 * (self.workers - 1):
                    pending[self._executor.submit(_call_chunk, (fn, chunks[k]))] = k
                    k += 1
                if k < len(chunks) and not failed:  # this process's share: the next chunk
                    results[k] = _chunk_results(self.local, fn, chunks[k])
                    failed |= isinstance(results[k], _Failure)
                    bar.update(len(chunks[k]))
                    k += 1
                elif pending:
                    wait(pending, return_when=FIRST_COMPLETED)
                else:
                    break
                for future in [f for f in pending if f.done()]:
                    j = pending.pop(future)
                    results[j] = future.result()
                    failed |= isinstance(results[j], _Failure)
                    bar.update(len(chunks[j]))
        out = []
        for part in results:
            if isinstance(part, _Failure):
                raise part.error
            out += part
        return out


class _Failure:
    """A chunk whose item raised: the error, kept until the chunks before it are in."""

    def __init__(self, error: BaseException):
        self.error = error


def _chunk_results(state: dict, fn: Callable, chunk: Sequence[tuple]):
    """[fn(state, *item) for item in chunk], or the _Failure of the first item that raises."""
    try:
        return [fn(state, *item) for item in chunk]
    except Exception as exc:  # raised by `map`, in order
        return _Failure(exc)


def _call_chunk(job):
    fn, chunk = job
    return _chunk_results(_worker_state, fn, chunk)
