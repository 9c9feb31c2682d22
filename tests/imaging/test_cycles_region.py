"""Cardiac cycles, Dice, the region term, block matching, valve-plane contours."""

import numpy as np
import pytest
import scipy.ndimage as ndi
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from modalmotion import InputError
from modalmotion.imaging.appearance import block_match
from modalmotion.imaging.contour import contour_from_polygon, polygon_mask
from modalmotion.imaging.cycles import cardiac_cycle, dice
from modalmotion.imaging.region import learn_region


@given(
    period=st.floats(0.5, 1.2),
    phase=st.floats(0.0, 1.0),
    rate=st.floats(20.0, 50.0),
    seed=st.integers(0, 1000),
)
@settings(max_examples=30, deadline=None)
def test_cycle_finds_the_period_and_the_ed_es_frames(period, phase, rate, seed):
    # a skewed beat (fast systole, slow filling) with noise and uneven frame times
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.uniform(0.8, 1.2, int(4.5 * period * rate)) / rate)
    u = ((t / period) + phase) % 1.0
    clean = np.where(
        u < 0.35, 1 - 0.5 * np.sin(np.pi * u / 0.7), 0.5 + 0.5 * (u - 0.35) / 0.65
    )
    size = 100 * clean * (1 + 0.005 * rng.standard_normal(len(t)))
    cycle = cardiac_cycle(size, t)
    assert cycle.period == pytest.approx(period, rel=0.1)
    assert len(cycle.beats) >= 3
    # the longest frame step in cycles, and what 0.5 % noise moves a peak by
    frame = 1.25 / (period * rate) + 0.02
    for beat in cycle.beats:
        # ED where the beat starts (u = 0), ES at u = 0.35, to a frame
        assert min(u[beat.ed], 1 - u[beat.ed]) < frame
        assert abs(u[beat.es] - 0.35) < frame
        truth = 100 * (1 - clean[beat.es] / clean[beat.ed])
        # the sizes carry 0.5 % noise, and ED / ES are the largest / smallest
        # of a few nearly equal frames, so the noise's extremes: up to about
        # 4 sigma on each, times ES / ED = 0.5 (seed 454 needed 1.6 points)
        assert beat.change_percent == pytest.approx(truth, abs=2.0)
        assert truth > 40


def test_a_ripple_at_the_start_of_a_clip_in_systole_is_no_beat():
    """The real echo clip starts in mid-systole; a 1 % ripple there was an ED."""
    t = np.arange(120) / 30.0
    u = (t / 0.95 + 0.15) % 1.0  # the clip starts 0.15 of a beat after ED
    size = np.where(
        u < 0.35, 1 - 0.5 * np.sin(np.pi * u / 0.7), 0.5 + 0.5 * (u - 0.35) / 0.65
    )
    size = 100 * size
    size[1] = size[0] + 1.0  # frame 1 a local maximum by 1 % of the size
    beats = cardiac_cycle(size, t).beats
    assert beats
    assert all(min(u[b.ed], 1 - u[b.ed]) < 0.05 for b in beats), [b.ed for b in beats]
    assert all(b.change_percent > 40 for b in beats)


def test_cycle_bad_input():
    with pytest.raises(InputError, match="increase"):
        cardiac_cycle([1, 2, 3, 4], [0, 1, 1, 2])
    with pytest.raises(InputError, match="finite"):
        cardiac_cycle([1, 2, np.nan, 4], [0, 1, 2, 3])


def test_dice():
    a = np.zeros((10, 10), bool)
    b = np.zeros((10, 10), bool)
    a[:5] = True
    b[2:7] = True
    assert dice(a, b) == pytest.approx(2 * 30 / 100)
    assert dice(a, a) == 1.0
    assert dice(np.zeros(3, bool), np.zeros(3, bool)) == 1.0


def _disc_image(radius_mm, dark_inside=True, seed=0, spacing=0.5):
    rng = np.random.default_rng(seed)
    n = 100
    xy = (np.mgrid[:n, :n] - n / 2) * spacing
    inside = np.hypot(*xy) < radius_mm
    tissue = 100 + 20 * rng.standard_normal((n, n))
    blood = 20 + 10 * rng.standard_normal((n, n))
    img = np.where(inside == dark_inside, blood, tissue)
    affine = np.diag([spacing, spacing, 1.0, 1.0])
    affine[:2, 3] = -n / 2 * spacing
    return img[:, :, None], affine


@pytest.mark.parametrize(
    "dark_inside", [True, False], ids=["dark-blood", "bright-blood"]
)
def test_region_term_finds_the_boundary_along_the_normals(dark_inside):
    img, affine = _disc_image(12.0, dark_inside)
    psi = np.linspace(0, 2 * np.pi, 32, endpoint=False)
    normals = np.column_stack((np.cos(psi), np.sin(psi), np.zeros(32)))
    model = learn_region(img, affine, 12.0 * normals, normals)
    assert model.separation > 3
    force = model.bind(img, affine)
    for start in (9.5, 14.0):  # inside and outside the true boundary
        split, weight = force.targets(start * normals, normals)
        assert_allclose(start + split, 12.0, atol=0.6)
        assert np.all(weight > 0.3)
    # a flat image gives no evidence and no pull
    flat = force.model.bind(np.full_like(img, 60.0), affine)
    _, weight = flat.targets(12.0 * normals, normals)
    assert np.all(weight < 0.05)


@pytest.mark.parametrize(
    ("dark_inside", "expected"),
    [(True, "along"), (False, "against")],
    ids=["dark-blood", "bright-blood"],
)
def test_the_learned_polarity_is_the_side_that_is_darker(dark_inside, expected):
    img, affine = _disc_image(12.0, dark_inside)
    psi = np.linspace(0, 2 * np.pi, 32, endpoint=False)
    normals = np.column_stack((np.cos(psi), np.sin(psi), np.zeros(32)))
    assert learn_region(img, affine, 12.0 * normals, normals).polarity == expected
    # the same image's intensities reversed: the other polarity
    flipped = learn_region(-img, affine, 12.0 * normals, normals).polarity
    assert flipped == {"along": "against", "against": "along"}[expected]
    # a circle drawn where both sides are alike (inside the disc): no polarity
    assert learn_region(img, affine, 6.0 * normals, normals).polarity == "any"


def test_block_match_captures_a_shift_larger_than_the_patch():
    rng = np.random.default_rng(2)
    base = ndi.gaussian_filter(rng.standard_normal((80, 80, 1)), (1.5, 1.5, 0))
    affine = np.diag([0.5, 0.5, 1.0, 1.0])
    shift_mm = np.array([2.6, -1.9, 0.0])  # over 5 pixels, beyond a 2 mm patch
    moved = ndi.shift(base, shift_mm / 0.5, order=3, mode="nearest")
    nodes = np.column_stack((rng.uniform(12, 28, (10, 2)), np.zeros(10)))
    found = block_match(base, affine, nodes, moved, affine, radius=2.0, search=4.0)
    assert_allclose(
        found.targets - nodes, np.broadcast_to(shift_mm, nodes.shape), atol=0.15
    )
    assert np.all(found.scores > 0.9)
    assert np.all(found.weights > 0.8)


def test_a_block_match_peaking_on_its_window_border_does_not_pull():
    """A peak on the window's border is no maximum found: weight 0, not bounded.

    Bright blobs (sigma 2 mm, 15 mm apart) moved 2.6 mm along x (inside a
    4 mm search) and 5 mm (beyond it), a node on each: the first is found
    and pulls; in the second the correlation still rises at the window's
    border, which it reports as the best place (4 mm on), and must not pull.
    """
    affine = np.diag([0.5, 0.5, 1.0, 1.0])
    x, y = np.meshgrid(np.arange(100) * 0.5, np.arange(100) * 0.5, indexing="ij")
    centres = np.array([(cx, cy) for cx in (10, 30) for cy in (10, 25, 40)], float)

    def blobs(dx):
        image = np.zeros_like(x)
        for cx, cy in centres:
            image += np.exp(-((x - cx - dx) ** 2 + (y - cy) ** 2) / (2 * 2.0**2))
        return image[:, :, None]

    nodes = np.column_stack((centres, np.zeros(len(centres))))
    for shift, inside in ((2.6, True), (5.0, False)):
        found = block_match(
            blobs(0.0), affine, nodes, blobs(shift), affine, radius=2.0, search=4.0
        )
        assert found.bounded is not None
        assert np.all(found.bounded == inside), (shift, found.bounded)
        if inside:
            assert_allclose(found.targets[:, 0] - nodes[:, 0], shift, atol=0.15)
            assert np.all(found.weights > 0.8)
        else:
            assert_allclose(found.targets[:, 0] - nodes[:, 0], 4.0, atol=1e-9)
            assert np.all(found.scores > 0.3)  # above the floor, yet no pull
            assert not found.weights.any()


def _layouts(volume, affine):
    """``volume`` stored flipped along y and with x and z swapped: the same world."""
    flip = np.diag([1.0, -1.0, 1.0, 1.0])
    flip[1, 3] = volume.shape[1] - 1
    swap = np.eye(4)[[2, 1, 0, 3]]
    return [
        (volume, affine),
        (np.ascontiguousarray(volume[:, ::-1]), affine @ flip),
        (np.ascontiguousarray(volume.transpose(2, 1, 0)), affine @ swap),
    ]


def test_a_match_along_a_wall_without_texture_goes_to_the_least_motion():
    """A ridge of equal correlations: the nodes move across the wall, not along it.

    A smooth wall (intensity a function of x alone, anisotropic voxels)
    moved 1.2 mm across: every displacement along the wall matches as well,
    up to rounding, and the plain maximum of such a ridge lies anywhere on
    it (nodes slid by chance, differently in another voxel layout). With
    the motion prior each node moves 1.2 mm across and not along, in every
    layout of the same world image, and its match pulls.
    """
    spacing = np.array([0.8, 1.0, 1.25])
    affine = np.diag([*spacing, 1.0])
    shape = (40, 30, 24)
    x = np.arange(shape[0]) * spacing[0]

    def wall(dx):
        profile = np.tanh((x - 15.0 - dx) / 2.0)
        return np.broadcast_to(profile[:, None, None], shape).copy()

    rng = np.random.default_rng(5)
    nodes = np.column_stack(
        (np.full(12, 15.0), rng.uniform(8, 20, 12), rng.uniform(8, 20, 12))
    )
    targets = []
    for (before, a), (after, _) in zip(
        _layouts(wall(0.0), affine), _layouts(wall(1.2), affine), strict=True
    ):
        found = block_match(before, a, nodes, after, a, radius=3.0, search=4.0)
        assert np.all(found.weights > 0.9)
        targets.append(found.targets)
        motion = found.targets - nodes
        assert_allclose(motion[:, 0], 1.2, atol=0.1)  # across the wall
        assert_allclose(motion[:, 1:], 0.0, atol=0.05)  # not along it
    assert_allclose(targets[1], targets[0], atol=1e-6)
    assert_allclose(targets[2], targets[0], atol=1e-6)


@given(seed=st.integers(0, 10_000), shift=st.tuples(*[st.floats(-2.0, 2.0)] * 3))
@settings(max_examples=15, deadline=None)
def test_block_match_does_not_depend_on_the_voxel_layout(seed, shift):
    # a smooth random texture moved by up to 2 mm: the same targets (mm)
    # whatever the voxel order (how near the truth they are, a statistic, is
    # the next test's: hypothesis finds single nodes half a voxel off)
    rng = np.random.default_rng(seed)
    affine = np.diag([0.8, 1.0, 1.25, 1.0])
    base = ndi.gaussian_filter(rng.standard_normal((28, 24, 20)), 1.5)
    voxels = np.asarray(shift) / np.diag(affine)[:3]
    moved = ndi.shift(base, voxels, order=3, mode="nearest")
    nodes = rng.uniform(8.0, 14.0, (8, 3))
    results = [
        block_match(b, a, nodes, m, a, radius=2.5, search=3.0, sigma=0.0).targets
        for (b, a), (m, _) in zip(
            _layouts(base, affine), _layouts(moved, affine), strict=True
        )
    ]
    for other in results[1:]:
        assert_allclose(other, results[0], atol=1e-3)


def test_the_motion_prior_costs_textured_matches_little():
    # 240 nodes of smooth random textures moved by up to 2 mm: the median
    # error of the prior's peaks within 0.02 mm of the plain maxima's
    errors = {0.01: [], 0.0: []}
    for seed in range(30):
        rng = np.random.default_rng(seed)
        shift = rng.uniform(-2, 2, 3)
        affine = np.diag([0.8, 1.0, 1.25, 1.0])
        base = ndi.gaussian_filter(rng.standard_normal((28, 24, 20)), 1.5)
        moved = ndi.shift(base, shift / np.diag(affine)[:3], order=3, mode="nearest")
        nodes = rng.uniform(8.0, 14.0, (8, 3))
        for prior, found in errors.items():
            targets = block_match(
                base,
                affine,
                nodes,
                moved,
                affine,
                radius=2.5,
                search=3.0,
                sigma=0.0,
                prior=prior,
            ).targets
            found.extend(np.linalg.norm(targets - nodes - shift, axis=1))
    plain = np.median(errors[0.0])
    assert plain < 0.2
    assert np.median(errors[0.01]) == pytest.approx(plain, abs=0.02)


def test_block_match_refuses_a_negative_prior():
    image = np.zeros((8, 8, 8))
    with pytest.raises(InputError, match="prior"):
        block_match(image, np.eye(4), [[4.0, 4, 4]], image, np.eye(4), prior=-1.0)


def test_valve_plane_contour_has_hinges_and_an_unsupported_base():
    affine = np.eye(4)
    wall = [[10, 0], [5, 10], [0, 20], [-5, 10], [-10, 0]]  # hinge, ..., hinge
    contour = contour_from_polygon(wall, affine, n_nodes=40, valve_plane=True)
    x = contour.nodes
    support = contour.support
    assert support is not None
    base = x[support == 0]
    assert len(base) > 3
    assert_allclose(base[:, 1], 0.0, atol=1e-12)  # on the straight hinge line
    assert np.all(np.abs(base[:, 0]) < 10)
    hinges = x[support == 1][[0, -1]]
    assert_allclose(np.sort(hinges[:, 0]), [-10, 10])
    # counter-clockwise about +z, area of the polygon
    assert contour.area() == pytest.approx(200.0, rel=0.01)  # corners cut by nodes
    mask = polygon_mask(wall, (40, 40, 1), np.diag([1, 1, 1, 1.0]) @ _shifted())
    assert mask.any()
    plain = contour_from_polygon(wall[::-1], affine, n_nodes=40)
    assert plain.support is None
    assert plain.area() == pytest.approx(200.0, rel=0.01)


def _shifted():
    a = np.eye(4)
    a[:2, 3] = [-20, -5]
    return a


@pytest.mark.parametrize("dims", [2, 3])
def test_batched_ncc_equals_skimage_match_template(dims):
    from skimage.feature import match_template

    from modalmotion.imaging.appearance import _batch_ncc

    rng = np.random.default_rng(dims)
    w_shape, t_shape = (13,) * dims, (5,) * dims
    windows = rng.random((4, *w_shape))
    templates = rng.random((4, *t_shape))
    templates[1] = windows[1][(slice(3, 8),) * dims]  # an exact match
    ours = _batch_ncc(windows, templates)
    for i in range(4):
        assert_allclose(ours[i], match_template(windows[i], templates[i]), atol=1e-9)
    assert ours[1].max() == pytest.approx(1.0)


@pytest.mark.parametrize("dims", [2, 3])
def test_block_match_equals_match_template_node_by_node_near_the_borders(dims):
    """The box sums taken once on the frame equal each window's own (skimage)."""
    from skimage.feature import match_template

    rng = np.random.default_rng(10 + dims)
    shape = (24, 22, 1) if dims == 2 else (20, 18, 16)
    sigma = (1.0, 1.0, 0) if dims == 2 else 1.0
    previous = ndi.gaussian_filter(rng.standard_normal(shape), sigma)
    current = ndi.shift(previous, (1.3, -0.7, 0) if dims == 2 else (1.3, -0.7, 0.4))
    affine = np.diag([0.5, 0.5, 0.5, 1.0])
    # nodes inside, and near or on the border, where windows reach past it
    nodes = rng.uniform(0, 1, (12, 3)) * (np.array(shape) - 1) * 0.5
    nodes[:3] = [[0.0, 0.0, 0.0], [0.2, 5.0, 0.0], (np.array(shape) - 1) * 0.5]
    if dims == 2:
        nodes[:, 2] = 0.0
    found = block_match(
        previous, affine, nodes, current, affine, radius=1.0, search=1.5, sigma=0.0
    )
    half, room = 2, 3  # voxels: ceil(1.0 / 0.5), ceil(1.5 / 0.5)
    keep = slice(None) if dims == 3 else (slice(None), slice(None), 0)
    pad = half + room
    padded_cur = np.pad(current, pad, mode="edge")[keep]
    padded_prev = np.pad(previous, half, mode="edge")[keep]
    for node, score in zip(nodes, found.scores, strict=True):
        v = np.rint(node / 0.5).astype(int)[:dims]
        template = padded_prev[tuple(slice(c, c + 2 * half + 1) for c in v)]
        window = padded_cur[tuple(slice(c, c + 2 * (half + room) + 1) for c in v)]
        # (block matching transforms in float32: equal to about 1e-7)
        assert score == pytest.approx(match_template(window, template).max(), abs=1e-6)


def _box_by_clipping(volume, origin, axes):
    """Every voxel index clipped to the volume (beyond it False for masks)."""
    out = np.empty((len(origin), *[len(a) for a in axes]), dtype=volume.dtype)
    for n, o in enumerate(origin):
        for i, di in enumerate(axes[0]):
            for j, dj in enumerate(axes[1]):
                for k, dk in enumerate(axes[2]):
                    want = np.array([o[0] + di, o[1] + dj, o[2] + dk])
                    got = np.clip(want, 0, np.array(volume.shape) - 1)
                    value = volume[tuple(got)]
                    if volume.dtype == bool and (got != want).any():
                        value = False
                    out[n, i, j, k] = value
    return out


@settings(max_examples=60, deadline=None)
@given(
    shape=st.tuples(*[st.integers(1, 7)] * 3),
    reach=st.tuples(*[st.tuples(st.integers(0, 4), st.integers(0, 4))] * 3),
    mask=st.booleans(),
    seed=st.integers(0, 2**16),
)
def test_voxel_boxes_equal_clipped_indexing_anywhere(shape, reach, mask, seed):
    """The boxes gathered from a padded view, origins inside and far outside."""
    from modalmotion.imaging.appearance import _voxel_box

    rng = np.random.default_rng(seed)
    volume = rng.random(shape) > 0.5 if mask else rng.random(shape)
    origin = np.stack([rng.integers(-20, n + 20, 9) for n in shape], axis=1)
    axes = [np.arange(-a, b + 1) for a, b in reach]
    expected = _box_by_clipping(volume, origin, axes)
    got = _voxel_box(volume, origin, axes)
    assert got.dtype == volume.dtype
    np.testing.assert_array_equal(got, expected)


@settings(max_examples=40, deadline=None)
@given(
    shape=st.tuples(*[st.integers(1, 9)] * 3),
    reach=st.tuples(*[st.tuples(st.integers(0, 3), st.integers(0, 3))] * 3),
    mask=st.booleans(),
    seed=st.integers(0, 2**16),
)
def test_voxel_boxes_inside_the_volume_equal_clipped_indexing(shape, reach, mask, seed):
    """Boxes wholly inside the volume (gathered without padding it)."""
    from modalmotion.imaging.appearance import _voxel_box

    rng = np.random.default_rng(seed)
    volume = rng.random(shape) > 0.5 if mask else rng.random(shape)
    axes = [np.arange(-a, b + 1) for a, b in reach]
    low = np.array([a for a, _ in reach])
    high = np.array(shape) - 1 - np.array([b for _, b in reach])
    assume(np.all(high >= low))
    origin = np.stack(
        [rng.integers(lo, hi + 1, 9) for lo, hi in zip(low, high, strict=True)],
        axis=1,
    )
    got = _voxel_box(volume, origin, axes)
    np.testing.assert_array_equal(got, _box_by_clipping(volume, origin, axes))


@given(
    dims=st.integers(1, 3),
    sizes=st.lists(st.integers(1, 12), min_size=3, max_size=3),
    cut=st.lists(st.floats(0.0, 1.0), min_size=3, max_size=3),
    seed=st.integers(0, 1000),
)
@settings(max_examples=40, deadline=None)
def test_the_pruned_inverse_equals_the_whole_inverse_sliced(dims, sizes, cut, seed):
    import scipy.fft

    from modalmotion.imaging.appearance import _valid_inverse

    rng = np.random.default_rng(seed)
    size = sizes[:dims]
    n_valid = [max(1, round(c * s)) for c, s in zip(cut, size, strict=False)]
    values = rng.standard_normal((3, *size))
    product = scipy.fft.rfftn(values, size, axes=tuple(range(1, dims + 1)))
    whole = scipy.fft.irfftn(product, size, axes=tuple(range(1, dims + 1)))
    want = whole[(slice(None), *[slice(0, n) for n in n_valid])]
    got = _valid_inverse(product, size, n_valid)
    assert got.shape == want.shape
    assert_allclose(got, want, atol=1e-12)


def test_patches_transformed_once_match_as_the_frame_itself():
    """What the pipeline keeps of the first frame finds what matching it again does."""
    from modalmotion.imaging.appearance import search_windows

    rng = np.random.default_rng(3)
    previous = ndi.gaussian_filter(rng.standard_normal((30, 28, 26)), 1.0)
    current = ndi.shift(previous, (1.6, -0.9, 0.5))
    affine = np.diag([0.8, 0.8, 0.8, 1.0])
    nodes = rng.uniform(6, 14, (20, 3))
    windows = search_windows(current, affine, nodes, radius=2.0, search=3.0)
    patches = windows.patches(previous, affine, nodes)
    direct = windows.match(previous, affine, nodes, floor=0.6)
    again = windows.find(patches, floor=0.6)
    assert_allclose(again.targets, direct.targets, atol=1e-12)
    assert_allclose(again.scores, direct.scores, atol=1e-12)
    # the shift recovered (mm): the patch of the previous frame moved by it
    good = direct.scores > 0.85
    assert good.sum() >= 18
    shift = np.array([1.6, -0.9, 0.5]) * 0.8
    assert_allclose(np.median(direct.targets[good] - nodes[good], 0), shift, atol=0.15)
    other = search_windows(current, affine, nodes[:10], radius=2.0, search=3.0)
    with pytest.raises(InputError, match="do not fit"):
        other.find(patches)


@given(
    shape=st.tuples(st.integers(1, 9), st.integers(1, 9), st.integers(1, 9)),
    half=st.tuples(st.integers(0, 3), st.integers(0, 3), st.integers(0, 3)),
    room=st.tuples(st.integers(0, 3), st.integers(0, 3), st.integers(0, 3)),
    seed=st.integers(0, 1000),
)
@settings(max_examples=40, deadline=None)
def test_frame_box_sums_equal_explicit_sums_of_the_edge_extended_frame(
    shape, half, room, seed
):
    from modalmotion.imaging.appearance import _frame_box_sums

    rng = np.random.default_rng(seed)
    frame = rng.random(shape)
    # origins inside, on the border and far beyond it, or all in one
    # corner of a larger frame (the filter then runs over part of it)
    origin = rng.integers(-12, 21, (5, 3))
    if seed % 2:
        frame = rng.random(tuple(3 * n + 8 for n in shape))
        origin = rng.integers(0, 6, (5, 3))
    s1, s2 = _frame_box_sums(frame, origin, np.array(half), np.array(room))
    far = 30  # an edge extension past every box
    extended = np.pad(frame, far, mode="edge")
    for n, o in enumerate(origin):
        for j in np.ndindex(*[2 * m + 1 for m in room]):
            c = o + np.array(j) - np.array(room) + far
            box = extended[
                tuple(slice(ci - h, ci + h + 1) for ci, h in zip(c, half, strict=True))
            ]
            assert s1[(n, *j)] == pytest.approx(box.sum(), abs=1e-9)
            assert s2[(n, *j)] == pytest.approx((box * box).sum(), abs=1e-9)
