"""Validation of binary region masks, shared by edges and surfaces."""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.ndimage as ndi

from modalmotion._typing import BoolArray
from modalmotion.errors import InputError

__all__ = ["as_region", "as_support", "largest_region", "regions"]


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


def as_support(support: Any, n: int) -> Any:
    """Image-force weights ``(n,)`` in [0, 1] as float64, or None (1 everywhere)."""
    if support is None:
        return None
    w = np.asarray(support, dtype=np.float64)
    if w.shape != (n,) or not np.all((w >= 0) & (w <= 1)):
        raise InputError(f"support of shape {w.shape} must be {n} weights in [0, 1]")
    return w
