r"""Numerical modes of any spring graph: the reference and fallback eigensolver.

:func:`numeric_modes` solves :math:`K \phi = \omega^2 M \phi` for the lowest
modes of assembled matrices (a lattice's, or a triangle mesh's edge graph
from :func:`~modalmotion.core.assembly.spring_matrices`) and returns the same
:class:`~modalmotion.core.modes.ModeSet` as the analytic solver.

ARPACK in shift-invert mode can silently miss one copy of a degenerate
eigenvalue (seen on cylinder lattices, ``docs/conventions.md``). The solver
therefore checks its own result: residuals, mass-orthonormality, and the
completeness of the set by Sylvester's law of inertia (the number of
eigenvalues below a threshold in the gap above the last requested cluster
equals the number of negative pivots of an ``LDL^T`` factorisation of
``K - tau M``). When a check fails it widens the search subspace (a new
Lanczos run from another start vector, merged by Rayleigh-Ritz) and, if it
still cannot vouch for the result, raises :class:`~modalmotion.errors.NumericalError`.
"""

from __future__ import annotations

import warnings
from typing import Any, Literal

import numpy as np
import scipy.linalg
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from modalmotion._typing import FloatArray
from modalmotion.core._validate import as_count, check_fits_in_memory
from modalmotion.core.modes import MatrixModes, ModeSet
from modalmotion.core.ordering import _cluster_ids, cluster_sizes
from modalmotion.errors import InputError, NumericalError

__all__ = ["count_eigenvalues_below", "numeric_modes"]

#: Matrices at most this size are solved densely by LAPACK (``scipy.linalg.eigh``).
DENSE_BELOW = 2000

_RESIDUAL_TOL = 1e-8
_ORTHO_TOL = 1e-8


def _as_sparse(name: str, a: Any) -> sp.csr_array:
    try:
        out = sp.csr_array(a, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a square numeric matrix") from None
    if out.ndim != 2 or out.shape[0] != out.shape[1]:
        raise InputError(f"{name} has shape {out.shape}; it must be square (N, N)")
    if not np.all(np.isfinite(out.data)):
        raise InputError(f"{name} has non-finite entries")
    asym = abs(out - out.T).max() if out.nnz else 0.0
    if asym > 1e-12 * max(abs(out).max() if out.nnz else 0.0, 1e-300):
        raise InputError(f"{name} is not symmetric (largest |A - A^T| = {asym:.3g})")
    return out


def count_eigenvalues_below(stiffness: Any, mass: Any, tau: float) -> int | None:
    """Number of eigenvalues of ``K phi = lambda M phi`` below ``tau``.

    Sylvester's law of inertia: the count equals the number of negative
    pivots of ``P (K - tau M) P^T = L D L^T``. The factorisation is SuperLU's
    with a symmetric fill-reducing ordering and no pivoting.

    Parameters
    ----------
    stiffness, mass : sparse matrix, shape (N, N)
        Symmetric ``K`` and symmetric positive definite ``M``.
    tau : float
        The threshold; it should not be an eigenvalue.

    Returns
    -------
    int or None
        The count, or None when the factorisation needed pivoting (the pivot
        signs then say nothing about the inertia).
    """
    a = sp.csc_array(stiffness - tau * mass)
    try:
        lu = spla.splu(
            a,
            permc_spec="MMD_AT_PLUS_A",
            diag_pivot_thresh=0.0,
            options={"SymmetricMode": True},
        )
    except RuntimeError:  # exactly singular: tau is an eigenvalue
        return None
    if not np.array_equal(lu.perm_r, lu.perm_c):
        return None
    return int(np.count_nonzero(lu.U.diagonal() < 0.0))


def _rayleigh_ritz(
    k: sp.csr_array, m: sp.csr_array, basis: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """Ritz pairs of (K, M) on the span of ``basis`` (rank-revealing basis)."""
    gram = basis.T @ (m @ basis)
    s, w = scipy.linalg.eigh(gram)
    keep = s > 1e-10 * s.max()
    q = basis @ (w[:, keep] / np.sqrt(s[keep]))
    h = q.T @ (k @ q)
    vals, vecs = scipy.linalg.eigh((h + h.T) / 2)
    return np.asarray(vals), np.asarray(q @ vecs)


def numeric_modes(
    stiffness: Any,
    mass: Any,
    n_modes: int,
    *,
    dense_below: int = DENSE_BELOW,
    on_unverified: Literal["raise", "warn"] = "raise",
    rng: np.random.Generator | int | None = None,
    max_attempts: int = 4,
) -> ModeSet:
    r"""Lowest modes of ``K phi = omega^2 M phi`` for assembled matrices.

    Parameters
    ----------
    stiffness : sparse or dense matrix, shape (N, N)
        Symmetric positive semi-definite stiffness ``K`` (rigid modes allowed).
    mass : sparse or dense matrix, shape (N, N)
        Symmetric positive definite mass ``M``.
    n_modes : int
        Number of modes ``p``, in ``1..N``.
    dense_below : int, default 2000
        Use LAPACK's dense ``eigh`` when ``N <= dense_below``; above it,
        ARPACK's ``eigsh`` in shift-invert mode with a shift below zero.
    on_unverified : {"raise", "warn"}, default "raise"
        What to do when the result fails its own checks after every attempt.
    rng : numpy.random.Generator, int or None
        Source of the Lanczos start vectors (seeded for repeatable results).
    max_attempts : int, default 4
        Lanczos runs merged before giving up.

    Returns
    -------
    ModeSet
        Explicit mass-orthonormal ``vectors (N, p)``, ``omega2 (p,)``
        ascending, ``wavenumbers`` of shape ``(p, 0)``, the ``multiplicity``
        of each mode's cluster (numerical clusters: eigenvalues within
        ``1e-9 * |K|`` of each other), and the largest relative
        ``residual``.

    Raises
    ------
    InputError
        If the matrices are not square, symmetric and finite of one size,
        or ``n_modes`` is outside ``1..N``.
    NumericalError
        If residuals, orthonormality or the inertia count fail after
        ``max_attempts`` runs (with ``on_unverified="raise"``).

    Examples
    --------
    >>> from modalmotion import Lattice
    >>> lat = Lattice.torus(6, 6)
    >>> modes = numeric_modes(lat.stiffness_matrix(), lat.mass_matrix(), 5)
    >>> omega2 = modes.omega2.round(10) + 0.0  # + 0.0 turns a rounded -0.0 into 0.0
    >>> omega2.tolist(), modes.multiplicity.tolist()
    ([0.0, 1.0, 1.0, 1.0, 1.0], [1, 4, 4, 4, 4])
    """
    k = _as_sparse("stiffness", stiffness)
    m = _as_sparse("mass", mass)
    if k.shape != m.shape:
        raise InputError(f"stiffness {k.shape} and mass {m.shape} differ in shape")
    n = k.shape[0]
    p = as_count("n_modes", n_modes, low=1, high=n)
    if np.any(m.diagonal() <= 0):
        raise InputError(
            "mass has a non-positive diagonal entry; M must be positive definite"
        )
    scale = float(abs(k).sum(axis=1).max() / m.diagonal().min()) or 1.0
    atol = 1e-9 * scale
    gen = np.random.default_rng(rng)

    def finish(vals: FloatArray, vecs: FloatArray, verified: bool, why: str) -> ModeSet:
        order = np.argsort(vals, kind="stable")
        vals, vecs = vals[order], vecs[:, order]
        resid = np.linalg.norm(k @ vecs[:, :p] - (m @ vecs[:, :p]) * vals[:p], axis=0)
        norms = np.linalg.norm(vecs[:, :p], axis=0)
        residual = float((resid / (scale * np.maximum(norms, 1e-300))).max())
        if not verified:
            message = f"numeric_modes cannot vouch for the lowest {p} modes: {why}"
            if on_unverified == "raise":
                raise NumericalError(message)
            warnings.warn(message, RuntimeWarning, stacklevel=3)
        sizes = cluster_sizes(vals, atol=atol)
        ids = _cluster_ids(vals, atol)
        return MatrixModes(
            omega2=np.ascontiguousarray(vals[:p]),
            wavenumbers=np.zeros((p, 0), dtype=np.int64),
            multiplicity=np.ascontiguousarray(sizes[:p]),
            cuts_cluster=bool(p < vals.size and ids[p] == ids[p - 1]),
            mass_matrix=m,
            residual=residual,
            explicit_vectors=np.ascontiguousarray(vecs[:, :p]),
        )

    if n <= dense_below or p >= n - 1:  # ARPACK needs p < N - 1
        check_fits_in_memory(
            3 * 8 * n * n, f"a dense {n} x {n} eigenproblem", "ask for fewer modes"
        )
        vals, vecs = scipy.linalg.eigh(k.toarray(), m.toarray())
        return finish(np.asarray(vals), np.asarray(vecs), True, "")

    extra = max(8, p // 2)
    want = min(n - 1, p + extra)
    sigma = -1e-6 * scale
    basis: FloatArray | None = None
    why = ""
    for _attempt in range(max_attempts):
        v0 = gen.standard_normal(n)
        vals, vecs = spla.eigsh(k, k=want, M=m, sigma=sigma, which="LM", v0=v0)
        if basis is not None:
            vals, vecs = _rayleigh_ritz(k, m, np.hstack((basis, vecs)))
        order = np.argsort(vals, kind="stable")
        vals, vecs = np.asarray(vals[order]), np.asarray(vecs[:, order])
        basis = vecs
        ids = _cluster_ids(vals, atol)
        end = int(np.searchsorted(ids, ids[p - 1], side="right"))
        if end >= vals.size:  # the last cluster may go on past what we computed
            if want >= n - 1:
                why = "the last cluster reaches the end of the computable spectrum"
                break
            want = min(n - 1, want + extra)
            why = "the last cluster was not closed"
            continue
        resid = np.linalg.norm(
            k @ vecs[:, :end] - (m @ vecs[:, :end]) * vals[:end], axis=0
        )
        gram = vecs[:, :end].T @ (m @ vecs[:, :end])
        tau = 0.5 * (vals[end - 1] + vals[end])
        count = count_eigenvalues_below(k, m, tau)
        if resid.max() > _RESIDUAL_TOL * scale:
            why = f"residual {resid.max() / scale:.2e} above {_RESIDUAL_TOL:.0e}"
        elif np.abs(gram - np.eye(end)).max() > _ORTHO_TOL:
            why = "the vectors are not mass-orthonormal"
        elif count is None:
            why = "the inertia count needed pivoting"
            break
        elif count != end:
            why = (
                f"the inertia count finds {count} eigenvalues below {tau:.6g}, "
                f"the Lanczos runs found {end}"
            )
        else:
            return finish(vals, vecs, True, "")
        want = min(n - 1, max(want, count or 0) + extra)
    assert basis is not None
    return finish(vals, vecs, False, why)
