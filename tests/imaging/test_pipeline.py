"""Tracking the phantom's cavity through a cycle (known motion): the acceptance runs.

The figures of "What it must show" (mean distance to the true endocardium at
most 0.5 voxel at every frame, ejection fraction within 3 points) on small
phantoms: defaults, twice the noise, and anisotropic voxels. The full-size
runs are in benchmarks/bench_tracking.py.
"""

import hypothesis
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.spatial import cKDTree

from modalmotion.errors import InputError
from modalmotion.imaging import HeartPhantom, heart_phantom, sphere_from_mask
from modalmotion.imaging.pipeline import (
    TrackingSettings,
    crop_box,
    edge_sigma,
    image_forces,
    track,
)


def run(frames=10, **phantom):
    images, affine, mask0, truth = heart_phantom(frames=frames, rng=0, **phantom)
    reference = sphere_from_mask(mask0, affine)
    out = list(track((images[..., t] for t in range(frames)), affine, reference))
    return out, affine, truth


def check(out, affine, truth, voxel):
    p = HeartPhantom()
    frames = len(out)
    for t, frame in enumerate(out):
        true = cKDTree(p.cavity_boundary(t / frames))
        distance, _ = true.query(frame.fit.surface.nodes)
        assert distance.mean() <= 0.5 * voxel, (t, distance.mean() / voxel)
    volumes = np.array([f.fit.surface.volume() / 1e3 for f in out])
    ef = 100 * (1 - volumes.min() / volumes.max())
    true_ef = 100 * (1 - truth.volumes_ml.min() / truth.volumes_ml.max())
    assert abs(ef - true_ef) <= 3.0, (ef, true_ef)
    assert int(np.argmin(volumes)) == int(np.argmin(truth.volumes_ml))
    assert_allclose(volumes, truth.volumes_ml, rtol=0.06)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("phantom", "voxel"),
    [
        ({"size": 64}, 2.25),
        ({"size": 64, "noise": 0.10}, 2.25),  # twice the default noise
        ({"spacing": (2.25, 2.25, 4.5)}, 2.25),  # anisotropic: the in-plane voxel
    ],
    ids=["defaults", "2x-noise", "anisotropic"],
)
def test_tracking_meets_the_targets(phantom, voxel):
    out, affine, truth = run(**phantom)
    assert all(f.fit.converged for f in out)
    check(out, affine, truth, voxel)


def test_the_auto_preset_is_echo_in_a_plane_and_the_defaults_in_a_volume():
    from modalmotion.errors import InputError
    from modalmotion.imaging.pipeline import PRESETS, auto_preset

    assert auto_preset((640, 480, 1)) == "echo"
    assert auto_preset((64, 64, 64)) == "phantom"
    assert auto_preset((64, 64, 2)) == "phantom"  # two slices: a volume
    assert {auto_preset((9, 9, 1)), auto_preset((9, 9, 9))} <= set(PRESETS)
    with pytest.raises(InputError, match="must be"):
        auto_preset((640, 480))


def test_crop_box_keeps_world_coordinates():
    affine = np.diag([1.5, 2.0, 3.0, 1.0])
    affine[:3, 3] = [-10.0, 4.0, 7.0]
    points = np.array([[5.0, 20.0, 40.0], [14.0, 30.0, 55.0]])
    box, crop = crop_box((40, 40, 40), affine, points, 6.0)
    lo = np.array([b.start for b in box])
    # voxel (i, j, k) of the crop is voxel lo + (i, j, k) of the image
    assert_allclose(
        crop[:3, :3] @ [1, 2, 3] + crop[:3, 3],
        affine[:3, :3] @ (lo + np.array([1, 2, 3])) + affine[:3, 3],
    )
    vox = np.linalg.solve(affine, np.column_stack([points, np.ones(2)]).T).T[:, :3]
    hi = np.array([b.stop for b in box])
    assert np.all(lo <= vox.min(axis=0) - 6.0 / np.diag(affine)[:3] + 1)
    assert np.all(hi >= vox.max(axis=0) + 6.0 / np.diag(affine)[:3])
    # a box past the image edge is clipped to it
    box, _ = crop_box((40, 40, 40), affine, points, 500.0)
    assert box == (slice(0, 40), slice(0, 40), slice(0, 40))


def test_cropped_forces_equal_whole_frame_forces_near_the_surface():
    images, affine, mask0, _ = heart_phantom(frames=2, size=48, rng=1)
    surface = sphere_from_mask(mask0, affine)
    settings = TrackingSettings()
    whole = image_forces(images[..., 0], affine, settings.with_(margin=None))
    cropped = image_forces(images[..., 0], affine, settings, around=surface.nodes)
    assert cropped.distance.size < 0.5 * whole.distance.size
    f_whole = whole.force(surface.nodes, metric="plane")
    f_crop = cropped.force(surface.nodes, metric="plane")
    # the hysteresis thresholds follow the box's largest gradient: nearly all agree
    close = np.linalg.norm(f_whole - f_crop, axis=1) < 1e-9
    assert close.mean() > 0.95


@pytest.mark.slow
@pytest.mark.parametrize("case", ["dark-blood", "oblique-affine"])
def test_tracking_is_independent_of_contrast_and_orientation(case):
    from scipy.spatial.transform import Rotation

    frames = 10
    images, affine, mask0, truth = heart_phantom(frames=frames, size=64, rng=3)
    rot = np.eye(4)
    if case == "dark-blood":
        images = images.max() - images  # the cavity darker than the wall
    else:
        rot[:3, :3] = Rotation.from_euler(
            "xyz", [35, -20, 50], degrees=True
        ).as_matrix()
        rot[:3, 3] = [10.0, -5.0, 3.0]
        affine = rot @ affine
    out = list(
        track(
            (images[..., t] for t in range(frames)),
            affine,
            sphere_from_mask(mask0, affine),
        )
    )
    p = HeartPhantom()
    for t, frame in enumerate(out):
        true = p.cavity_boundary(t / frames) @ rot[:3, :3].T + rot[:3, 3]
        distance, _ = cKDTree(true).query(frame.fit.surface.nodes)
        assert distance.mean() <= 0.5 * 2.25, (t, distance.mean())
    volumes = np.array([f.fit.surface.volume() / 1e3 for f in out])
    ef = 100 * (1 - volumes.min() / volumes.max())
    true_ef = 100 * (1 - truth.volumes_ml.min() / truth.volumes_ml.max())
    assert abs(ef - true_ef) <= 3.0


def test_track_surface_on_precomputed_maps_equals_the_pipeline():
    from modalmotion.imaging.fit import track_surface

    frames = 3
    images, affine, mask0, _ = heart_phantom(frames=20, size=40, rng=4)
    images = images[..., :frames]
    reference = sphere_from_mask(mask0, affine, grid=(12, 24))
    settings = TrackingSettings(n_modes=20, margin=None)
    maps = [image_forces(images[..., t], affine, settings) for t in range(frames)]
    fits = track_surface(
        reference, maps, n_modes=20, stiffness=settings.stiffness, tol=settings.tol
    )
    out = list(
        track((images[..., t] for t in range(frames)), affine, reference, settings)
    )
    for fit, done in zip(fits, out, strict=True):
        assert_allclose(fit.surface.nodes, done.fit.surface.nodes, atol=1e-12)


@pytest.mark.slow
def test_two_levels_follow_large_motion_between_frames():
    # 5 frames a cycle: the first step takes the cavity from 120 to about 60 mL
    frames = 5
    images, affine, mask0, _ = heart_phantom(frames=frames, size=64, rng=0)
    reference = sphere_from_mask(mask0, affine)
    p = HeartPhantom()

    def worst(levels):
        out = list(
            track(
                (images[..., t] for t in range(frames)),
                affine,
                reference,
                TrackingSettings(levels=levels),
            )
        )
        d = [
            cKDTree(p.cavity_boundary(t / frames)).query(f.fit.surface.nodes)[0].mean()
            for t, f in enumerate(out)
        ]
        return max(d) / 2.25

    # one level is captured by the wrong edges at frame 1, its base turned
    # inside out: flagged (a self-intersection), it is refitted from half
    # resolution (before the turned-face test it passed, worst 0.5+ voxel)
    assert worst(1) < 0.5
    assert worst(2) < 0.5


def test_halve_keeps_world_coordinates():
    from modalmotion.imaging.pipeline import halve

    affine = np.diag([1.0, 1.5, 2.0, 1.0])
    affine[:3, 3] = [5.0, -3.0, 2.0]
    image = np.random.default_rng(0).random((20, 18, 4))
    coarse, a = halve(image, affine)
    assert coarse.shape == (10, 9, 4)  # the 4-voxel axis is kept
    # coarse voxel (i, j, k) sits where fine voxel (2i, 2j, k) does
    assert_allclose(a @ [3, 4, 1, 1], affine @ [6, 8, 1, 1])


def _oblique(affine):
    """``affine`` turned and moved in the world: an oblique copy's, and the turn."""
    from scipy.spatial.transform import Rotation

    turn = np.eye(4)
    turn[:3, :3] = Rotation.from_euler("xyz", [35, -20, 50], degrees=True).as_matrix()
    turn[:3, 3] = [10.0, -5.0, 3.0]
    return turn @ affine, turn


@pytest.mark.slow
@pytest.mark.parametrize("forces", ["edges", "four terms"])
@pytest.mark.parametrize("layout", ["flipped", "transposed", "oblique"])
def test_tracked_nodes_do_not_depend_on_the_voxel_layout(layout, forces):
    # the same world image stored in another voxel order gives the same nodes;
    # an oblique copy (the same voxels, the world turned) the same nodes turned,
    # from the same start turned (a start built from its mask has its angular
    # origin fixed by the world axes: other nodes, the same surface). With
    # block matching, anchor and region: before the motion prior
    # (appearance.MATCH_PRIOR) the flipped copy's nodes were 0.26 voxel apart
    settings = (
        TrackingSettings()
        if forces == "edges"
        else TrackingSettings(matching=1.0, anchor=1.0, region=1.0)
    )
    frames = 10
    images, affine, mask0, _ = heart_phantom(frames=frames, size=40, rng=0)
    turn = np.eye(4)
    if layout == "flipped":
        change = np.diag([-1.0, 1.0, 1.0, 1.0])
        change[0, 3] = images.shape[0] - 1
        other, other_mask = images[::-1], mask0[::-1]
        other_affine = affine @ change
    elif layout == "transposed":
        change = np.eye(4)[[1, 0, 2, 3]]
        other, other_mask = images.transpose(1, 0, 2, 3), mask0.transpose(1, 0, 2)
        other_affine = affine @ change
    else:
        other, other_mask = images, mask0
        other_affine, turn = _oblique(affine)
    runs = []
    first = sphere_from_mask(mask0, affine)
    for imgs, aff, reference in (
        (images, affine, first),
        (
            other,
            other_affine,
            sphere_from_mask(other_mask, other_affine)
            if layout != "oblique"
            else first.with_nodes(first.nodes @ turn[:3, :3].T + turn[:3, 3]),
        ),
    ):
        out = track((imgs[..., t] for t in range(frames)), aff, reference, settings)
        runs.append(np.array([f.fit.surface.nodes for f in out]))
    back = (runs[1] - turn[:3, 3]) @ turn[:3, :3]
    voxel = float(np.linalg.norm(affine[:3, 0]))
    assert np.abs(runs[0] - back).max() < 0.05 * voxel


@pytest.mark.slow
def test_all_four_terms_give_the_same_nodes_on_a_flipped_64_cubed_phantom():
    # block matching's ties broken toward the least motion and one normal per
    # pole ring: the same nodes to 1e-4 voxel (before: 1.8 voxels, then 0.068
    # with the region term's pole normals turning over)
    frames = 10
    images, affine, mask0, _ = heart_phantom(frames=frames, size=64, rng=0)
    change = np.diag([-1.0, 1.0, 1.0, 1.0])
    change[0, 3] = images.shape[0] - 1
    settings = TrackingSettings(matching=1.0, anchor=1.0, region=1.0)
    runs = []
    for imgs, aff, mask in (
        (images, affine, mask0),
        (np.ascontiguousarray(images[::-1]), affine @ change, mask0[::-1]),
    ):
        reference = sphere_from_mask(mask, aff)
        out = track((imgs[..., t] for t in range(frames)), aff, reference, settings)
        runs.append(np.array([f.fit.surface.nodes for f in out]))
    voxel = float(affine[0, 0])
    assert np.abs(runs[0] - runs[1]).max() < 0.005 * voxel


@pytest.mark.slow
def test_realistic_anatomy_meets_the_targets():
    # LV blood continuous with the atrium and the outflow (no base edge),
    # papillary muscles, an apex that recedes and breathing: defaults, untuned
    from modalmotion.imaging import HeartPhantom

    p = HeartPhantom(atrium=True, papillary=True, apex_recession=8.0, breathing=4.0)
    frames = 10
    images, affine, mask0, truth = heart_phantom(
        frames=frames, size=64, rng=0, params=p
    )
    reference = sphere_from_mask(mask0, affine)
    out = list(track((images[..., t] for t in range(frames)), affine, reference))
    voxel = float(affine[0, 0])
    for t, f in enumerate(out):
        d, _ = cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)
        assert d.mean() <= 0.4 * voxel, (t, d.mean() / voxel)
        assert np.percentile(d, 95) <= 1.2 * voxel, (t, np.percentile(d, 95) / voxel)
    volumes = np.array([f.fit.surface.volume() for f in out])
    ef = 100 * (1 - volumes.min() / volumes.max())
    true_ef = 100 * (1 - truth.volumes_ml.min() / truth.volumes_ml.max())
    assert abs(ef - true_ef) <= 2.0
    assert not any(f.quality.flagged for f in out)


def test_valve_plane_surface_has_an_unsupported_flat_base():
    _, affine, mask0, _ = heart_phantom(frames=2, size=48, rng=0)
    plain = sphere_from_mask(mask0, affine)
    carried = sphere_from_mask(mask0, affine, valve_plane=True)
    assert plain.support is None
    assert_allclose(carried.nodes, plain.nodes)
    cap = carried.support == 0
    assert 50 < cap.sum() < 0.4 * len(cap)
    # the cap is the flat base: its nodes lie within a voxel of one plane
    z = carried.nodes[cap, 2]
    assert np.ptp(z) <= affine[2, 2] + 1e-9
    assert carried.with_nodes(carried.nodes + 1.0).support is carried.support


def _carried_distances(rng, **params):
    """A realistic phantom (64^3, 10 frames) tracked with its valve plane carried.

    Returns the frames and each frame's node distances to the true cavity
    boundary (voxels).
    """
    p = HeartPhantom(atrium=True, papillary=True, **params)
    images, affine, mask0, truth = heart_phantom(frames=10, size=64, rng=rng, params=p)
    reference = sphere_from_mask(mask0, affine, valve_plane=True)
    out = list(track((images[..., t] for t in range(10)), affine, reference))
    voxel = float(affine[0, 0])
    return out, [
        cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)[0] / voxel
        for t, f in enumerate(out)
    ]


@pytest.mark.slow
def test_a_carried_valve_plane_tracks_an_atrium_without_a_base_edge():
    _, distances = _carried_distances(0, apex_recession=8.0)
    for d in distances:
        assert d.mean() <= 0.4
        assert np.percentile(d, 95) <= 1.0  # the base no longer lags


@pytest.mark.slow
def test_an_apex_receding_12_mm_with_breathing_is_refitted_with_a_carried_plane():
    """A variant no setting was chosen on: apex 12 mm, breathing 6 mm, seed 8.

    The apex lagged 5.8 voxels at frames 2-4 (worst mean 1.36 voxel, p95
    5.6), nothing flagged: the one-level fit's mean edge distance, the
    refit's trigger, was over every node, and the carried cap's nodes, which
    no edge holds (1.0-1.6 mm where the wall's are 0.25), hid the lost apex.
    Over the supported nodes alone it is refitted from half resolution.
    """
    out, distances = _carried_distances(8, apex_recession=12.0, breathing=6.0)
    for t, d in enumerate(distances):
        assert d.mean() <= 0.4, (t, d.mean())
        assert np.percentile(d, 95) <= 1.2, (t, np.percentile(d, 95))
    assert sum(f.refitted for f in out) >= 2


@pytest.mark.slow
def test_the_poles_stay_points_and_no_ring_passes_through_the_axis():
    """A hyperdynamic ventricle (EF 72 %), 10 frames: its end-systole.

    Before the pole term the modes moved the base cap's rings inward by
    about the rim's 9 mm, smooth in the lattice's rows, and the inner rings
    crossed the axis (1.85 % of the area inside out at ES, the pole ring
    opened to 7.9 mm): the nodes stayed on the boundary, so only the
    turned faces show it.
    """
    from modalmotion.imaging.fit import pole_rings
    from modalmotion.imaging.quality import turned_area_fraction

    p = HeartPhantom(ef=0.72, twist=20.0)
    images, affine, mask0, truth = heart_phantom(frames=10, size=64, rng=5, params=p)
    reference = sphere_from_mask(mask0, affine)
    assert [len(r) for r in pole_rings(reference)] == [48, 48]
    out = list(track((images[..., t] for t in range(10)), affine, reference))
    for f in out:
        x = f.fit.surface.nodes
        assert turned_area_fraction(f.fit.surface, reference) < 1e-3, f.index
        assert not f.quality.self_intersecting
        for ring in pole_rings(reference):
            spread = np.linalg.norm(x[ring] - x[ring].mean(0), axis=1).max()
            assert spread < affine[0, 0], (f.index, spread)  # 7.9 mm before
    d = cKDTree(truth.cavity_boundary(p, 3)).query(out[3].fit.surface.nodes)[0]
    assert d.mean() <= 0.4 * affine[0, 0]


def test_the_mean_edge_distance_leaves_out_the_carried_cap():
    """``FitResult.mean_distance``: the nodes the image supports alone."""
    from modalmotion.imaging.edges import edge_map, mask_boundary
    from modalmotion.imaging.fit import fit_surface, supported_nodes

    _, affine, mask0, _ = heart_phantom(frames=2, size=48, rng=0)
    carried = sphere_from_mask(mask0, affine, valve_plane=True)
    edges = edge_map(mask_boundary(mask0), affine)
    fit = fit_surface(carried, edges, n_modes=6, max_iterations=1)
    cap = carried.support == 0
    distance = np.linalg.norm(edges.force(fit.surface.nodes), axis=1)
    assert_allclose(fit.mean_distance, distance[~cap].mean(), rtol=1e-12)
    assert supported_nodes(sphere_from_mask(mask0, affine)) == slice(None)


def test_threads_change_no_tracked_node_and_stopping_early_releases_them():
    """Block matching beside the edge maps, FFTs on two workers: the same nodes.

    And the same confidence to the bit.
    """
    import threading

    images, affine, mask0, _ = heart_phantom(
        frames=10, size=48, rng=3, params=HeartPhantom(speckle=0.8)
    )
    reference = sphere_from_mask(mask0, affine, grid=(12, 24))
    nodes, quality = {}, {}
    for threads in (1, 2):
        s = TrackingSettings(matching=1.0, anchor=1.0, region=1.0, threads=threads)
        out = list(track((images[..., t] for t in range(4)), affine, reference, s))
        nodes[threads] = np.stack([f.fit.surface.nodes for f in out])
        quality[threads] = [f.quality for f in out]
    np.testing.assert_array_equal(nodes[1], nodes[2])
    assert quality[1] == quality[2]
    assert [f.index for f in out] == [0, 1, 2, 3]
    s = TrackingSettings(matching=1.0, threads=2)
    frames = track((images[..., t] for t in range(10)), affine, reference, s)
    for _ in zip(range(3), frames, strict=False):
        pass
    frames.close()  # a caller that stops early: the matching thread is gone
    names = [t.name for t in threading.enumerate()]
    assert not [n for n in names if n.startswith("modalmotion-match")]


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("failure", ["read", "interrupt", "bad frame"])
def test_a_sequence_failing_at_a_frame_delivers_every_frame_before_it(threads, failure):
    """The frames done are delivered before a failure raises.

    A read that fails, an interrupt or a frame refused, on one thread or
    two (the next frame's patches are prepared on the second while the
    generator waits).
    """
    images, affine, mask0, _ = heart_phantom(
        frames=10, size=48, rng=3, params=HeartPhantom(speckle=0.8)
    )
    reference = sphere_from_mask(mask0, affine, grid=(12, 24))
    error = {"read": OSError, "interrupt": KeyboardInterrupt, "bad frame": InputError}

    def frames():
        for t in range(3):
            yield images[..., t]
        if failure == "bad frame":
            yield images[..., 3].astype(complex)
        raise error[failure]("the disk is gone")

    s = TrackingSettings(matching=1.0, anchor=1.0, region=1.0, threads=threads)
    delivered = []
    tracked = track(frames(), affine, reference, s)
    with pytest.raises(error[failure], match=r"disk|real numbers"):
        delivered.extend(f.index for f in tracked)
    assert delivered == [0, 1, 2]


@pytest.mark.parametrize("predict", [False, True])
def test_each_frames_windows_are_built_once_and_its_patches_ahead(monkeypatch, predict):
    """One set of search windows a frame, on one thread or two.

    With two, the previous frame's patches are transformed ahead (while the
    next frame is read) and only searched in its windows; the nodes are the
    ones the single thread finds, which builds each frame's patches in turn.
    With ``predict`` the reach halves from the third frame: the patches
    ahead are built for it.
    """
    from modalmotion.imaging import appearance, pipeline

    images, affine, mask0, _ = heart_phantom(
        frames=10, size=48, rng=4, params=HeartPhantom(speckle=0.8)
    )
    reference = sphere_from_mask(mask0, affine, grid=(12, 24))
    calls = {"windows": 0, "match": 0}
    windows, match = pipeline.search_windows, appearance.SearchWindows.match

    def counted_windows(*args, **kwargs):
        calls["windows"] += 1
        return windows(*args, **kwargs)

    def counted_match(self, *args, **kwargs):
        calls["match"] += 1
        return match(self, *args, **kwargs)

    monkeypatch.setattr(pipeline, "search_windows", counted_windows)
    monkeypatch.setattr(appearance.SearchWindows, "match", counted_match)
    nodes, seen = {}, {}
    for threads in (1, 2):
        calls.update(windows=0, match=0)
        s = TrackingSettings(matching=1.0, anchor=1.0, predict=predict, threads=threads)
        out = list(track((images[..., t] for t in range(5)), affine, reference, s))
        nodes[threads] = np.stack([f.fit.surface.nodes for f in out])
        seen[threads] = dict(calls)
    np.testing.assert_array_equal(nodes[1], nodes[2])
    assert seen[1] == {"windows": 4, "match": 4}  # frames 1-4, once each
    assert seen[2] == {"windows": 4, "match": 0}  # the patches came ahead


def test_threads_out_of_range_are_refused():
    from modalmotion import InputError

    with pytest.raises(InputError, match="threads=0"):
        TrackingSettings(threads=0)


@pytest.mark.slow
def test_the_texture_preset_recovers_the_twist_of_a_speckled_wall():
    """The patch term in the wall recovers the twist that edges do not see.

    Speckle moving with the myocardium at 1.1 mm voxels (a seed the
    benchmark does not use), and SPAMM tags (7 mm apart; the benchmark's are
    8): within 2 degrees of the apex-to-base twist.
    """
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parents[2] / "benchmarks"))
    from bench_tracking import _twist

    for p in (HeartPhantom(speckle=0.8), HeartPhantom(tags=7.0)):
        _check_twist(p, _twist)


def _check_twist(p, _twist):
    images, affine, mask0, truth = heart_phantom(frames=10, size=128, rng=2, params=p)
    reference = sphere_from_mask(mask0, affine)
    twists = {}
    for name in ("phantom", "texture"):
        s = TrackingSettings.preset(name, levels=2 if name == "phantom" else 1)
        out = list(track((images[..., t] for t in range(10)), affine, reference, s))
        nodes = [f.fit.surface.nodes for f in out]
        twists[name], true_twist = _twist(nodes, reference, truth)
        if name == "texture":
            for t, f in enumerate(out):
                d = cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)[0]
                assert d.mean() <= 0.4 * affine[0, 0], (t, d.mean())
    assert true_twist > 4.0  # the phantom twists
    assert abs(twists["texture"] - true_twist) <= 2.0, (twists, true_twist)
    assert abs(twists["phantom"] - true_twist) > 2.0, (twists, true_twist)  # edges


def test_a_term_on_some_nodes_pulls_as_hard_and_only_there():
    from modalmotion.imaging.appearance import MatchedTargets
    from modalmotion.imaging.pipeline import _on_nodes

    rng = np.random.default_rng(0)
    n, pick = 10, np.array([1, 4, 7])
    term = MatchedTargets(
        targets=rng.random((3, 3)), scores=np.ones(3), weights=rng.random(3)
    )
    whole = _on_nodes(term, pick, n)
    x = rng.random((n, 3))
    a, b = whole.linear_force(x)
    a_some, b_some = term.linear_force(x[pick])
    assert_allclose(a[pick], a_some * n / 3)
    assert_allclose(b[pick], b_some * n / 3)
    rest = np.setdiff1d(np.arange(n), pick)
    assert not a[rest].any()
    assert not b[rest].any()
    assert _on_nodes(term, slice(None), n) is term


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("patch_offset", float("nan"), "patch_offset=nan must be a finite"),
        ("patch_offset", -2e3, "over a metre"),
        ("search", 1e308, "search=1e[+]308 mm is over a metre"),
        ("patch_radius", 0.0, "patch_radius=0"),
    ],
)
def test_lengths_no_image_holds_are_refused(field, value, message):
    from modalmotion import InputError

    with pytest.raises(InputError, match=message):
        TrackingSettings(**{field: value})


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("sigma", 1e-300, "sigma=1e-300 voxels is below 0.125"),  # 1 / 0 in the kernel
        # a kernel of radius 0: no gradient, "no edge voxels" from the track
        ("sigma", 0.1, "sigma=0.1 voxels is below 0.125: a Gaussian that narrow"),
        ("appearance", 1e308, "appearance=1e[+]308 is a weight relative to the edges"),
        ("matching", 1e7, "matching=1e[+]07 is a weight"),
        ("anchor", 1e308, "give 0 to 1e[+]06"),
        ("region", 1e308, "region=1e[+]308"),  # a LinAlgError traceback before
        # the patches' Gaussian weights overflowed (found by the fuzz test)
        ("patch_radius", 1e-300, "patch_radius=1e-300 mm is under 0.01 mm"),
        ("search", 1e-5, "search=1e-05 mm is under 0.01 mm"),
    ],
)
def test_weights_and_smoothing_beyond_any_use_are_refused(field, value, message):
    """Found by a sweep of every track option over the fuzz test's hostile values.

    A weight of 1e308 overflowed the fit's normal equations (a ValueError
    or a LinAlgError traceback from ``track``), a sigma of 1e-300 voxel
    divided by zero; the largest and smallest accepted still build.
    """
    from modalmotion import InputError

    with pytest.raises(InputError, match=message):
        TrackingSettings(**{field: value})
    TrackingSettings(sigma=0.125, appearance=1e6, matching=1e6, anchor=1e6, region=1e6)
    TrackingSettings(patch_radius=0.01, region_reach=0.01, search=0.01)


@pytest.mark.parametrize(
    "changes", [{"patch_radius": 999.0}, {"search": 500.0, "matching": 1.0}]
)
def test_patches_wider_than_the_frame_are_refused_at_the_first_frame(changes):
    """A 999 mm patch on a 144 mm frame was a MemoryError (the confidence's patches)."""
    from modalmotion import InputError

    images, affine, mask0, _ = heart_phantom(frames=20, size=40, rng=0)
    settings = TrackingSettings(**changes)
    frames = (images[..., t] for t in range(2))
    with pytest.raises(InputError, match=r"spans .* more than the frame's 144 mm"):
        next(track(frames, affine, sphere_from_mask(mask0, affine), settings))


def test_an_unknown_polarity_is_refused():
    from modalmotion import InputError

    with pytest.raises(InputError, match="polarity='inward' must be any, along"):
        TrackingSettings(polarity="inward")  # type: ignore[arg-type]


def _disc_with_flecks(dark_inside, *, spacing=0.5, n=120):
    """A disc of radius 12 mm, with 16 bright flecks of 1 mm 1 mm inside its rim."""
    xy = (np.mgrid[:n, :n] - n / 2) * spacing
    img = np.where(np.hypot(*xy) < 12.0, 20.0, 100.0)
    for angle in np.linspace(0, 2 * np.pi, 16, endpoint=False):
        c = 10.0 * np.array([np.cos(angle), np.sin(angle)])
        img[np.hypot(xy[0] - c[0], xy[1] - c[1]) < 1.0] = 100.0
    img = img + 5 * np.random.default_rng(0).standard_normal((n, n))
    if not dark_inside:
        img = 120.0 - img
    affine = np.diag([spacing, spacing, 1.0, 1.0])
    affine[:2, 3] = -n / 2 * spacing
    return img[:, :, None], affine


@pytest.mark.parametrize(
    ("dark_inside", "learned"),
    [(True, "along"), (False, "against")],
    ids=["dark-blood", "bright-blood"],
)
def test_the_learned_polarity_ignores_edges_that_face_the_wrong_way(
    dark_inside, learned
):
    """Flecks inside the cavity (trabeculae, speckle) hold an "any" fit; "auto" not.

    The start lies inside the flecks' outer rims: with every edge kept the
    contour stays on them (1.5 mm short on average); with the polarity
    learned on the first frame the flecks' outer rims face the wrong way
    and the contour reaches the cavity's boundary.
    """
    from modalmotion.imaging.contour import contour_from_polygon

    img, affine = _disc_with_flecks(dark_inside)
    psi = np.linspace(0, 2 * np.pi, 48, endpoint=False)
    start = contour_from_polygon(
        10.5 * np.column_stack((np.cos(psi), np.sin(psi))), affine
    )
    errors = {}
    for polarity in ("any", "auto"):
        s = TrackingSettings(n_modes=12, polarity=polarity, margin=None)
        (done,) = track([img], affine, start, s)
        assert done.polarity == (learned if polarity == "auto" else "any")
        x = done.fit.surface.nodes
        errors[polarity] = np.abs(np.hypot(x[:, 0], x[:, 1]) - 12.0).mean()
    assert errors["auto"] < 0.2
    assert errors["any"] > 1.0


def test_a_frame_lost_at_one_level_is_fitted_again_from_half_resolution():
    """The frame whose edge distance jumps is refitted coarse to fine.

    A speckled wall (edges inside it) and 4 voxels of motion a frame at
    1.5 mm: every frame stays on the wall (edges alone at one level lose it,
    0.88 voxel at frame 5).
    """
    p = HeartPhantom(speckle=0.8)
    images, affine, mask0, truth = heart_phantom(frames=10, size=96, rng=5, params=p)
    reference = sphere_from_mask(mask0, affine)
    out = list(track((images[..., t] for t in range(10)), affine, reference))
    assert any(f.refitted for f in out)
    for t, f in enumerate(out):
        d = cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)[0]
        assert d.mean() <= 0.4 * affine[0, 0], (t, d.mean() / affine[0, 0])
    # block matching reaches 6 mm: no refit there
    s = TrackingSettings(matching=1.0)
    matched = list(track((images[..., t] for t in range(4)), affine, reference, s))
    assert not any(f.refitted for f in matched)


def test_end_diastole_to_end_systole_in_one_frame_is_refitted_from_coarse_voxels():
    """Four frames a cycle at 1.5 mm voxels: the volume halves in one frame.

    The surface starts inside the end-systolic wall, nearer its epicardium;
    one halving (3 mm voxels, the refit before) follows it outward (154 ml
    for 56), two (6 mm, :func:`refit_levels`) find the endocardium.
    """
    from modalmotion.imaging.pipeline import refit_levels

    images, affine, mask0, truth = heart_phantom(frames=4, size=96, rng=0)
    reference = sphere_from_mask(mask0, affine)
    assert refit_levels((60, 60, 60), affine) == 3

    def volumes(s):
        out = list(track((images[..., t] for t in range(4)), affine, reference, s))
        return np.array([f.fit.surface.volume() / 1e3 for f in out]), out

    tracked, out = volumes(TrackingSettings())
    assert out[1].refitted
    assert_allclose(tracked[1:], truth.volumes_ml[1:], rtol=0.05)
    halved_once, _ = volumes(TrackingSettings(levels=2))  # no refit at 2 levels
    assert halved_once[1] > 1.5 * truth.volumes_ml[1]


@pytest.mark.slow
def test_a_ct_like_ventricle_beside_lung_keeps_its_endocardium(monkeypatch):
    """Blood 350, myocardium 100, lung -800 HU beyond it, noise 25 HU.

    The epicardium's edge is several times the endocardium's: with the
    hysteresis scaled by the largest gradient every frame tracked the
    epicardium (4.7-6.5 voxels off, nothing flagged); scaled by the drawn
    boundary's own contrast (``edges.boundary_fraction``) it meets the
    targets. A refit onto the epicardium (nearer its clean edges, its
    contrast 4x) is no longer kept.
    """
    import modalmotion.imaging.pipeline as pipeline

    p = HeartPhantom()
    images, affine, mask0, truth = heart_phantom(
        frames=10, size=96, rng=0, params=p, noise=0.0
    )
    hu = np.where(
        images >= 0.35,
        100 + (images - 0.35) / 0.65 * 250,
        -800 + (images - 0.08) / 0.27 * 900,
    )
    hu += 25.0 * np.random.default_rng(1).standard_normal(hu.shape)
    reference = sphere_from_mask(mask0, affine)

    def worst_and_ef():
        out = list(track((hu[..., t] for t in range(10)), affine, reference))
        d = [
            cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)[0]
            for t, f in enumerate(out)
        ]
        v = np.array([f.fit.surface.volume() for f in out])
        return max(x.mean() for x in d) / affine[0, 0], 100 * (1 - v.min() / v.max())

    true_ef = 100 * (1 - truth.volumes_ml.min() / truth.volumes_ml.max())
    worst, ef = worst_and_ef()
    assert worst <= 0.4
    assert abs(ef - true_ef) <= 2.0
    monkeypatch.setattr(pipeline, "boundary_fraction", lambda *a, **k: 1.0)
    worst, _ = worst_and_ef()
    assert worst > 2.0  # the largest gradient's scale: on the epicardium


def test_refit_levels_halve_the_largest_voxel_toward_the_refit_scale():
    from modalmotion.imaging.pipeline import REFIT_SCALE, refit_levels

    def levels(shape, *spacing):
        return refit_levels(shape, np.diag([*spacing, 1.0]))

    assert levels((80, 80, 80), REFIT_SCALE / 4, REFIT_SCALE / 4, REFIT_SCALE / 4) == 3
    # the largest side decides (thick slices), at least one halving
    assert levels((80, 80, 40), 0.75, 0.75, 3.0) == 2
    assert levels((80, 80, 80), 20.0, 20.0, 20.0) == 2
    # a 2D image refits from half resolution (coarser lost the real echo)
    assert levels((200, 200, 1), 0.5, 0.5, 10.0) == 2
    # no more halvings than halve() makes: axes of 16 voxels or more
    assert levels((40, 40, 40), 0.5, 0.5, 0.5) == 3  # 40 -> 20 -> 10


@pytest.mark.slow
def test_a_cut_through_the_valve_neither_loses_the_cavity_nor_raises_a_flag():
    """Frames 4-6 with the valve cut open: the atrial blood joins the cavity.

    The edge the surface held at the base is gone for three frames (the
    realistic phantom's frames, the same motion); the surface stays on the
    cavity (it starts from the frame before, and the base cap is a low
    mode) and the confidence, which flags a lost frame, flags none.
    """
    frames, size = 10, 64
    images, affine, mask0, _ = heart_phantom(frames=frames, size=size, rng=0)
    opened, _, _, _ = heart_phantom(
        frames=frames, size=size, rng=0, params=HeartPhantom(atrium=True)
    )
    images = images.copy()
    images[..., 4:7] = opened[..., 4:7]
    reference = sphere_from_mask(mask0, affine)
    out = list(track((images[..., t] for t in range(frames)), affine, reference))
    voxel = float(affine[0, 0])
    p = HeartPhantom()
    for t, frame in enumerate(out):
        distance, _ = cKDTree(p.cavity_boundary(t / frames)).query(
            frame.fit.surface.nodes
        )
        assert distance.mean() <= 0.4 * voxel, (t, distance.mean() / voxel)
    assert not [f.index for f in out if f.quality.flagged]


def _textured_pair(step_px):
    """A smoothed random texture (0.5 mm pixels) and a copy moved by ``step_px``."""
    from scipy.ndimage import gaussian_filter

    rng = np.random.default_rng(3)
    texture = gaussian_filter(rng.normal(size=(240, 240)), 2.0, mode="wrap")
    affine = np.diag([0.5, 0.5, 1.0, 1.0])
    before = texture[:, :, None]
    after = np.roll(texture, step_px, axis=0)[:, :, None]  # +x by step_px pixels
    return before, after, affine


@pytest.mark.parametrize("predicted", [True, False])
def test_predicted_windows_find_a_motion_beyond_the_search(predicted):
    """Windows centred on the constant-velocity prediction (``predict``).

    The texture moves 8 mm this frame after 6 mm the frame before; the search
    is 6 mm. Centred on the nodes the windows cannot reach 8 mm; centred on
    the prediction (6 mm on) they reach 3 mm around it and find it.
    """
    from modalmotion.imaging._sampling import smooth_frame as smooth
    from modalmotion.imaging.pipeline import PATCH_SIGMA, _BlockMatching

    before, after, affine = _textured_pair(16)  # 8 mm
    angles = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    nodes = np.column_stack(
        (50 + 15 * np.cos(angles), 60 + 15 * np.sin(angles), np.zeros(24))
    )
    normals = np.column_stack((np.cos(angles), np.sin(angles), np.zeros(24)))
    s = TrackingSettings(matching=1.0, search=6.0, predict=predicted)
    previous = (smooth(before, PATCH_SIGMA), affine, None, (nodes, normals))
    here = (smooth(after, PATCH_SIGMA), affine, None, s)
    moved = np.tile([6.0, 0.0, 0.0], (24, 1)) if predicted else None
    matched, _ = _BlockMatching(previous, previous, here, {}, moved).result()
    truth = nodes + np.array([8.0, 0.0, 0.0])
    error = np.linalg.norm(matched.targets - truth, axis=1)
    if predicted:
        assert error.max() < 0.25, error.max()
        assert matched.scores.min() > 0.95
    else:  # the true position lies beyond the window
        assert np.median(error) > 1.0, np.median(error)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("params", "seed", "carried", "predict"),
    [
        ({"atrium": True, "papillary": True, "apex_recession": 8.0}, 0, False, False),
        ({"atrium": True, "speckle": 0.5}, 10, True, False),
        ({"atrium": True, "papillary": True, "apex_recession": 8.0}, 0, False, True),
    ],
    ids=["apex recedes 8 mm", "atrium, speckle, carried base", "apex, predicted"],
)
def test_all_four_terms_keep_up_at_ten_frames_a_cycle(params, seed, carried, predict):
    """All four terms, 64^3, 10 frames a cycle, the windows on the nodes.

    While block matches peaking on their window's border pulled, the first
    two lost the ventricle with nothing flagged (worst mean 0.67 / 1.23
    voxel, p95 2.29 / 4.48, EF 50.1 / 36.8 against 58.2): the anchor's
    correlation is a ridge along the wall, whose highest point the border
    cuts. Measured since: 0.278 / 0.71 (EF 59.1) and 0.249 / 0.76 (EF 58.4).
    The windows centred on the prediction (``predict``) kept up with the
    first before (0.284 / 0.69, EF 59.1) and still do.
    """
    p = HeartPhantom(**params)
    images, affine, mask0, truth = heart_phantom(frames=10, size=64, rng=seed, params=p)
    reference = sphere_from_mask(mask0, affine, valve_plane=carried)
    s = TrackingSettings(matching=1.0, anchor=1.0, region=1.0, predict=predict)
    out = list(track((images[..., t] for t in range(10)), affine, reference, s))
    voxel = float(affine[0, 0])
    worst_mean, worst_p95 = 0.0, 0.0
    for t, f in enumerate(out):
        d = cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)[0] / voxel
        worst_mean = max(worst_mean, float(d.mean()))
        worst_p95 = max(worst_p95, float(np.percentile(d, 95)))
    assert worst_mean <= 0.4, worst_mean
    assert worst_p95 <= 1.2, worst_p95
    v = np.array([f.fit.surface.volume() for f in out])
    ef = 100 * (1 - v.min() / v.max())
    true_ef = 100 * (1 - truth.volumes_ml.min() / truth.volumes_ml.max())
    assert abs(ef - true_ef) <= 2.0, (ef, true_ef)


@pytest.mark.slow
def test_an_apex_lost_inside_the_wall_is_flagged_and_a_good_track_is_not():
    """All four terms lose a 12 mm receding apex inside the wall (10 frames a cycle).

    The lost nodes sit in the uniform myocardium: the contrast, the patch
    correlation and the wrong-side fraction (0.000-0.007) saw nothing, and
    no frame was flagged while the truth lay 3.4-5.2 voxels away. Their
    95th-percentile edge distance rises to 1.1-1.7 voxels against the
    first frame's 0.29; the edges alone track the same phantom well and
    raise no flag.
    """
    p = HeartPhantom(atrium=True, papillary=True, apex_recession=12.0)
    images, affine, mask0, truth = heart_phantom(frames=10, size=64, rng=8, params=p)
    reference = sphere_from_mask(mask0, affine, valve_plane=True)
    voxel = float(affine[0, 0])
    four = TrackingSettings(matching=1.0, anchor=1.0, region=1.0)
    for settings, lost_somewhere in ((four, True), (TrackingSettings(), False)):
        out = list(
            track((images[..., t] for t in range(10)), affine, reference, settings)
        )
        p95 = []
        for t, f in enumerate(out):
            d = cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)[0]
            p95.append(float(np.percentile(d, 95)) / voxel)
        lost = [t for t, d in enumerate(p95) if d > 3.0]
        flagged = [f.index for f in out if f.quality.flagged]
        assert bool(lost) is lost_somewhere, p95
        assert set(lost) <= set(flagged), (lost, flagged)
        if not lost_somewhere:
            assert flagged == []
        else:
            assert all(
                any(r.startswith("off the edges") for r in out[t].quality.reasons)
                for t in lost
            )


def _affine(*spacing):
    return np.diag([*spacing, 1.0])


def test_edge_sigma_on_isotropic_thick_interpolated_and_planar_voxels():
    shape = (40, 40, 20)
    assert_allclose(edge_sigma(1.5, _affine(2.0, 2.0, 2.0), shape), [3.0, 3.0, 3.0])
    # slices twice as thick or less: the finest voxels' smoothing along them
    assert_allclose(edge_sigma(1.0, _affine(2.0, 2.0, 4.0), shape), [2.0, 2.0, 2.0])
    assert_allclose(edge_sigma(1.0, _affine(1.5, 1.5, 2.5), shape), [1.5, 1.5, 1.5])
    # thicker, as given: half a slice
    assert_allclose(edge_sigma(1.0, _affine(1.5, 1.5, 8.0), shape), [1.5, 1.5, 4.0])
    # 8 mm slices interpolated to 8 / 3 mm: sigma of the interpolated voxels
    thirds = _affine(1.5, 1.5, 8.0 / 3.0)
    acquired = (1.5, 1.5, 8.0)
    assert_allclose(
        edge_sigma(1.0, thirds, shape, acquired=acquired), [1.5, 1.5, 8.0 / 3.0]
    )
    # interpolated in two (4 mm to 2 mm): the same
    assert_allclose(
        edge_sigma(1.0, _affine(1.5, 1.5, 2.0), shape, acquired=(1.5, 1.5, 4.0)),
        [1.5, 1.5, 2.0],
    )
    # a coarse level (voxels halved to 4.5 mm) keeps sigma of its voxels
    assert_allclose(
        edge_sigma(1.0, _affine(4.5, 4.5, 4.5), shape, acquired=(2.25,) * 3),
        [4.5, 4.5, 4.5],
    )
    # a 2D image: the third axis (one voxel) keeps its own; the plane's finest
    planar = edge_sigma(1.0, _affine(0.5, 0.6, 3.0), (64, 64, 1))
    assert_allclose(planar, [0.5, 0.5, 3.0])
    with pytest.raises(InputError, match="acquired"):
        edge_sigma(1.0, _affine(1.0, 1.0, 1.0), shape, acquired=(1.0, 0.0, 1.0))
    with pytest.raises(InputError, match="shape"):
        edge_sigma(1.0, _affine(1.0, 1.0, 1.0), (4, 4))


@hypothesis.settings(max_examples=60, deadline=None)
@given(
    spacing=st.lists(st.floats(0.2, 12.0), min_size=3, max_size=3),
    factor=st.lists(st.integers(1, 4), min_size=3, max_size=3),
    sigma=st.floats(0.3, 3.0),
    order=st.permutations([0, 1, 2]),
)
def test_edge_sigma_is_bounded_and_free_of_the_axes_order(
    spacing, factor, sigma, order
):
    acquired = np.array(spacing)
    seen = acquired / np.array(factor)  # each axis interpolated in `factor`
    shape = (30, 30, 30)
    out = edge_sigma(sigma, _affine(*seen), shape, acquired=acquired)
    assert np.all(out >= sigma * seen.min() * (1 - 1e-12))
    assert np.all(out <= sigma * seen * (1 + 1e-12))
    assert np.all(out <= sigma * np.maximum(0.5 * acquired, seen.min()) * (1 + 1e-12))
    moved = edge_sigma(sigma, _affine(*seen[order]), shape, acquired=acquired[order])
    assert_allclose(moved, out[order], rtol=1e-12)


@pytest.mark.slow
def test_a_base_beneath_an_atrium_on_slices_twice_as_thick_keeps_its_edge():
    """2 x 2 x 4 mm voxels, atrium carried, seed 27: a variant nothing was chosen on.

    With ``sigma`` voxels along every axis (4 mm along z) the base's edge
    beneath the atrium faded in systole and the surface climbed the atrium's
    neck: the worst frame's 95th percentile 2.7 voxels (2 mm), EF 55.7
    against 58.2, nothing flagged. The edges' smoothing now half a slice
    along z (:func:`edge_sigma`): 0.95.
    """
    p = HeartPhantom(atrium=True)
    frames = 10
    images, affine, mask0, truth = heart_phantom(
        frames=frames, rng=27, params=p, spacing=(2.0, 2.0, 4.0)
    )
    reference = sphere_from_mask(mask0, affine, valve_plane=True)
    out = list(track((images[..., t] for t in range(frames)), affine, reference))
    for t, f in enumerate(out):
        d = cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)[0] / 2.0
        assert d.mean() <= 0.4, (t, d.mean())
        assert np.percentile(d, 95) <= 1.2, (t, np.percentile(d, 95))
    volumes = np.array([f.fit.surface.volume() for f in out])
    ef = 100 * (1 - volumes.min() / volumes.max())
    assert abs(ef - 100 * (1 - truth.volumes_ml.min() / truth.volumes_ml.max())) <= 2


@pytest.mark.slow
def test_a_stack_of_thick_slices_is_tracked_as_interpolated_and_layout_free():
    """1.5 x 1.5 x 8 mm voxels (a cine MR short-axis stack), seed 13, untuned.

    As given (``max_aspect=None``) the edges see the stack smoothed by half a
    slice (4 mm) along z: the worst frame's mean node distance is 1.80 mm, EF
    55.4 % against 58.2 (by a whole slice, before :func:`edge_sigma`: 2.25 mm,
    EF 54); interpolated to 2.67 mm along z (the default) 0.96 mm, EF 56.1.
    The same stack stored with its thick axis first and flipped gives the
    same nodes.
    """
    from modalmotion.imaging import HeartPhantom

    p = HeartPhantom()
    frames = 10
    images, affine, mask0, truth = heart_phantom(
        frames=frames, rng=13, params=p, spacing=(1.5, 1.5, 8.0)
    )

    def run(imgs, aff, m, **changes):
        reference = sphere_from_mask(m, aff)
        s = TrackingSettings(**changes)
        out = list(track((imgs[..., t] for t in range(frames)), aff, reference, s))
        return np.array([f.fit.surface.nodes for f in out])

    def worst_mean(nodes):
        return max(
            cKDTree(truth.cavity_boundary(p, t)).query(x)[0].mean()
            for t, x in enumerate(nodes)
        )

    interpolated = run(images, affine, mask0)
    assert worst_mean(interpolated) < 1.2
    assert worst_mean(run(images, affine, mask0, max_aspect=None)) > 1.5
    change = np.eye(4)[[2, 1, 0, 3]]  # voxel axes (z, y, x), then x flipped
    flip = np.diag([-1.0, 1.0, 1.0, 1.0])
    flip[0, 3] = images.shape[2] - 1
    other = images.transpose(2, 1, 0, 3)[::-1]
    other_mask = mask0.transpose(2, 1, 0)[::-1]
    moved = run(other, affine @ change @ flip, other_mask)
    assert np.abs(moved - interpolated).max() < 0.05 * 1.5


def test_a_refit_goes_one_level_coarser_only_where_the_frame_can_halve_again():
    from modalmotion.imaging.pipeline import _coarser_refit

    assert _coarser_refit((80, 80, 80), 2)  # 40^3 after one halving: once more
    assert not _coarser_refit((24, 24, 24), 2)  # 12^3: no axis of 16 left
    assert _coarser_refit((24, 24, 40), 2)  # the long axis halves on
    assert not _coarser_refit((200, 200, 1), 2)  # 2D: never coarser


def test_a_wall_turned_onto_the_epicardium_is_fitted_again_with_its_own_edges(
    monkeypatch,
):
    """A draw no setting was chosen on (seed 9121, EF 0.74, the apex receding 11 mm).

    At frame 2, the fastest of systole, one side of the wall (rows 12-18, a
    quarter of the way round) stayed on the epicardium, 4-5 voxels out, as
    the endocardium moved past it: every edge pulls at the defaults, and the
    epicardium's was the nearest. 4.5 % of the nodes then have their wall on
    the wrong side (too few to flag); fitted again with the edges of the
    boundary's own polarity (learned on frame 0) alone, it follows the
    endocardium.
    """
    import modalmotion.imaging.pipeline as pipeline

    p = HeartPhantom(
        edv_ml=140, ef=0.74, thickness=6.8, long_axis=56, twist=21,
        shortening=0.21, atrium=True, apex_recession=11, breathing=5,
    )  # fmt: skip
    images, affine, mask0, truth = heart_phantom(frames=10, rng=9121, params=p, size=64)
    reference = sphere_from_mask(mask0, affine, valve_plane=True)
    voxel = float(np.linalg.norm(affine[:3, :3], axis=0).min())

    def worst():
        frames = track((images[..., t] for t in range(3)), affine, reference)
        return max(
            np.percentile(
                cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)[0],
                95,
            )
            / voxel
            for t, f in enumerate(frames)
        )

    assert worst() <= 1.2
    monkeypatch.setattr(pipeline, "TURNED_REFIT", np.inf)  # without the refit
    assert worst() > 2.0


@pytest.mark.slow
def test_a_thick_stack_whose_base_jumps_between_slices_is_flagged():
    """1.5 x 1.5 x 8 mm voxels with an atrium carried, seed 14 (:data:`THICK`).

    The base term's match jumps between slices: -7.5, +7.2, -8.0, +5.4 mm
    at frames 2-5 (the truth moves 0.7-3.1 mm a frame); frame 3 is the
    worst (95th percentile 9.5 mm). Nothing was flagged before; the three
    frames whose base came back are now, and the EF is called unreliable.
    """
    from modalmotion.imaging import HeartPhantom
    from modalmotion.imaging.record import TrackRecord

    p = HeartPhantom(atrium=True, papillary=True)
    frames = 10
    images, affine, mask0, truth = heart_phantom(
        frames=frames, rng=14, params=p, spacing=(1.5, 1.5, 8.0)
    )
    reference = sphere_from_mask(mask0, affine, valve_plane=True)
    settings = TrackingSettings()
    record = TrackRecord(
        start=reference, times=np.arange(float(frames)), settings=settings
    )
    p95 = []
    for t, done in enumerate(
        track((images[..., t] for t in range(frames)), affine, reference, settings)
    ):
        record.add(done)
        d = cKDTree(truth.cavity_boundary(p, t)).query(done.fit.surface.nodes)[0]
        p95.append(np.percentile(d, 95))
    flagged = record.flagged()
    assert int(np.argmax(p95)) in flagged
    assert set(flagged) <= {3, 4, 5}
    summary = record.summary()
    assert summary["reliable"] is False
    assert "ejection fraction is unreliable" in summary["reliability"]


@pytest.mark.parametrize("terms", [False, True])
def test_a_blank_volume_is_carried_and_the_frames_after_it_tracked_as_before(terms):
    """A dropped 3D frame: flagged, the frame before's surface carried, no loss.

    The frames after it are matched against the last one that showed the
    image: within a tenth of a voxel of the track without the gap at the
    defaults (0.016 mm measured), and within half a voxel with block
    matching, anchor and region (0.35 voxel at the next frame, falling).
    """
    images, affine, mask0, _ = heart_phantom(frames=10, size=48, rng=0)
    reference = sphere_from_mask(mask0, affine)
    s = TrackingSettings()
    if terms:
        s = s.with_(matching=1.0, anchor=1.0, region=1.0)
    plain = list(track((images[..., t] for t in range(10)), affine, reference, s))
    gap = images.copy()
    gap[..., 4] = 0
    out = list(track((gap[..., t] for t in range(10)), affine, reference, s))
    assert [f.index for f in out if f.quality.flagged] == [4]
    np.testing.assert_array_equal(out[4].fit.surface.nodes, out[3].fit.surface.nodes)
    voxel = float(affine[0, 0])
    worst = max(
        np.abs(out[t].fit.surface.nodes - plain[t].fit.surface.nodes).max()
        for t in range(5, 10)
    )
    assert worst < (0.5 if terms else 0.1) * voxel


def test_the_smoothing_in_mm_is_the_same_anatomy_smoothed_at_any_pixel_size():
    """``sigma_mm``: ``sigma`` becomes it over the finest voxel side, at the start.

    The echo preset's 0.5 mm on a 0.6 mm-pixel phantom tracks to the very
    nodes of ``sigma = 0.5 / 0.6`` voxels; changing ``sigma`` alone turns it
    off; on coarse voxels it stops at a quarter voxel (a narrower Gaussian's
    derivative has no samples but its centre's: no gradient at all).
    """
    from modalmotion.imaging import HeartPhantom, echo_phantom
    from modalmotion.imaging.contour import contour_from_polygon
    from modalmotion.imaging.pipeline import MIN_SIGMA_FROM_MM

    echo = TrackingSettings.preset("echo")
    assert echo.sigma_mm == 0.5
    assert TrackingSettings.preset("echo", sigma=2.0).sigma_mm is None
    assert echo.with_(sigma=2.0).sigma_mm is None
    assert echo.with_(sigma=2.0, sigma_mm=0.3).sigma_mm == 0.3
    assert TrackingSettings().sigma_mm is None  # the 3D defaults: voxels
    plane = np.diag([0.6, 0.6, 1.0, 1.0])
    assert echo.voxel_sigma((90, 80, 1), plane) == pytest.approx(0.5 / 0.6)
    # the finest side of the axes of more than one voxel: not the plane's 1 mm
    assert echo.voxel_sigma((90, 80, 1), np.diag([2.0, 2.0, 1.0, 1.0])) == 0.25
    assert echo.voxel_sigma((9, 8, 7), np.diag([4.0, 3.0, 9.0, 1.0])) == (
        MIN_SIGMA_FROM_MM
    )
    for bad in (-1.0, 0.0, float("nan"), 2e3):
        with pytest.raises(InputError, match="sigma_mm"):
            TrackingSettings(sigma_mm=bad)

    e = echo_phantom(frames=4, beats=1, pixel=0.6, params=HeartPhantom(), rng=2)
    start = contour_from_polygon(e.start.tolist(), e.affine, valve_plane=True)

    def nodes(settings):
        frames = (e.images[..., t] for t in range(4))
        out = track(frames, e.affine, start, settings, valid=e.valid)
        return np.stack([f.fit.surface.nodes for f in out])

    in_mm = nodes(echo)
    np.testing.assert_array_equal(in_mm, nodes(echo.with_(sigma=0.5 / 0.6)))
    # and one frame's edges, as image_forces gives them
    frame = e.images[..., 0]
    edges = image_forces(frame, e.affine, echo, around=start.nodes).edges
    same = image_forces(
        frame, e.affine, echo.with_(sigma=0.5 / 0.6), around=start.nodes
    )
    np.testing.assert_array_equal(edges, same.edges)
    assert np.abs(in_mm - nodes(echo.with_(sigma=1.0))).max() > 1e-3  # it differs
