"""The 2D+time echo phantom: its truth, and the echo preset tracked against it."""

import math

import numpy as np
import pytest

from modalmotion import InputError
from modalmotion.imaging import HeartPhantom, echo_phantom
from modalmotion.imaging.contour import contour_from_polygon, polygon_mask
from modalmotion.imaging.cycles import dice
from modalmotion.imaging.pipeline import TrackingSettings, track


def _area(points):
    p = np.asarray(points)
    return 0.5 * abs(
        np.dot(p[:, 0], np.roll(p[:, 1], -1)) - np.dot(p[:, 1], np.roll(p[:, 0], -1))
    )


def test_the_truth_is_the_cavity_closed_at_the_valve_plane():
    e = echo_phantom(frames=8, beats=1, pixel=0.8, params=HeartPhantom(atrium=True))
    x, y, _, t = e.images.shape
    assert e.cavity.shape == (x, y, 1, t)
    assert e.valid.shape == (x, y, 1)
    # the starting polygon (hinge, apex, hinge) outlines the first frame's cavity
    start = polygon_mask(e.start, (x, y, 1), e.affine)
    assert dice(start, e.cavity[..., 0]) > 0.99
    assert _area(e.start) == pytest.approx(e.areas_mm2[0], rel=0.02)
    # dark blood inside, bright wall and the sector's outside empty
    img = e.images[..., 0]
    assert img[e.cavity[..., 0]].mean() < 0.5 * img[e.valid & ~e.cavity[..., 0]].mean()
    assert np.all(img[~e.valid] == 0)
    # the cavity shrinks in systole: ES area about (1 - EF)^(2/3) of ED
    assert e.areas_mm2.min() < 0.7 * e.areas_mm2[0]


def test_bad_echo_phantom_requests():
    with pytest.raises(InputError, match="pixel"):
        echo_phantom(pixel=0)
    with pytest.raises(InputError, match="over 10 mm"):  # 1e308 overflowed (fuzz)
        echo_phantom(pixel=1e308)
    with pytest.raises(InputError, match="frames"):
        echo_phantom(frames=2)
    with pytest.raises(InputError, match="clutter"):
        echo_phantom(clutter=-1)
    with pytest.raises(InputError, match=r"clutter=1e\+308 must be at most 1e6"):
        echo_phantom(clutter=1e308)  # overflowed the float32 frames (fuzz)
    with pytest.raises(InputError, match="speckle"):
        echo_phantom(speckle=2.0)
    with pytest.raises(InputError, match="reverberation"):
        echo_phantom(reverberation=-0.1)
    with pytest.raises(InputError, match="reverberation"):
        echo_phantom(reverberation=1e300)
    with pytest.raises(InputError, match="ramp"):
        echo_phantom(ramp=1.5)


def test_the_ramp_greys_the_blood_next_to_the_wall_and_leaves_the_truth():
    """Blood a pixel from the myocardium greys, blood 15 mm from it does not."""
    import scipy.ndimage

    kw = {"frames": 4, "beats": 1, "pixel": 0.8, "speckle": 0.0, "noise": 0.0}
    kw |= {"blur": 0.0}
    plain = echo_phantom(**kw, rng=2)
    grey = echo_phantom(**kw, ramp=0.5, rng=2)
    np.testing.assert_array_equal(grey.cavity, plain.cavity)
    added = (grey.images - plain.images)[:, :, 0, 0]
    cavity = plain.cavity[:, :, 0, 0]
    depth = scipy.ndimage.distance_transform_edt(cavity) * 0.8  # mm from its rim
    rim = cavity & (depth <= 1.0) & (depth > 0)
    core = cavity & (depth >= 15.0)
    assert rim.any()
    assert core.any()
    # half of the blood-to-wall step (0.8) at the wall, fading over RAMP_MM
    assert 0.2 < np.median(added[rim]) < 0.4
    assert np.abs(added[core]).max() < 0.01
    assert np.all(added[~grey.valid[:, :, 0]] == 0)  # the sector as it was


def test_reverberation_is_one_speckled_pattern_that_stays_still_and_fades():
    """The same pattern added to every frame, grainy, brightest at the probe."""
    kw = {"frames": 6, "beats": 1, "pixel": 0.8, "speckle": 0.0, "noise": 0.0}
    plain = echo_phantom(**kw, rng=2)
    echoes = echo_phantom(**kw, reverberation=0.5, rng=2)
    added = (echoes.images - plain.images)[:, :, 0, :]
    fan = echoes.valid[:, :, 0]
    # frame after frame the same, whatever the heart does
    for t in range(1, added.shape[-1]):
        np.testing.assert_allclose(added[..., t], added[..., 0], atol=1e-5)
    first = added[..., 0]
    rows = np.nonzero(fan.any(axis=0))[0]
    near, far = rows[: len(rows) // 6], rows[-len(rows) // 6 :]
    near_values = first[:, near][fan[:, near]]
    assert near_values.mean() > 5 * first[:, far][fan[:, far]].mean()
    # a speckle's grain, not a smooth haze: it varies from pixel to pixel
    assert near_values.std() > 0.2 * near_values.mean()
    # the heart and its truth are the phantom's without it
    np.testing.assert_array_equal(echoes.cavity, plain.cavity)


def _echo_preset_dice(e):
    """The echo preset on phantom ``e`` from its start: the frames and their Dice."""
    start = contour_from_polygon(e.start.tolist(), e.affine, valve_plane=True)
    frames = (e.images[..., t] for t in range(e.images.shape[-1]))
    settings = TrackingSettings.preset("echo")
    out = list(track(frames, e.affine, start, settings, valid=e.valid))
    shape = e.images.shape[:3]
    scores = [
        dice(
            polygon_mask(f.fit.surface.nodes[:, :2], shape, e.affine), e.cavity[..., t]
        )
        for t, f in enumerate(out)
    ]
    return out, scores


@pytest.mark.slow
@pytest.mark.parametrize(
    "variant",
    [
        {},
        # a hazier, noisier clip recorded from mid-systole, papillary muscles
        # and a receding apex: none of these chose a parameter of the preset
        {"clutter": 0.8, "noise": 0.1, "first_phase": 0.25, "seed": 3},
        # speckled clutter that stays where it is while the heart moves
        {"clutter": 0.3, "reverberation": 0.6, "seed": 4},
    ],
)
def test_the_echo_preset_follows_the_phantom_without_drift(variant):
    v = dict(variant)
    seed = v.pop("seed", 0)
    heart = HeartPhantom(atrium=True, papillary=bool(v), apex_recession=6.0 * bool(v))
    e = echo_phantom(frames=20, beats=2, pixel=0.6, params=heart, rng=seed, **v)
    out, scores = _echo_preset_dice(e)
    assert min(scores) > 0.95, np.round(scores, 3)
    # the same phase one beat later: back within 1 mm (bounded drift)
    x0, x1 = out[0].fit.surface.nodes, out[20].fit.surface.nodes
    assert np.linalg.norm(x1 - x0, axis=1).mean() < 1.0
    assert not any(f.quality.flagged for f in out)


@pytest.mark.slow
def test_a_good_track_on_fine_pixels_raises_no_flag():
    """0.3 mm pixels, seed 31: a variant nothing was chosen on.

    Tracked within Dice 0.98 of the truth, 5 % of the nodes 0.45-0.6 mm from
    their edges (1.5-2 pixels, 3-4 times the first frame's): flagged off the
    edges at 12 of 30 frames while that floor was one pixel alone
    (``quality.OFF_EDGES_SHAPE``).
    """
    e = echo_phantom(
        frames=30, beats=1, pixel=0.3, params=HeartPhantom(atrium=True), rng=31
    )
    out, scores = _echo_preset_dice(e)
    assert min(scores) > 0.97, np.round(scores, 3)
    assert [f.index for f in out if f.quality.flagged] == []


def test_the_region_is_learned_from_the_wall_not_beyond_the_valve_plane():
    """Edges + region alone, the valve plane carried: the base stays at the valve.

    Beyond a carried valve plane is the atrium's blood; learned from every
    node, the "outside" statistics took that blood for wall and the region
    term pulled the hinges up the walls until the base cut the cavity in
    two (Dice 0.59 by frame 10).
    """
    e = echo_phantom(frames=20, beats=1, params=HeartPhantom(atrium=True), rng=0)
    start = contour_from_polygon(e.start.tolist(), e.affine, valve_plane=True)
    frames = (e.images[..., t] for t in range(20))
    out = list(
        track(frames, e.affine, start, TrackingSettings(region=1.0), valid=e.valid)
    )
    scores = [
        dice(
            polygon_mask(f.fit.surface.nodes[:, :2], e.images.shape[:3], e.affine),
            e.cavity[..., t],
        )
        for t, f in enumerate(out)
    ]
    assert min(scores) > 0.8, np.round(scores, 2)


@pytest.mark.slow
@pytest.mark.parametrize("layout", ["flipped", "transposed", "oblique"])
def test_the_echo_preset_does_not_depend_on_the_pixel_layout(layout):
    """Block matching, anchor and region too: the same world clip, the same nodes.

    Oblique: the same pixels on a plane turned in the world (a cine MR
    long-axis slice), the start outline turned with it: the nodes turned.
    Until the windows' sizes allowed for rounding (0.5 mm pixels turned are
    0.49999999999999994 mm), its patches were a pixel wider: 3.5 pixels off.
    """
    from scipy.spatial.transform import Rotation

    e = echo_phantom(frames=12, beats=1, params=HeartPhantom(atrium=True), rng=0)
    turn = np.eye(4)
    if layout == "flipped":
        change = np.diag([-1.0, 1.0, 1.0, 1.0])
        change[0, 3] = e.images.shape[0] - 1
        other, other_valid = e.images[::-1], e.valid[::-1]
    elif layout == "transposed":
        change = np.eye(4)[[1, 0, 2, 3]]
        other, other_valid = e.images.transpose(1, 0, 2, 3), e.valid.transpose(1, 0, 2)
    else:
        change, other, other_valid = np.eye(4), e.images, e.valid
        turn[:3, :3] = Rotation.from_euler(
            "xyz", [35, -20, 50], degrees=True
        ).as_matrix()
        turn[:3, 3] = [10.0, -5.0, 3.0]
    drawn = np.column_stack((e.start[:, :2], np.full(len(e.start), e.affine[2, 3])))
    runs = []
    for images, affine, valid, points in (
        (e.images, e.affine, e.valid, drawn),
        (
            np.ascontiguousarray(other),
            turn @ e.affine @ change,
            other_valid,
            drawn @ turn[:3, :3].T + turn[:3, 3],
        ),
    ):
        start = contour_from_polygon(points.tolist(), affine, valve_plane=True)
        out = track(
            (images[..., t] for t in range(12)),
            affine,
            start,
            TrackingSettings.preset("echo"),
            valid=valid,
        )
        runs.append(np.array([f.fit.surface.nodes for f in out]))
    back = (runs[1] - turn[:3, 3]) @ turn[:3, :3]
    pixel = float(np.linalg.norm(e.affine[:3, 0]))
    assert np.abs(runs[0] - back).max() < 0.05 * pixel


def test_a_start_drawn_inside_the_cavity_raises_no_flag():
    """The contrast's scale is the typical frame's, not a poorly drawn first one."""
    e = echo_phantom(frames=12, beats=1, params=HeartPhantom(atrium=True), rng=0)
    centre = e.start.mean(0)
    drawn = centre + 0.9 * (e.start - centre)  # 10 % inside, low contrast
    start = contour_from_polygon(drawn.tolist(), e.affine, valve_plane=True)
    frames = (e.images[..., t] for t in range(12))
    out = list(
        track(frames, e.affine, start, TrackingSettings.preset("echo"), valid=e.valid)
    )
    assert out[1].quality.contrast > 2.0  # the fitted frame: far more than drawn
    assert not [f.index for f in out if f.quality.flagged]


@pytest.mark.slow
def test_a_contour_that_slides_onto_the_epicardium_is_flagged(monkeypatch):
    """Edges alone, no valve plane, heavy clutter: the walls go to the epicardium.

    Without the refit of the boundary's own polarity (``TURNED_REFIT``) the
    median contrast still looks fine (most of the outline is right), the
    fraction of the wall turned round (myocardium inside, the dark
    surroundings outside) does not. With it (the default), those frames are
    fitted again with the edges of the cavity's polarity and the contour
    stays on the endocardium (worst Dice 0.931 -> 0.963). The echo preset
    on the same clip keeps the cavity and flags nothing.
    """
    import modalmotion.imaging.pipeline as pipeline

    e = echo_phantom(
        frames=20,
        beats=1,
        params=HeartPhantom(atrium=True),
        rng=3,
        clutter=0.8,
        noise=0.1,
    )

    def tracked(settings, valve):
        start = contour_from_polygon(e.start.tolist(), e.affine, valve_plane=valve)
        frames = (e.images[..., t] for t in range(20))
        return list(track(frames, e.affine, start, settings, valid=e.valid))

    def score(f):
        mask = polygon_mask(f.fit.surface.nodes.tolist(), e.images.shape[:3], e.affine)
        return dice(mask, e.cavity[..., f.index])

    held = tracked(TrackingSettings(), False)
    assert min(score(f) for f in held) > 0.95
    assert any(f.refitted for f in held)
    echo = tracked(TrackingSettings.preset("echo"), True)
    assert min(score(f) for f in echo) > 0.96
    monkeypatch.setattr(pipeline, "TURNED_REFIT", math.inf)
    edges = tracked(TrackingSettings(), False)
    # worst Dice 0.931 (0.887 before the fit stopped at a flip-flop's midpoint:
    # its steps ran to 200 iterations there and the contour slid further)
    lost = {f.index for f in edges if score(f) < 0.95}
    turned = {
        f.index
        for f in edges
        if any(r.startswith("wall on the wrong side") for r in f.quality.reasons)
    }
    assert len(lost) >= 3, lost  # the failure this test is about happens
    assert lost <= turned, (lost, turned)
    assert all(score(edges[t]) < 0.97 for t in turned)  # no false alarm
    assert not [f.index for f in echo if f.quality.flagged]


def _echo_nodes(images, e, frames=8):
    start = contour_from_polygon(e.start.tolist(), e.affine, valve_plane=True)
    out = track(
        (images[..., t] for t in range(frames)),
        e.affine,
        start,
        TrackingSettings.preset("echo"),
        valid=e.valid,
    )
    return list(out)


@pytest.mark.slow
@pytest.mark.parametrize("factor", [2.0**-40, 2.0**70, 1e-300, 1e-9, 1e20, 1e300])
def test_the_track_does_not_depend_on_the_intensity_unit(factor):
    """The same clip in other units tracks to the same nodes.

    The grey levels times 1e-5 or 1e20 tracked otherwise before
    (``pipeline.INTENSITY_RANGE``): a floor of the region term's spread and
    the confidence's contrast ratio are absolute, and the block matching's
    float32 transforms overflow beyond about 1e19. Powers of two are exact
    (the same nodes to rounding); other factors round every grey level, so
    the nodes agree to well within a pixel's hundredth.
    """
    e = echo_phantom(frames=12, beats=1, params=HeartPhantom(atrium=True), rng=0)
    plain = np.array([f.fit.surface.nodes for f in _echo_nodes(e.images, e)])
    images = e.images.astype(np.float64) * factor  # (float32 holds neither end)
    other = np.array([f.fit.surface.nodes for f in _echo_nodes(images, e)])
    pixel = float(np.linalg.norm(e.affine[:3, 0]))
    exact = math.frexp(factor)[0] == 0.5
    assert np.abs(other - plain).max() < (1e-9 if exact else 0.01) * pixel


def test_intensity_scale_is_one_in_usual_units_and_a_power_of_two_beyond():
    from modalmotion.imaging.pipeline import INTENSITY_RANGE, intensity_scale

    image = np.zeros((3, 3, 1))
    for peak in (1.0, 255.0, 4095.0, -1024.0, 65535.0, 1e9, *INTENSITY_RANGE):
        image[1, 1, 0] = peak
        assert intensity_scale(image) == 1.0, peak
    for peak in (3e-6, -1e-30, 1e12, 1e300):
        image[1, 1, 0] = peak
        scale = intensity_scale(image)
        assert 0.5 <= abs(peak) * scale < 1.0
        assert math.frexp(scale)[0] == 0.5  # a power of two: exact
    # outside the valid region nothing counts; nothing, zero or NaN: 1
    valid = np.zeros((3, 3, 1), dtype=bool)
    valid[0, 0, 0] = True
    assert intensity_scale(image, valid) == 1.0
    assert intensity_scale(np.zeros((3, 3, 1))) == 1.0
    assert intensity_scale(np.full((3, 3, 1), np.nan)) == 1.0


@pytest.mark.parametrize("value", [0.0, 0.37])
def test_a_blank_frame_is_flagged_and_carried_and_the_track_goes_on(value):
    """A dropped frame (black, or one grey: nothing around the surface).

    It stopped the track before ("no edge voxels"). Now the frame before's
    nodes are carried and the frame is flagged with confidence 0; the next
    frame is matched against the last frame that showed the image.
    """
    e = echo_phantom(frames=12, beats=1, params=HeartPhantom(atrium=True), rng=0)
    images = e.images.copy()
    images[..., 5] = value
    out = _echo_nodes(images, e, frames=12)
    assert [f.index for f in out] == list(range(12))
    assert [f.index for f in out if f.quality.flagged] == [5]
    blank = out[5].quality
    assert blank.confidence == 0.0
    assert blank.reasons[0].startswith("blank frame")
    np.testing.assert_array_equal(out[5].fit.surface.nodes, out[4].fit.surface.nodes)
    shape = e.images.shape[:3]
    for f in out[6:]:  # tracking resumed on the frames after it
        mask = polygon_mask(f.fit.surface.nodes[:, :2], shape, e.affine)
        assert dice(mask, e.cavity[..., f.index]) > 0.95, f.index


def test_a_blank_first_frame_is_refused():
    e = echo_phantom(frames=12, beats=1, params=HeartPhantom(atrium=True), rng=0)
    images = e.images.copy()
    images[..., 0] = 3.0
    with pytest.raises(InputError, match="first frame holds the one value 3"):
        _echo_nodes(images, e, frames=2)


def test_a_frame_of_infinities_is_refused_not_carried_as_blank():
    e = echo_phantom(frames=12, beats=1, params=HeartPhantom(atrium=True), rng=0)
    images = e.images.copy()
    images[..., 2] = np.inf
    with pytest.raises(InputError, match="NaN or infinite"):
        _echo_nodes(images, e, frames=4)
