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
from modalmotion.core._validate import as_positive, check_fits_in_memory
from modalmotion.errors import InputError
from modalmotion.imaging.edges import _spacing
from modalmotion.imaging.surface import LatticePatch, plane_from_mask

__all__ = [
    "face_landmarks",
    "face_patch",
    "landmark_notes",
    "otsu_threshold",
    "skin_mask",
    "skin_surface",
]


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
    """The head as a filled mask (X, Y, Z) of an MR volume (Otsu unless given).

    Raises
    ------
    InputError
        A volume that is not 3D, not finite, constant (all background or all
        foreground: no head), whose head would fill the whole field of view
        (no background around it), or whose bright region is the background
        (it covers most of the volume's border: :data:`MAX_BORDER`).
    """
    if np.ndim(volume) != 3:
        raise InputError(f"volume of shape {np.shape(volume)} must be 3D")
    _check_memory(np.shape(volume), MASK_BYTES, "the head mask")
    img = np.asarray(volume, dtype=np.float32)
    if not np.all(np.isfinite(img)):
        raise InputError("the volume has values that are not finite (NaN or inf)")
    if float(img.min()) == float(img.max()):
        raise InputError(
            f"the volume is constant ({float(img.min()):g} everywhere): there is no "
            "head in it"
        )
    sigma = 1.0 / _spacing(affine)
    smooth = ndi.gaussian_filter(img, sigma)
    level = otsu_threshold(smooth) if threshold is None else float(threshold)
    mask = smooth > level
    labels, count = ndi.label(mask)
    if count == 0:
        raise InputError(f"no voxel is above the threshold {level:.4g}")
    sizes = np.bincount(labels.ravel())[1:]
    head = np.asarray(ndi.binary_fill_holes(labels == (int(np.argmax(sizes)) + 1)))
    fraction = float(head.mean())
    if fraction > 0.9:
        raise InputError(
            f"the head would fill {100 * fraction:.0f} % of the volume: no background "
            "around it (all foreground?); give a volume with air around the head"
        )
    if head.sum() < 1000:
        raise InputError(
            f"the largest bright region has {int(head.sum())} voxels: no head in this "
            "volume"
        )
    border = _border_fraction(head)
    if border > MAX_BORDER:
        raise InputError(
            f"the largest bright region covers {100 * border:.0f} % of the volume's "
            "border: the background is brighter than the head (an inverted or "
            "windowed image?); give a head with dark air around it"
        )
    return head


MASK_BYTES = 24
"""Bytes a voxel that :func:`skin_mask` holds at its peak, beyond the volume.

Measured with tracemalloc on the pydeface head (176 x 256 x 256): 21.0 (a
float32 copy, its smoothing, the labels, the masks); rounded up."""

SURFACE_BYTES = 32
"""Bytes a voxel that :func:`skin_surface` holds at its peak, beyond the volume
(measured as :data:`MASK_BYTES`: 28.8, the mask's, the smoothed level set and
the marching cubes)."""


def _check_memory(shape: Any, per_voxel: int, what: str) -> None:
    """Refuse a volume whose skin would not fit in memory, before any work."""
    voxels = int(np.prod([int(n) for n in shape], dtype=object))
    check_fits_in_memory(
        per_voxel * voxels,
        f"{what} of a {'x'.join(str(int(n)) for n in shape)} volume",
        "crop or resample the volume (1 mm voxels are enough for the skin)",
    )


MAX_BORDER = 0.5
"""Most of the volume's border voxels the head may cover.

A head leaves the field of view at the neck, and often at a cropped top or
face: the MR head shipped with pydeface covers 0.1 % of its border (1 % of
the neck's face). A larger share is the background itself, bright where the
head is dark (an inverted image covers 99.9 %): its "skin" would be the box.
"""


def _border_fraction(mask: Any) -> float:
    """The fraction of a 3D mask's border voxels (its six faces) that are set."""
    faces = [np.take(mask, i, axis=k) for k in range(3) for i in (0, -1)]
    return float(sum(int(f.sum()) for f in faces) / sum(f.size for f in faces))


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


def skin_surface(
    volume: Any, affine: Any, *, threshold: float | None = None, smoothing: float = 1.0
) -> tuple[Any, Any]:
    """The whole head's skin as a triangle mesh at the volume's native resolution.

    The volume is smoothed by a Gaussian of ``smoothing`` mm and its level
    set at Otsu's threshold extracted by marching cubes (scikit-image) with
    one voxel per step, kept to the skin by the filled head mask
    (:func:`skin_mask`: raised three voxels inside it, lowered three
    outside), then its largest connected piece: every vertex the resolution
    gives, and smooth where the skin is (a binary mask's own isosurface has
    voxel terraces). Faces are oriented outward; vertices are world mm.

    Returns
    -------
    points : ndarray, shape (N, 3)
    faces : ndarray of int64, shape (F, 3)
    """
    from skimage.measure import marching_cubes

    a = np.asarray(affine, dtype=np.float64)
    s = as_positive("smoothing", smoothing)
    if np.ndim(volume) == 3:  # else skin_mask refuses it
        _check_memory(np.shape(volume), SURFACE_BYTES, "the skin surface")
        extent = float((np.array(np.shape(volume)) * _spacing(a)).min())
        if s > 0.25 * extent:  # 3e8 mm hung in the Gaussian; inf overflowed
            raise InputError(
                f"smoothing={s:g} mm is over a quarter of the volume's smallest "
                f"extent ({extent:.0f} mm); give a few mm (1 is the default)"
            )
    img = np.asarray(volume, dtype=np.float32)
    head = skin_mask(img, a, threshold=threshold)
    sigma = s / _spacing(a)
    soft = ndi.gaussian_filter(img, sigma)
    level = otsu_threshold(soft) if threshold is None else float(threshold)
    # the smoothed intensity's own level set (sub-voxel, no terraces), kept to
    # the skin: deep inside the head it is raised, far outside lowered
    inner = ndi.binary_erosion(head, iterations=3)
    outer = ndi.binary_dilation(head, iterations=3)
    high, low = max(float(soft.max()), 2 * level), min(float(soft.min()), 0.0)
    soft[inner] = high
    soft[~outer] = low
    soft = np.pad(soft, 2, constant_values=low)
    verts, faces, _, _ = marching_cubes(soft, level)  # type: ignore[no-untyped-call]
    verts, faces = _largest_component(verts, faces.astype(np.int64))
    verts = verts - 2.0  # the padding
    points = verts @ a[:3, :3].T + a[:3, 3]
    f = faces.astype(np.int64)
    if np.linalg.det(a[:3, :3]) < 0:  # a mirrored affine turns the faces inside out
        f = f[:, ::-1]
    # marching cubes' faces face the lower values (outside): keep them outward
    tri = points[f]
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    if float(np.einsum("ij,ij->", normal, tri.mean(axis=1) - points.mean(axis=0))) < 0:
        f = f[:, ::-1]
    return points, np.ascontiguousarray(f)


def _largest_component(verts: Any, faces: Any) -> tuple[Any, Any]:
    """The largest edge-connected piece of a mesh, vertices renumbered."""
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    n = len(verts)
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]]])
    graph = sp.coo_array((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n))
    count, label = connected_components(graph, directed=False)
    if count == 1:
        return verts, faces
    keep = label == np.argmax(np.bincount(label))
    index = -np.ones(n, dtype=np.int64)
    index[keep] = np.arange(int(keep.sum()))
    f = index[faces]
    return verts[keep], f[(f >= 0).all(axis=1)]


def face_landmarks(points: Any) -> dict[str, int]:
    """Vertices of the nose tip, the chin and the left cheek of a head's skin.

    In RAS+ world mm (the face looks along +y): the nose tip is the most
    anterior vertex; the chin the most anterior one 45-100 mm below it
    within 15 mm of the midline (the nose's x); the cheek the most anterior
    one 30-50 mm to the left (+x) of the nose within 15 mm of its height.
    """
    x = np.asarray(points, dtype=np.float64)
    nose = int(np.argmax(x[:, 1]))
    nx, _, nz = x[nose]

    def front(mask: Any, fallback: int) -> int:
        idx = np.nonzero(mask)[0]
        return int(idx[np.argmax(x[idx, 1])]) if idx.size else fallback

    chin = front(
        (np.abs(x[:, 0] - nx) < 15) & (x[:, 2] < nz - 45) & (x[:, 2] > nz - 100), nose
    )
    cheek = front(
        (x[:, 0] > nx + 30) & (x[:, 0] < nx + 50) & (np.abs(x[:, 2] - nz) < 15), nose
    )
    return {"nose": nose, "chin": chin, "cheek": cheek}


NOSE_DEPTH_MM = 10.0
"""Least depth (mm) of a nose tip in front of the skin 30-50 mm to its sides.

Measured as the mean over both sides of the tip's lead on the most anterior
skin there, within 15 mm of its height: pydeface's head 21.5 mm (24.7 / 18.4),
turned 20 degrees 22.0, at 2 mm voxels 21.7; the same head defaced (the face
cut away) 6.1, cropped above the nose (its most anterior point on the
forehead) 5.9."""


def landmark_notes(points: Any, marks: dict[str, int]) -> list[str]:
    """One line for each of :func:`face_landmarks`' vertices that is not what it names.

    The nose tip is the most anterior vertex whatever the head is: where it
    stands less than :data:`NOSE_DEPTH_MM` in front of the skin beside it,
    no nose is there (a defaced head, a volume cropped above the nose, a
    face looking elsewhere) and the chin and cheek, placed from it, are
    named for the places they would have. A chin or cheek found nowhere in
    its box falls back on the nose; each is named.

    Parameters
    ----------
    points : array_like, shape (N, 3)
        The skin's vertices, RAS+ world mm.
    marks : dict of str to int
        :func:`face_landmarks`' vertices.

    Returns
    -------
    list of str
        Empty where each landmark is found as its name says.
    """
    x = np.asarray(points, dtype=np.float64)
    notes = []
    nose = marks["nose"]
    nx, ny, nz = x[nose]
    beside = []
    for side in (1.0, -1.0):
        off = side * (x[:, 0] - nx)
        near = (off > 30) & (off < 50) & (np.abs(x[:, 2] - nz) < 15)
        if near.any():
            beside.append(ny - float(x[near, 1].max()))
    depth = float(np.mean(beside)) if beside else 0.0
    at = ", ".join(f"{v:.0f}" for v in x[nose])
    if depth < NOSE_DEPTH_MM:
        notes.append(
            f"no nose found: the most anterior point ({at} mm) stands {depth:.0f} mm "
            f"in front of the skin 30-50 mm to its sides (a nose: over "
            f"{NOSE_DEPTH_MM:.0f}); a defaced or cropped head, or a face not "
            "toward +y (anterior)? The pushes are named for the places they "
            "would have"
        )
    notes.extend(
        f"no {name} found where it would lie from the nose (the volume may end "
        "before it): its push is at the nose"
        for name in ("chin", "cheek")
        if marks.get(name) == nose
    )
    return notes
