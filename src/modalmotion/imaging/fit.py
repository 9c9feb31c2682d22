r"""Fitting and tracking a lattice surface with image forces in modal space.

The deformable model ``X = X0 + U`` (report section 1) with ``U`` in the span
of the lowest ``p`` modes of the surface lattice, ``U = Phi q``, is driven to
the equilibrium ``K U = F(X0 + U)`` of its springs against the image force
``F``. The force on node ``n`` is ``F_n = P_n (e_n - x_n)``: the vector to its
nearest edge point ``e_n`` through a projector ``P_n`` (the identity for a
point-to-point force, the edge normal's ``n n^T`` for point-to-plane),
blended over the 8 voxels around the node: ``F(x) = b - A x`` near the
current shape (:meth:`~modalmotion.imaging.edges.EdgeMap.linear_force`).
With ``A`` and ``b`` of the current shape held fixed the equilibrium is
linear in the amplitudes, and each iteration solves it exactly
(Gauss-Newton, the modal form of ICP), damped by ``alpha`` (Levenberg-Marquardt):

.. math:: \left(k\,\Omega^2 + \Phi^T A \Phi + \alpha I\right) q^{(n+1)}
          = \Phi^T \left(b - A X_0\right) + \alpha\, q^{(n)},

a ``3p x 3p`` symmetric positive-definite system (``Omega^2`` the modal
frequencies of the unit-stiffness lattice, ``k`` = ``stiffness``, the ratio of
the spring stiffness to the image-force weight: 0 keeps only the low-pass of
the ``p`` modes, larger values smooth more). The damping grows fourfold
whenever a step is not at least 10 % shorter than the one before (a
flip-flop between correspondences) and halves back toward ``alpha`` while
the steps shrink. Rigid modes (``omega = 0``) are
held by the image term and ``alpha``. The iteration stops when the RMS nodal
change falls below ``tol`` mm (the modes are orthonormal, so that is
``|dq| / sqrt(N)``), or after ``max_iterations``.

Tracking (:func:`track_surface`) starts each frame from the previous frame's
amplitudes; the nodes keep their identity, so ``U_t = X_t - X_0`` is the
motion of the same material node from the reference frame.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any, Literal, Protocol

import numpy as np
import scipy.linalg
from threadpoolctl import threadpool_limits

from modalmotion._typing import FloatArray
from modalmotion.core import Lattice, ModeSet
from modalmotion.core._validate import as_count, as_non_negative, as_positive
from modalmotion.errors import InputError
from modalmotion.imaging.edges import EdgeMap
from modalmotion.imaging.surface import LatticeSurface

__all__ = [
    "DeformableShape",
    "FitResult",
    "fit_surface",
    "stiff_lattice",
    "surface_normals",
    "track_surface",
]


class DeformableShape(Protocol):
    """What a fit needs of a shape: nodes, lattice, normals, a copy with new nodes.

    :class:`~modalmotion.imaging.surface.LatticeSurface` (surfaces in 3D) and
    :class:`~modalmotion.imaging.contour.LatticeContour` (closed contours in
    2D images) implement it.
    """

    @property
    def nodes(self) -> FloatArray:
        """Node positions ``(N, 3)`` (mm)."""
        ...

    @property
    def lattice(self) -> Lattice:
        """The lattice whose modes deform the shape."""
        ...

    def normals(self) -> FloatArray:
        """Outward unit normals ``(N, 3)``."""
        ...

    def with_nodes(self, nodes: Any) -> Any:
        """The same shape with other node positions."""
        ...


def stiff_lattice(shape: DeformableShape, stiffness: float) -> Lattice:
    """The shape's lattice with spring stiffness ``stiffness`` on every axis."""
    lat = shape.lattice
    return Lattice(lat.shape, closed=lat.closed, stiffness=max(stiffness, 1e-300))


def surface_normals(surface: LatticeSurface) -> FloatArray:
    """Outward unit normals ``(N, 3)`` at the nodes (area-weighted face normals)."""
    return surface.normals()


@dataclass(frozen=True, eq=False)
class FitResult:
    """A fitted surface.

    Attributes
    ----------
    surface : LatticeSurface or LatticeContour
        ``X0 + Phi q`` (the shape type of the reference).
    amplitudes : ndarray, shape (p, 3)
        The modal amplitudes ``q`` (mm, unit mass).
    iterations : int
    converged : bool
        Whether the RMS nodal change fell below the tolerance.
    mean_distance : float
        Mean distance (mm) from the fitted nodes to their nearest edge points.
    """

    surface: Any
    amplitudes: FloatArray
    iterations: int
    converged: bool
    mean_distance: float


def fit_surface(
    reference: DeformableShape,
    edges: EdgeMap,
    *,
    modes: ModeSet | None = None,
    n_modes: int = 60,
    stiffness: float = 0.3,
    relaxation: float = 0.01,
    q0: Any = None,
    max_iterations: int = 200,
    tol: float = 1e-3,
    polarity: Literal["any", "along", "against"] = "any",
    metric: Literal["auto", "point", "plane"] = "auto",
) -> FitResult:
    """Fit ``X0 + Phi q`` to the edges of one image.

    Parameters
    ----------
    reference : LatticeSurface or LatticeContour
        The reference shape ``X0`` (any :class:`DeformableShape`).
    edges : EdgeMap
        Nearest-edge map of the image.
    modes : ModeSet, optional
        Modes of ``reference.lattice`` with the given stiffness (built when
        omitted, from ``n_modes``); pass them when fitting many frames.
    n_modes : int, default 60
        Number of modes ``p`` when ``modes`` is omitted.
    stiffness : float, default 0.3
        Spring stiffness relative to the image-force weight.
    relaxation : float, default 0.01
        The damping ``alpha`` of each step (larger: smaller, safer steps).
    q0 : array_like, shape (p, 3), optional
        Starting amplitudes (default zero: start from ``X0``).
    max_iterations : int, default 200
    tol : float, default 1e-3
        Stop when the RMS nodal change is below this (mm).
    polarity : {"any", "along", "against"}
        Edge polarity filter (see :meth:`EdgeMap.force`).
    metric : {"auto", "point", "plane"}
        Point-to-point or point-to-plane force (see :meth:`EdgeMap.force`);
        ``"auto"``: plane when the edge map has normals (built with the
        gradient), point otherwise.

    Returns
    -------
    FitResult
    """
    k = as_non_negative("stiffness", stiffness)
    alpha = as_positive("relaxation", relaxation)
    iters = as_count("max_iterations", max_iterations)
    tolerance = as_positive("tol", tol)
    if modes is None:
        lattice = stiff_lattice(reference, k)
        modes = lattice.lowest_modes(as_count("n_modes", n_modes, high=lattice.n_nodes))
    w2 = np.asarray(modes.omega2) * (
        k / modes.lattice.stiffness[0] if modes.lattice else 1.0
    )
    kind: Literal["point", "plane"]
    if metric == "auto":
        kind = "plane" if edges.normals is not None else "point"
    else:
        kind = metric
    x0 = reference.nodes
    p = modes.n_modes
    q = np.zeros((p, 3)) if q0 is None else np.array(q0, dtype=np.float64)
    if q.shape != (p, 3):
        raise InputError(f"q0 of shape {q.shape} must be ({p}, 3)")
    phi = modes.vectors  # (N, p), orthonormal (unit masses)
    with threadpool_limits(limits=1, user_api="blas"):
        # small dense products and a 3p x 3p Cholesky: one BLAS thread is faster
        q, it, converged = _iterate(
            x0,
            phi,
            w2,
            q,
            edges,
            reference,
            polarity,
            kind,
            alpha,
            iters,
            tolerance,
        )
    x = x0 + modes.reconstruct(q)
    dist = float(np.linalg.norm(edges.force(x, metric=kind), axis=1).mean())
    return FitResult(
        surface=reference.with_nodes(x),
        amplitudes=q,
        iterations=it,
        converged=converged,
        mean_distance=dist,
    )


def _iterate(
    x0: FloatArray,
    phi: FloatArray,
    w2: FloatArray,
    q: FloatArray,
    edges: EdgeMap,
    reference: DeformableShape,
    polarity: Literal["any", "along", "against"],
    metric: Literal["point", "plane"],
    alpha: float,
    iters: int,
    tolerance: float,
) -> tuple[FloatArray, int, bool]:
    """The damped Gauss-Newton iterations of :func:`fit_surface`."""
    n = x0.shape[0]
    damping = alpha
    previous = math.inf
    converged = False
    it = 0
    for it in range(1, iters + 1):  # noqa: B007 - the count is reported
        x = x0 + phi @ q
        normals = None
        if polarity != "any":
            normals = reference.with_nodes(x).normals()
        a, b = edges.linear_force(x, normals=normals, polarity=polarity, metric=metric)
        diagonal = np.repeat(w2, 3) + damping
        q_new = _modal_solve(phi, a, b, x0, diagonal, damping * q)
        change = float(np.linalg.norm(q_new - q)) / math.sqrt(n)
        q = q_new
        if change < tolerance:
            converged = True
            break
        # Levenberg-Marquardt: damp harder while the steps stop shrinking (a
        # correspondence flip-flop), relax back toward alpha while they shrink
        damping = (
            min(damping * 4.0, 1e6)
            if change > 0.9 * previous
            else max(alpha, damping / 2)
        )
        previous = change
    return q, it, converged


_UPPER = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


def _modal_solve(
    phi: FloatArray,
    proj: FloatArray,
    pull: FloatArray,
    x0: FloatArray,
    diagonal: FloatArray,
    extra: FloatArray,
) -> FloatArray:
    """Solve ``(diag + Phi^T A Phi) q = Phi^T (b - A x0) + extra`` for ``q (p, 3)``.

    ``phi (N, p)``, ``proj`` = ``A (N, 3, 3)`` symmetric, ``pull`` = ``b (N, 3)``,
    ``x0 (N, 3)``, ``diagonal (3p,)`` and ``extra (p, 3)``; unknowns ordered
    ``3 i + a``.
    """
    n, p = phi.shape
    # the 6 distinct blocks Phi^T A_ab Phi in one matrix product
    weights = np.stack([proj[:, a, b] for a, b in _UPPER], axis=1)  # (N, 6)
    wide = (weights[:, :, None] * phi[:, None, :]).reshape(n, 6 * p)
    blocks = (phi.T @ wide).reshape(p, 6, p)
    lhs = np.empty((p, 3, p, 3))
    for k, (a, b) in enumerate(_UPPER):
        lhs[:, a, :, b] = blocks[:, k]
        lhs[:, b, :, a] = blocks[:, k]
    matrix = lhs.reshape(3 * p, 3 * p)
    matrix[np.diag_indices(3 * p)] += diagonal
    rhs = phi.T @ (pull - np.einsum("nab,nb->na", proj, x0)) + extra
    sol = scipy.linalg.cho_solve(scipy.linalg.cho_factor(matrix), rhs.reshape(-1))
    return np.asarray(sol.reshape(p, 3))


def track_surface(
    reference: DeformableShape,
    edge_maps: Iterable[EdgeMap],
    *,
    n_modes: int = 60,
    stiffness: float = 0.3,
    on_frame: Callable[[int, FitResult], None] | None = None,
    **fit_options: Any,
) -> list[FitResult]:
    """Fit every frame, each from the previous frame's amplitudes.

    ``edge_maps`` may be a generator (frames built one at a time). Returns the
    fits in frame order; ``on_frame(t, fit)`` is called after each.
    """
    k = as_non_negative("stiffness", stiffness)
    lattice = stiff_lattice(reference, k)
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
