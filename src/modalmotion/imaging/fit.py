r"""Fitting and tracking a lattice surface with image forces in modal space.

The deformable model ``X = X0 + U`` (report section 1) with ``U`` in the span
of the lowest ``p`` modes of the surface lattice, ``U = Phi q``, is driven to
the equilibrium ``K U = F(X0 + U)`` of its springs against the image force
``F`` (the vector from each node to its nearest edge point, mm). In modal
space that is ``omega_i^2 q_i = f_i(q)`` with ``f = Phi^T F``; it is solved by
the relaxed fixed point

.. math:: q^{(n+1)} = \frac{f(q^{(n)}) + \alpha q^{(n)}}{\omega^2 + \alpha},

the modal static solution of a model with an extra spring ``alpha`` to its
current shape (a damped step that rigid modes also take safely: no division
by zero). It stops when the RMS nodal change of an iteration falls below
``tol`` mm (the modes are orthonormal, so that is ``|dq| / sqrt(N)``), or
after ``max_iterations``. ``stiffness`` is the ratio of the spring stiffness to
the image-force weight: 0 keeps only the low-pass of the ``p`` modes,
larger values smooth more.

Tracking (:func:`track_surface`) starts each frame from the previous frame's
amplitudes; the nodes keep their identity, so ``U_t = X_t - X_0`` is the
motion of the same material node from the reference frame.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core import Lattice, ModeSet
from modalmotion.core._validate import as_count, as_non_negative, as_positive
from modalmotion.imaging.edges import EdgeMap
from modalmotion.imaging.surface import LatticeSurface

__all__ = ["FitResult", "fit_surface", "surface_normals", "track_surface"]


def surface_normals(surface: LatticeSurface) -> FloatArray:
    """Outward unit normals ``(N, 3)`` at the nodes (area-weighted face normals)."""
    x = surface.nodes
    faces = surface.faces()
    t = x[faces]
    n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    out = np.zeros_like(x)
    for k in range(3):
        np.add.at(out, faces[:, k], n)
    norm = np.linalg.norm(out, axis=1, keepdims=True)
    return np.asarray(np.where(norm > 0, out / np.where(norm > 0, norm, 1.0), 0.0))


@dataclass(frozen=True, eq=False)
class FitResult:
    """A fitted surface.

    Attributes
    ----------
    surface : LatticeSurface
        ``X0 + Phi q``.
    amplitudes : ndarray, shape (p, 3)
        The modal amplitudes ``q`` (mm, unit mass).
    iterations : int
    converged : bool
        Whether the RMS nodal change fell below the tolerance.
    mean_distance : float
        Mean distance (mm) from the fitted nodes to their nearest edge points.
    """

    surface: LatticeSurface
    amplitudes: FloatArray
    iterations: int
    converged: bool
    mean_distance: float


def fit_surface(
    reference: LatticeSurface,
    edges: EdgeMap,
    *,
    modes: ModeSet | None = None,
    n_modes: int = 60,
    stiffness: float = 0.02,
    relaxation: float = 1.0,
    q0: Any = None,
    max_iterations: int = 200,
    tol: float = 1e-3,
    polarity: Literal["any", "along", "against"] = "any",
) -> FitResult:
    """Fit ``X0 + Phi q`` to the edges of one image.

    Parameters
    ----------
    reference : LatticeSurface
        The reference shape ``X0``.
    edges : EdgeMap
        Nearest-edge map of the image.
    modes : ModeSet, optional
        Modes of ``reference.lattice`` with the given stiffness (built when
        omitted, from ``n_modes``); pass them when fitting many frames.
    n_modes : int, default 60
        Number of modes ``p`` when ``modes`` is omitted.
    stiffness : float, default 0.02
        Spring stiffness relative to the image-force weight.
    relaxation : float, default 1.0
        The ``alpha`` of the fixed point (larger: smaller, safer steps).
    q0 : array_like, shape (p, 3), optional
        Starting amplitudes (default zero: start from ``X0``).
    max_iterations : int, default 200
    tol : float, default 1e-3
        Stop when the RMS nodal change is below this (mm).
    polarity : {"any", "along", "against"}
        Edge polarity filter (see :meth:`EdgeMap.force`).

    Returns
    -------
    FitResult
    """
    k = as_non_negative("stiffness", stiffness)
    alpha = as_positive("relaxation", relaxation)
    iters = as_count("max_iterations", max_iterations)
    tolerance = as_positive("tol", tol)
    if modes is None:
        lattice = Lattice.cylinder(*reference.grid, stiffness=max(k, 1e-300))
        modes = lattice.lowest_modes(as_count("n_modes", n_modes, high=lattice.n_nodes))
    w2 = np.asarray(modes.omega2) * (
        k / modes.lattice.stiffness[0] if modes.lattice else 1.0
    )
    x0 = reference.nodes
    q = np.zeros((modes.n_modes, 3)) if q0 is None else np.array(q0, dtype=np.float64)
    n = x0.shape[0]
    converged = False
    it = 0
    for it in range(1, iters + 1):  # noqa: B007 - the count is reported
        x = x0 + modes.reconstruct(q)
        normals = None
        if polarity != "any":
            normals = surface_normals(LatticeSurface(nodes=x, grid=reference.grid))
        force = edges.force(x, normals=normals, polarity=polarity)
        f = modes.project_force(force)
        q_new = (f + alpha * q) / (w2[:, None] + alpha)
        change = float(np.linalg.norm(q_new - q)) / math.sqrt(n)
        q = q_new
        if change < tolerance:
            converged = True
            break
    x = x0 + modes.reconstruct(q)
    dist = float(np.linalg.norm(edges.force(x), axis=1).mean())
    return FitResult(
        surface=LatticeSurface(nodes=x, grid=reference.grid),
        amplitudes=q,
        iterations=it,
        converged=converged,
        mean_distance=dist,
    )


def track_surface(
    reference: LatticeSurface,
    edge_maps: Iterable[EdgeMap],
    *,
    n_modes: int = 60,
    stiffness: float = 0.02,
    on_frame: Callable[[int, FitResult], None] | None = None,
    **fit_options: Any,
) -> list[FitResult]:
    """Fit every frame, each from the previous frame's amplitudes.

    ``edge_maps`` may be a generator (frames built one at a time). Returns the
    fits in frame order; ``on_frame(t, fit)`` is called after each.
    """
    k = as_non_negative("stiffness", stiffness)
    lattice = Lattice.cylinder(*reference.grid, stiffness=max(k, 1e-300))
    modes = lattice.lowest_modes(as_count("n_modes", n_modes, high=lattice.n_nodes))
    fits: list[FitResult] = []
    q = None
    for t, emap in enumerate(edge_maps):
        fit = fit_surface(
            reference, emap, modes=modes, stiffness=k, q0=q, **fit_options
        )
        fits.append(fit)
        q = fit.amplitudes
        if on_frame is not None:
            on_frame(t, fit)
    return fits
