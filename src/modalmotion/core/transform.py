r"""The fast modal transform: projection onto all analytic modes by DCT and real DFT.

For a lattice with mass ``M`` per node the mode matrix ``Phi`` (mass-
orthonormal columns, :mod:`modalmotion.core.modes`) is a Kronecker product of
per-axis orthonormal bases divided by ``sqrt(M)``, so

- :func:`forward` ``C = Phi^T M U`` is ``sqrt(M)`` times the orthonormal
  DCT-II (``scipy.fft.dctn(norm="ortho")``) along the open axes and the
  orthonormal real DFT along the closed axes;
- :func:`inverse` ``U = Phi C`` is the transposed operation divided by
  ``sqrt(M)``.

**Coefficient layout.** The coefficients have the layout of the field:
``(*shape, C)`` for a gridded field, ``(N, C)`` (C-order rows) for a flat one.
Entry ``[k_0, ..., k_{d-1}, c]`` belongs to the mode with per-axis indices
``k_a``: the DCT index on an open axis; on a closed axis ``k = 0`` is the
constant mode, ``k = 2j - 1`` the cosine and ``k = 2j`` the sine of frequency
``j``, and ``k = N_a - 1`` the Nyquist mode when ``N_a`` is even (the
"half-complex" packing of FFTPACK). :meth:`Lattice.omega2_grid
<modalmotion.core.lattice.Lattice.omega2_grid>` gives ``omega^2`` in the
same layout. Cost ``O(N log N)``; no ``N x N`` or ``N x p`` matrix is formed.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np
import scipy.fft

from modalmotion._typing import FloatArray, IntArray
from modalmotion.core._chain import axis_vectors
from modalmotion.core._validate import as_field
from modalmotion.core.ordering import mode_order
from modalmotion.errors import InputError

if TYPE_CHECKING:
    from modalmotion.core.lattice import Lattice

__all__ = [
    "forward",
    "inverse",
    "mode_energy",
    "project",
    "reconstruct",
    "truncation_error",
]

_SQRT2 = math.sqrt(2.0)


def _grid(lattice: Lattice, name: str, field: Any) -> tuple[FloatArray, bool]:
    """Field as a read-only ``(*shape, C)`` array, and whether it came in gridded."""
    arr = np.asarray(field)
    gridded = arr.ndim == lattice.ndim + 1 and lattice.ndim > 1
    flat = as_field(name, field, n_nodes=lattice.n_nodes, grid_shape=lattice.shape)
    return flat.reshape(*lattice.shape, flat.shape[-1]), gridded


def _rdft_pack(x: FloatArray, axis: int, *, owned: bool) -> FloatArray:
    """Orthonormal real DFT along ``axis``, packed: const, (cos, sin) pairs, Nyquist.

    The (cos, sin) pair of frequency ``j`` is ``sqrt(2) (Re X_j, -Im X_j)``
    of the orthonormal ``rfft``. With ``owned=True`` the caller gives up ``x``,
    whose buffer then receives the result.
    """
    n = x.shape[axis]
    spectrum = np.moveaxis(
        scipy.fft.rfft(x, axis=axis, norm="ortho", overwrite_x=owned), axis, 0
    )
    out = x if owned else np.empty(x.shape)  # an owned input is free once transformed
    o = np.moveaxis(out, axis, 0)
    h = (n - 1) // 2
    o[0] = spectrum[0].real
    np.multiply(spectrum[1 : h + 1].real, _SQRT2, out=o[1 : 2 * h : 2])
    np.multiply(spectrum[1 : h + 1].imag, -_SQRT2, out=o[2 : 2 * h + 1 : 2])
    if n % 2 == 0 and n > 1:
        o[n - 1] = spectrum[n // 2].real
    return out


def _rdft_unpack(c: FloatArray, axis: int) -> FloatArray:
    """Inverse of :func:`_rdft_pack` along ``axis``."""
    n = c.shape[axis]
    src = np.moveaxis(c, axis, 0)
    shape = list(c.shape)
    shape[axis] = n // 2 + 1
    spectrum = np.empty(shape, dtype=np.complex128)
    s = np.moveaxis(spectrum, axis, 0)
    h = (n - 1) // 2
    s[0] = src[0]
    np.multiply(src[1 : 2 * h : 2], 1.0 / _SQRT2, out=s[1 : h + 1].real)
    np.multiply(src[2 : 2 * h + 1 : 2], -1.0 / _SQRT2, out=s[1 : h + 1].imag)
    if n % 2 == 0 and n > 1:
        s[n // 2] = src[n - 1]
    return np.asarray(
        scipy.fft.irfft(spectrum, n=n, axis=axis, norm="ortho", overwrite_x=True)
    )


def forward(lattice: Lattice, field: Any) -> FloatArray:
    """All modal coefficients ``Phi^T M U`` of a nodal field.

    Parameters
    ----------
    lattice : Lattice
        The lattice whose analytic modes are used.
    field : array_like, shape (N, C) or lattice.shape + (C,)
        Nodal field, usually displacements ``(N, 3)`` in mm. Not modified.

    Returns
    -------
    ndarray of float64, same shape as ``field``
        Coefficients in the layout of the module notes.

    Examples
    --------
    >>> from modalmotion import Lattice
    >>> lat = Lattice.chain(4, closed=False)
    >>> (forward(lat, np.ones((4, 1))).round(12) + 0.0).ravel().tolist()  # no -0.0
    [2.0, 0.0, 0.0, 0.0]
    """
    x, gridded = _grid(lattice, "field", field)
    open_axes = [a for a in range(lattice.ndim) if not lattice.closed[a]]
    closed_axes = [a for a in range(lattice.ndim) if lattice.closed[a]]
    # Every step writes a new array (ndim >= 1), so the input is never touched.
    out = x
    if open_axes:
        out = np.asarray(scipy.fft.dctn(x, type=2, axes=open_axes, norm="ortho"))
    for a in closed_axes:
        out = _rdft_pack(out, a, owned=out is not x)
    if lattice.mass != 1.0:
        np.multiply(out, math.sqrt(lattice.mass), out=out)
    return out if gridded else out.reshape(lattice.n_nodes, -1)


def inverse(lattice: Lattice, coefficients: Any) -> FloatArray:
    """Nodal field ``U = Phi C`` from all modal coefficients (inverse of ``forward``).

    Parameters
    ----------
    lattice : Lattice
        The lattice whose analytic modes are used.
    coefficients : array_like, shape (N, C) or lattice.shape + (C,)
        Coefficients in the layout of the module notes. Not modified.

    Returns
    -------
    ndarray of float64, same shape as ``coefficients``
        The nodal field.
    """
    c, gridded = _grid(lattice, "coefficients", coefficients)
    open_axes = [a for a in range(lattice.ndim) if not lattice.closed[a]]
    closed_axes = [a for a in range(lattice.ndim) if lattice.closed[a]]
    out = c
    for a in closed_axes:
        out = _rdft_unpack(out, a)
    if open_axes:
        out = np.asarray(
            scipy.fft.idctn(
                out, type=2, axes=open_axes, norm="ortho", overwrite_x=out is not c
            )
        )
    if lattice.mass != 1.0:
        np.divide(out, math.sqrt(lattice.mass), out=out)
    return out if gridded else out.reshape(lattice.n_nodes, -1)


def _check_wavenumbers(lattice: Lattice, wavenumbers: Any) -> tuple[IntArray, ...]:
    k = np.asarray(wavenumbers)
    if (
        k.ndim != 2
        or k.shape[1] != lattice.ndim
        or not np.issubdtype(k.dtype, np.integer)
    ):
        raise InputError(
            f"wavenumbers of shape {k.shape} and dtype {k.dtype} must be integers of "
            f"shape (p, {lattice.ndim})"
        )
    if k.size and (np.any(k < 0) or np.any(k >= np.asarray(lattice.shape))):
        raise InputError(
            f"wavenumbers must lie in 0..shape-1 per axis, shape={lattice.shape}"
        )
    return tuple(np.asarray(k[:, a], dtype=np.int64) for a in range(lattice.ndim))


def project(lattice: Lattice, field: Any, wavenumbers: Any) -> FloatArray:
    """Amplitudes of a field on selected modes (truncated projection).

    Parameters
    ----------
    lattice : Lattice
        The lattice.
    field : array_like, shape (N, C) or lattice.shape + (C,)
        Nodal field.
    wavenumbers : array_like of int, shape (p, d)
        Per-axis indices of the modes (as in ``ModeSet.wavenumbers``).

    Returns
    -------
    ndarray of float64, shape (p, C)
        ``Phi_p^T M U``.

    Notes
    -----
    Two exact methods, picked by their operation counts: the full
    :func:`forward` transform (``~5 N log2 N`` per component) followed by a
    gather, or a separable contraction axis by axis (``~2 N u`` per
    component, ``u`` the number of distinct indices on axis 0; for the
    lowest p modes of a 2D lattice ``u`` is about ``sqrt(p)``). Neither
    forms an ``N x p`` matrix.
    """
    index = _check_wavenumbers(lattice, wavenumbers)
    if _prefer_separable(lattice, index):
        x, _ = _grid(lattice, "field", field)
        return _separable_project(lattice, x, index)
    coefficients, _ = _grid(lattice, "coefficients", forward(lattice, field))
    return np.ascontiguousarray(coefficients[index])


def _prefer_separable(lattice: Lattice, index: tuple[IntArray, ...]) -> bool:
    """Whether the separable contraction costs fewer operations than the FFT."""
    distinct_first = np.unique(index[0]).size
    return bool(2 * distinct_first < 5 * math.log2(max(lattice.n_nodes, 2)))


def _separable_project(
    lattice: Lattice, x: FloatArray, index: tuple[IntArray, ...]
) -> FloatArray:
    """``Phi_p^T M U`` by contracting one axis at a time (mode prefixes shared).

    After axis ``a`` the partial sums are indexed by the distinct prefixes
    ``(k_0, ..., k_a)`` of the requested modes; each prefix group is one
    matrix product of the per-axis vectors with the partial sum it extends.
    """
    c = x.shape[-1]
    partial = x.reshape(1, *lattice.shape, c)  # one group: the empty prefix
    group = np.zeros(index[0].size, dtype=np.int64)  # prefix group of each mode
    for a, n in enumerate(lattice.shape):
        keys = group * n + index[a]
        unique_keys, inverse = np.unique(keys, return_inverse=True)
        parents, ks = unique_keys // n, unique_keys % n
        vectors = axis_vectors(n, ks, closed=lattice.closed[a])  # (n, n_prefixes)
        rest = partial.shape[2:]
        out = np.empty((unique_keys.size, *rest))
        for g in np.unique(parents):
            members = np.flatnonzero(parents == g)
            block = partial[g].reshape(n, -1)
            out[members] = (vectors[:, members].T @ block).reshape(members.size, *rest)
        partial, group = out, inverse.ravel()
    return np.ascontiguousarray(partial[group] * math.sqrt(lattice.mass))


def reconstruct(lattice: Lattice, amplitudes: Any, wavenumbers: Any) -> FloatArray:
    """Nodal field from the amplitudes of selected modes.

    Parameters
    ----------
    lattice : Lattice
        The lattice.
    amplitudes : array_like, shape (p, C)
        Amplitude of each selected mode, per component.
    wavenumbers : array_like of int, shape (p, d)
        Per-axis indices of the modes, all distinct.

    Returns
    -------
    ndarray of float64, shape (N, C)
        ``Phi_p q``, by the separable synthesis or the full :func:`inverse`
        (whichever costs fewer operations, as in :func:`project`).
    """
    index = _check_wavenumbers(lattice, wavenumbers)
    p = index[0].size
    q = as_field("amplitudes", amplitudes, n_nodes=p)
    if np.unique(np.ravel_multi_index(index, lattice.shape)).size != p:
        raise InputError(
            "wavenumbers name the same mode twice; each row must be distinct"
        )
    if _prefer_separable(lattice, index):
        return _separable_reconstruct(lattice, q, index)
    full = np.zeros((*lattice.shape, q.shape[1]))
    full[index] = q
    return inverse(lattice, full.reshape(lattice.n_nodes, -1))


def _separable_reconstruct(
    lattice: Lattice, q: FloatArray, index: tuple[IntArray, ...]
) -> FloatArray:
    """``Phi_p q`` by expanding one axis at a time, last axis first.

    The transpose of :func:`_separable_project`: partial fields indexed by
    the distinct prefixes ``(k_0, ..., k_a)`` are expanded along axis ``a``
    and summed into their parent prefix, one matrix product per parent.
    """
    keys = np.zeros(index[0].size, dtype=np.int64)
    for a, n in enumerate(lattice.shape):
        keys = keys * n + index[a]
    unique_keys, inverse_of = np.unique(keys, return_inverse=True)
    partial: FloatArray = np.zeros((unique_keys.size, q.shape[1]))
    partial[inverse_of.ravel()] = q / math.sqrt(lattice.mass)
    for a in range(lattice.ndim - 1, -1, -1):
        n = lattice.shape[a]
        parents, ks = unique_keys // n, unique_keys % n
        unique_parents, parent_of = np.unique(parents, return_inverse=True)
        parent_of = parent_of.ravel()
        vectors = axis_vectors(n, ks, closed=lattice.closed[a])  # (n, n_prefixes)
        rest = partial.shape[1:]
        expanded = np.empty((unique_parents.size, n, *rest))
        for g in range(unique_parents.size):
            members = np.flatnonzero(parent_of == g)
            block = partial[members].reshape(members.size, -1)
            expanded[g] = (vectors[:, members] @ block).reshape(n, *rest)
        partial, unique_keys = expanded, unique_parents
    return np.ascontiguousarray(partial[0].reshape(lattice.n_nodes, q.shape[1]))


def mode_energy(lattice: Lattice, field: Any) -> FloatArray:
    """Share of the field's mass-weighted squared norm carried by each mode.

    Parameters
    ----------
    lattice : Lattice
        The lattice.
    field : array_like, shape (N, C) or lattice.shape + (C,)
        Nodal field.

    Returns
    -------
    ndarray of float64, shape lattice.shape
        ``sum_c C[k, c]^2`` in the coefficient layout; the total equals
        ``sum(M U * U)`` (Parseval). The strain energy of mode ``k`` is
        ``0.5 * omega2_grid()[k] * mode_energy()[k]``.
    """
    c, _ = _grid(lattice, "coefficients", forward(lattice, field))
    return np.asarray(np.einsum("...c,...c->...", c, c), dtype=np.float64)


def truncation_error(lattice: Lattice, field: Any) -> FloatArray:
    """Relative reconstruction error of a field from its lowest ``p`` modes, all p.

    Parameters
    ----------
    lattice : Lattice
        The lattice.
    field : array_like, shape (N, C) or lattice.shape + (C,)
        Nodal field, not all zero.

    Returns
    -------
    ndarray of float64, shape (N + 1,)
        Entry ``p`` is ``|U - Phi_p Phi_p^T M U|_M / |U|_M`` (equal to the
        relative RMS error, since ``M = m I``) when the ``p`` lowest modes are
        kept, in the order of :func:`~modalmotion.core.modes.mode_order`;
        entry 0 is 1 and entry N is 0.
    """
    # M = m I: the relative error does not depend on m (taken out: no overflow)
    u = np.asarray(field, dtype=np.float64) / math.sqrt(lattice.mass)
    energy = mode_energy(lattice, u).ravel()
    total = float(energy.sum())
    if total == 0.0:
        raise InputError("field is zero everywhere; its relative error is undefined")
    if not math.isfinite(total):
        raise InputError(
            "field's squared norm is not finite in float64 (values too large or "
            "not finite); rescale it"
        )
    order, _ = mode_order(lattice)
    tail = np.concatenate((np.cumsum(energy[order][::-1])[::-1], [0.0]))
    return np.sqrt(np.maximum(tail / total, 0.0))
