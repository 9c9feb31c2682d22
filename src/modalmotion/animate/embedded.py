"""Animating any mesh with the analytic modes of its embedding volume lattice.

Arrays in, arrays out: amplitudes ``(T, p, 3)`` of
:class:`~modalmotion.core.embedded.EmbeddedModes` for a push at one point
(a ring-down) or a looping modal "expression", scaled to a displacement in
mm, and the frames ``(T, N, 3)`` they give the mesh's vertices.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.animate.modal import modal_cycle, ring_down
from modalmotion.core._validate import as_positive, check_fits_in_memory
from modalmotion.core.embedded import EmbeddedModes
from modalmotion.errors import InputError

__all__ = ["cycle_amplitudes", "frames_of", "frequency_scale", "push_amplitudes"]


def frequency_scale(emb: EmbeddedModes, period: float) -> float:
    """Frequency scale giving the lowest deforming mode the period ``period`` (s).

    ``omega = frequency_scale * sqrt(omega2)`` (rad/s) for the lattice's modes.
    """
    w2 = np.asarray(emb.omega2)
    live = w2[w2 > 1e-12 * max(float(w2.max(initial=0.0)), 1e-300)]
    lowest = float(live.min()) if live.size else 1.0
    return float(2.0 * np.pi / as_positive("period", period) / np.sqrt(lowest))


def push_amplitudes(
    emb: EmbeddedModes,
    point: Any,
    direction: Any,
    times: Any,
    *,
    peak_mm: float,
    points: Any = None,
    period: float = 1.0,
    damping_ratio: float = 0.08,
) -> FloatArray:
    """Amplitudes ``(T, p, 3)`` of the ring-down after a push at ``point``.

    The constant mode (a translation of the whole block) is held: the
    object stays in place while the push's deformation rings down.

    Parameters
    ----------
    emb : EmbeddedModes
    point : array_like, shape (3,)
        Where the push acts (mm).
    direction : array_like, shape (3,)
        Its direction (normalised here).
    times : array_like, shape (T,)
        Seconds from the push, increasing.
    peak_mm : float
        The largest displacement over the times, of ``points`` (a sample of
        at most 20,000 of them) or, by default, of the pushed point.
    points : array_like, shape (N, 3), optional
        The object's points.
    period : float
        Period of the lowest deforming mode (s).
    damping_ratio : float
    """
    d = np.asarray(direction, dtype=np.float64).reshape(-1)
    if d.shape != (3,) or not np.all(np.isfinite(d)) or np.linalg.norm(d) == 0:
        raise InputError(f"direction {direction!r} must be a non-zero 3-vector")
    x = np.asarray(point, dtype=np.float64).reshape(1, 3)
    values = emb.evaluate(x)[0]
    values[np.asarray(emb.wavenumbers).sum(axis=1) == 0] = 0.0  # no translation
    q = ring_down(
        emb.omega2,
        values,
        d / np.linalg.norm(d),
        times,
        damping_ratio=damping_ratio,
        frequency_scale=frequency_scale(emb, period),
    )
    top = _largest(emb, x if points is None else points, q)
    if top <= 0:
        raise InputError(
            "the push moves nothing: the point is outside the modes' reach"
        )
    return np.asarray(q * (as_positive("peak_mm", peak_mm) / top))


def _largest(emb: EmbeddedModes, points: Any, q: FloatArray) -> float:
    """Largest displacement of (a sample of at most 20,000) points over frames."""
    x = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    sample = x[:: max(1, -(-len(x) // 20000))]
    u = np.stack([emb.reconstruct(sample, qt) for qt in q])
    return float(np.linalg.norm(u, axis=2).max())


def cycle_amplitudes(
    emb: EmbeddedModes,
    points: Any,
    times: Any,
    *,
    peak_mm: float,
    period: float,
    count: int = 6,
    seed: int = 0,
) -> FloatArray:
    """Amplitudes ``(T, p, 3)`` of a looping modal "expression" (:func:`modal_cycle`).

    Scaled so that the largest displacement of (a sample of) the points over
    the cycle is ``peak_mm``.
    """
    q = modal_cycle(emb.omega2, times, period=period, count=count, seed=seed)
    top = _largest(emb, points, q)
    if top <= 0:
        raise InputError("the cycle moves nothing")
    return np.asarray(q * (as_positive("peak_mm", peak_mm) / top))


def frames_of(emb: EmbeddedModes, points: Any, amplitudes: Any) -> FloatArray:
    """Vertex positions ``(T, N, 3)``: ``X + u_t(X)`` for each frame's amplitudes."""
    x = np.asarray(points, dtype=np.float64)
    q = np.asarray(amplitudes, dtype=np.float64)
    if q.ndim != 3 or q.shape[1:] != (emb.n_modes, 3):
        raise InputError(f"amplitudes of shape {q.shape} must be (T, {emb.n_modes}, 3)")
    check_fits_in_memory(
        8 * len(q) * x.size,
        f"{len(q)} frames of {len(x)} vertices",
        "use fewer frames",
    )
    return np.stack([x + emb.reconstruct(x, qt) for qt in q])
