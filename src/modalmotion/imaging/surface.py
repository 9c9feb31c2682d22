r"""Lattice surfaces in 3D: a cylinder-topology mesh around a mask's long axis.

A :class:`LatticeSurface` is the node positions ``(N, 3)`` (world mm) of a
lattice of shape ``grid = (n_rings, n_around)``, in the C node order of
``docs/conventions.md``: node ``(i, j)`` is ring ``i`` (axis 0, open, from
one end to the other) and angle ``j`` (axis 1, closed). Its modes are those
of ``Lattice.cylinder(n_rings, n_around)``; its triangles split each lattice
quad in two, and its enclosed volume closes the two end rings with fans to
their centroids (the base of a ventricle is open in the mesh, closed for the
volume).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Self

import numpy as np
import scipy.ndimage as ndi

from modalmotion._typing import FloatArray, IntArray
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

__all__ = [
    "EmbeddedSurface",
    "LatticePatch",
    "LatticeSurface",
    "cylinder_faces",
    "cylinder_from_mask",
    "embedded_from_mask",
    "enclosed_volume",
    "plane_faces",
    "plane_from_mask",
    "sphere_from_mask",
    "vertex_normals",
]


def enclosed_volume(triangles: Any) -> float:
    """Volume (mm^3) a closed triangle surface ``(F, 3, 3)`` (mm) encloses.

    The divergence theorem: the sum of the triangles' signed tetrahedra from
    the origin, in absolute value (either orientation).
    """
    t = np.asarray(triangles, dtype=np.float64)
    signed = np.einsum("ij,ij->i", t[:, 0], np.cross(t[:, 1], t[:, 2])).sum() / 6.0
    return float(abs(signed))


def cylinder_faces(n_rings: int, n_around: int) -> IntArray:
    """Triangles ``(2 (n_rings - 1) n_around, 3)`` of a cylinder lattice, C node order.

    Each quad ``(i, j), (i, j+1), (i+1, j+1), (i+1, j)`` gives two triangles
    with the same orientation (outward for rings ordered along the axis and
    angles counter-clockwise around it).
    """
    n0 = as_count("n_rings", n_rings, low=2)
    n1 = as_count("n_around", n_around, low=3)
    i, j = np.meshgrid(np.arange(n0 - 1), np.arange(n1), indexing="ij")
    a = i * n1 + j
    b = i * n1 + (j + 1) % n1
    c = (i + 1) * n1 + (j + 1) % n1
    d = (i + 1) * n1 + j
    tri = np.concatenate(
        [np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)]
    )
    return np.asarray(tri, dtype=np.int64)


@dataclass(frozen=True, eq=False)
class _GridSurface:
    """Nodes ``(N, 3)`` of a 2D lattice ``grid``: what surfaces and patches share."""

    nodes: FloatArray
    grid: tuple[int, int]
    support: FloatArray | None = None

    def __post_init__(self) -> None:
        """Check the node count and make the nodes read-only."""
        if self.nodes.shape != (self.grid[0] * self.grid[1], 3):
            raise InputError(
                f"nodes of shape {self.nodes.shape} do not match grid {self.grid}"
            )
        self.nodes.flags.writeable = False
        object.__setattr__(self, "support", as_support(self.support, len(self.nodes)))

    def faces(self) -> IntArray:  # pragma: no cover - every subclass defines it
        """Triangles ``(F, 3)`` node indices."""
        raise NotImplementedError

    def with_nodes(self, nodes: Any) -> Self:
        """The same lattice shape with other node positions ``(N, 3)`` mm."""
        return replace(self, nodes=np.asarray(nodes, dtype=np.float64))

    def moved(self, displacement: Any) -> Self:
        """The shape with nodes ``X + U`` for a displacement ``U (N, 3)`` in mm."""
        u = np.asarray(displacement, dtype=np.float64)
        if u.shape != self.nodes.shape:
            raise InputError(
                f"displacement {u.shape} must match the nodes {self.nodes.shape}"
            )
        return self.with_nodes(self.nodes + u)

    def normals(self) -> FloatArray:
        """Unit normals ``(N, 3)`` at the nodes (area-weighted face normals)."""
        return vertex_normals(self.nodes, self.faces())

    def mode_values(self, modes: Any) -> FloatArray:
        """The lattice's own mode vectors ``(N, p)`` (the nodes are its nodes)."""
        return np.asarray(modes.vectors)


@dataclass(frozen=True, eq=False)
class LatticeSurface(_GridSurface):
    """A surface whose nodes form a cylinder lattice (normals outward).

    Attributes
    ----------
    nodes : ndarray, shape (N, 3)
        World positions (mm), C order over ``grid``.
    grid : (int, int)
        ``(n_rings, n_around)``.
    support : ndarray, shape (N,), or None
        Weight of the image forces at each node in [0, 1] (None: 1). Nodes
        of weight 0 are carried by the model: a ventricle's valve plane, where
        the blood of the atrium continues the cavity's and no edge marks the
        boundary, follows the annulus instead of drifting.
    closed : bool
        Both end rings are poles (:func:`sphere_from_mask`: each end ring's
        nodes start at one point), whatever their nodes' spread later:
        :meth:`normals` gives each pole ring one normal.
    """

    closed: bool = False

    @property
    def lattice(self) -> Lattice:
        """The lattice whose modes deform this surface."""
        return Lattice.cylinder(*self.grid)

    def faces(self) -> IntArray:
        """Triangles of the surface, ``(F, 3)`` node indices."""
        return cylinder_faces(*self.grid)

    def normals(self) -> FloatArray:
        """Unit normals ``(N, 3)`` at the nodes (area-weighted face normals).

        On a :attr:`closed` surface every node of a pole ring takes the
        normal of the pole's whole fan of faces. Each node's own is its
        sector's alone: tilted from the pole's by the fan's slope, and turned
        over where the ring, opened to a millimetre or so by the fit, folds
        (the profiles and patches along the normals left one point in as many
        directions as the ring has nodes; with the region term a relative
        change of 1e-9 in one image turned pole normals over and grew a
        hundredfold a frame).
        """
        sums = _normal_sums(self.nodes, self.faces())
        if self.closed:
            n0, n1 = self.grid
            for ring in (0, n0 - 1):
                index = slice(ring * n1, (ring + 1) * n1)
                sums[index] = sums[index].sum(axis=0)
        return _unit(sums)

    def closed_triangles(self) -> FloatArray:
        """Triangles ``(F + 2 n1, 3, 3)`` (mm), the end rings fanned to their centroids.

        The surface closed as :meth:`volume` measures it (and as
        :func:`~modalmotion.imaging.raster.region_mask` fills it).
        """
        x = self.nodes
        n0, n1 = self.grid
        tri = [x[self.faces()]]
        for ring, flip in ((0, True), (n0 - 1, False)):
            pts = x[ring * n1 : (ring + 1) * n1]
            centre = np.broadcast_to(pts.mean(axis=0), pts.shape)
            nxt = np.roll(pts, -1, axis=0)
            fan = np.stack([centre, nxt, pts] if flip else [centre, pts, nxt], axis=1)
            tri.append(fan)
        return np.concatenate(tri)

    def volume(self) -> float:
        """Enclosed volume (mm^3), the end rings closed by fans to their centroids."""
        return enclosed_volume(self.closed_triangles())


def _normal_sums(x: FloatArray, faces: Any) -> FloatArray:
    """Each vertex's sum of its faces' cross products ``(N, 3)`` (area-weighted)."""
    f = np.asarray(faces)
    t = x[f]
    n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    corners = f.ravel()
    return np.stack(
        [
            np.bincount(corners, np.repeat(n[:, c], 3), minlength=len(x))
            for c in range(3)
        ],
        axis=1,
    )


def _unit(rows: FloatArray) -> FloatArray:
    norm = np.linalg.norm(rows, axis=1, keepdims=True)
    return np.asarray(np.divide(rows, norm, out=np.zeros_like(rows), where=norm > 0))


def vertex_normals(x: FloatArray, faces: Any) -> FloatArray:
    """Unit normals ``(N, 3)`` at the vertices: the sums of their faces' normals.

    Area-weighted (the cross products' lengths); zero at a vertex no face uses.
    """
    return _unit(_normal_sums(x, faces))


def _world_reference(axis: FloatArray) -> FloatArray:
    """A unit vector orthogonal to ``axis`` fixed by the world frame alone.

    The first world axis (x, then y, then z) at 30 degrees or more from
    ``axis``, made orthogonal to it: the nodes' angular origin then depends
    on the anatomy's orientation in the world, not on the voxel layout (a
    flipped or transposed copy of the same image) nor on the eigensolver's
    signs or its choice between the two short principal axes of a round
    shape. The choice jumps only where ``axis`` crosses 30 degrees from x
    (or from y with x excluded), far from the usual long axes, so that
    hearts of a cohort, tilted a little one way or the other, get the same
    origin (the world axis *least* aligned with ``axis`` would flip between
    x and y for an axis near z).
    """
    limit = math.cos(math.radians(30.0))
    absa = np.abs(axis)
    j = next(k for k in range(3) if absa[k] <= limit)
    w = np.eye(3)[j]
    e1 = w - (w @ axis) * axis
    return np.asarray(e1 / np.linalg.norm(e1))


def _principal_frame(
    mask: Any, affine: Any
) -> tuple[
    Any, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, float, float
]:
    """Mask, affine, centroid, axis (narrow end first), e1, e2 and the axial extent.

    The mask's largest connected region (``_masks.largest_region``), its
    enclosed holes filled (``_masks.filled``).
    """
    m = filled(largest_region(as_region(mask)))
    a = np.asarray(affine, dtype=np.float64)
    if a.shape != (4, 4):
        raise InputError(f"affine of shape {a.shape} must be 4x4")
    ijk = np.argwhere(m).astype(np.float64)
    across = np.ptp(ijk, axis=0) + 1
    if np.any((across < 2) & (np.array(m.shape) > 1)):
        raise InputError(
            f"mask region of {len(ijk)} voxel(s), "
            f"{'x'.join(str(int(v)) for v in across)} voxels across, is too thin for "
            "a surface; give a region at least 2 voxels across along every axis"
        )
    xyz = ijk @ a[:3, :3].T + a[:3, 3]
    centre = xyz.mean(axis=0)
    _, vecs = np.linalg.eigh(np.cov((xyz - centre).T))
    axis = vecs[:, 2]
    e1 = _world_reference(axis)
    s = (xyz - centre) @ axis
    lo, hi = float(s.min()), float(s.max())
    tenth = 0.1 * (hi - lo)
    if np.count_nonzero(s < lo + tenth) > np.count_nonzero(s > hi - tenth):
        axis, lo, hi = -axis, -hi, -lo  # the narrower end first
    return m, a, centre, axis, e1, np.cross(axis, e1), lo, hi


def _cast(
    m: Any,
    a: FloatArray,
    origins: FloatArray,
    directions: FloatArray,
    *,
    outside: float = 0.0,
    max_distance: float | None = None,
) -> FloatArray:
    """Distance (mm) from each origin along each unit direction to the mask's exit.

    The mask is smoothed by a Gaussian of 0.7 voxel and sampled trilinearly;
    the exit is the first crossing of the 0.5 level, found at one-voxel steps
    and refined at 1/8 voxel inside the bracketing step, then placed between
    the two samples by linear interpolation (sub-voxel, free of the voxel
    staircase). ``origins`` and ``directions`` broadcast to ``(..., 3)``; 0
    where the origin itself is outside. Points beyond the image count as
    ``outside`` (0: not in the mask); rays stop after ``max_distance`` mm
    (default the image diagonal).
    """
    spacing = np.linalg.norm(a[:3, :3], axis=0)
    step = float(spacing.min())
    extent = np.array(m.shape) * spacing
    reach = float(np.linalg.norm(extent)) if max_distance is None else max_distance
    inverse = np.linalg.inv(a)  # noqa: TID251 - a 4x4 affine, applied to many points
    soft = ndi.gaussian_filter(m.astype(np.float32), 0.7)
    o = np.broadcast_to(origins, np.broadcast_shapes(origins.shape, directions.shape))
    d = np.broadcast_to(directions, o.shape)
    o_vox = o @ inverse[:3, :3].T + inverse[:3, 3]
    d_vox = d @ inverse[:3, :3].T

    def level(r: FloatArray) -> FloatArray:
        vox = o_vox[..., None, :] + r[..., None] * d_vox[..., None, :]
        return np.asarray(
            ndi.map_coordinates(
                soft, np.moveaxis(vox, -1, 0), order=1, mode="constant", cval=outside
            )
        )

    def first_exit(values: FloatArray) -> tuple[Any, Any]:
        out = values < 0.5
        return out.any(axis=-1), out.argmax(axis=-1)

    coarse = np.arange(0.0, reach + step, step)
    values = level(np.broadcast_to(coarse, (*o.shape[:-1], coarse.size)))
    exits, first = first_exit(values)
    first = np.where(exits, first, coarse.size - 1)
    inside_start = first > 0
    # refine inside [r_(first-1), r_first] at 1/8 of the step
    lo = coarse[np.maximum(first - 1, 0)]
    fine_r = lo[..., None] + np.linspace(0.0, step, 9)
    fine = level(fine_r)
    hit, k = first_exit(fine)
    k = np.where(hit, k, 8)
    before = np.take_along_axis(fine, np.maximum(k - 1, 0)[..., None], -1)[..., 0]
    after = np.take_along_axis(fine, k[..., None], -1)[..., 0]
    with np.errstate(invalid="ignore", divide="ignore"):
        frac = np.where(before > after, (before - 0.5) / (before - after), 0.0)
    r = lo + (np.maximum(k - 1, 0) + np.clip(frac, 0.0, 1.0)) * step / 8
    return np.asarray(np.where(inside_start, r, 0.0))


def cylinder_from_mask(
    mask: Any, affine: Any, *, grid: tuple[int, int] = (24, 48)
) -> LatticeSurface:
    """Fit an initial cylinder-topology surface to a binary mask.

    The long axis is the mask's principal axis (largest variance of its voxel
    positions in mm); ring 0 sits at the narrower end (the apex of a
    ventricle, where the ring closes to a pole), rings are spaced evenly
    along the axis from the extreme voxel centres, and on each ring a ray
    from the axis point in each of ``n_around`` directions stops where it
    first leaves the mask (the 0.5 level of the mask smoothed by one voxel,
    to sub-voxel precision).
    The last ring is the rim of an open end (the base of a ventricle).

    Parameters
    ----------
    mask : array_like of bool, shape (X, Y, Z)
        The region (for instance the cavity in the first frame).
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    grid : (int, int)
        ``(n_rings, n_around)``, at least ``(2, 3)``.

    Returns
    -------
    LatticeSurface
    """
    m, a, centre, axis, e1, e2, lo, hi = _principal_frame(mask, affine)
    n0 = as_count("grid[0]", grid[0], low=2)
    n1 = as_count("grid[1]", grid[1], low=3)
    check_node_count(m, a, n0 * n1, f"grid {n0}x{n1}")
    heights = np.linspace(lo, hi, n0)  # end rings on the extreme voxel centres
    psi = 2.0 * np.pi * np.arange(n1) / n1
    directions = np.cos(psi)[:, None] * e1 + np.sin(psi)[:, None] * e2  # (n1, 3)
    base = centre + heights[:, None] * axis  # (n0, 3)
    radius = _cast(m, a, base[:, None, :], directions[None, :, :])
    nodes = base[:, None, :] + radius[..., None] * directions[None, :, :]
    return LatticeSurface(
        nodes=np.ascontiguousarray(nodes.reshape(n0 * n1, 3)), grid=(n0, n1)
    )


def sphere_from_mask(
    mask: Any,
    affine: Any,
    *,
    grid: tuple[int, int] = (24, 48),
    valve_plane: bool = False,
) -> LatticeSurface:
    """A closed sphere-like surface: cylinder topology with both end rings at poles.

    Rays from the centroid of the mask's largest connected region (stray
    voxels apart from it left out) in the directions of polar angle
    ``theta_i = pi i / (n_rings - 1)`` from the narrow end (ring 0, the
    apex) to the other end (the last ring, the centre of a ventricle's base)
    and azimuth ``psi_j``, each stopping at the mask's first exit. Suits
    star-shaped regions such as a ventricular cavity; the base plane is part
    of the surface, so its motion is tracked and the volume is closed.

    With ``valve_plane`` the flat cap at the wide end (nodes within a voxel
    of the mask's end plane whose normals lie within 30 degrees of the long
    axis: a ventricle's valve plane, the mask cut there) gets support 0: no
    image force, carried by the model between the annulus nodes around it.
    """
    m, a, centre, axis, e1, e2, _, _ = _principal_frame(mask, affine)
    n0 = as_count("grid[0]", grid[0], low=3)
    n1 = as_count("grid[1]", grid[1], low=3)
    check_node_count(m, a, n0 * n1, f"grid {n0}x{n1}")
    theta = np.pi * np.arange(n0) / (n0 - 1)
    psi = 2.0 * np.pi * np.arange(n1) / n1
    around = np.cos(psi)[:, None] * e1 + np.sin(psi)[:, None] * e2
    directions = (
        -np.cos(theta)[:, None, None] * axis
        + np.sin(theta)[:, None, None] * around[None]
    )
    nearest = np.rint(to_voxels(a, centre)).astype(np.int64)
    if not m[tuple(np.clip(nearest, 0, np.array(m.shape) - 1))]:
        # the rays would start outside the region: a shell, a C, a ring
        raise InputError(
            "the mask's centroid lies outside it (a wall or a curved region?); give "
            "a filled, star-shaped region such as the cavity"
        )
    radius = _cast(m, a, centre, directions)
    nodes = centre + radius[..., None] * directions
    surface = LatticeSurface(
        nodes=np.ascontiguousarray(nodes.reshape(n0 * n1, 3)),
        grid=(n0, n1),
        closed=True,
    )
    if not valve_plane:
        return surface
    height = (surface.nodes - centre) @ axis
    voxel = float(np.linalg.norm(a[:3, :3], axis=0).max())
    facing = surface.normals() @ axis > np.cos(np.deg2rad(30.0))
    cap = facing & (height > height.max() - voxel)
    return replace(surface, support=np.where(cap, 0.0, 1.0))


def plane_faces(n0: int, n1: int) -> IntArray:
    """Triangles ``(2 (n0 - 1) (n1 - 1), 3)`` of a plane lattice, C node order.

    Oriented so that the normal points along ``e0 x e1`` for node ``(i, j)``
    at ``i e0 + j e1``.
    """
    a0 = as_count("n0", n0, low=2)
    a1 = as_count("n1", n1, low=2)
    i, j = np.meshgrid(np.arange(a0 - 1), np.arange(a1 - 1), indexing="ij")
    a = i * a1 + j
    b = (i + 1) * a1 + j
    c = (i + 1) * a1 + j + 1
    d = i * a1 + j + 1
    tri = np.concatenate(
        [np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)]
    )
    return np.asarray(tri, dtype=np.int64)


@dataclass(frozen=True, eq=False)
class LatticePatch(_GridSurface):
    """A surface patch whose nodes form a plane lattice (both axes open).

    Normals face the side the patch was seen from.

    Attributes
    ----------
    nodes : ndarray, shape (N, 3)
        World positions (mm), C order over ``grid``.
    grid : (int, int)
        ``(n0, n1)``.
    """

    @property
    def lattice(self) -> Lattice:
        """``Lattice.plane(n0, n1)``."""
        return Lattice.plane(*self.grid)

    def faces(self) -> IntArray:
        """Triangles of the patch, ``(F, 3)`` node indices."""
        return plane_faces(*self.grid)

    def area(self) -> float:
        """Surface area (mm^2)."""
        t = self.nodes[self.faces()]
        return float(
            np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1).sum()
            / 2
        )


def plane_from_mask(
    mask: Any,
    affine: Any,
    *,
    direction: Any,
    grid: tuple[int, int] = (64, 64),
    extent: Any = None,
    coverage: float = 1.0,
) -> LatticePatch:
    """A plane lattice patch laid over a region, seen from one direction.

    A rectangle of ``grid`` nodes perpendicular to ``direction`` is placed in
    front of the region (outside its bounding box), and from each node a ray
    along ``direction`` stops where it first enters the region (the 0.5 level
    of the mask smoothed by 0.7 voxel, to sub-voxel precision): a height
    field over the region, for instance the face of a head seen from the
    front. Rays that miss the region stop on the far side of the box.

    Parameters
    ----------
    mask : array_like of bool, shape (X, Y, Z)
        The region.
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    direction : array_like, shape (3,)
        Viewing direction (world), toward the region.
    grid : (int, int)
        Nodes along the two in-plane axes (``e0``, ``e1``, with
        ``e0 x e1 = -direction``, so the normals face the viewer).
    extent : array_like of 4 floats, optional
        ``(u0, u1, v0, v1)`` mm along ``e0`` and ``e1`` about the region's
        centroid; default the region's projected bounding rectangle, scaled
        about its centre by ``coverage``.
    coverage : float, default 1.0
        With the default extent, the fraction of the bounding rectangle the
        patch spans (below 1: off the silhouette, where a height field drops).

    Returns
    -------
    LatticePatch
    """
    m = as_region(mask)
    a = np.asarray(affine, dtype=np.float64)
    if a.shape != (4, 4):
        raise InputError(f"affine of shape {a.shape} must be 4x4")
    d = np.asarray(direction, dtype=np.float64)
    if d.shape != (3,) or not np.all(np.isfinite(d)) or np.linalg.norm(d) == 0:
        raise InputError(f"direction={direction!r} must be a non-zero 3-vector")
    d = d / np.linalg.norm(d)
    n0 = as_count("grid[0]", grid[0], low=2)
    n1 = as_count("grid[1]", grid[1], low=2)
    helper = np.eye(3)[int(np.argmin(np.abs(d)))]
    e1 = np.cross(d, helper)
    e1 /= np.linalg.norm(e1)
    e0 = np.cross(d, e1)  # e0 x e1 = -d: the normals face the viewer
    ijk = np.argwhere(m).astype(np.float64)
    xyz = ijk @ a[:3, :3].T + a[:3, 3]
    centre = xyz.mean(axis=0)
    rel = xyz - centre
    u, v, w = rel @ e0, rel @ e1, rel @ d
    box: tuple[float, ...]
    if extent is None:
        c = float(coverage)
        if not 0.0 < c <= 1.0:
            raise InputError(f"coverage={coverage!r} must lie in (0, 1]")
        um, uh = 0.5 * (u.max() + u.min()), 0.5 * c * (u.max() - u.min())
        vm, vh = 0.5 * (v.max() + v.min()), 0.5 * c * (v.max() - v.min())
        box = (float(um - uh), float(um + uh), float(vm - vh), float(vm + vh))
    else:
        box = tuple(float(x) for x in np.asarray(extent, dtype=np.float64).reshape(4))
    spacing = float(np.linalg.norm(a[:3, :3], axis=0).max())
    start = float(w.min()) - 3 * spacing  # in front of the region
    uu = np.linspace(box[0], box[1], n0)[:, None, None]
    vv = np.linspace(box[2], box[3], n1)[None, :, None]
    origins = centre + uu * e0 + vv * e1 + start * d  # (n0, n1, 3)
    # distance to the first entry into the region: the exit from its complement
    far = float(w.max()) - start + spacing
    depth = _cast(~m, a, origins, d, outside=1.0, max_distance=far)
    depth = np.minimum(depth, far)
    nodes = origins + depth[..., None] * d
    return LatticePatch(nodes=np.ascontiguousarray(nodes.reshape(-1, 3)), grid=(n0, n1))


@dataclass(frozen=True, eq=False)
class EmbeddedSurface:
    """Any triangle surface deformed by the modes of a volume lattice on its box.

    The shape of any topology (both ventricles together, a surface with
    holes, several pieces): its vertices are not lattice nodes, they sit in
    the box of a volume lattice whose analytic modes, evaluated at them
    (:class:`~modalmotion.core.embedded.EmbeddedModes`), deform it.

    Attributes
    ----------
    nodes : ndarray, shape (N, 3)
        Vertex positions (mm).
    triangles : ndarray of int, shape (F, 3)
        Faces, oriented outward.
    origin, size : ndarray, shape (3,)
        The embedding box (mm), fixed when the surface is made (copies with
        other nodes keep it).
    shape : (int, int, int)
        The embedding lattice's nodes per axis.
    support : ndarray, shape (N,), or None
        Weight of the image forces at each vertex.
    """

    nodes: FloatArray
    triangles: IntArray
    origin: FloatArray
    size: FloatArray
    shape: tuple[int, int, int]
    support: FloatArray | None = None

    def __post_init__(self) -> None:
        """Check the shapes; make the nodes read-only."""
        if self.nodes.ndim != 2 or self.nodes.shape[1] != 3 or len(self.nodes) < 4:
            raise InputError(f"nodes of shape {self.nodes.shape} must be (N >= 4, 3)")
        t = np.asarray(self.triangles)
        if t.ndim != 2 or t.shape[1] != 3 or t.min() < 0 or t.max() >= len(self.nodes):
            raise InputError("triangles must index the nodes, shape (F, 3)")
        self.nodes.flags.writeable = False
        object.__setattr__(self, "support", as_support(self.support, len(self.nodes)))

    @classmethod
    def around(
        cls, points: Any, triangles: Any, *, nodes: int = 12, margin: float = 0.15
    ) -> EmbeddedSurface:
        """A surface embedded in a lattice on its bounding box grown by ``margin``.

        ``nodes`` along the longest edge, the other axes in proportion.
        """
        x = np.array(points, dtype=np.float64)
        lo, hi = x.min(axis=0), x.max(axis=0)
        extent = np.maximum(hi - lo, 1e-3 * float((hi - lo).max()))
        origin = lo - margin * extent
        size = extent * (1 + 2 * margin)
        top = as_count("nodes", nodes, low=2)
        shape = tuple(int(max(2, round(top * v / size.max()))) for v in size)
        return cls(x, np.asarray(triangles, dtype=np.int64), origin, size, shape)  # type: ignore[arg-type]

    @property
    def lattice(self) -> Lattice:
        """The embedding volume lattice (open axes)."""
        return Lattice.volume(*self.shape, closed=(False, False, False))

    def mode_values(self, modes: Any) -> FloatArray:
        """The modes ``(N, p)`` of the embedding lattice at the vertices."""
        from modalmotion.core.embedded import EmbeddedModes

        return EmbeddedModes(modes, self.origin, self.size).evaluate(self.nodes)

    def faces(self) -> IntArray:
        """Triangles ``(F, 3)``."""
        return np.asarray(self.triangles)

    def normals(self) -> FloatArray:
        """Unit normals ``(N, 3)`` at the vertices (area-weighted face normals)."""
        return vertex_normals(self.nodes, self.faces())

    def with_nodes(self, nodes: Any) -> EmbeddedSurface:
        """The same surface (and box) with other vertex positions."""
        x = np.array(nodes, dtype=np.float64)
        if x.shape != self.nodes.shape:
            raise InputError(f"nodes {x.shape} must match {self.nodes.shape}")
        return EmbeddedSurface(
            x, self.triangles, self.origin, self.size, self.shape, self.support
        )

    def displaced(self, u: Any) -> EmbeddedSurface:
        """The surface moved by a displacement ``(N, 3)`` (mm)."""
        return self.with_nodes(self.nodes + np.asarray(u, dtype=np.float64))

    def volume(self) -> float:
        """Enclosed volume (mm^3) of the closed pieces (divergence theorem)."""
        return enclosed_volume(self.nodes[self.faces()])


def embedded_from_mask(
    mask: Any,
    affine: Any,
    *,
    nodes: int = 12,
    smoothing: float = 1.0,
    margin: float = 0.15,
) -> EmbeddedSurface:
    """The boundary of a region of any topology, embedded in a volume lattice.

    Marching cubes (scikit-image) of the mask smoothed by ``smoothing``
    voxels at its 0.5 level: every piece of the region (two ventricles, a
    region with holes), in world mm, faces outward.
    """
    from skimage.measure import marching_cubes

    m = as_region(mask)
    a = np.asarray(affine, dtype=np.float64)
    soft = ndi.gaussian_filter(np.pad(m, 2).astype(np.float32), smoothing)
    verts, faces, _, _ = marching_cubes(soft, 0.5)  # type: ignore[no-untyped-call]
    points = (verts - 2.0) @ a[:3, :3].T + a[:3, 3]
    f = faces.astype(np.int64)
    if np.linalg.det(a[:3, :3]) < 0:
        f = f[:, ::-1]
    surface = EmbeddedSurface.around(points, f, nodes=nodes, margin=margin)
    # marching cubes' triangles face the lower values (outside): check, flip
    t = points[f]
    outward = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    if float(np.einsum("ij,ij->", outward, t.mean(axis=1) - points.mean(axis=0))) < 0:
        surface = EmbeddedSurface(
            surface.nodes, f[:, ::-1], surface.origin, surface.size, surface.shape
        )
    return surface
