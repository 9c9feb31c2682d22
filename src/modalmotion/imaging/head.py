"""The skin of an MR head: a mask by Otsu's threshold, a lattice patch over the face.

:func:`skin_mask` smooths the volume (1 mm Gaussian), thresholds it at Otsu's
level (the threshold that maximises the between-class variance of the
intensity histogram), keeps the largest connected component and fills its
holes: the head with the skin as its boundary. :func:`face_patch` lays a
plane lattice over it seen from the front (RAS+ world: the face looks along
+y, so the rays go along -y), a height field of ``grid`` nodes whose every
node sits on the skin to sub-voxel precision.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.ndimage as ndi

from modalmotion._typing import BoolArray
from modalmotion.errors import InputError
from modalmotion.imaging.edges import _spacing
from modalmotion.imaging.surface import LatticePatch, plane_from_mask

__all__ = ["face_patch", "otsu_threshold", "skin_mask"]


def otsu_threshold(values: Any, *, bins: int = 256) -> float:
    """Otsu's threshold of an intensity sample (maximum between-class variance)."""
    v = np.asarray(values, dtype=np.float64).ravel()
    if v.size == 0 or not np.all(np.isfinite(v)) or v.min() == v.max():
        raise InputError("Otsu's threshold needs finite values that are not all equal")
    hist, edges = np.histogram(v, bins=bins)
    centres = 0.5 * (edges[1:] + edges[:-1])
    w = np.cumsum(hist, dtype=np.float64)
    m = np.cumsum(hist * centres)
    total_w, total_m = w[-1], m[-1]
    with np.errstate(invalid="ignore", divide="ignore"):
        between = (total_m * w / total_w - m) ** 2 / (w * (total_w - w))
    between[~np.isfinite(between)] = -1.0
    return float(centres[int(np.argmax(between))])


def skin_mask(volume: Any, affine: Any, *, threshold: float | None = None) -> BoolArray:
    """The head as a filled mask (X, Y, Z) of an MR volume (Otsu unless given)."""
    img = np.asarray(volume, dtype=np.float32)
    if img.ndim != 3:
        raise InputError(f"volume of shape {img.shape} must be 3D")
    sigma = 1.0 / _spacing(affine)
    smooth = ndi.gaussian_filter(img, sigma)
    level = otsu_threshold(smooth) if threshold is None else float(threshold)
    mask = smooth > level
    labels, count = ndi.label(mask)
    if count == 0:
        raise InputError(f"no voxel is above the threshold {level:.4g}")
    sizes = np.bincount(labels.ravel())[1:]
    head = labels == (int(np.argmax(sizes)) + 1)
    return np.asarray(ndi.binary_fill_holes(head))


def face_patch(
    volume: Any,
    affine: Any,
    *,
    grid: tuple[int, int] = (256, 256),
    direction: Any = (0.0, -1.0, 0.0),
    coverage: float = 0.75,
) -> LatticePatch:
    """A ``grid`` lattice patch on the skin, seen from the front (``direction``).

    ``coverage``: the centred fraction of the head's projected bounding
    rectangle that the patch spans (on the face, off the silhouette).
    """
    return plane_from_mask(
        skin_mask(volume, affine),
        affine,
        direction=direction,
        grid=grid,
        coverage=coverage,
    )
