r"""3D edges and the image forces of a deformable model (attraction to edges).

- :func:`canny_edges`: Gaussian-smoothed gradient, non-maximum suppression
  along the gradient direction, and hysteresis thresholds, in 3D with
  anisotropic voxels honoured (smoothing and gradients in mm).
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

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import scipy.ndimage as ndi

from modalmotion._typing import BoolArray, FloatArray, IntArray
from modalmotion.core._validate import as_non_negative, as_positive
from modalmotion.errors import InputError
from modalmotion.imaging._masks import as_region

__all__ = ["EdgeMap", "canny_edges", "edge_map", "mask_boundary"]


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


def _gradient(image: FloatArray, sigma_mm: float, spacing: FloatArray) -> FloatArray:
    """Gradient (intensity per mm, voxel axes) of the Gaussian-smoothed image."""
    sigma = sigma_mm / spacing
    return np.stack(
        [
            ndi.gaussian_filter(
                image, sigma, order=tuple(int(a == b) for b in range(3))
            )
            / spacing[a]
            for a in range(3)
        ],
        axis=-1,
    )


def canny_edges(
    image: Any,
    affine: Any,
    *,
    sigma: float = 1.5,
    low: float = 0.1,
    high: float = 0.2,
) -> tuple[BoolArray, FloatArray]:
    """3D Canny edges.

    Parameters
    ----------
    image : array_like, shape (X, Y, Z)
        The volume.
    affine : array_like, shape (4, 4)
        Voxel to world (mm); its column norms are the voxel sizes.
    sigma : float, default 1.5
        Gaussian smoothing (mm).
    low, high : float
        Hysteresis thresholds as fractions of the largest gradient magnitude:
        voxels above ``high`` are edges, and so are voxels above ``low``
        connected (26-neighbourhood) to them.

    Returns
    -------
    edges : ndarray of bool, shape (X, Y, Z)
        One-voxel-thin edges (local maxima of the gradient magnitude along
        the gradient direction).
    gradient : ndarray of float64, shape (X, Y, Z, 3)
        The smoothed gradient (intensity per mm) along the voxel axes.
    """
    img = _volume("image", image)
    spacing = _spacing(affine)
    s = as_positive("sigma", sigma)
    lo, hi = as_non_negative("low", low), as_non_negative("high", high)
    if not lo <= hi <= 1.0:
        raise InputError(
            f"thresholds low={lo} and high={hi} need 0 <= low <= high <= 1"
        )
    grad = _gradient(img, s, spacing)
    mag = np.linalg.norm(grad, axis=-1)
    top = float(mag.max())
    if top == 0.0:
        return np.zeros(img.shape, dtype=bool), grad
    # non-maximum suppression: compare with the magnitude one voxel step ahead and
    # behind along the gradient direction (in voxel units), trilinear interpolation
    with np.errstate(invalid="ignore", divide="ignore"):
        step = grad / spacing  # the gradient direction in voxel-index space
        norm = np.linalg.norm(step, axis=-1, keepdims=True)
        step = np.where(norm > 0, step / np.where(norm > 0, norm, 1.0), 0.0)
    idx = np.indices(img.shape, dtype=np.float64)
    ahead = ndi.map_coordinates(
        mag, [idx[a] + step[..., a] for a in range(3)], order=1, mode="nearest"
    )
    behind = ndi.map_coordinates(
        mag, [idx[a] - step[..., a] for a in range(3)], order=1, mode="nearest"
    )
    peak = (mag >= ahead) & (mag > behind) & (mag > lo * top)
    strong = peak & (mag >= hi * top)
    labels, _ = ndi.label(peak, structure=np.ones((3, 3, 3), dtype=bool))
    keep = np.unique(labels[strong])
    edges = np.isin(labels, keep[keep > 0])
    return edges, grad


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
    nearest : ndarray of int64, shape (3, X, Y, Z)
        Voxel index of the nearest edge voxel (in mm, anisotropy honoured).
    distance : ndarray of float64, shape (X, Y, Z)
        Distance (mm) to that edge voxel.
    edge_gradient : ndarray, shape (X, Y, Z, 3) or None
        Gradient at each voxel's nearest edge (world axes), for the polarity
        filter of :meth:`force`.
    """

    affine: FloatArray
    nearest: IntArray
    distance: FloatArray
    edge_gradient: FloatArray | None

    def force(
        self,
        points: Any,
        *,
        normals: Any = None,
        polarity: Literal["any", "along", "against"] = "any",
    ) -> FloatArray:
        """Vectors (mm) from world points to their nearest edge points.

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

        Returns
        -------
        ndarray of float64, shape (N, 3)
            The force on each point; zero where the edge is excluded.
        """
        p = np.asarray(points, dtype=np.float64)
        if p.ndim != 2 or p.shape[1] != 3 or not np.all(np.isfinite(p)):
            raise InputError(f"points of shape {p.shape} must be finite (N, 3) mm")
        shape = np.array(self.distance.shape)
        homo = np.column_stack((p, np.ones(len(p))))
        vox = np.linalg.solve(self.affine, homo.T).T[:, :3]
        ijk = np.clip(np.rint(vox).astype(np.int64), 0, shape - 1)
        target = self.nearest[:, ijk[:, 0], ijk[:, 1], ijk[:, 2]].T.astype(np.float64)
        world = (self.affine @ np.column_stack((target, np.ones(len(p)))).T).T[:, :3]
        out = world - p
        if polarity != "any":
            if normals is None or self.edge_gradient is None:
                raise InputError(
                    "polarity needs normals and an edge map built from an image"
                )
            n = np.asarray(normals, dtype=np.float64)
            if n.shape != p.shape:
                raise InputError(
                    f"normals of shape {n.shape} must match points {p.shape}"
                )
            g = self.edge_gradient[ijk[:, 0], ijk[:, 1], ijk[:, 2]]
            dot = np.einsum("ij,ij->i", g, n)
            keep = dot > 0 if polarity == "along" else dot < 0
            out[~keep] = 0.0
        elif polarity not in ("any", "along", "against"):  # pragma: no cover
            raise InputError(f"polarity={polarity!r} is unknown")
        return out


def edge_map(edges: Any, affine: Any, *, gradient: Any = None) -> EdgeMap:
    """Build the nearest-edge map of a boolean edge volume.

    Parameters
    ----------
    edges : array_like of bool, shape (X, Y, Z)
        Edge voxels (from :func:`canny_edges` or :func:`mask_boundary`).
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    gradient : array_like, shape (X, Y, Z, 3), optional
        The image gradient along voxel axes (from :func:`canny_edges`), kept
        at each voxel's nearest edge for the polarity filter.
    """
    e = np.asarray(edges, dtype=bool)
    if e.ndim != 3:
        raise InputError(f"edges of shape {e.shape} must be 3D")
    if not e.any():
        raise InputError("no edge voxels: lower the thresholds or check the image")
    a = np.asarray(affine, dtype=np.float64)
    spacing = _spacing(a)
    distance, nearest = ndi.distance_transform_edt(
        ~e, sampling=spacing, return_indices=True
    )
    edge_gradient = None
    if gradient is not None:
        g = np.asarray(gradient, dtype=np.float64)
        # voxel-axis gradient (per mm) to world axes: rotate by the affine's directions
        directions = a[:3, :3] / spacing[None, :]
        g_world = g @ directions.T
        edge_gradient = g_world[nearest[0], nearest[1], nearest[2]]
    return EdgeMap(
        affine=a,
        nearest=nearest.astype(np.int64),
        distance=distance,
        edge_gradient=edge_gradient,
    )
