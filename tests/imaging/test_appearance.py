"""The appearance term (patch matching) and the tracking confidence."""

import numpy as np
import pytest
import scipy.ndimage as ndi
from numpy.testing import assert_allclose

from modalmotion.imaging import heart_phantom, sphere_from_mask
from modalmotion.imaging.appearance import appearance_map, patch_ncc
from modalmotion.imaging.contour import LatticeContour, polygon_mask
from modalmotion.imaging.pipeline import TrackingSettings, track
from modalmotion.imaging.quality import (
    band_contrast,
    band_measures,
    frame_quality,
    self_intersects,
    turned_area_fraction,
    wrong_side_fraction,
)


def texture(shape, seed):
    rng = np.random.default_rng(seed)
    return ndi.gaussian_filter(rng.standard_normal(shape), 1.5)


def solve_translation(amap, nodes, iterations=8):
    """Gauss-Newton on the appearance term alone, node by node."""
    x = nodes.copy()
    for _ in range(iterations):
        a, b = amap.linear_force(x)  # rank 2 in a plane: hold z by a tiny spring
        x = np.linalg.solve(a + 1e-6 * np.eye(3), (b + 1e-6 * x)[..., None])[..., 0]
    return x


@pytest.mark.parametrize("planar", [True, False], ids=["2D", "3D"])
def test_patch_matching_recovers_a_known_shift(planar):
    shape = (60, 60, 1) if planar else (40, 40, 40)
    affine = np.diag([0.8, 0.8, 1.0 if planar else 1.2, 1.0])
    affine[:3, 3] = [5.0, -3.0, 2.0]
    base = texture(shape, 3)
    shift_mm = np.array([1.1, -0.7, 0.0 if planar else 0.9])
    shift_vox = shift_mm / np.diag(affine)[:3]
    moved = ndi.shift(base, shift_vox, order=3, mode="nearest")
    centre = affine[:3, :3] @ (np.array(shape) / 2) + affine[:3, 3]
    rng = np.random.default_rng(0)
    spread = np.array([8.0, 8.0, 0.0 if planar else 6.0])
    nodes = centre + rng.uniform(-1, 1, (12, 3)) * spread
    if planar:
        nodes[:, 2] = affine[2, 3]
    amap = appearance_map(base, affine, nodes, moved, affine, radius=3.0, sigma=0.5)
    found = solve_translation(amap, nodes)
    assert_allclose(found - nodes, np.broadcast_to(shift_mm, nodes.shape), atol=0.08)
    assert np.all(amap.ncc(found) > 0.97)
    assert np.median(amap.ncc(nodes)) < np.median(amap.ncc(found))


@pytest.mark.parametrize("planar", [True, False], ids=["2D", "3D"])
def test_the_linear_force_equals_its_sums_over_the_patch_in_float64(planar):
    """A = sum_k w g g^T and b = A x - sum_k w g (I_t - T), by point samples.

    Over the patch's samples in 2D, its body-centred half in 3D. The
    reference samples the current frame and its np.gradient in world axes
    point by point (``sample``, float64), independent of the float32 stacked
    channels and the batched product of the term; an oblique affine.
    """
    from modalmotion.imaging._sampling import sample

    shape = (50, 46, 1) if planar else (30, 28, 26)
    rot = np.eye(3)
    if not planar:
        c, s_ = np.cos(0.3), np.sin(0.3)
        rot = np.array([[c, -s_, 0.0], [s_, c, 0.0], [0.0, 0.0, 1.0]])
    affine = np.eye(4)
    affine[:3, :3] = rot @ np.diag([0.9, 1.1, 1.0 if planar else 1.3])
    affine[:3, 3] = [4.0, -2.0, 1.0]
    previous, current = texture(shape, 5), texture(shape, 6)
    centre = affine[:3, :3] @ (np.array(shape) / 2) + affine[:3, 3]
    rng = np.random.default_rng(1)
    nodes = centre + rng.uniform(-1, 1, (9, 3)) * (6.0, 6.0, 0.0 if planar else 4.0)
    if planar:
        nodes[:, 2] = affine[2, 3]
    amap = appearance_map(previous, affine, nodes, current, affine, radius=2.5)
    x = nodes + rng.normal(0.0, 0.4, nodes.shape) * (1, 1, 0 if planar else 1)
    a, b = amap.linear_force(x)

    spacing = np.linalg.norm(affine[:3, :3], axis=0)
    img = amap.image
    grad_vox = [
        np.gradient(img, axis=i) / spacing[i] if img.shape[i] > 1 else 0 * img
        for i in range(3)
    ]
    axes = affine[:3, :3] / spacing[None, :]  # voxel-axis unit vectors (columns)
    # in 3D the force samples the patch's body-centred half: voxel steps of
    # even sum (in 2D every sample)
    steps = np.rint(np.linalg.solve(affine[:3, :3], amap.offsets.T).T).astype(int)
    keep = np.ones(len(steps), bool) if planar else steps.sum(axis=1) % 2 == 0
    assert planar or 0.4 < keep.mean() < 0.6
    where = x[:, None, :] + amap.offsets[keep][None]  # (N, K, 3)
    g_vox = np.stack([sample(gv, affine, where) for gv in grad_vox], -1)
    g = g_vox @ axes.T
    residual = sample(img, affine, where) - amap.template[:, keep]
    w = amap.weights[:, keep]
    a_ref = np.einsum("nk,nki,nkj->nij", w, g, g) / amap.scale
    pull = -np.einsum("nk,nki,nk->ni", w, g, residual) / amap.scale
    b_ref = np.einsum("nij,nj->ni", a_ref, x) + pull
    assert_allclose(a, a_ref, rtol=1e-5, atol=1e-6 * np.abs(a_ref).max())
    assert_allclose(b - np.einsum("nij,nj->ni", a, x), pull, rtol=1e-4, atol=1e-5)
    assert_allclose(b, b_ref, rtol=1e-5, atol=1e-5 * np.abs(b_ref).max())


def test_patch_ncc_is_one_for_affine_copies_and_zero_for_flat():
    rng = np.random.default_rng(1)
    a = rng.random((3, 20))
    w = np.ones((3, 20))
    assert_allclose(patch_ncc(a, 2 * a + 5, w), 1.0)
    assert_allclose(patch_ncc(a, np.ones((3, 20)), w), 0.0)


def test_samples_outside_the_valid_region_carry_no_weight():
    shape = (40, 40, 1)
    img = texture(shape, 4)
    valid = np.zeros(shape, bool)
    valid[:20] = True
    nodes = np.array([[10.0, 20.0, 0.0], [30.0, 20.0, 0.0]])
    amap = appearance_map(img, np.eye(4), nodes, img, np.eye(4), valid=valid)
    assert amap.weights[0].sum() > 0
    assert amap.weights[1].sum() == 0


def test_contour_crossing_is_detected():
    psi = 2 * np.pi * np.arange(16) / 16
    circle = np.column_stack((10 * np.cos(psi), 10 * np.sin(psi), np.zeros(16)))
    contour = LatticeContour(nodes=circle, plane_normal=np.array([0.0, 0.0, 1.0]))
    assert not self_intersects(contour, contour)
    bow = circle.copy()
    bow[[3, 11]] = bow[[11, 3]]  # two nodes swapped across: the outline crosses
    assert self_intersects(contour.with_nodes(bow), contour)


def test_surface_fold_is_detected():
    _, affine, mask0, _ = heart_phantom(size=32, frames=2, rng=0)
    surface = sphere_from_mask(mask0, affine)
    assert not self_intersects(surface, surface)
    rings = surface.nodes.reshape(24, 48, 3).copy()
    rings[4:20, [10, 11]] = rings[4:20, [11, 10]]  # a strip folded over itself
    x = rings.reshape(-1, 3)
    assert self_intersects(surface.with_nodes(x), surface)


def test_a_pole_turned_inside_out_is_a_self_intersection():
    """The base's inner rings passed through the axis, faces and normals turned.

    What the tracker did at end-systole before its pole term (0.5-1.9 % of
    the area): the cap's rings all moved inward by about its rim's shrinking, so the
    innermost cross the axis; each face turns with its vertices' normals, so
    the local fold test passed it. Against the reference's faces (after the
    best rotation, which a large rotation of the whole does not change)
    it is turned.
    """
    from scipy.spatial.transform import Rotation

    _, affine, mask0, _ = heart_phantom(size=48, frames=2, rng=0)
    surface = sphere_from_mask(mask0, affine)
    x = surface.nodes.reshape(24, 48, 3).copy()
    axis = x[-1, 0] - x[0, 0]
    axis /= np.linalg.norm(axis)
    centre = x[-1, 0]
    for ring in range(19, 24):  # the flat base cap, radii 17 mm to 0
        radial = x[ring] - centre - np.outer((x[ring] - centre) @ axis, axis)
        r = np.linalg.norm(radial, axis=1, keepdims=True)
        unit = np.divide(radial, r, out=np.zeros_like(radial), where=r > 1e-9)
        x[ring] -= 10.0 * unit  # inward by 10 mm, through the axis where r < 10
    turned = surface.with_nodes(x.reshape(-1, 3))
    assert turned_area_fraction(turned, surface) > 0.005
    assert self_intersects(turned, surface)
    spun = Rotation.from_euler("xyz", [80, -40, 120], degrees=True)
    assert turned_area_fraction(
        surface.with_nodes(spun.apply(np.array(surface.nodes)) + 5.0), surface
    ) == pytest.approx(0.0)
    assert not self_intersects(
        surface.with_nodes(spun.apply(np.array(surface.nodes))), surface
    )


def _quality(**changes):
    """:func:`frame_quality` of a steady frame, with some measures changed."""
    measures = {
        "contrast": 0.5,
        "contrast_typical": 0.5,
        "ncc": 0.8,
        "ncc_history": [0.8, 0.82],
        "intersecting": False,
        "size": 100.0,
        "size_before": 98.0,
    }
    return frame_quality(**(measures | changes))


def test_frame_quality_combines_the_measures():
    ok = _quality()
    assert not ok.flagged
    assert ok.confidence == pytest.approx(0.5 / 0.5 * min(1.0, 0.8 / 0.81))
    noise = _quality(contrast=0.45, ncc=0.05)
    assert noise.flagged
    assert noise.reasons == ("image mismatch",)
    jump = _quality(
        ncc=None, ncc_history=[], intersecting=True, size=300.0, size_before=100.0,
        largest=300.0,
    )  # fmt: skip
    assert jump.reasons == ("self-intersecting", "size jump 67 %")


@pytest.mark.parametrize(
    ("far", "first", "voxel", "radius", "flagged"),
    [
        (1.4, 0.29, 1.0, 0.0, True),  # the lost apex: 4.8 times, over a voxel
        (1.4, 0.29, 1.0, 31.0, True),  # the same: 3 % of 31 mm under a voxel
        (0.71, 0.38, 1.0, 0.0, False),  # a good track on coarse voxels: 1.9 times
        (0.9, 0.2, 1.0, 0.0, False),  # 4.5 times, under a voxel
        (2.9, 1.0, 1.0, 0.0, False),  # a first frame a voxel off: 2.9 times
        (3.5, 1.1, 1.0, 0.0, False),  # a first frame off its edges: not judged
        (20.0, 12.7, 0.51, 0.0, False),  # the real echo clip's worst frame
        (16.1, 4.1, 1.02, 0.0, False),  # the clip in another grey map: 3.9 times
        (1.2, 0.3, 0.51, 0.0, True),  # pixels of echo: a first frame on its edges
        (2.0, 0.5, 0.3, 31.0, False),  # 0.3 mm pixels, 0.6 mm: under 3 % of 31
        (4.0, 0.5, 0.3, 31.0, True),  # 1.2 mm: over both floors
    ],
)
def test_nodes_off_the_edges_are_flagged_against_the_first_frame(
    far, first, voxel, radius, flagged
):
    q = _quality(ncc=None, ncc_history=[], far=far * voxel, far_first=first * voxel,
                 voxel=voxel, radius=radius)  # fmt: skip
    assert q.flagged is flagged
    assert q.off_edges == pytest.approx(far / first)
    assert q.as_dict()["off_edges"] == pytest.approx(far / first, abs=1e-4)
    if flagged:
        assert q.reasons[0].startswith("off the edges: 5 % of the nodes")


@pytest.mark.slow
def test_a_frame_of_noise_is_flagged_and_the_others_are_not():
    frames = 8
    images, affine, mask0, _ = heart_phantom(size=48, frames=frames, rng=0)
    rng = np.random.default_rng(5)
    images = images.copy()
    images[..., 4] = rng.normal(images.mean(), images.std(), images.shape[:3])
    reference = sphere_from_mask(mask0, affine)
    out = list(
        track(
            (images[..., t] for t in range(frames)),
            affine,
            reference,
            TrackingSettings(appearance=1.0),
        )
    )
    flagged = [f.index for f in out if f.quality.flagged]
    assert 4 in flagged
    assert out[4].quality.confidence < 0.5
    assert all(out[t].quality.confidence > 0.8 for t in (1, 2, 3))


def test_polygon_mask_in_world_mm():
    affine = np.diag([0.5, 0.5, 1.0, 1.0])
    affine[:3, 3] = [10.0, 20.0, 0.0]
    square = [[12.0, 22.0], [17.0, 22.0], [17.0, 27.0], [12.0, 27.0]]
    mask = polygon_mask(square, (40, 40, 1), affine)
    assert mask.shape == (40, 40, 1)
    ij = np.argwhere(mask[:, :, 0])
    assert ij.min(0).tolist() == [4, 4]
    assert ij.max(0).tolist() == [14, 14] or ij.max(0).tolist() == [13, 13]


def _ring_image(spacing=0.5, n=120):
    """Dark blood (r < 12 mm), a bright wall to r = 20 mm, dark surroundings."""
    xy = (np.mgrid[:n, :n] - n / 2) * spacing
    r = np.hypot(*xy)
    img = np.where(r < 12.0, 10.0, np.where(r < 20.0, 100.0, 5.0))
    affine = np.diag([spacing, spacing, 1.0, 1.0])
    affine[:2, 3] = -n / 2 * spacing
    return img[:, :, None], affine


def _circle(radius, n=64):
    psi = 2 * np.pi * np.arange(n) / n
    unit = np.column_stack((np.cos(psi), np.sin(psi), np.zeros(n)))
    return radius * unit, unit


def test_the_nodes_on_the_wrong_side_of_the_wall_are_counted():
    img, affine = _ring_image()
    x, n = _circle(12.0)
    pooled, per_node = band_measures(img, affine, x, n)
    assert pooled == pytest.approx(band_contrast(img, affine, x, n))
    assert pooled > 0.5
    assert np.all(per_node > 0.5)
    assert wrong_side_fraction(per_node, np.sign(pooled)) == 0.0
    # the epicardium: myocardium inside, the dark surroundings outside
    epi, _ = _circle(20.0)
    _, turned = band_measures(img, affine, epi, n)
    assert wrong_side_fraction(turned, 1.0) == 1.0
    assert wrong_side_fraction(turned, -1.0) == 0.0  # a bright cavity's sign
    # half of the outline slid onto the epicardium
    half = np.where((np.arange(64) < 32)[:, None], x, epi)
    _, mixed = band_measures(img, affine, half, n)
    assert wrong_side_fraction(mixed, 1.0) == pytest.approx(0.5, abs=0.05)
    # nodes whose bands leave the data are left out, not counted
    valid = np.ones(img.shape, dtype=bool)
    valid[:60] = False
    _, some = band_measures(img, affine, half, n, valid=valid)
    assert np.isnan(some).sum() > 20
    assert wrong_side_fraction(some, 1.0) == pytest.approx(
        np.mean(some[np.isfinite(some)] < -0.05)
    )


def test_a_wall_on_the_wrong_side_is_flagged_against_the_typical_fraction():
    common = {
        "contrast": 0.5,
        "contrast_typical": 0.5,
        "ncc": None,
        "ncc_history": [],
        "intersecting": False,
        "size": 100.0,
        "size_before": 100.0,
    }
    turned = frame_quality(**common, wrong_side=0.3, wrong_side_typical=0.05)
    assert turned.flagged
    assert turned.reasons == ("wall on the wrong side at 30 % of it",)
    assert turned.as_dict()["wrong_side"] == pytest.approx(0.3)
    # speckle turns as many nodes on every frame: not flagged
    assert not frame_quality(**common, wrong_side=0.3, wrong_side_typical=0.2).flagged
    # below the floor, however low the typical fraction
    assert not frame_quality(**common, wrong_side=0.15, wrong_side_typical=0.0).flagged


def test_the_contrast_spread_from_a_sample_of_a_large_frame_is_the_whole_ones():
    """Over :data:`SPREAD_SAMPLES` voxels the spread comes from every k-th.

    The 5-95 percentile range of a speckled 96^3 frame (884,736 voxels) from
    a thirteenth of them is the whole frame's within 0.5 %, and so is the
    contrast (the range divides it).
    """
    from modalmotion.imaging._sampling import sample_profiles
    from modalmotion.imaging.quality import SPREAD_SAMPLES

    rng = np.random.default_rng(5)
    n = 96
    r = np.linalg.norm(np.indices((n, n, n)) - n / 2, axis=0)
    img = np.where(r < 20, 20.0, 80.0) * rng.rayleigh(1.0, (n, n, n))
    assert img.size > 10 * SPREAD_SAMPLES
    affine = np.eye(4)
    affine[:3, 3] = -n / 2
    psi = np.linspace(0, np.pi, 12)[1:-1]
    phi = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    unit = np.stack(
        [
            np.outer(np.sin(psi), np.cos(phi)),
            np.outer(np.sin(psi), np.sin(phi)),
            np.outer(np.cos(psi), np.ones_like(phi)),
        ],
        -1,
    ).reshape(-1, 3)
    pooled, per_node = band_measures(img, affine, 20.0 * unit, unit)
    lo, hi = np.percentile(img, [5, 95])
    inside = sample_profiles(img, affine, 20.0 * unit, -unit, np.array([1.0, 2, 3]))
    outside = sample_profiles(img, affine, 20.0 * unit, unit, np.array([1.0, 2, 3]))
    whole = (np.median(outside) - np.median(inside)) / (hi - lo)
    assert pooled == pytest.approx(whole, rel=5e-3)
    assert_allclose(per_node, (outside.mean(1) - inside.mean(1)) / (hi - lo), rtol=5e-3)
