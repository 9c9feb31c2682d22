"""MetaImage, NRRD and DICOM through SimpleITK: the same physical points as NIfTI."""

import locale

import numpy as np
import pytest
import SimpleITK as sitk
from numpy.testing import assert_allclose, assert_array_equal

from modalmotion import InputError
from modalmotion.io.images import load_volume, open_sequence, save_volume


def oblique_affine():
    c, s = np.cos(0.3), np.sin(0.3)
    rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    affine = np.eye(4)
    affine[:3, :3] = rotation @ np.diag([0.9, 1.3, 2.5])
    affine[:3, 3] = [-40.0, 12.5, 7.0]
    return affine


def volume(shape=(7, 6, 5), seed=0):
    return np.random.default_rng(seed).integers(0, 1000, shape).astype(np.int16)


@pytest.mark.parametrize("suffix", [".mha", ".nrrd"])
def test_itk_formats_round_trip_and_agree_with_itk_physical_points(tmp_path, suffix):
    data, affine = volume(), oblique_affine()
    save_volume(tmp_path / f"v{suffix}", data, affine)
    back, a = load_volume(tmp_path / f"v{suffix}")
    assert_array_equal(back, data)
    assert_allclose(a, affine, atol=1e-9)
    # independent: ITK's own index -> physical point (LPS), against our RAS affine
    img = sitk.ReadImage(str(tmp_path / f"v{suffix}"))
    for ijk in [(0, 0, 0), (6, 5, 4), (3, 1, 2)]:
        lps = np.array(img.TransformIndexToPhysicalPoint(ijk))
        ras = affine @ [*ijk, 1.0]
        assert_allclose(lps * [-1, -1, 1], ras[:3], atol=1e-9)
        # the voxel value at that index is the same in both readers
        assert back[ijk] == img[ijk]


def test_nifti_and_metaimage_give_the_same_volume(tmp_path):
    data, affine = volume(seed=1), oblique_affine()
    save_volume(tmp_path / "v.nii.gz", data, affine)
    save_volume(tmp_path / "v.mha", data, affine)
    a_data, a_aff = load_volume(tmp_path / "v.nii.gz")
    b_data, b_aff = load_volume(tmp_path / "v.mha")
    assert_array_equal(a_data, b_data)
    assert_allclose(a_aff, b_aff, atol=1e-6)


def write_dicom_series(folder, data, affine):
    """One DICOM file per slice, as in SimpleITK's 'DICOM series from array' example.

    GDCM's writer sets the process's C locale to "C" (Python's preferred
    encoding then ASCII for every later test): restored after.
    """
    kept = locale.setlocale(locale.LC_ALL)
    try:
        _write_dicom_series(folder, data, affine)
    finally:
        locale.setlocale(locale.LC_ALL, kept)


def _write_dicom_series(folder, data, affine):
    folder.mkdir()
    spacing = np.linalg.norm(affine[:3, :3], axis=0)
    img = sitk.GetImageFromArray(np.ascontiguousarray(data.T))
    img.SetSpacing(spacing.tolist())
    flip = np.diag([-1.0, -1.0, 1.0])
    img.SetOrigin((flip @ affine[:3, 3]).tolist())
    direction = flip @ affine[:3, :3] / spacing
    img.SetDirection(direction.reshape(-1).tolist())
    writer = sitk.ImageFileWriter()
    writer.KeepOriginalImageUIDOn()
    d = direction.T.reshape(-1)  # columns of the direction matrix
    orientation = "\\".join(str(v) for v in (*d[0:3], *d[3:6]))
    uid = "1.2.826.0.1.3680043.2.1125.1.20261213"
    for k in range(img.GetDepth()):
        s = img[:, :, k]
        s.SetMetaData("0020|000e", uid + ".1")  # series instance UID
        s.SetMetaData("0020|000d", uid + ".2")  # study instance UID
        s.SetMetaData("0008|0060", "MR")
        s.SetMetaData("0020|0037", orientation)
        position = img.TransformIndexToPhysicalPoint((0, 0, k))
        s.SetMetaData("0020|0032", "\\".join(str(v) for v in position))
        s.SetMetaData("0020|0013", str(k + 1))
        writer.SetFileName(str(folder / f"slice{k:03d}.dcm"))
        writer.Execute(s)


def test_dicom_series_folder(tmp_path):
    data = volume((8, 9, 6), seed=2)
    affine = np.eye(4)
    affine[:3, :3] = np.diag([0.8, 0.8, 2.0])
    affine[:3, 3] = [10.0, -20.0, 30.0]
    write_dicom_series(tmp_path / "series", data, affine)
    back, a = load_volume(tmp_path / "series")
    assert_array_equal(back, data)
    assert_allclose(a, affine, atol=1e-4)


def test_sequence_of_frame_files(tmp_path):
    affine = oblique_affine()
    frames = [volume(seed=t).astype(np.float32) for t in range(3)]
    for t, f in enumerate(frames):
        save_volume(tmp_path / f"t{t}.mha", f, affine)
    for source in (
        tmp_path,
        str(tmp_path / "t*.mha"),
        [tmp_path / "t0.mha", tmp_path / "t1.mha", tmp_path / "t2.mha"],
    ):
        seq = open_sequence(source, frame_duration=0.05)
        assert seq.n_frames == 3
        assert seq.shape == frames[0].shape
        assert seq.frame_duration == 0.05
        assert_allclose(seq.affine, affine, atol=1e-9)
        for t in range(3):
            assert_array_equal(seq.frame(t), frames[t])


def test_frames_numbered_without_padding_keep_their_time_order(tmp_path):
    """``t2`` before ``t10`` in a folder and a glob (text order put 10 after 1)."""
    affine = oblique_affine()
    for t in range(12):
        save_volume(tmp_path / f"t{t}.nii.gz", np.full((4, 3, 2), float(t)), affine)
    for source in (tmp_path, str(tmp_path / "t*.nii.gz")):
        seq = open_sequence(source)
        assert [float(seq.frame(t)[0, 0, 0]) for t in range(12)] == list(range(12))


def test_frames_of_different_sizes_are_refused(tmp_path):
    affine = oblique_affine()
    save_volume(tmp_path / "t0.nrrd", volume((7, 6, 5)), affine)
    save_volume(tmp_path / "t1.nrrd", volume((7, 6, 4)), affine)
    seq = open_sequence(str(tmp_path / "t*.nrrd"))
    with pytest.raises(InputError, match=r"frame 1 .* shape \(7, 6, 4\)"):
        seq.frame(1)


@pytest.mark.parametrize(
    ("name", "content", "message"),
    [
        ("bad.mha", b"not an image", r"is not a readable image"),
        ("bad.xyz", b"whatever", r"unknown extension"),
    ],
)
def test_bad_itk_files(tmp_path, name, content, message):
    (tmp_path / name).write_bytes(content)
    with pytest.raises(InputError, match=message):
        load_volume(tmp_path / name)


def test_folder_without_a_series(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(InputError, match=r"holds no DICOM series"):
        load_volume(tmp_path / "empty")
    with pytest.raises(InputError, match=r"matches no image files"):
        open_sequence(str(tmp_path / "none*.mha"))


def test_2d_images_are_one_slice(tmp_path):
    img = sitk.GetImageFromArray(np.arange(20, dtype=np.float32).reshape(4, 5))
    img.SetSpacing((0.7, 0.9))
    img.SetOrigin((3.0, -2.0))
    sitk.WriteImage(img, str(tmp_path / "a.mha"))
    data, affine = load_volume(tmp_path / "a.mha")
    assert data.shape == (5, 4, 1)
    assert data[2, 1, 0] == 7.0  # ITK (y=1, x=2) is our (x=2, y=1)
    assert_allclose(np.diag(affine)[:3], [-0.7, -0.9, 1.0])  # LPS -> RAS flips x, y
    for t in range(3):
        sitk.WriteImage(img * (t + 1), str(tmp_path / f"f{t}.mha"))
    seq = open_sequence(str(tmp_path / "f*.mha"))
    assert seq.shape == (5, 4, 1)
    assert seq.frame(2)[2, 1, 0] == 21.0
