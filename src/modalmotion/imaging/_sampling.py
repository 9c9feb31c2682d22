"""Sampling and smoothing of frames at world points, shared by the image terms."""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.ndimage as ndi

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError

__all__ = ["frame_pair", "sample", "smooth_frame", "to_voxels"]


def to_voxels(affine: Any, points: Any) -> FloatArray:
    """Voxel coordinates ``(..., 3)`` of world points ``(..., 3)`` (mm).

    ``affine`` is the 4x4 voxel-to-world matrix. Its 3x3 part is solved once
    and applied to every point (about 10x faster than one 4x4 solve with a
    right-hand side per point, the same to rounding).
    """
    a = np.asarray(affine, dtype=np.float64)
    p = np.asarray(points, dtype=np.float64)
    linear = np.linalg.solve(a[:3, :3], np.eye(3))
    return np.asarray((p - a[:3, 3]) @ linear.T)


def sample(volume: Any, affine: FloatArray, points: FloatArray) -> FloatArray:
    """Trilinear samples of ``volume`` at world points ``(..., 3)`` (edge-clamped).

    A 2D image ``(X, Y, 1)`` is sampled in its plane.
    """
    vox = to_voxels(affine, points.reshape(-1, 3)).T
    if volume.shape[2] == 1:
        out = ndi.map_coordinates(volume[:, :, 0], vox[:2], order=1, mode="nearest")
    else:
        out = ndi.map_coordinates(volume, vox, order=1, mode="nearest")
    return np.asarray(out.reshape(points.shape[:-1]))


def frame_pair(
    previous: Any, current: Any, sigma: float
) -> tuple[FloatArray, FloatArray, bool]:
    """Two frames smoothed by ``sigma`` voxels (in the plane for 2D images).

    ``sigma = 0`` takes them as given (frames smoothed once by the caller,
    :func:`smooth_frame`). Returns ``(previous, current, planar)``, float64.
    """
    cur = np.asarray(current, dtype=np.float64)
    prev = np.asarray(previous, dtype=np.float64)
    if cur.ndim != 3 or prev.ndim != 3:
        raise InputError("frames must be 3D (X, Y, Z); 2D images are (X, Y, 1)")
    planar = cur.shape[2] == 1
    return smooth_frame(prev, sigma), smooth_frame(cur, sigma), planar


def smooth_frame(frame: Any, sigma: float) -> FloatArray:
    """A frame ``(X, Y, Z)`` smoothed by ``sigma`` voxels (in the plane for 2D).

    ``sigma = 0`` returns it as float64, unsmoothed.
    """
    f = np.asarray(frame, dtype=np.float64)
    if sigma == 0:
        return f
    planar = f.shape[2] == 1
    smoothing = (sigma, sigma, 0.0) if planar else (sigma, sigma, sigma)
    return np.asarray(ndi.gaussian_filter(f, smoothing))
