"""One axis of a lattice: the 1-D spring chain's eigenvalues and vectors.

The formulas every layer above builds on (``docs/mathematics.md``): an open
axis (free ends) has the DCT-II basis, a closed axis (periodic) the real DFT
basis; see :mod:`modalmotion.core.modes` for the statement in full.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core._validate import as_count, as_positive
from modalmotion.errors import InputError

__all__ = ["axis_omega2", "axis_vectors"]


def spring_scale(stiffness: float, mass: float) -> float:
    """``K / M``, checked: both finite and > 0, the ratio at most 1e150.

    Frequencies, their squares and their products with time steps must stay
    finite in float64.
    """
    k, m = as_positive("stiffness", stiffness), as_positive("mass", mass)
    if k > 1e150 * m:
        raise InputError(
            f"stiffness / mass = {k:.3g} / {m:.3g} is over 1e150 (float64 "
            "overflow); rescale the units"
        )
    return k / m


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
    scale = spring_scale(stiffness, mass)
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
