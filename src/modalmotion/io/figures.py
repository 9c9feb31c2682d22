"""Figures as PNG files (matplotlib, Agg backend), written atomically."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from modalmotion.io.atomic import atomic_path

if TYPE_CHECKING:
    from modalmotion.core import DispersionCurve, Lattice, ModeSet

__all__ = [
    "plot_amplitudes",
    "plot_branches",
    "plot_cohort",
    "plot_contours_over_frames",
    "plot_dispersion",
    "plot_dominant_modes",
    "plot_energy",
    "plot_mode_shapes",
    "plot_size_curve",
    "plot_truncation_error",
]


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig: Any, path: str | os.PathLike[str]) -> Path:
    target = Path(path)
    with atomic_path(target) as tmp:
        fig.savefig(tmp, format="png", dpi=120, bbox_inches="tight")
    _pyplot().close(fig)
    return target


def plot_dispersion(
    curves: Sequence[DispersionCurve],
    path: str | os.PathLike[str],
    *,
    title: str,
    labels: Sequence[str] | None = None,
) -> Path:
    """Plot dispersion curves ``omega(k)`` with the lattice's modes as dots."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for i, curve in enumerate(curves):
        label = labels[i] if labels is not None else f"axis {curve.axis}"
        (line,) = ax.plot(curve.k, curve.omega, lw=1.5, label=label)
        ax.plot(curve.k_modes, curve.omega_modes, "o", color=line.get_color(), ms=5)
    ax.set_xlabel("wave number k (rad per node spacing)")
    ax.set_ylabel("angular frequency omega")
    ax.set_title(title)
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_mode_shapes(
    lattice: Lattice, modes: ModeSet, path: str | os.PathLike[str], *, title: str
) -> Path:
    """Show the first modes of a 2D lattice as images over the node grid."""
    plt = _pyplot()
    count = min(modes.n_modes, 12)
    cols = min(count, 6)
    rows = (count + cols - 1) // cols
    fig, axes = plt.subplots(
        rows, cols, figsize=(2.0 * cols, 2.1 * rows), squeeze=False
    )
    vectors = modes.vectors
    for i, ax in enumerate(axes.ravel()):
        ax.set_axis_off()
        if i >= count:
            continue
        img = vectors[:, i].reshape(lattice.shape[0], -1)
        lim = float(np.abs(img).max()) or 1.0
        ax.imshow(img, cmap="RdBu_r", vmin=-lim, vmax=lim, interpolation="nearest")
        k = ",".join(str(int(v)) for v in modes.wavenumbers[i])
        ax.set_title(f"({k}) w2={modes.omega2[i]:.3g}", fontsize=7)
    fig.suptitle(title, fontsize=9)
    return _save(fig, path)


def plot_truncation_error(
    errors: dict[str, np.ndarray], path: str | os.PathLike[str], *, title: str
) -> Path:
    """Plot relative reconstruction error against the number of modes ``p``."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for label, err in errors.items():
        p = np.arange(err.size)
        ax.semilogy(p[1:], np.maximum(err[1:], 1e-17), label=label)
    ax.set_xscale("log")
    ax.set_xlabel("number of modes p")
    ax.set_ylabel("relative reconstruction error")
    ax.set_title(title)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return _save(fig, path)


def plot_amplitudes(
    times: np.ndarray,
    amplitudes: np.ndarray,
    labels: Sequence[str],
    path: str | os.PathLike[str],
    *,
    title: str,
) -> Path:
    """Plot the magnitude of modal amplitudes ``|q_i(t)|`` (one line per mode)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for series, label in zip(amplitudes, labels, strict=True):
        ax.plot(times, series, lw=1.2, label=label)
    ax.set_xlabel("time")
    ax.set_ylabel("|q| (per mode, over x, y, z)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper right")
    return _save(fig, path)


def plot_dominant_modes(
    times: np.ndarray,
    amplitudes: np.ndarray,
    modes: ModeSet,
    path: str | os.PathLike[str],
    *,
    title: str,
    count: int = 6,
) -> Path:
    """Plot ``|q_i(t)|`` of the ``count`` modes with the largest peak amplitude.

    ``amplitudes`` is ``(T, p, C)``; each line is labelled with the mode's wave
    numbers and angular frequency.
    """
    magnitude = np.linalg.norm(amplitudes, axis=-1).T  # (p, T)
    top = np.argsort(-magnitude.max(axis=1), kind="stable")[:count]
    labels = [
        f"mode {i} ({', '.join(map(str, modes.wavenumbers[i]))}) w={modes.omega[i]:.3g}"
        for i in top
    ]
    return plot_amplitudes(times, magnitude[top], labels, path, title=title)


def plot_energy(
    times: np.ndarray, energy: np.ndarray, path: str | os.PathLike[str], *, title: str
) -> Path:
    """Plot the total modal energy over time."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot(times, energy, lw=1.4)
    ax.set_xlabel("time")
    ax.set_ylabel("energy (kinetic + potential)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_branches(
    distance: np.ndarray,
    omega: np.ndarray,
    ticks: Sequence[tuple[float, str]],
    path: str | os.PathLike[str],
    *,
    title: str,
) -> Path:
    """Plot the three branches ``omega_s(k)`` along a path of wave vectors."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for s in range(omega.shape[1]):
        ax.plot(distance, omega[:, s], lw=1.5, label=f"branch {s + 1}")
    for t, _ in ticks:
        ax.axvline(t, color="0.7", lw=0.7)
    ax.set_xticks([t for t, _ in ticks], [("Γ" if n == "G" else n) for _, n in ticks])
    ax.set_xlim(distance[0], distance[-1])
    ax.set_ylabel("angular frequency omega")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, axis="y")
    return _save(fig, path)


def plot_contours_over_frames(
    frames: Sequence[Any],
    extent: Sequence[float],
    tracked: Sequence[Any],
    titles: Sequence[str],
    path: str | os.PathLike[str],
    *,
    manual: Sequence[Any | None] | None = None,
    window: Sequence[float] | None = None,
) -> Path:
    """Tracked (and manual) contours drawn over 2D frames, one panel a frame.

    Parameters
    ----------
    frames : sequence of arrays (X, Y)
        The frames' intensities (shown with y down, as the scanner shows them).
    extent : (x0, x1, y0, y1)
        World mm of the frames' pixel edges (``imshow`` extent).
    tracked : sequence of arrays (N, 2 or 3)
        Contour nodes (mm) per panel.
    titles : sequence of str
    manual : sequence of arrays or None, optional
        Manual contours (mm) to compare with, per panel.
    window : (x0, x1, y0, y1), optional
        The part of the frames shown (mm).
    """
    plt = _pyplot()
    n = len(frames)
    fig, axes = plt.subplots(1, n, figsize=(2.6 * n, 3.3), squeeze=False)
    for k, ax in enumerate(axes[0]):
        img = np.asarray(frames[k], dtype=np.float64)
        top = float(np.percentile(img, 99.5)) or 1.0
        ax.imshow(img.T, cmap="gray", extent=extent, vmin=0, vmax=top, origin="upper")
        if manual is not None and manual[k] is not None:
            m = np.asarray(manual[k])
            ax.plot(*np.vstack((m, m[:1]))[:, :2].T, color="#00c8ff", lw=1.2)
        x = np.asarray(tracked[k])
        ax.plot(*np.vstack((x, x[:1]))[:, :2].T, color="#ff3030", lw=1.2)
        if window is not None:
            ax.set_xlim(window[0], window[1])
            ax.set_ylim(window[3], window[2])
        ax.set_title(titles[k], fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle(
        "red: tracked contour"
        + ("; blue: manual contour" if manual is not None else ""),
        fontsize=9,
    )
    return _save(fig, path)


def plot_size_curve(
    times: Any,
    sizes: Any,
    path: str | os.PathLike[str],
    *,
    ed: Sequence[int] = (),
    es: Sequence[int] = (),
    flagged: Sequence[int] = (),
    reference: Sequence[tuple[float, float]] = (),
    ylabel: str = "area (mm$^2$)",
    title: str = "",
) -> Path:
    """Area or volume against time, with ED / ES and flagged frames marked.

    ``reference`` holds ``(time s, size)`` points to compare with (manual
    measurements).
    """
    plt = _pyplot()
    t = np.asarray(times, dtype=np.float64)
    v = np.asarray(sizes, dtype=np.float64)
    fig, ax = plt.subplots(figsize=(7.5, 3.0))
    ax.plot(t, v, color="#444", lw=1.2, label="tracked")
    if len(ed):
        ax.plot(t[list(ed)], v[list(ed)], "^", color="#d62728", label="ED (detected)")
    if len(es):
        ax.plot(t[list(es)], v[list(es)], "v", color="#1f77b4", label="ES (detected)")
    if len(flagged):
        ax.plot(
            t[list(flagged)],
            v[list(flagged)],
            "x",
            color="#ff7f0e",
            label="flagged (low confidence)",
        )
    if len(reference):
        r = np.asarray(reference, dtype=np.float64)
        ax.plot(r[:, 0], r[:, 1], "o", mfc="none", color="k", label="manual")
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=5, loc="upper center", bbox_to_anchor=(0.5, -0.2))
    return _save(fig, path)


def plot_cohort(
    path: str | os.PathLike[str],
    *,
    metric: Any,
    scores: Any,
    explained: Any,
    phases: Any,
    curves: dict[str, Any],
    metric_name: str = "ejection fraction (%)",
    size_name: str = "volume (mL)",
    outliers: Any = None,
    title: str = "",
) -> Path:
    """Four panels of a cohort: metric distribution, PC1-PC2 scores, variance, curves.

    Parameters
    ----------
    metric : array_like, shape (S,)
        The subjects' EF (or FAC), colouring the scores.
    scores : array_like, shape (S, K)
        Coordinates on the principal modes of variation (``K >= 1``).
    explained : array_like, shape (K,)
        Fraction of variance per component.
    phases : array_like, shape (P,)
        Cycle phases in ``[0, 1)``.
    curves : dict
        Label to size per phase ``(P,)``: the mean motion, mean +- 2 SD.
    outliers : array_like of bool, shape (S,), optional
        Subjects ringed in red.
    """
    plt = _pyplot()
    m = np.asarray(metric, dtype=np.float64)
    sc = np.asarray(scores, dtype=np.float64)
    ex = np.asarray(explained, dtype=np.float64)
    fig, axes = plt.subplots(1, 4, figsize=(18, 4.0), layout="constrained")
    axes[0].hist(m, bins=min(12, max(3, len(m) // 2)), color="#4c72b0", edgecolor="w")
    axes[0].set_xlabel(metric_name)
    axes[0].set_ylabel("subjects")
    axes[0].set_title(f"{len(m)} subjects", fontsize=10)
    y = sc[:, 1] if sc.shape[1] > 1 else np.zeros(len(sc))
    pts = axes[1].scatter(sc[:, 0], y, c=m, cmap="viridis", s=28)
    if outliers is not None and np.any(outliers):
        o = np.asarray(outliers, dtype=bool)
        axes[1].scatter(sc[o, 0], y[o], s=110, facecolors="none", edgecolors="r")
    fig.colorbar(pts, ax=axes[1], label=metric_name, pad=0.02)
    axes[1].set_xlabel(f"score on mode of variation 1 (mm; {100 * ex[0]:.0f} %)")
    axes[1].set_ylabel(
        f"mode of variation 2 (mm; {100 * ex[1]:.0f} %)" if len(ex) > 1 else ""
    )
    axes[1].set_title("subjects' scores", fontsize=10)
    k = min(10, len(ex))
    axes[2].bar(np.arange(1, k + 1), 100 * ex[:k], color="#55a868")
    axes[2].plot(np.arange(1, k + 1), 100 * np.cumsum(ex[:k]), "k.-", lw=1)
    axes[2].set_xlabel("mode of variation")
    axes[2].set_ylabel("% of the cohort's variance")
    axes[2].set_title("variance (bars) and cumulative", fontsize=10)
    ph = np.asarray(phases, dtype=np.float64)
    for label, v in curves.items():
        vv = np.asarray(v, dtype=np.float64)
        axes[3].plot(np.append(ph, 1.0), np.append(vv, vv[0]), lw=1.5, label=label)
    axes[3].set_xlabel("cycle phase (0: end-diastole)")
    axes[3].set_ylabel(size_name)
    axes[3].legend(fontsize=8)
    axes[3].set_title("mean motion and mode 1 at \u00b12 SD", fontsize=10)
    for ax in axes:
        ax.grid(alpha=0.3)
    if title:
        fig.suptitle(title, fontsize=11)
    return _save(fig, path)
