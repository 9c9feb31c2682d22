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

from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from modalmotion._typing import FloatArray, IntArray
from modalmotion.core._chain import axis_omega2, axis_vectors
from modalmotion.core._validate import as_count, as_field, check_fits_in_memory
from modalmotion.core.ordering import (
    CLUSTER_RTOL,
    _cluster_ids,
    _order,
    _search,
    cluster_sizes,
    mode_order,
)
from modalmotion.core.transform import project, reconstruct

if TYPE_CHECKING:
    from scipy.sparse import sparray

    from modalmotion.core.lattice import Lattice

__all__ = [
    "CLUSTER_RTOL",
    "LatticeModes",
    "MatrixModes",
    "ModeSet",
    "axis_omega2",
    "axis_vectors",
    "cluster_sizes",
    "lowest_modes",
    "mode_order",
]

# Mode matrices up to this size are built by einsum (faster while the output stays
# in cache, measured 1.7x at 100x100 x 50 modes); larger ones by a broadcast
# multiply, whose streaming writes win out of cache (1.1-1.3x from 160x160 up).
_EINSUM_BYTES = 8 * 2**20


@dataclass(frozen=True, eq=False, kw_only=True)
class ModeSet:
    r"""A set of vibration modes, sorted by ascending angular frequency.

    The one small protocol of both kinds of modes: :class:`LatticeModes`
    (analytic modes of a :class:`~modalmotion.core.lattice.Lattice`, from
    :func:`lowest_modes`: the vectors are built on first access, and
    :meth:`project` and :meth:`reconstruct` use the fast transform) and
    :class:`MatrixModes` (explicit vectors of assembled matrices, from
    :func:`~modalmotion.core.numeric.numeric_modes`). Code that takes modes
    uses only what is defined here.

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
        The lattice of analytic modes; None for matrix modes.
    vectors : ndarray of float64, shape (N, p)
        Mass-orthonormal mode shapes (read-only).
    """

    omega2: FloatArray
    wavenumbers: IntArray
    multiplicity: IntArray
    cuts_cluster: bool

    #: The lattice of analytic modes (None for matrix modes).
    lattice: ClassVar[Lattice | None] = None
    #: ``M`` of matrix modes (None for lattices: ``M = m I``).
    mass_matrix: ClassVar[sparray | None] = None
    #: Largest relative residual of matrix modes (None for analytic ones).
    residual: ClassVar[float | None] = None

    def __post_init__(self) -> None:
        """Make the arrays read-only: results are shared, never edited."""
        if type(self) is ModeSet:
            raise TypeError("ModeSet is a protocol: use LatticeModes or MatrixModes")
        for array in (self.omega2, self.wavenumbers, self.multiplicity):
            array.flags.writeable = False

    @property
    def n_modes(self) -> int:
        """Number of modes ``p``."""
        return int(self.omega2.size)

    @property
    def n_nodes(self) -> int:
        """Number of nodes ``N``."""
        raise NotImplementedError

    @property
    def omega(self) -> FloatArray:
        """Angular frequencies ``sqrt(omega2)``, shape ``(p,)`` (rad per time unit)."""
        out = np.sqrt(np.maximum(self.omega2, 0.0))
        out.flags.writeable = False
        return out

    @property
    def vectors(self) -> FloatArray:
        """Mode shapes as mass-orthonormal columns, shape ``(N, p)``."""
        raise NotImplementedError

    def project(self, field: Any) -> FloatArray:
        """Modal amplitudes ``Phi^T M U`` of a nodal field.

        Parameters
        ----------
        field : array_like, shape (N, C) or lattice.shape + (C,)
            Nodal field, usually displacements ``(N, 3)`` in mm.

        Returns
        -------
        ndarray of float64, shape (p, C)
            Amplitude of each mode, per component.
        """
        raise NotImplementedError

    def project_force(self, force: Any) -> FloatArray:
        """Modal forces ``Phi^T F`` of nodal forces (no mass weighting).

        Parameters
        ----------
        force : array_like, shape (N, C) or lattice.shape + (C,)
            Nodal forces (force units per node).

        Returns
        -------
        ndarray of float64, shape (p, C)
            The generalised force on each mode: the right-hand side ``f_i``
            of ``q_i'' + c_i q_i' + omega_i^2 q_i = f_i``.
        """
        raise NotImplementedError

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
        raise NotImplementedError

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


@dataclass(frozen=True, eq=False, kw_only=True)
class LatticeModes(ModeSet):
    """Analytic modes of a lattice (see :class:`ModeSet`).

    The vectors are never needed by :meth:`project` and :meth:`reconstruct`
    (the fast transform); :attr:`vectors` builds them on first access.
    """

    lattice: Lattice  # type: ignore[misc]

    @property
    def n_nodes(self) -> int:
        """Number of nodes ``N``."""
        return self.lattice.n_nodes

    @cached_property
    def vectors(self) -> FloatArray:
        r"""Mode shapes as mass-orthonormal columns, shape ``(N, p)``.

        ``vectors.T @ M @ vectors == I``. The array is Fortran-ordered (each
        mode contiguous in memory), built on first access (refused up front,
        with the size it needs, if it would not fit in memory) and then
        cached, read-only.
        """
        lat = self.lattice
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

    def project(self, field: Any) -> FloatArray:  # noqa: D102 - see ModeSet
        return project(self.lattice, field, self.wavenumbers)

    def project_force(self, force: Any) -> FloatArray:  # noqa: D102 - see ModeSet
        return self.project(force) / self.lattice.mass

    def reconstruct(self, amplitudes: Any) -> FloatArray:  # noqa: D102 - see ModeSet
        return reconstruct(self.lattice, amplitudes, self.wavenumbers)


@dataclass(frozen=True, eq=False, kw_only=True)
class MatrixModes(ModeSet):
    """Modes with explicit vectors, of assembled ``K`` and ``M`` (see :class:`ModeSet`).

    Attributes
    ----------
    explicit_vectors : ndarray of float64, shape (N, p)
        The mass-orthonormal mode shapes (also :attr:`vectors`).
    mass_matrix : sparse array, shape (N, N)
        ``M``.
    residual : float
        Largest relative residual ``|K phi - omega^2 M phi| / |K|``.
    """

    explicit_vectors: FloatArray = field(repr=False)
    mass_matrix: sparray  # type: ignore[misc]
    residual: float  # type: ignore[misc]

    def __post_init__(self) -> None:
        """Make the arrays read-only: results are shared, never edited."""
        super().__post_init__()
        self.explicit_vectors.flags.writeable = False

    @property
    def n_nodes(self) -> int:
        """Number of nodes ``N``."""
        return int(self.explicit_vectors.shape[0])

    @property
    def vectors(self) -> FloatArray:
        """Mode shapes as mass-orthonormal columns, shape ``(N, p)``."""
        return self.explicit_vectors

    def project(self, field: Any) -> FloatArray:  # noqa: D102 - see ModeSet
        u = as_field("field", field, n_nodes=self.n_nodes)
        return np.asarray(
            self.explicit_vectors.T @ (self.mass_matrix @ u), dtype=np.float64
        )

    def project_force(self, force: Any) -> FloatArray:  # noqa: D102 - see ModeSet
        f = as_field("force", force, n_nodes=self.n_nodes)
        return np.asarray(self.explicit_vectors.T @ f, dtype=np.float64)

    def reconstruct(self, amplitudes: Any) -> FloatArray:  # noqa: D102 - see ModeSet
        q = as_field("amplitudes", amplitudes, n_nodes=self.n_modes)
        return np.asarray(self.explicit_vectors @ q, dtype=np.float64)


SEARCH_BYTES = 24
"""Bytes the lowest-mode search takes per mode and index component (measured 18)."""

SORT_BYTES = 64
"""Bytes per node when all modes are sorted (measured 54)."""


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
    degenerate cluster, :func:`~modalmotion.core.ordering._search`): its
    cost grows with ``p``, not with ``N`` (a million modes of a lattice of
    :math:`10^{15}` nodes in about a second, ``benchmarks/bench_modes.py``).
    When ``p`` is half of ``N`` or more, all modes are sorted instead; both
    paths give the same result. A request whose search would not fit in the
    memory available is refused before it starts.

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
    sort_all = 2 * p >= n  # as cheap to sort everything
    check_fits_in_memory(
        SORT_BYTES * n if sort_all else SEARCH_BYTES * (lattice.ndim + 1) * p,
        f"the {p} lowest modes of {n} nodes",
        "ask for fewer modes",
    )
    if sort_all:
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
    return LatticeModes(
        omega2=np.ascontiguousarray(values[:p]),
        wavenumbers=np.ascontiguousarray(index[:p]),
        multiplicity=np.ascontiguousarray(sizes[:p]),
        cuts_cluster=bool(values.size > p),
        lattice=lattice,
    )
