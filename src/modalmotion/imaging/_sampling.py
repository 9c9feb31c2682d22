"""Sampling and smoothing of frames at world points, shared by the image terms."""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.ndimage as ndi

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError

__all__ = ["frame_pair", "sample"]


def sample(volume: Any, affine: FloatArray, points: FloatArray) -> FloatArray:
    """Trilinear samples of ``volume`` at world points ``(..., 3)`` (edge-clamped).

    A 2D image ``(X, Y, 1)`` is sampled in its plane.
    """
    flat = points.reshape(-1, 3)
    vox = np.linalg.solve(affine, np.column_stack((flat, np.ones(len(flat)))).T)[:3]
    if volume.shape[2] == 1:
        out = ndi.map_coordinates(volume[:, :, 0], vox[:2], order=1, mode="nearest")
    else:
        out = ndi.map_coordinates(volume, vox, order=1, mode="nearest")
    return np.asarray(out.reshape(points.shape[:-1]))


def frame_pair(
    previous: Any, current: Any, sigma: float
) -> tuple[FloatArray, FloatArray, bool]:
    """Two frames smoothed by ``sigma`` voxels (in the plane for 2D images).

    Returns ``(previous, current, planar)``, float64.
    """
    cur = np.asarray(current, dtype=np.float64)
    prev = np.asarray(previous, dtype=np.float64)
    if cur.ndim != 3 or prev.ndim != 3:
        raise InputError("frames must be 3D (X, Y, Z); 2D images are (X, Y, 1)")
    planar = cur.shape[2] == 1
    smoothing = (sigma, sigma, 0.0) if planar else (sigma, sigma, sigma)
    return (
        ndi.gaussian_filter(prev, smoothing),
        ndi.gaussian_filter(cur, smoothing),
        planar,
    )
