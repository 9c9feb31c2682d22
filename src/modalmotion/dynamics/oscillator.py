r"""One time step of ``p`` damped oscillators, as a linear map.

For ``q'' + c q' + w2 q = f(t)`` with the force linear over a step of
length ``h`` (``f(s) = f0 + (f1 - f0) s / h``), both integrators here are a
linear map

.. math::
    q_1 = a q_0 + b v_0 + \beta_0 f_0 + \beta_1 f_1, \quad
    v_1 = c q_0 + d v_0 + \gamma_0 f_0 + \gamma_1 f_1,

with per-mode coefficients computed once per ``h`` (:class:`StepMap`).

**Exact step** (:func:`exact_step_map`): with :math:`\mu = c/2` and
:math:`r^2 = \mu^2 - \omega^2`, the homogeneous part is
:math:`q(h) = e^{-\mu h}[(C + \mu S) q_0 + S v_0]`,
:math:`v(h) = e^{-\mu h}[-\omega^2 S q_0 + (C - \mu S) v_0]` with
:math:`C = \cosh rh`, :math:`S = \sinh(rh)/r` (over-damped), ``cos``/``sin``
with :math:`|r|` (under-damped), :math:`C = 1, S = h` (critical); each is
evaluated without overflow or cancellation (exponents combined, series for
small arguments). The forced part uses the static and ramp particular
solutions where :math:`\omega^2 h^2 > 10^{-2}` and the matrix exponential of
the augmented 4x4 system elsewhere (low-frequency and rigid modes, where the
closed forms cancel). The step is exact for any ``h``, ``omega`` and ``c``:
:math:`|a|, |b \omega|, \dots` stay bounded, so it is unconditionally stable.

**Newmark** (:func:`newmark_step_map`): the average-acceleration rule
(``gamma = 1/2``, ``beta = 1/4``), unconditionally stable, second order,
with a period error that grows with ``omega h``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.linalg

from modalmotion._typing import FloatArray
from modalmotion.core._validate import as_positive
from modalmotion.errors import InputError

__all__ = ["StepMap", "exact_step_map", "newmark_step_map"]

_SERIES_BELOW = 1e-4  # |x| below which sinh(x)/x and sin(x)/x use their series
_CLOSED_FORM_ABOVE = 1e-2  # omega^2 h^2 above which the forced closed forms are used


@dataclass(frozen=True)
class StepMap:
    """Per-mode coefficients of one step ``(q0, v0, f0, f1) -> (q1, v1)``.

    Attributes
    ----------
    dt : float
        The step ``h``.
    qq, qv, vq, vv : ndarray of float64, shape (p,)
        Homogeneous part: ``q1 = qq q0 + qv v0``, ``v1 = vq q0 + vv v0``.
    qf0, qf1, vf0, vf1 : ndarray of float64, shape (p,)
        Response to the force at the start (``f0``) and end (``f1``) of the
        step, the force being linear in between.
    """

    dt: float
    qq: FloatArray
    qv: FloatArray
    vq: FloatArray
    vv: FloatArray
    qf0: FloatArray
    qf1: FloatArray
    vf0: FloatArray
    vf1: FloatArray

    def apply(
        self, q: FloatArray, v: FloatArray, f0: FloatArray, f1: FloatArray
    ) -> tuple[FloatArray, FloatArray]:
        """Advance amplitudes ``q`` and velocities ``v`` ``(p, C)`` by one step."""
        col = (slice(None), None)
        q1 = (
            self.qq[col] * q
            + self.qv[col] * v
            + self.qf0[col] * f0
            + self.qf1[col] * f1
        )
        v1 = (
            self.vq[col] * q
            + self.vv[col] * v
            + self.vf0[col] * f0
            + self.vf1[col] * f1
        )
        return q1, v1


def _check(omega2: Any, damping: Any, dt: Any) -> tuple[FloatArray, FloatArray, float]:
    w2 = np.asarray(omega2, dtype=np.float64)
    c = np.broadcast_to(np.asarray(damping, dtype=np.float64), w2.shape).copy()
    if w2.ndim != 1:
        raise InputError(f"omega2 of shape {w2.shape} must be 1D (one per mode)")
    if not np.all(np.isfinite(w2)) or np.any(
        w2 < -1e-12 * max(1.0, float(np.abs(w2).max(initial=0)))
    ):
        raise InputError("omega2 must be finite and >= 0")
    if not np.all(np.isfinite(c)) or np.any(c < 0):
        raise InputError("damping must be finite and >= 0 for every mode")
    h = as_positive("dt", dt)
    # the map squares omega h and c h: beyond 1e150 they overflow float64
    w = float(np.sqrt(np.maximum(w2, 0.0)).max(initial=0.0))
    big = max(w, float(c.max(initial=0.0)), 1.0) * max(h, 1.0)
    if big > 1e150:
        raise InputError(
            f"dt={h:g} with frequencies up to {w:.3g} rad/s and damping up to "
            f"{float(c.max(initial=0.0)):.3g}: their products exceed 1e150 (float64 "
            "overflow); rescale the time unit"
        )
    return np.maximum(w2, 0.0), c, h


def _sinhc(x: FloatArray) -> FloatArray:
    """``sinh(x) / x`` for small ``x >= 0`` (series; the caller handles large x)."""
    x2 = x * x
    return np.asarray(1.0 + x2 / 6.0 * (1.0 + x2 / 20.0 * (1.0 + x2 / 42.0)))


def _homogeneous(
    w2: FloatArray, c: FloatArray, h: float
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Decayed ``C`` and ``S`` (both times ``exp(-mu h)``), with mu and S itself."""
    mu = 0.5 * c
    disc = mu * mu - w2
    e_mu = np.exp(-mu * h)
    big_c = np.empty_like(w2)
    big_s = np.empty_like(w2)
    under = disc < 0
    # under-damped: cos and sin of r h
    r = np.sqrt(-disc[under])
    x = r * h
    small = x < _SERIES_BELOW
    sinc = np.where(small, 1.0 - x * x / 6.0, np.sin(x) / np.where(small, 1.0, x))
    big_c[under] = e_mu[under] * np.cos(x)
    big_s[under] = e_mu[under] * h * sinc
    # over- or critically damped: combine exponents so nothing overflows
    over = ~under
    r = np.sqrt(disc[over])
    m = mu[over]
    x = r * h
    # r - mu = -w2 / (r + mu) without cancellation (0 when w2 = 0)
    denom = np.where(r + m > 0, r + m, 1.0)
    e1 = np.exp(-w2[over] / denom * h)
    e2 = np.exp(-(r + m) * h)
    big_c[over] = 0.5 * (e1 + e2)
    small = x < _SERIES_BELOW
    safe_r = np.where(small, 1.0, r)
    big_s[over] = np.where(
        small, np.exp(-m * h) * h * _sinhc(x), 0.5 * (e1 - e2) / safe_r
    )
    return big_c, big_s, mu, e_mu


def exact_step_map(omega2: Any, damping: Any, dt: float) -> StepMap:
    """Exact one-step map of damped oscillators for a force linear over the step.

    Parameters
    ----------
    omega2 : array_like, shape (p,)
        Squared angular frequencies ``>= 0`` (zero: rigid modes).
    damping : float or array_like, shape (p,)
        Damping coefficients ``c_i >= 0`` (see
        :func:`~modalmotion.dynamics.damping.damping_coefficients`).
    dt : float
        Time step ``h > 0``; any size (the map is exact).

    Returns
    -------
    StepMap
        The coefficients, exact to rounding for every regime (undamped,
        under-, critically and over-damped, zero frequency).
    """
    w2, c, h = _check(omega2, damping, dt)
    big_c, big_s, mu, _ = _homogeneous(w2, c, h)
    qq = big_c + mu * big_s
    qv = big_s
    vq = -w2 * big_s
    vv = big_c - mu * big_s
    # forced part: response to f0 (constant) and g = (f1 - f0) / h (ramp)
    q_const = np.empty_like(w2)
    v_const = np.empty_like(w2)
    q_ramp = np.empty_like(w2)
    v_ramp = np.empty_like(w2)
    closed = w2 * h * h > _CLOSED_FORM_ABOVE
    wc = w2[closed]
    q_const[closed] = (1.0 - qq[closed]) / wc
    v_const[closed] = big_s[closed]
    q_ramp[closed] = (h - big_s[closed]) / wc - c[closed] * (1.0 - qq[closed]) / (
        wc * wc
    )
    v_ramp[closed] = (1.0 - vv[closed] - c[closed] * big_s[closed]) / wc
    low = ~closed
    if np.any(low):
        n_low = int(low.sum())
        aug = np.zeros((n_low, 4, 4))
        aug[:, 0, 1] = 1.0
        aug[:, 1, 0] = -w2[low]
        aug[:, 1, 1] = -c[low]
        aug[:, 1, 2] = 1.0
        aug[:, 2, 3] = 1.0
        e = scipy.linalg.expm(aug * h)
        q_const[low], q_ramp[low] = e[:, 0, 2], e[:, 0, 3]
        v_const[low], v_ramp[low] = e[:, 1, 2], e[:, 1, 3]
    return StepMap(
        dt=h,
        qq=qq,
        qv=qv,
        vq=vq,
        vv=vv,
        qf0=q_const - q_ramp / h,
        qf1=q_ramp / h,
        vf0=v_const - v_ramp / h,
        vf1=v_ramp / h,
    )


def newmark_step_map(omega2: Any, damping: Any, dt: float) -> StepMap:
    """Newmark average-acceleration step (``gamma = 1/2``, ``beta = 1/4``) as a map.

    Parameters
    ----------
    omega2, damping, dt
        As in :func:`exact_step_map`.

    Returns
    -------
    StepMap
        The coefficients of one Newmark step with the force sampled at the
        start and end of the step.
    """
    w2, c, h = _check(omega2, damping, dt)
    denom = 1.0 + 0.5 * h * c + 0.25 * h * h * w2

    def step(
        q0: float | FloatArray,
        v0: float | FloatArray,
        f0: float | FloatArray,
        f1: float | FloatArray,
    ) -> tuple[FloatArray, FloatArray]:
        a0 = f0 - c * v0 - w2 * q0
        a1 = (
            f1 - c * (v0 + 0.5 * h * a0) - w2 * (q0 + h * v0 + 0.25 * h * h * a0)
        ) / denom
        q1 = q0 + h * v0 + 0.25 * h * h * (a0 + a1)
        v1 = v0 + 0.5 * h * (a0 + a1)
        return np.asarray(q1), np.asarray(v1)

    qq, vq = step(1.0, 0.0, 0.0, 0.0)
    qv, vv = step(0.0, 1.0, 0.0, 0.0)
    qf0, vf0 = step(0.0, 0.0, 1.0, 0.0)
    qf1, vf1 = step(0.0, 0.0, 0.0, 1.0)
    return StepMap(dt=h, qq=qq, qv=qv, vq=vq, vv=vv, qf0=qf0, qf1=qf1, vf0=vf0, vf1=vf1)
