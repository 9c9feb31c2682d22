r"""The dynamical matrix of a periodic lattice with 3x3 couplings (report section 8).

A Bravais lattice with primitive vectors ``a_i`` (``d = 1, 2, 3`` of them, in
3D space), ``N_i`` cells per axis (Born-von Karman), one node of mass ``M``
per cell and a harmonic potential
:math:`\tfrac12 \sum_{R, R'} u(R)^T D(R - R') u(R')` (report eq. 8) with 3x3
coupling blocks ``D(R)`` for integer offsets ``R = sum_i n_i a_i``.

**Properties** (report section 4.2), checked by :class:`Couplings`:
``D(-R) = D(R)^T`` (order of differentiation), ``D(R) = D(-R)`` (inversion
symmetry of a Bravais lattice, so every block is symmetric), and the
acoustic sum rule ``sum_R D(R) = 0`` (a rigid translation costs no energy),
which fixes the on-site block ``D(0) = -sum_{R != 0} D(R)``.

**Dynamical matrix.** For a wave vector ``k``,
:math:`D(k) = \sum_R D(R) e^{-i k \cdot R}
= -2 \sum_{R \ne 0} D(R) \sin^2(k \cdot R / 2)`
(report eq. 35, whose sign the OCR lost), real symmetric and even in ``k``;
its eigenvalues are :math:`M \omega_s(k)^2` and its eigenvectors the
polarisation vectors :math:`\epsilon_s(k)` (eqs. 34, 36). The allowed wave
vectors are ``k = sum_i (m_i / N_i) b_i`` with ``b_i . a_j = 2 pi delta_ij``;
they are given here by their *fractional* coordinates ``m_i / N_i`` folded
into ``[-1/2, 1/2)``, so ``k . R = 2 pi sum_i (m_i / N_i) n_i``.

**Normal modes of the whole lattice.** Each ``k`` and its partner ``-k``
give the real modes ``sqrt(2 / N M) cos(k . R) eps`` and
``sqrt(2 / N M) sin(k . R) eps``; a ``k`` equal to ``-k`` (the zone centre
and the zone-boundary points of even axes) gives ``sqrt(1 / N M) cos(k . R) eps``.
Their ``3N`` components are ordered node-major: row ``3 * node + component``,
nodes in C order over ``cells``.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray, IntArray
from modalmotion.core._validate import as_count, as_positive, check_fits_in_memory
from modalmotion.errors import InputError

__all__ = [
    "SPECIAL_POINTS",
    "Couplings",
    "PhononBands",
    "allowed_kpoints",
    "bands",
    "dynamical_matrix",
    "force_constant_matrix",
    "kpath",
    "lattice_couplings",
    "normal_modes",
]

#: Named points of the Brillouin zone, in fractional reciprocal coordinates,
#: per number of axes (simple cubic / square / chain conventions, and the
#: body-centred cubic points H, N, P for the primitive vectors
#: ``a/2 (-1, 1, 1), a/2 (1, -1, 1), a/2 (1, 1, -1)``).
SPECIAL_POINTS: dict[int, dict[str, tuple[float, ...]]] = {
    1: {"G": (0.0,), "X": (0.5,)},
    2: {"G": (0.0, 0.0), "X": (0.5, 0.0), "Y": (0.0, 0.5), "M": (0.5, 0.5)},
    3: {
        "G": (0.0, 0.0, 0.0),
        "X": (0.0, 0.5, 0.0),
        "M": (0.5, 0.5, 0.0),
        "R": (0.5, 0.5, 0.5),
        "H": (0.5, -0.5, 0.5),
        "N": (0.0, 0.0, 0.5),
        "P": (0.25, 0.25, 0.25),
    },
}

_SYM_RTOL = 1e-10


def _block(name: str, value: Any) -> FloatArray:
    try:
        b = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a 3x3 matrix of numbers") from None
    if b.shape != (3, 3) or not np.all(np.isfinite(b)):
        raise InputError(f"{name} has shape {b.shape}; it must be a finite 3x3 matrix")
    return b


@dataclass(frozen=True, eq=False)
class Couplings:
    """Validated harmonic couplings of a Bravais lattice, both ``R`` and ``-R`` stored.

    Build with :meth:`from_blocks`. Attributes: ``primitive_vectors (d, 3)``
    (mm), ``mass``, ``offsets (n_R, d)`` integer offsets ``R != 0``,
    ``blocks (n_R, 3, 3)`` the ``D(R)`` (force / length), ``onsite (3, 3)``
    ``D(0)`` from the acoustic sum rule.
    """

    primitive_vectors: FloatArray
    mass: float
    offsets: IntArray
    blocks: FloatArray
    onsite: FloatArray

    @property
    def ndim(self) -> int:
        """Number of lattice axes ``d``."""
        return int(self.primitive_vectors.shape[0])

    @property
    def reciprocal_vectors(self) -> FloatArray:
        """Reciprocal vectors ``b_i`` (rows, ``(d, 3)``, rad / mm): ``b_i . a_j = 2 pi delta_ij``."""  # noqa: E501
        a = self.primitive_vectors
        return np.asarray(2.0 * np.pi * np.linalg.solve(a @ a.T, a), dtype=np.float64)

    @classmethod
    def from_blocks(
        cls,
        primitive_vectors: Any,
        couplings: Sequence[tuple[Sequence[int], Any]],
        *,
        mass: float = 1.0,
    ) -> Couplings:
        """Validate couplings given as ``(offset, block)`` pairs.

        Parameters
        ----------
        primitive_vectors : array_like, shape (d, d) or (d, 3)
            Primitive vectors ``a_i`` as rows (mm), linearly independent.
        couplings : sequence of (offset, block)
            Integer offset ``R`` (length ``d``) and its 3x3 block ``D(R)``.
            An offset given without its opposite gets ``D(-R) = D(R)^T``; the
            on-site block (offset 0), if given, must equal
            ``-sum_{R != 0} D(R)`` (acoustic sum rule).
        mass : float
            Node mass ``M``.

        Raises
        ------
        InputError
            Naming the offending offset: a block that is not symmetric, a pair
            with ``D(-R) != D(R)^T``, a duplicate offset, a non-integer offset
            or one of the wrong length, or an on-site block that breaks the
            acoustic sum rule.
        """
        a = np.asarray(primitive_vectors, dtype=np.float64)
        if a.ndim != 2 or not 1 <= a.shape[0] <= 3 or a.shape[1] not in (a.shape[0], 3):
            raise InputError(
                f"primitive_vectors of shape {a.shape} must be d rows of d or 3 "
                "numbers, d in 1..3"
            )
        if not np.all(np.isfinite(a)):
            raise InputError("primitive_vectors must be finite")
        d = a.shape[0]
        a3 = np.zeros((d, 3))
        a3[:, : a.shape[1]] = a
        if np.linalg.matrix_rank(a3) < d:
            raise InputError(f"primitive_vectors {a.tolist()} are linearly dependent")
        m = as_positive("mass", mass)
        table: dict[tuple[int, ...], FloatArray] = {}
        onsite_given: FloatArray | None = None
        for offset, block in couplings:
            raw = list(offset)
            if (
                len(raw) != d
                or not all(
                    float(v).is_integer()
                    for v in raw
                    if isinstance(v, int | float | np.number)
                )
                or not all(isinstance(v, int | float | np.number) for v in raw)
            ):
                raise InputError(
                    f"offset {raw!r} must be {d} integers (a lattice vector in units "
                    "of the primitive vectors)"
                )
            key = tuple(int(v) for v in raw)
            b = _block(f"block at offset {list(key)}", block)
            if not any(key):
                if onsite_given is not None:
                    raise InputError("the on-site block (offset 0) is given twice")
                onsite_given = b
                continue
            if key in table:
                raise InputError(f"offset {list(key)} is given twice")
            table[key] = b
        scale = (
            max((float(np.abs(b).max()) for b in table.values()), default=0.0) or 1.0
        )
        tol = _SYM_RTOL * scale
        for key, b in list(table.items()):
            asym = float(np.abs(b - b.T).max())
            if asym > tol:
                raise InputError(
                    f"block at offset {list(key)} is not symmetric "
                    f"(|D - D^T| = {asym:.3g}); a Bravais lattice has "
                    "D(R) = D(-R) = D(R)^T"
                )
            opposite = tuple(-v for v in key)
            if opposite in table:
                gap = float(np.abs(table[opposite] - b.T).max())
                if gap > tol:
                    raise InputError(
                        f"blocks at offsets {list(key)} and {list(opposite)} break "
                        f"D(-R) = D(R)^T (largest difference {gap:.3g})"
                    )
            else:
                table[opposite] = b.T.copy()
        keys = sorted(table)
        offsets = np.array(keys, dtype=np.int64).reshape(-1, d)
        blocks = np.array([table[k] for k in keys]).reshape(-1, 3, 3)
        onsite = -blocks.sum(axis=0)
        if onsite_given is not None:
            gap = float(np.abs(onsite_given - onsite).max())
            if gap > tol:
                raise InputError(
                    f"the on-site block breaks the acoustic sum rule sum_R D(R) = 0 "
                    f"(off by {gap:.3g}); omit it or give -sum of the other blocks"
                )
        return cls(
            primitive_vectors=a3, mass=m, offsets=offsets, blocks=blocks, onsite=onsite
        )


def lattice_couplings(
    ndim: int, *, stiffness: float | Sequence[float] = 1.0, mass: float = 1.0
) -> Couplings:
    """Couplings of the scalar spring lattice: ``D(+-e_a) = -K_a I`` (report eq. 37).

    Its dynamical matrix is ``diag(4 sum_a K_a sin^2(k_a / 2))`` for the three
    components (eq. 38): the closed-axis lattice of
    :class:`~modalmotion.core.lattice.Lattice`, three times.
    """
    d = as_count("ndim", ndim, low=1, high=3)
    ks: list[Any] = [stiffness] * d if np.ndim(stiffness) == 0 else list(stiffness)  # type: ignore[arg-type]
    if len(ks) != d:
        raise InputError(f"stiffness has {len(ks)} values for {d} axes")
    pairs = []
    for axis, k in enumerate(ks):
        e = [0] * d
        e[axis] = 1
        pairs.append((e, -as_positive(f"stiffness[{axis}]", k) * np.eye(3)))
    return Couplings.from_blocks(np.eye(d), pairs, mass=mass)


def allowed_kpoints(cells: Sequence[int]) -> FloatArray:
    """Fractional coordinates of the allowed wave vectors, shape ``(N, d)``.

    ``m_i / N_i`` folded into ``[-1/2, 1/2)``, in C order over ``m``
    (the same order as the nodes).
    """
    sizes = [as_count(f"cells[{i}]", n) for i, n in enumerate(cells)]
    axes = [np.arange(n) / n for n in sizes]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(sizes))
    return np.asarray(grid - np.floor(grid + 0.5), dtype=np.float64)


def dynamical_matrix(couplings: Couplings, kpoints: Any) -> FloatArray:
    """``D(k)`` for many wave vectors at once.

    Parameters
    ----------
    couplings : Couplings
        The lattice couplings.
    kpoints : array_like, shape (K, d)
        Fractional coordinates of the wave vectors (units of ``b_i``).

    Returns
    -------
    ndarray of float64, shape (K, 3, 3)
        ``-2 sum_R D(R) sin^2(pi k . n_R)``, real symmetric.
    """
    k = np.asarray(kpoints, dtype=np.float64)
    if k.ndim != 2 or k.shape[1] != couplings.ndim or not np.all(np.isfinite(k)):
        raise InputError(
            f"kpoints of shape {k.shape} must be finite of shape (K, {couplings.ndim})"
        )
    weights = np.sin(np.pi * (k @ couplings.offsets.T)) ** 2  # (K, n_R)
    return np.asarray(-2.0 * np.einsum("kr,rij->kij", weights, couplings.blocks))


@dataclass(frozen=True, eq=False)
class PhononBands:
    """Eigenvalues and polarisation vectors of ``D(k)`` at many wave vectors.

    Attributes
    ----------
    kpoints : ndarray, shape (K, d)
        Fractional wave vectors.
    omega2 : ndarray, shape (K, 3)
        ``omega_s(k)^2``, ascending per k (negative: an unstable lattice).
    polarizations : ndarray, shape (K, 3, 3)
        Unit polarisation vectors as columns: ``polarizations[k, :, s]``.
    """

    kpoints: FloatArray
    omega2: FloatArray
    polarizations: FloatArray

    @property
    def omega(self) -> FloatArray:
        """``sign(omega2) sqrt(|omega2|)``, shape ``(K, 3)`` (negative: imaginary)."""
        return np.asarray(np.sign(self.omega2) * np.sqrt(np.abs(self.omega2)))


def bands(couplings: Couplings, kpoints: Any) -> PhononBands:
    """The three branches ``omega_s(k)`` and polarisations at the given wave vectors.

    One batched 3x3 symmetric eigen-decomposition per wave vector
    (``numpy.linalg.eigh``), instead of one of size ``3N``.
    """
    dk = dynamical_matrix(couplings, kpoints)
    vals, vecs = np.linalg.eigh(dk)
    return PhononBands(
        kpoints=np.asarray(kpoints, dtype=np.float64),
        omega2=np.asarray(vals / couplings.mass),
        polarizations=np.asarray(vecs),
    )


def kpath(
    couplings: Couplings, path: str, *, points_per_segment: int = 60
) -> tuple[FloatArray, FloatArray, list[tuple[float, str]]]:
    """Wave vectors along a path of named points such as ``"G-X-M-G-R"``.

    Returns
    -------
    kpoints : ndarray, shape (K, d)
        Fractional wave vectors along the path.
    distance : ndarray, shape (K,)
        Cumulative Cartesian length along the path (rad / mm), for plotting.
    ticks : list of (float, str)
        Position and name of each named point.
    """
    names = SPECIAL_POINTS[couplings.ndim]
    labels = [s.strip() for s in path.split("-")]
    unknown = [s for s in labels if s not in names]
    if unknown or len(labels) < 2:
        raise InputError(
            f"path {path!r} has unknown points {unknown or labels}; for "
            f"{couplings.ndim} axes use names from {', '.join(names)} joined by '-', "
            "as G-X-M-G"
        )
    n = as_count("points_per_segment", points_per_segment, low=2)
    b = couplings.reciprocal_vectors
    ks, ticks, distance = [], [(0.0, labels[0])], [np.zeros(1)]
    total = 0.0
    for i, (start, stop) in enumerate(itertools.pairwise(labels)):
        p0, p1 = np.array(names[start]), np.array(names[stop])
        t = np.linspace(0.0, 1.0, n)[(1 if i else 0) :]
        ks.append(p0 + t[:, None] * (p1 - p0))
        length = float(np.linalg.norm((p1 - p0) @ b))
        if i:
            distance.append(total + t * length)
        else:
            distance = [t * length]
        total += length
        ticks.append((total, stop))
    return np.concatenate(ks), np.concatenate(distance), ticks


def normal_modes(
    couplings: Couplings, cells: Sequence[int]
) -> tuple[FloatArray, FloatArray]:
    """All ``3N`` real normal modes of the periodic lattice of ``cells``.

    Parameters
    ----------
    couplings : Couplings
        The lattice couplings.
    cells : sequence of int, length d
        Cells ``N_i`` per axis (Born-von Karman), ``N = prod(cells)``.

    Returns
    -------
    omega2 : ndarray, shape (3N,)
        Squared angular frequencies, ascending.
    vectors : ndarray, shape (3N, 3N)
        Mass-orthonormal modes as columns; row ``3 * node + component``.
    """
    sizes = [as_count(f"cells[{i}]", n) for i, n in enumerate(cells)]
    if len(sizes) != couplings.ndim:
        raise InputError(f"cells {sizes} must have {couplings.ndim} entries")
    n = math.prod(sizes)
    check_fits_in_memory(
        8 * 9 * n * n, f"{3 * n} x {3 * n} normal modes", "use fewer cells"
    )
    m_index = np.stack(
        np.meshgrid(*[np.arange(s) for s in sizes], indexing="ij"), -1
    ).reshape(-1, len(sizes))
    kfrac = allowed_kpoints(sizes)
    b = bands(couplings, kfrac)
    nodes = m_index  # the node positions n_i, same C order
    # partner of each k: -m mod N
    partner = np.ravel_multi_index(tuple(((-m_index) % np.array(sizes)).T), sizes)
    omega2, columns = [], []
    for idx in range(n):
        j = int(partner[idx])
        if j < idx:
            continue
        # integer phase m_i n_i / N_i reduced exactly, as a fraction of 2 pi
        phase = (
            2.0
            * np.pi
            * (((nodes * m_index[idx]) % np.array(sizes)) / np.array(sizes)).sum(axis=1)
        )
        parts = (
            [np.cos(phase) / math.sqrt(n)]
            if j == idx
            else [
                math.sqrt(2.0 / n) * np.cos(phase),
                math.sqrt(2.0 / n) * np.sin(phase),
            ]
        )
        for s in range(3):
            eps = b.polarizations[idx, :, s]
            for part in parts:
                columns.append(
                    (part[:, None] * eps[None, :]).ravel() / math.sqrt(couplings.mass)
                )
                omega2.append(b.omega2[idx, s])
    w2 = np.array(omega2)
    vecs = np.stack(columns, axis=1)
    order = np.argsort(w2, kind="stable")
    return np.asarray(w2[order]), np.asarray(vecs[:, order])


def force_constant_matrix(couplings: Couplings, cells: Sequence[int]) -> Any:
    """The assembled ``3N x 3N`` matrix of the periodic lattice (sparse CSR).

    Block ``(a, b)`` is the sum of ``D(R)`` over the offsets that take node
    ``a`` to node ``b`` (with wrap-around), plus ``D(0)`` on the diagonal;
    rows ``3 * node + component``. The eigenproblem
    ``Phi u = omega^2 M u`` is the one :func:`normal_modes` solves in closed
    form per wave vector.
    """
    import scipy.sparse as sp

    sizes = [as_count(f"cells[{i}]", n) for i, n in enumerate(cells)]
    if len(sizes) != couplings.ndim:
        raise InputError(f"cells {sizes} must have {couplings.ndim} entries")
    n = math.prod(sizes)
    nodes = np.stack(
        np.meshgrid(*[np.arange(s) for s in sizes], indexing="ij"), -1
    ).reshape(n, len(sizes))
    offsets = np.vstack(
        [np.zeros((1, couplings.ndim), dtype=np.int64), couplings.offsets]
    )
    blocks = np.concatenate([couplings.onsite[None], couplings.blocks])
    targets = (nodes[:, None, :] + offsets[None, :, :]) % np.array(sizes)  # (n, r, d)
    col_node = np.ravel_multi_index(tuple(np.moveaxis(targets, -1, 0)), sizes)  # (n, r)
    i, j = np.meshgrid(np.arange(3), np.arange(3), indexing="ij")
    rows = (3 * np.arange(n)[:, None, None, None] + i[None, None]).repeat(
        offsets.shape[0], 1
    )
    cols = 3 * col_node[:, :, None, None] + j[None, None]
    vals = np.broadcast_to(blocks[None], (n, *blocks.shape))
    return sp.coo_array(
        (vals.ravel(), (rows.ravel(), cols.ravel())), shape=(3 * n, 3 * n)
    ).tocsr()
