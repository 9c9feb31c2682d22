"""Sampling and smoothing of frames at world points, shared by the image terms."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.ndimage as ndi

from modalmotion._typing import FloatArray, IntArray
from modalmotion.core._validate import check_fits_in_memory
from modalmotion.errors import InputError

__all__ = [
    "Channels",
    "frame_pair",
    "sample",
    "sample_profiles",
    "smooth_frame",
    "subdivide_thick_axes",
    "to_voxels",
    "trilinear_corners",
]


def voxels_spanning(length: Any, spacing: Any) -> Any:
    """Whole voxels that span ``length`` mm: ``ceil(length / spacing)``, per axis.

    Less ``1e-9`` before the ceiling: a ratio that is a whole number but for
    rounding (0.5 mm pixels of an oblique affine are 0.49999999999999994
    mm long) counts as that number, so that a rotated or reordered copy of
    the same grid gets the same windows and patches.
    """
    ratio = np.asarray(length, dtype=np.float64) / np.asarray(spacing, np.float64)
    return np.ceil(ratio - 1e-9).astype(np.int64)


def to_voxels(affine: Any, points: Any) -> FloatArray:
    """Voxel coordinates ``(..., 3)`` of world points ``(..., 3)`` (mm).

    ``affine`` is the 4x4 voxel-to-world matrix. Its 3x3 part is solved once
    and applied to every point (about 10x faster than one 4x4 solve with a
    right-hand side per point, the same to rounding).
    """
    a = np.asarray(affine, dtype=np.float64)
    p = np.asarray(points, dtype=np.float64)
    linear = _inverse(np.ascontiguousarray(a[:3, :3]).tobytes())
    return np.asarray((p - a[:3, 3]) @ linear.T)


@functools.lru_cache(maxsize=64)
def _inverse(linear: bytes) -> FloatArray:
    """The inverse of a 3x3 float64 matrix given by its bytes, kept.

    A frame's few affines are inverted once instead of at each of the
    hundreds of samplings a frame makes (30 us of Python a solve).
    """
    matrix = np.frombuffer(linear, dtype=np.float64).reshape(3, 3)
    out: FloatArray = np.asarray(np.linalg.solve(matrix, np.eye(3)), np.float64)
    out.flags.writeable = False
    return out


def trilinear_corners(shape: Any, frac: FloatArray) -> tuple[IntArray, FloatArray]:
    """The corners ``(C, 3)`` of a voxel cell and their weights ``(C, N)``.

    ``frac (N, 3)`` are the points' offsets from their cell's low corner;
    along an axis of one voxel (a 2D image) there is one corner, weight 1.
    """
    corners = np.array(list(np.ndindex(*np.where(np.asarray(shape) > 1, 2, 1))))
    per_axis = np.stack((1.0 - frac, frac))  # (2, N, 3): weight of corner 0 / 1
    weight = (
        per_axis[corners[:, 0], :, 0]
        * per_axis[corners[:, 1], :, 1]
        * per_axis[corners[:, 2], :, 2]
    )
    return corners, np.asarray(weight)


def _voxel_steps(affine: FloatArray, vectors: Any) -> FloatArray:
    """World vectors ``(N, 3)`` (mm) in voxel steps (no translation)."""
    v = np.asarray(vectors, dtype=np.float64)
    return np.asarray(np.linalg.solve(affine[:3, :3], v.T).T)


def sample(volume: Any, affine: FloatArray, points: FloatArray) -> FloatArray:
    """Trilinear samples of ``volume`` at world points ``(..., 3)`` (edge-clamped).

    A 2D image ``(X, Y, 1)`` is sampled in its plane.
    """
    vox = to_voxels(affine, points.reshape(-1, 3)).T
    return _at_voxels(volume, vox).reshape(points.shape[:-1])


def _at_voxels(volume: Any, vox: FloatArray, *, output: Any = None) -> FloatArray:
    """Trilinear samples at voxel coordinates ``vox (3, ...)`` (edge-clamped).

    ``output``: the samples' dtype (``map_coordinates``' own: the volume's
    unless given; ``np.float64`` interpolates an integer frame as read).
    """
    if volume.shape[2] == 1:
        out = ndi.map_coordinates(
            volume[:, :, 0], vox[:2], order=1, mode="nearest", output=output
        )
    else:
        out = ndi.map_coordinates(volume, vox, order=1, mode="nearest", output=output)
    return np.asarray(out)


def sample_profiles(
    volume: Any, affine: FloatArray, points: Any, directions: Any, distances: Any
) -> FloatArray:
    """Samples along lines: ``volume`` at ``points + d * directions`` for each ``d``.

    The same values as :func:`sample` at
    ``points[:, None] + distances[None, :, None] * directions[:, None]`` (to
    rounding), the lines built in voxel space, in the layout the
    interpolation reads (about twice as fast: the profiles of the region
    term and the contrast are taken at every iteration or frame).

    Parameters
    ----------
    volume : ndarray, shape (X, Y, Z)
    affine : ndarray, shape (4, 4)
        Voxel to world (mm).
    points, directions : array_like, shape (N, 3)
        World points (mm) and directions (mm per unit of ``distances``).
    distances : array_like, shape (K,)

    Returns
    -------
    ndarray of float64, shape (N, K)
    """
    a = np.asarray(affine, dtype=np.float64)
    start = to_voxels(a, points)  # (N, 3)
    step = _voxel_steps(a, directions)
    d = np.asarray(distances, dtype=np.float64)
    vox = start.T[:, :, None] + step.T[:, :, None] * d[None, None, :]  # (3, N, K)
    return _at_voxels(volume, vox)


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


@dataclass(frozen=True, eq=False)
class Channels:
    """Volumes on one grid, stacked to sample patches of them together.

    A patch whose offsets are whole voxel steps (the patch terms' are)
    shares its trilinear weights: each node's 8 (4 in a plane) corner
    weights are computed once, and every channel's values are gathered in
    one pass, the same samples as :func:`sample` of each volume (to
    rounding) at several times its speed.

    Attributes
    ----------
    data : ndarray, shape (X * Y * Z, C)
        The channels, voxel-major (C order).
    shape : tuple of 3 int
        The grid ``(X, Y, Z)``; ``Z = 1`` for 2D images (sampled in-plane).
    affine : ndarray, shape (4, 4)
        Voxel to world (mm).
    """

    data: FloatArray
    shape: tuple[int, int, int]
    affine: FloatArray

    @classmethod
    def of(cls, volumes: list[Any], affine: Any) -> Channels:
        """Stack volumes of one shape ``(X, Y, Z)`` with their affine."""
        shape = np.shape(volumes[0])
        arrays = [np.asarray(v, dtype=np.float64) for v in volumes]
        if len(arrays) == 1:  # a view where the volume is contiguous
            data = np.ascontiguousarray(arrays[0]).reshape(-1, 1)
        else:
            data = np.stack(arrays, axis=-1).reshape(-1, len(arrays))
        return cls(data, shape, np.asarray(affine, dtype=np.float64))

    def steps(self, offsets: Any) -> IntArray | None:
        """Offsets ``(K, 3)`` (world mm) as whole voxel steps, or None if not."""
        vox = _voxel_steps(self.affine, offsets)
        whole = np.rint(vox)
        if not np.allclose(vox, whole, rtol=0.0, atol=1e-6):
            return None
        whole[:, np.array(self.shape) == 1] = 0
        return np.asarray(whole.astype(np.int64))

    def patches(self, centres: Any, offsets: Any) -> FloatArray:
        """Samples ``(N, K, C)`` at ``centres[:, None] + offsets[None]`` (mm).

        Of ``data``'s dtype; trilinear, edge-clamped, as :func:`sample`.
        Patches reaching past the grid's border (or offsets off the voxel
        steps) are sampled point by point.
        """
        c = np.asarray(centres, dtype=np.float64)
        o = np.asarray(offsets, dtype=np.float64)
        n, k, channels = len(c), len(o), self.data.shape[1]
        out = np.empty((n, k, channels), dtype=self.data.dtype)
        steps = self.steps(o)
        shape = np.array(self.shape)
        flat = shape > 1
        ok = np.zeros(n, dtype=bool)
        if steps is not None and n and k:
            vox = to_voxels(self.affine, c)
            vox[:, ~flat] = 0.0
            low = np.floor(vox).astype(np.int64)
            ok = np.all(low + steps.min(axis=0) >= 0, axis=1) & np.all(
                low + steps.max(axis=0) + flat <= shape - 1, axis=1
            )
            if ok.any():
                out[ok] = self._gathered(vox[ok], low[ok], steps)
        if not ok.all():
            where = c[~ok, None, :] + o[None]
            vox = to_voxels(self.affine, where.reshape(-1, 3)).T
            for ch in range(channels):
                volume = self.data[:, ch].reshape(self.shape)
                out[~ok, :, ch] = _at_voxels(volume, vox).reshape(where.shape[:2])
        return out

    def _gathered(self, vox: FloatArray, low: IntArray, steps: IntArray) -> FloatArray:
        shape = np.array(self.shape)
        strides = np.array([shape[1] * shape[2], shape[2], 1])
        corners, weight = trilinear_corners(shape, vox - low)  # (C, 3), (C, N)
        index = (
            (low @ strides)[:, None, None]
            + (corners @ strides)[None, :, None]
            + (steps @ strides)[None, None, :]
        )  # (N, C, K)
        values = np.take(self.data, index.reshape(-1), axis=0)
        values = values.reshape(len(vox), len(corners), -1)
        mixed = np.matmul(
            weight.T[:, None, :].astype(values.dtype), values
        )  # (N, 1, K * channels)
        return np.asarray(mixed.reshape(len(vox), len(steps), -1))


def subdivide_thick_axes(
    image: Any, affine: Any, valid: Any = None, *, max_aspect: float
) -> tuple[FloatArray, FloatArray, Any]:
    """Interpolate a frame along the axes whose voxels are too long for their width.

    A voxel side over ``max_aspect`` times the shortest (among the axes the
    frame extends along) is cut into ``m`` equal steps, the fewest that
    bring it within the ratio: the frame is interpolated linearly along that
    axis, its original slices kept as every ``m``-th, so the same world
    points are sampled however the frame is stored (flipped, transposed).
    What a cine MR short-axis stack needs (8-10 mm slices of 1.2-1.5 mm
    pixels): the edges, their smoothing (``sigma`` in voxels) and their
    sub-voxel positions then see the stack at a quarter of its slice gap.

    Parameters
    ----------
    image : array_like, shape (X, Y, Z)
        The frame.
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    valid : array_like of bool, shape (X, Y, Z), optional
        Where the frame holds data: a new slice is valid where both slices
        around it are.
    max_aspect : float
        Largest ratio of a voxel's sides kept (``inf``: the frame as given).

    Returns
    -------
    image : ndarray, shape (X', Y', Z')
    affine : ndarray, shape (4, 4)
        The new grid's voxel to world (the first voxel's centre unchanged).
    valid : ndarray of bool or None
    """
    img = np.asarray(image, dtype=np.float64)
    a = np.array(affine, dtype=np.float64)
    v = None if valid is None else np.asarray(valid, dtype=bool)
    sides = np.linalg.norm(a[:3, :3], axis=0)
    spread = [k for k in range(img.ndim) if img.shape[k] > 1]
    if not spread or not np.isfinite(max_aspect):
        return img, a, v
    shortest = float(min(sides[k] for k in spread))
    steps = [
        max(1, int(voxels_spanning(sides[k], max_aspect * shortest)))
        if k in spread
        else 1
        for k in range(img.ndim)
    ]
    shape = [(n - 1) * m + 1 for n, m in zip(img.shape, steps, strict=True)]
    # the interpolated frame and two of its temporaries, float64
    check_fits_in_memory(
        3 * 8 * int(np.prod(shape)),
        f"a frame of {img.shape} voxels interpolated to {tuple(shape)}",
        "give max_aspect a larger ratio, or crop the frames",
    )
    for k in spread:
        m = steps[k]
        if m <= 1:
            continue
        n = img.shape[k]
        at = np.arange((n - 1) * m + 1) / m
        lo = np.minimum(np.floor(at).astype(np.int64), n - 2)
        w = (at - lo).reshape([-1 if j == k else 1 for j in range(img.ndim)])
        img = np.take(img, lo, axis=k) * (1.0 - w) + np.take(img, lo + 1, axis=k) * w
        if v is not None:  # an original slice keeps its own; between, both
            below, above = np.take(v, lo, axis=k), np.take(v, lo + 1, axis=k)
            v = np.where(w == 0, below, np.where(w == 1, above, below & above))
        a[:3, k] /= m
    return img, a, v
