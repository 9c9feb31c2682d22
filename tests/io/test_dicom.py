"""DICOM as users have it: multi-frame clips, enhanced MR, cine folders, real echo."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose, assert_array_equal

from modalmotion import InputError
from modalmotion.io.dicom import is_dicom_file, luminance
from modalmotion.io.images import open_sequence

pydicom = pytest.importorskip("pydicom")
from pydicom.dataset import Dataset, FileMetaDataset  # noqa: E402
from pydicom.uid import ExplicitVRLittleEndian, generate_uid  # noqa: E402

US_MULTIFRAME = "1.2.840.10008.5.1.4.1.1.3.1"
ENHANCED_MR = "1.2.840.10008.5.1.4.1.1.4.1"
ENHANCED_US_VOLUME = "1.2.840.10008.5.1.4.1.1.6.2"
MR = "1.2.840.10008.5.1.4.1.1.4"


def _dataset(sop_class, rows, cols):
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = sop_class
    meta.MediaStorageSOPInstanceUID = generate_uid()
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds = Dataset()
    ds.file_meta = meta
    ds.SOPClassUID = sop_class
    ds.SOPInstanceUID = meta.MediaStorageSOPInstanceUID
    ds.Rows, ds.Columns = rows, cols
    ds.BitsAllocated, ds.BitsStored, ds.HighBit = 8, 8, 7
    ds.PixelRepresentation = 0
    return ds


def us_clip(frames, *, calibrated=True, frame_time=40.0, vector=None):
    """An RGB ultrasound clip ``(T, rows, cols, 3)`` uint8 as a DICOM dataset."""
    t, rows, cols, _ = frames.shape
    ds = _dataset(US_MULTIFRAME, rows, cols)
    ds.Modality = "US"
    ds.SamplesPerPixel = 3
    ds.PhotometricInterpretation = "RGB"
    ds.PlanarConfiguration = 0
    ds.NumberOfFrames = t
    if frame_time is not None:
        ds.FrameTime = frame_time
    if vector is not None:
        ds.FrameTimeVector = [float(v) for v in vector]
    if calibrated:
        region = Dataset()
        region.RegionSpatialFormat = 1
        region.RegionDataType = 1
        region.RegionLocationMinX0, region.RegionLocationMinY0 = 2, 1
        region.RegionLocationMaxX1, region.RegionLocationMaxY1 = cols - 3, rows - 2
        region.PhysicalUnitsXDirection = region.PhysicalUnitsYDirection = 3
        region.PhysicalDeltaX, region.PhysicalDeltaY = 0.04, 0.05  # cm
        ds.SequenceOfUltrasoundRegions = [region]
    ds.PixelData = np.ascontiguousarray(frames, dtype=np.uint8).tobytes()
    return ds


def fan_frames(t=5, rows=40, cols=50, seed=0):
    """Speckle inside a fan (apex at the top), black outside, a text blob aside."""
    rng = np.random.default_rng(seed)
    r, c = np.mgrid[:rows, :cols]
    angle = np.arctan2(c - cols / 2, r + 2.0)
    fan = (np.abs(angle) < 0.6) & (np.hypot(r + 2.0, c - cols / 2) < rows - 4)
    frames = np.zeros((t, rows, cols, 3), np.uint8)
    for k in range(t):
        grey = (60 + 120 * rng.random((rows, cols))) * fan
        frames[k] = np.stack([grey, 0.9 * grey, 0.8 * grey], -1).astype(np.uint8)
    frames[:, 2:5, 2:6] = 200  # burned-in text, outside the fan
    return frames, fan


def test_ultrasound_clip_calibrated_luminance_sector(tmp_path):
    frames, fan = fan_frames()
    path = tmp_path / "clip.dcm"
    us_clip(frames).save_as(path, enforce_file_format=True)
    assert is_dicom_file(path)
    seq = open_sequence(path)
    assert seq.shape == (50, 40, 1)
    assert seq.n_frames == 5
    assert_allclose(seq.spacing, [0.4, 0.5, 1.0])  # PhysicalDelta in cm -> mm
    assert_allclose(seq.times, np.arange(5) * 0.04)
    assert seq.info["calibration"] == "SequenceOfUltrasoundRegions"
    # luminance, in (X, Y, 1) = (column, row) order
    assert_allclose(seq.frame(2)[:, :, 0], luminance(frames[2]).T)
    # the sector: the fan, not the text blob, within a pixel of its border
    valid = seq.valid[:, :, 0].T
    assert not valid[2:5, 2:6].any()
    assert np.mean(valid[fan]) > 0.95
    assert np.mean(valid[~fan]) < 0.05


def test_repeated_frames_are_dropped_and_the_others_keep_their_times(tmp_path):
    frames, _ = fan_frames(t=6)
    frames[3] = frames[2]
    path = tmp_path / "clip.dcm"
    us_clip(frames, frame_time=None, vector=[0, 30, 30, 30, 40, 40]).save_as(
        path, enforce_file_format=True
    )
    seq = open_sequence(path)
    assert seq.n_frames == 5
    assert seq.info["duplicate_frames_dropped"] == [3]
    assert_allclose(seq.times, [0.0, 0.03, 0.06, 0.13, 0.17])
    assert_allclose(seq.frame(3)[:, :, 0], luminance(frames[4]).T)


def test_uncalibrated_clip_needs_an_explicit_pixel_size(tmp_path):
    frames, _ = fan_frames()
    path = tmp_path / "clip.dcm"
    us_clip(frames, calibrated=False).save_as(path, enforce_file_format=True)
    with pytest.raises(InputError, match=r"no pixel calibration.*--pixel-size"):
        open_sequence(path)
    seq = open_sequence(path, pixel_size=0.3)
    assert_allclose(seq.spacing, [0.3, 0.3, 1.0])
    assert seq.info["calibration"] == "--pixel-size"


def test_a_region_that_does_not_fit_the_frames_is_not_a_calibration(tmp_path):
    """A clip resized after calibration: the region's pixel size is not its own."""
    frames, _ = fan_frames()
    ds = us_clip(frames)
    ds.SequenceOfUltrasoundRegions[0].RegionLocationMaxX1 = 2 * 50 - 5  # for 100 px
    path = tmp_path / "clip.dcm"
    ds.save_as(path, enforce_file_format=True)
    with pytest.raises(
        InputError,
        match=r"region \(pixels 2-95 x 1-38\) does not fit its 50 x 40.*"
        r"--pixel-size",
    ):
        open_sequence(path)
    seq = open_sequence(path, pixel_size=0.8)
    assert_allclose(seq.spacing, [0.8, 0.8, 1.0])
    assert seq.info["calibration"] == "--pixel-size"
    assert 0.3 < seq.valid.mean() < 0.7  # the fan, found without the region's box


def test_pydicoms_resized_copy_of_the_real_clip_is_refused_without_a_pixel_size():
    """The echo clip halved by pydicom (``examples_ybr_color.dcm``), its region not."""
    from pydicom.data import get_testdata_file

    path = get_testdata_file("examples_ybr_color.dcm")
    with pytest.raises(InputError, match=r"84-595 x 31-414.*320 x 240.*--pixel-size"):
        open_sequence(path)
    seq = open_sequence(path, pixel_size=1.02)
    assert seq.shape == (320, 240, 1)
    assert seq.info["duplicate_frames_dropped"] == [11, 28]


def test_missing_frame_times_need_an_explicit_duration(tmp_path):
    frames, _ = fan_frames()
    path = tmp_path / "clip.dcm"
    us_clip(frames, frame_time=None).save_as(path, enforce_file_format=True)
    with pytest.raises(InputError, match=r"no frame times.*--frame-duration"):
        open_sequence(path)
    assert_allclose(open_sequence(path, frame_duration=0.02).times[-1], 0.08)


@pytest.mark.parametrize(
    ("tags", "found"),
    [
        ({"FrameTime": 0.0}, r"FrameTime 0\.0 ms"),
        ({"FrameTime": -33.3}, r"FrameTime -33\.3 ms"),
        ({"FrameTimeVector": [0, 20, 20]}, r"FrameTimeVector of 3 values"),
        ({"FrameTimeVector": [0, 20, -20, 20, 20]}, r"FrameTimeVector of 5 values"),
    ],
)
def test_unusable_frame_times_are_named(tmp_path, tags, found):
    """Frame times that are there but wrong: the message names them (not "no")."""
    frames, _ = fan_frames()
    ds = us_clip(frames, frame_time=None)
    for name, value in tags.items():
        setattr(ds, name, value)
    path = tmp_path / "clip.dcm"
    ds.save_as(path, enforce_file_format=True)
    with pytest.raises(
        InputError,
        match=rf"unusable frame times \({found} for 5 frames: steps must be positive"
        r".*--frame-duration",
    ):
        open_sequence(path)


def test_an_undecodable_native_frame_is_not_told_to_install_jpeg_decoders(tmp_path):
    """Pixel data cut short in an uncompressed file: pydicom's reason, no JPEG hint."""
    frames, _ = fan_frames()
    ds = us_clip(frames)
    ds.PixelData = ds.PixelData[: len(ds.PixelData) // 2]
    path = tmp_path / "clip.dcm"
    ds.save_as(path, enforce_file_format=True)
    with pytest.raises(InputError, match=r"frame 0 cannot be decoded") as err:
        open_sequence(path).frame(0)
    assert "pylibjpeg" not in str(err.value)


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_bad_frame_duration_and_pixel_size(tmp_path, bad):
    frames, _ = fan_frames()
    path = tmp_path / "clip.dcm"
    us_clip(frames, calibrated=False).save_as(path, enforce_file_format=True)
    with pytest.raises(InputError, match="frame duration"):
        open_sequence(path, frame_duration=bad, pixel_size=1.0)
    with pytest.raises(InputError, match="pixel size"):
        open_sequence(path, pixel_size=bad)


def _geometry(n_slices=3, rows=6, cols=5):
    """An oblique stack: orientation, slice positions (LPS) and pixel spacing."""
    a = np.deg2rad(20)
    row_dir = np.array([np.cos(a), np.sin(a), 0.0])
    col_dir = np.array([0.0, 0.0, -1.0])
    normal = np.cross(row_dir, col_dir)
    origin = np.array([-30.0, 12.0, 40.0])
    positions = [origin + 2.5 * k * normal for k in range(n_slices)]
    return np.concatenate([row_dir, col_dir]), positions, (1.2, 0.8)


def _expected_world(orientation, positions, spacing, i, j, k):
    """LPS point of voxel (column i, row j, slice k), converted to RAS."""
    o = np.reshape(orientation, (2, 3))
    p = positions[k] + i * spacing[1] * o[0] + j * spacing[0] * o[1]
    return p * np.array([-1, -1, 1])


def _enhanced_mr(tmp_path, *, when="trigger", n_t=4, frame="patient"):
    """An enhanced MR cine file (3 oblique slices x ``n_t`` phases, stored shuffled).

    ``when``: what says each frame's phase (``"trigger"`` delay in ms,
    ``"datetime"`` of the frame, a temporal ``"index"``, a ``"dynamic"``
    series' index with each slice's own acquisition time, a temporal
    ``"offset"`` in s, or ``"nothing"``). ``frame="volume"``: an Enhanced
    US Volume (3D+time echo) instead, its planes placed in the volume frame
    (``ImagePositionVolume``, ``ImageOrientationVolume``) as the standard's
    IOD gives them without a patient frame; None: the planes not placed.
    Returns the path and the volumes ``(T, Z, rows, cols)``.
    """
    orientation, positions, spacing = _geometry()
    rows, cols = 6, 5
    rng = np.random.default_rng(1)
    volumes = rng.integers(0, 255, (n_t, 3, rows, cols), dtype=np.uint8)
    us = frame != "patient"
    ds = _dataset(ENHANCED_US_VOLUME if us else ENHANCED_MR, rows, cols)
    ds.Modality = "US" if us else "MR"
    ds.SamplesPerPixel = 1
    ds.PhotometricInterpretation = "MONOCHROME2"
    shuffled = [3, 1, 0, 2, *range(4, n_t)][:n_t] if n_t >= 4 else list(range(n_t))
    order = [(t, z) for z in (2, 0, 1) for t in shuffled]
    ds.NumberOfFrames = len(order)
    shared = Dataset()
    measures, plane = Dataset(), Dataset()
    measures.PixelSpacing = list(spacing)
    place = "Volume" if us else "Patient"  # the frame the planes are placed in
    setattr(plane, f"ImageOrientation{place}", [float(v) for v in orientation])
    shared.PixelMeasuresSequence = [measures]
    setattr(shared, f"PlaneOrientation{'Volume' if us else ''}Sequence", [plane])
    ds.SharedFunctionalGroupsSequence = [shared]
    groups = []
    for t, z in order:
        g, pos = Dataset(), Dataset()
        if frame is not None:
            setattr(pos, f"ImagePosition{place}", [float(v) for v in positions[z]])
            setattr(g, f"PlanePosition{'Volume' if us else ''}Sequence", [pos])
        if when == "offset":
            offset = Dataset()
            offset.TemporalPositionTimeOffset = 0.1 * t
            g.TemporalPositionSequence = [offset]
        elif when == "trigger":
            sync = Dataset()
            sync.NominalCardiacTriggerDelayTime = 100.0 * t
            g.CardiacSynchronizationSequence = [sync]
        elif when in ("datetime", "index", "dynamic"):
            content = Dataset()
            if when == "datetime":
                content.FrameReferenceDateTime = f"20261223101500.{25000 * t:06d}"
            else:
                content.TemporalPositionIndex = t + 1
            if when == "dynamic":  # slices taken one after another, 2 s a phase
                content.FrameAcquisitionDateTime = (
                    f"202612231015{10 + 2 * t:02d}.{100000 * z:06d}"
                )
            g.FrameContentSequence = [content]
        groups.append(g)
    ds.PerFrameFunctionalGroupsSequence = groups
    ds.PixelData = np.stack([volumes[t, z] for t, z in order]).tobytes()
    path = tmp_path / ("echo3d.dcm" if us else "cine.dcm")
    ds.save_as(path, enforce_file_format=True)
    return path, volumes


def test_enhanced_mr_frames_grouped_by_position_and_time(tmp_path):
    orientation, positions, spacing = _geometry()
    path, volumes = _enhanced_mr(tmp_path)
    rows, cols, n_t = 6, 5, 4
    seq = open_sequence(path)
    assert seq.shape == (cols, rows, 3)
    assert seq.n_frames == n_t
    assert_allclose(seq.times, [0.0, 0.1, 0.2, 0.3])
    for t in range(n_t):
        assert_array_equal(seq.frame(t), volumes[t].transpose(2, 1, 0))
    for i, j, k in [(0, 0, 0), (4, 5, 2), (2, 3, 1)]:
        world = seq.affine @ [i, j, k, 1]
        assert_allclose(
            world[:3], _expected_world(orientation, positions, spacing, i, j, k)
        )


def test_a_3d_ultrasound_volume_is_read_in_its_volume_frame(tmp_path):
    # before: refused, "lacks PlanePositionSequence > ImagePositionPatient"
    orientation, positions, spacing = _geometry()
    path, volumes = _enhanced_mr(tmp_path, when="offset", frame="volume")
    seq = open_sequence(path)
    assert seq.shape == (5, 6, 3)
    assert seq.n_frames == 4
    assert_allclose(seq.times, [0.0, 0.1, 0.2, 0.3])
    for t in range(4):
        assert_array_equal(seq.frame(t), volumes[t].transpose(2, 1, 0))
    for i, j, k in [(0, 0, 0), (4, 5, 2), (2, 3, 1)]:
        world = seq.affine @ [i, j, k, 1]
        assert_allclose(
            world[:3], _expected_world(orientation, positions, spacing, i, j, k)
        )


def test_a_3d_ultrasound_volume_without_its_planes_or_times_says_what_lacks(
    tmp_path,
):
    path, _ = _enhanced_mr(tmp_path, when="offset", frame=None)
    with pytest.raises(
        InputError,
        match="has no PlanePositionSequence > ImagePositionPatient nor "
        "PlanePositionVolumeSequence > ImagePositionVolume; it cannot be placed",
    ):
        open_sequence(path)
    path, _ = _enhanced_mr(tmp_path, when="nothing", frame="volume")
    with pytest.raises(InputError, match="frame-duration"):
        open_sequence(path)
    assert open_sequence(path, frame_duration=0.05).n_frames == 4


def test_enhanced_mr_phases_from_frame_date_times(tmp_path):
    path, volumes = _enhanced_mr(tmp_path, when="datetime")
    seq = open_sequence(path)
    assert_allclose(seq.times, [0.0, 0.025, 0.05, 0.075], atol=1e-6)
    assert_array_equal(seq.frame(3), volumes[3].transpose(2, 1, 0))


def test_a_dynamic_series_is_grouped_by_index_and_timed_by_its_first_slice(tmp_path):
    """Slices of a phase taken 0.1 s apart: the index groups them, not the time.

    Grouped by date-time, the 12 frames were 12 phases of one slice each.
    """
    path, volumes = _enhanced_mr(tmp_path, when="dynamic")
    seq = open_sequence(path)
    assert seq.shape[2] == 3
    assert_allclose(seq.times, [0.0, 2.0, 4.0, 6.0], atol=1e-6)
    for t in range(4):
        assert_array_equal(seq.frame(t), volumes[t].transpose(2, 1, 0))


@pytest.mark.parametrize("when", ["index", "nothing"])
def test_enhanced_mr_phases_without_times_need_a_frame_duration(tmp_path, when):
    """A temporal index orders the phases but is no time (it was read as seconds).

    Without any temporal attribute the frames at each position are phases in
    the order stored.
    """
    path, volumes = _enhanced_mr(tmp_path, when=when)
    with pytest.raises(InputError, match=r"4 phases but no times.*--frame-duration"):
        open_sequence(path)
    seq = open_sequence(path, frame_duration=0.03)
    assert_allclose(seq.times, [0.0, 0.03, 0.06, 0.09])
    stored = [3, 1, 0, 2]  # the order the builder stores the phases in
    for t in range(4):
        phase = t if when == "index" else stored[t]
        assert_array_equal(seq.frame(t), volumes[phase].transpose(2, 1, 0))


def test_one_phase_of_slices_is_a_volume_not_a_sequence(tmp_path):
    path, _ = _enhanced_mr(tmp_path, when="nothing", n_t=1)
    with pytest.raises(InputError, match="has one phase"):
        open_sequence(path, frame_duration=0.03)


def _cine_folder(tmp_path, *, trigger=True):
    """Single-frame MR files, 2 slices x 3 phases, written in shuffled order.

    Each file's ``InstanceNumber`` follows the phase (``2 z + t + 1``); the
    ``TriggerTime`` (35 ms a phase) is left out unless ``trigger``. Returns
    the volumes ``(T, Z, rows, cols)``.
    """
    orientation, positions, spacing = _geometry(n_slices=2)
    rows, cols = 6, 5
    rng = np.random.default_rng(2)
    volumes = rng.integers(0, 4000, (3, 2, rows, cols), dtype=np.uint16)
    for n, (t, z) in enumerate([(t, z) for t in (2, 0, 1) for z in (1, 0)]):
        ds = _dataset(MR, rows, cols)
        ds.BitsAllocated, ds.BitsStored, ds.HighBit = 16, 16, 15
        ds.Modality = "MR"
        ds.SamplesPerPixel = 1
        ds.PhotometricInterpretation = "MONOCHROME2"
        ds.ImageOrientationPatient = [float(v) for v in orientation]
        ds.ImagePositionPatient = [float(v) for v in positions[z]]
        ds.PixelSpacing = list(spacing)
        if trigger:
            ds.TriggerTime = 35.0 * t
        ds.InstanceNumber = 3 * z + t + 1
        ds.RescaleSlope, ds.RescaleIntercept = 2.0, -10.0
        ds.PixelData = volumes[t, z].tobytes()
        ds.save_as(tmp_path / f"im{n:02d}.dcm", enforce_file_format=True)
    return volumes


def test_cine_folder_one_file_per_slice_and_phase(tmp_path):
    orientation, positions, spacing = _geometry(n_slices=2)
    rows, cols = 6, 5
    volumes = _cine_folder(tmp_path)
    seq = open_sequence(tmp_path)
    assert seq.shape == (cols, rows, 2)
    assert seq.n_frames == 3
    assert_allclose(seq.times, [0.0, 0.035, 0.07])
    for t in range(3):
        assert_allclose(seq.frame(t), 2.0 * volumes[t].transpose(2, 1, 0) - 10.0)
    world = seq.affine @ [4, 5, 1, 1]
    assert_allclose(
        world[:3], _expected_world(orientation, positions, spacing, 4, 5, 1)
    )


def test_cine_folder_without_trigger_times_is_ordered_by_instance(tmp_path):
    """The instance numbers order the phases; their times must be given.

    Each instance number was read as a phase's time in seconds.
    """
    volumes = _cine_folder(tmp_path, trigger=False)
    with pytest.raises(InputError, match=r"3 phases but no times.*--frame-duration"):
        open_sequence(tmp_path)
    seq = open_sequence(tmp_path, frame_duration=0.04)
    assert_allclose(seq.times, [0.0, 0.04, 0.08])
    for t in range(3):
        assert_allclose(seq.frame(t), 2.0 * volumes[t].transpose(2, 1, 0) - 10.0)


def test_a_folder_of_several_series_names_them(tmp_path):
    """A scanner's export: the cine beside a localizer, refused by series.

    Before, the localizer's position read as a slice: "not a full grid".
    """
    _cine_folder(tmp_path)
    ds = _dataset(MR, 6, 5)
    ds.Modality, ds.SamplesPerPixel = "MR", 1
    ds.PhotometricInterpretation = "MONOCHROME2"
    ds.SeriesInstanceUID, ds.SeriesNumber = generate_uid(), 2
    ds.SeriesDescription = "localizer"
    ds.ImageOrientationPatient = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
    ds.ImagePositionPatient = [0.0, 0.0, 0.0]
    ds.PixelSpacing = [1.0, 1.0]
    ds.TriggerTime = 0.0
    ds.PixelData = np.zeros((6, 5), np.uint8).tobytes()
    ds.save_as(tmp_path / "loc.dcm", enforce_file_format=True)
    with pytest.raises(
        InputError,
        match=r"holds 2 DICOM series: 'no description' \(6 files.*'localizer' "
        r"\(1 file, series 2\); give a folder of one series",
    ):
        open_sequence(tmp_path)


def test_a_cine_folder_keeps_its_images_and_leaves_the_other_files(tmp_path):
    """An export as users have it: a DICOMDIR, notes, a polygon, ``.DS_Store``.

    Before, one file that was not DICOM made the folder "not a sequence"
    (the generic message), and a DICOMDIR was refused as an image that
    "cannot be placed in space".
    """
    volumes = _cine_folder(tmp_path)
    (tmp_path / "README.txt").write_text("cine, 2 slices x 3 phases\n")
    (tmp_path / ".DS_Store").write_bytes(b"\x00\x00\x00\x01Bud1")
    (tmp_path / "lv0.json").write_text('{"points": [[1, 1], [4, 1], [4, 4]]}')
    meta = FileMetaDataset()  # a media directory: DICOM, no pixels
    meta.MediaStorageSOPClassUID = "1.2.840.10008.1.3.10"
    meta.MediaStorageSOPInstanceUID = generate_uid()
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    directory = Dataset()
    directory.file_meta = meta
    directory.FileSetID = "EXPORT"
    directory.save_as(tmp_path / "DICOMDIR", enforce_file_format=True)
    seq = open_sequence(tmp_path)
    assert (seq.shape, seq.n_frames) == ((5, 6, 2), 3)
    for t in range(3):
        assert_allclose(seq.frame(t), 2.0 * volumes[t].transpose(2, 1, 0) - 10.0)
    # DICOM files with no image among them, or no DICOM at all: one line each
    for f in tmp_path.glob("im*.dcm"):
        f.unlink()
    with pytest.raises(InputError, match=r"holds 1 DICOM file but no image"):
        open_sequence(tmp_path)
    (tmp_path / "DICOMDIR").unlink()
    with pytest.raises(InputError, match=r"must be a 4D NIfTI.*folder of DICOM"):
        open_sequence(tmp_path)


def test_cine_folder_with_a_missing_frame_is_refused(tmp_path):
    test_cine_folder_one_file_per_slice_and_phase(tmp_path)
    (tmp_path / "im03.dcm").unlink()
    with pytest.raises(InputError, match="not a full grid"):
        open_sequence(tmp_path)


def _read_all(path):
    seq = open_sequence(path)
    return [seq.frame(t) for t in range(seq.n_frames)]


def test_truncated_and_not_dicom_files(tmp_path):
    frames, _ = fan_frames()
    path = tmp_path / "clip.dcm"
    us_clip(frames).save_as(path, enforce_file_format=True)
    data = path.read_bytes()
    (tmp_path / "cut.dcm").write_bytes(data[: len(data) // 2])
    with pytest.raises(InputError, match=r"cut\.dcm"):
        _read_all(tmp_path / "cut.dcm")
    (tmp_path / "text.dcm").write_text("not dicom")
    with pytest.raises(InputError, match=r"text\.dcm"):
        open_sequence(tmp_path / "text.dcm")


_CLIP = None


def _clip_bytes():
    global _CLIP
    if _CLIP is None:
        import io

        buf = io.BytesIO()
        frames, _ = fan_frames(t=3, rows=12, cols=14)
        us_clip(frames).save_as(buf, enforce_file_format=True)
        _CLIP = buf.getvalue()
    return _CLIP


_BASES: dict = {}


def _base_bytes(kind):
    """A small file of each kind the multi-frame reader takes, as bytes."""
    if kind not in _BASES:
        import tempfile
        from pathlib import Path

        with tempfile.TemporaryDirectory() as folder:
            if kind == "clip":
                _BASES[kind] = _clip_bytes()
            elif kind == "3D ultrasound":
                path, _ = _enhanced_mr(Path(folder), when="offset", frame="volume")
                _BASES[kind] = path.read_bytes()
            else:
                _BASES[kind] = _philips_cartesian(Path(folder))[0].read_bytes()
    return _BASES[kind]


@given(data=st.data())
@settings(max_examples=90, suppress_health_check=[HealthCheck.function_scoped_fixture])
def test_damaged_dicom_bytes_never_raise_anything_but_input_error(tmp_path, data):
    kind = data.draw(st.sampled_from(["clip", "3D ultrasound", "Philips 3D"]))
    raw = bytearray(_base_bytes(kind))
    cut = data.draw(st.integers(0, len(raw)))
    flips = data.draw(st.lists(st.integers(0, len(raw) - 1), max_size=8))
    for i in flips:
        raw[i] ^= 0xFF
    path = tmp_path / "fuzz.dcm"
    path.write_bytes(bytes(raw[:cut]))
    try:
        seq = open_sequence(path)
        for t in range(seq.n_frames):
            assert np.all(np.isfinite(seq.frame(t)))
    except InputError:
        pass


def test_the_real_echo_clip_read_straight_from_its_dicom():
    from modalmotion.io.data import echo_clip_path

    pytest.importorskip("data_store")
    seq = open_sequence(echo_clip_path())
    assert seq.shape == (640, 480, 1)
    assert_allclose(seq.spacing[:2], 0.5104970559, rtol=1e-9)
    assert seq.info["frames_in_file"] == 120
    assert seq.info["duplicate_frames_dropped"] == [11, 28, 44, 61, 77, 94, 110]
    assert seq.n_frames == 113
    assert_allclose(np.diff(seq.times).min(), 0.033333, rtol=1e-6)
    frame = seq.frame(0)[:, :, 0]
    valid = seq.valid[:, :, 0]
    # the fan holds the tissue; outside it only black, text and icons
    assert 0.25 < valid.mean() < 0.4
    assert frame[valid].mean() > 4 * frame[~valid].mean()


def _testdata(name):
    from pydicom.data import get_testdata_file

    path = get_testdata_file(name)
    if path is None:  # pragma: no cover - pydicom-data is a test dependency
        pytest.skip(f"{name} is not installed")
    return path


def test_palette_colour_clip_with_a_region_ending_one_past_the_frame():
    """pydicom-data's obstetric clip: PALETTE COLOR, its region's X1 = Columns.

    The region ends at 800 for 800 columns (a writer's off-by-one), which
    was refused as a resized clip; its colours' luminance is the frame (the
    palette indices were read as grey values).
    """
    import pydicom
    from pydicom.pixels import apply_color_lut, pixel_array

    path = _testdata("OBXXXX1A_2frame.dcm")
    seq = open_sequence(path, frame_duration=0.05)
    assert seq.info["calibration"] == "SequenceOfUltrasoundRegions"
    assert_allclose(seq.spacing[:2], 0.2622878766, rtol=1e-9)
    ds = pydicom.dcmread(path)
    colours = apply_color_lut(pixel_array(ds, index=1), ds)
    assert_allclose(seq.frame(1)[:, :, 0].T, luminance(colours))
    with pytest.raises(InputError, match="no frame times"):
        open_sequence(path)


@pytest.mark.parametrize(
    ("name", "message"),
    [
        ("liver.dcm", "is a segmentation"),  # DICOM SEG: labels
        ("rtdose.dcm", "holds one volume: its frames step along GridFrameOffsetVector"),
        ("eCT_Supplemental.dcm", "has one phase"),  # enhanced CT, 2 slices
    ],
)
def test_multi_frame_files_that_are_no_sequence_say_what_they_are(name, message):
    """Each was read as time frames or refused as 'not a full grid'."""
    with pytest.raises(InputError, match=message):
        open_sequence(_testdata(name), frame_duration=0.04)


def test_full_range_ybr_is_read_as_its_luminance_channel():
    """The clip's YBR_FULL_422 JPEG: Y is the BT.601 luminance of its RGB."""
    import pydicom
    from pydicom.pixels import pixel_array

    from modalmotion.io.data import echo_clip_path

    pytest.importorskip("data_store")
    path = echo_clip_path()
    ds = pydicom.dcmread(path)
    assert ds.PhotometricInterpretation == "YBR_FULL_422"
    seq = open_sequence(path)
    ours = seq.frame(5)[:, :, 0].T  # frame 5 is the file's (no duplicate before it)
    rgb = pixel_array(ds, index=5)  # pydicom's conversion to RGB, then BT.601
    difference = np.abs(ours - luminance(rgb))
    # the same up to the RGB trip's rounding to 8 bits (and clipping)
    assert np.median(difference) < 0.5
    assert np.percentile(difference, 99.9) < 2.0


def test_the_shipped_manual_contours_close_at_the_valve_plane():
    """Each runs hinge to hinge round the apex: its closing side is the base.

    What ``contour_from_polygon(..., valve_plane=True)`` takes as the valve
    plane (the tracked start is frame 0's contour): the closing segment lies
    deep, on the far side from the apex (the transducer is at the top of an
    apical view), spans the mitral annulus (25-60 mm), and no other segment
    is half as long.
    """
    from modalmotion.io.data import echo_manual_contours

    contours = echo_manual_contours()["contours"]
    assert {c["frame"] for c in contours} >= {0, 22, 30}
    for c in contours:
        p = np.asarray(c["points_mm"], dtype=float)
        segments = np.roll(p, -1, axis=0) - p
        lengths = np.linalg.norm(segments, axis=1)
        depth = (p + 0.5 * segments)[:, 1]
        assert depth[-1] > p[:, 1].mean() + 10.0, c["frame"]
        assert 25.0 < lengths[-1] < 60.0, (c["frame"], lengths[-1])
        assert lengths[:-1].max() < 0.5 * lengths[-1], c["frame"]
        assert len(c["points_px"]) == len(p)


def _philips_cartesian(tmp_path, *, implicit=False, truncate=0, slices=4):
    """Philips QLAB's Cartesian export: 3 volumes of 4 slices of 6 x 5 bytes.

    The layout SlicerHeart reads: the SOP class ``1.2.840.113543.6.6.1.3.10002``,
    slices and slice step (cm) in ``(3001,1001)`` / ``(3001,1003)``, the
    pixel size in ``PhysicalDeltaX`` / ``Y`` (cm), the volumes the file's
    last bytes. ``implicit``: the private elements without their VRs (read
    as raw bytes).
    """
    from pydicom.uid import ImplicitVRLittleEndian

    rows, cols, n_t = 6, 5, 3
    volumes = np.random.default_rng(3).integers(
        0, 255, (n_t, slices, rows, cols), dtype=np.uint8
    )
    ds = _dataset("1.2.840.113543.6.6.1.3.10002", rows, cols)
    if implicit:
        ds.file_meta.TransferSyntaxUID = ImplicitVRLittleEndian
    ds.Modality = "US"
    ds.SamplesPerPixel = 1
    ds.PhotometricInterpretation = "MONOCHROME2"
    ds.NumberOfFrames = n_t
    ds.FrameTime = 40.0
    ds.PhysicalUnitsXDirection = ds.PhysicalUnitsYDirection = 3
    ds.PhysicalDeltaX, ds.PhysicalDeltaY = 0.08, 0.06  # cm: 0.8 and 0.6 mm
    ds.add_new((0x3001, 0x1001), "UL", slices)
    ds.add_new((0x3001, 0x1003), "FD", 0.1)  # 1 mm
    ds.PixelData = volumes.tobytes()[: volumes.size - truncate]
    path = tmp_path / "qlab.dcm"
    ds.save_as(path, enforce_file_format=True, implicit_vr=implicit or None)
    return path, volumes


@pytest.mark.parametrize(("implicit", "slices"), [(False, 4), (True, 4), (False, 60)])
def test_philips_qlab_cartesian_3d_echo_is_read_as_slicerheart_reads_it(
    tmp_path, implicit, slices
):
    # 60 slices: pixel data over pydicom's deferred size (read where it lies;
    # it once failed as 'DataElement' object has no attribute 'length')
    path, volumes = _philips_cartesian(tmp_path, implicit=implicit, slices=slices)
    seq = open_sequence(path)
    assert seq.shape == (5, 6, slices)
    assert seq.n_frames == 3
    assert_allclose(seq.times, [0.0, 0.04, 0.08])
    assert_allclose(seq.affine, np.diag([0.8, 0.6, 1.0, 1.0]))
    for t in range(3):  # voxel (column, row, slice)
        assert_array_equal(seq.frame(t), volumes[t].transpose(2, 1, 0))


def test_a_damaged_philips_cartesian_export_says_what(tmp_path):
    path, _ = _philips_cartesian(tmp_path, truncate=7)
    with pytest.raises(
        InputError, match="bytes of PixelData; the file is truncated or damaged"
    ):
        open_sequence(path)
    ds = pydicom.dcmread(path)
    ds[(0x3001, 0x1001)].value = 0
    ds.save_as(path)
    with pytest.raises(InputError, match=r"number of slices \(3001,1001\) is 0"):
        open_sequence(path)


def test_3d_ultrasound_in_private_fields_is_refused_by_name(tmp_path):
    # read as they stand: a GE Kretz file's screenshot (one frame), a Philips
    # Affinity volume's slices taken for time frames
    kretz = us_clip(fan_frames(t=1)[0])
    kretz.add_new((0x7FE1, 0x0011), "LO", "KRETZ_US")
    kretz.add_new((0x7FE1, 0x1101), "OB", b"KRETZFILE 1.0   ")
    kretz.save_as(tmp_path / "kretz.dcm", enforce_file_format=True)
    with pytest.raises(InputError, match="GE Kretz 3D ultrasound volume"):
        open_sequence(tmp_path / "kretz.dcm")
    affinity = us_clip(fan_frames(t=8)[0])
    block = affinity.private_block(0x200D, "Philips US Imaging DD 036", create=True)
    block.add_new(0x03, "DS", [0.5, 0.5, 0.5])
    affinity.save_as(tmp_path / "affinity.dcm", enforce_file_format=True)
    with pytest.raises(InputError, match="one Philips 3D ultrasound volume"):
        open_sequence(tmp_path / "affinity.dcm")
