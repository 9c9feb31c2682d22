"""Cohorts in modal space: many subjects' motions on one lattice, compared.

Every subject is tracked with the same lattice (the same grid), so node
``n`` of one subject corresponds to node ``n`` of another, and the lowest
``p`` analytic modes of that lattice are a common basis for all of them.
A subject's motion becomes ``P x p x 3`` numbers:

1. **One normalised cycle.** The node trajectories ``(T, N, 3)`` are
   resampled at ``P`` phases of one cardiac cycle with end-diastole (the
   largest volume or area) at phase 0 (:func:`normalised_cycle`).
2. **Position and size removed** (``normalise="size"``, the default): each
   subject's shapes are centred on its end-diastolic node centroid and
   scaled by ``(s_ref / s_i)`` with ``s = EDV^(1/3)`` (``area^(1/2)`` in
   2D), ``s_ref`` the cohort's geometric mean, so that motions of hearts
   of different sizes compare (an ejection fraction is scale-free);
   ``"none"`` keeps millimetres as tracked, centred only.
3. **Modal amplitudes** ``q_i(phase) = Phi^T M (X_i(phase) - X_i(0))``
   with the fast transform.

Then the mean motion, the principal modes of variation (PCA of the
flattened amplitude trajectories), each subject's scores, its RMS distance
to the mean motion (mm) and a Mahalanobis distance over the leading
components with a chi-square outlier test (:class:`CohortModel`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.stats

from modalmotion._typing import FloatArray
from modalmotion.core import Lattice
from modalmotion.errors import InputError
from modalmotion.imaging.contour import LatticeContour
from modalmotion.imaging.cycles import cardiac_cycle
from modalmotion.imaging.surface import LatticeSurface

__all__ = ["CohortModel", "cohort_model", "normalised_cycle", "shape_sizes"]


def shape_sizes(nodes: Any, grid: Sequence[int]) -> FloatArray:
    """Volume (mL; grid of two sizes) or area (mm^2; one size) of each shape.

    Parameters
    ----------
    nodes : array_like, shape (T, N, 3)
        Node positions (mm) over the lattice ``grid``.
    grid : sequence of int
        ``(n_rings, n_around)`` of a closed surface or ``(n,)`` of a contour.
    """
    x = np.asarray(nodes, dtype=np.float64)
    g = tuple(int(v) for v in grid)
    if x.ndim != 3 or x.shape[1:] != (math.prod(g), 3):
        raise InputError(f"nodes of shape {x.shape} do not match grid {g}")
    if len(g) == 2:
        return np.array([LatticeSurface(xt, g).volume() / 1e3 for xt in x])
    if len(g) == 1:
        normal = _plane_normal(x[0])
        return np.array([LatticeContour(xt.copy(), normal).area() for xt in x])
    raise InputError(f"grid {g} must have one size (contour) or two (surface)")


def _plane_normal(x: FloatArray) -> FloatArray:
    c = x - x.mean(axis=0)
    return np.asarray(np.linalg.svd(c, full_matrices=False)[2][-1])


def _interp(t: FloatArray, x: FloatArray, query: FloatArray) -> FloatArray:
    """Linear interpolation of frames ``x (T, ...)`` at ``query`` (clamped)."""
    q = np.clip(query, t[0], t[-1])
    j = np.clip(np.searchsorted(t, q, side="right") - 1, 0, len(t) - 2)
    w = ((q - t[j]) / (t[j + 1] - t[j])).reshape(-1, *([1] * (x.ndim - 1)))
    return np.asarray((1.0 - w) * x[j] + w * x[j + 1])


MAX_PHASES = 10_000
"""Most samples of the normalised cycle (a cine has tens of frames a beat)."""


def normalised_cycle(
    nodes: Any, times: Any, sizes: Any, *, phases: int = 20
) -> tuple[FloatArray, float]:
    """Resample node trajectories at ``phases`` phases of one cycle, ED first.

    A clip shorter than 1.5 periods is taken as one cycle sampled evenly
    (its period the span plus one frame step, as a phantom or a gated cine
    is) and wrapped, with end-diastole at the peak of a smooth periodic fit
    of the size curve (up to 3 harmonics), between frames if need be: the
    curve is flat around end-diastole, and picking the largest frame would
    let noise shift a whole cycle by a frame. A longer clip gives its first
    complete beat (from a detected end-diastole, over the period found by
    the autocorrelation of the size curve).

    Parameters
    ----------
    nodes : array_like, shape (T, N, 3)
        Node positions (mm), ``T >= 4``.
    times : array_like, shape (T,)
        Seconds, increasing.
    sizes : array_like, shape (T,)
        Volume or area per frame (end-diastole is the largest).
    phases : int, default 20
        Samples over the cycle; phase ``k / phases``.

    Returns
    -------
    positions : ndarray, shape (phases, N, 3)
        Phase 0 is end-diastole.
    period : float
        The cycle's length (s).
    """
    x = np.asarray(nodes, dtype=np.float64)
    t = np.asarray(times, dtype=np.float64)
    v = np.asarray(sizes, dtype=np.float64)
    if x.ndim != 3 or len(x) < 4 or t.shape != (len(x),) or v.shape != (len(x),):
        raise InputError(
            f"nodes {x.shape}, times {t.shape} and sizes {v.shape} must be 4 frames "
            "or more, one time and one size per frame"
        )
    if not np.all(np.diff(t) > 0):
        raise InputError("times must increase")
    if not 2 <= phases <= MAX_PHASES:  # 1e11 was a MemoryError
        raise InputError(f"phases={phases} must be 2 to {MAX_PHASES}")
    step = float(np.median(np.diff(t)))
    one_cycle = float(t[-1] - t[0] + step)
    cycle = cardiac_cycle(v, t)
    period = cycle.period
    grid = np.arange(phases) / phases
    if (
        math.isfinite(period)
        and cycle.beats
        and t[-1] - t[0] >= 1.5 * period
        and _repeats(t, v, period)
    ):
        start = float(t[cycle.beats[0].ed])
        return _interp(t, x, start + grid * period), period
    # one cycle: wrap the first frame after the last; end-diastole at the
    # peak of a smooth periodic fit (not the largest frame: near ED the
    # curve is flat, and ties in noise would shift whole cycles by a frame)
    ed = _peak_phase(np.mod(t - t[0], one_cycle) / one_cycle, v)
    tt = np.concatenate([t, t[:1] + one_cycle])
    xx = np.concatenate([x, x[:1]])
    query = np.mod((ed + grid) * one_cycle, one_cycle) + t[0]
    return _interp(tt, xx, query), one_cycle


def _repeats(t: FloatArray, v: FloatArray, period: float) -> bool:
    """Whether the size curve repeats after ``period`` (RMS change < 20 % of range)."""
    later = t[t + period <= t[-1]]
    if len(later) < 3:
        return False
    change = np.interp(later + period, t, v) - np.interp(later, t, v)
    return bool(np.sqrt(np.mean(change**2)) < 0.2 * np.ptp(v))


def _peak_phase(phase: FloatArray, v: FloatArray) -> float:
    """Phase in [0, 1) of the maximum of a least-squares Fourier fit of ``v``.

    Up to 3 harmonics (fewer for few frames: at most ``(T - 1) // 2``).
    """
    h = max(1, min(3, (len(v) - 1) // 2))
    k = np.arange(1, h + 1)

    def basis(p: FloatArray) -> FloatArray:
        a = 2.0 * np.pi * np.outer(p, k)
        return np.hstack([np.ones((len(p), 1)), np.cos(a), np.sin(a)])

    coef = np.linalg.lstsq(basis(phase), v, rcond=None)[0]
    n = 4096
    fit = basis(np.arange(n) / n) @ coef
    i = int(np.argmax(fit))
    y0, y1, y2 = fit[i - 1], fit[i], fit[(i + 1) % n]  # parabola through the top
    curv = y0 - 2.0 * y1 + y2
    step = 0.5 * (y0 - y2) / curv if curv < 0 else 0.0
    return float(np.mod((i + step) / n, 1.0))


@dataclass(frozen=True, eq=False)
class CohortModel:
    """A cohort's motions in the lowest modes of one lattice, and their PCA.

    Attributes
    ----------
    ids : tuple of str
        The subjects, in the order of the arrays.
    grid : tuple of int
        The common lattice's grid.
    phases : ndarray, shape (P,)
        Phases in ``[0, 1)``; 0 is end-diastole.
    reference : ndarray, shape (N, 3)
        The mean end-diastolic shape (mm, centred at the origin).
    amplitudes : ndarray, shape (S, P, p, 3)
        Each subject's modal amplitudes of ``X(phase) - X(0)`` (mm, the mass
        being 1 per node).
    mean : ndarray, shape (P, p, 3)
        The mean motion's amplitudes.
    components : ndarray, shape (K, P, p, 3)
        Principal modes of variation (unit norm; sign: largest entry
        positive), ``K = min(S - 1, P p 3)``.
    variances : ndarray, shape (K,)
        Variance of the scores along each component (mm^2).
    scores : ndarray, shape (S, K)
        Each subject's coordinates on the components (mm).
    scales : ndarray, shape (S,)
        The size factor applied to each subject (1 with ``normalise="none"``).
    periods_s : ndarray, shape (S,)
        Each subject's cycle length.
    """

    ids: tuple[str, ...]
    grid: tuple[int, ...]
    phases: FloatArray
    reference: FloatArray
    amplitudes: FloatArray
    mean: FloatArray
    components: FloatArray
    variances: FloatArray
    scores: FloatArray
    scales: FloatArray
    periods_s: FloatArray

    @property
    def lattice(self) -> Lattice:
        """The common lattice (closed chain for contours, cylinder for surfaces)."""
        if len(self.grid) == 1:
            return Lattice.chain(self.grid[0], closed=True)
        return Lattice.cylinder(*self.grid)

    @property
    def n_modes(self) -> int:
        """Modes ``p`` of the description."""
        return int(self.amplitudes.shape[2])

    @property
    def explained(self) -> FloatArray:
        """Fraction of the cohort's variance along each component, ``(K,)``."""
        total = float(self.variances.sum())
        return self.variances / total if total > 0 else np.zeros_like(self.variances)

    def motion(self, coefficients: dict[int, float] | None = None) -> FloatArray:
        """Shapes ``(P, N, 3)`` of the mean motion plus components.

        Parameters
        ----------
        coefficients : dict, optional
            ``{k: c}`` adds ``c`` standard deviations of component ``k``:
            ``{0: 2.0}`` is the mean + 2 SD along the first mode of
            variation.
        """
        q = self.mean.copy()
        for k, c in (coefficients or {}).items():
            if not 0 <= k < len(self.variances):
                raise InputError(
                    f"component {k} is outside 0..{len(self.variances) - 1}"
                )
            q = q + c * math.sqrt(self.variances[k]) * self.components[k]
        modes = self.lattice.lowest_modes(self.n_modes)
        return np.stack([self.reference + modes.reconstruct(qp) for qp in q])

    def distances_mm(self) -> FloatArray:
        """RMS distance (mm, over nodes and phases) of each subject to the mean."""
        n = self.reference.shape[0]
        d = self.amplitudes - self.mean[None]
        sq = np.einsum("spmc,spmc->s", d, d) / (n * len(self.phases))
        return np.asarray(np.sqrt(sq), dtype=np.float64)

    def mahalanobis(self, *, fraction: float = 0.9) -> tuple[FloatArray, int]:
        """Mahalanobis distance over the leading components.

        The components kept hold ``fraction`` of the variance.

        Returns
        -------
        distance : ndarray, shape (S,)
        k : int
            Components used.
        """
        cum = np.cumsum(self.explained)
        k = min(int(np.searchsorted(cum, fraction)) + 1, len(self.variances))
        var = np.maximum(self.variances[:k], 1e-300)
        return np.sqrt((self.scores[:, :k] ** 2 / var).sum(axis=1)), k

    def outliers(self, *, fraction: float = 0.9, alpha: float = 0.01) -> FloatArray:
        """Subjects whose squared Mahalanobis distance exceeds chi2(1 - alpha, k)."""
        d, k = self.mahalanobis(fraction=fraction)
        limit = float(scipy.stats.chi2.ppf(1.0 - alpha, k))
        return np.asarray(d**2 > limit)


def cohort_model(
    ids: Sequence[str],
    trajectories: Sequence[Any],
    times: Sequence[Any],
    grid: Sequence[int],
    *,
    n_modes: int = 30,
    phases: int = 20,
    normalise: str = "size",
) -> CohortModel:
    """Build the cohort's modal description and its principal modes of variation.

    Parameters
    ----------
    ids : sequence of str
        One per subject (``S >= 3``).
    trajectories : sequence of array_like, each (T_i, N, 3)
        Tracked node positions (mm) on the common ``grid``; frame counts may
        differ.
    times : sequence of array_like, each (T_i,)
        Seconds.
    grid : sequence of int
        The common lattice's grid.
    n_modes : int, default 30
        Lowest modes ``p`` of the description.
    phases : int, default 20
        Samples of the normalised cycle.
    normalise : {"size", "none"}
        Remove each subject's size (see the module's notes) or keep mm.

    Returns
    -------
    CohortModel
    """
    g = tuple(int(v) for v in grid)
    if len(ids) < 3 or len(trajectories) != len(ids) or len(times) != len(ids):
        raise InputError(
            f"a cohort needs 3 subjects or more, one trajectory and one time list "
            f"each (got {len(ids)} ids, {len(trajectories)} trajectories)"
        )
    if normalise not in ("size", "none"):
        raise InputError(f"normalise={normalise!r} must be 'size' or 'none'")
    if not 2 <= phases <= MAX_PHASES:  # before any subject is resampled
        raise InputError(f"phases={phases} must be 2 to {MAX_PHASES}")
    n = math.prod(g)
    if not 1 <= n_modes <= n:
        raise InputError(f"n_modes={n_modes} is outside 1..{n}")
    cycles, periods, sizes0 = [], [], []
    for sid, x, t in zip(ids, trajectories, times, strict=True):
        xs = np.asarray(x, dtype=np.float64)
        if xs.ndim != 3 or xs.shape[1:] != (n, 3):
            raise InputError(
                f"subject {sid!r}: nodes of shape {xs.shape} are not on grid {g} "
                f"({n} nodes); the cohort needs one lattice for every subject"
            )
        sizes = shape_sizes(xs, g)
        cyc, period = normalised_cycle(xs, t, sizes, phases=phases)
        cycles.append(cyc - cyc[0].mean(axis=0))
        periods.append(period)
        sizes0.append(float(shape_sizes(cyc[:1], g)[0]))
    power = 1.0 / 3.0 if len(g) == 2 else 0.5
    s = np.array(sizes0) ** power
    scales = np.exp(np.log(s).mean()) / s if normalise == "size" else np.ones(len(s))
    shapes = np.stack(cycles) * scales[:, None, None, None]  # (S, P, N, 3)
    lattice = Lattice.chain(g[0], closed=True) if len(g) == 1 else Lattice.cylinder(*g)
    modes = lattice.lowest_modes(n_modes)
    q = np.stack(
        [np.stack([modes.project(xp - shape[0]) for xp in shape]) for shape in shapes]
    )  # (S, P, p, 3)
    mean = q.mean(axis=0)
    flat = (q - mean[None]).reshape(len(ids), -1)
    u, sv, vt = np.linalg.svd(flat, full_matrices=False)
    k = min(len(ids) - 1, flat.shape[1])
    u, sv, vt = u[:, :k], sv[:k], vt[:k]
    signs = np.sign(vt[np.arange(k), np.argmax(np.abs(vt), axis=1)])
    signs[signs == 0] = 1.0
    vt = vt * signs[:, None]
    scores = u * sv * signs
    variances = sv**2 / (len(ids) - 1)
    return CohortModel(
        ids=tuple(ids),
        grid=g,
        phases=np.arange(phases) / phases,
        reference=shapes[:, 0].mean(axis=0),
        amplitudes=q,
        mean=mean,
        components=vt.reshape(k, *mean.shape),
        variances=variances,
        scores=scores,
        scales=scales,
        periods_s=np.array(periods),
    )
