r"""3D edges and the image forces of a deformable model (attraction to edges).

- :func:`canny_edges`: Gaussian-smoothed gradient, non-maximum suppression
  along the gradient direction, and hysteresis thresholds, in 3D with
  anisotropic voxels honoured (smoothing and gradients in mm).
- :func:`smoothed_gradient`: the smoothed image and its gradient from one
  set of passes (what the edges and the patch terms both need).
- :func:`mask_boundary`: the boundary voxels of a binary mask.
- :class:`EdgeMap`: the nearest edge point of every voxel by the Euclidean
  distance transform with indices (``scipy.ndimage.distance_transform_edt``,
  ``sampling`` = voxel size), and the force on world points: the vector (mm)
  to the nearest edge point, optionally ignoring edges whose gradient points
  the wrong way for the surface (for instance the epicardium when tracking
  the endocardium of a bright blood pool).

Images are arrays ``(X, Y, Z)`` with a 4x4 voxel-to-mm affine (nibabel's
convention); points and forces are ``(N, 3)`` world mm.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
import scipy.ndimage as ndi

from modalmotion._typing import BoolArray, FloatArray, IntArray
from modalmotion.core._validate import as_non_negative, as_positive
from modalmotion.errors import InputError
from modalmotion.imaging._masks import as_region
from modalmotion.imaging._sampling import (
    sample,
    to_voxels,
    trilinear_corners,
    voxels_spanning,
)

__all__ = [
    "EdgeMap",
    "boundary_fraction",
    "canny_edges",
    "edge_map",
    "mask_boundary",
    "smoothed_gradient",
]


def _volume(name: str, image: Any) -> FloatArray:
    arr = np.asarray(image, dtype=np.float64)
    if arr.ndim != 3:
        raise InputError(f"{name} of shape {arr.shape} must be 3D (X, Y, Z)")
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name} has NaN or infinite voxels")
    return arr


def _spacing(affine: Any) -> FloatArray:
    a = np.asarray(affine, dtype=np.float64)
    if a.shape != (4, 4) or not np.all(np.isfinite(a)):
        raise InputError(f"affine of shape {a.shape} must be a finite 4x4 matrix")
    spacing = np.linalg.norm(a[:3, :3], axis=0)
    if np.any(spacing <= 0):
        raise InputError("affine has a zero voxel size")
    return np.asarray(spacing, dtype=np.float64)


def _gradient(image: FloatArray, sigma_mm: Any, spacing: FloatArray) -> FloatArray:
    """Gradient (intensity per mm, voxel axes) of the Gaussian-smoothed image."""
    return _smoothed_and_gradient(image, sigma_mm / spacing, spacing, smooth=False)[1]


def _smoothed_and_gradient(
    image: FloatArray,
    sigma: FloatArray,
    spacing: FloatArray,
    *,
    smooth: bool = True,
    then: Callable[[FloatArray], None] | None = None,
) -> tuple[FloatArray | None, FloatArray]:
    """The image smoothed by ``sigma`` (voxels, each > 0) and its gradient per mm.

    Nine one-dimensional passes give all four (five on a 2D image, whose
    third axis of one voxel needs none), sharing their first passes
    (``ndi.gaussian_filter`` with ``order`` takes nine for the gradient
    alone, three more for the smoothed image), eight the gradient alone
    (``smooth=False``: the smoothed image is ``None``): each output is
    filtered along axes 0, 1, 2 in that order by the kernels
    ``gaussian_filter`` uses, so the values are its own (on a 2D image to
    rounding: its third axis's passes are left out). ``then(smoothed)``
    is called as soon as the smoothed image exists (the gradient's last five
    passes after it).
    """

    def g(values: FloatArray, axis: int, order: int) -> FloatArray:
        if values.shape[axis] == 1:  # a 2D image's third axis: the pass is the
            # identity (order 0) or zero (order 1), to rounding: not run
            return values.copy() if order == 0 else np.zeros_like(values)
        return np.asarray(
            ndi.gaussian_filter1d(values, float(sigma[axis]), axis=axis, order=order)
        )

    # in an order that keeps few volumes alive (the gradient's own three,
    # the smoothed image and at most three in passing)
    gradient = np.empty((*image.shape, 3))
    along_0 = g(image, 0, 0)
    smooth_01 = g(along_0, 1, 0)
    across_1 = g(along_0, 1, 1)
    del along_0
    smoothed = g(smooth_01, 2, 0) if smooth else None
    if then is not None and smoothed is not None:
        then(smoothed)
    np.divide(g(smooth_01, 2, 1), spacing[2], out=gradient[..., 2])
    del smooth_01
    np.divide(g(across_1, 2, 0), spacing[1], out=gradient[..., 1])
    del across_1
    across_0 = g(g(image, 0, 1), 1, 0)
    np.divide(g(across_0, 2, 0), spacing[0], out=gradient[..., 0])
    del across_0
    return smoothed, gradient


def smoothed_gradient(
    image: Any, affine: Any, *, sigma: float | tuple[float, float, float] = 1.5
) -> tuple[FloatArray, FloatArray]:
    """The Gaussian-smoothed image and its gradient, from one set of passes.

    What :func:`canny_edges` smooths and differentiates, with the smoothed
    image that block matching and the patch terms also need (nine passes
    for both instead of twelve). Give the gradient to
    :func:`canny_edges` (``gradient=``) to skip its own smoothing.

    Parameters
    ----------
    image : array_like, shape (X, Y, Z)
        The volume.
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    sigma : float or sequence of 3 floats, default 1.5
        Gaussian smoothing (mm), each > 0, one value or one per voxel axis.

    Returns
    -------
    smoothed : ndarray of float64, shape (X, Y, Z)
        ``scipy.ndimage.gaussian_filter(image, sigma / voxel size)``.
    gradient : ndarray of float64, shape (X, Y, Z, 3)
        Its gradient (intensity per mm) along the voxel axes, the one
        :func:`canny_edges` returns for this ``sigma``.
    """
    img = _volume("image", image)
    spacing = _spacing(affine)
    s = _sigma_mm(sigma)
    smoothed, gradient = _smoothed_and_gradient(img, s / spacing, spacing)
    assert smoothed is not None
    return smoothed, gradient


def _sigma_mm(sigma: Any) -> FloatArray:
    """``sigma`` (mm) as three positive values, one per voxel axis."""
    sig = (
        np.broadcast_to(np.asarray(sigma, dtype=np.float64), (3,))
        if np.ndim(sigma) in (0, 1) and np.size(sigma) in (1, 3)
        else None
    )
    if sig is None:
        raise InputError(f"sigma={sigma!r} must be one value or one per axis (mm)")
    return np.array([as_positive(f"sigma[{i}]", v) for i, v in enumerate(sig)])


def _along_gradient(
    mag: FloatArray,
    grad: FloatArray,
    spacing: FloatArray,
    where: tuple[IntArray, ...],
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Magnitude one step ahead and behind along the gradient at voxels ``where``.

    Returns ``(ahead, behind, step)``: the trilinear magnitudes at
    ``index +- step`` and the unit step ``(n, 3)`` in voxel-index space.
    """
    g = grad[where] / spacing  # the gradient direction in voxel-index space
    norm = np.linalg.norm(g, axis=1, keepdims=True)
    step = np.divide(g, norm, out=np.zeros_like(g), where=norm > 0)
    idx = np.stack(where, axis=0).astype(np.float64)
    ahead = ndi.map_coordinates(mag, idx + step.T, order=1, mode="nearest")
    behind = ndi.map_coordinates(mag, idx - step.T, order=1, mode="nearest")
    return ahead, behind, step


def canny_edges(
    image: Any,
    affine: Any,
    *,
    sigma: float | tuple[float, float, float] = 1.5,
    low: float = 0.1,
    high: float = 0.2,
    valid: Any = None,
    gradient: Any = None,
    fraction: float | None = None,
) -> tuple[BoolArray, FloatArray]:
    """3D Canny edges.

    Parameters
    ----------
    image : array_like, shape (X, Y, Z)
        The volume.
    affine : array_like, shape (4, 4)
        Voxel to world (mm); its column norms are the voxel sizes.
    sigma : float or sequence of 3 floats, default 1.5
        Gaussian smoothing (mm), one value or one per voxel axis (for
        anisotropic voxels, for instance one voxel along each axis).
    low, high : float
        Hysteresis thresholds as fractions of the largest gradient magnitude:
        voxels above ``high`` are edges, and so are voxels above ``low``
        connected (26-neighbourhood) to them.
    valid : array_like of bool, shape (X, Y, Z), optional
        Where the image holds data (an ultrasound sector): the gradient is
        ignored outside it and within ``3 sigma`` of its border (the border
        itself is no edge of the anatomy).
    gradient : array_like, shape (X, Y, Z, 3), optional
        The smoothed gradient if already computed (:func:`smoothed_gradient`
        with this ``sigma``): the smoothing is skipped.
    fraction : float, optional
        The thresholds' scale as a fraction (at most 1) of the largest
        magnitude: the tracked boundary's own contrast
        (:func:`boundary_fraction`), so that a stronger edge nearby (the
        lung beyond a CT myocardium) does not lift them above the tracked
        boundary. Default 1: the largest magnitude.

    Returns
    -------
    edges : ndarray of bool, shape (X, Y, Z)
        One-voxel-thin edges (local maxima of the gradient magnitude along
        the gradient direction).
    gradient : ndarray of float64, shape (X, Y, Z, 3)
        The smoothed gradient (intensity per mm) along the voxel axes.
    """
    edges, grad, _ = _canny(
        image,
        affine,
        sigma=sigma,
        low=low,
        high=high,
        valid=valid,
        gradient=gradient,
        fraction=fraction,
    )
    return edges, grad


def _canny_edge_map(
    image: Any,
    affine: Any,
    *,
    sigma: Any,
    low: float,
    high: float,
    valid: Any = None,
    gradient: Any = None,
    fraction: float | None = None,
) -> EdgeMap:
    """:func:`canny_edges` then :func:`edge_map`, sharing what both compute.

    The same map as ``edge_map(edges, affine, gradient=...)`` of
    :func:`canny_edges`' result (with its parameters): without ``valid``
    the edge map takes the gradient magnitude and its samples one step
    ahead and behind along the gradient from the non-maximum suppression,
    which evaluated them at every candidate voxel already (a 128^3 frame's
    crop: 0.83x the time, 40-47 -> 33-39 ms, in
    ``benchmarks/bench_tracking.force_rows``); with ``valid`` the
    suppression sees the magnitude masked at the sector's border and the
    map computes its own, as :func:`edge_map` does.
    """
    edges, grad, shared = _canny(
        image,
        affine,
        sigma=sigma,
        low=low,
        high=high,
        valid=valid,
        gradient=gradient,
        fraction=fraction,
    )
    return _edge_map(edges, affine, grad, subvoxel=True, shared=shared)


_Shared = tuple[FloatArray, tuple[IntArray, ...], FloatArray, FloatArray, FloatArray]
"""The unmasked gradient magnitude, the suppression's candidate voxels and
its samples ahead and behind with the unit steps along the gradient."""


def _magnitude(grad: FloatArray, valid: Any, sigma: FloatArray, spacing: Any) -> Any:
    """The gradient magnitude, 0 outside ``valid`` and within ``3 sigma`` of it."""
    mag = np.sqrt(np.einsum("...i,...i->...", grad, grad))
    if valid is not None:
        v = np.asarray(valid, dtype=bool)
        if v.shape != mag.shape:
            raise InputError(f"valid mask of shape {v.shape} must be {mag.shape}")
        reach = voxels_spanning(3.0 * sigma, spacing)
        size = tuple(
            int(2 * r + 1) if n > 1 else 1
            for r, n in zip(reach, mag.shape, strict=True)
        )
        # the erosion by the box, as separable minimum filters (the same
        # voxels as binary_erosion's, outside the array counted as out)
        inner = ndi.minimum_filter(v.view(np.uint8), size=size, mode="constant")
        mag = np.where(inner.astype(bool), mag, 0.0)
    return mag


def _canny(
    image: Any,
    affine: Any,
    *,
    sigma: Any,
    low: float,
    high: float,
    valid: Any,
    gradient: Any,
    fraction: float | None = None,
) -> tuple[BoolArray, FloatArray, _Shared | None]:
    """:func:`canny_edges`, and its samples where :func:`edge_map` may share them."""
    img = _volume("image", image)
    spacing = _spacing(affine)
    s = _sigma_mm(sigma)
    extent = np.array(img.shape) * spacing
    if np.any((s > extent) & (np.array(img.shape) > 1)):
        raise InputError(
            f"edge smoothing sigma {s.round(3).tolist()} mm exceeds the image's extent "
            f"{extent.round(1).tolist()} mm; give a sigma of a few voxels"
        )
    lo, hi = as_non_negative("low", low), as_non_negative("high", high)
    if not lo <= hi <= 1.0:
        raise InputError(
            f"thresholds low={lo} and high={hi} need 0 <= low <= high <= 1"
        )
    if gradient is None:
        grad = _gradient(img, s, spacing)
    else:
        grad = np.asarray(gradient, dtype=np.float64)
        if grad.shape != (*img.shape, 3):
            raise InputError(
                f"gradient of shape {grad.shape} must be the image's {img.shape} "
                "by 3 (from smoothed_gradient)"
            )
    mag = _magnitude(grad, valid, s, spacing)
    top = float(mag.max())
    if top == 0.0:
        return np.zeros(img.shape, dtype=bool), grad, None
    if fraction is not None:  # the tracked boundary's own contrast
        top *= min(max(float(fraction), 1e-6), 1.0)
    # non-maximum suppression: compare with the magnitude one voxel step ahead and
    # behind along the gradient direction (in voxel units, trilinear), evaluated
    # only where the magnitude clears the low threshold
    candidates = np.nonzero(mag > lo * top)
    along = _along_gradient(mag, grad, spacing, candidates)
    ahead, behind, _ = along
    here = mag[candidates]
    is_peak = (here >= ahead) & (here > behind)
    peak = np.zeros(img.shape, dtype=bool)
    peak[tuple(c[is_peak] for c in candidates)] = True
    strong = peak & (mag >= hi * top)
    labels, _ = ndi.label(peak, structure=np.ones((3, 3, 3), dtype=bool))
    keep = np.unique(labels[strong])
    edges = np.isin(labels, keep[keep > 0])
    return edges, grad, None if valid is not None else (mag, candidates, *along)


BOUNDARY_SCALE = 3.0
"""Multiple of the tracked boundary's median gradient magnitude that the
hysteresis thresholds take as their scale where the largest magnitude is
more (:func:`boundary_fraction`).

Found on a CT-like phantom (blood 350, myocardium 100, lung -800 HU, noise
25 HU): the epicardium's edge is 3.6 times as strong as the endocardium's,
whose median magnitude was 0.2 of the largest, under the 0.25 high
threshold: 191 of its edge voxels were kept where an MR-like image keeps
6,133, and every frame tracked the epicardium (``docs/tracking.md``).
"""


def boundary_fraction(
    image: Any,
    affine: Any,
    points: Any,
    *,
    sigma: Any,
    valid: Any = None,
    gradient: Any = None,
) -> float:
    """The tracked boundary's contrast as a fraction of the image's largest gradient.

    :data:`BOUNDARY_SCALE` times the median gradient magnitude at the
    boundary's points over the largest magnitude, at most 1: what
    :func:`canny_edges` takes as ``fraction``, learned on a frame where the
    boundary is known (the start shape on the first frame) and kept for the
    frames after it and for coarser levels (a fraction, so smoothing, which
    lowers every edge's magnitude alike, leaves it as it is).

    Parameters
    ----------
    image : array_like, shape (X, Y, Z)
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    points : array_like, shape (N, 3)
        World points (mm) on the boundary.
    sigma : float or sequence of 3 floats
        The edges' smoothing (mm), as given to :func:`canny_edges`.
    valid : array_like of bool, optional
        Where the image holds data, as given to :func:`canny_edges`.
    gradient : array_like, shape (X, Y, Z, 3), optional
        The smoothed gradient if already computed (:func:`smoothed_gradient`
        with this ``sigma``), as :func:`canny_edges` takes it.

    Returns
    -------
    float
        In (0, 1]; 1 where the boundary is the strongest edge (or the image
        has no gradient).
    """
    img = _volume("image", image)
    spacing = _spacing(affine)
    s = _sigma_mm(sigma)
    grad = _gradient(img, s, spacing) if gradient is None else np.asarray(gradient)
    mag = _magnitude(grad, valid, s, spacing)
    top = float(mag.max())
    x = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if top == 0.0 or len(x) == 0:
        return 1.0
    values = sample(mag, np.asarray(affine, dtype=np.float64), x)
    values = values[values > 0]  # the valid region's border and beyond left out
    if values.size == 0:
        return 1.0
    return float(min(1.0, max(BOUNDARY_SCALE * float(np.median(values)) / top, 1e-6)))


def mask_boundary(mask: Any) -> BoolArray:
    """The voxels of a binary mask that touch its outside (6-neighbourhood)."""
    m = as_region(mask)
    return np.asarray(m & ~ndi.binary_erosion(m, border_value=0))


@dataclass(frozen=True, eq=False)
class EdgeMap:
    """Nearest edge point of every voxel, and the force on world points.

    Attributes
    ----------
    affine : ndarray, shape (4, 4)
        Voxel to world (mm) of the grid the map covers (a crop has its own).
    edges : ndarray of bool, shape (X, Y, Z)
        The edge voxels.
    distance : ndarray of float64, shape (X, Y, Z)
        Distance (mm) from each voxel centre to the nearest edge voxel
        (Euclidean, anisotropic spacing honoured); computed on first use (the
        forces do not need it).
    nearest : ndarray of int32, shape (X, Y, Z)
        Index into ``points`` of that edge (on first use, as ``distance``).
    points : ndarray of float64, shape (E, 3)
        The edge points (world mm): sub-voxel positions of the gradient
        maximum when the map was built from a gradient, voxel centres otherwise.
    normals : ndarray of float64, shape (E, 3) or None
        Unit gradient direction (world axes, toward brighter) at each edge
        point, for the polarity filter and the point-to-plane force.

    The forces take each voxel's nearest edge point by world distance to
    the sub-voxel points (a KD-tree, cached per voxel), not the distance
    transform's ``nearest`` (whose ties between equidistant edge voxels
    follow the scan order, so that a flipped copy of the image would pull a
    node midway between two edges the other way).
    """

    affine: FloatArray
    edges: Any
    points: FloatArray
    normals: FloatArray | None
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def _transform(self) -> tuple[FloatArray, IntArray]:
        if "edt" not in self._cache:
            distance, index = ndi.distance_transform_edt(
                ~self.edges, sampling=_spacing(self.affine), return_indices=True
            )
            where = np.nonzero(self.edges)
            ids = np.full(self.edges.shape, -1, dtype=np.int32)
            ids[where] = np.arange(len(where[0]), dtype=np.int32)
            self._cache["edt"] = (distance, ids[index[0], index[1], index[2]])
        return self._cache["edt"]  # type: ignore[no-any-return]

    @property
    def distance(self) -> FloatArray:
        """Distance (mm) from each voxel centre to the nearest edge voxel."""
        return self._transform()[0]

    @property
    def nearest(self) -> IntArray:
        """Index into ``points`` of each voxel's nearest edge voxel."""
        return self._transform()[1]

    def _nearest_at(self, flat: IntArray) -> IntArray:
        """The nearest sub-voxel edge point of voxels ``flat`` (C-order indices).

        Found with a KD-tree of the edge points (built on first use) and
        cached per voxel, so the choice between equidistant edges depends on
        the world geometry alone, not on the scan order of the distance
        transform (which a flipped copy of the image reverses).
        """
        cache = self._cache.get("nearest")
        if cache is None:
            from scipy.spatial import cKDTree

            # sliding-midpoint splits: built in half the time of median ones
            # (27,000 edge points of a 128^3 crop: 3.6 against 7.2 ms), queried
            # as fast, the same nearest points
            self._cache["tree"] = cKDTree(
                self.points, balanced_tree=False, compact_nodes=False
            )
            cache = np.full(self.edges.size, -1, dtype=np.int64)  # flat, C order
            self._cache["nearest"] = cache
        found = cache[flat]
        missing = found < 0
        if missing.any():
            todo = np.unique(flat[missing])
            voxels = np.stack(np.unravel_index(todo, self.edges.shape), axis=1)
            a = self.affine
            _, idx = self._cache["tree"].query(voxels @ a[:3, :3].T + a[:3, 3])
            cache[todo] = idx
            found = cache[flat]
        return np.asarray(found)

    def _corners(self, p: FloatArray) -> tuple[IntArray, FloatArray]:
        """The voxel corners around points (flat, ``(C, N)``) and their weights.

        Weights ``(C, N)``.

        Trilinear, all points at once; along an axis of one voxel (a 2D
        image) only the first corner has weight. The low corner is at most
        the second last voxel of each axis, so the corners lie in the grid.
        """
        shape = np.array(self.edges.shape)
        vox = to_voxels(self.affine, p)
        vox = np.clip(vox, 0.0, shape - 1.0)
        low = np.minimum(np.floor(vox).astype(np.int64), np.maximum(shape - 2, 0))
        frac = vox - low
        corners, weight = trilinear_corners(shape, frac)
        strides = np.array([shape[1] * shape[2], shape[2], 1])
        return (low @ strides)[None, :] + (corners @ strides)[:, None], weight

    def _components(self) -> tuple[FloatArray, FloatArray | None]:
        """``points`` and ``normals`` as ``(3, M)`` rows, gathered per component."""
        if "rows" not in self._cache:
            normals = (
                None if self.normals is None else np.ascontiguousarray(self.normals.T)
            )
            self._cache["rows"] = (np.ascontiguousarray(self.points.T), normals)
        return self._cache["rows"]  # type: ignore[no-any-return]

    def prefetch(self, points: Any) -> None:
        """Find the nearest edges of the voxels around ``points`` now.

        They are cached: the forces near these points then cost less (the
        first search of a map is most of a force's cost), so a caller waiting
        on other work can do it beforehand. The forces are the same either way.

        Parameters
        ----------
        points : array_like, shape (N, 3)
            World positions (mm), finite.
        """
        p = np.asarray(points, dtype=np.float64)
        if p.ndim != 2 or p.shape[1] != 3 or not np.all(np.isfinite(p)):
            raise InputError(f"points of shape {p.shape} must be finite (N, 3) mm")
        self._nearest_at(self._corners(p)[0].reshape(-1))

    def linear_force(
        self,
        points: Any,
        *,
        normals: Any = None,
        polarity: Literal["any", "along", "against"] = "any",
        metric: Literal["point", "plane"] = "point",
    ) -> tuple[FloatArray, FloatArray]:
        """The force near the given points as a linear function ``F(x) = b - A x``.

        Each of the 8 voxels around a point contributes the force of its
        nearest edge ``(e_v, n_v)``, ``P_v (e_v - x)``, with trilinear weights
        (the force is continuous in ``x``, so a fit does not chatter between
        voxels); ``P_v`` is the identity for ``metric="point"``, and
        ``n n^T + w (I - n n^T)`` for ``"plane"`` (``w`` as in :meth:`force`);
        edges that ``polarity`` excludes contribute nothing. A fit that keeps
        ``A`` and ``b`` of its current shape solves a linear problem
        (Gauss-Newton / ICP).

        Returns
        -------
        A : ndarray, shape (N, 3, 3)
            Symmetric positive semi-definite per point.
        b : ndarray, shape (N, 3)
            mm.
        """
        p = np.asarray(points, dtype=np.float64)
        if p.ndim != 2 or p.shape[1] != 3 or not np.all(np.isfinite(p)):
            raise InputError(f"points of shape {p.shape} must be finite (N, 3) mm")
        if polarity not in ("any", "along", "against"):
            raise InputError(f"polarity={polarity!r} must be any, along or against")
        if metric not in ("point", "plane"):
            raise InputError(f"metric={metric!r} must be point or plane")
        if (polarity != "any" or metric == "plane") and self.normals is None:
            raise InputError(
                f"polarity={polarity!r} / metric={metric!r} need an edge map built "
                "with the image gradient (edge_map(..., gradient=...))"
            )
        nrm = None
        if polarity != "any":
            nrm = np.asarray(normals, dtype=np.float64)
            if nrm.shape != p.shape:
                raise InputError(
                    f"normals of shape {nrm.shape} must match points {p.shape}"
                )
        flat, weight = self._corners(p)
        h = float(np.linalg.norm(self.affine[:3, :3], axis=0).max())
        edge = self._nearest_at(flat.reshape(-1)).reshape(weight.shape)
        # component by component, (C, N) each: contiguous rows are 1.5x the
        # speed of the (C, N, 3) gathers and their einsums
        points, normals_rows = self._components()
        e = [points[k][edge] for k in range(3)]
        n = None if normals_rows is None else [normals_rows[k][edge] for k in range(3)]
        if nrm is not None:
            assert n is not None
            dot = n[0] * nrm[:, 0] + n[1] * nrm[:, 1] + n[2] * nrm[:, 2]
            weight = weight * ((dot > 0) if polarity == "along" else (dot < 0))
        a = np.zeros((len(p), 3, 3))
        if metric == "point":  # P = I: A = (sum of weights) I, b = sum w e
            total = weight.sum(axis=0)
            for k in range(3):
                a[:, k, k] = total
            b = np.stack([(weight * e[k]).sum(axis=0) for k in range(3)], axis=1)
            return a, b
        assert n is not None
        d = [e[k] - p[:, k] for k in range(3)]
        dn = d[0] * n[0] + d[1] * n[1] + d[2] * n[2]
        t = np.sqrt(sum((d[k] - dn * n[k]) ** 2 for k in range(3)))
        w = np.clip((t - h) / h, 0.0, 1.0) ** 2
        # P = (1 - w) n n^T + w I, summed over the corners without forming it:
        # A = sum u n n^T + (sum weight w) I (symmetric: six sums) and
        # b = sum u (n . e) n + weight w e, u = weight (1 - w)
        u = weight * (1.0 - w)
        iso = weight * w
        un = [u * n[k] for k in range(3)]
        total = iso.sum(axis=0)
        for i in range(3):
            for j in range(i, 3):
                a[:, i, j] = a[:, j, i] = (un[i] * n[j]).sum(axis=0)
            a[:, i, i] += total
        ne = n[0] * e[0] + n[1] * e[1] + n[2] * e[2]
        b = np.stack([(un[k] * ne + iso * e[k]).sum(axis=0) for k in range(3)], axis=1)
        return a, b

    def force(
        self,
        points: Any,
        *,
        normals: Any = None,
        polarity: Literal["any", "along", "against"] = "any",
        metric: Literal["point", "plane"] = "point",
    ) -> FloatArray:
        """Vectors (mm) from world points to their nearest edge points.

        The vectors of the 8 voxels around each point are blended
        trilinearly (see :meth:`linear_force`), so the force is continuous.

        Parameters
        ----------
        points : array_like, shape (N, 3)
            World positions (mm).
        normals : array_like, shape (N, 3), optional
            Outward surface normals, for ``polarity``.
        polarity : {"any", "along", "against"}
            Keep every edge, or only edges whose gradient points along (or
            against) the normal; the others exert no force. For a bright
            cavity and outward normals the endocardium's gradient points
            against the normal.
        metric : {"point", "plane"}
            ``"point"``: the vector to the nearest edge point. ``"plane"``:
            its component along the edge normal (the distance to the edge's
            tangent plane, as in point-to-plane ICP), which is free of the
            voxel staircase and leaves the sliding along the edge to the
            model; the tangential part is blended back in beyond one voxel,
            with weight ``clip(t / h - 1, 0, 1)^2`` for a tangential offset
            ``t`` and the largest voxel size ``h``, so that far-off points
            still reach the edge. Needs a map built from a gradient.

        Returns
        -------
        ndarray of float64, shape (N, 3)
            The force on each point; zero where the edge is excluded.
        """
        a, b = self.linear_force(
            points, normals=normals, polarity=polarity, metric=metric
        )
        x = np.asarray(points, dtype=np.float64)
        return np.asarray(b - np.einsum("nab,nb->na", a, x))


def edge_map(
    edges: Any, affine: Any, *, gradient: Any = None, subvoxel: bool = True
) -> EdgeMap:
    """Build the nearest-edge map of a boolean edge volume.

    Parameters
    ----------
    edges : array_like of bool, shape (X, Y, Z)
        Edge voxels (from :func:`canny_edges` or :func:`mask_boundary`).
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    gradient : array_like, shape (X, Y, Z, 3), optional
        The image gradient along voxel axes (from :func:`canny_edges`): gives
        the edge normals (polarity filter, point-to-plane force) and the
        sub-voxel edge positions.
    subvoxel : bool, default True
        With ``gradient``, move each edge point to the maximum of the
        parabola through the gradient magnitude one step behind, at and one
        step ahead along the gradient (clipped to half a step), instead of
        the voxel centre.
    """
    return _edge_map(edges, affine, gradient, subvoxel=subvoxel, shared=None)


def _edge_map(
    edges: Any, affine: Any, gradient: Any, *, subvoxel: bool, shared: _Shared | None
) -> EdgeMap:
    """:func:`edge_map`, with :func:`_canny`'s samples where it shares them."""
    e = np.asarray(edges, dtype=bool)
    if e.ndim != 3:
        raise InputError(f"edges of shape {e.shape} must be 3D")
    if not e.any():
        raise InputError("no edge voxels: lower the thresholds or check the image")
    a = np.asarray(affine, dtype=np.float64)
    spacing = _spacing(a)
    where = np.nonzero(e)
    vox = np.stack(where, axis=1).astype(np.float64)
    normals = None
    if gradient is not None:
        g = np.asarray(gradient, dtype=np.float64)
        if g.shape != (*e.shape, 3):
            raise InputError(
                f"gradient of shape {g.shape} must be {(*e.shape, 3)} (edges + (3,))"
            )
        if subvoxel:
            if shared is not None:  # the suppression's own samples
                mag, candidates, ahead, behind, step = shared
                kept = e[candidates]  # the edges among the candidates, in C order
                ahead, behind, step = ahead[kept], behind[kept], step[kept]
            else:
                mag = np.sqrt(np.einsum("...i,...i->...", g, g))
                ahead, behind, step = _along_gradient(mag, g, spacing, where)
            here = mag[where]
            curvature = behind - 2.0 * here + ahead
            offset = np.divide(
                0.5 * (behind - ahead),
                curvature,
                out=np.zeros_like(here),
                where=curvature < 0,
            )
            vox = vox + np.clip(offset, -0.5, 0.5)[:, None] * step
        # voxel-axis gradient (per mm) to world axes: rotate by the affine's directions
        directions = a[:3, :3] / spacing[None, :]
        gw = g[where] @ directions.T
        norm = np.linalg.norm(gw, axis=1, keepdims=True)
        normals = np.divide(gw, norm, out=np.zeros_like(gw), where=norm > 0)
    world = vox @ a[:3, :3].T + a[:3, 3]
    return EdgeMap(
        affine=a,
        edges=e,
        points=world,
        normals=normals,
    )
