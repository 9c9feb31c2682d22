import gzip

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from modalmotion import InputError
from modalmotion.io.images import load_volume, open_sequence, save_sequence, save_volume


def test_sequence_round_trip_frame_by_frame(tmp_path):
    rng = np.random.default_rng(0)
    images = rng.random((5, 6, 7, 4)).astype(np.float32)
    affine = np.diag([1.5, 1.5, 3.0, 1.0])
    affine[:3, 3] = [-10.0, 5.0, 2.0]
    path = save_sequence(tmp_path / "s.nii.gz", images, affine, frame_duration=0.04)
    seq = open_sequence(path)
    assert seq.shape == (5, 6, 7)
    assert seq.n_frames == 4
    assert seq.frame_duration == pytest.approx(0.04)
    assert_allclose(seq.affine, affine)
    assert_allclose(seq.spacing, [1.5, 1.5, 3.0])
    for t in range(4):
        assert_allclose(seq.frame(t), images[..., t], rtol=1e-7)
    assert not list(tmp_path.glob(".*"))


def test_volume_round_trip_keeps_dtype(tmp_path):
    mask = np.zeros((4, 5, 6), dtype=np.uint8)
    mask[1:3, 2:4, 3:5] = 1
    save_volume(tmp_path / "m.nii.gz", mask, np.eye(4))
    data, affine = load_volume(tmp_path / "m.nii.gz")
    assert_array_equal(data, mask)
    assert_allclose(affine, np.eye(4))


def test_bad_images(tmp_path):
    save_volume(tmp_path / "v.nii", np.zeros((3, 3, 3)), np.eye(4))
    with pytest.raises(InputError, match=r"a 3D\+time sequence must be 4D"):
        open_sequence(tmp_path / "v.nii")
    # a 2D+time clip saved without its slice axis: the option that reads it
    save_volume(tmp_path / "xyt.nii", np.zeros((6, 5, 12)), np.eye(4))
    with pytest.raises(InputError, match=r"2D\+time clip .* give --time-axis z"):
        open_sequence(tmp_path / "xyt.nii")
    save_sequence(
        tmp_path / "s.nii", np.zeros((3, 3, 3, 2)), np.eye(4), frame_duration=1.0
    )
    with pytest.raises(InputError, match="a volume must be 3D"):
        load_volume(tmp_path / "s.nii")
    (tmp_path / "junk.nii.gz").write_bytes(gzip.compress(b"not an image"))
    with pytest.raises(InputError, match="is not a readable NIfTI image"):
        open_sequence(tmp_path / "junk.nii.gz")
    with pytest.raises(InputError, match="does not exist"):
        load_volume(tmp_path / "missing.nii.gz")
    with pytest.raises(InputError, match=r"must end in \.nii or \.nii\.gz"):
        save_volume(tmp_path / "v.png", np.zeros((3, 3, 3)), np.eye(4))
    import nibabel as nib

    complex_voxels = np.zeros((3, 3, 3, 2), dtype=np.complex64)
    nib.save(nib.Nifti1Image(complex_voxels, np.eye(4)), tmp_path / "c4.nii")
    nib.save(nib.Nifti1Image(complex_voxels[..., 0], np.eye(4)), tmp_path / "c3.nii")
    with pytest.raises(InputError, match=r"complex voxels \(complex64\); give a real"):
        open_sequence(tmp_path / "c4.nii")  # was read as its real part, silently
    with pytest.raises(InputError, match=r"complex voxels"):
        load_volume(tmp_path / "c3.nii")
    nan = np.zeros((3, 3, 3, 2), dtype=np.float32)
    nan[1, 1, 1, 1] = np.nan
    save_sequence(tmp_path / "n.nii", nan, np.eye(4), frame_duration=1.0)
    seq = open_sequence(tmp_path / "n.nii")
    seq.frame(0)
    with pytest.raises(InputError, match="frame 1 has NaN"):
        seq.frame(1)


@pytest.mark.parametrize("reader", ["volume", "sequence", "metaimage"])
def test_a_singular_affine_is_refused_by_name(tmp_path, reader):
    """A header whose axes span no volume (a zero spacing) stops at the reader.

    It was read, and failed later as a LinAlgError (a mask resampled onto
    the sequence: a traceback) or as a mask that "lies beside" the image.
    """
    import nibabel as nib

    flat = np.diag([1.0, 0.0, 1.0, 1.0])
    if reader == "metaimage":  # ITK refuses a zero spacing itself
        (tmp_path / "v.raw").write_bytes(bytes(60))
        path = tmp_path / "v.mhd"
        path.write_text(
            "ObjectType = Image\nNDims = 3\nDimSize = 3 4 5\n"
            "ElementSpacing = 1 0 1\nElementType = MET_UCHAR\n"
            "ElementDataFile = v.raw\n"
        )
        with pytest.raises(InputError, match=r"'.*v\.mhd' is not a readable image"):
            load_volume(path)
        return
    else:
        shape = (3, 4, 5) if reader == "volume" else (3, 4, 5, 2)
        img = nib.Nifti1Image(np.zeros(shape, dtype=np.float32), np.eye(4))
        img.set_sform(flat, code=1)
        img.set_qform(None)
        path = tmp_path / "v.nii"
        nib.save(img, path)
    read = open_sequence if reader == "sequence" else load_volume
    with pytest.raises(InputError, match=r"'.*v\.\w+' has a singular voxel-to-world"):
        read(path)
    # a thin but proper grid is read
    thin = nib.Nifti1Image(
        np.zeros((3, 4, 5), dtype=np.float32), np.diag([1.0, 1e-3, 5.0, 1.0])
    )
    nib.save(thin, tmp_path / "thin.nii")
    assert load_volume(tmp_path / "thin.nii")[1][1, 1] == pytest.approx(1e-3)


@pytest.mark.parametrize("reader", ["volume", "sequence"])
def test_a_header_larger_than_memory_is_refused_before_reading(tmp_path, reader):
    """A header that claims 64 TB a frame and holds a kilobyte.

    A sequence's first frame was read into memory: a MemoryError traceback
    from ``track``; now both readers say so before any voxel is read.
    """
    import nibabel as nib

    shape = (20000, 20000, 20000) + ((2,) if reader == "sequence" else ())
    header = nib.Nifti1Header()
    header.set_data_shape(shape)
    header.set_data_dtype(np.uint8)
    header.set_sform(np.eye(4), code=1)
    path = tmp_path / "big.nii"
    path.write_bytes(header.binaryblock + bytes(4) + bytes(1000))
    read = open_sequence if reader == "sequence" else load_volume
    with pytest.raises(InputError, match=r"'.*big\.nii'.*would need .* more than"):
        read(path)


def test_truncated_sequence(tmp_path):
    save_sequence(
        tmp_path / "s.nii", np.ones((8, 8, 8, 4)), np.eye(4), frame_duration=1.0
    )
    raw = (tmp_path / "s.nii").read_bytes()
    (tmp_path / "t.nii").write_bytes(raw[: len(raw) // 2])
    seq = open_sequence(tmp_path / "t.nii")
    seq.frame(0)
    with pytest.raises(InputError, match="truncated"):
        seq.frame(3)


@pytest.mark.parametrize(
    ("space", "time", "mm", "seconds"),
    [("mm", "sec", 1.0, 1.0), ("unknown", "unknown", 1.0, 1.0),
     ("meter", "msec", 1000.0, 1e-3), ("micron", "usec", 1e-3, 1e-6)],
)  # fmt: skip
def test_nifti_units_are_read_as_mm_and_seconds(tmp_path, space, time, mm, seconds):
    """``xyzt_units``: a clip saved in metres and milliseconds is the same clip."""
    import nibabel as nib

    affine = np.diag([0.9, 1.1, 2.0, 1.0])
    affine[:3, 3] = [10.0, -20.0, 5.0]
    data = np.random.default_rng(0).random((5, 4, 3, 6)).astype(np.float32)
    units = affine.copy()
    units[:3] /= mm  # the same geometry in the header's units
    img = nib.Nifti1Image(data, units)
    img.header.set_xyzt_units(space, time)
    img.header["pixdim"][4] = 0.04 / seconds  # 40 ms a frame
    nib.save(img, tmp_path / "c.nii.gz")
    seq = open_sequence(tmp_path / "c.nii.gz")
    np.testing.assert_allclose(seq.affine, affine, rtol=1e-6, atol=1e-6)
    assert seq.frame_duration == pytest.approx(0.04)
    frame = nib.Nifti1Image(data[..., 0], units)
    frame.header.set_xyzt_units(space, time)
    nib.save(frame, tmp_path / "f.nii.gz")
    np.testing.assert_allclose(load_volume(tmp_path / "f.nii.gz")[1], affine, atol=1e-6)
