"""Closed lattice contours: the 2D counterpart of the lattice surfaces.

A 2D image (or one frame of a 2D+time sequence) is a volume of shape
``(X, Y, 1)`` with its 4x4 affine, so edges, forces and the modal fit are
those of the 3D pipeline. The deformable model is a closed chain of ``n``
nodes (``Lattice.chain(n, closed=True)``, report section 2: the closed chain
and its Born-von Karman modes) lying in the image plane, ordered
counter-clockwise seen from the plane's normal (the affine's third column),
so that the outward normal of segment ``(j, j + 1)`` is its direction
rotated by -90 degrees about that normal.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from modalmotion._typing import BoolArray, FloatArray, IntArray
from modalmotion.core import Lattice
from modalmotion.core._validate import as_count
from modalmotion.errors import InputError
from modalmotion.imaging._masks import (
    as_region,
    as_support,
    check_node_count,
    filled,
    largest_region,
)
from modalmotion.imaging._sampling import to_voxels
from modalmotion.imaging.surface import _cast

__all__ = [
    "MIN_MASK_PIXELS",
    "STEEPEST_XY_PLANE",
    "LatticeContour",
    "contour_from_mask",
    "contour_from_polygon",
    "in_plane",
    "polygon_crosses",
    "polygon_mask",
    "slice_mask",
]


@dataclass(frozen=True, eq=False)
class LatticeContour:
    """A closed contour whose nodes form a closed chain lattice.

    Attributes
    ----------
    nodes : ndarray, shape (N, 3)
        World positions (mm), counter-clockwise about ``plane_normal``.
    plane_normal : ndarray, shape (3,)
        Unit normal of the image plane (world axes).
    support : ndarray, shape (N,), or None
        Weight of the image forces at each node, in [0, 1] (None: 1
        everywhere). Nodes of weight 0 are carried by the model alone: the
        valve plane of a ventricle, closed by a straight line between the
        mitral hinge points (ASE), whose nodes follow the hinges (the
        springs' zero-rest-length displacements interpolate linearly between
        supported nodes) instead of leaking into the atrium when the valve
        opens.
    """

    nodes: FloatArray
    plane_normal: FloatArray
    support: FloatArray | None = None

    def __post_init__(self) -> None:
        """Check the shapes and make the nodes read-only."""
        if self.nodes.ndim != 2 or self.nodes.shape[1] != 3 or len(self.nodes) < 3:
            raise InputError(
                f"contour nodes of shape {self.nodes.shape} must be (N >= 3, 3)"
            )
        self.nodes.flags.writeable = False
        object.__setattr__(self, "support", as_support(self.support, len(self.nodes)))

    @property
    def lattice(self) -> Lattice:
        """``Lattice.chain(N, closed=True)``."""
        return Lattice.chain(len(self.nodes), closed=True)

    def with_nodes(self, nodes: Any) -> LatticeContour:
        """The same contour with other node positions ``(N, 3)`` mm."""
        return LatticeContour(
            nodes=np.asarray(nodes, dtype=np.float64),
            plane_normal=self.plane_normal,
            support=self.support,
        )

    def segments(self) -> IntArray:
        """Node pairs ``(N, 2)`` of the closed polygon."""
        n = len(self.nodes)
        return np.column_stack((np.arange(n), (np.arange(n) + 1) % n))

    def mode_values(self, modes: Any) -> FloatArray:
        """The chain's own mode vectors ``(N, p)`` (the nodes are its nodes)."""
        return np.asarray(modes.vectors)

    def normals(self) -> FloatArray:
        """Outward unit normals ``(N, 3)`` in the plane (from the two segments)."""
        x = self.nodes
        tangent = np.roll(x, -1, axis=0) - np.roll(x, 1, axis=0)
        out = np.cross(tangent, self.plane_normal)
        norm = np.linalg.norm(out, axis=1, keepdims=True)
        return np.asarray(np.divide(out, norm, out=np.zeros_like(out), where=norm > 0))

    def area(self) -> float:
        """Enclosed area (mm^2), by the shoelace formula in the plane."""
        x = self.nodes
        cross = np.cross(x, np.roll(x, -1, axis=0)) @ self.plane_normal
        return float(abs(cross.sum()) / 2.0)

    def length(self) -> float:
        """Perimeter (mm)."""
        return float(
            np.linalg.norm(np.roll(self.nodes, -1, axis=0) - self.nodes, axis=1).sum()
        )


def _plane_frame(affine: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """In-plane unit axes ``e1, e2`` and the unit normal of a 2D image's plane.

    Fixed by the world frame alone (the normal points to the side of +z,
    else +y, else +x; ``e1`` is the first world axis at 30 degrees or more from
    the normal, made orthogonal to it), so that a flipped or transposed copy of
    the same image gives the same contour nodes.
    """
    from modalmotion.imaging.surface import _world_reference

    normal = np.cross(affine[:3, 0], affine[:3, 1])
    normal /= np.linalg.norm(normal)
    for k in (2, 1, 0):
        if abs(normal[k]) > 1e-9:
            normal = normal * np.sign(normal[k])
            break
    e1 = _world_reference(normal)
    return e1, np.cross(normal, e1), normal


STEEPEST_XY_PLANE = 0.1
"""Least ``|n_z|`` of an image plane's unit normal for polygon points ``(x, y)``.

Two world coordinates place a point in a plane along world ``z``; a plane
nearly parallel to ``z`` (sagittal, coronal: ``|n_z|`` under 0.1, steeper than
84 degrees) leaves ``z`` undetermined, and its polygons need ``(x, y, z)``
or pixels."""


def in_plane(points: Any, affine: Any) -> FloatArray:
    """Polygon points ``(K, 2)`` or ``(K, 3)`` (world mm) in a 2D image's plane.

    ``(x, y, z)`` are projected onto the plane along its normal; ``(x, y)``
    become the plane's point with those world ``x`` and ``y`` (its ``z``
    solved from the plane's equation: the whole plane if the image is axial,
    as an echo clip's is). On an oblique plane (a cine MR long-axis slice)
    both are the points drawn, where dropping ``z`` and projecting ``(x, y,
    0)`` along the normal moved them by up to tens of mm.

    Parameters
    ----------
    points : array_like, shape (K, 2) or (K, 3)
        World mm.
    affine : array_like, shape (4, 4)
        Voxel to world (mm) of the 2D image; its first two columns span the
        plane, its translation lies in it.

    Returns
    -------
    ndarray, shape (K, 3)
        World mm, in the plane.

    Raises
    ------
    InputError
        Points or an affine of another shape; ``(x, y)`` points on a plane
        nearly parallel to world ``z`` (:data:`STEEPEST_XY_PLANE`).
    """
    a = np.asarray(affine, dtype=np.float64)
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] not in (2, 3) or a.shape != (4, 4):
        raise InputError(
            f"points of shape {pts.shape} must be (K, 2) or (K, 3) and the affine "
            f"of shape {a.shape} 4x4"
        )
    origin = a[:3, 3]
    normal = np.cross(a[:3, 0], a[:3, 1])
    length = float(np.linalg.norm(normal))
    if not np.all(np.isfinite(a)) or length < 1e-12:
        raise InputError(
            "the affine's first two columns do not span a plane (a zero, parallel "
            "or non-finite voxel axis); give the image's voxel-to-world affine"
        )
    normal /= length
    if pts.shape[1] == 2:
        if abs(normal[2]) < STEEPEST_XY_PLANE:
            raise InputError(
                f"the image plane (normal {np.round(normal, 3).tolist()}) is nearly "
                "parallel to world z, so points (x, y) do not place a point in it; "
                "give the polygon as (x, y, z) mm or in pixels"
            )
        out = np.column_stack((pts, np.zeros(len(pts))))
        k = 2
    else:
        out = pts - ((pts - origin) @ normal)[:, None] * normal
        k = int(np.argmax(np.abs(normal)))
    # the coordinate along the normal's largest component from the plane's
    # equation: exact on an axis-aligned plane (its z, for an axial image)
    rest = [i for i in range(3) if i != k]
    out[:, k] = origin[k] - ((out[:, rest] - origin[rest]) @ normal[rest]) / normal[k]
    return np.asarray(out)


def _resample(path: FloatArray, count: int, *, closed: bool) -> FloatArray:
    """``count`` points at equal arc length along a polyline (closed: a loop)."""
    pts = np.vstack((path, path[:1])) if closed else path
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    arc = np.concatenate(([0.0], np.cumsum(seg)))
    where = (
        np.linspace(0.0, arc[-1], count, endpoint=False)
        if closed
        else np.linspace(0.0, arc[-1], count)
    )
    return np.column_stack([np.interp(where, arc, pts[:, i]) for i in range(3)])


def polygon_crosses(points: Any) -> bool:
    """Whether a closed 2D polygon ``(N, 2)`` has two non-adjacent crossing edges.

    Edges that only touch, and repeated vertices (edges of zero length), do
    not count. ``O(N^2)``: for contours, not meshes.
    """
    p = np.asarray(points, dtype=np.float64)
    n = len(p)
    a, b = p, np.roll(p, -1, axis=0)
    d = b - a
    idx = np.arange(n)

    def straddles(i: Any, j: Any) -> Any:
        """Whether edge ``j``'s ends lie strictly on both sides of edge ``i``'s line."""
        rel_a = a[None, j] - a[i, None]  # a_j - a_i
        rel_b = b[None, j] - a[i, None]
        cross_a = d[i, None, 0] * rel_a[..., 1] - d[i, None, 1] * rel_a[..., 0]
        cross_b = d[i, None, 0] * rel_b[..., 1] - d[i, None, 1] * rel_b[..., 0]
        return cross_a * cross_b < 0

    # orientation tests for every pair of edges, in blocks of rows (memory
    # O(N x block): a polygon file may hold 100,000 points)
    block = max(1, 2**22 // max(n, 1))
    for start in range(0, n, block):
        i = idx[start : start + block]
        both = straddles(i, idx) & straddles(idx, i).T
        gap = np.abs(i[:, None] - idx[None, :])
        if np.any(both & ~((gap <= 1) | (gap == n - 1))):
            return True
    return False


CROSSING_POINTS = 2048
"""Most vertices of a start polygon tested for crossing itself (evenly spread;
a loop between two of them, a fraction of the outline, is left to the
resampling to :attr:`LatticeContour.nodes`)."""


def outline_crosses(points: Any) -> bool:
    """:func:`polygon_crosses` on at most :data:`CROSSING_POINTS` outline vertices.

    ``points (N, 2)``, a closed outline in its plane; the vertices tested are
    evenly spread along it (a hand-drawn outline has hundreds, a file up to
    100,000: the test is ``O(N^2)``).
    """
    p = np.asarray(points, dtype=np.float64)
    return polygon_crosses(
        p[np.unique(np.linspace(0, len(p) - 1, CROSSING_POINTS).astype(int))]
    )


def contour_from_polygon(
    points: Any,
    affine: Any,
    *,
    n_nodes: int = 64,
    valve_plane: bool = False,
) -> LatticeContour:
    """A closed contour along a polygon drawn in world mm, at equal arc length.

    Parameters
    ----------
    points : array_like, shape (K, 2) or (K, 3)
        The polygon's vertices (mm) in order (either direction), ``K >= 3``,
        taken into the image plane of ``affine`` by :func:`in_plane`: world
        ``(x, y, z)`` projected onto it, or world ``(x, y)`` with the plane's
        ``z`` there.
    affine : array_like, shape (4, 4)
        Voxel to world (mm) of the 2D image.
    n_nodes : int, default 64
        Contour nodes.
    valve_plane : bool, default False
        The segment from the last vertex back to the first is a ventricle's
        valve plane (ASE: a straight line between the mitral hinge points):
        the hinges become nodes, and the nodes between them get support 0
        (see :class:`LatticeContour`).

    Returns
    -------
    LatticeContour
        Counter-clockwise about the image plane's normal.
    """
    a = np.asarray(affine, dtype=np.float64)
    if a.shape != (4, 4):
        raise InputError(f"affine of shape {a.shape} must be 4x4")
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] not in (2, 3) or len(pts) < 3:
        raise InputError(
            f"polygon of shape {pts.shape} must be (K, 2) or (K, 3) points, K >= 3"
        )
    if not np.all(np.isfinite(pts)):
        raise InputError("polygon has NaN or infinite coordinates")
    n = as_count("n_nodes", n_nodes, low=6)
    e1, e2, normal = _plane_frame(a)
    origin = a[:3, 3]
    world = in_plane(pts, a)
    uv = np.column_stack(((world - origin) @ e1, (world - origin) @ e2))
    if outline_crosses(uv):
        raise InputError(
            "polygon crosses itself (a figure of eight, or its points out of order); "
            "give its outline in order round the region"
        )
    signed = 0.5 * float(
        np.sum(uv[:, 0] * np.roll(uv[:, 1], -1) - uv[:, 1] * np.roll(uv[:, 0], -1))
    )
    if abs(signed) < 1e-9:
        raise InputError("polygon encloses no area")
    if not valve_plane:
        nodes = _resample(world, n, closed=True)
        if signed < 0:
            nodes = nodes[::-1]
        return LatticeContour(nodes=nodes, plane_normal=normal)
    wall = world if signed > 0 else world[::-1]
    # counter-clockwise: the wall from one hinge to the other, then the base
    seg = np.linalg.norm(np.diff(wall, axis=0), axis=1).sum()
    base = float(np.linalg.norm(wall[0] - wall[-1]))
    n_base = max(1, round(float(n * base / (seg + base))) - 1)  # interior base nodes
    n_wall = n - n_base
    if n_wall < 4:
        raise InputError(
            f"n_nodes={n} leaves {n_wall} nodes on the wall; give more nodes"
        )
    wall_nodes = _resample(wall, n_wall, closed=False)
    steps = np.linspace(0.0, 1.0, n_base + 2)[1:-1, None]
    base_nodes = wall[-1] + steps * (wall[0] - wall[-1])
    support = np.concatenate((np.ones(n_wall), np.zeros(n_base)))
    return LatticeContour(
        nodes=np.vstack((wall_nodes, base_nodes)), plane_normal=normal, support=support
    )


def polygon_mask(points: Any, shape: Any, affine: Any) -> BoolArray:
    """Rasterise a closed polygon drawn in world mm into a 2D image's grid.

    Parameters
    ----------
    points : array_like, shape (K, 2) or (K, 3)
        Vertices (mm) in order, ``K >= 3``: world ``(x, y)`` with the
        plane's ``z`` there (:func:`in_plane`), or ``(x, y, z)`` within half
        a voxel of the plane.
    shape : (int, int, 1)
        The image grid ``(X, Y, 1)``.
    affine : array_like, shape (4, 4)
        Voxel to world (mm).

    Returns
    -------
    ndarray of bool, shape (X, Y, 1)
        Voxels whose centres lie inside the polygon.
    """
    from skimage.draw import polygon2mask

    grid = tuple(int(v) for v in shape)
    if len(grid) != 3 or grid[2] != 1:
        raise InputError(
            f"a polygon outlines a region in a 2D image; this image is {grid} "
            "(give --mask for volumes)"
        )
    a = np.asarray(affine, dtype=np.float64)
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] not in (2, 3) or len(pts) < 3:
        raise InputError(
            f"polygon of shape {pts.shape} must be (K, 2) or (K, 3) points, K >= 3"
        )
    if not np.all(np.isfinite(pts)):
        raise InputError("polygon has NaN or infinite coordinates")
    if pts.shape[1] == 2:
        pts = in_plane(pts, a)
    vox = to_voxels(a, pts)
    if np.abs(vox[:, 2]).max() > 0.5:
        raise InputError(
            "polygon points lie off the image plane (z in voxels up to "
            f"{np.abs(vox[:, 2]).max():.3g}); give points in the plane"
        )
    mask = polygon2mask(grid[:2], vox[:, :2])  # type: ignore[no-untyped-call]
    if not mask.any():
        raise InputError(
            "polygon encloses no voxel centre of the image (points in mm, world "
            f"coordinates; voxel range {np.round(vox[:, :2].min(0), 1).tolist()} to "
            f"{np.round(vox[:, :2].max(0), 1).tolist()} for a {grid[:2]} grid)"
        )
    return np.asarray(mask[:, :, None], dtype=bool)


def slice_mask(mask: Any) -> Any:
    """A 2D mask ``(X, Y)`` or ``(X, Y, 1)`` as ``(X, Y, 1)`` booleans."""
    m = np.asarray(mask)
    if m.ndim == 2:
        m = m[:, :, None]
    if m.ndim != 3 or m.shape[2] != 1:
        raise InputError(f"a 2D mask of shape {m.shape} must be (X, Y) or (X, Y, 1)")
    return m


MIN_MASK_PIXELS = 9
"""Fewest pixels of a 2D mask :func:`contour_from_mask` outlines (3 x 3): a
smaller region's centroid can fall between its pixels (two pixels: outside
both)."""


def contour_from_mask(mask: Any, affine: Any, *, n_nodes: int = 64) -> LatticeContour:
    """A closed contour around a 2D region, by rays from its centroid.

    The mask's largest connected region is outlined (stray pixels apart
    from it left out).

    Parameters
    ----------
    mask : array_like of bool, shape (X, Y) or (X, Y, 1)
        The region in a 2D image (star-shaped about its centroid).
    affine : array_like, shape (4, 4)
        Voxel to world (mm) of the image.
    n_nodes : int, default 64
        Contour nodes, at equal angles about the centroid.

    Returns
    -------
    LatticeContour
    """
    m = filled(largest_region(as_region(slice_mask(mask))))
    a = np.asarray(affine, dtype=np.float64)
    if a.shape != (4, 4):
        raise InputError(f"affine of shape {a.shape} must be 4x4")
    if int(m.sum()) < MIN_MASK_PIXELS:
        raise InputError(
            f"the mask's region has {int(m.sum())} pixels; give a region of at least "
            f"{MIN_MASK_PIXELS} (3 x 3)"
        )
    n = as_count("n_nodes", n_nodes, low=3)
    check_node_count(m, a, n, f"n_nodes={n}")
    _, e2, normal = _plane_frame(a)
    e1 = np.cross(e2, normal)
    ijk = np.argwhere(m).astype(np.float64)
    centre = (ijk @ a[:3, :3].T + a[:3, 3]).mean(axis=0)
    psi = 2.0 * np.pi * np.arange(n) / n
    directions = np.cos(psi)[:, None] * e1 + np.sin(psi)[:, None] * e2
    # a one-voxel-thick mask: cast in a copy stacked three deep, so that the
    # sampling is not cut by the slab's faces
    thick = np.repeat(m, 3, axis=2)
    shifted = a.copy()
    shifted[:3, 3] = a[:3, 3] - a[:3, 2]
    radius = _cast(thick, shifted, centre, directions)
    if np.any(radius <= 0):
        raise InputError(
            "the mask's centroid lies outside it; give a star-shaped region"
        )
    return LatticeContour(
        nodes=centre + radius[:, None] * directions, plane_normal=normal
    )
