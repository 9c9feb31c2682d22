"""Scores of tracked contours and surfaces against reference (manual) ones.

How a tracked outline is compared with one a person traced on the same frame,
by the figures of the cardiac segmentation studies (the CAMUS challenge's for
echo, ACDC's for cine MR): the Dice overlap of the two regions, the area (or
volume) error, the mean distance between the two boundaries and their
Hausdorff distance (largest). All in world mm.

Contours (:func:`score_contour`) are compared in the contour's plane and
need no image:
The regions are rasterised on a grid of their own, fine enough that the Dice
is within about 1e-3 of the exact overlap (:data:`RASTER_CELLS` cells across
the larger extent), the areas are the polygons' own (shoelace), the distances
are from points every :data:`DISTANCE_STEP` of the outline's length to the
other outline's segments (exact point-to-segment distances).

Surfaces (:func:`score_surface`), and contours given a mask of their image
(:func:`score_contour_on_mask`), are compared with the reference mask on its own
voxel grid, as those studies compare two masks: the surface's region is its
voxels (centres inside), the distances are between the two regions' boundary
voxels (those with a face-neighbour outside), each to the nearest of the other
(Euclidean distance transform in mm), the average symmetric surface distance
and the Hausdorff distance of MedPy's ``assd`` and ``hd``; the volumes are the
surface's own (divergence theorem) and the mask's voxel count.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from typing import Any, Protocol

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError
from modalmotion.imaging.contour import outline_crosses

__all__ = [
    "DISTANCE_STEP",
    "RASTER_CELLS",
    "ContourScore",
    "SurfaceScore",
    "TracedFrame",
    "TracedMask",
    "TracedOutline",
    "fractional_change",
    "plane_of",
    "score_contour",
    "score_contour_on_mask",
    "score_surface",
    "score_track",
    "score_track_on_masks",
]

RASTER_CELLS = 2000
"""Cells of the scoring grid across the two outlines' larger extent."""

DISTANCE_STEP = 1.0 / 2000
"""Spacing of the points sampled along an outline, as a fraction of the larger
extent (0.05 mm on a 100 mm outline)."""

MAX_COORDINATE_MM = 1e6
"""Largest coordinate (mm) of an outline: no image reaches a kilometre."""

PLANE_TOLERANCE_MM = 1.0
"""Farthest a reference point ``(x, y, z)`` may lie off the tracked contour's
plane (mm)."""


@dataclass(frozen=True)
class ContourScore:
    """A tracked outline against a reference outline of the same frame.

    Attributes
    ----------
    dice : float
        ``2 |A & R| / (|A| + |R|)`` of the two regions, in [0, 1].
    area_mm2, reference_area_mm2 : float
        The enclosed areas (mm^2).
    area_error_percent : float
        ``100 (area / reference_area - 1)``.
    mean_distance_mm : float
        Mean distance between the outlines, both ways (mm): the mean over the
        tracked outline's length of the distance to the reference outline and
        the mean the other way, averaged.
    hausdorff_mm : float
        The largest distance from a point of either outline to the other (mm).
    """

    dice: float
    area_mm2: float
    reference_area_mm2: float
    area_error_percent: float
    mean_distance_mm: float
    hausdorff_mm: float

    def as_dict(self) -> dict[str, float]:
        """The figures as plain floats (for JSON)."""
        return _floats(self)


def _floats(score: Any) -> dict[str, float]:
    return {k: float(v) for k, v in asdict(score).items()}


def _points(name: str, points: Any) -> FloatArray:
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] not in (2, 3) or len(p) < 3:
        raise InputError(
            f"{name} of shape {p.shape} must be (K, 2) or (K, 3) points in mm, K >= 3"
        )
    if not np.all(np.isfinite(p)):
        raise InputError(f"{name} has NaN or infinite coordinates")
    if np.abs(p).max() > MAX_COORDINATE_MM:
        raise InputError(
            f"{name} has coordinates up to {np.abs(p).max():.3g} mm, beyond "
            f"{MAX_COORDINATE_MM:g} mm (a kilometre); give them in world mm"
        )
    return p


def plane_of(points: Any) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The plane of an outline: its centroid, two in-plane unit axes and the normal.

    Parameters
    ----------
    points : array_like, shape (K, 2) or (K, 3)
        World mm; ``(x, y)`` points lie in the plane ``z = 0``.

    Returns
    -------
    centre : ndarray, shape (3,)
    axes : ndarray, shape (2, 3)
        Orthonormal, spanning the plane.
    normal : ndarray, shape (3,)
        Unit, pointing to the side of +z (else +y, else +x).
    """
    p = _points("outline", points)
    if p.shape[1] == 2:
        p = np.column_stack((p, np.zeros(len(p))))
    centre = p.mean(axis=0)
    _, sv, vt = np.linalg.svd(p - centre, full_matrices=False)
    if sv[1] <= 1e-9 * max(sv[0], 1e-300):
        raise InputError("the outline's points lie on a line; it encloses no area")
    normal = vt[2]
    for k in (2, 1, 0):
        if abs(normal[k]) > 1e-9:
            normal = normal * np.sign(normal[k])
            break
    # in-plane axes fixed by the world frame (the first world axis projected)
    ref = np.eye(3)[int(np.argmin(np.abs(normal)))]
    e1 = ref - (ref @ normal) * normal
    e1 /= np.linalg.norm(e1)
    return centre, np.stack((e1, np.cross(normal, e1))), normal


def _in_plane(
    name: str, points: FloatArray, frame: tuple[FloatArray, FloatArray, FloatArray]
) -> FloatArray:
    """Points ``(K, 2|3)`` as plane coordinates ``(K, 2)`` (mm)."""
    centre, axes, normal = frame
    if points.shape[1] == 2:  # (x, y): the plane's point with that x and y
        if abs(normal[2]) < 0.1:
            raise InputError(
                f"{name} is given as (x, y) but the contour's plane (normal "
                f"{np.round(normal, 3).tolist()}) is nearly parallel to world z; "
                "give its points as (x, y, z) mm"
            )
        xy = points - centre[:2]
        z = centre[2] - (xy @ normal[:2]) / normal[2]
        points = np.column_stack((points, z))
    off = np.abs((points - centre) @ normal)
    if off.max() > PLANE_TOLERANCE_MM:
        raise InputError(
            f"{name} lies up to {off.max():.3g} mm off the tracked contour's plane "
            f"(at most {PLANE_TOLERANCE_MM:g}); give the outline of the same image"
        )
    return np.asarray((points - centre) @ axes.T)


def _area(p: FloatArray) -> float:
    x, y = p[:, 0], p[:, 1]
    return float(0.5 * abs(x @ np.roll(y, -1) - y @ np.roll(x, -1)))


def _sample(p: FloatArray, step: float) -> tuple[FloatArray, FloatArray]:
    """Points every ``step`` or closer along a closed polyline, in order.

    Each edge is cut into equal pieces (its vertices among the points); the
    lengths ``(S,)`` are each point's piece, from it to the next point.
    """
    q = np.roll(p, -1, axis=0)
    length = np.linalg.norm(q - p, axis=1)
    n = np.maximum(np.ceil(length / step).astype(np.int64), 1)
    edge = np.repeat(np.arange(len(p)), n)
    frac = (np.arange(int(n.sum())) - np.repeat(np.cumsum(n) - n, n)) / n[edge]
    return np.asarray(p[edge] + frac[:, None] * (q - p)[edge]), length[edge] / n[edge]


def _mean_along(d: FloatArray, pieces: FloatArray) -> float:
    """The mean over the outline's length of ``d`` sampled by :func:`_sample`.

    Trapezoids between consecutive points: the same mean however the
    outline is cut (a plain mean of the samples weighs each edge by its
    rounded count of pieces, which moves with the step).
    """
    return float(np.sum(pieces * 0.5 * (d + np.roll(d, -1))) / np.sum(pieces))


def _to_polyline(points: FloatArray, p: FloatArray, *, chunk: int = 4096) -> FloatArray:
    """Distances (mm) of ``points (S, 2)`` to the closed polyline ``p (K, 2)``."""
    a = p
    d = np.roll(p, -1, axis=0) - p
    dd = np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
    out = np.empty(len(points))
    for s in range(0, len(points), chunk):
        x = points[s : s + chunk, None, :] - a[None]  # (S, K, 2)
        t = np.clip(np.einsum("skj,kj->sk", x, d) / dd, 0.0, 1.0)
        r = x - t[..., None] * d[None]
        out[s : s + chunk] = np.sqrt(np.einsum("skj,skj->sk", r, r).min(axis=1))
    return out


def _raster(p: FloatArray, lo: FloatArray, h: float, shape: tuple[int, int]) -> Any:
    """Cells ``(i, j)`` (centres ``lo + (i + 0.5, j + 0.5) h``) inside a polygon.

    Even-odd rule by crossings along each column of cells: every edge that
    crosses the column's centre line toggles the cells beyond the crossing.
    """
    q = np.roll(p, -1, axis=0)
    x0, x1 = (p[:, 0] - lo[0]) / h - 0.5, (q[:, 0] - lo[0]) / h - 0.5
    y0, y1 = (p[:, 1] - lo[1]) / h - 0.5, (q[:, 1] - lo[1]) / h - 0.5
    first = np.ceil(np.minimum(x0, x1)).astype(np.int64)
    last = np.ceil(np.maximum(x0, x1)).astype(np.int64)  # half-open [first, last)
    n = np.maximum(last - first, 0)
    edge = np.repeat(np.arange(len(p)), n)
    i = first[edge] + np.arange(int(n.sum())) - np.repeat(np.cumsum(n) - n, n)
    t = (i - x0[edge]) / (x1 - x0)[edge]
    y = y0[edge] + t * (y1 - y0)[edge]
    j = np.clip(np.ceil(y), 0, shape[1]).astype(np.int64)
    toggles = np.zeros((shape[0], shape[1] + 1), dtype=np.int32)
    np.add.at(toggles, (np.clip(i, 0, shape[0] - 1), j), 1)
    return np.cumsum(toggles, axis=1)[:, : shape[1]] % 2 == 1


def _overlap(a: FloatArray, b: FloatArray) -> float:
    """Dice of two polygons (plane mm) on a grid of their own."""
    lo = np.minimum(a.min(axis=0), b.min(axis=0))
    hi = np.maximum(a.max(axis=0), b.max(axis=0))
    h = float((hi - lo).max()) / RASTER_CELLS
    nx, ny = (int(v) for v in np.ceil((hi - lo) / h) + 1)
    ma, mb = _raster(a, lo, h, (nx, ny)), _raster(b, lo, h, (nx, ny))
    total = int(ma.sum()) + int(mb.sum())
    return 1.0 if total == 0 else float(2.0 * np.logical_and(ma, mb).sum() / total)


def score_contour(contour: Any, reference: Any) -> ContourScore:
    """Score a tracked outline against a reference outline of the same frame.

    Parameters
    ----------
    contour : array_like, shape (K, 3) or (K, 2)
        The tracked outline's nodes in order, world mm (a tracked contour's
        nodes, the valve line its closing side); it fixes the plane.
    reference : array_like, shape (M, 3) or (M, 2)
        The reference outline's vertices in order, world mm, closing itself:
        ``(x, y, z)`` within :data:`PLANE_TOLERANCE_MM` of the plane, or
        ``(x, y)`` (the plane's point with that world ``x`` and ``y``).

    Returns
    -------
    ContourScore

    Raises
    ------
    InputError
        Points of another shape, not finite, on a line, or off the plane.

    Examples
    --------
    Two concentric squares of sides 20 and 18 mm:

    >>> import numpy as np
    >>> big = np.array([[0, 0], [20, 0], [20, 20], [0, 20]], float)
    >>> s = score_contour(big, big[:, :2] * 0.9 + 1.0)
    >>> round(s.dice, 3), round(s.area_error_percent, 1), round(s.hausdorff_mm, 3)
    (0.895, 23.5, 1.414)
    """
    tracked = _points("the tracked contour", contour)
    ref = _points("the reference contour", reference)
    frame = plane_of(tracked)
    a = _in_plane("the tracked contour", tracked, frame)
    b = _in_plane("the reference contour", ref, frame)
    if outline_crosses(b):  # its area and overlap would mean nothing
        raise InputError(
            "the reference outline crosses itself (a figure of eight, or its points "
            "out of order); give it in order round the region"
        )
    area_a, area_b = _area(a), _area(b)
    if area_b <= 0.0 or area_a <= 0.0:
        raise InputError("an outline encloses no area (its points lie on a line)")
    extent = float(
        (np.maximum(a.max(0), b.max(0)) - np.minimum(a.min(0), b.min(0))).max()
    )
    step = extent * DISTANCE_STEP
    (sa, la), (sb, lb) = _sample(a, step), _sample(b, step)
    da, db = _to_polyline(sa, b), _to_polyline(sb, a)
    return ContourScore(
        dice=_overlap(a, b),
        area_mm2=area_a,
        reference_area_mm2=area_b,
        area_error_percent=100.0 * (area_a / area_b - 1.0),
        mean_distance_mm=0.5 * (_mean_along(da, la) + _mean_along(db, lb)),
        hausdorff_mm=max(float(da.max()), float(db.max())),
    )


def fractional_change(end_diastole: float, end_systole: float) -> float:
    """``100 (1 - ES / ED)`` (%): fractional area change or ejection fraction."""
    if not end_diastole > 0:
        raise InputError(f"end-diastolic size {end_diastole!r} must be > 0")
    return 100.0 * (1.0 - end_systole / end_diastole)


@dataclass(frozen=True)
class SurfaceScore:
    """A tracked closed surface against a reference mask of the same frame.

    Attributes
    ----------
    dice : float
        Of the surface's voxels and the mask's, in [0, 1].
    volume_ml, reference_volume_ml : float
        The surface's enclosed volume and the mask's (ml).
    volume_error_percent : float
        ``100 (volume / reference_volume - 1)``.
    mean_distance_mm : float
        Average symmetric surface distance between the two regions' boundary
        voxels (mm): the mean over both boundaries' voxels of the distance to
        the other boundary.
    hausdorff_mm : float
        The largest such distance (mm).
    """

    dice: float
    volume_ml: float
    reference_volume_ml: float
    volume_error_percent: float
    mean_distance_mm: float
    hausdorff_mm: float

    def as_dict(self) -> dict[str, float]:
        """The figures as plain floats (for JSON)."""
        return _floats(self)


def _boundary(region: Any) -> Any:
    """Voxels of a region with a face-neighbour outside it (or on the grid's edge).

    :func:`~modalmotion.imaging.edges.mask_boundary`'s, for 2D arrays too (a
    2D image's mask with its axis of one voxel left out).
    """
    from scipy import ndimage

    inner = ndimage.binary_erosion(region, border_value=0)
    return region & ~inner


def _mask_distances(
    region: Any, reference: Any, spacing: FloatArray
) -> tuple[float, float, float]:
    """Dice, average symmetric surface and Hausdorff distances (mm) of two masks.

    Axes of one voxel (a 2D image's ``Z = 1``) are left out, so that a 2D
    region's boundary is its outline.
    """
    from scipy import ndimage

    keep = [k for k, n in enumerate(region.shape) if n > 1]
    a = region.reshape([region.shape[k] for k in keep])
    b = reference.reshape(a.shape)
    step = spacing[keep]
    ba, bb = _boundary(a), _boundary(b)
    to_b = ndimage.distance_transform_edt(~bb, sampling=step)[ba]
    to_a = ndimage.distance_transform_edt(~ba, sampling=step)[bb]
    dice = float(2.0 * np.logical_and(a, b).sum() / (int(a.sum()) + int(b.sum())))
    return (
        dice,
        0.5 * (float(to_b.mean()) + float(to_a.mean())),
        max(float(to_b.max()), float(to_a.max())),
    )


def _check_mask(reference: Any, affine: Any) -> tuple[Any, FloatArray]:
    from modalmotion.core._validate import check_fits_in_memory

    ref = np.asarray(reference, dtype=bool)
    a = np.asarray(affine, dtype=np.float64)
    if ref.ndim != 3 or a.shape != (4, 4):
        raise InputError(
            f"reference mask of shape {ref.shape} must be (X, Y, Z), its affine 4x4"
        )
    if not ref.any():
        raise InputError("the reference mask is empty; give the frame's traced region")
    # the distance transform's feature indices and distances, the masks'
    check_fits_in_memory(
        ref.size * (8 * ref.ndim + 8 + 4),
        f"scoring on a {ref.shape} mask",
        "crop the masks round the region",
    )
    return ref, a


def score_contour_on_mask(contour: Any, reference: Any, affine: Any) -> ContourScore:
    """Score a tracked outline against a reference mask of a 2D image.

    What the echo data sets give (CAMUS: the cavity's mask at ED and ES):
    compared on the mask's pixels as two masks are (see the module notes),
    the outline's area its polygon's, the mask's its pixel count.

    Parameters
    ----------
    contour : array_like, shape (K, 3) or (K, 2)
        The tracked outline's nodes in order, world mm, in the image's plane.
    reference : array_like of bool, shape (X, Y, 1) or (X, Y)
        The traced region's pixels.
    affine : array_like, shape (4, 4)
        The mask's voxel to world (mm).

    Returns
    -------
    ContourScore

    Raises
    ------
    InputError
        An empty mask, a volume, an outline off the image's plane or
        enclosing no pixel centre.
    """
    from modalmotion.imaging.contour import polygon_mask

    r = np.asarray(reference, dtype=bool)
    ref, a = _check_mask(r[:, :, None] if r.ndim == 2 else r, affine)
    if ref.shape[2] != 1:
        raise InputError(
            f"reference mask of shape {ref.shape} is a volume; a contour is scored "
            "against a 2D image's mask (X, Y, 1)"
        )
    tracked = _points("the tracked contour", contour)
    try:
        region = polygon_mask(tracked, ref.shape, a)
    except InputError:
        raise InputError(
            "the tracked contour encloses no pixel of the reference mask's grid (or "
            "lies off its plane); is the mask of the same image (world mm)?"
        ) from None
    pixel_mm2 = float(np.linalg.norm(np.cross(a[:3, 0], a[:3, 1])))
    area = _area(_in_plane("the tracked contour", tracked, plane_of(tracked)))
    reference_area = float(ref.sum()) * pixel_mm2
    dice, mean, most = _mask_distances(region, ref, np.linalg.norm(a[:3, :3], axis=0))
    return ContourScore(
        dice=dice,
        area_mm2=area,
        reference_area_mm2=reference_area,
        area_error_percent=100.0 * (area / reference_area - 1.0),
        mean_distance_mm=mean,
        hausdorff_mm=most,
    )


def score_surface(triangles: Any, reference: Any, affine: Any) -> SurfaceScore:
    """Score a tracked closed surface against a reference mask.

    Parameters
    ----------
    triangles : array_like, shape (F, 3, 3)
        The surface's triangles, world mm, closing it (every edge shared by
        two; a lattice surface's :meth:`closed_triangles`).
    reference : array_like of bool, shape (X, Y, Z)
        The reference region's voxels.
    affine : array_like, shape (4, 4)
        The mask's voxel to world (mm).

    Returns
    -------
    SurfaceScore

    Raises
    ------
    InputError
        An empty reference, a surface enclosing no voxel of its grid.
    """
    from modalmotion.imaging.raster import triangles_mask
    from modalmotion.imaging.surface import enclosed_volume

    ref, a = _check_mask(reference, affine)
    t = np.asarray(triangles, dtype=np.float64)
    region = triangles_mask(t, ref.shape, a)
    if not region.any():
        raise InputError(
            "the tracked surface encloses no voxel of the reference's grid; is the "
            "mask of the same image (world mm)?"
        )
    voxel_ml = abs(float(np.linalg.det(a[:3, :3]))) / 1000.0
    volume_ml = enclosed_volume(t) / 1000.0
    reference_ml = float(ref.sum()) * voxel_ml
    dice, mean, most = _mask_distances(region, ref, np.linalg.norm(a[:3, :3], axis=0))
    return SurfaceScore(
        dice=dice,
        volume_ml=volume_ml,
        reference_volume_ml=reference_ml,
        volume_error_percent=100.0 * (volume_ml / reference_ml - 1.0),
        mean_distance_mm=mean,
        hausdorff_mm=most,
    )


class TracedFrame(Protocol):
    """What every reference traced on one frame of a sequence has (duck-typed)."""

    @property
    def frame(self) -> int:
        """The sequence's frame (0-based)."""

    @property
    def phase(self) -> str | None:
        """``"ED"``, ``"ES"``, another label or None."""

    @property
    def beat(self) -> int | None:
        """The beat of the frame, where given."""


class TracedOutline(TracedFrame, Protocol):
    """A reference outline traced on one frame: a :class:`TracedFrame` with points."""

    @property
    def points(self) -> Any:
        """Vertices ``(K, 2)`` or ``(K, 3)`` in order, world mm."""


class TracedMask(TracedFrame, Protocol):
    """A reference mask traced on one frame: a :class:`TracedFrame` read on demand."""

    def load(self) -> tuple[Any, Any]:
        """The region ``(X, Y, Z)`` (bool) and its affine ``(4, 4)`` (mm)."""


def score_track(
    nodes: Any, references: Sequence[TracedOutline], *, first_frame: int = 0
) -> dict[str, Any]:
    """Each traced frame's scores and each beat's fractional area change.

    Parameters
    ----------
    nodes : array_like, shape (T, N, 3)
        The tracked contour's nodes at each tracked frame, world mm (frame
        ``first_frame + t`` of the sequence at ``t``).
    references : sequence of TracedOutline
        The traced outlines (sequence frames): anything with ``frame``,
        ``points`` (``(K, 2)`` or ``(K, 3)`` mm), ``phase`` and ``beat``,
        such as :class:`modalmotion.io.references.ReferenceContour`.
    first_frame : int, keyword-only
        The sequence's frame of ``nodes[0]``.

    Returns
    -------
    dict
        ``frames``: one dict per traced frame (its ``frame``, ``phase``,
        ``beat`` and :class:`~modalmotion.imaging.scoring.ContourScore`'s
        figures); ``beats``: for each beat with an ``ED`` and an ``ES``, the
        fractional area change (%) tracked and traced; ``min_dice``,
        ``max_abs_area_error_percent``, ``mean_distance_mm`` over the frames,
        ``max_fac_difference_points`` over the beats (None without beats);
        ``warnings``: a line for each reference outline apart from
        everywhere the contour went (not overlapping it, its centre outside
        the contour's bounding box over all frames: in pixels, about another
        origin?) and for an ED and ES that pair into no beat.
    """
    x = np.asarray(nodes, dtype=np.float64)
    ordered = sorted(references, key=lambda r: r.frame)
    scores = [
        score_contour(x[_index(ref.frame, first_frame, len(x))], ref.points)
        for ref in ordered
    ]
    rows = [
        {"frame": ref.frame, "phase": ref.phase, "beat": ref.beat} | s.as_dict()
        for ref, s in zip(ordered, scores, strict=True)
    ]
    result = _summed(rows, "area", "fac")
    far = [
        _far_off(x, ref.points, ref.frame, s.dice)
        for ref, s in zip(ordered, scores, strict=True)
    ]
    result["warnings"] = [w for w in far if w] + result["warnings"]
    return result


def _far_off(
    nodes: FloatArray, points: Any, frame: int, dice: float, *, what: str = "outline"
) -> str | None:
    """A warning when a reference lies apart from everywhere tracked.

    Apart: it does not overlap the contour (surface) of its frame, and its
    centroid lies outside the track's bounding box over all frames (mm). A
    lost track has been where the heart was, at its start at least; a
    reference outside all of it is in other units (pixels), about another
    origin or of another structure, and its Dice of 0 says nothing of the
    track. ``points``: the outline's vertices, or the mask's centroid.
    """
    p = np.asarray(points, dtype=np.float64)
    x = nodes.reshape(-1, 3)[:, : p.shape[1]]
    lo, hi = x.min(axis=0), x.max(axis=0)
    c = p.mean(axis=0)
    gap = float(np.linalg.norm(np.maximum(0.0, np.maximum(lo - c, c - hi))))
    if dice > 0.0 or gap == 0.0:
        return None
    why = (
        "are its points in pixels, about another origin, or of another structure? "
        "give them in world mm, where the image's affine puts the pixels"
        if what == "outline"
        else "is its affine another image's, or is it of another structure? give "
        "the mask of this image, with its affine"
    )
    return (
        f"the reference {what} of frame {frame} does not overlap the track, and "
        f"its centre lies {gap:.3g} mm outside everywhere the track went: {why}"
    )


def score_track_on_masks(
    shape_at: Callable[[int], Any],
    frames: int,
    references: Sequence[TracedMask],
    *,
    first_frame: int = 0,
    planar: bool = False,
) -> dict[str, Any]:
    """Each traced frame's scores and each beat's change, against masks.

    Parameters
    ----------
    shape_at : callable
        ``shape_at(t)`` at tracked frame ``t``: the tracked surface's closed
        triangles ``(F, 3, 3)`` (mm), or with ``planar`` the contour's nodes
        ``(N, 3)`` (mm).
    frames : int
        Tracked frames (the sequence's ``first_frame`` to ``first_frame +
        frames - 1``).
    references : sequence of TracedMask
        The traced masks (sequence frames), each read when scored (its
        ``load()``: the region and its affine), such as
        :class:`modalmotion.io.references.ReferenceMask`.
    first_frame : int, keyword-only
        The sequence's frame of the track's first.
    planar : bool, keyword-only
        A 2D clip's contour against its image's masks (areas, the fractional
        area change), else a surface (volumes, the ejection fraction).

    Returns
    -------
    dict
        As :func:`score_track` (its ``warnings`` for a mask apart from
        everywhere the track went: its affine another image's?); for a
        surface with volumes (ml) and ``ef`` for ``fac``.
    """
    rows = []
    far: list[str] = []
    box: FloatArray | None = None  # the track's bounding box over all frames
    for ref in sorted(references, key=lambda r: r.frame):
        t = _index(ref.frame, first_frame, frames)
        mask, affine = ref.load()
        scorer = score_contour_on_mask if planar else score_surface
        s = scorer(shape_at(t), mask, affine)
        rows.append(
            {"frame": ref.frame, "phase": ref.phase, "beat": ref.beat} | s.as_dict()
        )
        if s.dice == 0.0:  # apart from everywhere the track went?
            if box is None:  # its corners, a frame at a time (a mesh may be large)
                ends = [_corners(shape_at(k)) for k in range(frames)]
                box = np.stack((np.min(ends, axis=0)[0], np.max(ends, axis=0)[1]))
            centre = _mask_centre(mask, affine)
            w = _far_off(box, centre[None], ref.frame, 0.0, what="mask")
            far += [w] if w else []
    result = _summed(rows, "area", "fac") if planar else _summed(rows, "volume", "ef")
    result["warnings"] = far + result["warnings"]
    return result


def _corners(points: Any) -> FloatArray:
    """The least and largest coordinates ``(2, 3)`` of points ``(..., 3)`` (mm)."""
    x = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return np.stack((x.min(axis=0), x.max(axis=0)))


def _mask_centre(mask: Any, affine: Any) -> FloatArray:
    """The centroid (mm) of a mask's region ``(X, Y, Z)`` (values above 0.5)."""
    import scipy.ndimage as ndi

    region = np.asarray(mask)
    region = region.reshape((*region.shape[:2], -1)) > 0.5
    ijk = np.asarray(ndi.center_of_mass(region), dtype=np.float64)  # no index list
    a = np.asarray(affine, dtype=np.float64)
    return np.asarray(a[:3, :3] @ ijk + a[:3, 3])


def _index(frame: int, first: int, n: int) -> int:
    t = frame - first
    if not 0 <= t < n:
        raise InputError(
            f"reference frame {frame} was not tracked (the track holds frames "
            f"{first} to {first + n - 1}); track the whole sequence or trace a "
            "tracked frame"
        )
    return t


def _summed(rows: list[dict[str, Any]], size: str, change: str) -> dict[str, Any]:
    """The rows with each beat's change and the figures over them."""
    if not rows:
        raise InputError("no traced frame to score against; give one or more")
    unit = "mm2" if size == "area" else "ml"
    beats = []
    for beat, ed, es in _beats(rows):
        tracked = fractional_change(ed[f"{size}_{unit}"], es[f"{size}_{unit}"])
        traced = fractional_change(
            ed[f"reference_{size}_{unit}"], es[f"reference_{size}_{unit}"]
        )
        beats.append(
            {
                "beat": beat,
                "ed_frame": ed["frame"],
                "es_frame": es["frame"],
                f"{change}_percent": tracked,
                f"reference_{change}_percent": traced,
                "difference_points": tracked - traced,
            }
        )
    warnings = []
    if {"ED", "ES"} <= {str(r["phase"]).upper() for r in rows} and not beats:
        what = "fractional area change" if size == "area" else "ejection fraction"
        warnings.append(
            f"the ED and ES frames pair into no beat, so no {what}: give each beat's "
            "ED and ES the same 'beat' (or no 'beat' at all, each ES then paired "
            "with the ED before it)"
        )
    return {
        "frames": rows,
        "beats": beats,
        "warnings": warnings,
        "min_dice": min(r["dice"] for r in rows),
        f"max_abs_{size}_error_percent": max(
            abs(r[f"{size}_error_percent"]) for r in rows
        ),
        "mean_distance_mm": float(np.mean([r["mean_distance_mm"] for r in rows])),
        f"max_{change}_difference_points": (
            max(abs(b["difference_points"]) for b in beats) if beats else None
        ),
    }


def _beats(
    rows: list[dict[str, Any]],
) -> list[tuple[Any, dict[str, Any], dict[str, Any]]]:
    """ED / ES pairs: by ``beat`` where given, else each ES after the ED before it."""
    phased = [r for r in rows if str(r["phase"]).upper() in ("ED", "ES")]
    pairs = []
    if phased and all(r["beat"] is not None for r in phased):
        for beat in sorted({r["beat"] for r in phased}):
            ed = [r for r in phased if r["beat"] == beat and r["phase"].upper() == "ED"]
            es = [r for r in phased if r["beat"] == beat and r["phase"].upper() == "ES"]
            if len(ed) == 1 and len(es) == 1:
                pairs.append((beat, ed[0], es[0]))
        return pairs
    last_ed = None
    for r in phased:  # in frame order
        if r["phase"].upper() == "ED":
            last_ed = r
        elif last_ed is not None:
            pairs.append((len(pairs) + 1, last_ed, r))
            last_ed = None
    return pairs
