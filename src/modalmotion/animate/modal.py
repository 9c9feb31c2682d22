r"""Animating a lattice between recorded states by its modal amplitudes.

A :class:`ModalAnimation` holds ``K`` key states ``X_k = X_0 + U_k`` of one
lattice (for instance the tracked frames of a heartbeat) as the coefficients
of all ``N`` modes, ``C_k = transform(U_k)`` (the fast transform,
``O(N log N)``). A frame at any time ``t`` interpolates the coefficients
between the keys and keeps the lowest ``p`` modes (level of detail: a few
modes give a smooth animation, ``p = N`` the exact key shapes), then returns
to nodes by the inverse transform:

- ``"linear"``: piecewise linear between consecutive keys;
- ``"eased"``: piecewise, with the smoothstep ``3 s^2 - 2 s^3`` of the
  fraction ``s`` between keys (zero velocity at every key);
- ``"periodic"``: the periodic cubic spline through all keys, the first key
  repeated one ``period`` after it (a cardiac cycle played in a loop).

Because the transform is orthonormal, the truncation error of a frame with
``p`` modes is the error of keeping ``p`` modes of the interpolated motion,
and at a key time it equals the analysis' reconstruction error of that key
(``modalmotion.core.truncation_error``).

:func:`drive` instead moves the lattice from one state toward another by the
damped modal dynamics: each mode is an oscillator ``q'' + c q' + w^2 (q -
q_to) = 0`` started at rest at ``q_from`` and integrated in closed form
(:func:`~modalmotion.dynamics.exact_step_map`, exact for any step). Rigid
modes (``w = 0``) get the lowest nonzero frequency so that they arrive too.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from scipy.interpolate import CubicSpline

from modalmotion._typing import FloatArray
from modalmotion.core import Lattice, ModeSet, mode_order
from modalmotion.core._validate import (
    as_count,
    as_non_negative,
    as_positive,
    check_fits_in_memory,
)
from modalmotion.core.modes import axis_vectors
from modalmotion.dynamics import damping_coefficients
from modalmotion.dynamics.oscillator import exact_step_map
from modalmotion.errors import InputError

__all__ = [
    "ModalAnimation",
    "drive",
    "impulse_response",
    "modal_cycle",
    "mode_values_at",
    "ring_down",
]

Easing = Literal["linear", "eased", "periodic"]


@dataclass(frozen=True, eq=False)
class ModalAnimation:
    """Key states of a lattice as modal coefficients, and frames at any time.

    Attributes
    ----------
    lattice : Lattice
    reference : ndarray, shape (N, 3)
        ``X_0`` (mm).
    times : ndarray, shape (K,)
        Key times (s), increasing.
    coefficients : ndarray, shape (K, N, 3)
        All-mode coefficients of ``U_k = X_k - X_0`` (transform layout).
    period : float or None
        Cycle length for ``"periodic"`` (default: one key step after the last).
    """

    lattice: Lattice
    reference: FloatArray
    times: FloatArray
    coefficients: FloatArray
    period: float | None = None

    @classmethod
    def from_states(
        cls,
        lattice: Lattice,
        states: Any,
        times: Any,
        *,
        reference: Any = None,
        period: float | None = None,
    ) -> ModalAnimation:
        """Build from node positions ``states (K, N, 3)`` (mm) at ``times (K,)`` (s).

        ``reference`` (default ``states[0]``) is ``X_0``.
        """
        x = np.asarray(states, dtype=np.float64)
        n = lattice.n_nodes
        if x.ndim != 3 or x.shape[1:] != (n, 3) or len(x) < 2:
            raise InputError(
                f"states of shape {x.shape} must be (K >= 2, {n}, 3) for this lattice"
            )
        if not np.all(np.isfinite(x)):
            raise InputError("states have NaN or infinite values")
        t = np.asarray(times, dtype=np.float64)
        if t.shape != (len(x),) or not np.all(np.diff(t) > 0):
            raise InputError(
                f"times of shape {t.shape} must be ({len(x)},) and increasing"
            )
        x0 = x[0] if reference is None else np.asarray(reference, dtype=np.float64)
        if x0.shape != (n, 3):
            raise InputError(f"reference of shape {x0.shape} must be ({n}, 3)")
        span = float(t[-1] - t[0])
        if period is not None and as_positive("period", period) <= span:
            raise InputError(
                f"period={period} must exceed the keys' span {span:g} s (the first "
                "key comes back one period after itself)"
            )
        c = np.stack([lattice.transform(xk - x0) for xk in x])
        return cls(
            lattice=lattice,
            reference=x0,
            times=t,
            coefficients=c,
            period=None if period is None else float(period),
        )

    @property
    def n_modes(self) -> int:
        """``N``, all the modes."""
        return self.lattice.n_nodes

    def _keep(self, p: int | None) -> FloatArray | None:
        """Mask ``(N,)`` in transform layout of the lowest ``p`` modes (None: all)."""
        if p is None or p == self.n_modes:
            return None
        count = as_count("p", p, high=self.n_modes)
        keep = np.zeros(self.n_modes)
        keep[mode_order(self.lattice)[0][:count]] = 1.0
        return keep

    def _weights(self, t: FloatArray, easing: Easing) -> FloatArray:
        """Interpolation weights ``(T, K)`` of the keys at times ``t``."""
        keys = self.times
        k = len(keys)
        if easing == "periodic":
            period = (
                self.period
                if self.period is not None
                else float(keys[-1] - keys[0]) * k / (k - 1)
            )
            nodes = np.append(keys, keys[0] + period)
            eye = np.vstack([np.eye(k), np.eye(k)[:1]])  # the first key comes back
            spline = CubicSpline(nodes, eye, bc_type="periodic")
            phase = keys[0] + np.mod(t - keys[0], period)
            return np.asarray(spline(phase))
        if easing not in ("linear", "eased"):
            raise InputError(f"easing={easing!r} must be linear, eased or periodic")
        tc = np.clip(t, keys[0], keys[-1])
        i = np.clip(np.searchsorted(keys, tc, side="right") - 1, 0, k - 2)
        s = (tc - keys[i]) / (keys[i + 1] - keys[i])
        if easing == "eased":
            s = s * s * (3.0 - 2.0 * s)
        w = np.zeros((len(t), k))
        rows = np.arange(len(t))
        w[rows, i] = 1.0 - s
        w[rows, i + 1] += s
        return w

    def frame_coefficients(
        self, times: Any, *, easing: Easing = "linear", p: int | None = None
    ) -> FloatArray:
        """All-mode coefficients ``(T, N, 3)`` at ``times``, zero past mode ``p``."""
        t = np.atleast_1d(np.asarray(times, dtype=np.float64))
        if t.ndim != 1 or not np.all(np.isfinite(t)):
            raise InputError(f"times of shape {t.shape} must be finite (T,)")
        w = self._weights(t, easing)
        c = np.einsum("tk,knc->tnc", w, self.coefficients)
        keep = self._keep(p)
        if keep is not None:
            c *= keep[None, :, None]
        return np.asarray(c)

    def frames(
        self, times: Any, *, easing: Easing = "linear", p: int | None = None
    ) -> FloatArray:
        """Node positions ``(T, N, 3)`` (mm) at ``times`` with ``p`` modes (all: None).

        Parameters
        ----------
        times : array_like, shape (T,)
            Seconds; any number, any spacing (clipped to the keys' span except
            for ``"periodic"``).
        easing : {"linear", "eased", "periodic"}
        p : int, optional
            Level of detail: the lowest ``p`` modes (default all ``N``).

        Raises
        ------
        InputError
            If the frames (and their coefficients) would not fit in the
            memory available, checked before they are allocated.
        """
        check_frames_fit(np.size(times), self.lattice.n_nodes)
        c = self.frame_coefficients(times, easing=easing, p=p)
        return np.stack(
            [self.reference + self.lattice.inverse_transform(ct) for ct in c]
        )

    def amplitudes(self, p: int) -> tuple[Any, FloatArray]:
        """The lowest ``p`` modes and the keys' amplitudes ``(K, p, 3)`` in them.

        For a viewer that superposes the modes itself (``X = X_0 + Phi q``).
        """
        modes = self.lattice.lowest_modes(as_count("p", p, high=self.n_modes))
        order = mode_order(self.lattice)[0][:p]
        return modes, np.asarray(self.coefficients[:, order, :])


def check_frames_fit(
    n_frames: int, n_nodes: int, *, hint: str = "ask for fewer frames"
) -> None:
    """Refuse ``n_frames`` frames of ``n_nodes`` nodes that would not fit in memory.

    The frames ``(T, N, 3)`` and their modal coefficients, float64 (twice
    ``24 T N`` bytes), against the memory the system reports as available.
    """
    check_fits_in_memory(
        2 * 24 * int(n_frames) * int(n_nodes),
        f"{n_frames} frames of {n_nodes} nodes",
        hint,
    )


def _times(times: Any) -> FloatArray:
    """Seconds from 0, increasing, ``(T,)``."""
    t = np.asarray(times, dtype=np.float64)
    if t.ndim != 1 or len(t) < 1 or t[0] < 0 or np.any(np.diff(t) <= 0):
        raise InputError("times must be increasing seconds from 0 (T,)")
    return t


def _springs(omega2: Any, scale: float) -> FloatArray:
    """``scale^2 omega2``, rigid modes given the slowest nonzero spring."""
    w2 = np.asarray(omega2, dtype=np.float64) * scale**2
    floor = w2[w2 > 0].min() if np.any(w2 > 0) else scale**2
    return np.asarray(np.where(w2 > 0, w2, floor))


def drive(
    animation: ModalAnimation,
    times: Any,
    *,
    start: int = 0,
    target: int = -1,
    damping_ratio: float = 0.3,
    frequency_scale: float = 1.0,
    p: int | None = None,
) -> FloatArray:
    """Node positions ``(T, N, 3)`` moved from one key toward another by modal dynamics.

    Parameters
    ----------
    animation : ModalAnimation
        The keys (their coefficients are the initial and target amplitudes).
    times : array_like, shape (T,)
        Seconds from the start, increasing, ``times[0] >= 0``.
    start, target : int
        Key indices of the initial state (at rest) and of the equilibrium.
    damping_ratio : float, default 0.3
        ``zeta`` of every mode (1: critical; the slow modes arrive last).
    frequency_scale : float, default 1.0
        ``omega_i = frequency_scale * sqrt(omega2_i)`` (rad/s) of the unit
        lattice; larger is faster.
    p : int, optional
        Keep the lowest ``p`` modes (default all).
    """
    t = _times(times)
    zeta = as_non_negative("damping_ratio", damping_ratio)
    scale = as_positive("frequency_scale", frequency_scale)
    k = len(animation.times)
    for name, key in (("start", start), ("target", target)):
        if not -k <= key < k:
            raise InputError(f"{name}={key} is outside the {k} keys")
    lat = animation.lattice
    order, omega2 = mode_order(lat)
    count = lat.n_nodes if p is None else as_count("p", p, high=lat.n_nodes)
    idx = order[:count]
    w2 = _springs(omega2[:count], scale)
    c = damping_coefficients(w2, ratio=zeta)
    q_to = animation.coefficients[target][idx]
    q = animation.coefficients[start][idx] - q_to  # relative to the equilibrium
    v = np.zeros_like(q)
    out = np.empty((len(t), lat.n_nodes, 3))
    full = np.zeros((lat.n_nodes, 3))
    now = 0.0
    zero = np.zeros_like(q)
    for i, ti in enumerate(t):
        if ti > now:
            q, v = exact_step_map(w2, c, float(ti - now)).apply(q, v, zero, zero)
            now = float(ti)
        full[idx] = q + q_to
        out[i] = animation.reference + lat.inverse_transform(full)
    return out


def mode_values_at(modes: ModeSet, node: int) -> FloatArray:
    """``phi_m(node)`` of every mode ``(p,)`` of a lattice, without the N x p basis."""
    lat = modes.lattice
    if lat is None or modes.wavenumbers is None:
        raise InputError("mode_values_at needs analytic lattice modes")
    if not 0 <= node < lat.n_nodes:
        raise InputError(f"node {node} is outside 0..{lat.n_nodes - 1}")
    index = np.unravel_index(node, lat.shape)
    out = np.ones(modes.n_modes)
    for a, n in enumerate(lat.shape):
        k = np.asarray(modes.wavenumbers)[:, a]
        out *= axis_vectors(n, k, closed=lat.closed[a])[int(index[a])]
    return np.asarray(out / np.sqrt(lat.mass))


def impulse_response(
    modes: ModeSet,
    node: int,
    impulse: Any,
    times: Any,
    *,
    damping_ratio: float = 0.05,
    frequency_scale: float = 1.0,
) -> FloatArray:
    """Amplitudes ``(T, p, 3)`` of the free vibration after a push at one node.

    The push is an impulse ``J`` (3,) at ``node`` at time 0: the modes start
    at rest with velocities ``v_m = phi_m(node) J`` and ring down with damping
    ratio ``zeta`` at ``omega_m = frequency_scale sqrt(omega2_m)`` (rigid
    modes get the lowest nonzero frequency), integrated in closed form.
    """
    return ring_down(
        modes.omega2,
        mode_values_at(modes, node),
        impulse,
        times,
        damping_ratio=damping_ratio,
        frequency_scale=frequency_scale,
    )


def ring_down(
    omega2: Any,
    values: Any,
    impulse: Any,
    times: Any,
    *,
    damping_ratio: float = 0.05,
    frequency_scale: float = 1.0,
) -> FloatArray:
    """Amplitudes ``(T, p, 3)`` of the free vibration after a push at one point.

    The push is an impulse ``J`` (3,) at time 0 at a point where the modes
    take ``values`` ``(p,)``: the modes start at rest with velocities
    ``v_m = values_m J`` and ring down with damping ratio ``zeta`` at
    ``omega_m = frequency_scale sqrt(omega2_m)`` (rigid modes get the lowest
    nonzero frequency), integrated in closed form. Works for lattice modes
    (:func:`mode_values_at` a node) and for embedded modes (their values at
    any point).
    """
    j = np.asarray(impulse, dtype=np.float64)
    if j.shape != (3,) or not np.all(np.isfinite(j)):
        raise InputError(f"impulse {impulse!r} must be a finite 3-vector")
    t = _times(times)
    phi = np.asarray(values, dtype=np.float64).reshape(-1)
    scale = as_positive("frequency_scale", frequency_scale)
    w2 = _springs(omega2, scale)
    if w2.shape != phi.shape:
        raise InputError(f"omega2 {w2.shape} and values {phi.shape} must match")
    c = damping_coefficients(w2, ratio=as_non_negative("damping_ratio", damping_ratio))
    q = np.zeros((len(phi), 3))
    v = phi[:, None] * j[None, :]
    zero = np.zeros_like(q)
    out = np.empty((len(t), len(phi), 3))
    now = 0.0
    for i, ti in enumerate(t):
        if ti > now:
            q, v = exact_step_map(w2, c, float(ti - now)).apply(q, v, zero, zero)
            now = float(ti)
        out[i] = q
    return out


def modal_cycle(
    omega2: Any,
    times: Any,
    *,
    period: float,
    count: int = 6,
    seed: int = 0,
) -> FloatArray:
    """Amplitudes ``(T, p, 3)`` of a looping superposition of the lowest deformations.

    The ``count`` lowest modes with ``omega2 > 0`` (the rigid ones left
    still) oscillate with period ``period`` and its second harmonic, each
    with a fixed random direction and phase (``seed``), amplitudes falling
    as ``1 / omega``: a smooth, periodic "expression". Unit scale: multiply
    by the displacement wanted.
    """
    t = np.asarray(times, dtype=np.float64)
    w2 = np.asarray(omega2, dtype=np.float64)
    per = as_positive("period", period)
    live = np.nonzero(w2 > 1e-12 * max(float(w2.max(initial=0.0)), 1e-300))[0]
    chosen = live[: as_count("count", count)]
    rng = np.random.default_rng(seed)
    out = np.zeros((len(t), len(w2), 3))
    for rank, m in enumerate(chosen):
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        harmonic = 1 + rank % 2
        phase = rng.uniform(0, 2 * np.pi)
        wave = np.sin(2 * np.pi * harmonic * t / per + phase)
        out[:, m, :] = (
            wave[:, None] * direction[None, :] / np.sqrt(w2[m] / w2[chosen[0]])
        )
    return out
