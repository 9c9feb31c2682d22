"""Sampling frames at world points: the fast paths against the plain interpolation.

``Channels.patches`` (several volumes, patches of whole voxel steps sharing
their trilinear weights) and ``sample_profiles`` (lines along normals, built
in voxel space) must give what ``sample`` (``scipy.ndimage.map_coordinates``,
order 1, edge-clamped) gives at the same world points, on any grid: flipped,
oblique, anisotropic, 2D, with patches reaching past the border.
"""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation

from modalmotion.imaging._sampling import Channels, sample, sample_profiles


def _grid(seed, planar, oblique):
    rng = np.random.default_rng(seed)
    shape = (23, 19, 1) if planar else (17, 14, 12)
    spacing = rng.uniform(0.5, 2.0, 3)
    flips = rng.choice([-1.0, 1.0], 3)
    linear = np.diag(spacing * flips)
    if oblique and not planar:
        linear = Rotation.from_rotvec(rng.normal(0, 0.4, 3)).as_matrix() @ linear
    affine = np.eye(4)
    affine[:3, :3] = linear
    affine[:3, 3] = rng.uniform(-50, 50, 3)
    volumes = [rng.standard_normal(shape) for _ in range(3)]
    return rng, shape, affine, volumes


def _world(affine, vox):
    return vox @ affine[:3, :3].T + affine[:3, 3]


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 10_000),
    planar=st.booleans(),
    oblique=st.booleans(),
)
def test_patches_are_the_samples_of_each_volume(seed, planar, oblique):
    rng, shape, affine, volumes = _grid(seed, planar, oblique)
    half = (2, 2, 0) if planar else (2, 1, 2)
    steps = np.stack(
        np.meshgrid(*[np.arange(-h, h + 1) for h in half], indexing="ij"), -1
    ).reshape(-1, 3)
    offsets = steps @ affine[:3, :3].T  # whole voxel steps, in mm
    # centres inside, near and beyond the border (those fall back point-wise)
    vox = rng.uniform(-3.0, np.array(shape) + 2.0, (30, 3))
    if planar:
        vox[:, 2] = rng.uniform(-0.4, 0.4, 30)  # off the plane: sampled in it
    centres = _world(affine, vox)
    got = Channels.of(volumes, affine).patches(centres, offsets)
    assert got.shape == (30, len(offsets), 3)
    where = centres[:, None, :] + offsets[None]
    for c, volume in enumerate(volumes):
        assert_allclose(got[..., c], sample(volume, affine, where), atol=1e-12)


def test_offsets_off_the_voxel_steps_are_sampled_point_by_point():
    rng, _, affine, volumes = _grid(3, False, True)
    offsets = rng.normal(0, 1.5, (7, 3))  # not whole steps
    channels = Channels.of(volumes[:1], affine)
    assert channels.steps(offsets) is None
    centres = _world(affine, rng.uniform(2, 10, (5, 3)))
    where = centres[:, None, :] + offsets[None]
    assert_allclose(
        channels.patches(centres, offsets)[..., 0],
        sample(volumes[0], affine, where),
        atol=1e-12,
    )


def test_one_channel_is_a_view_of_its_volume():
    _, _, affine, volumes = _grid(1, False, False)
    channels = Channels.of(volumes[:1], affine)
    assert np.shares_memory(channels.data, volumes[0])


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), planar=st.booleans(), oblique=st.booleans())
def test_profiles_are_the_samples_along_the_lines(seed, planar, oblique):
    rng, shape, affine, volumes = _grid(seed, planar, oblique)
    points = _world(affine, rng.uniform(-1.0, np.array(shape), (25, 3)))
    directions = rng.normal(size=(25, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    distances = np.linspace(-4.0, 4.0, 11)
    where = points[:, None, :] + distances[None, :, None] * directions[:, None, :]
    assert_allclose(
        sample_profiles(volumes[0], affine, points, directions, distances),
        sample(volumes[0], affine, where),
        atol=1e-12,
    )


def test_thick_axes_are_subdivided_keeping_their_slices():
    """8 mm slices of 1.5 mm pixels, ratio 2: each gap cut in 3 (2.67 mm).

    The interpolated frame at every world point is ``sample``'s (trilinear
    between the two slices around it), the original slices exactly; the
    valid mask is the slices' own, and both slices' between them.
    """
    from modalmotion.imaging._sampling import subdivide_thick_axes

    rng = np.random.default_rng(3)
    affine = np.diag([-1.5, 1.5, 8.0, 1.0]) @ np.eye(4)
    affine[:3, 3] = [20.0, -7.0, 3.0]
    image = rng.standard_normal((9, 7, 5))
    valid = rng.random(image.shape) > 0.2
    fine, a, v = subdivide_thick_axes(image, affine, valid, max_aspect=2.0)
    assert fine.shape == (9, 7, 13)
    assert_allclose(a[:3, 2], [0.0, 0.0, 8.0 / 3])
    assert_allclose(a[:3, 3], affine[:3, 3])
    np.testing.assert_array_equal(fine[:, :, ::3], image)
    idx = np.indices(fine.shape).reshape(3, -1).T
    world = idx @ a[:3, :3].T + a[:3, 3]
    assert_allclose(fine.ravel(), sample(image, affine, world), atol=1e-12)
    np.testing.assert_array_equal(v[:, :, ::3], valid)
    np.testing.assert_array_equal(v[:, :, 1], valid[:, :, 0] & valid[:, :, 1])
    # within the ratio, or with no limit: as given
    for aspect in (6.0, np.inf):
        same, b, w = subdivide_thick_axes(image, affine, valid, max_aspect=aspect)
        np.testing.assert_array_equal(same, image)
        np.testing.assert_array_equal(b, affine)
        np.testing.assert_array_equal(w, valid)
    # a 2D frame's single slice is no axis to subdivide
    flat, b, _ = subdivide_thick_axes(
        image[:, :, :1], np.diag([1.0, 1.0, 9.0, 1.0]), max_aspect=2.0
    )
    assert flat.shape == (9, 7, 1)
