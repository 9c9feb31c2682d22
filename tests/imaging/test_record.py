"""A start shape on the image or beside it: ``require_on_image`` on any grid."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from modalmotion.errors import InputError
from modalmotion.imaging.record import region_on_grid, require_on_image


def _affine(rng):
    """A flipped, anisotropic, oblique voxel-to-world matrix."""
    linear = np.diag(rng.uniform(0.4, 2.5, 3) * rng.choice([-1.0, 1.0], 3))
    linear = Rotation.from_rotvec(rng.normal(0, 0.5, 3)).as_matrix() @ linear
    affine = np.eye(4)
    affine[:3, :3] = linear
    affine[:3, 3] = rng.uniform(-80, 80, 3)
    return affine


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 10_000),
    axis=st.integers(0, 2),
    side=st.sampled_from([-1, 1]),
    beyond=st.floats(1.05, 50.0),
)
def test_points_beyond_the_reach_are_refused_and_those_within_kept(
    seed, axis, side, beyond
):
    rng = np.random.default_rng(seed)
    shape = (17, 11, 9)
    affine = _affine(rng)
    # voxel coordinates anywhere on the image, out to (just within) the reach
    # of one voxel past the outer voxels' faces
    n = np.array(shape)
    vox = np.clip(rng.uniform(-2.0, 1.0, (30, 3)) + rng.uniform(0, 1, (30, 3)) * n,
                  -1.499, n + 0.499)  # fmt: skip
    world = vox @ affine[:3, :3].T + affine[:3, 3]
    require_on_image(world, shape, affine, what="start")  # accepted
    # one point moved past the reach along one voxel axis
    stray = vox[7].copy()
    stray[axis] = -1.5 - beyond if side < 0 else shape[axis] + 0.5 + beyond
    vox[7] = stray
    world = vox @ affine[:3, :3].T + affine[:3, 3]
    with pytest.raises(InputError, match=r"start: 1 of 30 points lie off the image"):
        require_on_image(world, shape, affine, what="start")


def test_the_message_names_the_first_stray_point_and_the_image_extent():
    affine = np.diag([0.5, 0.5, 1.0, 1.0])
    affine[:3, 3] = (10.0, 20.0, 0.0)
    points = [[12.0, 22.0, 0.0], [500.0, 22.0, 0.0], [12.0, -400.0, 0.0]]
    with pytest.raises(InputError) as info:
        require_on_image(points, (40, 40, 1), affine, what="--contour 'lv.json'")
    message = str(info.value)
    assert "--contour 'lv.json': 2 of 3 points lie off the image" in message
    assert "the first at (500, 22, 0) mm" in message
    assert "x 9.75 to 29.75, y 19.75 to 39.75, z -0.5 to 0.5 mm" in message
    assert "\n" not in message


def test_region_on_grid_keeps_a_world_ball_across_grids():
    """A ball drawn on an oblique grid, carried onto a flipped, coarser one."""

    def grid_ball(shape, affine, radius=9.0, centre=(3.0, -2.0, 5.0)):
        idx = np.indices(shape).reshape(3, -1).astype(float)
        world = affine[:3, :3] @ idx + affine[:3, 3:4]
        d = np.linalg.norm(world - np.reshape(centre, (3, 1)), axis=0)
        return (d <= radius).reshape(shape)

    a = np.eye(4)
    a[:3, :3] = (
        Rotation.from_euler("xyz", [20, -10, 35], degrees=True).as_matrix() * 0.5
    )
    a[:3, 3] = a[:3, :3] @ [-30.0, -30.0, -30.0] + [3.0, -2.0, 5.0]
    mask = grid_ball((60, 60, 60), a)
    b = np.diag([-1.2, 1.0, 1.5, 1.0])  # x flipped, anisotropic
    b[:3, 3] = [20.0, -20.0, -15.0]
    got = region_on_grid(mask.astype(np.uint8), a, (34, 40, 30), b)
    want = grid_ball((34, 40, 30), b)
    assert abs(int(got.sum()) - int(want.sum())) <= 0.05 * want.sum()
    assert (got ^ want).sum() <= 0.1 * want.sum()  # the rim only
    # beside the mask's grid: nothing
    far = b.copy()
    far[:3, 3] += 500.0
    assert not region_on_grid(mask, a, (10, 10, 10), far).any()


def test_region_on_grid_of_one_slice_holds_its_plane():
    mask = np.zeros((8, 6, 1))
    mask[2:5, 1:4, 0] = 1.0
    a = np.diag([0.5, 0.5, 1.0, 1.0])
    flipped = a.copy()
    flipped[0, 0] = -0.5
    flipped[0, 3] = 3.5  # the same pixels, x stored the other way
    got = region_on_grid(mask, a, (8, 6, 1), flipped)
    np.testing.assert_array_equal(got[::-1], mask > 0.5)
    above = a.copy()
    above[2, 3] = 0.6  # more than half a slice off its plane
    assert not region_on_grid(mask, a, (8, 6, 1), above).any()


@given(
    k=st.integers(0, 6),
    ahead=st.integers(1, 6),
    back_refits=st.sets(st.integers(0, 6)),
    ahead_refits=st.sets(st.integers(0, 5)),
)
@settings(max_examples=40, deadline=None)
def test_a_backward_run_joins_a_forward_one_in_time_order(
    k, ahead, back_refits, ahead_refits
):
    """A run tracked back from frame ``k`` and one ahead from it: one record.

    Frames ``k, k - 1, ..., 0`` and ``k, ...`` give frames ``0, 1, ...``,
    frame ``k`` once (the forward run's), the refitted frames renumbered
    with them.
    """
    from modalmotion.imaging import TrackingSettings
    from modalmotion.imaging.record import TrackRecord

    start = object()

    def run(frames, refits):
        n = len(frames)
        return TrackRecord(
            start=start,
            times=np.arange(n, dtype=float),
            settings=TrackingSettings(),
            nodes=[np.full((2, 3), float(f)) for f in frames],
            quality=[{"frame": f} for f in frames],
            distances=[float(f) for f in frames],
            seconds=[float(f) for f in frames],
            refitted=sorted(i for i in refits if i < n),
        )

    back = run(list(range(k, -1, -1)), back_refits)
    forward = run(list(range(k, k + ahead)), ahead_refits)
    joined = forward.after(back, np.arange(k + ahead) * 0.1)
    frames = list(range(k + ahead))
    assert [float(x[0, 0]) for x in joined.nodes] == frames
    assert [q["frame"] for q in joined.quality] == frames
    assert joined.distances == joined.seconds == [float(f) for f in frames]
    refit = {k - i for i in back.refitted if i > 0} | {k + i for i in forward.refitted}
    assert joined.refitted == sorted(refit)
    np.testing.assert_allclose(joined.times, np.arange(k + ahead) * 0.1)
    other = TrackRecord(
        start=object(), times=back.times, settings=back.settings, nodes=back.nodes
    )
    with pytest.raises(InputError, match="same start"):
        forward.after(other, back.times)
