"""Modal analysis of a tracked (or true) motion: how many modes describe it.

For node trajectories ``X_t`` of a lattice surface, ``U_t = X_t - X_0`` is
projected on all modes of the lattice by the fast transform; the energy of
mode ``k`` is ``sum_t sum_c C_t[k, c]^2`` (the modes are orthonormal, so the
energies add up to ``sum_t |U_t|^2``). Sorting the modes by frequency (the
order of :func:`~modalmotion.core.modes.mode_order`) gives the cumulative
energy and the reconstruction error as functions of ``p``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core import Lattice, mode_order
from modalmotion.errors import InputError

__all__ = ["MotionSpectrum", "embedded_spectrum", "motion_spectrum"]


@dataclass(frozen=True, eq=False)
class MotionSpectrum:
    """Energy of a motion per mode, in ascending frequency order.

    Attributes
    ----------
    energy : ndarray, shape (N,)
        Energy of each mode (mm^2, summed over frames and components).
    cumulative : ndarray, shape (N + 1,)
        Fraction of the total energy in the lowest ``p`` modes, ``p = 0..N``.
    rms_error_mm : ndarray, shape (N + 1,)
        RMS reconstruction error (mm over nodes, frames and components) with
        the lowest ``p`` modes.
    rms_displacement_mm : float
        RMS of the displacement itself.
    wavenumbers : ndarray, shape (N, 2)
        Per-axis indices of the modes in that order.
    """

    energy: FloatArray
    cumulative: FloatArray
    rms_error_mm: FloatArray
    rms_displacement_mm: float
    wavenumbers: Any

    def modes_for(self, fraction: float) -> int:
        """Smallest ``p`` whose modes carry at least ``fraction`` of the energy.

        ``len(energy) + 1`` when even all the modes of the spectrum carry
        less (an embedded spectrum of fewer modes than the motion needs).
        """
        if not 0.0 < fraction <= 1.0:
            raise InputError(f"fraction={fraction!r} must lie in (0, 1]")
        reached = self.cumulative >= fraction - 1e-12
        return int(np.argmax(reached)) if reached.any() else len(self.cumulative)


def motion_spectrum(lattice: Lattice, nodes: Any) -> MotionSpectrum:
    """Modal energy spectrum of node trajectories ``(T, N, 3)`` relative to frame 0."""
    x = np.asarray(nodes, dtype=np.float64)
    if x.ndim != 3 or x.shape[1:] != (lattice.n_nodes, 3):
        raise InputError(f"nodes of shape {x.shape} must be (T, {lattice.n_nodes}, 3)")
    u = x - x[:1]
    energy = np.zeros(lattice.n_nodes)
    for t in range(x.shape[0]):
        c = lattice.transform(u[t])
        energy += np.einsum("ij,ij->i", c, c)
    order, _ = mode_order(lattice)
    e = energy[order]
    total = float(e.sum())
    if total == 0.0:
        raise InputError("the nodes do not move; the motion spectrum is undefined")
    cumulative = np.concatenate(([0.0], np.cumsum(e))) / total
    tail = np.concatenate((np.cumsum(e[::-1])[::-1], [0.0]))
    count = u.size
    return MotionSpectrum(
        energy=e,
        cumulative=cumulative,
        rms_error_mm=np.sqrt(np.maximum(tail, 0.0) / count),
        rms_displacement_mm=float(np.sqrt(total / count)),
        wavenumbers=np.stack(np.unravel_index(order, lattice.shape), axis=1),
    )


def embedded_spectrum(modes: Any, reference: Any, nodes: Any) -> MotionSpectrum:
    """The spectrum of a motion of points deformed by embedded modes.

    The modes (:class:`~modalmotion.core.embedded.EmbeddedModes`) are not
    orthonormal over the points, so the energy of mode ``m`` is what adding
    it to the lowest ``m`` removes from the least-squares residual of every
    frame's displacement ``U_t = X_t - X_0``: nested fits, ``cumulative[p]``
    the fraction of the displacement's energy the lowest ``p`` modes explain
    and ``rms_error_mm[p]`` the RMS residual (mm).

    Parameters
    ----------
    modes : EmbeddedModes
        ``p`` modes of the embedding lattice.
    reference : array_like, shape (N, 3)
        ``X_0`` (mm), where the modes are evaluated.
    nodes : array_like, shape (T, N, 3)
        The trajectories.
    """
    x = np.asarray(nodes, dtype=np.float64)
    x0 = np.asarray(reference, dtype=np.float64)
    if x.ndim != 3 or x.shape[1:] != x0.shape:
        raise InputError(f"nodes {x.shape} must be (T, {x0.shape[0]}, 3)")
    u = (x - x[:1]).transpose(1, 0, 2).reshape(len(x0), -1)  # (N, 3T)
    total = float(np.sum(u * u))
    if total == 0.0:
        raise InputError("the nodes do not move; the motion spectrum is undefined")
    phi = modes.evaluate(x0)  # (N, p), p small
    gram = phi.T @ phi
    rhs = phi.T @ u
    p = phi.shape[1]
    residual = np.empty(p + 1)
    residual[0] = total
    for m in range(1, p + 1):
        g, r = gram[:m, :m], rhs[:m]
        q = np.linalg.lstsq(g, r, rcond=1e-12)[0]
        residual[m] = max(total - float(np.sum(q * r)), 0.0)
    residual = np.minimum.accumulate(residual)  # nested fits: never worse
    count = u.size
    return MotionSpectrum(
        energy=-np.diff(residual),
        cumulative=1.0 - residual / total,
        rms_error_mm=np.sqrt(residual / count),
        rms_displacement_mm=float(np.sqrt(total / count)),
        wavenumbers=np.asarray(modes.wavenumbers),
    )
