"""The base term: a carried valve plane held where the wall outside it ends."""

from __future__ import annotations

import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scenes import SIZE
from scenes import ventricle as _ventricle
from scipy.spatial.transform import Rotation

from modalmotion.imaging import base as B
from modalmotion.imaging.surface import sphere_from_mask


def _affine(rotation: np.ndarray, along: float = 0.0) -> np.ndarray:
    """Voxel-to-world: 1 mm voxels turned about the box's centre, moved ``along`` z'."""
    a = np.eye(4)
    a[:3, :3] = rotation
    centre = np.full(3, SIZE / 2 - 0.5)
    a[:3, 3] = -rotation @ centre + along * rotation[:, 2]
    return a


@pytest.fixture(scope="module")
def ventricle():
    image, mask = _ventricle()
    affine = _affine(np.eye(3))
    return image, mask, affine, sphere_from_mask(mask, affine, valve_plane=True)


def test_the_ring_is_supported_and_borders_the_carried_cap(ventricle):
    *_, shape = ventricle
    ring = B.annulus_ring(shape)
    support = np.asarray(shape.support)
    assert ring is not None
    assert len(ring) >= shape.grid[1]
    assert np.all(support[ring] > 0)
    n0, n1 = shape.grid
    carried = (support <= 0).reshape(n0, n1)
    for node in ring:
        i, j = divmod(int(node), n1)
        beside = [
            ((i + di) % n0, (j + dj) % n1)
            for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1))
        ]
        assert any(carried[k] for k in beside)
    # every supported node next to the cap is in it
    assert set(ring) == {
        i * n1 + j
        for i in range(n0)
        for j in range(n1)
        if not carried[i, j]
        and (
            (i + 1 < n0 and carried[i + 1, j])
            or (i > 0 and carried[i - 1, j])
            or carried[i, (j + 1) % n1]
            or carried[i, (j - 1) % n1]
        )
    }


def test_a_plane_patch_does_not_wrap_around():
    """On a plane patch the first and last columns are not neighbours."""
    from modalmotion.imaging.surface import LatticePatch

    n0, n1 = 4, 6
    i, j = np.meshgrid(np.arange(n0), np.arange(n1), indexing="ij")
    nodes = np.stack([i.ravel(), j.ravel(), np.zeros(n0 * n1)], -1).astype(float)
    support = np.ones(n0 * n1)
    support[j.ravel() == 0] = 0.0  # the first column carried
    ring = B.annulus_ring(LatticePatch(nodes=nodes, grid=(n0, n1), support=support))
    assert ring is not None
    np.testing.assert_array_equal(np.sort(ring), np.arange(n0) * n1 + 1)


def test_no_ring_without_carried_nodes(ventricle):
    _, mask, affine, _ = ventricle
    assert B.annulus_ring(sphere_from_mask(mask, affine)) is None
    image, *_ = ventricle
    assert B.learn_base(sphere_from_mask(mask, affine), image, affine) is None


def test_the_axis_points_to_the_cap(ventricle):
    image, _, affine, shape = ventricle
    base = B.learn_base(shape, image, affine)
    assert base is not None
    np.testing.assert_allclose(base.axis, [0.0, 0.0, 1.0], atol=0.02)
    # the profile falls from the wall to the background above the wall's end
    assert base.profile[0] > base.profile[-1] + 0.2


@settings(max_examples=12, deadline=None)
@given(
    along=st.floats(-9.0, 9.0),
    turn=st.lists(st.floats(-np.pi, np.pi), min_size=3, max_size=3),
)
def test_a_moved_base_is_found_whatever_the_turn(along, turn):
    """The image moved ``along`` its long axis: the shift found is that far.

    Any voxel layout (the whole scene turned by the affine): the shift is
    measured in world mm along the learned axis.
    """
    image, mask = _ventricle()
    rotation = Rotation.from_euler("xyz", turn).as_matrix()
    first = _affine(rotation)
    shape = sphere_from_mask(mask, first, valve_plane=True)
    base = B.learn_base(shape, image, first)
    assert base is not None
    np.testing.assert_allclose(base.axis, rotation[:, 2], atol=0.02)
    found = B.base_shift(base, image, _affine(rotation, along), shape.nodes)
    assert found is not None
    shift, score = found
    assert score > 0.95
    assert shift == pytest.approx(along, abs=0.25)


def test_a_moved_wall_end_is_found_with_the_blood_unmoved(ventricle):
    """Only the myocardium's end moves (the base descends in systole)."""
    _, _, affine, shape = ventricle
    base = B.learn_base(shape, _ventricle(8.0)[0], affine)
    assert base is not None
    found = B.base_shift(base, _ventricle(3.0)[0], affine, shape.nodes)
    assert found is not None
    assert found[0] == pytest.approx(-5.0, abs=1.0)


def test_nothing_is_said_where_nothing_is_seen(ventricle):
    image, _, affine, shape = ventricle
    flat = np.full_like(image, 0.5)
    assert B.learn_base(shape, flat, affine) is None  # no wall end on the first frame
    base = B.learn_base(shape, image, affine)
    assert base is not None
    assert B.base_shift(base, flat, affine, shape.nodes) is None  # nothing to match
    term, shift = B.base_term(base, flat, affine, shape.nodes)
    assert term is None
    assert shift is None
    # beyond the search: the best match lies on its border, not a term
    far = _affine(np.eye(3), B.BASE_SEARCH + 6.0)
    assert B.base_shift(base, image, far, shape.nodes) is None


@pytest.mark.parametrize("along", [4.0, -3.0])
def test_the_term_pulls_the_ring_along_the_axis_alone(ventricle, along):
    """Moved ``along`` z: each ring node pulled toward its place moved that far."""
    image, _, affine, shape = ventricle
    base = B.learn_base(shape, image, affine)
    assert base is not None
    term, shift = B.base_term(base, image, _affine(np.eye(3), along), shape.nodes)
    assert term is not None
    assert shift == pytest.approx(along, abs=0.25)
    rng = np.random.default_rng(3)
    x = shape.nodes + rng.normal(0.0, 1.0, shape.nodes.shape)  # anywhere near
    a, b = term.linear_force(x)
    force = b - np.einsum("nij,nj->ni", a, x)
    others = np.setdiff1d(np.arange(len(x)), base.ring)
    assert not force[others].any()
    assert not a[others].any()
    axis = base.axis  # along it alone: to the previous position moved by the shift
    target = shape.nodes[base.ring] + shift * axis
    expected = ((target - x[base.ring]) @ axis)[:, None] * axis
    np.testing.assert_allclose(force[base.ring] - expected, 0.0, atol=1e-9)
    np.testing.assert_allclose(a[base.ring] - np.outer(axis, axis), 0.0, atol=1e-12)


def test_the_tracker_keeps_a_base_that_slid_up_the_atrium():
    """A realistic-anatomy phantom whose base the edges alone lost (against truth).

    The second random draw's seed 5109 (``benchmarks/bench_tracking``), here
    at 48^3: EF 0.68, the long axis shortening 23 %, breathing 7 mm. By
    edges alone, in systole the nodes next to the carried cap slide up the
    atrium's wall; with the base term they stay at the annulus.
    """
    from scipy.spatial import cKDTree

    from modalmotion.imaging import HeartPhantom, heart_phantom
    from modalmotion.imaging.pipeline import TrackingSettings, track

    p = HeartPhantom(
        edv_ml=156, ef=0.68, thickness=7.2, long_axis=61, twist=24, shortening=0.23,
        atrium=True, papillary=True, apex_recession=1, breathing=7,
    )  # fmt: skip
    images, affine, mask0, truth = heart_phantom(
        frames=10, rng=5109, params=p, size=48, noise=0.08
    )
    reference = sphere_from_mask(mask0, affine, valve_plane=True)
    voxel = float(np.linalg.norm(affine[:3, :3], axis=0).min())
    worst = {}
    for weight in (0.0, 1.0):
        frames = list(
            track(
                (images[..., t] for t in range(10)),
                affine,
                reference,
                TrackingSettings(base=weight),
            )
        )
        matched = [f.base_matched for f in frames]
        assert matched == ([None] * 10 if weight == 0 else [None] + [True] * 9)
        worst[weight] = max(
            np.percentile(
                cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)[0], 95
            )
            / voxel
            for t, f in enumerate(frames)
        )
    assert worst[1.0] < 0.7
    assert worst[0.0] > worst[1.0] + 0.5


def test_without_a_carried_cap_the_term_changes_nothing():
    """No carried nodes, no term: the same nodes with the weight 0 or 1."""
    from modalmotion.imaging import heart_phantom
    from modalmotion.imaging.pipeline import TrackingSettings, track

    images, affine, mask0, _ = heart_phantom(frames=4, rng=2, size=32)
    reference = sphere_from_mask(mask0, affine)
    nodes = [
        np.array(
            [
                f.fit.surface.nodes
                for f in track(
                    (images[..., t] for t in range(4)),
                    affine,
                    reference,
                    TrackingSettings(base=weight),
                )
            ]
        )
        for weight in (0.0, 1.0)
    ]
    np.testing.assert_array_equal(nodes[0], nodes[1])


def test_a_frame_without_the_wall_end_is_reported_unmatched(ventricle, tmp_path):
    """A frame without the myocardium (the blood alone): no wall end, no match.

    Said per frame and in the summary.
    """
    from modalmotion.imaging.pipeline import TrackingSettings, track
    from modalmotion.imaging.record import TrackRecord

    image, _, affine, shape = ventricle
    wallless = np.where(image == 0.35, 0.08, image)
    frames = [image, image, wallless, image]
    settings = TrackingSettings(levels=1)
    record = TrackRecord(start=shape, times=np.arange(4.0), settings=settings)
    for done in track(iter(frames), affine, shape, settings):
        record.add(done)
    assert [m for m, _ in record.base] == [None, True, False, True]
    shifts = [s for _, s in record.base]
    assert shifts[0] is None
    assert shifts[2] is None
    assert abs(shifts[1]) < 0.5  # the same image: the annulus did not move
    summary = record.summary()
    assert summary["base_term"] is True
    assert summary["base_unmatched_frames"] == [2]
    assert summary["base_shift_mm"][2] is None


def test_a_run_without_a_base_term_says_so(ventricle):
    from modalmotion.imaging.pipeline import TrackingSettings, track
    from modalmotion.imaging.record import TrackRecord

    image, _, affine, shape = ventricle
    settings = TrackingSettings(levels=1, base=0.0)
    record = TrackRecord(start=shape, times=np.arange(2.0), settings=settings)
    for done in track(iter([image, image]), affine, shape, settings):
        record.add(done)
    summary = record.summary()
    assert summary["base_term"] is False
    assert summary["base_shift_mm"] == [None, None]
    assert summary["base_unmatched_frames"] == []


@pytest.mark.parametrize(("tops", "flagged"), [((8, 2, 8), [2]), ((8, 5, 8), [])])
def test_a_base_moved_back_and_forth_is_flagged(ventricle, tops, flagged):
    """The wall's end 6 mm down and back up at the next frame: flagged there.

    A real annulus turns where it moves least (the shifts of good tracks
    reverse by at most 2.24 mm between frames); 3 mm down and back is not
    flagged.
    """
    from modalmotion.imaging.pipeline import TrackingSettings, track
    from modalmotion.imaging.record import TrackRecord

    _, _, affine, shape = ventricle
    settings = TrackingSettings(levels=1)
    record = TrackRecord(start=shape, times=np.arange(3.0), settings=settings)
    frames = (_ventricle(float(top))[0] for top in tops)
    for done in track(frames, affine, shape, settings):
        record.add(done)
    shifts = [s for _, s in record.base]
    drop = tops[0] - tops[1]
    assert shifts[1] == pytest.approx(-drop, abs=1.0)
    assert shifts[2] == pytest.approx(drop, abs=1.0)
    assert record.flagged() == flagged
    said = [r for q in record.quality for r in q["reasons"]]
    pattern = (
        r"base moved back and forth: -6\.\d then \+[56]\.\d mm along the long axis"
    )
    assert len(said) == len(flagged)
    assert all(re.fullmatch(pattern, r) for r in said)
    assert record.summary()["reliable"] is not flagged


def test_the_base_reversal_needs_both_shifts_large_and_opposite():
    from modalmotion.imaging.quality import BASE_REVERSAL, base_reversal

    big = BASE_REVERSAL + 0.1
    assert base_reversal(-big, big) is not None
    assert base_reversal(big, -big) is not None
    assert base_reversal(big, big) is None  # one way: motion
    assert base_reversal(-big, BASE_REVERSAL - 0.1) is None  # back by less
    assert base_reversal(None, big) is None  # no match before
    assert base_reversal(big, None) is None
    assert base_reversal(0.0, big) is None
