r"""The appearance term: each node matched between frames by its image patch.

Edges alone lose a real ventricle: speckle, dropout and open valves give
edges everywhere and nowhere. The appearance term follows the tissue
itself, as speckle tracking does in clinical echo: node ``n`` carries a
patch of the previous frame around its previous position ``y_n``, and its
new position ``x_n`` should show the same patch,

.. math:: E_n(x_n) = \sum_k w_k \left(I_t(x_n + o_k) - I_{t-1}(y_n + o_k)\right)^2,

over patch offsets ``o_k`` (world mm, a grid in the image plane for 2D
images, a ball in 3D, whose body-centred half the force sums over) with
Gaussian weights ``w_k`` (Lucas-Kanade in the forward-additive form: the
gradient ``g_k`` of ``I_t`` is re-sampled at the current nodes; the
inverse-compositional shortcut, the template's gradient
taken once, was 2x faster on the phantom but folded the contour of the real
echo clip in two beats of four). Linearised about the current nodes it is a
quadratic ``(x - x^*)^T A_n (x - x^*)`` with ``A_n = sum_k w_k g_k g_k^T``, the same
``F(x) = b - A x`` form as the edge force
(:meth:`~modalmotion.imaging.edges.EdgeMap.linear_force`), so the modal
Gauss-Newton fit of :func:`~modalmotion.imaging.fit.fit_surface` takes their
sum and each iteration re-samples the patches at the new nodes. ``A_n`` is
large where the patch has texture and small in a uniform blood pool, so
matching counts where it can be trusted; it is scaled so that its median
trace over the nodes is 1 (the edge term's scale). Samples outside the
image's valid region (an ultrasound sector) carry no weight.

Images are normalised by the robust spread of the valid voxels of the
previous frame (so the term does not depend on the scanner's grey scale).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.fft
import scipy.ndimage as ndi

from modalmotion._typing import BoolArray, FloatArray, IntArray
from modalmotion.core._validate import as_non_negative, as_positive
from modalmotion.errors import InputError
from modalmotion.imaging._sampling import (
    Channels,
    frame_pair,
    sample,
    to_voxels,
    voxels_spanning,
)

__all__ = [
    "MATCH_PRIOR",
    "AppearanceMap",
    "MatchedTargets",
    "Patches",
    "SearchWindows",
    "appearance_map",
    "block_match",
    "node_patches",
    "patch_ncc",
    "search_windows",
    "window_geometry",
]


def _offsets(affine: FloatArray, planar: bool, radius: float) -> FloatArray:
    """Patch offsets (K, 3) in world mm, one voxel apart, within ``radius``.

    The radius is at least 1.5 of the largest voxel (of the plane's, in 2D),
    so that a patch spans every axis of anisotropic voxels.
    """
    spacing = np.linalg.norm(affine[:3, :3], axis=0)
    radius = max(radius, 1.5 * float(spacing[: 2 if planar else 3].max()))
    steps = np.maximum(voxels_spanning(radius, spacing), 1)
    if planar:
        steps[2] = 0
    grid = np.stack(
        np.meshgrid(*[np.arange(-s, s + 1) for s in steps], indexing="ij"), -1
    ).reshape(-1, 3)
    world = grid.astype(np.float64) @ affine[:3, :3].T
    keep = np.linalg.norm(world, axis=1) <= radius + 1e-9
    return np.asarray(world[keep])


@dataclass(frozen=True, eq=False)
class AppearanceMap:
    """Patches of the previous frame, matched in the current frame.

    Attributes
    ----------
    image : ndarray, shape (X, Y, Z)
        The current frame, normalised.
    affine : ndarray, shape (4, 4)
        Voxel to world (mm) of ``image``.
    offsets : ndarray, shape (K, 3)
        Patch offsets (world mm).
    weights : ndarray, shape (N, K)
        Gaussian weight of each sample (0 outside the valid region).
    template : ndarray, shape (N, K)
        The previous frame's patch of each node.
    nodes : ndarray, shape (N, 3)
        The nodes in the previous frame (mm), where the patches were taken.
    shift : ndarray, shape (N, 3), or None
        Where each node's patch is centred relative to the node (mm): the
        patches can sit in the wall beside a contour rather than on it.

    ``gradient`` and ``scale`` are computed on first use.
    """

    image: FloatArray
    affine: FloatArray
    offsets: FloatArray
    weights: FloatArray
    template: FloatArray
    nodes: FloatArray
    shift: FloatArray | None = None

    @property
    def gradient(self) -> FloatArray:
        """The current frame's gradient ``(X, Y, Z, 3)`` in world axes (per mm).

        Computed on first use (a view of the patches' float32 channels): the
        confidence's correlation (:meth:`ncc`) does not need it.
        """
        return self._matched.data.reshape(*self.image.shape, 4)[..., 1:]

    @functools.cached_property
    def scale(self) -> float:
        """Normaliser of ``A``: its median trace over the nodes at the start."""
        a, _ = self._force(self.nodes, 1.0)
        traces = np.trace(a, axis1=1, axis2=2)
        return float(np.median(traces[traces > 0])) if np.any(traces > 0) else 1.0

    @functools.cached_property
    def _matched(self) -> Channels:
        """The current frame and its gradient, stacked for the patches (float32).

        Each Gauss-Newton step gathers ``8 K`` corner values of the four
        channels at every node: in float32 that traffic halves (the term's
        force 0.7x its time in float64); the image is normalised, so its
        values and gradients lie well within float32's range and the sums
        over one patch keep about 6 digits.
        """
        spacing = np.linalg.norm(self.affine[:3, :3], axis=0)
        img = self.image
        grad_vox = np.stack(
            [
                np.gradient(img, axis=i) / spacing[i]
                if img.shape[i] > 1
                else np.zeros_like(img)
                for i in range(3)
            ],
            -1,
        )
        stacked = np.empty((*img.shape, 4), dtype=np.float32)
        stacked[..., 0] = img
        stacked[..., 1:] = grad_vox @ (self.affine[:3, :3] / spacing[None, :]).T
        return Channels(stacked.reshape(-1, 4), img.shape, self.affine)

    @functools.cached_property
    def _force_samples(self) -> tuple[FloatArray, FloatArray, FloatArray]:
        """The force's offsets, and its ``template`` and ``weights`` in float32.

        In 3D the force samples the patch on its body-centred sub-lattice
        (the offsets whose voxel steps sum to an even number: half of them),
        the most efficient sampling of an isotropically band-limited volume
        (Petersen and Middleton 1962), of frames smoothed by
        :data:`~modalmotion.imaging.pipeline.PATCH_SIGMA` voxels first.
        Measured: the twist of the three textured 128^3 phantoms within 0.04
        degree of every sample's, their distances to the truth within 0.001
        voxel. :meth:`ncc` (the confidence) keeps every sample.
        """
        keep = np.arange(len(self.offsets))
        steps = self._matched.steps(self.offsets)
        if steps is not None and self.image.shape[2] > 1:
            keep = keep[steps.sum(axis=1) % 2 == 0]
        return (
            self.offsets[keep],
            self.template[:, keep].astype(np.float32),
            self.weights[:, keep].astype(np.float32),
        )

    @functools.cached_property
    def _current(self) -> Channels:
        return Channels.of([self.image], self.affine)

    def _centres(self, x: FloatArray) -> FloatArray:
        return x if self.shift is None else np.asarray(x + self.shift)

    def linear_force(
        self, points: Any, normals: Any = None
    ) -> tuple[FloatArray, FloatArray]:
        """The linearised matching force at the nodes, ``F(x) = b - A x``.

        ``normals`` is unused (the term matches in every direction).

        Returns
        -------
        A : ndarray, shape (N, 3, 3)
            Symmetric positive semi-definite per node (scaled, 1 / mm^2 units
            of the edge term).
        b : ndarray, shape (N, 3)
        """
        return self._force(np.asarray(points, dtype=np.float64), self.scale)

    def _force(self, x: FloatArray, scale: float) -> tuple[FloatArray, FloatArray]:
        offsets, template, weights = self._force_samples
        # channels first, (N, 4, K): the residual, then the gradient
        samples = self._matched.patches(self._centres(x), offsets)
        rows = np.ascontiguousarray(samples.transpose(0, 2, 1))
        rows[:, 0] -= template
        # sum_k w g [r, g^T] in one batched product (N, 3, K) @ (N, K, 4): 1.7x
        # the speed of two products on the channel-last samples
        sums = np.matmul(rows[:, 1:] * weights[:, None, :], rows.transpose(0, 2, 1))
        a = sums[:, :, 1:].astype(np.float64) / scale
        b = np.matmul(a, x[..., None])[..., 0] - sums[:, :, 0] / scale
        return a, b

    def ncc(self, points: Any) -> FloatArray:
        """Weighted normalised cross-correlation ``(N,)`` of each node's patch."""
        x = np.asarray(points, dtype=np.float64)
        current = self._current.patches(self._centres(x), self.offsets)[..., 0]
        return patch_ncc(current, self.template, self.weights)


def patch_ncc(a: Any, b: Any, weights: Any) -> FloatArray:
    """Weighted NCC of patch rows ``a, b (N, K)``; 0 where either is flat."""
    w = np.asarray(weights, dtype=np.float64)
    total = np.maximum(w.sum(axis=1, keepdims=True), 1e-300)
    da = a - (w * a).sum(axis=1, keepdims=True) / total
    db = b - (w * b).sum(axis=1, keepdims=True) / total
    num = (w * da * db).sum(axis=1)
    den = np.sqrt((w * da * da).sum(axis=1) * (w * db * db).sum(axis=1))
    return np.asarray(np.divide(num, den, out=np.zeros_like(num), where=den > 0))


def _normalised(image: FloatArray, valid: Any) -> tuple[FloatArray, float]:
    values = image[valid] if valid is not None else image.ravel()
    if values.size == 0:
        return image, 1.0
    lo, hi = np.percentile(values, [5, 95])
    spread = float(hi - lo) if hi > lo else 1.0
    return image / spread, spread


def appearance_map(
    previous: Any,
    previous_affine: Any,
    previous_nodes: Any,
    current: Any,
    current_affine: Any,
    *,
    radius: float = 4.0,
    sigma: float = 1.0,
    valid: Any = None,
    previous_valid: Any = None,
    shift: Any = None,
) -> AppearanceMap:
    """The appearance term of one frame against the previous one.

    Parameters
    ----------
    previous, current : array_like, shape (X, Y, Z)
        Consecutive frames (or crops of them), ``Z = 1`` for 2D images.
    previous_affine, current_affine : array_like, shape (4, 4)
        Their voxel-to-world affines (mm).
    previous_nodes : array_like, shape (N, 3)
        The tracked nodes in the previous frame (mm).
    radius : float, default 4.0
        Patch radius (mm).
    sigma : float, default 1.0
        Smoothing of both frames before matching (voxels), against speckle
        noise and for a smooth gradient; 0 takes them as given (smoothed
        once by the caller, :func:`~modalmotion.imaging._sampling.smooth_frame`).
    valid, previous_valid : array_like of bool, optional
        The frames' valid regions (an ultrasound sector); samples outside
        carry no weight.
    shift : array_like, shape (N, 3), optional
        Patch centres relative to the nodes (mm), for instance a few mm
        along the outward normals, into the wall, whose speckle moves with
        the tissue where the blood pool's does not.
    """
    r = as_positive("radius", radius)
    s = as_non_negative("sigma", sigma)
    prev_s, cur_s, planar = frame_pair(previous, current, s)
    a_cur = np.asarray(current_affine, dtype=np.float64)
    a_prev = np.asarray(previous_affine, dtype=np.float64)
    prev_s, spread = _normalised(prev_s, previous_valid)
    cur_s = cur_s / spread
    offsets = _offsets(a_cur, planar, r)
    nodes = np.asarray(previous_nodes, dtype=np.float64)
    centre = None if shift is None else np.asarray(shift, dtype=np.float64)
    if centre is not None and centre.shape != nodes.shape:
        raise InputError(f"shift of shape {centre.shape} must be {nodes.shape}")
    centres = nodes if centre is None else nodes + centre

    def patches(volume: Any, affine: FloatArray) -> FloatArray:
        return Channels.of([volume], affine).patches(centres, offsets)[..., 0]

    template = patches(prev_s, a_prev)
    weights = np.broadcast_to(
        np.exp(-0.5 * (np.linalg.norm(offsets, axis=1) / (0.5 * r)) ** 2),
        template.shape,
    ).copy()
    for mask, aff in ((previous_valid, a_prev), (valid, a_cur)):
        if mask is not None:
            weights *= patches(mask, aff) > 0.99
    return AppearanceMap(
        image=cur_s,
        affine=a_cur,
        offsets=offsets,
        weights=weights,
        template=template,
        nodes=nodes,
        shift=centre,
    )


@dataclass(frozen=True, eq=False)
class MatchedTargets:
    """Block-matching result: where each node's patch went, and how surely.

    Attributes
    ----------
    targets : ndarray, shape (N, 3)
        Matched positions of the nodes (mm).
    scores : ndarray, shape (N,)
        Peak normalised cross-correlation of each match.
    weights : ndarray, shape (N,)
        ``max(score - floor, 0) / (1 - floor)``: matches below the floor
        (0.3) do not pull; nor do those not ``bounded``.
    bounded : ndarray of bool, shape (N,), optional
        The peak lies inside its search window along every searched axis
        (a peak on the window's border is no maximum found: the correlation
        may rise beyond it). ``None``: not known (all taken as bounded).
    """

    targets: FloatArray
    scores: FloatArray
    weights: FloatArray
    bounded: BoolArray | None = None

    def linear_force(
        self, points: Any, normals: Any = None
    ) -> tuple[FloatArray, FloatArray]:
        """Point-to-point pull toward the matched positions, ``F(x) = b - A x``."""
        del points, normals  # the targets are fixed for the frame
        a = self.weights[:, None, None] * np.eye(3)[None]
        b = self.weights[:, None] * self.targets
        return np.asarray(a), np.asarray(b)


def _box_sums(values: FloatArray, size: tuple[int, ...]) -> FloatArray:
    """Sums over every ``size`` box of ``values (N, *W)`` (valid positions)."""
    out = values
    for axis, k in enumerate(size, start=1):
        c = np.cumsum(out, axis=axis)
        zero = np.zeros_like(np.take(c, [0], axis=axis))
        c = np.concatenate((zero, c), axis=axis)
        n = c.shape[axis]
        out = np.take(c, np.arange(k, n), axis=axis) - np.take(
            c, np.arange(0, n - k), axis=axis
        )
    return np.asarray(out)


MATCH_PRIOR = 0.01
"""Correlation that a block match gives up at the search's reach to move less.

Each peak maximises ``ncc - MATCH_PRIOR * (d / reach)**2``, ``d`` (mm) the
displacement from where the window expects the patch. On a wall without
texture the correlation is a ridge along the wall whose heights differ by
rounding alone (1e-7 in the float32 transforms), and its plain maximum
slid nodes along the wall by chance: the same phantom stored flipped gave
nodes 3.5 voxels apart after ten frames, a relative change of 1e-9 in the
image 0.5 voxel. The prior breaks such ties toward the least motion, in
world mm (the same for any voxel layout), as video coders' rate term
favours short motion vectors. A textured peak, whose correlation falls
by 0.1 or more a voxel, hardly moves: on smooth random textures shifted by
up to 2 mm the median error is 0.139 mm against the plain maximum's 0.131
(the parabolic sub-voxel peak's own error). Measured in
``docs/tracking.md``.
"""

_FFT_DTYPE = np.float32
"""The block matching's transforms: float32 (2-3x faster than float64 for
thousands of small 3D transforms; the NCC to about 1e-6, its variance terms
in float64)."""


def _rfftn_padded(values: Any, size: list[int]) -> Any:
    """``rfftn`` of ``values (N, *T)`` zero-padded to ``size`` along the axes.

    Axis by axis, each transform only over the rows that hold data: a small
    template padded into a larger window costs less than padding it first.
    """
    axes = list(range(1, values.ndim))
    out = scipy.fft.rfft(values, size[-1], axis=axes[-1])
    for axis in reversed(axes[:-1]):
        out = scipy.fft.fft(out, size[axis - 1], axis=axis)
    return out


def _valid_inverse(product: Any, size: list[int], n_valid: list[int]) -> Any:
    """``irfftn(product, size)`` at its first ``n_valid`` positions per axis.

    Axis by axis, each later transform only over the rows kept by the one
    before (the valid positions of a correlation are ``W - T + 1`` of ``W``
    per axis: about 30 % fewer operations than the whole inverse then sliced).
    """
    axes = list(range(1, product.ndim))
    out = product
    for axis in reversed(axes[:-1]):
        out = scipy.fft.ifft(out, size[axis - 1], axis=axis)
        out = out[(slice(None),) * axis + (slice(0, n_valid[axis - 1]),)]
    out = scipy.fft.irfft(out, size[-1], axis=axes[-1])
    return out[..., : n_valid[-1]]


@dataclass(frozen=True, eq=False)
class Patches:
    """One frame's node patches, transformed for search windows of ``size``.

    Built by :meth:`SearchWindows.patches`, searched by
    :meth:`SearchWindows.find`.

    Attributes
    ----------
    spectrum : ndarray of complex
        The conjugate ``rfftn`` of the zero-mean patches, zero-padded to
        ``size``.
    norm : ndarray, shape (N,)
        The zero-mean patches' norms.
    offset : ndarray, shape (N, 3)
        Each node less its patch's centre (mm): a found centre plus this is
        the node's target.
    size : tuple of int
        The windows' transform lengths.
    rounding : ndarray, shape (N, 3)
        Each template's centre less its patch's exact centre (mm): nonzero
        where the template was cut on its frame's voxels around the voxel
        nearest that centre.
    """

    spectrum: Any = field(repr=False)
    norm: FloatArray
    offset: FloatArray
    size: tuple[int, ...]
    rounding: FloatArray


def _templates(templates: Any, size: list[int], dtype: Any) -> tuple[Any, FloatArray]:
    """The conjugate spectrum of zero-mean ``templates (N, *T)`` and their norms."""
    axes = tuple(range(1, templates.ndim))
    t = templates - templates.reshape(len(templates), -1).mean(1).reshape(
        -1, *[1] * len(axes)
    )
    t_norm = np.sqrt((t * t).reshape(len(t), -1).sum(1))
    return np.conj(_rfftn_padded(t.astype(dtype), size)), np.asarray(t_norm)


def _correlate(
    spectrum: Any, size: list[int], templates: Any, n_valid: list[int]
) -> tuple[FloatArray, FloatArray]:
    """The correlation numerator ``(N, *n_valid)`` and each template's norm.

    ``spectrum`` is the windows' ``rfftn`` at ``size``: circular
    correlation on transforms of the window's own length, whose valid
    positions (``W - T + 1`` per axis) do not wrap.
    """
    conj, t_norm = _templates(templates, size, spectrum.real.dtype)
    num = _valid_inverse(spectrum * conj, size, n_valid)
    return np.asarray(num, dtype=np.float64), t_norm


def _window_spread(
    s1: FloatArray, s2: FloatArray, k: int, mean: FloatArray
) -> FloatArray:
    """Each box's ``sqrt(sum (w - mean_box)^2)``, 0 where it holds no texture.

    From the windows' box sums ``s1, s2 (N, ...)`` over ``k`` voxels. The
    numerator correlates the templates with the windows less their means
    ``mean (N,)`` (the same numerator: the templates have zero mean, but
    float32 transforms keep their precision); a box whose variance is below
    ``1e-10`` of its energy about that mean holds rounding noise only (an
    edge-clamped region beyond the frame): spread 0, NCC 0.
    """
    # in place, each operation as written out (a few large temporaries fewer):
    # var = max(s2 - s1 s1 / k, 0), energy = max(s2 - 2 m s1 + k m m, 0)
    var = s1 * s1
    var /= k
    np.subtract(s2, var, out=var)
    np.maximum(var, 0.0, out=var)
    m = mean.reshape(-1, *[1] * (s1.ndim - 1))
    energy = (2 * m) * s1
    np.subtract(s2, energy, out=energy)
    energy += (k * m) * m
    np.maximum(energy, 0.0, out=energy)
    energy *= 1e-10
    textured = var > energy
    np.sqrt(var, out=var)
    var[~textured] = 0.0
    return var


def _ncc(num: FloatArray, t_norm: FloatArray, spread: FloatArray) -> FloatArray:
    """NCC from the numerator, the template norms and the boxes' spreads."""
    den = spread * t_norm.reshape(-1, *[1] * (num.ndim - 1))
    floor = 1e-9 * max(float(den.max(initial=0.0)), 1e-300)
    out = np.divide(num, den, out=np.zeros_like(num), where=den > floor)
    return np.asarray(np.clip(out, -1.0, 1.0, out=out))


def _batch_ncc(
    windows: FloatArray, templates: FloatArray, *, dtype: Any = np.float64
) -> FloatArray:
    """NCC of each template over its window (valid positions), all nodes at once.

    ``windows (N, *W)``, ``templates (N, *T)`` with ``W >= T`` per axis;
    returns ``(N, *(W - T + 1))`` (0 where the window or template is flat),
    by FFT correlation along the image axes and box sums of each window
    (:class:`SearchWindows` takes the box sums once on the frame).
    """
    axes = tuple(range(1, windows.ndim))
    size = list(windows.shape[1:])  # no padding: see search_windows
    mean = windows.reshape(len(windows), -1).mean(1)
    centred = windows - mean.reshape(-1, *[1] * len(axes))
    spectrum = scipy.fft.rfftn(centred.astype(dtype), size, axes=axes)
    n_valid = [
        w - m + 1 for w, m in zip(windows.shape[1:], templates.shape[1:], strict=True)
    ]
    num, t_norm = _correlate(spectrum, size, templates, n_valid)
    s1 = _box_sums(windows, templates.shape[1:])
    s2 = _box_sums(windows * windows, templates.shape[1:])
    k = int(np.prod(templates.shape[1:]))
    return _ncc(num, t_norm, _window_spread(s1, s2, k, mean))


def _frame_box_sums(
    frame: FloatArray, origin: Any, half: Any, room: Any
) -> tuple[FloatArray, FloatArray]:
    """Sums and sums of squares of ``frame`` over boxes of ``2 half + 1`` voxels.

    Centred at ``origin (N, 3) + j``, ``|j| <= room`` per axis: the box sums
    of every search window at every displacement (what :func:`_box_sums`
    finds window by window), by one running-sum filter of the frame,
    edge-extended as the windows are (:func:`_voxel_box`). Returns two
    ``(N, *(2 room + 1))`` arrays. The frame is padded by ``half`` alone: a
    box centred further out holds edge values only, the same sums as the box
    ``half`` out, which is what :func:`_voxel_box` gives beyond the padding.
    The filter runs only over the block the boxes reach (windows around a
    surface leave most of a crop's margin out: 0.6x the voxels at 128^3).
    """
    pad = np.array([int(h) for h in half], dtype=np.int64)
    extended = np.pad(frame, [(int(k), int(k)) for k in pad], mode="edge")
    size = tuple(int(2 * h + 1) for h in half)
    count = float(np.prod(size))
    reach = np.array([int(m) for m in room], dtype=np.int64)
    at = np.asarray(origin, dtype=np.int64).reshape(-1, 3) + pad
    top = np.array(extended.shape) - 1
    if not len(at):
        empty = np.zeros((0, *[int(2 * m + 1) for m in reach]))
        return empty, empty.copy()
    # the box centres sought (beyond the volume: its border's, as the
    # gather clamps them) and the voxels their boxes hold
    lo = np.clip(at.min(axis=0) - reach, 0, top)
    hi = np.clip(at.max(axis=0) + reach, 0, top)
    first = np.maximum(lo - pad, 0)
    block = tuple(
        slice(int(a), int(b) + 1)
        for a, b in zip(first, np.minimum(hi + pad, top), strict=True)
    )
    kept = tuple(
        slice(int(a), int(b) + 1) for a, b in zip(lo - first, hi - first, strict=True)
    )
    values = extended[block]
    axes = [np.arange(-int(m), int(m) + 1) for m in reach]
    out = []
    for v in (values, values * values):
        box = ndi.uniform_filter(v, size, mode="nearest")[kept] * count
        out.append(np.asarray(_voxel_box(box, at - lo, axes)))
    return out[0], out[1]


def _filled(frame: FloatArray, valid: Any, half: Any) -> FloatArray:
    """The frame with no texture outside its valid region.

    Outside, the local mean of the valid samples (a Gaussian of the patch's
    half-width, normalised by the valid fraction), or far from any their
    mean: a patch reaching past the data (an ultrasound sector's border)
    matches by what it holds of the data alone.
    """
    v = np.asarray(valid, dtype=bool)
    if v.all() or not v.any():
        return frame
    sigma = [float(h) if n > 1 else 0.0 for h, n in zip(half, frame.shape, strict=True)]
    weight = ndi.gaussian_filter(v.astype(np.float64), sigma)
    local = ndi.gaussian_filter(np.where(v, frame, 0.0), sigma)
    mean = float(frame[v].mean())
    fill = np.divide(local, weight, out=np.full_like(local, mean), where=weight > 1e-3)
    return np.where(v, frame, fill)


def _voxel_box(volume: Any, origin: Any, axes: list[Any]) -> Any:
    """A volume's own voxels ``(N, n_0, n_1, n_2)`` at ``origin + axes``.

    ``origin (N, 3)`` are integer voxels and ``axes[k]`` the consecutive
    integer offsets along axis ``k`` (``arange(lo, hi + 1)``). Beyond the
    volume: the nearest edge value (a boolean volume: False). Each box is
    one fancy index into a sliding-window view of the volume padded by a
    box's length (its rows copied whole: 3-7x faster than indexing every
    voxel), origins far outside clamped to where every offset is still
    beyond the volume, which changes no value; the volume itself where
    every box lies inside it.
    """
    vol = np.asarray(volume)
    org = np.asarray(origin, dtype=np.int64)
    lo = np.array([int(a[0]) for a in axes], dtype=np.int64)
    hi = np.array([int(a[-1]) for a in axes], dtype=np.int64)
    for a, first, last in zip(axes, lo, hi, strict=True):
        if not np.array_equal(a, np.arange(first, last + 1)):
            raise ValueError("box offsets must be consecutive integers")
    size = np.array(vol.shape, dtype=np.int64)
    box = tuple(int(k) for k in hi - lo + 1)
    if len(org) and np.all(org + lo >= 0) and np.all(org + hi < size):
        # every box inside the volume (the usual case in a crop around the
        # surface): no padded copy of the volume
        start = org + lo
        view = np.lib.stride_tricks.sliding_window_view(vol, box)
        return view[start[:, 0], start[:, 1], start[:, 2]]
    pad = hi - lo + 1
    if vol.dtype == bool:
        padded = np.pad(vol, [(int(k), int(k)) for k in pad], constant_values=False)
    else:
        padded = np.pad(vol, [(int(k), int(k)) for k in pad], mode="edge")
    start = np.clip(org, -hi - 1, size - lo) + lo + pad  # (N, 3), inside padded
    view = np.lib.stride_tricks.sliding_window_view(padded, box)
    return view[start[:, 0], start[:, 1], start[:, 2]]


@dataclass(frozen=True, eq=False)
class SearchWindows:
    """One frame's search windows around a set of centres, transformed once.

    Built by :func:`search_windows`; :meth:`match` finds the patches of any
    earlier frame in them (the previous frame's, the first frame's: the
    pipeline matches both against the same windows, so the frame's
    transforms and box sums are taken once).

    Attributes
    ----------
    frame : ndarray, shape (X, Y, Z)
        The (smoothed) frame, with no texture outside its valid region.
    affine : ndarray, shape (4, 4)
        Voxel to world (mm) of ``frame``.
    origin : ndarray of int64, shape (N, 3)
        The voxel at each window's centre.
    half, room : ndarray of int64, shape (3,)
        Template half-width and search reach (voxels) along each axis (0 off
        the plane of a 2D image).
    centres : ndarray, shape (N, 3)
        Where each window is centred (mm): where its patch lies if nothing
        moved.
    reach : float
        The search half-width (mm) the windows were built for.
    """

    frame: FloatArray
    affine: FloatArray
    origin: IntArray
    half: IntArray
    room: IntArray
    spectrum: Any = field(repr=False)
    size: list[int] = field(repr=False)
    spread: FloatArray = field(repr=False)
    centres: FloatArray = field(repr=False)
    reach: float

    @property
    def _keep(self) -> list[int]:
        return [i for i in range(3) if self.half[i] > 0]

    def patches(
        self,
        previous: Any,
        previous_affine: Any,
        previous_nodes: Any,
        *,
        shift: Any = None,
    ) -> Patches:
        """The patches of an earlier (smoothed) frame, transformed for these windows.

        What :meth:`match` searches for; patches kept (the first frame's,
        matched against every later frame by the anchor) are transformed once
        and searched with :meth:`find`.

        Parameters
        ----------
        previous : array_like, shape (X, Y, Z)
            The earlier frame, smoothed as :attr:`frame` was.
        previous_affine : array_like, shape (4, 4)
            Its voxel to world (mm).
        previous_nodes : array_like, shape (N, 3)
            The nodes there (mm), one per window.
        shift : array_like, shape (N, 3), optional
            Patch centres relative to the nodes (mm).

        Returns
        -------
        Patches
        """
        return node_patches(
            previous,
            previous_affine,
            previous_nodes,
            steps=self.affine[:3, :3],
            half=self.half,
            room=self.room,
            shift=shift,
            windows=len(self.origin),
        )

    def match(
        self,
        previous: Any,
        previous_affine: Any,
        previous_nodes: Any,
        *,
        shift: Any = None,
        floor: float = 0.3,
        prior: float = MATCH_PRIOR,
    ) -> MatchedTargets:
        """Find each node's patch of an earlier (smoothed) frame in its window.

        Node ``n``'s patch is searched in window ``n``: :meth:`patches` then
        :meth:`find`, whose parameters these are.

        Returns
        -------
        MatchedTargets
        """
        found = self.patches(previous, previous_affine, previous_nodes, shift=shift)
        return self.find(found, floor=floor, prior=prior)

    def _less_prior(
        self, score: FloatArray, patches: Patches, prior: float
    ) -> FloatArray:
        """``score (N, *window)`` less ``prior * (d / reach)**2``, a new array.

        ``d`` (mm) from where each template's centre lies if nothing moved:
        the window's centre moved as the template's own centre is from its
        patch's (:attr:`Patches.rounding`). Up to a constant per window (no
        matter to its peak): ``|(g - e) A|^2 = g G g - 2 g G e + e G e``
        with ``G = A^T A``, the grid's term shared and the cross term a sum
        of one line per axis, subtracted in place.
        """
        keep = self._keep
        n = len(self.origin)
        expected = to_voxels(self.affine, self.centres + patches.rounding)
        expected = expected[:, keep] - self.origin[:, keep]
        steps = self.affine[:3, :3][:, keep]
        metric = steps.T @ steps * (prior / self.reach**2)  # (d, d)
        lines = [np.arange(-self.room[k], self.room[k] + 1.0) for k in keep]
        grid = np.stack(np.meshgrid(*lines, indexing="ij"), -1)  # (*window, d)
        out = score - np.einsum("...i,ij,...j", grid, metric, grid)
        slope = -2.0 * expected @ metric  # (N, d)
        for axis, line in enumerate(lines):
            shape = [n] + [1] * len(keep)
            shape[1 + axis] = len(line)
            out -= (slope[:, axis, None] * line).reshape(shape)
        return np.asarray(out)

    def find(
        self, patches: Patches, *, floor: float = 0.3, prior: float = MATCH_PRIOR
    ) -> MatchedTargets:
        """:meth:`match` for patches already transformed (:meth:`patches`).

        Parameters
        ----------
        patches : Patches
            From :meth:`patches` of windows of the same size and number
            (refused otherwise).
        floor : float, default 0.3
            Correlation below which a match does not pull.
        prior : float, default :data:`MATCH_PRIOR`
            The peak maximises the correlation less ``prior * (d / reach)**2``,
            ``d`` (mm) the displacement from where the window expects the
            patch (its centre) and ``reach`` the search half-width: ties
            along a ridge go to the least motion; 0 takes the plain maximum.

        Returns
        -------
        MatchedTargets
            ``scores`` are the correlations themselves (the prior left out).
            A peak on the window's border (along any searched axis) is
            not ``bounded`` and does not pull (weight 0).
        """
        if patches.size != tuple(self.size) or len(patches.norm) != len(self.origin):
            raise InputError(
                f"patches for {len(patches.norm)} windows of {patches.size} "
                f"voxels do not fit these {len(self.origin)} of {tuple(self.size)}"
            )
        keep = self._keep
        n = len(self.origin)
        n_valid = [2 * int(self.room[k]) + 1 for k in keep]
        num = np.asarray(
            _valid_inverse(self.spectrum * patches.spectrum, self.size, n_valid),
            dtype=np.float64,
        )
        raw = _ncc(num, patches.norm, self.spread.reshape(num.shape))
        prior = as_non_negative("prior", prior)
        score = self._less_prior(raw, patches, prior) if prior > 0 else raw
        flat = score.reshape(n, -1)
        best = np.argmax(flat, axis=1)
        peak = np.stack(np.unravel_index(best, score.shape[1:]), axis=1)  # (N, d)
        rows = np.arange(n)
        scores = raw.reshape(n, -1)[rows, best]  # the correlations themselves
        top = flat[rows, best]  # the peak the sub-voxel parabola is fitted to
        offset = np.zeros((n, 3))
        bounded = np.ones(n, dtype=bool)
        for axis, k in enumerate(keep):
            j = peak[:, axis]
            inner = (j > 0) & (j < score.shape[1 + axis] - 1)
            bounded &= inner
            lo, hi = peak.copy(), peak.copy()
            lo[:, axis] = np.clip(j - 1, 0, None)
            hi[:, axis] = np.clip(j + 1, None, score.shape[1 + axis] - 1)
            f0 = score[(rows, *lo.T)]
            f2 = score[(rows, *hi.T)]
            curve = f0 - 2 * top + f2
            sub = np.divide(0.5 * (f0 - f2), curve, out=np.zeros(n), where=curve < 0)
            sub = np.where(inner, np.clip(sub, -0.5, 0.5), 0.0)
            offset[:, k] = j - self.room[k] + sub
        # the template's centre found at voxel origin + offset
        found = (self.origin + offset) @ self.affine[:3, :3].T + self.affine[:3, 3]
        weights = np.clip((scores - floor) / (1.0 - floor), 0.0, 1.0)
        # a peak on the border: the patch may lie beyond the window, and on a
        # wall with little texture the correlation is a ridge along it, whose
        # highest point the border cuts (at 64^3, 10 frames a cycle, with the
        # anchor on, these pulls lost three unseen phantom variants, now kept)
        weights[~bounded] = 0.0
        return MatchedTargets(
            targets=found + patches.offset,
            scores=scores,
            weights=weights,
            bounded=bounded,
        )


def window_geometry(
    affine: Any, planar: bool, *, radius: float, search: float
) -> tuple[IntArray, IntArray]:
    """Template half-width and search reach (voxels) on a frame's grid.

    Parameters
    ----------
    affine : array_like, shape (4, 4)
        The frame's voxel to world (mm).
    planar : bool
        A 2D image (``Z = 1``): nothing along the third axis.
    radius, search : float
        Patch radius and search half-width (mm), as :func:`search_windows`.

    Returns
    -------
    half, room : ndarray of int64, shape (3,)
        What :attr:`SearchWindows.half` and :attr:`SearchWindows.room` hold:
        at least one voxel each, 0 off the plane of a 2D image.
    """
    r = as_positive("radius", radius)
    reach = as_positive("search", search)
    spacing = np.linalg.norm(np.asarray(affine, dtype=np.float64)[:3, :3], axis=0)
    half = np.maximum(voxels_spanning(r, spacing), 1)
    room = np.maximum(voxels_spanning(reach, spacing), 1)
    if planar:
        half[2] = room[2] = 0
    return half, room


def node_patches(
    previous: Any,
    previous_affine: Any,
    previous_nodes: Any,
    *,
    steps: Any,
    half: Any,
    room: Any,
    shift: Any = None,
    windows: int | None = None,
) -> Patches:
    """The patches of an earlier (smoothed) frame, transformed for search windows.

    What :meth:`SearchWindows.patches` returns for windows of this geometry,
    without the windows: the pipeline transforms the previous frame's
    patches while the next frame is still being read.

    Parameters
    ----------
    previous : array_like, shape (X, Y, Z)
        The earlier frame, smoothed as the windows' frame is.
    previous_affine : array_like, shape (4, 4)
        Its voxel to world (mm).
    previous_nodes : array_like, shape (N, 3)
        The nodes there (mm), one per window.
    steps : array_like, shape (3, 3)
        The windows' frame's voxel axes (mm), its affine's ``[:3, :3]``.
    half, room : array_like of int, shape (3,)
        Template half-width and search reach (voxels), as
        :func:`window_geometry` gives them.
    shift : array_like, shape (N, 3), optional
        Patch centres relative to the nodes (mm).
    windows : int, optional
        The number of windows the patches are for (checked against ``N``).

    Returns
    -------
    Patches
    """
    prev = np.asarray(previous, dtype=np.float64)
    a_prev = np.asarray(previous_affine, dtype=np.float64)
    nodes = np.asarray(previous_nodes, dtype=np.float64)
    n = len(nodes) if windows is None else windows
    if nodes.shape != (n, 3):
        raise InputError(
            f"nodes of shape {nodes.shape} must be one per window ({n}, 3)"
        )
    half = np.asarray(half, dtype=np.int64)
    room = np.asarray(room, dtype=np.int64)
    steps = np.asarray(steps, dtype=np.float64)
    centres = nodes if shift is None else nodes + np.asarray(shift, np.float64)
    axes_t = [np.arange(-h, h + 1) for h in half]
    if np.allclose(a_prev[:3, :3], steps):
        # the template on the earlier frame's own voxels, around the
        # voxel nearest each patch centre (no interpolation, as the windows)
        t_origin = np.rint(to_voxels(a_prev, centres)).astype(np.int64)
        templates = _voxel_box(prev, t_origin, axes_t)
        anchor = t_origin @ a_prev[:3, :3].T + a_prev[:3, 3]  # the template centre
    else:
        grid = np.stack(np.meshgrid(*axes_t, indexing="ij"), -1).reshape(-1, 3)
        templates = sample(prev, a_prev, centres[:, None, :] + grid @ steps.T)
        anchor = centres
    keep = [i for i in range(3) if half[i] > 0]
    t_shape = [2 * int(half[k]) + 1 for k in keep]
    size = [2 * int(half[k] + room[k]) + 1 for k in keep]
    spectrum, norm = _templates(
        templates.reshape(len(nodes), *t_shape), size, _FFT_DTYPE
    )
    # the node keeps its offset from its template's centre (a local translation)
    return Patches(spectrum, norm, nodes - anchor, tuple(size), anchor - centres)


def search_windows(
    current: Any,
    current_affine: Any,
    centres: Any,
    *,
    radius: float = 4.0,
    search: float = 6.0,
    valid: Any = None,
) -> SearchWindows:
    """The search windows of a (smoothed) frame around world points.

    Parameters
    ----------
    current : array_like, shape (X, Y, Z)
        The frame, already smoothed (``Z = 1`` for 2D images).
    current_affine : array_like, shape (4, 4)
        Voxel to world (mm).
    centres : array_like, shape (N, 3)
        Where each window is centred (mm): the patches' centres in the frame
        before.
    radius : float, default 4.0
        Patch radius (mm).
    search : float, default 6.0
        Half-width (mm) of the displacements searched.
    valid : array_like of bool, shape (X, Y, Z), optional
        Where the frame holds data; outside, the local mean (no texture).
    """
    cur = np.asarray(current, dtype=np.float64)
    if cur.ndim != 3:
        raise InputError("frames must be 3D (X, Y, Z); 2D images are (X, Y, 1)")
    a_cur = np.asarray(current_affine, dtype=np.float64)
    half, room = window_geometry(a_cur, cur.shape[2] == 1, radius=radius, search=search)
    # windows on the frame's own voxels around the nearest voxel of each
    # centre: plain indexing, no interpolation; beyond the frame, its edge
    origin = np.rint(to_voxels(a_cur, np.asarray(centres, np.float64))).astype(np.int64)
    frame = cur if valid is None else _filled(cur, valid, half)
    axes_s = [np.arange(-h - m, h + m + 1) for h, m in zip(half, room, strict=True)]
    keep = [i for i in range(3) if half[i] > 0]
    # gathered from the frame in the transforms' precision (half the bytes
    # of float64 windows; the same values as converting them after)
    centred = _voxel_box(frame.astype(_FFT_DTYPE), origin, axes_s).reshape(
        len(origin), *[len(axes_s[k]) for k in keep]
    )
    # transforms of the windows' own length: padding to a "fast" length (21
    # to 24) cost 2.5x more than pocketfft's radix-7 pass saves
    size = list(centred.shape[1:])
    axes = tuple(range(1, centred.ndim))
    mean = centred.reshape(len(centred), -1).mean(1, dtype=np.float64)
    centred -= mean.astype(_FFT_DTYPE).reshape(-1, *[1] * len(axes))
    spectrum = scipy.fft.rfftn(centred, size, axes=axes)
    return SearchWindows(
        frame=frame,
        affine=a_cur,
        origin=origin,
        half=half,
        room=room,
        spectrum=spectrum,
        size=size,
        spread=_window_spread(
            *_frame_box_sums(frame, origin, half, room),
            int(np.prod(2 * half + 1)),
            mean,
        ),
        centres=np.asarray(centres, np.float64),
        reach=float(search),
    )


def block_match(
    previous: Any,
    previous_affine: Any,
    previous_nodes: Any,
    current: Any,
    current_affine: Any,
    *,
    radius: float = 4.0,
    search: float = 6.0,
    sigma: float = 1.0,
    shift: Any = None,
    valid: Any = None,
    floor: float = 0.3,
    around: Any = None,
    prior: float = MATCH_PRIOR,
) -> MatchedTargets:
    """Match each node's patch of the previous frame in a search window of the current.

    Normalised cross-correlation (by FFT, every node at once, as
    ``skimage.feature.match_template`` computes it node by node) of a
    patch of ``radius`` mm around each node (or around ``node + shift``)
    over displacements up to ``search`` mm, on the current frame's voxel
    grid, with a parabolic sub-voxel peak; ``prior`` (default
    :data:`MATCH_PRIOR`) breaks near-ties toward the least motion, as
    :meth:`SearchWindows.find` says. Block matching captures motion
    larger than a patch between frames (the mitral annulus moves 3-5 mm a
    frame in early diastole at 30 frames a second), where a gradient
    method (:func:`appearance_map`) only refines. ``around`` (N, 3) centres
    the search elsewhere than the template's nodes (a first-frame template
    searched around the latest nodes: the anchor against drift).
    ``sigma`` smooths both frames first (voxels; 0: taken as given, as in
    :func:`appearance_map`). :func:`search_windows` and
    :meth:`SearchWindows.match` do the same in two steps, to match several
    frames' patches in one frame's windows.

    Returns
    -------
    MatchedTargets
    """
    s = as_non_negative("sigma", sigma)
    prev_s, cur_s, _ = frame_pair(previous, current, s)
    nodes = np.asarray(previous_nodes, dtype=np.float64)
    centres = nodes if shift is None else nodes + np.asarray(shift, dtype=np.float64)
    seek = nodes if around is None else np.asarray(around, dtype=np.float64)
    windows = search_windows(
        cur_s,
        current_affine,
        centres + (seek - nodes),
        radius=radius,
        search=search,
        valid=valid,
    )
    return windows.match(
        prev_s, previous_affine, nodes, shift=shift, floor=floor, prior=prior
    )
