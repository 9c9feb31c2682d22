r"""The region term: where, along each node's normal, blood turns into tissue.

An edge map knows where the gradient peaks, not which side is blood:
speckle, trabeculae and the epicardium give edges as strong as the
endocardium's, and an open valve gives none. The region term learns, from
the first frame, the intensity of the inside (the mask) and of the wall just
outside it (a band ``band`` mm wide), as two Gaussians of the smoothed
image. At each node it samples the profile along the normal, ``s`` in
``[-reach, reach]`` mm, and finds the split that best explains it as inside
before and outside after:

.. math:: s^* = \arg\max_s \sum_{s_j < s} \ell(s_j) - \sum_{s_j \ge s} \ell(s_j),
          \qquad \ell = \log p_\mathrm{in} - \log p_\mathrm{out},

the node's target being ``x + s^* n`` with a point-to-plane weight
``n n^T``, the same ``F(x) = b - A x`` form as the other forces. The weight
is the split's evidence, ``tanh`` of its gain per sample, so a profile that
looks alike on both sides (dropout, the open valve, a sector border)
pushes little. The statistics are learned once and work for either
polarity (a dark blood pool in echo and black-blood MR, a bright one in
bright-blood MR and contrast CT).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import scipy.ndimage as ndi

from modalmotion._typing import FloatArray
from modalmotion.core._validate import as_positive
from modalmotion.errors import InputError
from modalmotion.imaging._sampling import sample_profiles

__all__ = ["POLARITY_SEPARATION", "RegionModel", "learn_region"]

POLARITY_SEPARATION = 0.5
"""Least :attr:`RegionModel.separation` for a learned edge polarity.

The real echo clip's hand-drawn start separates by 1.19, the echo phantoms'
by 5-10; below half a standard deviation the sides are not told apart.
"""


def _smooth(image: FloatArray, affine: FloatArray, sigma_mm: float) -> FloatArray:
    spacing = np.linalg.norm(affine[:3, :3], axis=0)
    sig = np.where(np.array(image.shape) > 1, sigma_mm / spacing, 0.0)
    return np.asarray(ndi.gaussian_filter(image, sig))


@dataclass(frozen=True)
class RegionModel:
    """Inside and outside intensity statistics learned from one frame.

    Attributes
    ----------
    inside, outside : (float, float)
        Mean and standard deviation of the smoothed image.
    sigma : float
        Smoothing (mm) used for the statistics and the profiles.
    reach : float
        Half-length (mm) of the profile searched along each normal.
    """

    inside: tuple[float, float]
    outside: tuple[float, float]
    sigma: float = 1.0
    reach: float = 5.0

    @property
    def separation(self) -> float:
        """``|mean_out - mean_in| / pooled std``: how well the two differ."""
        pooled = np.hypot(self.inside[1], self.outside[1]) / np.sqrt(2)
        return float(abs(self.outside[0] - self.inside[0]) / max(pooled, 1e-12))

    @property
    def polarity(self) -> Literal["any", "along", "against"]:
        """The edge polarity of this boundary, for outward normals.

        ``"along"`` where the inside is darker (the intensity gradient points
        out of the region: blood in echo, black-blood MR), ``"against"``
        where it is brighter (bright-blood MR, contrast CT), ``"any"`` where
        the two differ by less than :data:`POLARITY_SEPARATION` pooled
        standard deviations (no side to trust).
        """
        if self.separation < POLARITY_SEPARATION:
            return "any"
        return "along" if self.outside[0] > self.inside[0] else "against"

    def log_ratio(self, values: Any) -> FloatArray:
        """``log p_in - log p_out`` of smoothed intensities."""
        v = np.asarray(values, dtype=np.float64)
        (mi, si), (mo, so) = self.inside, self.outside
        return np.asarray(
            -0.5 * ((v - mi) / si) ** 2 + 0.5 * ((v - mo) / so) ** 2 - np.log(si / so)
        )

    def bind(self, image: Any, affine: Any, *, valid: Any = None) -> RegionForce:
        """The force of this model on one frame (smoothed once)."""
        img = np.asarray(image, dtype=np.float64)
        a = np.asarray(affine, dtype=np.float64)
        return RegionForce(
            model=self,
            image=_smooth(img, a, self.sigma),
            affine=a,
            valid=None if valid is None else np.asarray(valid, dtype=np.float64),
        )


@dataclass(frozen=True, eq=False)
class RegionForce:
    """A :class:`RegionModel` bound to one (smoothed) frame."""

    model: RegionModel
    image: FloatArray
    affine: FloatArray
    valid: FloatArray | None

    def targets(self, points: Any, normals: Any) -> tuple[FloatArray, FloatArray]:
        """Boundary offsets ``s* (N,)`` (mm, along the normal) and weights ``(N,)``."""
        x = np.asarray(points, dtype=np.float64)
        n = np.asarray(normals, dtype=np.float64)
        spacing = float(np.linalg.norm(self.affine[:3, :3], axis=0)[:2].min())
        step = 0.5 * spacing
        offsets = np.arange(-self.model.reach, self.model.reach + 1e-9, step)
        profiles = sample_profiles(self.image, self.affine, x, n, offsets)
        ell = self.model.log_ratio(profiles)
        if self.valid is not None:  # outside the data: no evidence either way
            inside = sample_profiles(self.valid, self.affine, x, n, offsets) > 0.99
            ell = ell * inside
        ell = np.clip(ell, -8.0, 8.0)
        # score of a split before sample j: inside-evidence before, outside after
        before = np.concatenate((np.zeros((len(x), 1)), np.cumsum(ell, axis=1)), 1)
        total = before[:, -1:]
        score = before - (total - before)  # (N, K + 1)
        best = np.argmax(score, axis=1)
        k = len(offsets)
        split = np.where(
            best == 0,
            offsets[0],
            np.where(
                best == k, offsets[-1], offsets[np.clip(best, 1, k - 1)] - step / 2
            ),
        )
        gain = (score[np.arange(len(x)), best] - np.abs(total[:, 0])) / k
        weight = np.tanh(np.maximum(gain, 0.0))
        return np.asarray(split), np.asarray(weight)

    def linear_force(
        self, points: Any, normals: Any = None
    ) -> tuple[FloatArray, FloatArray]:
        """Point-to-plane pull toward each node's split, ``F(x) = b - A x``."""
        if normals is None:
            raise InputError("the region force needs the shape's normals")
        x = np.asarray(points, dtype=np.float64)
        n = np.asarray(normals, dtype=np.float64)
        split, weight = self.targets(x, n)
        a = weight[:, None, None] * n[:, :, None] * n[:, None, :]
        target = x + split[:, None] * n
        b = np.einsum("nij,nj->ni", a, target)
        return np.asarray(a), np.asarray(b)


def learn_region(
    image: Any,
    affine: Any,
    nodes: Any,
    normals: Any,
    *,
    band: float = 4.0,
    sigma: float = 1.0,
    reach: float = 5.0,
    valid: Any = None,
) -> RegionModel:
    """Learn the inside / outside statistics from a frame and a shape fitted to it.

    Parameters
    ----------
    image : array_like, shape (X, Y, Z)
        The frame (``Z = 1`` for 2D images).
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    nodes, normals : array_like, shape (N, 3)
        The shape on that frame (mm) and its outward unit normals.
    band : float, default 4.0
        Depth (mm) of the bands sampled inside and outside, from ``sigma``
        (the blurred rim left out) to ``sigma + band``.
    sigma : float, default 1.0
        Smoothing (mm) before the statistics.
    reach : float, default 5.0
        Half-length (mm) of the profiles the force searches.
    valid : array_like of bool, optional
        Where the image holds data; other samples are left out.
    """
    img = np.asarray(image, dtype=np.float64)
    a = np.asarray(affine, dtype=np.float64)
    x = np.asarray(nodes, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    if x.shape != n.shape or x.ndim != 2 or x.shape[1] != 3:
        raise InputError(f"nodes {x.shape} and normals {n.shape} must both be (N, 3)")
    b = as_positive("band", band)
    sig = as_positive("sigma", sigma)
    smooth = _smooth(img, a, sig)
    depths = np.linspace(sig, sig + b, 6)

    def band_values(sign: float) -> FloatArray:
        values = sample_profiles(smooth, a, x, sign * n, depths).ravel()
        if valid is not None:
            v = np.asarray(valid, dtype=np.float64)
            inside = sample_profiles(v, a, x, sign * n, depths).ravel()
            values = values[inside > 0.99]
        return values

    inner, outer = band_values(-1.0), band_values(1.0)
    if inner.size < 10 or outer.size < 10:
        raise InputError(
            "too few samples inside the image to learn the region's intensity"
        )

    def stats(values: FloatArray) -> tuple[float, float]:
        lo, med, hi = np.percentile(values, [16, 50, 84])
        return float(med), float(max(0.5 * (hi - lo), 1e-6 * (1 + abs(med))))

    return RegionModel(
        inside=stats(inner),
        outside=stats(outer),
        sigma=sig,
        reach=as_positive("reach", reach),
    )
