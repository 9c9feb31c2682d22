"""The real echo clip, read from its DICOM and tracked against the manual contours."""

import numpy as np
import pytest

from modalmotion.imaging.contour import contour_from_polygon, polygon_mask
from modalmotion.imaging.cycles import dice
from modalmotion.imaging.pipeline import TrackingSettings, track
from modalmotion.imaging.record import TrackRecord

pytest.importorskip("data_store")


def _first_beat(noise_at=None):
    from modalmotion.io.data import echo_clip_path, echo_manual_contours
    from modalmotion.io.images import open_sequence

    seq = open_sequence(echo_clip_path())
    manual = {c["frame"]: c for c in echo_manual_contours()["contours"]}
    start = contour_from_polygon(manual[0]["points_mm"], seq.affine, valve_plane=True)
    settings = TrackingSettings.preset("echo")
    frames = [seq.frame(t) for t in range(31)]
    if noise_at is not None:
        rng = np.random.default_rng(0)
        frames[noise_at] = rng.uniform(0, 255, frames[0].shape)
    record = TrackRecord(start=start, times=seq.times, settings=settings)
    for done in track(iter(frames), seq.affine, start, settings, valid=seq.valid):
        record.add(done)
    return seq, manual, record


@pytest.mark.slow
def test_the_first_beat_against_the_manual_contours():
    seq, manual, record = _first_beat()
    x = record.positions()
    for t in (22, 30):  # ED and ES of the first beat
        truth = polygon_mask(manual[t]["points_mm"], seq.shape, seq.affine)
        ours = polygon_mask(x[t, :, :2], seq.shape, seq.affine)
        assert dice(truth, ours) > 0.82, (t, dice(truth, ours))
    assert len(record.flagged()) <= 3


@pytest.mark.slow
def test_a_frame_of_noise_in_the_real_clip_is_flagged():
    _, _, record = _first_beat(noise_at=12)
    assert 12 in record.flagged()
    assert record.quality[12]["confidence"] < 0.5
    assert "unreliable" in record.summary()["reliability"]


@pytest.mark.slow
def test_frames_whose_hinge_comes_off_the_annulus_are_flagged():
    """The contrast is judged against the typical frame's, not the drawn first one's.

    The frame-0 contour, drawn by hand, has a fraction of the contrast of the
    frames fitted after it; against it alone no later frame looked low, and
    frames 59-66 of the third beat, where the septal hinge comes off the
    annulus in a cusp, passed as fine. The cusp is the last release's echo
    preset's (every edge kept, as here); with the edge polarity learned the
    hinge stays nearer the annulus, and frames 61-62 are flagged. Since block
    matches peaking on their window's border no longer pull, the cusp is
    milder: frames 59-61 flagged (60-64 before). With block matching's ties
    broken toward the least motion (``appearance.MATCH_PRIOR``) the contrast
    of frames 59-62 is 0.54 / 0.40 / 0.28 / 0.50 of the typical frame's
    (0.46 / 0.39 / 0.37 / 0.63 before): frames 60-61 flagged, 59 and 62
    just above the threshold (0.5). The edges are smoothed one pixel here,
    as before the preset's smoothing was in mm: with its 0.5 mm (0.98 pixel)
    the cusp is milder still, and frame 61 alone is flagged.
    """
    from modalmotion.io.data import echo_clip_path, echo_manual_contours
    from modalmotion.io.images import open_sequence

    seq = open_sequence(echo_clip_path())
    manual = {c["frame"]: c for c in echo_manual_contours()["contours"]}
    start = contour_from_polygon(manual[0]["points_mm"], seq.affine, valve_plane=True)
    settings = TrackingSettings.preset("echo", polarity="any", sigma=1.0)
    frames = (seq.frame(t) for t in range(68))
    out = list(track(frames, seq.affine, start, settings, valid=seq.valid))
    low = [f.index for f in out if "low contrast inside/outside" in f.quality.reasons]
    assert len(set(range(59, 67)) & set(low)) >= 2, low
    assert not [t for t in low if t < 55], low


@pytest.mark.slow
def test_the_beats_of_the_whole_clip_are_its_beats():
    """The clip starts in mid-systole: no beat from a ripple at its start.

    The summary's cycle has one beat per heart beat, each ED within three
    frames of a manual ED frame where there is one (22, 46, 74), each FAC
    that of a beat (a 1 % ripple at frame 1 was once a "beat" of 14 %).
    """
    from modalmotion.io.data import echo_clip_path, echo_manual_contours
    from modalmotion.io.images import open_sequence

    seq = open_sequence(echo_clip_path())
    manual = {c["frame"]: c for c in echo_manual_contours()["contours"]}
    start = contour_from_polygon(manual[0]["points_mm"], seq.affine, valve_plane=True)
    settings = TrackingSettings.preset("echo")
    record = TrackRecord(start=start, times=seq.times, settings=settings)
    frames = (seq.frame(t) for t in range(seq.n_frames))
    for done in track(frames, seq.affine, start, settings, valid=seq.valid):
        record.add(done)
    beats = record.summary()["cycle"]["beats"]
    assert len(beats) == 4, beats  # about four beats in 3.8 s
    for beat, ed in zip(beats, (22, 46, 74), strict=False):
        assert abs(beat["ed_frame"] - ed) <= 3, (beat, ed)
    assert all(b["change_percent"] > 30 for b in beats), beats


@pytest.mark.slow
def test_the_clip_at_half_resolution_tracks_as_the_full_one():
    """The clip halved: pydicom's ``examples_ybr_color.dcm``, its first 30 frames.

    Its ultrasound region was left at the full frame's pixels, so it needs
    ``pixel_size`` (twice the full clip's; the halved pixel's centre lies a
    quarter of it, half a full pixel, before the full pixels' it averages).
    Every setting of the preset is in mm (its edge smoothing too, since
    ``sigma_mm``): from the same frame-0 contour the first ED's Dice against
    the manual contour is within 0.04 of the full clip's (measured 0.901
    against 0.884; smoothed one pixel, before, 0.915 against 0.902, the
    halved clip's pixel twice the smoothing; 0.905 against 0.894 before block
    matches on their window's border stopped pulling; the two tracked
    contours 2.0-2.4 mm apart there, about two of the halved clip's pixels),
    and nothing is flagged.
    """
    from pydicom.data import get_testdata_file

    from modalmotion.io.data import echo_clip_path, echo_manual_contours
    from modalmotion.io.images import open_sequence

    full = open_sequence(echo_clip_path())
    px = float(full.spacing[0])
    half = open_sequence(get_testdata_file("examples_ybr_color.dcm"), pixel_size=2 * px)
    manual = {
        c["frame"]: np.asarray(c["points_mm"])
        for c in echo_manual_contours()["contours"]
    }
    settings = TrackingSettings.preset("echo")
    scores = {}
    for name, seq, shift in (("full", full, 0.0), ("half", half, -0.5 * px)):
        start = contour_from_polygon(
            (manual[0] + shift).tolist(), seq.affine, valve_plane=True
        )
        frames = [seq.frame(t) for t in range(23)]
        out = list(track(frames, seq.affine, start, settings, valid=seq.valid))
        assert not [f.index for f in out if f.quality.flagged], name
        truth = polygon_mask((manual[22] + shift).tolist(), seq.shape, seq.affine)
        ours = polygon_mask(out[22].fit.surface.nodes[:, :2], seq.shape, seq.affine)
        scores[name] = dice(truth, ours)
    assert scores["half"] >= 0.86, scores
    assert abs(scores["half"] - scores["full"]) <= 0.04, scores


@pytest.mark.slow
def test_the_preset_tracks_the_clip_changed_in_ways_that_keep_its_truth():
    """Mirrored, the probe turned, half the frame rate, another grey map.

    The judged clips are not this one: the same clip changed as another
    scanner or sonographer would have it (the manual contours moved with the
    image) must track about as well (the first beat; the whole clip's table
    is ``bench_echo.variant_rows``). Measured at the first ED / ES: as read
    0.89 / 0.91, the changed clips 0.84-0.89 / 0.91-0.92; edges alone, which
    lose the ventricle, 0.74 on the clip as read.
    """
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parents[2] / "benchmarks"))
    from bench_echo import VARIANTS, variant_rows

    wanted = ("as read", "every second", "mirrored", "rotated 15", "another grey")
    cases = [v for v in VARIANTS if v[0].startswith(wanted)]
    assert len(cases) == len(wanted)
    rows = {r["variant"]: r for r in variant_rows(quick=True, cases=cases)}
    base = {f["frame"]: f["dice"] for f in rows.pop(cases[0][0])["frames"]}
    assert set(base) == {22, 30}
    for name, r in rows.items():
        got = {f["frame"]: f["dice"] for f in r["frames"]}
        assert set(got) == {22, 30}, name
        for t, d in got.items():
            assert d > 0.82, (name, t, d)
            assert d > base[t] - 0.06, (name, t, d, base[t])
        assert r["max_abs_area_error_percent"] < 25, (name, r)


@pytest.mark.slow
def test_the_clip_averaged_to_coarser_pixels_tracks_as_the_clip_as_read():
    """2 x 2 and 3 x 3 pixels averaged (1.02, 1.53 mm): the same smoothing in mm.

    The echo preset smooths the edges 0.5 mm, not one pixel: an image of
    coarser pixels is smoothed no more than the anatomy of the clip as read.
    Measured through the first beat (frames 22 and 30): Dice 0.919 / 0.887
    and 0.935 / 0.882, the end-systole 16 and 15 % large; smoothed one
    pixel, as before, 0.930 / 0.848 and 0.919 / 0.838, the end-systole 28
    and 27 % large, so this fails (``bench_echo.pixel_rows``: the whole
    clip).
    """
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parents[2] / "benchmarks"))
    from bench_echo import PIXEL_VARIANTS, variant_rows

    cases = [v for v in PIXEL_VARIANTS if v[1]["block"] in (2, 3)]
    for r in variant_rows(quick=True, cases=cases):
        got = {f["frame"]: f["dice"] for f in r["frames"]}
        assert set(got) == {22, 30}, r["variant"]
        assert min(got.values()) > 0.86, (r["variant"], got)
        assert r["max_abs_area_error_percent"] < 21, (r["variant"], r)
