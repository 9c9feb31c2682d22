"""2D+time: a closed lattice contour tracked through a short-axis phantom slice."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from modalmotion import InputError
from modalmotion.core import Lattice
from modalmotion.imaging import HeartPhantom, heart_phantom
from modalmotion.imaging.contour import LatticeContour, contour_from_mask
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
