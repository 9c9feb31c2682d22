"""Tracked shapes as regions of the image grid: the masks a segmentation tool reads.

A contour (2D images) is filled as a polygon; a closed surface by ray parity:
along each voxel column of the grid (the third voxel axis), a voxel centre is
inside where an odd number of the surface's triangles cross the column below
it. A lattice surface's end rings are closed by fans to their centroids, as
its volume is measured (:meth:`~modalmotion.imaging.surface.LatticeSurface.volume`);
an embedded mesh's closed pieces are filled as they are.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from modalmotion._typing import BoolArray, FloatArray
from modalmotion.errors import InputError
from modalmotion.imaging._sampling import to_voxels
from modalmotion.imaging.contour import LatticeContour, polygon_mask

__all__ = ["region_mask", "triangles_mask"]

_NUDGE = np.array([1.2345e-6, 2.3456e-6])
"""Columns are cast this far (voxels) off the voxel centres: a triangle's edge
or corner through a centre, which would count twice or never, is then a
measure-zero event."""


def triangles_mask(triangles: Any, shape: Any, affine: Any) -> BoolArray:
    """Voxels of a grid whose centres a closed triangle surface encloses.

    Parameters
    ----------
    triangles : array_like, shape (F, 3, 3)
        The surface's triangles, world mm; together they must close (every
        edge shared by two), as a lattice surface with its end rings fanned
        or a watertight mesh do.
    shape : (int, int, int)
        The grid ``(X, Y, Z)``.
    affine : array_like, shape (4, 4)
        Voxel to world (mm).

    Returns
    -------
    ndarray of bool, shape (X, Y, Z)
    """
    grid = tuple(int(v) for v in shape)
    t = np.asarray(triangles, dtype=np.float64)
    if len(grid) != 3 or t.ndim != 3 or t.shape[1:] != (3, 3):
        raise InputError(
            f"triangles of shape {t.shape} on grid {grid}: give (F, 3, 3) mm and "
            "(X, Y, Z)"
        )
    v = to_voxels(np.asarray(affine, dtype=np.float64), t.reshape(-1, 3)).reshape(
        -1, 3, 3
    )
    p = v[:, :, :2] - _NUDGE  # columns at integer (i, j) after the nudge
    lo = np.maximum(np.ceil(p.min(axis=1)).astype(np.int64), 0)
    hi = np.minimum(np.floor(p.max(axis=1)).astype(np.int64), np.array(grid[:2]) - 1)
    n = np.maximum(hi - lo + 1, 0)
    count = n[:, 0] * n[:, 1]
    which = np.repeat(np.arange(len(v)), count)
    start = np.repeat(np.cumsum(count) - count, count)
    local = np.arange(int(count.sum())) - start
    nj = n[which, 1]
    i = lo[which, 0] + local // np.maximum(nj, 1)
    j = lo[which, 1] + local % np.maximum(nj, 1)
    q = np.column_stack((i, j)).astype(np.float64)
    a, b, c = p[which, 0], p[which, 1], p[which, 2]

    def cross(u: FloatArray, w: FloatArray) -> FloatArray:
        return np.asarray(u[:, 0] * w[:, 1] - u[:, 1] * w[:, 0])

    d = cross(b - a, c - a)
    ok = np.abs(d) > 1e-12  # a triangle seen edge-on crosses no column
    d = np.where(ok, d, 1.0)
    w1 = cross(q - a, c - a) / d
    w2 = cross(b - a, q - a) / d
    w0 = 1.0 - w1 - w2
    hit = ok & (w0 >= 0) & (w1 >= 0) & (w2 >= 0)
    z = (w0 * v[which, 0, 2] + w1 * v[which, 1, 2] + w2 * v[which, 2, 2])[hit]
    crossings = np.zeros((grid[0], grid[1], grid[2] + 1), dtype=np.int32)
    k = np.clip(np.ceil(z), 0, grid[2]).astype(np.int64)
    np.add.at(crossings, (i[hit], j[hit], k), 1)
    return np.asarray(np.cumsum(crossings, axis=2)[:, :, : grid[2]] % 2 == 1)


def _closed_triangles(shape: Any) -> FloatArray:
    """A shape's triangles (world mm), its open rings closed (lattice surfaces)."""
    closed = getattr(shape, "closed_triangles", None)
    if closed is not None:
        return np.asarray(closed())
    return np.asarray(shape.nodes[shape.faces()])


def region_mask(shape: Any, grid: Any, affine: Any) -> BoolArray:
    """The voxels a tracked shape encloses on an image grid.

    Parameters
    ----------
    shape : LatticeContour, LatticeSurface or EmbeddedSurface
        A contour (on a 2D image) or a closed surface, world mm.
    grid : (int, int, int)
        The image grid ``(X, Y, Z)`` (``Z = 1`` for a contour).
    affine : array_like, shape (4, 4)
        Voxel to world (mm).

    Returns
    -------
    ndarray of bool, shape (X, Y, Z)
    """
    if isinstance(shape, LatticeContour):
        return polygon_mask(shape.nodes, grid, affine)
    if not hasattr(shape, "volume"):
        raise InputError(
            f"a {type(shape).__name__} encloses no region (an open patch); track a "
            "closed surface for masks"
        )
    return triangles_mask(_closed_triangles(shape), grid, affine)
