r"""Assembled sparse operators: the numerical reference for the analytic modes.

``K = sum_a I (x) ... (x) K_a L_a (x) ... (x) I`` (a Kronecker sum of chain
Laplacians in C node order) and the lumped mass ``M = m I``; plus the same
matrices for any spring graph given by its edges (for instance the edges of
a triangle mesh), whose modes :func:`~modalmotion.core.numeric.numeric_modes`
computes.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
import scipy.sparse as sp

from modalmotion.core._validate import as_count, as_positive
from modalmotion.errors import InputError

if TYPE_CHECKING:
    from modalmotion.core.lattice import Lattice

__all__ = ["chain_laplacian", "mass_matrix", "spring_matrices", "stiffness_matrix"]


def chain_laplacian(n: int, *, closed: bool) -> sp.csr_array:
    """Graph Laplacian ``L`` of a chain of ``n`` nodes, shape ``(n, n)``.

    Open: ``n - 1`` unit springs (free ends). Closed: ``n`` springs with node
    ``n - 1`` tied to node 0 (for ``n = 2`` two parallel springs, for
    ``n = 1`` none).

    Examples
    --------
    >>> chain_laplacian(3, closed=True).toarray().tolist()
    [[2.0, -1.0, -1.0], [-1.0, 2.0, -1.0], [-1.0, -1.0, 2.0]]
    """
    n = as_count("n", n)
    a = np.arange(n - 1)
    heads, tails = a, a + 1
    if closed and n > 1:
        heads, tails = np.append(heads, n - 1), np.append(tails, 0)
    return _laplacian_from_edges(n, heads, tails, np.ones(heads.size))


def _laplacian_from_edges(n: int, heads: Any, tails: Any, weights: Any) -> sp.csr_array:
    heads = np.asarray(heads, dtype=np.int64)
    tails = np.asarray(tails, dtype=np.int64)
    w = np.asarray(weights, dtype=np.float64)
    rows = np.concatenate((heads, tails, heads, tails))
    cols = np.concatenate((heads, tails, tails, heads))
    vals = np.concatenate((w, w, -w, -w))
    return sp.coo_array((vals, (rows, cols)), shape=(n, n)).tocsr()


def stiffness_matrix(lattice: Lattice) -> sp.csr_array:
    """Stiffness matrix ``K`` of a lattice, ``N x N`` CSR (C node order).

    Parameters
    ----------
    lattice : Lattice
        The lattice.

    Returns
    -------
    scipy.sparse.csr_array of float64, shape (N, N)
        ``K`` acting on one displacement component.
    """
    n = lattice.n_nodes
    total = sp.csr_array((n, n))
    for a, size in enumerate(lattice.shape):
        left = int(np.prod(lattice.shape[:a], dtype=np.int64))
        right = int(np.prod(lattice.shape[a + 1 :], dtype=np.int64))
        term = sp.kron(
            sp.kron(
                sp.eye_array(left), chain_laplacian(size, closed=lattice.closed[a])
            ),
            sp.eye_array(right),
        )
        total = total + lattice.stiffness[a] * term
    return sp.csr_array(total)


def mass_matrix(lattice: Lattice) -> sp.csr_array:
    """Lumped mass matrix ``M = m I`` of a lattice, ``N x N`` CSR."""
    return sp.csr_array(lattice.mass * sp.eye_array(lattice.n_nodes, format="csr"))


def spring_matrices(
    edges: Any,
    n_nodes: int,
    *,
    stiffness: Any = 1.0,
    mass: Any = 1.0,
) -> tuple[sp.csr_array, sp.csr_array]:
    """Stiffness and mass matrices of a general spring graph.

    Parameters
    ----------
    edges : array_like of int, shape (E, 2)
        Node pairs joined by a spring (each pair once; no self loops).
    n_nodes : int
        Number of nodes ``N``.
    stiffness : float or array_like, shape (E,)
        Spring stiffness, one number or one per edge, each ``> 0``.
    mass : float or array_like, shape (N,)
        Node mass, one number or one per node, each ``> 0``.

    Returns
    -------
    K, M : scipy.sparse.csr_array, shape (N, N)
        ``K`` the weighted graph Laplacian, ``M`` the diagonal mass matrix.
    """
    n = as_count("n_nodes", n_nodes)
    e = np.asarray(edges)
    if e.ndim != 2 or e.shape[1] != 2 or not np.issubdtype(e.dtype, np.integer):
        raise InputError(f"edges of shape {e.shape} must be integers of shape (E, 2)")
    if e.size and (e.min() < 0 or e.max() >= n):
        raise InputError(f"edges name node {int(e.max())}; nodes are 0..{n - 1}")
    if np.any(e[:, 0] == e[:, 1]):
        raise InputError(
            f"edge {e[e[:, 0] == e[:, 1]][0].tolist()} joins a node to itself"
        )
    k = np.broadcast_to(np.asarray(stiffness, dtype=np.float64), (e.shape[0],))
    m = np.broadcast_to(np.asarray(mass, dtype=np.float64), (n,))
    for name, values in (("stiffness", k), ("mass", m)):
        bad = ~(np.isfinite(values) & (values > 0))
        if np.any(bad):
            as_positive(f"{name}[{int(np.argmax(bad))}]", values[bad][0])
    stiff = _laplacian_from_edges(n, e[:, 0], e[:, 1], k)
    return stiff, sp.csr_array(sp.diags_array(m, format="csr"))
