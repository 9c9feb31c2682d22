"""The order of a lattice's modes: ascending omega^2, ties by multi-index.

Modes are sorted by ascending ``omega^2``; values that agree to a relative
:data:`CLUSTER_RTOL` form one degenerate cluster, ordered inside by the
lexicographic multi-index (``docs/conventions.md``). The lowest ``p`` are
found over prefixes of the per-axis eigenvalues, without sorting all ``N``:
by a best-first heap up to :data:`HEAP_MODES` modes, by a vectorised
threshold search beyond.
"""

from __future__ import annotations

import heapq
from typing import TYPE_CHECKING

import numpy as np

from modalmotion._typing import FloatArray, IntArray
from modalmotion.core._chain import axis_omega2

if TYPE_CHECKING:
    from modalmotion.core.lattice import Lattice

__all__ = ["CLUSTER_RTOL", "cluster_sizes", "mode_order"]

#: Relative tolerance under which two squared frequencies form one degenerate cluster.
CLUSTER_RTOL = 1e-12

HEAP_MODES = 256
"""Modes up to which the best-first heap is faster than the threshold search.

Measured side by side (``benchmarks/bench_modes.py``): at 50 modes the heap
takes 0.24-0.33 ms against 1.3-1.6 ms (the bisection's few dozen numpy
calls), at 1000 modes 4.0-4.3 ms against 2.1-2.7 ms."""


def _cluster_ids(sorted_values: FloatArray, atol: float = 0.0) -> IntArray:
    """Cluster index of each value of an ascending array (chained tolerance)."""
    if sorted_values.size == 0:
        return np.zeros(0, dtype=np.int64)
    gaps = np.diff(sorted_values) > CLUSTER_RTOL * np.abs(sorted_values[1:]) + atol
    return np.concatenate(([0], np.cumsum(gaps))).astype(np.int64)


def _order(values: FloatArray, flat_index: IntArray) -> IntArray:
    """Permutation that sorts modes by value, clusters, then flat index."""
    if values.size > 1 and np.all(values[1:] >= values[:-1]):
        # already by value (the search's output): only clusters of two or more
        # are put in flat-index order
        ids = _cluster_ids(values)
        shared = np.flatnonzero(np.bincount(ids)[ids] > 1)
        order = np.arange(values.size, dtype=np.int64)
        order[shared] = shared[np.lexsort((flat_index[shared], ids[shared]))]
        return order
    by_value = np.lexsort((flat_index, values))
    cluster = np.empty_like(by_value)
    cluster[by_value] = _cluster_ids(values[by_value])
    return np.asarray(np.lexsort((flat_index, cluster)), dtype=np.int64)


def cluster_sizes(sorted_values: FloatArray, *, atol: float = 0.0) -> IntArray:
    """Size of the degenerate cluster of each value of an ascending array.

    Values closer than ``CLUSTER_RTOL * |value| + atol`` to their neighbour
    are chained into one cluster.

    Examples
    --------
    >>> cluster_sizes(np.array([0.0, 1.0, 1.0 + 1e-15, 2.0])).tolist()
    [1, 2, 2, 1]
    """
    ids = _cluster_ids(np.asarray(sorted_values, dtype=np.float64), atol)
    counts = np.bincount(ids)
    return np.asarray(counts[ids], dtype=np.int64)


def mode_order(lattice: Lattice) -> tuple[IntArray, FloatArray]:
    """Order of all ``N`` modes of a lattice (enumerates them: cost ``O(N log N)``).

    Returns
    -------
    flat_index : ndarray of int64, shape (N,)
        C-order positions in the coefficient layout, ascending ``omega^2``
        with the tie rule of the module notes.
    omega2 : ndarray of float64, shape (N,)
        The squared angular frequencies in that order.
    """
    values = lattice.omega2_grid().ravel()
    order = _order(values, np.arange(values.size, dtype=np.int64))
    return order, values[order]


def _best_first(
    axis_values: list[FloatArray], n_modes: int, shape: tuple[int, ...]
) -> tuple[IntArray, FloatArray]:
    """Smallest sums over a multi-index grid, completing the last cluster.

    Each per-axis sequence is non-decreasing, so a best-first search from the
    all-zero index visits sums in ascending order. Every multi-index has one
    parent (decrement its last non-zero axis), so no index is pushed twice.
    The cost is ``O(q d log q)`` for ``q`` returned indices, independent of N.
    """
    d = len(axis_values)
    values = [v.tolist() for v in axis_values]  # Python floats: fast scalar access
    heap: list[tuple[float, tuple[int, ...], int]] = [
        (sum(v[0] for v in values), (0,) * d, 0)
    ]
    found_index: list[tuple[int, ...]] = []
    found_value: list[float] = []
    push, pop = heapq.heappush, heapq.heappop
    while heap:
        value, index, first_axis = heap[0]
        if len(found_value) >= n_modes and value - found_value[-1] > CLUSTER_RTOL * abs(
            value
        ):
            break
        pop(heap)
        found_index.append(index)
        found_value.append(value)
        for a in range(first_axis, d):
            k = index[a]
            if k + 1 < shape[a]:
                step = values[a][k + 1] - values[a][k]
                push(heap, (value + step, (*index[:a], k + 1, *index[a + 1 :]), a))
    # Re-sum each candidate from scratch so the value does not depend on the path.
    idx = np.array(found_index, dtype=np.int64).reshape(-1, d)
    vals = np.zeros(len(idx))
    for a in range(d):
        vals = vals + axis_values[a][idx[:, a]]
    return idx, vals


def _reserved(axis_values: list[FloatArray]) -> FloatArray:
    """For each axis, the sum of the later axes' first values (a completion's least)."""
    rest = np.cumsum([v[0] for v in axis_values][::-1])[::-1]
    return np.append(rest[1:], 0.0)


def _expand(
    partial: FloatArray, counts: IntArray, values: FloatArray
) -> tuple[FloatArray, IntArray, IntArray]:
    """Each partial sum followed by the first ``counts`` values of the next axis.

    Returns the new partial sums, the index of the value each took on that
    axis, and the position of the partial sum it extends (empty ``counts``
    drop theirs).
    """
    parent = np.repeat(np.arange(partial.size), counts)
    starts = np.cumsum(counts) - counts
    k = np.arange(parent.size, dtype=np.int64) - starts[parent]
    return partial[parent] + values[k], k, parent


def _count_below(axis_values: list[FloatArray], limit: float, cap: int) -> int:
    """Number of multi-indices whose sum is at most ``limit``, or ``cap + 1`` if more.

    The axes are taken in the given order; every partial multi-index kept on
    the way has at least one completion under ``limit`` (the later axes'
    first values are reserved for them), so the work never exceeds the
    count: it stops as soon as the partial indices alone pass ``cap``.
    """
    rest = _reserved(axis_values)
    partial = np.zeros(1)
    for a, v in enumerate(axis_values):
        counts = np.searchsorted(v, limit - rest[a] - partial, side="right")
        total = int(counts.sum())
        if a == len(axis_values) - 1 or total > cap:
            return min(total, cap + 1)
        partial = _expand(partial, counts, v)[0]
    raise AssertionError("unreachable")  # pragma: no cover


def _indices_below(axis_values: list[FloatArray], limit: float) -> IntArray:
    """Every multi-index whose sum (in the given axis order) is at most ``limit``."""
    rest = _reserved(axis_values)
    partial = np.zeros(1)
    index = np.zeros((1, 0), dtype=np.int64)
    for a, v in enumerate(axis_values):
        counts = np.searchsorted(v, limit - rest[a] - partial, side="right")
        partial, k, parent = _expand(partial, counts, v)
        index = np.column_stack((index[parent], k))
    return index


def _lowest_sums(
    axis_values: list[FloatArray], n_modes: int, whole: list[bool]
) -> tuple[IntArray, FloatArray] | list[int]:
    """The ``n_modes`` smallest sums of a multi-index grid, and the last cluster's rest.

    Each per-axis sequence is non-decreasing, a prefix of an axis's values
    (``whole[a]`` when it is the entire axis). A bisection on the threshold
    finds one under which between ``n_modes`` and about an eighth more sums
    lie (counted by :func:`_count_below`, vectorised over all but the last
    axis); they are enumerated, summed from scratch in axis order (so the
    value does not depend on the path) and cut after the cluster of the
    ``n_modes``-th. The cost is ``O(q d log q)`` for ``q`` returned indices,
    independent of the grid's size.

    Returns ``(index (q, d), values (q,))``, or the axes whose prefix is too
    short: its grid holds fewer than ``n_modes`` indices, or its last value
    lies under the threshold (the axis may hold more sums under it).
    """
    d = len(axis_values)
    partial = [a for a in range(d) if not whole[a]]
    if int(np.prod([float(v.size) for v in axis_values])) < n_modes:
        return partial
    eps = 8 * d * float(np.finfo(float).eps)  # a sum of d values' rounding, relative
    low = float(sum(v[0] for v in axis_values))
    top = float(sum(v[-1] for v in axis_values))  # every sum of the grid is under it
    # the axes with the fewest values in reach first: all but the last are expanded
    order = np.argsort(
        [np.searchsorted(v, top - low + v[0], side="right") for v in axis_values],
        kind="stable",
    )
    ordered = [axis_values[a] for a in order]
    cap = n_modes + max(64, n_modes // 8)
    # the first n_modes values of one axis, the others at their first: n_modes
    # sums under their largest (the tightest such bound, when an axis has them)
    bounds = [v[n_modes - 1] - v[0] for v in axis_values if v.size >= n_modes]
    lo, hi = low, (low + min(bounds) if bounds else top) * (1.0 + eps)
    if _count_below(ordered, lo, cap) >= n_modes:
        hi = lo
    # bisection: the count under hi stays >= n_modes, under lo below it
    while hi - lo > eps * abs(hi):
        mid = 0.5 * (lo + hi)
        count = _count_below(ordered, mid, cap)
        if count < n_modes:
            lo = mid
            continue
        hi = mid
        if count <= cap:
            break
    steps = [v[v > v[0]][0] - v[0] for v in axis_values if v[-1] > v[0]]
    while True:
        limit = hi * (1 + 4 * CLUSTER_RTOL) + eps * abs(hi)
        reach = limit * (1 + eps) - low
        short = [a for a in partial if axis_values[a][-1] - axis_values[a][0] <= reach]
        if short:
            return short
        index = _indices_below(ordered, limit * (1 + eps))[:, np.argsort(order)]
        values = np.zeros(len(index))
        for a in range(d):
            values = values + axis_values[a][index[:, a]]
        by_value = np.argsort(values, kind="stable")
        index, values = index[by_value], values[by_value]
        ids = _cluster_ids(values)
        stop = int(np.searchsorted(ids, ids[n_modes - 1], side="right"))
        last = float(values[stop - 1])
        inside = last * (1 + 2 * CLUSTER_RTOL) + eps * abs(last) < limit
        if inside or not steps or limit >= top:
            return index[:stop], values[:stop]
        # the last cluster runs to the threshold: take a wider one
        hi = limit + max(limit - low, 1e-9 * abs(limit), min(steps))


def _axis_values(lattice: Lattice, lengths: list[int]) -> list[FloatArray]:
    """The first ``lengths[a]`` eigenvalues of each axis of ``lattice``."""
    return [
        axis_omega2(
            lattice.shape[a],
            closed=lattice.closed[a],
            stiffness=lattice.stiffness[a],
            mass=lattice.mass,
            n_values=lengths[a],
        )
        for a in range(lattice.ndim)
    ]


def _heap_search(lattice: Lattice, p: int) -> tuple[IntArray, FloatArray]:
    """:func:`_best_first` on prefixes of ``2 p + 16`` values, widened if reached."""
    length = 2 * p + 16
    while True:
        axis_values = _axis_values(lattice, [length] * lattice.ndim)
        sizes = tuple(v.size for v in axis_values)
        index, values = _best_first(axis_values, p, sizes)
        short = [a for a in range(lattice.ndim) if sizes[a] < lattice.shape[a]]
        if not any(int(index[:, a].max()) >= sizes[a] - 1 for a in short):
            return index, values
        length *= 4


def _search(
    lattice: Lattice, p: int, *, start: int = 256, heap: int = HEAP_MODES
) -> tuple[IntArray, FloatArray]:
    """The ``p`` lowest modes (and the rest of the last cluster) on per-axis prefixes.

    A mode with index ``k_a`` on axis ``a`` comes after (or ties with) the
    ``k_a`` modes below it on that axis, so only short prefixes of each
    axis's values take part. Up to ``heap`` modes, the best-first heap
    (:func:`_best_first`, on prefixes of ``2 p + 16`` values); beyond, the
    threshold search (:func:`_lowest_sums`), whose prefixes start at
    ``start`` values (at most the axis) and are widened fourfold until they
    hold every value that a sum under the threshold could use (checked
    before any sum is enumerated). The prefixes, not ``N``, set the cost.
    """
    if p <= heap:
        return _heap_search(lattice, p)
    lengths = [min(n, start) for n in lattice.shape]
    while True:
        axis_values = _axis_values(lattice, lengths)
        found = _lowest_sums(
            axis_values,
            p,
            [lengths[a] == lattice.shape[a] for a in range(lattice.ndim)],
        )
        if isinstance(found, tuple):
            return found
        for a in found:
            lengths[a] = min(lattice.shape[a], 4 * lengths[a])
