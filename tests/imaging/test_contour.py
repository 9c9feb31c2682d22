"""2D+time: a closed lattice contour tracked through a short-axis phantom slice."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from modalmotion import InputError
from modalmotion.core import Lattice
from modalmotion.imaging import HeartPhantom, heart_phantom
from modalmotion.imaging.contour import (
    LatticeContour,
    contour_from_mask,
    polygon_mask,
)
from modalmotion.imaging.pipeline import track


def disc(radius, shape=(48, 48), spacing=(1.0, 1.2), centre=(2.0, -3.0)):
    affine = np.diag([*spacing, 1.0, 1.0])
    affine[:2, 3] = -(np.array(shape) - 1) / 2 * spacing
    idx = np.indices(shape).reshape(2, -1).T
    xy = idx * spacing + affine[:2, 3]
    r = np.linalg.norm(xy - centre, axis=1).reshape(shape)
    return r, affine


def test_contour_geometry():
    psi = 2 * np.pi * np.arange(200) / 200
    nodes = np.column_stack([5 * np.cos(psi), 5 * np.sin(psi), np.full(200, 7.0)])
    c = LatticeContour(nodes=nodes, plane_normal=np.array([0.0, 0.0, 1.0]))
    assert c.area() == pytest.approx(np.pi * 25, rel=1e-3)
    assert c.length() == pytest.approx(2 * np.pi * 5, rel=1e-3)
    assert_allclose(c.normals(), nodes * [1, 1, 0] / 5, atol=1e-12)  # outward
    assert c.lattice == Lattice.chain(200, closed=True)


@pytest.mark.parametrize("radius", [6.0, 11.5])
def test_contour_from_mask_finds_the_disc(radius):
    r, affine = disc(radius)
    c = contour_from_mask(r < radius, affine, n_nodes=48)
    centre = np.array([2.0, -3.0])
    dist = np.linalg.norm(c.nodes[:, :2] - centre, axis=1)
    assert np.abs(dist - radius).max() < 0.6
    assert_allclose(c.nodes[:, 2], 0.0)
    assert np.all(
        np.einsum("ij,ij->i", c.normals()[:, :2], c.nodes[:, :2] - centre) > 0
    )


def test_bad_contour_masks():
    r, affine = disc(5.0)
    with pytest.raises(InputError, match=r"must be \(X, Y\) or \(X, Y, 1\)"):
        contour_from_mask(np.zeros((4, 4, 3), bool), affine)
    with pytest.raises(InputError, match=r"empty or all foreground"):
        contour_from_mask(np.zeros((8, 8), bool), affine)
    ring = (r > 3) & (r < 6)
    with pytest.raises(InputError, match=r"centroid lies outside"):
        contour_from_mask(ring, affine)
    # two pixels: their centroid lay between them ("outside", star-shaped)
    pair = np.zeros((8, 8), bool)
    pair[4, 3:5] = True
    with pytest.raises(InputError, match=r"has 2 pixels; give a region of at least 9"):
        contour_from_mask(pair, affine)
    square = np.zeros((8, 8), bool)
    square[3:6, 3:6] = True
    assert len(contour_from_mask(square, affine, n_nodes=12).nodes) == 12
    # a stray pixel apart from the region: the same outline
    stray = r < 5.0
    stray[0, 0] = True
    assert_allclose(
        contour_from_mask(stray, affine).nodes,
        contour_from_mask(r < 5.0, affine).nodes,
        atol=1e-12,
    )


def test_polygons_crossing_themselves_are_refused_and_repeated_points_kept():
    from modalmotion.imaging.contour import contour_from_polygon, polygon_crosses

    eight = [[15.0, 15.0], [30.0, 30.0], [30.0, 15.0], [15.0, 30.0]]
    assert polygon_crosses(eight)
    with pytest.raises(InputError, match="polygon crosses itself"):
        contour_from_polygon(eight, np.eye(4))
    psi = np.linspace(0, 2 * np.pi, 20, endpoint=False)
    circle = np.column_stack((20 + 7 * np.cos(psi), 20 + 7 * np.sin(psi)))
    repeated = np.vstack((circle[:5], circle[[4, 4]], circle[5:]))
    assert not polygon_crosses(circle)
    assert not polygon_crosses(repeated)
    a = contour_from_polygon(circle, np.eye(4), n_nodes=40)
    b = contour_from_polygon(repeated, np.eye(4), n_nodes=40)
    assert_allclose(a.nodes, b.nodes, atol=1e-9)


def true_area(phantom, z, phase):
    g = phantom.shape_at(phase)
    zz = z - g["shift"]
    if zz > g["z_base"]:
        return 0.0
    return np.pi * g["a"] ** 2 * max(0.0, 1 - (zz / g["c"]) ** 2)


@pytest.mark.slow
def test_short_axis_slice_is_tracked():
    frames = 10
    images, affine, mask0, _ = heart_phantom(frames=frames, size=64, rng=0)
    k = 26  # a mid-ventricular slice
    z = float((affine @ [0, 0, k, 1])[2])
    plane = affine.copy()
    plane[:3, 3] = (affine @ [0, 0, k, 1])[:3]
    start = contour_from_mask(mask0[:, :, k], plane, n_nodes=64)
    out = list(track((images[:, :, k : k + 1, t] for t in range(frames)), plane, start))
    p = HeartPhantom()
    voxel = 2.25
    for t, done in enumerate(out):
        g = p.shape_at(t / frames)
        radius = np.sqrt(true_area(p, z, t / frames) / np.pi)
        centre_dist = np.linalg.norm(done.fit.surface.nodes[:, :2], axis=1)
        assert np.abs(centre_dist - radius).mean() < 0.5 * voxel, (t, g)
    areas = np.array([d.fit.surface.area() for d in out])
    truth = np.array([true_area(p, z, t / frames) for t in range(frames)])
    fac = 1 - areas.min() / areas.max()
    assert fac == pytest.approx(1 - truth.min() / truth.max(), abs=0.03)


def _oblique_plane():
    from scipy.spatial.transform import Rotation

    a = np.eye(4)
    turn = Rotation.from_euler("xyz", [35, -20, 50], degrees=True).as_matrix()
    a[:3, :3] = turn @ np.diag([0.8, 0.8, 6.0])  # a cine MR long-axis slice
    a[:3, 3] = [-40.0, 20.0, 15.0]
    return a


def test_polygons_on_an_oblique_plane_are_where_they_were_drawn():
    from scipy.spatial import cKDTree

    from modalmotion.imaging.contour import contour_from_polygon, in_plane

    a = _oblique_plane()
    pixels = np.array(
        [[30.3, 30.6, 0], [60.7, 32.2, 0], [62.4, 70.9, 0], [28.1, 66.3, 0]]
    )
    drawn = pixels @ a[:3, :3].T + a[:3, 3]  # world (x, y, z), in the plane
    assert_allclose(in_plane(drawn, a), drawn, atol=1e-9)
    # off the plane along its normal: projected back onto it
    normal = np.cross(a[:3, 0], a[:3, 1])
    normal /= np.linalg.norm(normal)
    assert_allclose(in_plane(drawn + 2.5 * normal, a), drawn, atol=1e-9)
    # (x, y) alone: the plane's points with those x and y
    assert_allclose(in_plane(drawn[:, :2], a), drawn, atol=1e-9)
    c = contour_from_polygon(drawn.tolist(), a, n_nodes=40)
    t = np.linspace(0.0, 1.0, 400, endpoint=False)[:, None]
    outline = np.concatenate(
        [drawn[k] + t * (drawn[(k + 1) % 4] - drawn[k]) for k in range(4)]
    )
    # dropping z and projecting (x, y, 0) along the normal put nodes 23 mm off
    assert cKDTree(outline).query(c.nodes)[0].max() < 0.1
    # the mask of the pixels drawn (but for a centre on the outline, which
    # rounding puts on either side)
    from skimage.draw import polygon2mask

    inside = polygon2mask((80, 80), pixels[:, :2])[:, :, None]
    for points in (drawn, drawn[:, :2]):
        assert (polygon_mask(points, (80, 80, 1), a) != inside).sum() <= 2


def test_points_x_y_on_a_plane_parallel_to_z_are_refused():
    from modalmotion.imaging.contour import contour_from_polygon, in_plane

    coronal = np.eye(4)[:, [0, 2, 1, 3]]  # the image plane spans world x and z
    square = [[10.0, 10.0], [20.0, 10.0], [20.0, 20.0], [10.0, 20.0]]
    with pytest.raises(InputError, match=r"nearly parallel to world z.*\(x, y, z\)"):
        contour_from_polygon(square, coronal)
    with pytest.raises(InputError, match="nearly parallel to world z"):
        polygon_mask(square, (30, 30, 1), coronal)
    # an axial image: (x, y) and (x, y, any z) both land on its plane, exactly
    axial = np.diag([0.5, 0.5, 1.0, 1.0])
    axial[:3, 3] = [-3.0, 4.0, 7.25]
    flat = in_plane(np.array(square), axial)
    assert np.array_equal(flat[:, :2], square)
    assert np.all(flat[:, 2] == 7.25)
    lifted = np.column_stack((square, [0.0, -3.0, 12.0, 7.25]))
    assert np.array_equal(in_plane(lifted, axial), flat)
    with pytest.raises(InputError, match=r"points of shape \(4, 1\) must be"):
        in_plane(np.ones((4, 1)), axial)
    flat_affine = np.diag([1.0, 0.0, 1.0, 1.0])  # no second voxel axis
    with pytest.raises(InputError, match="do not span a plane"):
        in_plane(np.array(square), flat_affine)


def test_a_hole_left_out_of_a_2d_cavity_is_filled():
    r, affine = disc(12.0)
    cavity = r < 12.0
    hole = np.zeros_like(cavity)
    hole[30:33, 22:25] = True  # off the centroid, inside the region
    assert (cavity & hole).sum() == 9
    a = contour_from_mask(cavity, affine)
    b = contour_from_mask(cavity & ~hole, affine)
    assert_allclose(b.nodes, a.nodes, atol=0.0)
    # a hole at the centroid itself, a few pixels of the disc's hundreds
    centre = np.rint(np.argwhere(cavity).mean(axis=0)).astype(int)
    pierced = cavity.copy()
    pierced[centre[0] - 1 : centre[0] + 2, centre[1] - 1 : centre[1] + 2] = False
    assert (cavity & ~pierced).sum() == 9
    assert_allclose(contour_from_mask(pierced, affine).nodes, a.nodes, atol=0.0)
    # a ring round a lumen is refused
    ring = cavity & (r > 6.0)
    with pytest.raises(InputError, match="centroid lies outside it"):
        contour_from_mask(ring, affine)
