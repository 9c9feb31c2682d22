"""The static equilibrium ``K U = F`` in modal space, rigid modes handled explicitly."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray, IntArray
from modalmotion.core import ModeSet

__all__ = ["StaticResponse", "static_response"]

#: omega^2 at most this fraction of the largest omega^2 counts as a rigid mode.
RIGID_RTOL = 1e-10


@dataclass(frozen=True, eq=False)
class StaticResponse:
    """Equilibrium of the modal model under a constant load.

    Attributes
    ----------
    amplitudes : ndarray of float64, shape (p, C)
        ``q_i = f_i / omega_i^2`` for elastic modes; 0 for rigid modes.
    displacements : ndarray of float64, shape (N, C)
        ``Phi q``: the deformation, without rigid motion.
    rigid_modes : ndarray of int64, shape (r,)
        Indices of the zero-frequency modes (rigid translations).
    unbalanced : ndarray of float64, shape (r, C)
        The modal load on the rigid modes, ``Phi_r^T F``. Non-zero means the
        load has a net resultant: no equilibrium exists, the model would
        accelerate as a whole; the response above ignores that part.
    """

    amplitudes: FloatArray
    displacements: FloatArray
    rigid_modes: IntArray
    unbalanced: FloatArray

    @property
    def balanced(self) -> bool:
        """Whether the load has no resultant on the rigid modes (to rounding)."""
        scale = float(np.abs(self.amplitudes).max(initial=0.0)) or 1.0
        return bool(np.abs(self.unbalanced).max(initial=0.0) <= 1e-9 * scale)


def static_response(modes: ModeSet, force: Any) -> StaticResponse:
    """Solve ``K U = F`` in the span of the modes.

    Parameters
    ----------
    modes : ModeSet
        The modes (lowest ``p``; with all ``N`` the answer is exact).
    force : array_like, shape (N, C)
        Constant nodal load.

    Returns
    -------
    StaticResponse
        Amplitudes, displacements, and the unbalanced load on rigid modes.

    Examples
    --------
    >>> from modalmotion import Lattice
    >>> modes = Lattice.chain(3, closed=False).lowest_modes(3)
    >>> r = static_response(modes, [[-1.0], [0.0], [1.0]])  # each spring stretches 1
    >>> (r.displacements.round(6) + 0.0).ravel().tolist(), r.balanced  # + 0.0: no -0.0
    ([-1.0, 0.0, 1.0], True)
    """
    f = modes.project_force(force)
    w2 = np.asarray(modes.omega2)
    rigid = w2 <= RIGID_RTOL * max(float(w2.max(initial=0.0)), 1e-300)
    q = np.zeros_like(f)
    q[~rigid] = f[~rigid] / w2[~rigid, None]
    return StaticResponse(
        amplitudes=q,
        displacements=modes.reconstruct(q),
        rigid_modes=np.flatnonzero(rigid).astype(np.int64),
        unbalanced=f[rigid].copy(),
    )
