"""Modal damping coefficients ``c_i`` of ``q_i'' + c_i q_i' + omega_i^2 q_i = f_i``."""

from __future__ import annotations

from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core._validate import as_non_negative
from modalmotion.errors import InputError

__all__ = ["damping_coefficients"]


def damping_coefficients(
    omega2: Any,
    *,
    alpha: float = 0.0,
    beta: float = 0.0,
    ratio: Any = None,
) -> FloatArray:
    r"""Per-mode damping ``c_i`` from Rayleigh coefficients or damping ratios.

    Parameters
    ----------
    omega2 : array_like, shape (p,)
        Squared angular frequencies of the modes (``>= 0``).
    alpha, beta : float, default 0
        Rayleigh damping ``C = alpha M + beta K``, so
        :math:`c_i = \alpha + \beta \omega_i^2`. Units: 1/time and time.
    ratio : float or array_like of shape (p,), optional
        Damping ratio :math:`\zeta_i` per mode instead, so
        :math:`c_i = 2 \zeta_i \omega_i` (``zeta = 1`` is critical damping;
        zero-frequency modes get ``c = 0``). Exclusive with alpha and beta.

    Returns
    -------
    ndarray of float64, shape (p,)
        The coefficients ``c_i >= 0`` (1/time).

    Examples
    --------
    >>> damping_coefficients([0.0, 4.0], alpha=0.1, beta=0.5).tolist()
    [0.1, 2.1]
    >>> damping_coefficients([0.0, 4.0], ratio=1.0).tolist()
    [0.0, 4.0]
    """
    w2 = np.asarray(omega2, dtype=np.float64)
    if w2.ndim != 1 or not np.all(np.isfinite(w2)):
        raise InputError(f"omega2 of shape {w2.shape} must be a finite 1D array")
    a = as_non_negative("alpha", alpha)
    b = as_non_negative("beta", beta)
    if ratio is not None:
        if a or b:
            raise InputError("give either ratio or alpha/beta (Rayleigh), not both")
        zeta = np.broadcast_to(np.asarray(ratio, dtype=np.float64), w2.shape)
        bad = ~(np.isfinite(zeta) & (zeta >= 0))
        if np.any(bad):
            raise InputError(
                f"ratio={float(zeta[bad][0])!r} must be finite and >= 0 for every mode"
            )
        return np.asarray(2.0 * zeta * np.sqrt(np.maximum(w2, 0.0)), dtype=np.float64)
    return np.asarray(a + b * np.maximum(w2, 0.0), dtype=np.float64)
