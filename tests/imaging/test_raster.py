"""Tracked shapes as masks (``imaging.raster``), against the winding number."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from modalmotion.errors import InputError
from modalmotion.imaging.contour import contour_from_polygon, polygon_mask
from modalmotion.imaging.raster import region_mask, triangles_mask
from modalmotion.imaging.surface import LatticePatch, LatticeSurface


def _ellipsoid(radii, centre, grid=(12, 24), dent=0.0):
    """A lattice surface on an ellipsoid (a dent: not convex), its poles rings."""
    n0, n1 = grid
    theta = np.linspace(0.15, np.pi - 0.15, n0)[:, None]
    phi = np.linspace(0, 2 * np.pi, n1, endpoint=False)[None, :]
    scale = 1.0 - dent * np.exp(-((theta - 1.2) ** 2 + (phi - 1.0) ** 2) / 0.3)
    x = np.stack(
        (
            radii[0] * np.sin(theta) * np.cos(phi) * scale,
            radii[1] * np.sin(theta) * np.sin(phi) * scale,
            radii[2] * np.cos(theta) * np.ones_like(phi),
        ),
        axis=-1,
    ).reshape(-1, 3)
    return LatticeSurface(nodes=x + centre, grid=grid)


def _winding(triangles, points):
    """Generalised winding number (sum of solid angles / 4 pi): ~1 inside, ~0 out."""
    total = np.zeros(len(points))
    for tri in triangles:  # the triangles one at a time, every point at once
        a, b, c = (tri[k] - points for k in range(3))
        la, lb, lc = (np.linalg.norm(u, axis=1) for u in (a, b, c))
        num = np.einsum("ij,ij->i", a, np.cross(b, c))
        den = (
            la * lb * lc
            + np.einsum("ij,ij->i", a, b) * lc
            + np.einsum("ij,ij->i", a, c) * lb
            + np.einsum("ij,ij->i", b, c) * la
        )
        total += 2 * np.arctan2(num, den)
    return np.abs(total) / (4 * np.pi)


@settings(max_examples=12, deadline=None)
@given(
    seed=st.integers(0, 2**31 - 1),
    dent=st.sampled_from([0.0, 0.35]),
)
def test_a_closed_surface_fills_the_voxels_its_winding_number_says(seed, dent):
    """Property: on an oblique, anisotropic grid, inside = winding number > 1/2.

    A sample of the voxels; those whose winding number is within 0.05 of
    one half (on the surface, where rounding decides) are left out.
    """
    rng = np.random.default_rng(seed)
    surface = _ellipsoid(rng.uniform(6, 11, 3), rng.uniform(-2, 2, 3), dent=dent)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    affine = np.eye(4)
    affine[:3, :3] = q * rng.uniform(0.8, 1.6, 3)
    affine[:3, 3] = -affine[:3, :3] @ np.full(3, 13.0)
    grid = (27, 27, 27)
    mask = region_mask(surface, grid, affine)
    ijk = rng.integers(0, 27, size=(3000, 3))  # a sample of the voxels
    centres = ijk @ affine[:3, :3].T + affine[:3, 3]
    w = _winding(surface.closed_triangles(), centres)
    clear = np.abs(w - 0.5) > 0.05
    inside = mask[ijk[:, 0], ijk[:, 1], ijk[:, 2]]
    np.testing.assert_array_equal(inside[clear], (w > 0.5)[clear])
    assert inside.any()
    assert not inside.all()


def test_the_filled_volume_is_the_surfaces_volume():
    surface = _ellipsoid((20.0, 15.0, 25.0), np.zeros(3), grid=(24, 48))
    affine = np.diag([0.5, 0.5, 0.5, 1.0])
    affine[:3, 3] = -30.0
    mask = region_mask(surface, (121, 121, 121), affine)
    assert mask.sum() * 0.125 == pytest.approx(surface.volume(), rel=0.01)


def test_a_contour_is_its_polygon_and_a_patch_is_refused():
    affine = np.diag([0.5, 0.5, 1.0, 1.0])
    square = [[5.0, 5.0], [20.0, 5.0], [20.0, 18.0], [5.0, 18.0]]
    contour = contour_from_polygon(square, affine, n_nodes=32)
    np.testing.assert_array_equal(
        region_mask(contour, (50, 50, 1), affine),
        polygon_mask(contour.nodes, (50, 50, 1), affine),
    )
    patch = LatticePatch(nodes=np.zeros((9, 3)), grid=(3, 3))
    with pytest.raises(InputError, match="encloses no region"):
        region_mask(patch, (10, 10, 10), np.eye(4))
    with pytest.raises(InputError, match=r"\(F, 3, 3\)"):
        triangles_mask(np.zeros((4, 3)), (10, 10, 10), np.eye(4))
