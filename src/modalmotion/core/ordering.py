"""The order of a lattice's modes: ascending omega^2, ties by multi-index.

Modes are sorted by ascending ``omega^2``; values that agree to a relative
:data:`CLUSTER_RTOL` form one degenerate cluster, ordered inside by the
lexicographic multi-index (``docs/conventions.md``). The lowest ``p`` are
found by a best-first search over the per-axis eigenvalues, without sorting
all ``N``.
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


def _cluster_ids(sorted_values: FloatArray, atol: float = 0.0) -> IntArray:
    """Cluster index of each value of an ascending array (chained tolerance)."""
    if sorted_values.size == 0:
        return np.zeros(0, dtype=np.int64)
    gaps = np.diff(sorted_values) > CLUSTER_RTOL * np.abs(sorted_values[1:]) + atol
    return np.concatenate(([0], np.cumsum(gaps))).astype(np.int64)


def _order(values: FloatArray, flat_index: IntArray) -> IntArray:
    """Permutation that sorts modes by value, clusters, then flat index."""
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


def _search(lattice: Lattice, p: int) -> tuple[IntArray, FloatArray]:
    """Best-first search on per-axis value prefixes, widened until they suffice.

    A mode with index ``k_a`` on axis ``a`` comes after (or ties with) the
    ``k_a`` modes below it on that axis, so the ``q`` returned indices need
    only the first ``q`` values of each axis: the prefixes, not ``N``, set the
    cost.
    """
    length = 2 * p + 16
    while True:
        axis_values = [
            axis_omega2(
                lattice.shape[a],
                closed=lattice.closed[a],
                stiffness=lattice.stiffness[a],
                mass=lattice.mass,
                n_values=length,
            )
            for a in range(lattice.ndim)
        ]
        sizes = tuple(v.size for v in axis_values)
        index, values = _best_first(axis_values, p, sizes)
        short = [a for a in range(lattice.ndim) if sizes[a] < lattice.shape[a]]
        if not any(int(index[:, a].max()) >= sizes[a] - 1 for a in short):
            return index, values
        length *= 4
