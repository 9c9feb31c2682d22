"""Sequences in one file: 4D MetaImage / NRRD, Slicer sequences, z as time."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose, assert_array_equal

from modalmotion.errors import InputError
from modalmotion.io.images import open_sequence, save_volume
from modalmotion.io.stacks import stack_frames

RNG = np.random.default_rng(0)
FRAMES = RNG.random((5, 6, 7, 8)).astype(np.float32)  # (T, Z, Y, X), as ITK holds it


def _per_frame(tmp_path, frames, spacing, origin):
    """The same frames written one file each: the reader every test compares to."""
    import SimpleITK as sitk

    paths = []
    for t, f in enumerate(frames):
        img = sitk.GetImageFromArray(f)
        img.SetSpacing(spacing)
        img.SetOrigin(origin)
        paths.append(tmp_path / f"f{t}.mha")
        sitk.WriteImage(img, str(paths[-1]))
    return open_sequence([str(p) for p in paths])


def _check_same(seq, reference):
    assert seq.n_frames == reference.n_frames
    assert seq.shape == reference.shape
    assert_allclose(seq.affine, reference.affine, atol=1e-12)
    for t in range(seq.n_frames):
        assert_array_equal(seq.frame(t), reference.frame(t))


def test_a_4d_metaimage_is_a_sequence_of_its_volumes(tmp_path):
    import SimpleITK as sitk

    img = sitk.GetImageFromArray(FRAMES, isVector=False)
    img.SetSpacing((1.0, 2.0, 3.0, 0.04))
    img.SetOrigin((10.0, 20.0, 30.0, 0.0))
    sitk.WriteImage(img, str(tmp_path / "four.mha"))
    assert stack_frames(tmp_path / "four.mha") == 5
    seq = open_sequence(tmp_path / "four.mha")
    _check_same(seq, _per_frame(tmp_path, FRAMES, (1.0, 2.0, 3.0), (10.0, 20.0, 30.0)))
    assert seq.frame_duration == 1.0  # MetaImage has no time unit
    assert open_sequence(tmp_path / "four.mha", frame_duration=0.04).frame_duration == (
        0.04
    )
    from modalmotion.io.images import load_volume  # as a mask, a volume: refused

    with pytest.raises(InputError, match=r"4 dimensions .* a volume must be 3D"):
        load_volume(tmp_path / "four.mha")


def _seq_nrrd(path, frames, times, unit="s"):
    """A 3D Slicer sequence as the Sequences module writes it (list axis first)."""
    head = [
        "NRRD0004",
        "type: float",
        "dimension: 4",
        "space: left-posterior-superior",
        f"sizes: {frames.shape[0]} {frames.shape[3]} {frames.shape[2]} "
        f"{frames.shape[1]}",
        "space directions: none (1,0,0) (0,2,0) (0,0,3)",
        "kinds: list domain domain domain",
        "encoding: raw",
        "endian: little",
        "space origin: (10,20,30)",
        "axis 0 index type:=numeric",
        "axis 0 index values:=" + " ".join(f"{v:g}" for v in times),
        "axis 0 quantity:=time",
        f"axis 0 unit:={unit}",
    ]
    with open(path, "wb") as f:
        f.write(("\n".join(head) + "\n\n").encode())
        f.write(
            np.ascontiguousarray(np.moveaxis(frames, 0, -1)).astype("<f4").tobytes()
        )


def test_a_slicer_sequence_is_read_with_its_frame_times(tmp_path):
    times_ms = [0.0, 33.0, 66.0, 100.0, 133.0]
    _seq_nrrd(tmp_path / "echo.seq.nrrd", FRAMES, times_ms, unit="ms")
    seq = open_sequence(tmp_path / "echo.seq.nrrd")
    _check_same(seq, _per_frame(tmp_path, FRAMES, (1.0, 2.0, 3.0), (10.0, 20.0, 30.0)))
    assert_allclose(seq.times, np.array(times_ms) / 1000)
    assert seq.frame_duration == pytest.approx(0.033)  # the median step
    _seq_nrrd(tmp_path / "bad.seq.nrrd", FRAMES, [0, 1, 1, 2, 3])
    with pytest.raises(InputError, match="do not increase"):
        open_sequence(tmp_path / "bad.seq.nrrd")


def test_a_colour_nrrd_is_not_taken_for_frames(tmp_path):
    import SimpleITK as sitk

    rgb = sitk.GetImageFromArray(np.zeros((4, 5, 6, 3), np.uint8), isVector=True)
    sitk.WriteImage(rgb, str(tmp_path / "rgb.nrrd"))
    assert stack_frames(tmp_path / "rgb.nrrd") is None
    with pytest.raises(InputError, match="Slicer sequence"):
        open_sequence(tmp_path / "rgb.nrrd")


@pytest.mark.parametrize("name", ["clip.nii.gz", "clip.mha"])
def test_z_as_time_reads_a_clip_saved_as_a_volume(tmp_path, name):
    clip = RNG.random((9, 7, 6))  # (X, Y, T)
    affine = np.array(
        [[0.3, 0, 0, 5.0], [0, 0.3, 0, -2.0], [0, 0, 1.0, 0.0], [0, 0, 0, 1]]
    )
    save_volume(tmp_path / name, clip, affine)
    seq = open_sequence(tmp_path / name, time_axis="z", frame_duration=0.02)
    assert (seq.shape, seq.n_frames, seq.frame_duration) == ((9, 7, 1), 6, 0.02)
    assert_allclose(seq.affine, affine, atol=1e-6)
    for t in range(6):
        assert_allclose(seq.frame(t), clip[:, :, t : t + 1], atol=1e-6)
    save_volume(tmp_path / "one.nii.gz", clip[:, :, :1], affine)
    with pytest.raises(InputError, match="1 slice"):
        open_sequence(tmp_path / "one.nii.gz", time_axis="z")
    with pytest.raises(InputError, match="names several"):
        open_sequence([str(tmp_path / name)] * 2, time_axis="z")


def test_track_follows_a_clip_saved_as_a_volume_as_the_same_clip(capsys, tmp_path):
    """The echo phantom as ``(X, Y, 1, T)`` NIfTI and as an ``(X, Y, T)`` MetaImage.

    Read with ``--time-axis z``, the volume is the same clip: the same nodes.
    """
    from modalmotion.cli.main import main
    from modalmotion.io.images import load_volume

    clip = tmp_path / "echo.nii.gz"
    assert (
        main(
            [
                "phantom",
                "echo",
                "--out",
                str(clip),
                "--frames",
                "8",
                "--beats",
                "1",
                "--pixel",
                "1.0",
            ]
        )
        == 0
    )
    seq = open_sequence(clip)
    frames = np.concatenate([seq.frame(t) for t in range(seq.n_frames)], axis=2)
    save_volume(tmp_path / "echo_xyt.mha", frames, seq.affine)
    start = str(tmp_path / "echo_start.json")
    nodes = {}
    for name, source in (
        ("nifti", [str(clip)]),
        (
            "volume",
            [
                str(tmp_path / "echo_xyt.mha"),
                "--time-axis",
                "z",
                "--frame-duration",
                str(seq.frame_duration),
            ],
        ),
    ):
        out = tmp_path / name
        assert (
            main(["track", *source, "--contour", start, "--quiet", "--out", str(out)])
            == 0
        )
        with np.load(out / "track.npz") as f:
            nodes[name] = f["nodes"]
    assert_allclose(nodes["volume"], nodes["nifti"], atol=1e-9)
    assert load_volume(tmp_path / "echo_xyt.mha")[0].shape[2] == seq.n_frames
    capsys.readouterr()
    assert (
        main(
            [
                "track",
                str(tmp_path / "echo_xyt.mha"),
                "--contour",
                start,
                "--out",
                str(tmp_path / "no"),
            ]
        )
        == 2
    )
    assert "--time-axis z" in capsys.readouterr().err


def test_track_follows_a_4d_metaimage_as_the_same_nifti_sequence(tmp_path):
    """The heart phantom as a 4D NIfTI and as a 4D MetaImage: the same nodes."""
    import SimpleITK as sitk

    from modalmotion.cli.main import main

    seq_path = tmp_path / "seq.nii.gz"
    assert (
        main(
            [
                "phantom",
                "heart",
                "--out",
                str(seq_path),
                "--frames",
                "3",
                "--size",
                "32",
            ]
        )
        == 0
    )
    seq = open_sequence(seq_path)
    frames = np.stack([seq.frame(t) for t in range(seq.n_frames)])  # (T, X, Y, Z)
    img = sitk.GetImageFromArray(frames.transpose(0, 3, 2, 1), isVector=False)
    lps = np.diag([-1.0, -1.0, 1.0]) @ seq.affine[:3, :3]
    spacing = np.linalg.norm(lps, axis=0)
    direction = np.eye(4)
    direction[:3, :3] = lps / spacing
    img.SetSpacing((*spacing, 1.0))
    img.SetOrigin((*(np.diag([-1.0, -1.0, 1.0]) @ seq.affine[:3, 3]), 0.0))
    img.SetDirection(direction.ravel().tolist())
    sitk.WriteImage(img, str(tmp_path / "seq.mha"))
    nodes = {}
    for name in ("seq.nii.gz", "seq.mha"):
        out = tmp_path / f"out_{name}"
        args = [
            "track",
            str(tmp_path / name),
            "--mask",
            str(tmp_path / "seq_mask0.nii.gz"),
            "--grid",
            "8x16",
            "--modes",
            "20",
            "--quiet",
            "--out",
            str(out),
        ]
        assert main(args) == 0
        with np.load(out / "track.npz") as f:
            nodes[name] = f["nodes"]
    assert_allclose(nodes["seq.mha"], nodes["seq.nii.gz"], atol=1e-9)


@settings(max_examples=15, deadline=None)
@given(
    seed=st.integers(0, 2**31 - 1),
    frames=st.integers(2, 4),
    spacing=st.tuples(*[st.floats(0.2, 3.0)] * 3),
)
def test_a_4d_file_is_its_frames_as_files_in_any_orientation(
    tmp_path_factory, seed, frames, spacing
):
    """Property: an oblique 4D MetaImage reads as its frames saved one file each."""
    import SimpleITK as sitk

    rng = np.random.default_rng(seed)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    origin = tuple(float(v) for v in rng.uniform(-50, 50, 3))
    data = rng.random((frames, 3, 4, 5)).astype(np.float32)
    folder = tmp_path_factory.mktemp("oblique")
    img = sitk.GetImageFromArray(data, isVector=False)
    img.SetSpacing((*spacing, 1.0))
    img.SetOrigin((*origin, 0.0))
    direction = np.eye(4)
    direction[:3, :3] = q
    img.SetDirection(direction.ravel().tolist())
    sitk.WriteImage(img, str(folder / "four.mha"))
    paths = []
    for t in range(frames):
        f = sitk.GetImageFromArray(data[t])
        f.SetSpacing(spacing)
        f.SetOrigin(origin)
        f.SetDirection(q.ravel().tolist())
        paths.append(str(folder / f"f{t}.mha"))
        sitk.WriteImage(f, paths[-1])
    _check_same(open_sequence(folder / "four.mha"), open_sequence(paths))


def test_a_damaged_or_vector_4d_file_is_refused_in_one_line(tmp_path):
    import SimpleITK as sitk

    img = sitk.GetImageFromArray(FRAMES, isVector=False)
    sitk.WriteImage(img, str(tmp_path / "four.nrrd"))
    data = (tmp_path / "four.nrrd").read_bytes()
    (tmp_path / "cut.nrrd").write_bytes(data[: len(data) - 400])  # truncated
    assert stack_frames(tmp_path / "cut.nrrd") == 5  # its header is whole
    with pytest.raises(InputError, match="not a readable image"):
        open_sequence(tmp_path / "cut.nrrd")
    vectors = sitk.GetImageFromArray(
        np.zeros((5, 6, 7, 8, 3), np.float32), isVector=True
    )  # 4D, three components a voxel
    sitk.WriteImage(vectors, str(tmp_path / "vec.mha"))
    if stack_frames(tmp_path / "vec.mha") is not None:
        with pytest.raises(InputError, match="components per voxel"):
            open_sequence(tmp_path / "vec.mha")
