r"""The base term: a carried valve plane held where the myocardium ends.

A ventricle's mask is cut at its valve plane, and the blood goes on past it
into the atrium: no edge marks the base, so the surface's cap there is
carried by the model (``support`` 0:
:func:`~modalmotion.imaging.surface.sphere_from_mask` with ``valve_plane``).
The edges of the walls pull along their normals alone, and a wall of
revolution can slide along itself at no cost: in systole, when the
ventricle narrows to the atrium's width, the nodes next to the cap slide up
the atrium's wall, which has the edge's polarity too, and the base is lost
(worst node several voxels off, nothing flagged).

What marks the base in the image is the wall outside it: the ventricle's
myocardium, a thick band around the blood, ends at the annulus, and the
atrium's wall above is thin (or it is the atrioventricular groove's fat, the
aortic root). The base term learns, on the first frame, the mean intensity
of a band just outside the annulus (:data:`BASE_OFFSETS` mm out from the
ring of supported nodes next to the carried cap, away from the long axis:
the cap's mean normal) as a profile along that axis, ``f_0(h)`` for ``h``
from :data:`BASE_BELOW` mm below the ring to :data:`BASE_ABOVE` mm above it
(toward the cap: below the ring the band soon runs into the cavity, which
widens there, and the profile would follow the ventricle's shape rather
than the wall's end). At each later frame it samples the same band around
the previous frame's ring, :data:`BASE_SEARCH` mm further each way, and
finds the shift ``\Delta`` that best matches the first frame's profile
(normalised cross correlation, the sub-step peak of a parabola): the
annulus moved by ``\Delta`` along the axis. Each ring node gets a target
``y_n + \Delta a`` (``y_n`` its previous position, ``a`` the axis) with the
weight ``a a^T``: the axial position alone, the same ``F(x) = b - A x``
form as the other forces. Matched against the first frame, not the
previous one, so that errors do not add up from frame to frame.

It says nothing where it cannot see: a profile without contrast on the
first frame (no wall end near the annulus) gives no term, and neither does
a frame whose best match correlates less than :data:`BASE_FLOOR` or peaks
at the search's border.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray, IntArray
from modalmotion.imaging._sampling import _at_voxels, to_voxels
from modalmotion.imaging.surface import LatticePatch

__all__ = [
    "BASE_FLOOR",
    "COARSE_AXIS",
    "AxialTargets",
    "BaseProfile",
    "annulus_ring",
    "axial_sampling",
    "axial_spacing",
    "base_shift",
    "carried_axis",
    "learn_base",
]

BASE_FLOOR = 0.5
"""Least correlation of a frame's profile with the first frame's for a term."""

BASE_OFFSETS = (1.5, 2.5, 3.5, 4.5)
"""Distances (mm) out from the annulus where the band is sampled: in the wall."""

BASE_BELOW = 2.0
"""How far (mm) below the annulus ring the first frame's profile starts."""

BASE_ABOVE = 12.0
"""How far (mm) above the annulus ring (toward the cap) the profile ends.

Measured on the phantoms: a profile 10 mm either side lost three bases
that the defaults held (its lower half in the cavity of a ventricle that
widens below its base, a ramp that matched at a wrong shift with a
correlation of 0.99); from 2 below to 12 above it held them.
"""

BASE_SEARCH = 12.0
"""Largest motion (mm) of the annulus along the axis from one frame to the next.

On the phantoms at 10 frames a cycle the base moves up to 8 mm between
frames (filling and breathing together); an 8 mm search lost one.
"""

BASE_STEP = 0.5
"""Spacing (mm) of the profile's samples along the axis."""

MIN_CONTRAST = 3.0
"""Least spread of the first frame's profile, in standard errors of its samples."""


def annulus_ring(shape: Any) -> IntArray | None:
    """The supported nodes next to the carried ones, on a surface's lattice.

    Grid neighbours (along either lattice axis; around the second, which
    closes on itself, but on a plane patch) of a node with ``support`` 0.
    ``None`` when the shape has no carried nodes, is not a 2D lattice (a
    contour) or has no such neighbour.
    """
    support = getattr(shape, "support", None)
    grid = getattr(shape, "grid", None)
    if support is None or grid is None or len(grid) != 2:
        return None
    carried = (np.asarray(support) <= 0).reshape(grid)
    if not carried.any() or carried.all():
        return None
    near = np.zeros_like(carried)
    near[:-1] |= carried[1:]
    near[1:] |= carried[:-1]
    if isinstance(shape, LatticePatch):  # a plane: its second axis does not close
        near[:, :-1] |= carried[:, 1:]
        near[:, 1:] |= carried[:, :-1]
    else:
        near |= np.roll(carried, 1, axis=1) | np.roll(carried, -1, axis=1)
    ring = np.nonzero((near & ~carried).ravel())[0]
    return ring if len(ring) >= 3 else None


def carried_axis(shape: Any) -> FloatArray | None:
    """The long axis toward a surface's carried cap: its nodes' mean normal, unit.

    ``None`` without carried nodes or where their normals cancel out.
    """
    if annulus_ring(shape) is None:
        return None
    support = np.asarray(shape.support)
    normals = np.asarray(shape.normals(), dtype=np.float64)
    axis = normals[support <= 0].mean(axis=0)
    size = float(np.linalg.norm(axis))
    return None if size < 1e-6 else axis / size


def axial_spacing(axis: Any, affine: Any) -> float:
    """How far apart (mm) a grid's voxels lie along a direction, at the finest.

    Parameters
    ----------
    axis : array_like, shape (3,)
        A unit direction in world mm.
    affine : array_like, shape (4, 4)
        The grid's voxel-to-world matrix.

    Returns
    -------
    float
        ``1 / max_i |(R^-1 axis)_i|``: the distance along ``axis`` between
        the planes of the voxel index that changes fastest along it (a stack
        of 8 mm slices across the axis: 8; the axis at 45 degrees to 1.5 mm
        pixels: 2.1).

    Examples
    --------
    >>> round(axial_spacing([0, 0, 1], np.diag([1.5, 1.5, 8.0, 1.0])), 6)
    8.0
    """
    a = np.asarray(affine, dtype=np.float64)[:3, :3]
    rate = np.abs(np.linalg.solve(a, np.asarray(axis, dtype=np.float64)))
    return float(1.0 / rate.max())


COARSE_AXIS = 2.0
"""Ratio to the finest voxel side from which the long axis counts as coarse.

A valve plane carried across voxels twice as long as the finest side or
more (a cine MR short-axis stack: 8-10 mm slices, 1.2-1.5 mm pixels) is
resolved to about a voxel along the axis: the base term's shifts on 8 mm
slices come in steps of about a slice (:func:`base_shift`).
"""


def axial_sampling(shape: Any, affine: Any) -> tuple[float, bool] | None:
    """How finely a grid samples the long axis toward a shape's carried cap.

    Parameters
    ----------
    shape : LatticeSurface or LatticeContour
        The start shape (a carried valve plane's nodes have ``support`` 0).
    affine : array_like, shape (4, 4)
        The grid's voxel-to-world matrix.

    Returns
    -------
    (float, bool) or None
        The voxels' spacing (mm) along the axis (:func:`axial_spacing` of
        :func:`carried_axis`), and whether it is :data:`COARSE_AXIS` times the
        finest voxel side or more, so that the base is placed to about that;
        ``None`` without a carried cap.
    """
    axis = carried_axis(shape)
    if axis is None:
        return None
    along = axial_spacing(axis, affine)
    finest = float(np.linalg.norm(np.asarray(affine)[:3, :3], axis=0).min())
    return along, bool(along >= COARSE_AXIS * finest)


@dataclass(frozen=True)
class BaseProfile:
    """The first frame's band profile along the long axis (:func:`learn_base`).

    Attributes
    ----------
    ring : ndarray of int, shape (R,)
        The annulus nodes (:func:`annulus_ring`).
    axis : ndarray, shape (3,)
        The long axis, unit, toward the carried cap (its mean normal).
    profile : ndarray, shape (H,)
        Mean intensity of the band at heights ``BASE_STEP`` mm apart, from
        ``BASE_BELOW`` mm below each ring node to ``BASE_ABOVE`` mm above.
    """

    ring: IntArray
    axis: FloatArray
    profile: FloatArray


def _heights(extra: float = 0.0) -> FloatArray:
    """The profile's heights (mm), ``extra`` mm further each way."""
    lo = round((BASE_BELOW + extra) / BASE_STEP)
    hi = round((BASE_ABOVE + extra) / BASE_STEP)
    return BASE_STEP * np.arange(-lo, hi + 1, dtype=np.float64)


def _band(
    image: Any,
    affine: FloatArray,
    nodes: FloatArray,
    ring: IntArray,
    axis: FloatArray,
    heights: FloatArray,
    valid: Any = None,
) -> tuple[FloatArray, FloatArray]:
    """Mean and standard error ``(H,)`` of the band at ``heights`` around the ring."""
    x = nodes[ring]
    rel = x - x.mean(axis=0)
    out = rel - np.outer(rel @ axis, axis)  # away from the axis, in its plane
    length = np.linalg.norm(out, axis=1, keepdims=True)
    out = out / np.maximum(length, 1e-12)
    offsets = np.asarray(BASE_OFFSETS)
    points = (
        x[None, :, None, :]
        + heights[:, None, None, None] * axis
        + offsets[None, None, :, None] * out[None, :, None, :]
    )
    vox = to_voxels(affine, points.reshape(-1, 3))
    values = _at_voxels(np.asarray(image), vox.T, output=np.float64)  # int16 too
    values = values.reshape(len(heights), -1)
    if valid is not None:
        v = np.asarray(valid, dtype=bool)
        at = np.clip(np.rint(vox).astype(np.int64), 0, np.array(v.shape) - 1)
        inside = v[at[:, 0], at[:, 1], at[:, 2]].reshape(values.shape)
        values = np.where(inside, values, np.nan)
    count = np.sum(np.isfinite(values), axis=1)
    total = np.nansum(values, axis=1)
    mean = np.where(count > 0, total / np.maximum(count, 1), np.nan)
    spread = np.sqrt(
        np.nansum((values - mean[:, None]) ** 2, axis=1) / np.maximum(count, 1)
    )
    error = spread / np.sqrt(np.maximum(count, 1))
    return mean, error


def learn_base(
    shape: Any, image: Any, affine: Any, *, valid: Any = None
) -> BaseProfile | None:
    """The first frame's band profile around ``shape``'s annulus.

    Parameters
    ----------
    shape : LatticeSurface
        The first frame's surface, with a carried cap (``support`` 0).
    image : ndarray, shape (X, Y, Z)
        The first frame.
    affine : ndarray, shape (4, 4)
        Its voxel-to-world matrix (mm).
    valid : ndarray of bool, shape (X, Y, Z), optional
        Where the image is defined (samples elsewhere are left out).

    Returns
    -------
    BaseProfile or None
        ``None`` where there is no annulus (:func:`annulus_ring`) or the
        profile shows no contrast (a spread under :data:`MIN_CONTRAST`
        standard errors of its samples: no wall end in reach).

    Notes
    -----
    Samples out of the image take the nearest voxel's value; ``valid``
    leaves samples out where the image is not defined.
    """
    ring = annulus_ring(shape)
    if ring is None:
        return None
    nodes = np.asarray(shape.nodes, dtype=np.float64)
    axis = carried_axis(shape)
    if axis is None:
        return None
    a = np.asarray(affine, dtype=np.float64)
    mean, error = _band(image, a, nodes, ring, axis, _heights(), valid)
    if not np.all(np.isfinite(mean)):
        return None
    if np.ptp(mean) < MIN_CONTRAST * float(np.median(error)):
        return None
    return BaseProfile(ring=ring, axis=axis, profile=mean)


def base_shift(
    base: BaseProfile,
    image: Any,
    affine: Any,
    nodes: Any,
    *,
    valid: Any = None,
) -> tuple[float, float] | None:
    """How far (mm, along the axis) the annulus moved since ``nodes``, and the match.

    The band around ``nodes``' ring sampled :data:`BASE_SEARCH` mm beyond
    the first frame's heights each way, matched against the first frame's
    profile at shifts within ``BASE_SEARCH`` (normalised cross correlation,
    the peak refined by a parabola). ``None`` where the best correlation is under
    :data:`BASE_FLOOR` or lies on the search's border.
    """
    x = np.asarray(nodes, dtype=np.float64)
    a = np.asarray(affine, dtype=np.float64)
    heights = _heights(BASE_SEARCH)
    here, _ = _band(image, a, x, base.ring, base.axis, heights, valid)
    if not np.all(np.isfinite(here)):
        return None
    n = len(base.profile)
    k = (len(here) - n) // 2
    ref = base.profile - base.profile.mean()
    ref = ref / max(float(np.linalg.norm(ref)), 1e-300)
    windows = np.lib.stride_tricks.sliding_window_view(here, n)  # (2k + 1, n)
    centred = windows - windows.mean(axis=1, keepdims=True)
    norms = np.linalg.norm(centred, axis=1)
    scores = (centred @ ref) / np.maximum(norms, 1e-300)
    i = int(np.argmax(scores))
    if scores[i] < BASE_FLOOR or i in (0, len(scores) - 1):
        return None
    left, mid, right = scores[i - 1], scores[i], scores[i + 1]
    curve = left - 2.0 * mid + right
    step = 0.5 * (left - right) / curve if curve < 0 else 0.0
    return float((i - k + step) * BASE_STEP), float(mid)


@dataclass(frozen=True, eq=False)
class AxialTargets:
    """Nodes pulled along one axis toward targets: ``A = a a^T``, ``b = A y``.

    A force term (``F(x) = b - A x``) that is the same at every point: the
    nodes ``pick`` of ``n`` are pulled, along ``axis`` alone, toward
    ``targets`` ``(len(pick), 3)`` mm; the others get nothing.
    """

    pick: IntArray
    targets: FloatArray
    axis: FloatArray
    n: int

    def linear_force(
        self, points: Any, normals: Any = None
    ) -> tuple[FloatArray, FloatArray]:
        """``A (N, 3, 3)`` and ``b (N, 3)``."""
        aa = np.outer(self.axis, self.axis)
        a = np.zeros((self.n, 3, 3))
        b = np.zeros((self.n, 3))
        a[self.pick] = aa
        b[self.pick] = self.targets @ aa.T
        return a, b


def base_term(
    base: BaseProfile, image: Any, affine: Any, nodes: Any, *, valid: Any = None
) -> tuple[AxialTargets | None, float | None]:
    """The base term at a frame, from the previous frame's ``nodes`` ``(N, 3)``.

    Returns the term (``None`` where :func:`base_shift` finds no match) and
    the shift (mm) it found.
    """
    x = np.asarray(nodes, dtype=np.float64)
    found = base_shift(base, image, affine, x, valid=valid)
    if found is None:
        return None, None
    shift, _ = found
    targets = x[base.ring] + shift * base.axis
    return AxialTargets(base.ring, targets, base.axis, len(x)), shift
