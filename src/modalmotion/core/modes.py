r"""Analytic vibration modes of regular lattices (Born-von Karman).

For the lattice of :class:`~modalmotion.core.lattice.Lattice` the generalised
eigenproblem :math:`K \phi = \omega^2 M \phi` has closed-form solutions
(report sections 5, 7 and 9; ``docs/conventions.md``). With 0-based indices:

*Open axis* (free ends, the DCT-II basis), ``k = 0..N-1``:
:math:`\lambda_k = 4 \sin^2(\pi k / 2N)`,
:math:`\phi_k[n] = c_k \cos(\pi k (2n + 1) / 2N)`, ``c_0 = 1/sqrt(N)``,
``c_k = sqrt(2/N)``.

*Closed axis* (periodic, the real DFT basis), with frequency
``j = (k + 1) // 2``: :math:`\lambda = 4 \sin^2(\pi j / N)`; ``k = 0`` is the
constant mode, ``k = 2j - 1`` the cosine and ``k = 2j`` the sine mode
:math:`\sqrt{2/N} \cos(2\pi j n / N)`, :math:`\sqrt{2/N} \sin(2\pi j n / N)`
(a double eigenvalue), and for even ``N`` index ``k = N - 1`` is the Nyquist
mode :math:`(-1)^n / \sqrt{N}`.

*Several axes*: :math:`\omega^2(k_0, \dots) = \sum_a (K_a/M)\lambda^{(a)}_{k_a}`
and the mode is the Kronecker (C-order) product of the per-axis vectors,
divided by :math:`\sqrt{M}` so that the columns are mass-orthonormal.

**Order and ties.** Modes are sorted by ascending :math:`\omega^2`. Values
that agree to a relative :data:`CLUSTER_RTOL` form one *degenerate cluster*
(equal on paper, different by rounding); inside a cluster modes are ordered
by their multi-index ``(k_0, ..., k_{d-1})`` lexicographically, that is by
their C-order position in the coefficient layout of
:func:`~modalmotion.core.transform.forward`.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np

from modalmotion._typing import FloatArray, IntArray
from modalmotion.core._validate import as_count, as_positive, check_fits_in_memory

if TYPE_CHECKING:
    from scipy.sparse import sparray

    from modalmotion.core.lattice import Lattice

__all__ = [
    "CLUSTER_RTOL",
    "ModeSet",
    "axis_omega2",
    "axis_vectors",
    "cluster_sizes",
    "lowest_modes",
    "mode_order",
]

#: Relative tolerance under which two squared frequencies form one degenerate cluster.
CLUSTER_RTOL = 1e-12

# Mode matrices up to this size are built by einsum (faster while the output stays
# in cache, measured 1.7x at 100x100 x 50 modes); larger ones by a broadcast
# multiply, whose streaming writes win out of cache (1.1-1.3x from 160x160 up).
_EINSUM_BYTES = 8 * 2**20


# -- one axis -----------------------------------------------------------------


def axis_omega2(
    n: int,
    *,
    closed: bool,
    stiffness: float = 1.0,
    mass: float = 1.0,
    n_values: int | None = None,
) -> FloatArray:
    """Squared angular frequencies of one chain, in per-axis mode order.

    Parameters
    ----------
    n : int
        Number of nodes of the chain, ``>= 1``.
    closed : bool
        Periodic chain (ring) instead of free ends.
    stiffness, mass : float
        Spring stiffness and node mass.
    n_values : int, optional
        Return only the first ``min(n, n_values)`` values (default: all ``n``).

    Returns
    -------
    ndarray of float64, shape (min(n, n_values),)
        ``(stiffness / mass) * lambda_k`` for ``k = 0, 1, ...``, non-decreasing.

    Examples
    --------
    >>> axis_omega2(4, closed=True).round(12).tolist()
    [0.0, 2.0, 2.0, 4.0]
    >>> axis_omega2(3, closed=False).round(12).tolist()
    [0.0, 1.0, 3.0]
    """
    n = as_count("n", n)
    scale = as_positive("stiffness", stiffness) / as_positive("mass", mass)
    size = n if n_values is None else min(n, as_count("n_values", n_values))
    k = np.arange(size, dtype=np.int64)
    if closed:
        num, den = (k + 1) // 2, np.full(size, n, dtype=np.int64)
    else:
        num, den = k, np.full(size, 2 * n, dtype=np.int64)
    # Reduce the fraction so that equal angles on different axes give equal floats.
    g = np.gcd(num, den)
    g[g == 0] = 1
    angle = np.pi * ((num // g) / (den // g))
    return np.asarray(scale * 4.0 * np.sin(angle) ** 2, dtype=np.float64)


def axis_vectors(n: int, k: Any, *, closed: bool) -> FloatArray:
    """Orthonormal eigenvectors of one chain (unit mass), as columns.

    Parameters
    ----------
    n : int
        Number of nodes, ``>= 1``.
    k : array_like of int, shape (p,)
        Per-axis mode indices in ``0..n-1`` (see the module notes).
    closed : bool
        Periodic chain instead of free ends.

    Returns
    -------
    ndarray of float64, shape (n, p)
        Column ``j`` is the unit-norm mode ``k[j]``; node ``i`` is row ``i``.

    Notes
    -----
    Phases are reduced in integers (``k (2i + 1) mod 4n`` or ``j i mod n``)
    before multiplying by pi, which keeps full accuracy for large ``n``.
    """
    n = as_count("n", n)
    kk = np.asarray(k, dtype=np.int64).ravel()
    if kk.size and (kk.min() < 0 or kk.max() >= n):
        raise ValueError(f"mode indices must lie in 0..{n - 1}")
    i = np.arange(n, dtype=np.int64)[:, None]
    # Every basis vector is cos(pi m / 2n) with an integer phase m reduced mod 4n:
    # open m = k (2i + 1); closed m = 4 j i, minus n for a sine (cos(x - pi/2)).
    # The constant and Nyquist modes come out of the closed formula (j = 0, n/2).
    if closed:
        j = (kk + 1) // 2
        sine = (kk % 2 == 0) & (kk > 0) & ~((n % 2 == 0) & (kk == n - 1))
        phase = (4 * j[None, :] * i - n * sine[None, :]) % (4 * n)
        single = (j == 0) | (2 * j == n)
    else:
        phase = (kk[None, :] * (2 * i + 1)) % (4 * n)
        single = kk == 0
    out: FloatArray = np.cos((np.pi / (2 * n)) * phase)
    out *= np.where(single, math.sqrt(1.0 / n), math.sqrt(2.0 / n))[None, :]
    return out


# -- order of modes ---------------------------------------------------------------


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


@dataclass(frozen=True, eq=False)
class ModeSet:
    r"""A set of vibration modes, sorted by ascending angular frequency.

    Returned by :meth:`Lattice.lowest_modes
    <modalmotion.core.lattice.Lattice.lowest_modes>` (analytic modes: the
    vectors are built on first access, and :meth:`project` and
    :meth:`reconstruct` use the fast transform) and by
    :func:`~modalmotion.core.numeric.numeric_modes` (explicit vectors).

    Attributes
    ----------
    omega2 : ndarray of float64, shape (p,)
        Squared angular frequencies, ascending.
    wavenumbers : ndarray of int64, shape (p, d)
        Per-axis integer mode indices ``(k_0, ..., k_{d-1})`` of each mode
        (``d = 0`` for modes of a general spring graph).
    multiplicity : ndarray of int64, shape (p,)
        Size of the degenerate cluster each mode belongs to (the whole
        cluster, including members beyond this set).
    cuts_cluster : bool
        True when the last cluster has members outside this set: the
        subspace of the lowest p modes is then not unique.
    lattice : Lattice or None
        The lattice of analytic modes; None for numerical modes.
    mass_matrix : sparse array or None
        ``M`` of numerical modes (``None`` for lattices: ``M = m I``).
    residual : float or None
        Largest relative residual ``|K phi - omega^2 M phi| / |K|`` of
        numerical modes (None for analytic ones).
    """

    omega2: FloatArray
    wavenumbers: IntArray
    multiplicity: IntArray
    cuts_cluster: bool
    lattice: Lattice | None = None
    mass_matrix: sparray | None = None
    residual: float | None = None
    explicit_vectors: FloatArray | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        """Make the arrays read-only: results are shared, never edited."""
        for array in (self.omega2, self.wavenumbers, self.multiplicity):
            array.flags.writeable = False
        if self.explicit_vectors is not None:
            self.explicit_vectors.flags.writeable = False
        if (self.lattice is None) == (self.explicit_vectors is None):
            raise ValueError("a ModeSet needs either a lattice or explicit vectors")

    @property
    def n_modes(self) -> int:
        """Number of modes ``p``."""
        return int(self.omega2.size)

    @property
    def n_nodes(self) -> int:
        """Number of nodes ``N``."""
        if self.lattice is not None:
            return self.lattice.n_nodes
        assert self.explicit_vectors is not None
        return int(self.explicit_vectors.shape[0])

    @property
    def omega(self) -> FloatArray:
        """Angular frequencies ``sqrt(omega2)``, shape ``(p,)`` (rad per time unit)."""
        out = np.sqrt(np.maximum(self.omega2, 0.0))
        out.flags.writeable = False
        return out

    @cached_property
    def vectors(self) -> FloatArray:
        r"""Mode shapes as mass-orthonormal columns, shape ``(N, p)``.

        ``vectors.T @ M @ vectors == I``. For analytic modes the array is
        Fortran-ordered (each mode contiguous in memory), built on first
        access (refused up front, with the size it needs, if it would not fit
        in memory) and then cached, read-only.
        """
        if self.explicit_vectors is not None:
            return self.explicit_vectors
        lat = self.lattice
        assert lat is not None
        n, p = lat.n_nodes, self.n_modes
        check_fits_in_memory(
            8 * n * p,
            f"vectors of {n} x {p} float64",
            "ask for fewer modes, or use project()/reconstruct(), which never "
            "form the matrix",
        )
        factors = []
        for a in range(lat.ndim):
            # evaluate each distinct per-axis mode once, then gather the columns
            unique, where = np.unique(self.wavenumbers[:, a], return_inverse=True)
            columns = axis_vectors(lat.shape[a], unique, closed=lat.closed[a])
            factors.append(np.ascontiguousarray(columns[:, where.ravel()].T))
        factors[0] *= 1.0 / np.sqrt(lat.mass)
        # Column-wise Kronecker (Khatri-Rao) product, written once, one mode per
        # contiguous row of a (p, N) array: the (N, p) result is its transpose.
        rows = np.empty((p, n))
        if lat.ndim == 1:
            rows[...] = factors[0]
        elif 8 * n * p <= _EINSUM_BYTES:  # in cache, einsum's kernel is the faster
            subscripts = "ji,jk->jik" if lat.ndim == 2 else "ji,jk,jl->jikl"
            np.einsum(subscripts, *factors, out=rows.reshape(p, *lat.shape))
        elif lat.ndim == 2:
            np.multiply(
                factors[0][:, :, None],
                factors[1][:, None, :],
                out=rows.reshape(p, *lat.shape),
            )
        else:
            plane = factors[0][:, :, None] * factors[1][:, None, :]
            np.multiply(
                plane[:, :, :, None],
                factors[2][:, None, None, :],
                out=rows.reshape(p, *lat.shape),
            )
        out = rows.T
        out.flags.writeable = False
        return out

    def project(self, field: Any) -> FloatArray:
        """Modal amplitudes ``Phi^T M U`` of a nodal field.

        Parameters
        ----------
        field : array_like, shape (N, C) or (*lattice.shape, C)
            Nodal field, usually displacements ``(N, 3)`` in mm.

        Returns
        -------
        ndarray of float64, shape (p, C)
            Amplitude of each mode, per component.
        """
        if self.lattice is not None:
            from modalmotion.core import transform

            return transform.project(self.lattice, field, self.wavenumbers)
        from modalmotion.core._validate import as_field

        u = as_field("field", field, n_nodes=self.n_nodes)
        assert self.explicit_vectors is not None
        assert self.mass_matrix is not None
        return np.asarray(
            self.explicit_vectors.T @ (self.mass_matrix @ u), dtype=np.float64
        )

    def project_force(self, force: Any) -> FloatArray:
        """Modal forces ``Phi^T F`` of nodal forces (no mass weighting).

        Parameters
        ----------
        force : array_like, shape (N, C) or (*lattice.shape, C)
            Nodal forces (force units per node).

        Returns
        -------
        ndarray of float64, shape (p, C)
            The generalised force on each mode: the right-hand side ``f_i``
            of ``q_i'' + c_i q_i' + omega_i^2 q_i = f_i``.
        """
        if self.lattice is not None:
            return self.project(force) / self.lattice.mass
        from modalmotion.core._validate import as_field

        f = as_field("force", force, n_nodes=self.n_nodes)
        assert self.explicit_vectors is not None
        return np.asarray(self.explicit_vectors.T @ f, dtype=np.float64)

    def reconstruct(self, amplitudes: Any) -> FloatArray:
        """Nodal field ``Phi q`` from modal amplitudes.

        Parameters
        ----------
        amplitudes : array_like, shape (p, C)
            Amplitude of each mode, per component (as from :meth:`project`).

        Returns
        -------
        ndarray of float64, shape (N, C)
            The field in C node order.
        """
        if self.lattice is not None:
            from modalmotion.core import transform

            return transform.reconstruct(self.lattice, amplitudes, self.wavenumbers)
        from modalmotion.core._validate import as_field

        q = as_field("amplitudes", amplitudes, n_nodes=self.n_modes)
        assert self.explicit_vectors is not None
        return np.asarray(self.explicit_vectors @ q, dtype=np.float64)

    def degenerate_clusters(self) -> list[slice]:
        """Slices of consecutive modes that share one (degenerate) eigenvalue.

        The set starts at the lowest mode, so every cluster starts inside it;
        the last slice is shorter than its multiplicity when ``cuts_cluster``.
        """
        out, i = [], 0
        while i < self.n_modes:
            stop = min(i + int(self.multiplicity[i]), self.n_modes)
            out.append(slice(i, stop))
            i = stop
        return out


def lowest_modes(lattice: Lattice, n_modes: int) -> ModeSet:
    """The ``n_modes`` lowest analytic modes of a lattice.

    Parameters
    ----------
    lattice : Lattice
        The lattice.
    n_modes : int
        Number of modes ``p``, in ``1..N``.

    Returns
    -------
    ModeSet
        ``omega2 (p,)`` ascending with the documented tie rule,
        ``wavenumbers (p, d)``, ``multiplicity (p,)``; ``vectors (N, p)`` is
        built on first access.

    Notes
    -----
    The search visits only the ``p`` lowest modes (and the rest of the last
    degenerate cluster): its cost grows with ``p``, not with ``N``. When
    ``p`` is a large fraction of ``N``, all modes are sorted instead; both
    paths give the same result.

    Examples
    --------
    >>> from modalmotion import Lattice
    >>> modes = Lattice.chain(4, closed=True).lowest_modes(4)
    >>> modes.omega.round(6).tolist()
    [0.0, 1.414214, 1.414214, 2.0]
    >>> modes.wavenumbers.ravel().tolist(), modes.multiplicity.tolist()
    ([0, 1, 2, 3], [1, 2, 2, 1])
    """
    n = lattice.n_nodes
    p = as_count("n_modes", n_modes, low=1, high=n)
    if 8 * p * lattice.ndim >= n:  # cheaper to sort everything
        flat, values = mode_order(lattice)
        ids = _cluster_ids(values)
        stop = int(np.searchsorted(ids, ids[p - 1], side="right"))
        flat, values = flat[:stop], values[:stop]
        index = np.stack(np.unravel_index(flat, lattice.shape), axis=1).astype(np.int64)
    else:
        index, values = _search(lattice, p)
        flat = np.ravel_multi_index(tuple(index.T), lattice.shape).astype(np.int64)
        order = _order(values, flat)
        index, values = index[order], values[order]
    sizes = cluster_sizes(values)
    return ModeSet(
        omega2=np.ascontiguousarray(values[:p]),
        wavenumbers=np.ascontiguousarray(index[:p]),
        multiplicity=np.ascontiguousarray(sizes[:p]),
        cuts_cluster=bool(values.size > p),
        lattice=lattice,
    )
