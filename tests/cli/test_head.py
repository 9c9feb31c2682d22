"""``modalmotion head``: the whole skin of real and transformed heads, and no-heads."""

import json

import nibabel as nib
import numpy as np
import pytest
import scipy.ndimage as ndi
from clitools import run
from scipy.spatial import cKDTree
from skimage.measure import marching_cubes

from modalmotion.errors import InputError
from modalmotion.imaging.head import (
    face_landmarks,
    landmark_notes,
    skin_mask,
    skin_surface,
)
from modalmotion.io.data import load_mr_head, mr_head_path

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def head():
    volume, affine = load_mr_head()
    points, faces = skin_surface(volume, affine)
    return volume, affine, points, faces


def _roughness(points, faces):
    """Mean angle (degrees) between the normals of triangles sharing an edge."""
    tri = points[faces]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    e = np.sort(
        np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1
    )
    owner = np.tile(np.arange(len(faces)), 3)
    order = np.lexsort((e[:, 1], e[:, 0]))
    e, owner = e[order], owner[order]
    same = (e[1:] == e[:-1]).all(axis=1)
    a, b = owner[:-1][same], owner[1:][same]
    return float(
        np.degrees(np.arccos(np.clip((n[a] * n[b]).sum(axis=1), -1, 1))).mean()
    )


def test_the_whole_skin_is_kept_smooth_and_on_the_volumes_own_isosurface(head):
    volume, affine, points, faces = head
    assert len(points) > 300_000  # every vertex of the native 1 mm resolution
    extent = np.ptp(points, axis=0)
    assert np.all(extent > 140)  # the whole head: back, ears, chin included
    # closed: every edge shared by exactly two triangles
    e = np.sort(
        np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1
    )
    _, counts = np.unique(e[:, 0] * len(points) + e[:, 1], return_counts=True)
    assert np.mean(counts == 2) > 0.999
    # against the isosurface of the binary mask (voxel terraces) and of the
    # raw volume at the same level, in the face's crop
    mask = skin_mask(volume, affine)
    v, f, _, _ = marching_cubes(np.pad(mask, 1).astype(np.float32), 0.5)
    binary = (v - 1) @ affine[:3, :3].T + affine[:3, 3]
    face = points[:, 1] > np.percentile(points[:, 1], 80)
    keep = np.all(face[faces], axis=1)
    binary_face = binary[:, 1] > np.percentile(points[:, 1], 80)
    keep_b = np.all(binary_face[f], axis=1)
    ours, theirs = _roughness(points, faces[keep]), _roughness(binary, f[keep_b])
    assert ours < 0.5 * theirs  # no terraces
    # and it stays on the skin: within a voxel of the mask's boundary
    d, _ = cKDTree(binary).query(points[face])
    assert np.median(d) < 1.0


def test_landmarks_follow_a_resampled_cropped_rotated_head(head, tmp_path, capsys):
    volume, affine, points, _ = head
    marks = face_landmarks(points)
    # another head: 1.5 mm voxels, cropped, turned 12 degrees about the vertical
    angle = np.deg2rad(12.0)
    rot = np.array(
        [
            [np.cos(angle), -np.sin(angle), 0],
            [np.sin(angle), np.cos(angle), 0],
            [0, 0, 1],
        ]
    )
    shape = (110, 150, 150)
    new_affine = np.eye(4)
    new_affine[:3, :3] = np.diag([1.5, 1.5, 1.5])
    centre = points.mean(axis=0)
    new_affine[:3, 3] = centre - 0.5 * 1.5 * (np.array(shape) - 1)
    # world of the new grid -> rotated back -> old voxels
    to_old = np.linalg.solve(affine, np.eye(4))
    back = np.eye(4)
    back[:3, :3] = rot.T
    back[:3, 3] = centre - rot.T @ centre
    m = to_old @ back @ new_affine
    resampled = ndi.affine_transform(
        volume, m[:3, :3], m[:3, 3], output_shape=shape, order=1
    )
    path = tmp_path / "other_head.nii.gz"
    nib.save(nib.Nifti1Image(resampled.astype(np.float32), new_affine), path)
    out = tmp_path / "out"
    code, said, err = run(
        capsys, "head", str(path), "--out", str(out), "--frames", "4",
        "--size", "128x128", "--modes", "12", "--pushes", "nose,chin", "--no-scene",
    )  # fmt: skip
    assert code == 0, err
    assert "note:" not in said  # a turned, cropped head keeps its face
    figures = json.loads((out / "head.json").read_text())
    assert figures["notes"] == []
    assert 0.25 < figures["vertices"] / len(points) < 0.6  # coarser voxels
    for name in ("nose", "chin"):
        want = rot @ (points[marks[name]] - centre) + centre
        got = np.array(figures["pushes"][name]["position_mm"])
        assert np.linalg.norm(got - want) < 12.0, name
    for name in (
        "head.ply",
        "head_nose.glb",
        "head_nose.gif",
        "head_nose.mp4",
        "head_chin.glb",
        "head_cycle.glb",
    ):
        assert (out / name).stat().st_size > 0


def test_a_head_without_its_face_or_its_chin_gets_a_note_not_a_nose(head):
    """landmark_notes: the whole head none; defaced or cut above the chin, named."""
    _, _, points, _ = head
    marks = face_landmarks(points)
    assert landmark_notes(points, marks) == []
    _, ny, nz = points[marks["nose"]]
    # defaced as pydeface does: the skin in front of the face cut away
    face = (points[:, 1] > ny - 40) & (points[:, 2] < nz + 30)
    defaced = points[~face]
    notes = landmark_notes(defaced, face_landmarks(defaced))
    assert len(notes) >= 1
    assert notes[0].startswith("no nose found")
    # the volume ending below the nose: the nose kept, the chin gone
    upper = points[points[:, 2] > nz - 40]
    upper_marks = face_landmarks(upper)
    assert np.linalg.norm(upper[upper_marks["nose"]] - points[marks["nose"]]) < 1.0
    notes = landmark_notes(upper, upper_marks)
    assert len(notes) == 1
    assert notes[0].startswith("no chin found")


@pytest.mark.parametrize(("fill", "expected"), [(0.0, "constant"), (1.0, "constant")])
def test_a_volume_without_a_head_is_one_line(tmp_path, capsys, fill, expected):
    path = tmp_path / "empty.nii.gz"
    nib.save(nib.Nifti1Image(np.full((40, 40, 40), fill, np.float32), np.eye(4)), path)
    code, _, err = run(capsys, "head", str(path), "--out", str(tmp_path / "o"))
    assert code == 2
    assert expected in err
    assert err.count("\n") == 1
    assert not (tmp_path / "o").exists()


def test_a_volume_that_is_all_head_is_refused(tmp_path, capsys):
    rng = np.random.default_rng(0)
    vol = 100.0 + rng.normal(size=(40, 40, 40)).astype(np.float32)
    vol[:2] = 0.0  # a sliver of background
    path = tmp_path / "full.nii.gz"
    nib.save(nib.Nifti1Image(vol, np.eye(4)), path)
    code, _, err = run(capsys, "head", str(path), "--out", str(tmp_path / "o"))
    assert code == 2
    assert "all foreground" in err


def test_a_bright_background_is_refused_not_taken_for_the_skin(tmp_path, capsys):
    """The MR head inverted: its 'skin' was the volume's box (693,964 vertices)."""
    img = nib.load(mr_head_path())
    vol = np.asarray(img.dataobj, dtype=np.float32)[::2, ::2, ::2]
    affine = img.affine.copy()
    affine[:3, :3] *= 2
    path = tmp_path / "inverted.nii.gz"
    nib.save(nib.Nifti1Image(vol.max() - vol, affine), path)
    code, _, err = run(capsys, "head", str(path), "--out", str(tmp_path / "o"))
    assert code == 2
    assert err.count("\n") == 1
    assert "the background is brighter than the head" in err
    assert not (tmp_path / "o").exists()


def test_a_head_that_would_not_fit_in_memory_is_refused_before_the_work(
    tmp_path, capsys, monkeypatch
):
    import modalmotion.core._validate as validate
    from modalmotion.imaging import head as skin

    # 200 MiB free: the 176 x 256 x 256 head loads (92 MB as float64), its
    # skin would take 32 bytes a voxel (368 MB, 332 measured)
    monkeypatch.setattr(validate, "available_memory", lambda: 200 * 2**20)
    monkeypatch.setattr(
        skin.ndi, "gaussian_filter", lambda *a, **k: pytest.fail("smoothed first")
    )
    code, _, err = run(
        capsys, "head", str(mr_head_path()), "--out", str(tmp_path / "o")
    )
    assert code == 2
    assert err.count("\n") == 1
    assert "the skin surface of a 176x256x256 volume would need" in err
    assert "crop or resample the volume" in err
    assert not (tmp_path / "o").exists()
    with pytest.raises(InputError, match="the head mask of a 176x256x256 volume"):
        skin.skin_mask(np.zeros((176, 256, 256), np.float32), np.eye(4))


def test_pydeface_head_through_the_command(tmp_path, capsys):
    out = tmp_path / "h"
    code, _, err = run(
        capsys, "head", str(mr_head_path()), "--out", str(out), "--frames", "4",
        "--size", "128x128", "--modes", "12", "--pushes", "nose",
    )  # fmt: skip
    assert code == 0, err
    figures = json.loads((out / "head.json").read_text())
    assert figures["vertices"] > 300_000
    assert figures["scene"] is True
    assert (out / "head.html").stat().st_size > 0
