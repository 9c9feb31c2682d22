"""3D edges and nearest-edge forces on planted spheres (known boundaries)."""

import numpy as np
import pytest
import scipy.ndimage as ndi
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from modalmotion import InputError
from modalmotion.imaging import (
    canny_edges,
    edge_map,
    heart_phantom,
    mask_boundary,
    smoothed_gradient,
)


def grid(shape, spacing):
    shape, spacing = np.asarray(shape), np.asarray(spacing, float)
    affine = np.diag([*spacing, 1.0])
    affine[:3, 3] = -(shape - 1) / 2 * spacing
    idx = np.indices(shape).reshape(3, -1).T
    xyz = (affine @ np.column_stack([idx, np.ones(len(idx))]).T).T[:, :3]
    return affine, xyz.reshape(*shape, 3)


@pytest.mark.parametrize(
    ("shape", "spacing"),
    [
        ((40, 40, 40), (1, 1, 1)),
        ((48, 48, 24), (1.0, 1.0, 2.0)),
        ((30, 40, 50), (1.5, 1.2, 0.9)),
    ],
)
def test_sphere_edges_lie_on_the_sphere(shape, spacing):
    affine, xyz = grid(shape, spacing)
    r = np.linalg.norm(xyz, axis=-1)
    radius = 11.0
    # partial-volume sphere (supersampled), then a little blur
    image = np.zeros(shape)
    for off in np.stack(np.meshgrid(*[[-0.25, 0.25]] * 3, indexing="ij"), -1).reshape(
        -1, 3
    ):
        image += np.linalg.norm(xyz + off * np.asarray(spacing), axis=-1) < radius
    image /= 8
    edges, grad = canny_edges(image, affine, sigma=1.0)
    err = np.abs(r[edges] - radius)
    assert err.mean() < 0.5 * min(spacing)
    assert err.max() < 1.5 * max(spacing)
    # thin: about one voxel layer (the sphere's area over the voxel face area)
    area = 4 * np.pi * radius**2
    assert edges.sum() < 2.5 * area / np.prod(spacing) ** (2 / 3)
    # the gradient points inward (toward the bright inside) on the edges
    directions = affine[:3, :3] / np.asarray(spacing)[None, :]
    g = grad[edges] @ directions.T
    assert np.all(np.einsum("ij,ij->i", g, xyz[edges]) < 0)


@pytest.mark.parametrize("planar", [False, True])
@pytest.mark.parametrize("sector", [False, True])
def test_the_shared_edge_map_is_canny_then_edge_map_to_the_bit(planar, sector):
    from modalmotion.imaging.edges import _canny_edge_map

    # without a valid mask the map reuses the suppression's samples along
    # the gradient; with one it computes its own (the suppression's
    # magnitude is masked at the border): either way the same numbers
    images, affine, _, _ = heart_phantom(frames=2, size=32, rng=1, noise=0.05)
    frame = images[..., 1][:, :, 16:17] if planar else images[..., 1]
    valid = None
    if sector:
        valid = np.zeros(frame.shape, dtype=bool)
        valid[3:-3, 2:-5] = True
    sigma = (1.2, 1.2, 1.2)
    edges, grad = canny_edges(frame, affine, sigma=sigma, valid=valid)
    before = edge_map(edges, affine, gradient=grad)
    after = _canny_edge_map(frame, affine, sigma=sigma, low=0.1, high=0.2, valid=valid)
    np.testing.assert_array_equal(after.edges, before.edges)
    np.testing.assert_array_equal(after.points, before.points)
    np.testing.assert_array_equal(after.normals, before.normals)
    assert len(after.points) > 50


def test_hysteresis_drops_weak_isolated_edges():
    affine, xyz = grid((40, 40, 40), (1, 1, 1))
    centre = np.array([8.0, 0.0, 0.0])
    strong = (np.linalg.norm(xyz - centre, axis=-1) < 6).astype(float)
    weak = 0.12 * (np.linalg.norm(xyz + np.array([10.0, 0.0, 0.0]), axis=-1) < 5)
    edges, _ = canny_edges(strong + weak, affine, sigma=1.0, low=0.05, high=0.5)
    near_weak = np.linalg.norm(xyz + np.array([10.0, 0.0, 0.0]), axis=-1) < 8
    assert edges[~near_weak].any()
    assert not edges[near_weak].any()


def test_forces_point_to_the_nearest_edge_voxel():
    affine, xyz = grid((24, 20, 16), (1.0, 1.5, 2.0))
    mask = np.linalg.norm(xyz, axis=-1) < 8
    boundary = mask_boundary(mask)
    emap = edge_map(boundary, affine)
    rng = np.random.default_rng(0)
    ijk = np.column_stack([rng.integers(0, n, 40) for n in mask.shape])
    points = xyz[ijk[:, 0], ijk[:, 1], ijk[:, 2]]
    targets = points + emap.force(points)
    edge_xyz = xyz[boundary]
    # brute force: the nearest edge voxel centre, in mm
    d = np.linalg.norm(points[:, None, :] - edge_xyz[None, :, :], axis=-1)
    assert_allclose(np.linalg.norm(targets - points, axis=1), d.min(axis=1), atol=1e-9)
    assert_allclose(
        emap.distance[ijk[:, 0], ijk[:, 1], ijk[:, 2]], d.min(axis=1), atol=1e-9
    )


def test_polarity_keeps_the_boundary_of_the_right_side():
    # a bright shell: the inner boundary's gradient points outward, the outer's inward
    affine, xyz = grid((40, 40, 40), (1, 1, 1))
    r = np.linalg.norm(xyz, axis=-1)
    image = ndi.gaussian_filter(((r > 7) & (r < 13)).astype(float), 0.7)
    edges, grad = canny_edges(image, affine, sigma=1.0)
    emap = edge_map(edges, affine, gradient=grad)
    u = np.array([[1.0, 0, 0]])
    inside_wall = 10.5 * u  # nearer the outer boundary at 13 than the inner one at 7
    keep_inner = emap.force(inside_wall, normals=u, polarity="along")
    keep_outer = emap.force(inside_wall, normals=u, polarity="against")
    assert np.allclose(keep_inner, 0.0)  # its nearest edge is the outer one: excluded
    assert keep_outer[0, 0] > 1.0


def test_phantom_endocardium_is_found():
    images, affine, _, truth = heart_phantom(frames=2, size=48, noise=0.03, rng=2)
    edges, _ = canny_edges(images[..., 0], affine, sigma=1.5, low=0.15, high=0.3)
    emap = edge_map(edges, affine)
    endo = truth.endocardium[0, 2:-2].reshape(-1, 3)  # away from apex and base rim
    dist = np.linalg.norm(emap.force(endo), axis=1)
    assert np.median(dist) < 0.5 * float(np.diag(affine)[0])


@settings(max_examples=25, deadline=None)
@given(
    shape=st.tuples(st.integers(1, 12), st.integers(1, 12), st.integers(1, 12)),
    spacing=st.tuples(*[st.floats(0.3, 3.0)] * 3),
    sigma=st.floats(0.3, 4.0),
    seed=st.integers(0, 1000),
)
def test_smoothed_gradient_is_scipys_smoothing_and_derivatives(
    shape, spacing, sigma, seed
):
    """The shared passes against ``gaussian_filter`` with ``order``, axis by axis."""
    image = np.random.default_rng(seed).normal(size=shape)
    affine = np.diag([*spacing, 1.0])
    smoothed, gradient = smoothed_gradient(image, affine, sigma=sigma)
    vox = sigma / np.asarray(spacing)
    assert_allclose(smoothed, ndi.gaussian_filter(image, vox), rtol=0, atol=1e-12)
    for axis in range(3):
        order = tuple(int(axis == b) for b in range(3))
        want = ndi.gaussian_filter(image, vox, order=order) / spacing[axis]
        assert_allclose(gradient[..., axis], want, rtol=0, atol=1e-12)
    # Canny given that gradient finds the edges it finds on its own (where it
    # takes this sigma: not beyond the image's extent)
    extent = np.array(shape) * np.array(spacing)
    assume(np.all((sigma <= extent) | (np.array(shape) == 1)))
    edges, grad = canny_edges(image, affine, sigma=sigma, gradient=gradient)
    alone, grad_alone = canny_edges(image, affine, sigma=sigma)
    np.testing.assert_array_equal(edges, alone)
    assert_allclose(grad, grad_alone, rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: canny_edges(np.zeros((4, 4)), np.eye(4)), r"must be 3D"),
        (
            lambda: canny_edges(
                np.zeros((4, 4, 4)), np.eye(4), gradient=np.zeros((4, 4, 4))
            ),
            r"gradient of shape \(4, 4, 4\) must be",
        ),
        (lambda: smoothed_gradient(np.zeros((4, 4, 4)), np.eye(4), sigma=0), r"sigma"),
        (lambda: canny_edges(np.full((4, 4, 4), np.nan), np.eye(4)), r"NaN"),
        (
            lambda: canny_edges(np.zeros((4, 4, 4)), np.eye(4), low=0.5, high=0.2),
            r"low=0\.5",
        ),
        (lambda: mask_boundary(np.zeros((4, 4, 4))), r"empty or all foreground"),
        (lambda: mask_boundary(np.ones((4, 4, 4))), r"empty or all foreground"),
        (lambda: edge_map(np.zeros((4, 4, 4), bool), np.eye(4)), r"no edge voxels"),
    ],
)
def test_bad_input(call, message):
    with pytest.raises(InputError, match=message):
        call()


@pytest.mark.parametrize("offset", [0.0, 0.23, -0.41, 0.5])
def test_subvoxel_edge_points_find_a_planted_plane(offset):
    # a blurred step at x = offset (voxels): edge points at the step, normals along x
    affine, xyz = grid((24, 12, 12), (1.0, 1.0, 1.0))
    image = np.zeros(xyz.shape[:3])
    sub = (np.arange(8) + 0.5) / 8 - 0.5
    for s in sub:  # partial volume along x
        image += (xyz[..., 0] + s < offset) / len(sub)
    edges, grad = canny_edges(image, affine, sigma=1.0)
    emap = edge_map(edges, affine, gradient=grad)
    inner = np.all(np.abs(emap.points[:, 1:]) < 3, axis=1)
    assert_allclose(emap.points[inner, 0], offset, atol=0.05)
    assert_allclose(emap.normals[inner], [[-1.0, 0.0, 0.0]] * inner.sum(), atol=1e-6)


@settings(max_examples=25, deadline=None)
@given(
    start=st.tuples(*[st.floats(-4.0, 4.0)] * 3),
    direction=st.tuples(*[st.floats(-1.0, 1.0)] * 3),
    metric=st.sampled_from(["point", "plane"]),
)
def test_force_is_continuous(start, direction, metric):
    affine, xyz = grid((24, 24, 24), (1.0, 1.2, 0.9))
    r = np.linalg.norm(xyz, axis=-1)
    edges, grad = canny_edges(ndi.gaussian_filter((r < 7).astype(float), 0.7), affine)
    emap = edge_map(edges, affine, gradient=grad)
    d = np.asarray(direction)
    if np.linalg.norm(d) < 1e-3:
        d = np.array([1.0, 0.0, 0.0])
    t = np.linspace(0.0, 1.0, 401)[:, None]
    path = np.asarray(start) + t * d / np.linalg.norm(d)
    f = emap.force(path, metric=metric)
    # steps of 2.5e-3 mm: a jump would show as a change of a voxel's size
    assert np.abs(np.diff(f, axis=0)).max() < 0.1


def test_linear_force_matches_force():
    affine, xyz = grid((20, 20, 20), (1.0, 1.0, 1.0))
    r = np.linalg.norm(xyz, axis=-1)
    edges, grad = canny_edges((r < 6).astype(float), affine)
    emap = edge_map(edges, affine, gradient=grad)
    pts = np.random.default_rng(3).uniform(-5, 5, (30, 3))
    a, b = emap.linear_force(pts, metric="plane")
    assert_allclose(
        np.einsum("nab,nb->na", a, pts), b - emap.force(pts, metric="plane")
    )
    assert_allclose(a, a.transpose(0, 2, 1))
    assert np.all(np.linalg.eigvalsh(a) > -1e-12)  # positive semi-definite


@pytest.mark.parametrize("metric", ["point", "plane"])
@pytest.mark.parametrize("polarity", ["any", "along", "against"])
def test_linear_force_is_the_blend_of_the_corners_projected_pulls(metric, polarity):
    """``A``, ``b`` against the definition, point by point and corner by corner.

    Each of the 8 voxels around a point pulls toward its nearest edge point
    ``e`` (brute force over the edge points from the voxel centre) through
    ``P = n n^T + w (I - n n^T)`` (``I`` for ``point``), ``w`` the blend of
    the tangential offset, with its trilinear weight; edges of the excluded
    polarity do not pull.
    """
    affine, xyz = grid((20, 22, 18), (1.0, 1.2, 0.9))
    r = np.linalg.norm(xyz * [1.0, 0.8, 1.1], axis=-1)
    edges, grad = canny_edges(ndi.gaussian_filter((r < 6).astype(float), 0.7), affine)
    emap = edge_map(edges, affine, gradient=grad)
    rng = np.random.default_rng(7)
    pts = rng.uniform(-7, 7, (15, 3))
    normals = rng.normal(size=(15, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    a, b = emap.linear_force(pts, normals=normals, polarity=polarity, metric=metric)
    h = np.linalg.norm(affine[:3, :3], axis=0).max()
    for p, normal, a_p, b_p in zip(pts, normals, a, b, strict=True):
        vox = np.linalg.solve(affine[:3, :3], p - affine[:3, 3])
        low = np.floor(vox).astype(int)
        want_a, want_b = np.zeros((3, 3)), np.zeros(3)
        for corner in np.ndindex(2, 2, 2):
            ijk = low + corner
            weight = np.prod(np.where(corner, vox - low, 1 - (vox - low)))
            centre = affine[:3, :3] @ ijk + affine[:3, 3]
            k = np.argmin(np.linalg.norm(emap.points - centre, axis=1))
            e, n = emap.points[k], emap.normals[k]
            if polarity != "any" and (n @ normal > 0) != (polarity == "along"):
                continue
            proj = np.eye(3)
            if metric == "plane":
                d = e - p
                t = np.linalg.norm(d - (d @ n) * n)
                w = np.clip((t - h) / h, 0.0, 1.0) ** 2
                proj = np.outer(n, n) + w * (np.eye(3) - np.outer(n, n))
            want_a += weight * proj
            want_b += weight * proj @ e
        assert_allclose(a_p, want_a, atol=1e-12)
        assert_allclose(b_p, want_b, atol=1e-10)


def test_prefetched_nearest_edges_give_the_same_forces():
    """A map whose lookups were done beforehand pulls as a fresh one does."""
    affine, xyz = grid((24, 24, 24), (1.0, 1.2, 0.9))
    r = np.linalg.norm(xyz, axis=-1)
    edges, grad = canny_edges(ndi.gaussian_filter((r < 7).astype(float), 0.7), affine)
    rng = np.random.default_rng(4)
    points = rng.normal(size=(50, 3)) * 5
    fresh = edge_map(edges, affine, gradient=grad)
    warm = edge_map(edges, affine, gradient=grad)
    warm.prefetch(points[:30] + 0.2)  # some of the voxels, not all
    for metric in ("point", "plane"):
        for got, want in zip(
            warm.linear_force(points, metric=metric),
            fresh.linear_force(points, metric=metric),
            strict=True,
        ):
            assert_allclose(got, want, rtol=0, atol=1e-12)
    with pytest.raises(InputError, match=r"points of shape \(3,\)"):
        warm.prefetch(np.zeros(3))


def _shells(size=48, voxel=1.0):
    """Blood (250) in a 9 mm myocardium (100) in lung (-800): CT-like HU."""
    affine = np.diag([voxel, voxel, voxel, 1.0])
    affine[:3, 3] = -0.5 * (size - 1) * voxel
    idx = np.indices((size,) * 3).reshape(3, -1).T @ affine[:3, :3].T + affine[:3, 3]
    r = np.linalg.norm(idx, axis=1).reshape((size,) * 3)
    image = np.where(r < 12.0, 250.0, np.where(r < 21.0, 100.0, -800.0))
    image = ndi.gaussian_filter(image, 0.6 / voxel)
    image += 25.0 * np.random.default_rng(0).standard_normal(image.shape)
    # the tracked boundary: the inner sphere, 400 points on it
    k = np.arange(400) + 0.5
    theta, phi = np.arccos(1 - 2 * k / 400), np.pi * (1 + 5**0.5) * k
    ring = np.c_[
        np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)
    ]
    return image, affine, 12.0 * ring


def test_a_weaker_tracked_boundary_sets_the_hysteresis_scale():
    """The lung's edge 6x the endocardium's: without the fraction it is lost."""
    from modalmotion.imaging.edges import BOUNDARY_SCALE, boundary_fraction

    image, affine, boundary = _shells()
    fraction = boundary_fraction(image, affine, boundary, sigma=1.5)
    assert 0.3 < fraction < 0.8  # 3x the inner edge's share of the largest
    points = {}
    for name, f in (("largest", None), ("boundary", fraction)):
        edges, _ = canny_edges(image, affine, sigma=1.5, low=0.1, high=0.25, fraction=f)
        x = np.argwhere(edges) @ affine[:3, :3].T + affine[:3, 3]
        points[name] = np.linalg.norm(x, axis=1)
    inner = {k: int((np.abs(r - 12.0) < 1.0).sum()) for k, r in points.items()}
    outer = {k: int((np.abs(r - 21.0) < 1.0).sum()) for k, r in points.items()}
    assert inner["largest"] < 0.1 * inner["boundary"]
    assert outer["largest"] == pytest.approx(outer["boundary"], rel=0.05)
    # where the tracked boundary is the strongest edge the scale is the largest
    assert boundary_fraction(image, affine, 21.0 * boundary / 12.0, sigma=1.5) == 1.0
    assert BOUNDARY_SCALE > 1.0
