"""Shared timing harness: median of repeats, peak traced memory, time-outs.

Baselines that may run for minutes run in a child process that is killed after
a time limit, so one slow solver cannot stall the table.
"""

from __future__ import annotations

import gc
import multiprocessing as mp
import statistics
import time
import tracemalloc
from collections.abc import Callable
from typing import Any


def format_ratio(base: float | str | None, ours: float, suffix: str = "") -> str:
    """``base / ours`` as text; ``None`` is a baseline stopped after its time limit."""
    if base is None:
        return ">180 s"
    if isinstance(base, str):
        return base
    return f"{base / ours:.1f}{suffix}"


def measure(
    fn: Callable[[], Any], *, repeats: int = 7, budget_s: float = 20.0
) -> tuple[float, float, int]:
    """Median wall time (s), peak traced memory (MiB) and repeats actually run.

    Stops repeating once ``budget_s`` has been spent (at least one run).
    Peak memory comes from one extra run under tracemalloc (numpy and scipy
    allocations are traced; LAPACK/ARPACK workspaces from C may not be).
    """
    times = []
    spent = 0.0
    for _ in range(repeats):
        gc.collect()
        t0 = time.perf_counter()
        fn()
        dt = time.perf_counter() - t0
        times.append(dt)
        spent += dt
        if spent > budget_s:
            break
    gc.collect()
    tracemalloc.start()
    fn()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return statistics.median(times), peak / 2**20, len(times)


def _child(
    queue: Any, factory: Callable[[], Callable[[], Any]], repeats: int, budget: float
) -> None:
    fn = factory()
    queue.put(measure(fn, repeats=repeats, budget_s=budget))


def measure_with_timeout(
    factory: Callable[[], Callable[[], Any]],
    *,
    timeout_s: float,
    repeats: int = 3,
    budget_s: float = 20.0,
) -> tuple[float, float, int] | None:
    """Like :func:`measure` in a child process; None if it ran past ``timeout_s``.

    ``factory`` (picklable) builds the inputs in the child and returns the
    function to time, so input set-up is not timed.
    """
    ctx = mp.get_context("fork")
    queue = ctx.Queue()
    proc = ctx.Process(target=_child, args=(queue, factory, repeats, budget_s))
    proc.start()
    proc.join(timeout_s)
    if proc.is_alive():
        proc.kill()
        proc.join()
        return None
    if proc.exitcode != 0 or queue.empty():
        return None
    return queue.get()
