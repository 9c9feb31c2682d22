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

__all__ = ["MotionSpectrum", "motion_spectrum"]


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
        """Smallest ``p`` whose modes carry at least ``fraction`` of the energy."""
        if not 0.0 < fraction <= 1.0:
            raise InputError(f"fraction={fraction!r} must lie in (0, 1]")
        return int(np.argmax(self.cumulative >= fraction - 1e-12))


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
