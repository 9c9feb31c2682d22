"""Validation of binary region masks, shared by edges and surfaces."""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.ndimage as ndi

from modalmotion._typing import BoolArray
from modalmotion.errors import InputError

__all__ = [
    "FINEST_NODE_SPACING",
    "as_region",
    "as_support",
    "check_node_count",
    "filled",
    "largest_region",
    "regions",
]

FINEST_NODE_SPACING = 0.1
"""Least mean spacing of a shape's nodes on its start region, in voxels.

Nodes closer than a tenth of a voxel sample no more of the image than
nodes a voxel apart, at many times the cost: ``--grid 2000x2000`` on a
20^3 image ran for minutes where 24x48 takes a second.
"""


def check_node_count(region: Any, affine: Any, n_nodes: int, what: str) -> None:
    """Refuse more nodes than the region's boundary can hold at the finest spacing.

    The boundary's size is the region's voxel faces (3D, mm^2) or edges
    (one slice, mm) that border the outside: a staircase, at most 1.5
    times a smooth surface's area, so the bound errs on the generous side.
    At most ``area / (FINEST_NODE_SPACING v)^2`` nodes on a surface and
    ``length / (FINEST_NODE_SPACING v)`` on a contour, ``v`` the smallest
    voxel size.

    Parameters
    ----------
    region : array_like of bool, shape (X, Y, Z)
        The start region (``Z = 1``: a 2D image, a contour's region).
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    n_nodes : int
        The nodes asked for.
    what : str
        The option, as the message names it (``"grid (2000, 2000)"``).
    """
    m = np.asarray(region, dtype=bool)
    spacing = np.linalg.norm(np.asarray(affine, dtype=np.float64)[:3, :3], axis=0)
    flat = m.ndim == 3 and m.shape[2] == 1
    axes = (0, 1) if flat else (0, 1, 2)
    size = 0.0
    for axis in axes:  # the region's faces (3D) or edges (2D) across this axis
        padded = np.pad(m, [(1, 1) if k == axis else (0, 0) for k in range(m.ndim)])
        crossings = int(np.count_nonzero(np.diff(padded, axis=axis)))
        others = [spacing[k] for k in axes if k != axis]
        size += crossings * float(np.prod(others))
    v = FINEST_NODE_SPACING * float(spacing[list(axes)].min())
    most = int((size / v if flat else size / (v * v)) * (1 + 1e-12))
    if n_nodes > max(most, 1):
        unit = "mm" if flat else "mm^2"
        raise InputError(
            f"{what} puts {n_nodes:,} nodes on a boundary of about {size:,.0f} {unit}: "
            f"closer than {FINEST_NODE_SPACING} voxel, finer than the image "
            f"resolves; give at most {most:,} nodes"
        )


def as_region(mask: Any) -> BoolArray:
    """A 3D boolean mask that outlines a region (neither empty nor everything)."""
    m = np.asarray(mask)
    if m.ndim != 3:
        raise InputError(f"mask of shape {m.shape} must be 3D (X, Y, Z)")
    m = m.astype(bool)
    if not m.any() or m.all():
        raise InputError("mask is empty or all foreground; it must outline a region")
    return m


_TOUCHING = np.ones((3, 3, 3), dtype=bool)  # 26-connected: touching at a corner


def regions(mask: Any) -> tuple[BoolArray, int]:
    """:func:`largest_region` and the number of separate regions, one labelling."""
    m = np.asarray(mask, dtype=bool)
    labels, count = ndi.label(m, structure=_TOUCHING)
    if count <= 1:
        return m, int(count)
    sizes = np.bincount(labels.ravel())[1:]
    return np.asarray(labels == int(np.argmax(sizes)) + 1), int(count)


def largest_region(mask: Any) -> BoolArray:
    """The largest connected region of a 3D mask (26-connected); the others dropped.

    A segmentation drawn by hand or thresholded often holds a few stray
    voxels apart from the region: they would move its centroid and axis
    (a 27-voxel island in a corner of the heart phantom's mask lost the
    track at its second frame). Ties: the region met first in C order.
    """
    return regions(mask)[0]


MOST_FILLED = 0.5
"""Largest share of a region's own voxels that :func:`filled` adds in holes."""

LUMEN_SHARE = 0.05
"""Least size of a hole holding a region's centroid, as a share of the
region's voxels, for :func:`filled` to take it for a wall's lumen.

A wall given for the cavity encloses a lumen of a fifth of its voxels or
more (a thick-walled ventricle at end-systole: about 30 ml of blood in 150
ml of myocardium); a papillary muscle or a voxel a threshold missed, which
may lie at the centroid too, is a few percent at most.
"""


def filled(region: Any) -> BoolArray:
    """A region with its enclosed holes filled, but not a wall's lumen.

    A cavity's mask may leave out what lies inside it (papillary muscles or
    trabeculae traced as tissue, voxels a threshold missed): the rays a
    surface is cast by, from the region's centroid, would stop at such a
    hole's rim, a dent the image's edges then hold. Holes enclosed by the
    region (in 3D; in the plane of a 2D image ``(X, Y, 1)``) are filled,
    except one that holds the region's centroid and :data:`LUMEN_SHARE` of
    its voxels or more (a ring, a shell: a wall given for the cavity, which
    its caller refuses), and unless together they add more than
    :data:`MOST_FILLED` of its voxels. A region without enclosed holes comes
    back unchanged.
    """
    m = np.asarray(region, dtype=bool)
    flat = m.ndim == 3 and m.shape[2] == 1
    whole = ndi.binary_fill_holes(m[:, :, 0] if flat else m)
    holes = np.asarray(whole, dtype=bool) & ~(m[:, :, 0] if flat else m)
    if not holes.any():
        return m
    labels, _ = ndi.label(holes)
    centre = np.rint(np.argwhere(m).mean(axis=0)).astype(np.int64)
    at = labels[tuple(centre[: labels.ndim])]
    if at and int((labels == at).sum()) >= LUMEN_SHARE * int(m.sum()):
        holes &= labels != at  # the centroid in a large hole: a wall's lumen
    if not holes.any() or int(holes.sum()) > MOST_FILLED * int(m.sum()):
        return m
    out = m.copy()
    if flat:
        out[:, :, 0] |= holes
    else:
        out |= holes
    return out


def as_support(support: Any, n: int) -> Any:
    """Image-force weights ``(n,)`` in [0, 1] as float64, or None (1 everywhere)."""
    if support is None:
        return None
    w = np.asarray(support, dtype=np.float64)
    if w.shape != (n,) or not np.all((w >= 0) & (w <= 1)):
        raise InputError(f"support of shape {w.shape} must be {n} weights in [0, 1]")
    return w
