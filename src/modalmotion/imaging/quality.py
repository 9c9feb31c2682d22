"""Tracking quality: a per-frame confidence that says when tracking is lost.

The distance to the nearest edge says "fine" on every frame of a lost
contour (speckle has edges everywhere), so the confidence looks at what a
lost contour breaks:

- **contrast**: the intensity just inside the shape against just outside
  (medians over bands 1-3 mm along the normals, over the robust spread of
  the frame), as a fraction of the typical one: the median over the frames
  kept so far, the first included (a first contour drawn a little off its
  boundary has a fraction of the contrast its fitted successors have, so
  against it alone a later frame never looks low); a contour that leaks
  into tissue or collapses into clutter loses it;
- **match**: the median normalised cross-correlation of the nodes' patches
  with the previous frame (:class:`~modalmotion.imaging.appearance.AppearanceMap`),
  as a fraction of the median over the frames before; a frame of noise, a
  cut or a jump loses it;
- **self-intersection**: a contour whose segments cross, or a surface with
  faces turned inside out against the reference over more than 0.5 % of
  its area; never reported as fine;
- **wall on the wrong side**: the fraction of the nodes (those the image
  supports) whose own inside is brighter than their outside where the
  frame's is darker (or the reverse), by more than :data:`WRONG_SIDE_MARGIN`
  of the spread; a contour that has slid onto the epicardium (myocardium
  inside, the dark surroundings outside) or past a wall into the next
  cavity turns part of its boundary round while the median contrast of the
  rest still looks fine. Flagged above :data:`WRONG_SIDE_FLOOR` and twice
  the typical fraction (the median over the frames kept, the first
  included: speckle turns some nodes round on every frame);
- **off the edges**: the 95th percentile of the supported nodes' distances
  to their nearest edge (:attr:`~modalmotion.imaging.fit.FitResult.far_distance`)
  over :data:`OFF_EDGES` times the first frame's and over
  :data:`OFF_EDGES_FLOOR` voxels (and :data:`OFF_EDGES_SHAPE` of the
  shape's RMS radius), where the first frame sat on its edges (its own
  within that floor). The mean says "fine" while a few nodes
  are lost (the mean of a whole surface), and in speckle every node has an
  edge near it; but where the other terms hold part of a surface inside a
  uniform wall (an apex receding faster than the block matching follows)
  its nodes lie voxels from any edge while the rest sit on theirs: on the
  phantom whose apex recedes 12 mm, tracked with all four terms, 1.1-1.7
  voxels in the frames it was lost (the truth 3.4-5.2 voxels away) against
  0.23-0.71 in every frame of five variants tracked well with the same
  terms (and no flag on any of the 11 with the defaults). A first frame
  off its edges says the edges do not hold the shape and nothing is judged:
  in 2D echo the edges of the learned polarity lie 3-23 pixels from a
  contour tracked well (12.7 at the real clip's first frame, drawn by hand;
  4.1 in the same clip with another grey map, whose frames then reach 3-4
  times that);
- **the base back and forth**: a carried valve plane's annulus that the
  base term (:mod:`~modalmotion.imaging.base`) moved one way by
  :data:`BASE_REVERSAL` mm or more at the frame before and back by as much
  at this one; its match has jumped between two positions the profile
  cannot tell apart (on a stack of 8 mm slices across the long axis the
  profile's side peak one slice away matches within 0.006 of the best);
- **size jump**: the area or volume changing from one frame to the next by
  more than ``jump`` (50 %) of the largest size seen so far (a heart imaged
  at 10 frames a cycle changes by up to about 25 % of its ED size between
  frames, at 30 frames a second by under 10 %).

``confidence = clip(min(contrast, match), 0, 1)``; a frame is flagged when
it is below ``threshold`` (0.5), self-intersects, has its wall on the wrong
side, leaves its edges, has its base moved back and forth or jumps.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.imaging._sampling import sample_profiles
from modalmotion.imaging.contour import polygon_crosses

__all__ = [
    "BASE_REVERSAL",
    "OFF_EDGES",
    "OFF_EDGES_FLOOR",
    "OFF_EDGES_SHAPE",
    "SPREAD_SAMPLES",
    "WRONG_SIDE_FLOOR",
    "WRONG_SIDE_MARGIN",
    "FrameQuality",
    "band_contrast",
    "band_measures",
    "base_reversal",
    "frame_quality",
    "self_intersects",
    "turned_area_fraction",
    "wrong_side_fraction",
]

WRONG_SIDE_MARGIN = 0.05
"""A node's contrast (of the spread) against the frame's sign that counts as turned."""

WRONG_SIDE_FLOOR = 0.2
"""Least fraction of turned nodes that flags a frame (with twice the typical).

On the real echo clip tracked with the echo preset the fraction is 0-0.12
(0.05 typical); on the echo phantom whose contour slides onto the
epicardium without a carried valve plane it rises from 0.06 to 0.33.
"""


BASE_REVERSAL = 5.0
"""Least motion (mm) of the annulus along the axis, one way and back, that flags.

A real annulus moves 12-17 mm over systole and turns at end-systole and
end-diastole, where it moves least: on the phantoms tracked at 10 frames a
cycle (81 carried-valve variants, slices up to 3.9 mm), the base term's
shifts reverse by at most 2.24 mm from one frame to the next; on a stack of
8 mm slices with an atrium, whose base term jumps between slices, by 7.2
mm (-7.5 then +7.2, then -8.0). At fewer frames a cycle a real reversal
grows (at 4 a cycle the whole excursion each way).
"""


def base_reversal(before: float | None, now: float | None) -> str | None:
    """The reason a frame is flagged for its base's motion back and forth, or ``None``.

    ``before`` and ``now``: the base term's shifts (mm along the long axis)
    at the previous frame and this one (``None`` where it found none).
    """
    if before is None or now is None or before * now >= 0:
        return None
    if min(abs(before), abs(now)) < BASE_REVERSAL:
        return None
    return (
        f"base moved back and forth: {before:+.1f} then {now:+.1f} mm along the "
        "long axis"
    )


OFF_EDGES = 3.0
"""Multiple of the first frame's 95th-percentile edge distance that flags a frame."""

OFF_EDGES_FLOOR = 1.0
"""Voxels below which no 95th-percentile edge distance flags a frame (and
within which the first frame's must lie for any frame to be judged).

A first frame fitted to its own edges holds them to 0.23-0.38 voxel on the
phantoms; later frames of good tracks reach 0.71 (1.9 times their first
frame's, on 1.5 x 1.5 x 3 mm voxels)."""

OFF_EDGES_SHAPE = 0.03
"""Fraction of the shape's RMS radius below which no 95th-percentile edge
distance flags a frame either (the larger of the two floors).

The model's few modes leave a good track a fraction of a millimetre from
its edges whatever the voxels: on the echo phantom at 0.3 mm pixels,
tracked within Dice 0.983 of the truth, 0.45-0.6 mm (1.5-2 pixels, 3-4
times the first frame's), which the voxel floor alone flagged at 22 frames
of 60; 3 % of its 31 mm radius is 0.9 mm. At 1.125 mm voxels or more the
voxel floor is the larger for a ventricle's 30 mm."""


@dataclass(frozen=True)
class FrameQuality:
    """The quality of one tracked frame.

    Attributes
    ----------
    confidence : float
        In [0, 1]; see the module notes.
    contrast : float
        Inside/outside contrast as a fraction of the typical one (the median
        over the frames kept before, the first included).
    match : float
        Patch correlation with the previous frame as a fraction of the
        typical one (1 for the first frame).
    ncc : float
        The raw median patch correlation with the previous frame.
    self_intersecting : bool
    wrong_side : float
        Fraction of the supported nodes whose inside/outside contrast is
        turned against the frame's typical sign (see the module notes).
    size_jump : float
        Change of area / volume since the previous frame, relative to the
        largest so far.
    flagged : bool
    reasons : tuple of str
    off_edges : float
        The frame's 95th-percentile edge distance as a multiple of the first
        frame's (1 for the first frame; see the module notes).
    """

    confidence: float
    contrast: float
    match: float
    ncc: float
    self_intersecting: bool
    size_jump: float
    flagged: bool
    reasons: tuple[str, ...]
    wrong_side: float = 0.0
    off_edges: float = 1.0

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready fields."""
        return {
            "confidence": round(self.confidence, 4),
            "contrast": round(self.contrast, 4),
            "match": round(self.match, 4),
            "ncc": round(self.ncc, 4),
            "self_intersecting": self.self_intersecting,
            "wrong_side": round(self.wrong_side, 4),
            "off_edges": round(self.off_edges, 4),
            "size_jump": round(self.size_jump, 4),
            "flagged": self.flagged,
            "reasons": list(self.reasons),
        }


SPREAD_SAMPLES = 65536
"""Voxels (at least) whose 5-95 percentile range is :func:`band_measures`' spread."""


def band_measures(
    image: Any, affine: Any, nodes: Any, normals: Any, *, valid: Any = None
) -> tuple[float, FloatArray]:
    """The inside/outside contrast of a shape, pooled and node by node.

    Parameters
    ----------
    image : array_like, shape (X, Y, Z)
        The frame.
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    nodes, normals : array_like, shape (N, 3)
        The shape (mm) and its outward unit normals.
    valid : array_like of bool, shape (X, Y, Z), optional
        Where the image holds data; samples elsewhere are left out.

    Returns
    -------
    contrast : float
        ``(outside - inside) / spread``: medians over bands 1-3 mm along the
        normals (every node's samples pooled), ``spread`` the 5-95 percentile
        range of the image (of its valid part; of every k-th voxel of it, at
        least :data:`SPREAD_SAMPLES`); 0 without samples.
    per_node : ndarray, shape (N,)
        Each node's ``(outside - inside) / spread`` (means over its three
        depths); NaN where a sample falls outside ``valid``.
    """
    img = np.asarray(image, dtype=np.float64)
    a = np.asarray(affine, dtype=np.float64)
    x = np.asarray(nodes, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    depths = np.array([1.0, 2.0, 3.0])
    outside = sample_profiles(img, a, x, n, depths)
    inside = sample_profiles(img, a, x, -n, depths)
    if valid is not None:
        v = np.asarray(valid, dtype=np.float64)
        out_ok = sample_profiles(v, a, x, n, depths) > 0.99
        in_ok = sample_profiles(v, a, x, -n, depths) > 0.99
        values = img[np.asarray(valid, dtype=bool)]
    else:
        out_ok = in_ok = np.ones(outside.shape, dtype=bool)
        values = img.ravel()
    if not out_ok.any() or not in_ok.any() or values.size == 0:
        return 0.0, np.full(len(x), np.nan)
    # the range from an even sample of the voxels (every k-th): the same
    # percentiles to a fraction of a percent of the range, at a 128^3 crop
    # 1.5 ms instead of 11 (most of a frame's judge)
    stride = max(1, values.size // SPREAD_SAMPLES)
    lo, hi = np.percentile(values[::stride], [5, 95])
    spread = float(hi - lo) if hi > lo else 1.0
    pooled = (np.median(outside[out_ok]) - np.median(inside[in_ok])) / spread
    whole = out_ok.all(axis=1) & in_ok.all(axis=1)
    per_node = np.where(
        whole, (outside.mean(axis=1) - inside.mean(axis=1)) / spread, np.nan
    )
    return float(pooled), np.asarray(per_node)


def band_contrast(
    image: Any, affine: Any, nodes: Any, normals: Any, *, valid: Any = None
) -> float:
    """``(outside - inside) / spread``: medians over bands 1-3 mm along the normals.

    ``spread`` is the 5-95 percentile range of the image (of its valid part);
    :func:`band_measures`'s first result.
    """
    return band_measures(image, affine, nodes, normals, valid=valid)[0]


def wrong_side_fraction(per_node: Any, sign: float) -> float:
    """Fraction of nodes whose contrast is turned against ``sign`` (see the notes).

    ``per_node`` from :func:`band_measures` (NaN nodes left out); ``sign``
    the frame's typical contrast sign (0: nothing is turned).
    """
    c = np.asarray(per_node, dtype=np.float64)
    c = c[np.isfinite(c)]
    if c.size == 0 or sign == 0:
        return 0.0
    return float(np.mean(np.sign(sign) * c < -WRONG_SIDE_MARGIN))


def self_intersects(
    shape: Any, reference: Any, *, fold_fraction: float = 0.005
) -> bool:
    """A contour whose segments cross, or a surface folded over itself.

    ``shape`` and ``reference`` are the same kind of
    :class:`~modalmotion.imaging.fit.DeformableShape`. A contour is tested
    exactly (any two non-adjacent segments crossing). For a surface the
    test is local and global: faces whose normal points against the mean
    normal of their three vertices (a fold), or against the reference's
    face after the rotation that best aligns the two
    (:func:`turned_area_fraction`: a region turned inside out as a whole),
    cover more than ``fold_fraction`` of its area (sliver faces at the
    poles of a closed lattice surface, of zero area in the reference, are
    left out; a large rotation is no fold).
    """
    if hasattr(shape, "segments"):  # a contour: project on its plane
        normal = np.asarray(shape.plane_normal, dtype=np.float64)
        e1 = np.cross(normal, [1.0, 0.0, 0.0])
        if np.linalg.norm(e1) < 1e-6:
            e1 = np.cross(normal, [0.0, 1.0, 0.0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(normal, e1)
        x = np.asarray(shape.nodes)
        return polygon_crosses(np.column_stack((x @ e1, x @ e2)))
    faces = np.asarray(shape.faces())
    face_normals = _face_normals(shape.nodes, faces)
    vertex_normals = np.asarray(shape.normals())[faces].sum(axis=1)
    size = np.linalg.norm(face_normals, axis=1)
    # faces of (nearly) zero area in the reference, at its poles, have no
    # orientation to lose (a pole held near a point jitters within a ring)
    before = _face_normals(reference.nodes, faces)
    size_before = np.linalg.norm(before, axis=1)
    solid = (size > 1e-3 * np.median(size)) & (
        size_before > 1e-3 * np.median(size_before)
    )
    folded = solid & (np.einsum("ij,ij->i", face_normals, vertex_normals) < 0)
    if size[folded].sum() > fold_fraction * size.sum():
        return True
    turned = _turned(shape.nodes, reference.nodes, face_normals, before, size_before)
    return turned > fold_fraction


def _face_normals(nodes: Any, faces: Any) -> FloatArray:
    """Each triangle's ``(b - a) x (c - a)`` (twice its area long), ``(F, 3)``."""
    v = np.asarray(nodes, dtype=np.float64)[faces]
    return np.asarray(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]))


def _turned(
    x: Any, x0: Any, after: FloatArray, before: FloatArray, size_before: FloatArray
) -> float:
    """:func:`turned_area_fraction` from both shapes' face normals."""
    from scipy.spatial.transform import Rotation

    x = np.asarray(x, dtype=np.float64)
    x0 = np.asarray(x0, dtype=np.float64)
    size = np.linalg.norm(after, axis=1)
    if size.sum() == 0:
        return 0.0
    rotation, _ = Rotation.align_vectors(x - x.mean(0), x0 - x0.mean(0))
    solid = size_before > 1e-3 * np.median(size_before)
    turned = solid & (np.einsum("ij,ij->i", rotation.apply(before), after) < 0)
    return float(size[turned].sum() / size.sum())


def turned_area_fraction(shape: Any, reference: Any) -> float:
    """Fraction of a surface's area whose faces turned against the reference's.

    After the rotation that best aligns the nodes about their centroids
    (Kabsch): a region turned inside out as a whole, such as a pole's rings
    passed through the axis, whose faces and vertex normals turn together
    (the local fold test of :func:`self_intersects` does not see it). The
    reference's faces of (nearly) zero area, at its poles, are left out.

    Parameters
    ----------
    shape, reference : LatticeSurface (or any surface with ``faces()``)
        The same lattice, ``nodes (N, 3)`` in mm.

    Returns
    -------
    float
        In [0, 1].
    """
    faces = np.asarray(reference.faces())
    x0 = np.asarray(reference.nodes, dtype=np.float64)
    x = np.asarray(shape.nodes, dtype=np.float64)
    if x.shape != x0.shape or len(x) < 3:
        return 0.0
    before = _face_normals(x0, faces)
    return _turned(
        x, x0, _face_normals(x, faces), before, np.linalg.norm(before, axis=1)
    )


def frame_quality(
    *,
    contrast: float,
    contrast_typical: float,
    ncc: float | None,
    ncc_history: Any,
    intersecting: bool,
    size: float,
    size_before: float | None,
    largest: float | None = None,
    wrong_side: float = 0.0,
    wrong_side_typical: float = 0.0,
    far: float | None = None,
    far_first: float | None = None,
    voxel: float = 1.0,
    radius: float = 0.0,
    threshold: float = 0.5,
    jump: float = 0.5,
) -> FrameQuality:
    """Combine the measures of one frame (see the module notes).

    ``wrong_side`` is the frame's :func:`wrong_side_fraction`,
    ``wrong_side_typical`` the median over the frames kept before (the
    first included). ``far`` and ``far_first`` are the 95th-percentile edge
    distances (mm) of this frame and of the first, ``voxel`` the voxel
    side (mm) of :data:`OFF_EDGES_FLOOR` and ``radius`` the shape's RMS
    radius (mm) of :data:`OFF_EDGES_SHAPE`; without them nothing is judged.
    """
    ratio_c = contrast / contrast_typical if abs(contrast_typical) > 1e-3 else 1.0
    history = np.asarray(ncc_history, dtype=np.float64)
    if ncc is None:
        ratio_m, raw = 1.0, 1.0
    else:
        raw = float(ncc)
        typical = float(np.median(history)) if history.size else raw
        ratio_m = raw / typical if typical > 1e-3 else 1.0
    confidence = float(np.clip(min(ratio_c, ratio_m), 0.0, 1.0))
    change = abs(size - size_before) / largest if size_before and largest else 0.0
    reasons = []
    if confidence < threshold:
        reasons.append(
            "low contrast inside/outside" if ratio_c <= ratio_m else "image mismatch"
        )
    if intersecting:
        reasons.append("self-intersecting")
    if wrong_side > max(WRONG_SIDE_FLOOR, 2.0 * wrong_side_typical):
        reasons.append(f"wall on the wrong side at {100 * wrong_side:.0f} % of it")
    off = 1.0
    if far is not None and far_first is not None and np.isfinite(far):
        off = far / far_first if far_first > 0 else 1.0
        floor = max(OFF_EDGES_FLOOR * voxel, OFF_EDGES_SHAPE * radius)
        on_edges = far_first <= floor  # else nothing to leave
        if on_edges and far > max(OFF_EDGES * far_first, floor):
            reasons.append(
                f"off the edges: 5 % of the nodes {far / voxel:.1f} voxels or more "
                f"from any (the first frame's {far_first / voxel:.1f})"
            )
    if change > jump:
        reasons.append(f"size jump {100 * change:.0f} %")
    return FrameQuality(
        confidence=confidence,
        contrast=float(ratio_c),
        match=float(ratio_m),
        ncc=raw,
        self_intersecting=intersecting,
        size_jump=float(change),
        flagged=bool(reasons),
        reasons=tuple(reasons),
        wrong_side=float(wrong_side),
        off_edges=float(off),
    )
