"""Masks from files: label maps and 3D Slicer segmentations (``io.masks``)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from modalmotion.errors import InputError
from modalmotion.io.images import load_volume, save_volume
from modalmotion.io.masks import Segment, load_mask, segments

AFFINE = np.diag([1.0, 1.0, 2.0, 1.0])


def _structures():
    """A CAMUS-like label map: 1 cavity, 2 wall around it, 3 an atrium beside."""
    d = np.zeros((16, 14, 10), dtype=np.uint8)
    d[3:9, 3:11, 2:8] = 2
    d[4:8, 4:10, 3:7] = 1
    d[10:14, 4:10, 3:7] = 3
    return d


def _seg_nrrd(path, layers, names, *, values=None):
    """A 3D Slicer segmentation as Slicer writes it (LPS, its segments named).

    ``layers`` is one ``(X, Y, Z)`` array (segments side by side) or a list
    of them (overlapping segments, the fourth axis first).
    """
    stack = np.stack(layers) if isinstance(layers, list) else layers[None]
    n, shape = stack.shape[0], stack.shape[1:]
    head = ["NRRD0004", "type: unsigned char", "space: left-posterior-superior"]
    if n > 1:
        head += [
            "dimension: 4",
            f"sizes: {n} " + " ".join(map(str, shape)),
            "space directions: none (-1,0,0) (0,-1,0) (0,0,2)",
            "kinds: list domain domain domain",
        ]
    else:
        head += [
            "dimension: 3",
            "sizes: " + " ".join(map(str, shape)),
            "space directions: (-1,0,0) (0,-1,0) (0,0,2)",
            "kinds: domain domain domain",
        ]
    head += ["encoding: raw", "space origin: (0,0,0)"]
    for i, (name, layer) in enumerate(names):
        value = i + 1 if values is None else values[i]
        head += [
            f"Segment{i}_ID:=Segment_{i + 1}",
            f"Segment{i}_Name:={name}",
            f"Segment{i}_LabelValue:={value}",
            f"Segment{i}_Layer:={layer}",
        ]
    with open(path, "wb") as f:
        f.write(("\n".join(head) + "\n\n").encode())
        # NRRD's first axis varies fastest: C order of (Z, Y, X[, layer])
        f.write(np.ascontiguousarray(stack.transpose(3, 2, 1, 0)).tobytes())


def test_a_binary_or_soft_mask_is_read_as_it_is(tmp_path):
    d = (_structures() == 1).astype(np.uint8) * 255
    save_volume(tmp_path / "m.nii.gz", d, AFFINE)
    data, affine = load_mask(tmp_path / "m.nii.gz")
    np.testing.assert_array_equal(data, d)
    np.testing.assert_array_equal(affine, AFFINE)
    soft = np.clip(d / 255.0 * 0.8 + 0.1, 0, 1)
    save_volume(tmp_path / "soft.nii.gz", soft, AFFINE)
    np.testing.assert_allclose(load_mask(tmp_path / "soft.nii.gz")[0], soft)


def test_a_label_map_is_refused_without_a_label_and_read_with_one(tmp_path):
    d = _structures()
    save_volume(tmp_path / "labels.nii.gz", d, AFFINE)
    with pytest.raises(InputError, match=r"label map \(labels 1, 2, 3\).*--label"):
        load_mask(tmp_path / "labels.nii.gz")
    for label in (3, "3", " 3"):
        data, _ = load_mask(tmp_path / "labels.nii.gz", label=label)
        np.testing.assert_array_equal(data, (d == 3).astype(float))
    with pytest.raises(InputError, match=r"label 4 is not in .*labels: 1, 2, 3"):
        load_mask(tmp_path / "labels.nii.gz", label=4)
    with pytest.raises(InputError, match="no segment names"):
        load_mask(tmp_path / "labels.nii.gz", label="LV")
    soft = np.where(d == 1, 0.9, 0.1)
    save_volume(tmp_path / "soft.nii.gz", soft, AFFINE)
    with pytest.raises(InputError, match="not integers"):
        load_mask(tmp_path / "soft.nii.gz", label=1)


def test_a_slicer_segmentation_is_read_by_segment_name(tmp_path):
    d = _structures()
    path = tmp_path / "heart.seg.nrrd"
    names = [("LV blood", 0), ("Myocardium", 0), ("Left atrium", 0)]
    _seg_nrrd(path, d, names)
    assert segments(path) == [Segment(n, i + 1, 0) for i, (n, _) in enumerate(names)]
    with pytest.raises(InputError, match=r"labels 1 'LV blood', 2 'Myocardium'"):
        load_mask(path)
    data, affine = load_mask(path, label="lv BLOOD")
    np.testing.assert_array_equal(data, (d == 1).astype(float))
    # the same world as the array saved through NIfTI (LPS -> RAS)
    ras = np.diag([1.0, 1.0, 2.0, 1.0])
    np.testing.assert_allclose(affine, ras)
    with pytest.raises(InputError, match=r"its segments are 'LV blood', 'Myo"):
        load_mask(path, label="RV")
    assert segments(tmp_path / "none.nrrd") == []


def test_overlapping_segments_are_chosen_from_their_layer(tmp_path):
    d = _structures()
    cavity = (d == 1).astype(np.uint8)
    wall = (d >= 1).astype(np.uint8) * 1  # overlaps the cavity: its own layer
    wall[d == 3] = 0
    path = tmp_path / "layers.seg.nrrd"
    _seg_nrrd(path, [cavity, wall], [("LV", 0), ("Wall", 1)], values=[1, 1])
    with pytest.raises(InputError, match=r"overlap \(2 layers"):
        load_mask(path)
    np.testing.assert_array_equal(load_mask(path, label="wall")[0], wall)
    np.testing.assert_array_equal(load_mask(path, label="LV")[0], cavity)
    with pytest.raises(InputError, match="several layers"):
        load_mask(path, label=1)


def test_a_vector_image_that_is_no_segmentation_is_refused_as_before(tmp_path):
    import SimpleITK as sitk

    img = sitk.GetImageFromArray(np.zeros((4, 5, 6, 3), np.uint8), isVector=True)
    sitk.WriteImage(img, str(tmp_path / "rgb.nrrd"))
    with pytest.raises(InputError, match="3 components per voxel"):
        load_mask(tmp_path / "rgb.nrrd")
    with pytest.raises(InputError, match="3 components per voxel"):
        load_volume(tmp_path / "rgb.nrrd")


@settings(max_examples=25, deadline=None)
@given(
    labels=st.lists(st.integers(1, 300), min_size=2, max_size=5, unique=True),
    seed=st.integers(0, 2**31 - 1),
)
def test_any_label_of_a_map_is_exactly_its_voxels(tmp_path_factory, labels, seed):
    """Property: ``label=v`` is ``data == v`` for each label present; others refused."""
    rng = np.random.default_rng(seed)
    d = rng.choice([0, *labels], size=(6, 5, 4)).astype(np.uint16)
    d[0, : len(labels), 0] = labels  # every label present at least once
    path = tmp_path_factory.mktemp("labels") / "m.nii.gz"
    save_volume(path, d, AFFINE)
    with pytest.raises(InputError, match="label map"):
        load_mask(path)
    for v in labels:
        data, _ = load_mask(path, label=v)
        np.testing.assert_array_equal(data, (d == v).astype(float))
    absent = max(labels) + 1
    with pytest.raises(InputError, match=f"label {absent} is not in"):
        load_mask(path, label=absent)
