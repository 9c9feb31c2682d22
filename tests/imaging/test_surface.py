import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from modalmotion import InputError, Lattice
from modalmotion.imaging import heart_phantom
from modalmotion.imaging.surface import (
    LatticeSurface,
    cylinder_faces,
    cylinder_from_mask,
    sphere_from_mask,
)


def prism(n0=6, n1=12, radius=10.0, length=20.0):
    z = np.linspace(-length / 2, length / 2, n0)
    psi = 2 * np.pi * np.arange(n1) / n1
    ring = np.stack([radius * np.cos(psi), radius * np.sin(psi)], -1)
    nodes = np.concatenate([np.column_stack([ring, np.full(n1, zi)]) for zi in z])
    return LatticeSurface(nodes=nodes, grid=(n0, n1))


def test_faces_are_consistently_oriented_outward():
    s = prism()
    # volume of the polygonal prism, closed at both ends
    area = 0.5 * 12 * 100 * np.sin(2 * np.pi / 12)
    assert s.volume() == pytest.approx(area * 20.0, rel=1e-12)
    t = s.nodes[s.faces()]
    normal = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    centroid = t.mean(axis=1)
    radial = centroid.copy()
    radial[:, 2] = 0
    assert np.all(np.einsum("ij,ij->i", normal, radial) > 0)
    assert cylinder_faces(6, 12).shape == (2 * 5 * 12, 3)


def ellipsoid_mask(spacing, shape, axes, tilt):
    spacing, shape = np.asarray(spacing, float), np.asarray(shape)
    affine = np.diag([*spacing, 1.0])
    affine[:3, 3] = -(shape - 1) / 2 * spacing
    idx = np.indices(shape).reshape(3, -1).T
    xyz = idx @ affine[:3, :3].T + affine[:3, 3]
    c, s = np.cos(tilt), np.sin(tilt)
    q = xyz @ np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    inside = ((q / np.asarray(axes)) ** 2).sum(axis=1) <= 1
    return inside.reshape(*shape), affine


@pytest.mark.parametrize("spacing", [(1.0, 1.0, 1.0), (1.0, 1.2, 1.5)])
def test_initial_surface_encloses_the_mask(spacing):
    mask, affine = ellipsoid_mask(spacing, (72, 72, 64), (15.0, 18.0, 32.0), 0.4)
    surf = cylinder_from_mask(mask, affine, grid=(24, 48))
    voxel = np.prod(spacing)
    assert surf.volume() == pytest.approx(mask.sum() * voxel, rel=0.03)
    assert surf.nodes.shape == (24 * 48, 3)
    assert isinstance(surf.lattice, Lattice)
    assert surf.lattice.closed == (False, True)
    # rings run along the long (32 mm) axis, from one pole to the other
    rings = surf.nodes.reshape(24, 48, 3)
    centres = rings.mean(axis=1)
    length = np.linalg.norm(centres[-1] - centres[0])
    assert length == pytest.approx(64.0, abs=2 * max(spacing))
    assert np.linalg.norm(rings[0] - centres[0], axis=1).max() < 3 * max(spacing)


def test_phantom_cavity_surface_starts_at_the_apex():
    _, affine, mask0, truth = heart_phantom(frames=2, size=48, noise=0.0)
    surf = cylinder_from_mask(mask0, affine)
    rings = surf.nodes.reshape(24, 48, 3)
    assert rings[0, :, 2].mean() < rings[-1, :, 2].mean()  # apex (narrow end) first
    assert surf.volume() / 1e3 == pytest.approx(truth.volumes_ml[0], rel=0.06)


def test_moved_surface():
    s = prism()
    u = np.zeros_like(s.nodes)
    u[:, 2] = 1.0
    moved = s.moved(u)
    assert_allclose(moved.nodes[:, 2], s.nodes[:, 2] + 1)
    assert moved.volume() == pytest.approx(s.volume())
    assert_array_equal(moved.faces(), s.faces())


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (
            lambda: cylinder_from_mask(np.zeros((5, 5, 5)), np.eye(4)),
            "empty or all foreground",
        ),
        (lambda: cylinder_from_mask(np.ones((5, 5)), np.eye(4)), "must be 3D"),
        (
            lambda: cylinder_from_mask(np.ones((5, 5, 5)), np.eye(3)),
            "empty or all foreground",
        ),
        (
            lambda: LatticeSurface(nodes=np.zeros((5, 3)), grid=(2, 3)),
            r"do not match grid",
        ),
        (lambda: cylinder_faces(1, 5), r"n_rings=1 is out of range"),
        (  # one voxel: its covariance is undefined (was a LinAlgError)
            lambda: sphere_from_mask(_box_mask((1, 1, 1)), np.eye(4)),
            r"1 voxel\(s\), 1x1x1 voxels across, is too thin",
        ),
        (  # one slice of a volume: no surface encloses it
            lambda: cylinder_from_mask(_box_mask((6, 1, 6)), np.eye(4)),
            r"6x1x6 voxels across, is too thin",
        ),
    ],
)
def test_bad_input(call, message):
    with pytest.raises(InputError, match=message):
        call()


def test_sphere_like_surface_has_poles_and_encloses_the_mask():
    from modalmotion.imaging.surface import sphere_from_mask

    mask, affine = ellipsoid_mask(
        (1.0, 1.0, 1.0), (72, 72, 72), (15.0, 18.0, 32.0), 0.4
    )
    surf = sphere_from_mask(mask, affine, grid=(24, 48))
    rings = surf.nodes.reshape(24, 48, 3)
    assert np.ptp(rings[0], axis=0).max() < 1e-9  # ring 0: the apex pole
    assert np.ptp(rings[-1], axis=0).max() < 1e-9  # last ring: the base pole
    assert surf.volume() == pytest.approx(mask.sum(), rel=0.03)
    # the poles sit at the ends of the 32 mm semi-axis
    assert np.linalg.norm(rings[0, 0] - rings[-1, 0]) == pytest.approx(64.0, abs=2.0)


def test_a_pole_ring_has_one_normal_however_it_opens_or_folds():
    """Each pole node's own normal is its sector's: tilted, and over where it folds.

    A closed surface (``sphere_from_mask``) gives every node of a pole ring
    the normal of the pole's whole fan, at its start and after its ring has
    opened to a millimetre with its nodes shuffled (folded sectors); an open
    tube's end rings keep their own normals, and ``with_nodes`` keeps the
    closure.
    """
    mask, affine = ellipsoid_mask(
        (1.0, 1.0, 1.0), (72, 72, 72), (15.0, 18.0, 32.0), 0.4
    )
    surf = sphere_from_mask(mask, affine, grid=(24, 48))
    assert surf.closed
    n0, n1 = surf.grid
    rng = np.random.default_rng(3)
    opened = surf.nodes.copy()
    for ring in (0, n0 - 1):
        opened[ring * n1 : (ring + 1) * n1] += rng.normal(0.0, 0.5, (n1, 3))
    for shape in (surf, surf.with_nodes(opened)):
        assert shape.closed
        normals = shape.normals()
        axis = surf.nodes[(n0 - 1) * n1] - surf.nodes[0]
        axis /= np.linalg.norm(axis)
        for ring, outward in ((0, -axis), (n0 - 1, axis)):
            pole = normals[ring * n1 : (ring + 1) * n1]
            assert_allclose(pole, np.broadcast_to(pole[0], pole.shape), atol=1e-12)
            assert pole[0] @ outward > 0.9  # along the long axis, outward
    # the same nodes as an open tube: the pole nodes' own sector normals
    plain = LatticeSurface(nodes=opened, grid=(n0, n1)).normals()[:n1]
    assert np.ptp(plain, axis=0).max() > 0.5
    tube = prism()
    assert not tube.closed
    ends = tube.normals()[: tube.grid[1]]
    assert np.ptp(ends[:, :2], axis=0).min() > 0.5  # each end node its own way


def test_stray_voxels_are_left_out_and_a_shell_is_refused():
    """A segmentation's island apart from the region: the same surface.

    The island moved the centroid and the axis (the nodes 0.5 mm off on this
    ellipsoid); a shell (the wall, not the cavity) gave a surface of zero
    volume, tracked without a word.
    """
    from modalmotion.imaging._masks import largest_region, regions

    mask, affine = ellipsoid_mask(
        (1.0, 1.0, 1.0), (48, 48, 56), (10.0, 12.0, 20.0), 0.4
    )
    island = mask.copy()
    island[1:4, 1:4, 1:4] = True  # 27 voxels in a corner
    island[46, 46, 54] = True  # one more, alone
    assert regions(island)[1] == 3
    assert_array_equal(largest_region(island), mask)
    for make in (sphere_from_mask, cylinder_from_mask):
        assert_allclose(
            make(island, affine).nodes, make(mask, affine).nodes, atol=1e-12
        )
    g = np.indices(mask.shape) - np.array(mask.shape)[:, None, None, None] / 2
    r = np.sqrt((g**2).sum(axis=0))
    shell = (r > 8) & (r < 14) & (g[2] < 0)  # half a hollow ball
    with pytest.raises(InputError, match="centroid lies outside it"):
        sphere_from_mask(shell, affine)


def test_plane_patch_over_a_sphere_seen_from_the_front():
    from modalmotion.imaging.surface import LatticePatch, plane_from_mask

    shape = np.array([40, 40, 40])
    affine = np.diag([1.0, 1.2, 0.9, 1.0])
    affine[:3, 3] = -(shape - 1) / 2 * np.diag(affine)[:3]
    idx = np.indices(shape).reshape(3, -1).T
    xyz = (idx * np.diag(affine)[:3] + affine[:3, 3]).reshape(*shape, 3)
    mask = np.linalg.norm(xyz, axis=-1) < 12
    patch = plane_from_mask(
        mask, affine, direction=(0, 1, 0), grid=(9, 9), extent=(-8, 8, -8, 8)
    )
    assert isinstance(patch, LatticePatch)
    assert patch.lattice.closed == (False, False)
    r = np.linalg.norm(patch.nodes, axis=1)
    assert np.abs(r - 12).max() < 0.5  # every ray inside the disc hits the sphere
    assert np.all(patch.nodes[:, 1] < 0)  # the side facing the viewer (at -y)
    n = patch.normals()
    assert np.all(np.einsum("ij,ij->i", n, patch.nodes / r[:, None]) > 0.95)  # outward
    assert patch.faces().shape == (2 * 8 * 8, 3)
    # the sphere over the 16 x 16 mm square: integral of R / sqrt(R^2 - u^2 - v^2)
    u = np.linspace(-8, 8, 801)
    uu, vv = np.meshgrid(u, u)
    exact = np.trapezoid(np.trapezoid(12 / np.sqrt(144 - uu**2 - vv**2), u), u)
    assert patch.area() == pytest.approx(exact, rel=0.02)


def _box_mask(size):
    m = np.zeros((12, 12, 12), dtype=bool)
    m[3 : 3 + size[0], 3 : 3 + size[1], 3 : 3 + size[2]] = True
    return m


def test_the_smallest_regions_still_give_a_surface():
    for size in [(2, 2, 2), (2, 3, 2), (2, 8, 8)]:
        surface = sphere_from_mask(_box_mask(size), np.eye(4))
        assert np.all(np.isfinite(surface.nodes))


@pytest.mark.parametrize("spacing", [(1.0, 1.0, 1.0), (0.5, 0.5, 2.0)])
def test_more_nodes_than_a_boundary_resolves_are_refused_up_front(spacing):
    """``--grid 2000x2000`` on an 8-voxel cube ran for minutes; now one line.

    The bound is the staircase boundary over (a tenth of the smallest
    voxel)^2: 6 faces of 8 x 8 voxels at 1 mm hold 38,400 nodes; grids well
    under it are built, over it refused, before any ray is cast.
    """
    from modalmotion.imaging.contour import contour_from_mask

    mask = np.zeros((20, 20, 20), dtype=bool)
    mask[6:14, 6:14, 6:14] = True
    affine = np.diag([*spacing, 1.0])
    faces = 2 * 64 * (spacing[1] * spacing[2] + spacing[0] * spacing[2])
    faces += 2 * 64 * spacing[0] * spacing[1]
    most = int(faces / (0.1 * min(spacing)) ** 2 * (1 + 1e-12))
    for build in (sphere_from_mask, cylinder_from_mask):
        assert build(mask, affine, grid=(24, 48)).nodes.shape == (24 * 48, 3)
        with pytest.raises(InputError, match=rf"at most {most:,} nodes"):
            build(mask, affine, grid=(400, 800))
    # a contour: the region's edges in its slice, mm over a tenth of a pixel
    square = mask[:, :, 10:11]
    length = 2 * 8 * (spacing[0] + spacing[1])
    nodes = int(length / (0.1 * min(spacing[:2])) * (1 + 1e-12))
    assert contour_from_mask(square, affine, n_nodes=64).nodes.shape == (64, 3)
    with pytest.raises(InputError, match=rf"n_nodes=5000 puts .* at most {nodes:,}"):
        contour_from_mask(square, affine, n_nodes=5000)


def test_holes_left_out_of_a_cavity_are_filled_but_not_a_walls_lumen():
    """Papillary muscles traced as tissue: a hole the rays would stop at."""
    g = np.indices((56, 56, 64)).transpose(1, 2, 3, 0) - [27.5, 27.5, 31.5]
    affine = np.diag([1.5, 1.5, 1.5, 1.0])
    cavity = np.linalg.norm(g * [1.0, 1.0, 0.6], axis=-1) < 15
    papillary = (np.hypot(g[..., 0] - 7, g[..., 1]) < 2.5) & (np.abs(g[..., 2]) < 8)
    speckled = cavity & ~papillary
    speckled[20, 30, 30] = False  # a voxel a threshold missed
    solid = sphere_from_mask(cavity, affine)
    assert_array_equal(sphere_from_mask(speckled, affine).nodes, solid.nodes)
    # the rays from the centroid would have stopped at the muscle's rim
    radius = np.linalg.norm(solid.nodes - solid.nodes.mean(axis=0), axis=1)
    assert radius.min() > 10 * 1.5
    # a closed wall round a lumen that holds the centroid is still refused
    wall = (np.linalg.norm(g, axis=-1) < 15) & (np.linalg.norm(g, axis=-1) > 10)
    with pytest.raises(InputError, match="centroid lies outside it"):
        sphere_from_mask(wall, affine)
    # a small hole at the centroid itself (a muscle, a missed voxel) too
    centre = tuple(np.rint(np.argwhere(cavity).mean(axis=0)).astype(int))
    pierced = cavity.copy()
    pierced[tuple(slice(c - 1, c + 2) for c in centre)] = False
    assert not pierced[centre]
    assert 0 < (cavity & ~pierced).sum() < 0.05 * cavity.sum()
    assert_array_equal(sphere_from_mask(pierced, affine).nodes, solid.nodes)
    # a lumen of about a twentieth of the wall still is one
    thick = (np.linalg.norm(g, axis=-1) < 15) & (np.linalg.norm(g, axis=-1) > 5.7)
    lumen = int((np.linalg.norm(g, axis=-1) <= 5.7).sum())
    assert 0.05 * thick.sum() < lumen < 0.07 * thick.sum()
    with pytest.raises(InputError, match="centroid lies outside it"):
        sphere_from_mask(thick, affine)
