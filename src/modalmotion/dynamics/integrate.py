"""Time integration of the modal equations and the recorded trajectory."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core import ModeSet
from modalmotion.core._validate import as_count, as_positive, check_fits_in_memory
from modalmotion.dynamics.oscillator import StepMap, exact_step_map, newmark_step_map
from modalmotion.errors import InputError, ModalMotionError

__all__ = ["ModalTrajectory", "SimulationInterrupted", "simulate"]

ForceSpec = FloatArray | Callable[[float, FloatArray], Any] | None


@dataclass(frozen=True, eq=False)
class ModalTrajectory:
    """Modal amplitudes and velocities of a simulation, sampled at every step.

    Attributes
    ----------
    modes : ModeSet
        The ``p`` modes; ``reconstruct`` turns amplitudes into displacements.
    times : ndarray of float64, shape (T,)
        Sample times ``t_0 + k dt``.
    amplitudes, velocities : ndarray of float64, shape (T, p, C)
        ``q(t)`` and ``q'(t)`` (mm sqrt(mass), per component).
    damping : ndarray of float64, shape (p,)
        The modal damping coefficients ``c_i`` used.
    completed : bool
        False when the run was interrupted: the arrays hold the steps done.
    """

    modes: ModeSet
    times: FloatArray
    amplitudes: FloatArray
    velocities: FloatArray
    damping: FloatArray
    completed: bool = True

    def __post_init__(self) -> None:
        """Make the arrays read-only: results are shared, never edited."""
        for a in (self.times, self.amplitudes, self.velocities, self.damping):
            a.flags.writeable = False

    @property
    def mode_energy(self) -> FloatArray:
        """Kinetic plus potential energy of each mode, shape ``(T, p)``.

        ``0.5 (q'^2 + omega^2 q^2)`` summed over components (the modes are
        mass-orthonormal, so each has unit modal mass).
        """
        w2 = np.asarray(self.modes.omega2)[None, :, None]
        e = 0.5 * (self.velocities**2 + w2 * self.amplitudes**2)
        return np.asarray(e.sum(axis=-1))

    @property
    def energy(self) -> FloatArray:
        """Total mechanical energy ``(T,)`` in the modal subspace."""
        return np.asarray(self.mode_energy.sum(axis=-1))

    def displacement(self, index: int) -> FloatArray:
        """Nodal displacements ``(N, C)`` at sample ``index`` (lowest-p modes)."""
        return self.modes.reconstruct(self.amplitudes[index])

    def displacements(self) -> FloatArray:
        """Nodal displacements at every sample, shape ``(T, N, C)``."""
        t, _, c = self.amplitudes.shape
        n = self.modes.n_nodes
        check_fits_in_memory(
            8 * t * n * c,
            f"displacements of {t} x {n} x {c} float64",
            "record fewer steps, or reconstruct one frame at a time with "
            "displacement()",
        )
        out = np.empty((t, n, c))
        for i in range(t):
            out[i] = self.displacement(i)
        return out


class SimulationInterrupted(ModalMotionError):
    """Raised on Ctrl-C during :func:`simulate`; ``partial`` holds the steps done."""

    def __init__(self, partial: ModalTrajectory) -> None:
        super().__init__(f"simulation interrupted after {partial.times.size - 1} steps")
        self.partial = partial


def _state(name: str, value: Any, p: int, c: int) -> FloatArray:
    if value is None:
        return np.zeros((p, c))
    arr = np.asarray(value, dtype=np.float64)
    if arr.shape != (p, c) or not np.all(np.isfinite(arr)):
        raise InputError(
            f"{name} of shape {arr.shape} must be finite of shape ({p}, {c})"
        )
    return arr.copy()


def _force_source(
    modes: ModeSet,
    force: ForceSpec,
    modal_force: ForceSpec,
    n_steps: int,
    c: int,
) -> Callable[[int, float, FloatArray], FloatArray] | None:
    """Return ``g(k, t, q) -> (p, C)`` modal force at step ``k``, or None."""
    if force is not None and modal_force is not None:
        raise InputError("give force (nodal) or modal_force, not both")
    p, n = modes.n_modes, modes.n_nodes
    if force is None and modal_force is None:
        return None
    nodal = force is not None
    spec = force if nodal else modal_force
    rows = n if nodal else p
    label = "force" if nodal else "modal_force"
    if callable(spec):
        fn = spec

        def from_callable(_k: int, t: float, q: FloatArray) -> FloatArray:
            arg = modes.reconstruct(q) if nodal else q
            value = np.asarray(fn(t, arg), dtype=np.float64)
            if value.shape != (rows, c) or not np.all(np.isfinite(value)):
                raise InputError(
                    f"{label}(t={t:g}) returned shape {value.shape}; expected finite "
                    f"({rows}, {c})"
                )
            return modes.project_force(value) if nodal else value

        return from_callable
    arr = np.asarray(spec, dtype=np.float64)
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{label} has non-finite values")
    if arr.shape == (rows, c):
        const = modes.project_force(arr) if nodal else arr.copy()
        return lambda _k, _t, _q: const
    if arr.shape == (n_steps + 1, rows, c):
        samples = (
            np.stack([modes.project_force(arr[k]) for k in range(n_steps + 1)])
            if nodal
            else arr.copy()
        )
        return lambda k, _t, _q: samples[k]
    raise InputError(
        f"{label} has shape {arr.shape}; expected ({rows}, {c}) (constant) or "
        f"({n_steps + 1}, {rows}, {c}) (one per time step, n_steps + 1 samples)"
    )


def _pulses(
    modes: ModeSet, pulses: Sequence[tuple[Any, float, float]], c: int
) -> list[tuple[FloatArray, float, float]]:
    """Validated rectangular pulses as ``(modal pattern (p, C), t0, t1)``."""
    out = []
    for i, item in enumerate(pulses):
        try:
            nodal, t_start, t_end = item
        except (TypeError, ValueError):
            raise InputError(
                f"pulses[{i}] must be (force (N, C), t_start, t_end)"
            ) from None
        arr = np.asarray(nodal, dtype=np.float64)
        if arr.shape != (modes.n_nodes, c) or not np.all(np.isfinite(arr)):
            raise InputError(
                f"pulses[{i}] force of shape {arr.shape} must be finite "
                f"({modes.n_nodes}, {c})"
            )
        a, b = float(t_start), float(t_end)
        if not (math.isfinite(a) and b >= a) or math.isnan(b):
            raise InputError(
                f"pulses[{i}] window {a!r}..{b!r} needs a finite start before the end"
            )
        out.append((np.asarray(modes.project_force(arr)), a, b))
    return out


def _split_step(
    step_map: StepMap,
    w2: FloatArray,
    damp: FloatArray,
    method: str,
    t_start: float,
    h: float,
    q: FloatArray,
    v: FloatArray,
    f0: FloatArray,
    f1: FloatArray,
    boxes: list[tuple[FloatArray, float, float]],
) -> tuple[FloatArray, FloatArray]:
    """One step with the linear force ``f0 -> f1`` plus the pulses, split at edges."""
    t_end = t_start + h
    tol = 1e-12 * max(1.0, abs(t_end))
    cuts = sorted(
        {e for _, a, b in boxes for e in (a, b) if t_start + tol < e < t_end - tol}
    )
    bounds = [t_start, *cuts, t_end]

    def held(s_a: float, s_b: float) -> FloatArray:
        mid = 0.5 * (s_a + s_b)
        total = np.zeros_like(q)
        for pattern, a, b in boxes:
            if a <= mid < b:
                total = total + pattern
        return total

    if len(bounds) == 2:
        pulse = held(t_start, t_end)
        return step_map.apply(q, v, f0 + pulse, f1 + pulse)
    build = exact_step_map if method == "exact" else newmark_step_map
    for s_a, s_b in itertools.pairwise(bounds):
        sub = build(w2, damp, s_b - s_a)
        fa = f0 + (f1 - f0) * ((s_a - t_start) / h)
        fb = f0 + (f1 - f0) * ((s_b - t_start) / h)
        pulse = held(s_a, s_b)
        q, v = sub.apply(q, v, fa + pulse, fb + pulse)
    return q, v


def simulate(
    modes: ModeSet,
    *,
    dt: float,
    n_steps: int,
    force: ForceSpec = None,
    modal_force: ForceSpec = None,
    damping: Any = 0.0,
    q0: Any = None,
    v0: Any = None,
    t0: float = 0.0,
    method: Literal["exact", "newmark"] = "exact",
    n_components: int = 3,
    callback: Callable[[int], None] | None = None,
    pulses: Sequence[tuple[Any, float, float]] = (),
) -> ModalTrajectory:
    r"""Integrate ``q_i'' + c_i q_i' + omega_i^2 q_i = f_i(t)`` for the given modes.

    Parameters
    ----------
    modes : ModeSet
        The ``p`` modes (analytic or numerical); ``f = Phi^T F``.
    dt : float
        Time step ``> 0`` (any size for ``method="exact"``).
    n_steps : int
        Number of steps; ``n_steps + 1`` samples are recorded.
    force : array or callable, optional
        Nodal forces: ``(N, C)`` constant, ``(n_steps + 1, N, C)`` sampled at
        every step (linear in between), or ``F(t, U) -> (N, C)`` of the time
        and the current displacements ``U (N, C)`` (image forces).
    modal_force : array or callable, optional
        The same directly in modal space: ``(p, C)``, ``(n_steps + 1, p, C)``
        or ``f(t, q) -> (p, C)``. Exclusive with ``force``.
    damping : float or array_like, shape (p,)
        Modal damping coefficients ``c_i >= 0`` (see
        :func:`~modalmotion.dynamics.damping.damping_coefficients`).
    q0, v0 : array_like, shape (p, C), optional
        Initial amplitudes and velocities (default zero).
    t0 : float
        Time of the first sample.
    method : {"exact", "newmark"}
        The closed-form step (exact for forces linear over each step) or
        Newmark's average-acceleration rule.
    n_components : int, default 3
        Components ``C`` per node (x, y, z).
    callback : callable, optional
        Called with the step number after every step (progress bars).
    pulses : sequence of (force, t_start, t_end)
        Rectangular pulses, added to any other force: the nodal force
        ``(N, C)`` held constant from ``t_start`` to ``t_end`` (s, ``t_end``
        may be ``inf``) and zero outside. A step that a pulse's edge cuts is
        split at the edge (closed-form sub-steps), so the force integrated is
        the one written, at any ``dt`` (a sampled force is linear between
        samples: a window would ramp over a step).

    Returns
    -------
    ModalTrajectory
        ``times (T,)``, ``amplitudes`` and ``velocities`` ``(T, p, C)``.

    Raises
    ------
    SimulationInterrupted
        On Ctrl-C, carrying the trajectory computed so far.

    Notes
    -----
    A callable force depends on the state at the end of the step, so each
    step is a predictor-corrector pair: a step with the force held at its
    start value predicts the end state, the force is evaluated there, and
    the step is redone with the force linear between the two values. Each
    step evaluates the callable twice.
    """
    h = as_positive("dt", dt)
    steps = as_count("n_steps", n_steps, low=0)
    c = as_count("n_components", n_components)
    p = modes.n_modes
    w2 = np.asarray(modes.omega2)
    damp = np.broadcast_to(np.asarray(damping, dtype=np.float64), (p,)).copy()
    if method == "exact":
        step_map: StepMap = exact_step_map(w2, damp, h)
    elif method == "newmark":
        step_map = newmark_step_map(w2, damp, h)
    else:
        raise InputError(f"method={method!r} is unknown; expected 'exact' or 'newmark'")
    q = _state("q0", q0, p, c)
    v = _state("v0", v0, p, c)
    source = _force_source(modes, force, modal_force, steps, c)
    boxes = _pulses(modes, pulses, c)
    start = float(t0)
    times = np.asarray(start + h * np.arange(steps + 1), dtype=np.float64)
    amps = np.empty((steps + 1, p, c))
    vels = np.empty((steps + 1, p, c))
    amps[0], vels[0] = q, v
    zero = np.zeros((p, c))
    f_now = zero if source is None else source(0, start, q)
    done = 0
    try:
        for k in range(steps):
            t1 = times[k + 1]
            if boxes:
                f_end = f_now if source is None else source(k + 1, t1, q)
                q, v = _split_step(
                    step_map, w2, damp, method, times[k], h, q, v, f_now, f_end, boxes
                )
                f_now = f_end
            elif source is None:
                q, v = step_map.apply(q, v, zero, zero)
            elif callable(force) or callable(modal_force):
                q_pred, _ = step_map.apply(q, v, f_now, f_now)
                f_end = source(k + 1, t1, q_pred)
                q, v = step_map.apply(q, v, f_now, f_end)
                f_now = source(k + 1, t1, q)
            else:
                f_end = source(k + 1, t1, q)
                q, v = step_map.apply(q, v, f_now, f_end)
                f_now = f_end
            amps[k + 1], vels[k + 1] = q, v
            done = k + 1
            if callback is not None:
                callback(done)
    except KeyboardInterrupt:
        partial = ModalTrajectory(
            modes=modes,
            times=times[: done + 1].copy(),
            amplitudes=amps[: done + 1].copy(),
            velocities=vels[: done + 1].copy(),
            damping=damp,
            completed=False,
        )
        raise SimulationInterrupted(partial) from None
    return ModalTrajectory(
        modes=modes, times=times, amplitudes=amps, velocities=vels, damping=damp
    )
