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
whenever a step is not at least 10 % shorter than the one before or turns
back on it (cosine below -1/2: a flip-flop between correspondences) and
halves back toward ``alpha`` while the steps shrink. Rigid modes (``omega =
0``) are held by the image term and ``alpha``. The iteration stops when the
RMS nodal change falls below ``tol`` mm (the modes are orthonormal, so that
is ``|dq| / sqrt(N)``), when a step turns back by less than twice ``tol``
(the fit then ends at the step's midpoint, within ``tol`` of both ends), or
after ``max_iterations``.

With ``free_scale`` the elastic energy is measured from the reference
scaled about its centre to the current size, ``min_s k (q - s g)^T Omega^2
(q - s g)`` with ``g`` the modal amplitudes of the scaling field ``X0 -
centre``: a uniform change of size costs nothing (as a translation already
does not), so a stiff model follows a ventricle's contraction and filling
and resists only changes of shape (the global/local split of deformable
models, Terzopoulos and Metaxas 1991). In the linear problem this removes
the rank-one part ``k Omega^2 g g^T k Omega^2 / (g^T k Omega^2 g)`` from the
stiffness (the modal model only).

Tracking (:func:`track_surface`) starts each frame from the previous frame's
amplitudes; the nodes keep their identity, so ``U_t = X_t - X_0`` is the
motion of the same material node from the reference frame.
"""

from __future__ import annotations

import contextlib
import functools
import math
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any, Literal, Protocol

import numpy as np
import scipy.linalg
import scipy.sparse
import scipy.sparse.linalg
from threadpoolctl import ThreadpoolController

from modalmotion._typing import FloatArray
from modalmotion.core import Lattice, ModeSet
from modalmotion.core._validate import as_count, as_non_negative, as_positive
from modalmotion.errors import InputError
from modalmotion.imaging.edges import EdgeMap
from modalmotion.imaging.surface import LatticeSurface

__all__ = [
    "BESIDE_NODES",
    "SINGLE_NODES",
    "DeformableShape",
    "FitResult",
    "ForceTerm",
    "fit_surface",
    "scale_coupling",
    "stiff_lattice",
    "supported_nodes",
    "surface_normals",
    "track_surface",
]


class ForceTerm(Protocol):
    """An image force linear near the current nodes, ``F(x) = b - A x``."""

    def linear_force(
        self, points: Any, normals: Any = None
    ) -> tuple[FloatArray, FloatArray]:
        """``A (N, 3, 3)`` and ``b (N, 3)`` at the points (mm) with their normals."""
        ...


class DeformableShape(Protocol):
    """What a fit needs of a shape: nodes, lattice, normals, a copy with new nodes.

    :class:`~modalmotion.imaging.surface.LatticeSurface` (surfaces in 3D),
    :class:`~modalmotion.imaging.contour.LatticeContour` (closed contours in
    2D images) and :class:`~modalmotion.imaging.surface.EmbeddedSurface` (any
    surface in a volume lattice's box) implement it.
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

    def mode_values(self, modes: ModeSet) -> FloatArray:
        """The modes' values at the nodes, ``(N, p)``.

        A lattice shape's own (orthonormal) mode vectors, or an embedding
        lattice's modes at an embedded surface's vertices.
        """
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
        Mean distance (mm) from the fitted nodes the image supports to their
        nearest edge points (a carried valve plane's nodes, which no edge
        holds, left out: see :func:`supported_nodes`).
    far_distance : float
        The 95th percentile (mm) of those distances: the nodes farthest
        from any edge (the confidence compares it with the first frame's,
        :func:`~modalmotion.imaging.quality.frame_quality`).
    """

    surface: Any
    amplitudes: FloatArray
    iterations: int
    converged: bool
    mean_distance: float
    far_distance: float = math.nan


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
    model: Literal["modal", "nodal"] = "modal",
    terms: Sequence[tuple[float, ForceTerm]] = (),
    free_scale: bool = False,
    workers: int = 1,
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
    model : {"modal", "nodal"}
        ``"modal"``: ``U = Phi q`` in the lowest ``p`` modes. ``"nodal"``: the
        nodal model for comparison, every node free (all ``N`` modes), each
        step a sparse solve with ``k K`` (``modes`` and ``n_modes`` unused;
        ``amplitudes`` and ``q0`` are then the nodal displacements ``(N, 3)``).
    terms : sequence of (weight, ForceTerm)
        Further image forces added to the edge force with these weights:
        the patch matching against the previous frame
        (:func:`~modalmotion.imaging.appearance.appearance_map`), the
        inside/outside region term (:mod:`~modalmotion.imaging.region`).
    free_scale : bool, default False
        Measure the elastic energy from the reference scaled about its
        centre to the current size (a uniform change of size costs nothing;
        see the module notes). The modal model only.
    workers : int, default 1
        Threads for one Gauss-Newton step: with 2 or more, ``terms`` given
        and at least :data:`BESIDE_NODES` nodes, the edge force is evaluated
        on a second thread while the other terms are evaluated in this one
        (the same numbers, summed in the same order).

    Returns
    -------
    FitResult
    """
    k = as_non_negative("stiffness", stiffness)
    alpha = as_positive("relaxation", relaxation)
    iters = as_count("max_iterations", max_iterations)
    tolerance = as_positive("tol", tol)
    threads = as_count("workers", workers, high=1024)
    extra = [(as_non_negative("term weight", w), term) for w, term in terms]
    extra = [(w, term) for w, term in extra if w > 0]
    if model not in ("modal", "nodal"):
        raise InputError(f"model={model!r} must be modal or nodal")
    if free_scale and model == "nodal":
        raise InputError(
            "free_scale needs the modal model; give model='modal' or free_scale=False"
        )
    kind: Literal["point", "plane"]
    if metric == "auto":
        kind = "plane" if edges.normals is not None else "point"
    else:
        kind = metric
    x0 = reference.nodes
    n = x0.shape[0]
    step: Callable[[FloatArray, FloatArray, float, FloatArray], FloatArray]
    if model == "nodal":
        stiff = stiff_lattice(reference, k).stiffness_matrix()  # k K, sparse (N, N)
        kk = scipy.sparse.kron(stiff, scipy.sparse.identity(3), format="csr")
        shape: tuple[int, ...] = (n, 3)

        def step(a: FloatArray, b: FloatArray, damping: float, c: FloatArray) -> Any:
            return _nodal_solve(kk, a, b, x0, damping, c)

        def positions(c: FloatArray) -> FloatArray:
            return np.asarray(x0 + c)

    else:
        if modes is None:
            lattice = stiff_lattice(reference, k)
            modes = lattice.lowest_modes(
                as_count("n_modes", n_modes, high=lattice.n_nodes)
            )
        w2 = np.asarray(modes.omega2) * (
            k / modes.lattice.stiffness[0] if modes.lattice else 1.0
        )
        phi = reference.mode_values(modes)  # (N, p)
        shape = (modes.n_modes, 3)
        rank_one = scale_coupling(phi, x0, np.repeat(w2, 3)) if free_scale else None
        gram = phi.astype(np.float32) if n >= SINGLE_NODES else None

        def step(a: FloatArray, b: FloatArray, damping: float, c: FloatArray) -> Any:
            diagonal = np.repeat(w2, 3) + damping
            return _modal_solve(
                phi, a, b, x0, diagonal, damping * c, rank_one=rank_one, gram=gram
            )

        def positions(c: FloatArray) -> FloatArray:
            return np.asarray(x0 + phi @ c)

    c = np.zeros(shape) if q0 is None else np.array(q0, dtype=np.float64)
    if c.shape != shape:
        raise InputError(f"q0 of shape {c.shape} must be {shape}")
    with contextlib.ExitStack() as stack:
        # small dense products and a 3p x 3p Cholesky: one BLAS thread is faster
        stack.enter_context(_blas().limit(limits=1, user_api="blas"))
        beside = None
        if threads > 1 and extra and n >= BESIDE_NODES:  # edges beside the terms
            beside = stack.enter_context(
                ThreadPoolExecutor(1, thread_name_prefix="modalmotion-fit")
            )
        c, it, converged = _iterate(
            positions,
            step,
            c,
            edges,
            reference,
            polarity,
            kind,
            alpha,
            iters,
            tolerance,
            extra,
            beside,
        )
    x = positions(c)
    distance = np.linalg.norm(edges.force(x, metric=kind), axis=1)
    held = distance[supported_nodes(reference)]
    return FitResult(
        surface=reference.with_nodes(x),
        amplitudes=c,
        iterations=it,
        converged=converged,
        mean_distance=float(held.mean()),
        far_distance=float(np.percentile(held, 95)),
    )


BESIDE_NODES = 500
"""Least nodes for which ``fit_surface(workers=2)`` puts the edge force on a thread.

Measured side by side with the code before it (the same nodes to the bit;
medians of five alternating runs of 8 frames): a 128^3 frame's 1,152-node
surface with the ``texture`` preset, the fit 0.162 -> 0.124 s (0.77x) and
the frame 0.262 -> 0.208 s (0.79x); with all four terms the fit 0.91x, the
frame within the noise; the real echo clip's 64-node contour on a thread
1.15x slower (handing each step over costs more than its edge force), so
small shapes stay in one thread.
"""

SINGLE_NODES = 500
"""Least nodes for which each Gauss-Newton step forms ``Phi^T A Phi`` in float32.

That product (``N x p`` by ``N x 6p``) is the step's largest: in float32 it
takes 0.55x the time (1,152 nodes, 60 modes: 2.2 -> 1.25 ms a step, one
BLAS thread), and its entries keep about 7 digits; the right-hand side and
the Cholesky solve stay in float64, so the solution moves by about 1e-7 of
itself (a test). Smaller shapes (the echo contour's 64 nodes) gain nothing
and keep float64 throughout.
"""

POLE_WEIGHT = 0.3
"""Weight of the pull that keeps a closed surface's pole a point (per node)."""


def pole_rings(shape: Any) -> list[Any]:
    """The end rings of a lattice surface that are single points (poles).

    A :class:`~modalmotion.imaging.surface.LatticeSurface` from
    :func:`~modalmotion.imaging.surface.sphere_from_mask` closes at both
    ends: each end ring's ``n_around`` nodes sit at one point. Returns the
    node indices of each such ring (none for other shapes).
    """
    if not isinstance(shape, LatticeSurface):
        return []
    n0, n1 = shape.grid
    x = np.asarray(shape.nodes)
    extent = float(np.ptp(x, axis=0).max()) or 1.0
    rings = []
    for ring in (0, n0 - 1):
        index = np.arange(ring * n1, (ring + 1) * n1)
        spread = np.linalg.norm(x[index] - x[index].mean(axis=0), axis=1).max()
        if spread <= 1e-6 * extent:
            rings.append(index)
    return rings


def supported_nodes(shape: Any) -> Any:
    """The nodes the image supports, an index into ``(N, ...)`` arrays.

    All of them, unless ``shape.support`` (weights ``(N,)`` in [0, 1])
    leaves some at zero: a carried valve plane's nodes, held by the model
    alone, whose distance to an edge says nothing about the fit.
    """
    support = getattr(shape, "support", None)
    if support is None or not np.any(np.asarray(support) > 0):
        return slice(None)
    return np.asarray(support) > 0


def _iterate(
    positions: Callable[[FloatArray], FloatArray],
    step: Callable[[FloatArray, FloatArray, float, FloatArray], FloatArray],
    c: FloatArray,
    edges: EdgeMap,
    reference: DeformableShape,
    polarity: Literal["any", "along", "against"],
    metric: Literal["point", "plane"],
    alpha: float,
    iters: int,
    tolerance: float,
    extra: Sequence[tuple[float, ForceTerm]] = (),
    beside: ThreadPoolExecutor | None = None,
) -> tuple[FloatArray, int, bool]:
    """The damped Gauss-Newton iterations of :func:`fit_surface`.

    ``c`` are the unknowns (modal amplitudes or nodal displacements, both
    orthonormal coordinates of the displacement), ``positions(c)`` the nodes
    and ``step(A, b, damping, c)`` the solution of the damped linear problem.
    With ``beside``, the edge force of each step is evaluated there while the
    ``extra`` terms are evaluated here.
    """
    n = reference.nodes.shape[0]
    support = getattr(reference, "support", None)
    poles = pole_rings(reference)
    damping = alpha
    previous = math.inf
    last: FloatArray | None = None
    converged = False
    it = 0
    for it in range(1, iters + 1):  # noqa: B007 - the count is reported
        x = positions(c)
        normals = None
        if polarity != "any" or extra:
            normals = reference.with_nodes(x).normals()
        edge = functools.partial(
            edges.linear_force, x, normals=normals, polarity=polarity, metric=metric
        )
        pending = None if beside is None else beside.submit(edge)
        forces = [term.linear_force(x, normals) for _, term in extra]
        a, b = edge() if pending is None else pending.result()
        for (weight, _), (a_t, b_t) in zip(extra, forces, strict=True):
            a = a + weight * a_t
            b = b + weight * b_t
        if support is not None:  # nodes carried by the model alone
            a = a * support[:, None, None]
            b = b * support[:, None]
        for ring in poles:  # a point stays a point (its ring would open)
            a[ring] += POLE_WEIGHT * np.eye(3)
            b[ring] += POLE_WEIGHT * x[ring].mean(axis=0)
        delta = step(a, b, damping, c) - c
        change = float(np.linalg.norm(delta)) / math.sqrt(n)
        turned = _reverses(delta, last)
        if turned and 0.5 * change < tolerance:
            # a flip-flop between two sets of correspondences whose midpoint
            # is within the tolerance of both: that midpoint is the answer
            c = c + 0.5 * delta
            converged = True
            break
        c = c + delta
        last = delta
        if change < tolerance:
            converged = True
            break
        # Levenberg-Marquardt: damp harder while the steps stop shrinking or
        # turn back (a correspondence flip-flop), relax back toward alpha
        # while they shrink
        damping = (
            min(damping * 4.0, 1e6)
            if change > 0.9 * previous or turned
            else max(alpha, damping / 2)
        )
        previous = change
    return c, it, converged


@functools.cache
def _blas() -> ThreadpoolController:
    """The process's thread pools, found once.

    ``threadpool_limits`` looks for them at every call (it reads the
    process's loaded libraries: 1.8 ms with the imaging stack loaded, a
    fifth of a 2D echo frame's fit); the BLAS libraries are loaded with numpy
    and scipy, before any fit.
    """
    return ThreadpoolController()


def _reverses(step: FloatArray, last: FloatArray | None) -> bool:
    """Whether ``step`` turns back on ``last`` (cosine below -1/2)."""
    if last is None:
        return False
    scale = float(np.linalg.norm(step)) * float(np.linalg.norm(last))
    return float(np.vdot(step, last)) < -0.5 * scale


def _nodal_solve(
    kk: Any,
    proj: FloatArray,
    pull: FloatArray,
    x0: FloatArray,
    damping: float,
    u: FloatArray,
) -> FloatArray:
    """Solve ``(k K (x) I3 + A + damping I) U = b - A x0 + damping U`` (sparse)."""
    n = x0.shape[0]
    blocks = scipy.sparse.block_diag(list(proj), format="csr")
    matrix = (kk + blocks + damping * scipy.sparse.identity(3 * n)).tocsc()
    rhs = pull - np.einsum("nab,nb->na", proj, x0) + damping * u
    return np.asarray(
        scipy.sparse.linalg.spsolve(matrix, rhs.reshape(-1)).reshape(n, 3)
    )


_UPPER = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


def scale_coupling(
    phi: FloatArray, x0: FloatArray, stiffness: FloatArray
) -> FloatArray | None:
    """The rank-one part of the modal stiffness that a free scale removes.

    Parameters
    ----------
    phi : ndarray, shape (N, p)
        The modes' values at the nodes.
    x0 : ndarray, shape (N, 3)
        The reference nodes (mm).
    stiffness : ndarray, shape (3p,)
        The modal stiffness ``k omega^2`` of each unknown (ordered ``3 i + a``).

    Returns
    -------
    ndarray, shape (3p,) or None
        ``u = W g / sqrt(g^T W g)``, ``W`` the stiffness and ``g`` the modal
        amplitudes (least squares) of the scaling field ``x0 - mean(x0)``:
        ``W - u u^T`` is the stiffness of the energy minimised over the scale.
        ``None`` where the scaling costs nothing already (no stiffness).
    """
    field = x0 - x0.mean(axis=0)
    g = np.linalg.lstsq(phi, field, rcond=None)[0].reshape(-1)  # (3p,), 3 i + a
    wg = stiffness * g
    energy = float(g @ wg)
    if not energy > 1e-12 * max(float(np.abs(stiffness).max()), 1e-300) * (g @ g):
        return None
    return np.asarray(wg / math.sqrt(energy))


def _modal_solve(
    phi: FloatArray,
    proj: FloatArray,
    pull: FloatArray,
    x0: FloatArray,
    diagonal: FloatArray,
    extra: FloatArray,
    *,
    rank_one: FloatArray | None = None,
    gram: Any = None,
) -> FloatArray:
    """Solve ``(diag - u u^T + Phi^T A Phi) q = Phi^T (b - A x0) + extra`` for q.

    ``phi (N, p)``, ``proj`` = ``A (N, 3, 3)`` symmetric, ``pull`` = ``b (N, 3)``,
    ``x0 (N, 3)``, ``diagonal (3p,)``, ``extra (p, 3)`` and ``rank_one`` =
    ``u (3p,)`` (:func:`scale_coupling`; none by default); unknowns ordered
    ``3 i + a``. ``gram``: ``phi`` in float32 to form ``Phi^T A Phi`` with
    (:data:`SINGLE_NODES`); None: in float64.
    """
    n, p = phi.shape
    basis = phi if gram is None else gram
    # the 6 distinct blocks Phi^T A_ab Phi in one matrix product
    weights = np.stack([proj[:, a, b] for a, b in _UPPER], axis=1)  # (N, 6)
    weights = weights.astype(basis.dtype, copy=False)
    wide = (weights[:, :, None] * basis[:, None, :]).reshape(n, 6 * p)
    blocks = (basis.T @ wide).astype(np.float64, copy=False).reshape(p, 6, p)
    lhs = np.empty((p, 3, p, 3))
    for k, (a, b) in enumerate(_UPPER):
        lhs[:, a, :, b] = blocks[:, k]
        lhs[:, b, :, a] = blocks[:, k]
    matrix = lhs.reshape(3 * p, 3 * p)
    matrix[np.diag_indices(3 * p)] += diagonal
    if rank_one is not None:
        matrix -= np.outer(rank_one, rank_one)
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
