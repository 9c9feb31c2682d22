r"""Dispersion relations ``omega(k)`` of lattices (report sections 5-6, Figures 1-2).

A chain of masses ``M`` and springs ``K`` at spacing ``a`` carries plane waves
of wave number ``k`` with :math:`\omega(k) = 2\sqrt{K/M}\,|\sin(k a / 2)|`
(report eq. 16). The allowed wave numbers are discrete: on a closed chain
(Born-von Karman) :math:`k_p = 2\pi p / (N a)` for ``p`` in the first
Brillouin zone (``-N/2 < p <= N/2``), on an open chain
:math:`k_p = \pi p / (N a)` for ``p = 0..N-1``. Along axis ``a`` of a 2D or
3D lattice the modes whose other indices are 0 follow the same curve with
that axis' stiffness.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from modalmotion._typing import FloatArray, IntArray
from modalmotion.core._chain import spring_scale
from modalmotion.core._validate import as_count, as_positive, check_fits_in_memory

if TYPE_CHECKING:
    from modalmotion.core.lattice import Lattice

__all__ = [
    "DispersionCurve",
    "allowed_wavenumbers",
    "chain_omega",
    "dispersion_along_axis",
]


def chain_omega(
    wavenumber: Any, *, stiffness: float = 1.0, mass: float = 1.0, spacing: float = 1.0
) -> FloatArray:
    """Angular frequency of a wave of wave number ``k`` on a chain.

    Parameters
    ----------
    wavenumber : array_like of float
        Wave numbers ``k`` in rad per unit length.
    stiffness, mass : float
        Spring stiffness ``K`` and node mass ``M``.
    spacing : float
        Node spacing ``a`` (the unit length of ``k``).

    Returns
    -------
    ndarray of float64, same shape as ``wavenumber``
        ``2 sqrt(K/M) |sin(k a / 2)|``.

    Examples
    --------
    >>> float(chain_omega(np.pi))
    2.0
    """
    k = np.asarray(wavenumber, dtype=np.float64)
    c = 2.0 * math.sqrt(spring_scale(stiffness, mass))
    return np.asarray(c * np.abs(np.sin(0.5 * k * as_positive("spacing", spacing))))


def allowed_wavenumbers(
    n: int, *, closed: bool, spacing: float = 1.0
) -> tuple[IntArray, FloatArray]:
    """Allowed wave numbers of a chain of ``n`` nodes.

    Returns
    -------
    p : ndarray of int64, shape (n,)
        The report's integer index: ``-n/2 < p <= n/2`` (closed, the first
        Brillouin zone, ascending) or ``0..n-1`` (open).
    k : ndarray of float64, shape (n,)
        ``2 pi p / (n a)`` (closed) or ``pi p / (n a)`` (open).

    Examples
    --------
    >>> allowed_wavenumbers(6, closed=True)[0].tolist()
    [-2, -1, 0, 1, 2, 3]
    """
    n = as_count("n", n)
    a = as_positive("spacing", spacing)
    check_fits_in_memory(
        8 * 6 * n, f"the {n:,} wave numbers of a chain", "use fewer nodes"
    )
    if closed:
        p = np.arange(-((n - 1) // 2), n // 2 + 1, dtype=np.int64)
        return p, np.asarray(2.0 * np.pi * p / (n * a), dtype=np.float64)
    p = np.arange(n, dtype=np.int64)
    return p, np.asarray(np.pi * p / (n * a), dtype=np.float64)


@dataclass(frozen=True)
class DispersionCurve:
    """The dispersion relation along one axis of a lattice.

    Attributes
    ----------
    axis : int
        The lattice axis.
    closed : bool
        Whether that axis is periodic.
    k : ndarray of float64, shape (n_points,)
        Dense wave numbers over the first Brillouin zone ``[-pi/a, pi/a]``
        (closed) or ``[0, pi/a]`` (open), rad per unit length.
    omega : ndarray of float64, shape (n_points,)
        ``omega(k)`` of the continuous relation.
    k_modes : ndarray of float64, shape (n_axis,)
        The allowed wave numbers of the lattice's modes along the axis.
    omega_modes : ndarray of float64, shape (n_axis,)
        Their angular frequencies (equal to the analytic eigenvalues).
    """

    axis: int
    closed: bool
    k: FloatArray
    omega: FloatArray
    k_modes: FloatArray
    omega_modes: FloatArray


def dispersion_along_axis(
    lattice: Lattice, axis: int, *, spacing: float = 1.0, n_points: int = 401
) -> DispersionCurve:
    """Dispersion curve of a lattice along one axis.

    Parameters
    ----------
    lattice : Lattice
        The lattice.
    axis : int
        Axis in ``0..d-1``.
    spacing : float, default 1.0
        Node spacing along that axis (mm), the unit of the wave numbers.
    n_points : int, default 401
        Samples of the continuous curve.

    Returns
    -------
    DispersionCurve
        The continuous relation and the lattice's discrete modes on it.
    """
    a = as_count("axis", axis, low=0, high=lattice.ndim - 1)
    npts = as_count("n_points", n_points, low=2)
    h = as_positive("spacing", spacing)
    closed = lattice.closed[a]
    n = lattice.shape[a]
    k_max = np.pi / h
    k = np.linspace(-k_max if closed else 0.0, k_max, npts)
    kw = {"stiffness": lattice.stiffness[a], "mass": lattice.mass, "spacing": h}
    _, k_modes = allowed_wavenumbers(n, closed=closed, spacing=h)
    return DispersionCurve(
        axis=a,
        closed=closed,
        k=k,
        omega=chain_omega(k, **kw),
        k_modes=k_modes,
        omega_modes=chain_omega(k_modes, **kw),
    )
