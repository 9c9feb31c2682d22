import contextlib
import io
import json
import shutil
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from modalmotion.cli.main import main
from modalmotion.errors import InputError
from modalmotion.imaging.pipeline import TrackingSettings
from modalmotion.io.images import save_volume


@pytest.fixture(scope="module")
def phantom(tmp_path_factory):
    folder = tmp_path_factory.mktemp("phantom")
    seq = folder / "seq.nii.gz"
    assert (
        main(["phantom", "heart", "--out", str(seq), "--frames", "4", "--size", "40"])
        == 0
    )
    return folder


def _track_args(phantom, out, *extra):
    """``track`` of the module's phantom on a 12x24 surface, 30 modes."""
    return [
        *("track", str(phantom / "seq.nii.gz")),
        *("--mask", str(phantom / "seq_mask0.nii.gz")),
        *("--grid", "12x24", "--modes", "30", *extra, "--out", str(out)),
    ]


@pytest.fixture(scope="module")
def tracked(phantom, tmp_path_factory):
    """A 12x24 surface tracked through the phantom: (exit code, stdout, folder)."""
    out = tmp_path_factory.mktemp("tracked") / "run"
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        code = main(_track_args(phantom, out))
    return code, stdout.getvalue(), out


def test_track_writes_a_paraview_series(tracked):
    vtk = pytest.importorskip("vtk", reason="VTK (the peers extra) reads the .vtp")
    from vtk.util.numpy_support import vtk_to_numpy

    _, _, out = tracked
    root = ET.parse(out / "surface.pvd").getroot()
    files = [d.get("file") for d in root.iter("DataSet")]
    assert len(files) == 4
    with np.load(out / "track.npz") as f:
        nodes = f["nodes"]
    for t, name in enumerate(files):
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(str(out / name))
        reader.Update()
        poly = reader.GetOutput()
        np.testing.assert_array_equal(
            vtk_to_numpy(poly.GetPoints().GetData()), nodes[t]
        )
        u = vtk_to_numpy(poly.GetPointData().GetArray("displacement"))
        np.testing.assert_allclose(u, nodes[t] - nodes[0])


def test_track_writes_nodes_and_summary(tracked):
    code, text, out = tracked
    assert code == 0
    assert "tracked 4 of 4 frames" in text
    with np.load(out / "track.npz") as f:
        assert f["nodes"].shape == (4, 12 * 24, 3)
        assert f["faces"].shape == (2 * 11 * 24, 3)
        assert f["grid"].tolist() == [12, 24]
        assert f["times"].shape == (4,)
    summary = json.loads((out / "summary.json").read_text())
    for key in (
        "volumes_ml",
        "edv_ml",
        "esv_ml",
        "ejection_fraction_percent",
        "modes_for_95_percent",
        "modes_for_99_percent",
        "seconds_per_frame",
    ):
        assert key in summary
    assert len(summary["volumes_ml"]) == 4
    assert summary["edv_ml"] == pytest.approx(120.0, rel=0.15)
    assert (summary["preset"], summary["preset_requested"]) == ("phantom", "auto")


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--seed", "500,0,0"], "is outside the image"),
        ([], "give exactly one of --mask MASK, --contour"),
        (["--seed", "0,0"], "must be three numbers"),
        (["--mask", "WRONGGRID"], "(shape (5, 5, 5), voxels 1x1x1 mm, origin (1000"),
        (["--mask", "MASK", "--modes", "0"], "--modes 0 is outside"),
        (["--mask", "MASK", "--max-aspect", "0.5"], "max_aspect=0.5 must be a ratio"),
        (["--mask", "MASK", "--max-aspect", "inf"], "max_aspect=inf must be a ratio"),
        (["--mask", "NEGATIVE"], "has no voxel above 0.5 (its values span -3 to 0)"),
        (["--mask", "FULL"], "has every voxel above 0.5 (its values span 1 to 1)"),
    ],
)
def test_track_bad_input(capsys, phantom, tmp_path, extra, message):
    wrong = tmp_path / "wrong.nii.gz"  # a metre beside the sequence
    beside = np.eye(4)
    beside[:3, 3] = 1000.0
    save_volume(wrong, np.ones((5, 5, 5), dtype=np.uint8), beside)
    extra = [str(wrong) if v == "WRONGGRID" else v for v in extra]
    extra = [str(phantom / "seq_mask0.nii.gz") if v == "MASK" else v for v in extra]
    if "NEGATIVE" in extra or "FULL" in extra:  # on the sequence's grid, bad values
        from modalmotion.io.images import load_volume

        mask, affine = load_volume(phantom / "seq_mask0.nii.gz")
        values = -3.0 * mask if "NEGATIVE" in extra else np.ones(mask.shape)
        save_volume(tmp_path / "bad.nii.gz", values.astype(np.float32), affine)
        extra = [
            str(tmp_path / "bad.nii.gz") if v in ("NEGATIVE", "FULL") else v
            for v in extra
        ]
    code = main(
        ["track", str(phantom / "seq.nii.gz"), *extra, "--out", str(tmp_path / "o")]
    )
    err = capsys.readouterr().err
    assert code == 2
    assert message in err
    assert not (tmp_path / "o" / "summary.json").exists()


def test_a_mask_on_another_grid_is_resampled_to_the_same_world_region(
    capsys, phantom, tmp_path
):
    """A segmentation cropped to its extent (3D Slicer) and a 2x finer label map.

    The cropped one is the same region voxel for voxel: the same nodes to the
    bit; the finer one (each voxel split in eight) the same region too.
    """
    from modalmotion.io.images import load_volume

    mask, affine = load_volume(phantom / "seq_mask0.nii.gz")
    lo = np.argwhere(mask > 0.5).min(axis=0) - 2
    hi = np.argwhere(mask > 0.5).max(axis=0) + 3
    cropped = affine.copy()
    cropped[:3, 3] = affine[:3, :3] @ lo + affine[:3, 3]
    save_volume(
        tmp_path / "crop.nii.gz",
        mask[lo[0] : hi[0], lo[1] : hi[1], lo[2] : hi[2]],
        cropped,
    )
    fine = affine.copy()
    fine[:3, :3] = affine[:3, :3] / 2
    fine[:3, 3] = affine[:3, 3] - affine[:3, :3] @ [0.25, 0.25, 0.25]
    doubled = mask.repeat(2, 0).repeat(2, 1).repeat(2, 2)
    save_volume(tmp_path / "fine.nii.gz", doubled.astype(np.uint8), fine)
    nodes = {}
    for name in ("seq_mask0", "crop", "fine"):
        path = (
            phantom / "seq_mask0.nii.gz"
            if name == "seq_mask0"
            else tmp_path / f"{name}.nii.gz"
        )
        out = tmp_path / f"o_{name}"
        args = ["track", str(phantom / "seq.nii.gz"), "--mask", str(path)]
        assert main([*args, "--out", str(out)]) == 0
        text = capsys.readouterr().out
        assert ("resampled onto the sequence" in text) == (name != "seq_mask0")
        with np.load(out / "track.npz") as f:
            nodes[name] = f["nodes"]
    np.testing.assert_array_equal(nodes["crop"], nodes["seq_mask0"])
    np.testing.assert_allclose(nodes["fine"], nodes["seq_mask0"], atol=1e-6)


def test_track_refuses_a_3d_input(capsys, phantom, tmp_path):
    code = main(
        [
            "track",
            str(phantom / "seq_mask0.nii.gz"),
            "--seed",
            "0,0,0",
            "--out",
            str(tmp_path / "o"),
        ]
    )
    assert code == 2
    assert "must be 4D" in capsys.readouterr().err


def test_track_refuses_a_mask_whose_affine_is_singular(capsys, phantom, tmp_path):
    """A mask header with a zero spacing: one line naming it (was a traceback)."""
    import nibabel as nib

    mask = nib.load(phantom / "seq_mask0.nii.gz")
    flat = nib.Nifti1Image(np.asarray(mask.dataobj), None)
    flat.set_sform(np.diag([1.0, 1.0, 0.0, 1.0]), code=1)
    nib.save(flat, tmp_path / "flat.nii.gz")
    out = tmp_path / "o"
    code = main(
        [
            *("track", str(phantom / "seq.nii.gz"), "--mask"),
            *(str(tmp_path / "flat.nii.gz"), "--out", str(out)),
        ]
    )
    assert code == 2
    err = capsys.readouterr().err
    assert "'" + str(tmp_path / "flat.nii.gz") + "' has a singular" in err
    assert "Traceback" not in err
    assert not out.exists()


def test_track_never_writes_a_frame_through_a_link_to_its_input(
    capsys, phantom, tmp_path
):
    """A user's folder where ``surface_0001.vtp`` links to the image.

    The per-frame files are named once the frames are tracked, after the
    outputs known beforehand were checked: the image was overwritten by a
    VTP file and the folder left with half the outputs.
    """
    out = tmp_path / "mine"
    out.mkdir()
    image = out / "seq.nii.gz"
    shutil.copy(phantom / "seq.nii.gz", image)
    before = image.read_bytes()
    (out / "surface_0001.vtp").symlink_to(image)
    args = _track_args(phantom, out)
    args[1] = str(image)
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "'" + str(out / "surface_0001.vtp") + "' is also an input" in err
    assert image.read_bytes() == before
    assert sorted(p.name for p in out.iterdir()) == ["seq.nii.gz", "surface_0001.vtp"]
    (out / "surface_0001.vtp").unlink()
    assert main(args) == 0  # the same folder, no link: written beside the image
    assert (out / "surface_0001.vtp").is_file()
    assert image.read_bytes() == before


def test_analyze_writes_the_modal_analysis(capsys, tracked, tmp_path):
    out = tmp_path / "run"
    shutil.copytree(tracked[2], out)  # analyze writes into the folder: work on a copy
    # the folder or its track.npz (what a user points at in a file browser)
    assert main(["analyze", str(out / "track.npz"), "--modes", "30"]) == 0
    text = capsys.readouterr().out
    assert "95 % of the energy" in text
    summary = json.loads((out / "summary.json").read_text())
    assert 1 <= summary["modes_for_95_percent"] <= summary["modes_for_99_percent"] <= 30
    assert "edv_ml" in summary  # the track summary is kept
    with np.load(out / "analysis.npz") as f:
        assert f["amplitudes"].shape == (4, 30, 3)
        assert f["cumulative"][-1] == pytest.approx(1.0)
    assert (out / "dominant_modes.png").exists()
    assert (out / "error_vs_modes.png").exists()


@pytest.mark.parametrize(
    ("damaged", "expected"),
    [
        (b"{", "is not valid JSON"),
        (b"\xff\xfe", "is not valid JSON"),
        (b"[1, 2]", "JSON list"),
    ],
)
def test_analyze_refuses_a_damaged_summary_before_writing(
    capsys, tracked, tmp_path, damaged, expected
):
    """It holds the track's figures: never replaced (it was, silently)."""
    out = tmp_path / "run"
    shutil.copytree(tracked[2], out)
    (out / "summary.json").write_bytes(damaged)
    assert main(["analyze", str(out)]) == 2
    err = capsys.readouterr().err
    assert expected in err
    assert err.count("\n") == 1
    assert (out / "summary.json").read_bytes() == damaged
    assert not (out / "analysis.npz").exists()
    assert not (out / "dominant_modes.png").exists()


def test_analyze_bad_folder(capsys, tmp_path):
    assert main(["analyze", str(tmp_path)]) == 2
    assert "has no track.npz" in capsys.readouterr().err
    (tmp_path / "seq.nii.gz").write_bytes(b"")
    assert main(["animate", str(tmp_path / "seq.nii.gz"), "--out", "x"]) == 2
    assert "'modalmotion track' wrote" in capsys.readouterr().err
    np.savez(tmp_path / "track.npz", nodes=np.zeros((2, 5, 3)))
    assert main(["analyze", str(tmp_path)]) == 2
    assert "lacks 'grid'" in capsys.readouterr().err


def test_a_mask_with_stray_voxels_tracks_its_largest_region(tmp_path, capsys):
    from modalmotion.imaging import heart_phantom
    from modalmotion.io.images import save_sequence

    images, affine, mask0, _ = heart_phantom(frames=2, size=40, rng=0)
    k = 16  # a short-axis slice, (X, Y, 1, T)
    plane = affine.copy()
    plane[:3, 3] = (affine @ [0, 0, k, 1])[:3]
    save_sequence(
        tmp_path / "sax.nii.gz", images[:, :, k : k + 1], plane, frame_duration=0.2
    )
    stray = mask0[:, :, k : k + 1].copy()
    save_volume(tmp_path / "clean.nii.gz", stray, plane)
    stray[0, 0, 0] = stray[39, 39, 0] = 1  # two stray voxels in the corners
    save_volume(tmp_path / "stray.nii.gz", stray, plane)
    areas = []
    for name in ("clean", "stray"):
        out = tmp_path / name
        argv = ["track", str(tmp_path / "sax.nii.gz"), "--mask"]
        assert main([*argv, str(tmp_path / f"{name}.nii.gz"), "--out", str(out)]) == 0
        areas.append(json.loads((out / "summary.json").read_text())["areas_mm2"])
        text = capsys.readouterr().out
        assert ("3 separate regions; the largest" in text) is (name == "stray")
    assert areas[0] == pytest.approx(areas[1], abs=1e-9)


def test_track_2d_time_with_a_contour(tmp_path, capsys):
    from modalmotion.imaging import heart_phantom
    from modalmotion.io.images import save_sequence

    images, affine, mask0, _ = heart_phantom(frames=4, size=40, rng=0)
    k = 16  # a short-axis slice, stored as (X, Y, 1, T)
    plane = affine.copy()
    plane[:3, 3] = (affine @ [0, 0, k, 1])[:3]
    save_sequence(
        tmp_path / "sax.nii.gz", images[:, :, k : k + 1], plane, frame_duration=0.2
    )
    save_volume(tmp_path / "sax_mask.nii.gz", mask0[:, :, k : k + 1], plane)
    out = tmp_path / "run"
    code = main(
        [
            "track",
            str(tmp_path / "sax.nii.gz"),
            "--mask",
            str(tmp_path / "sax_mask.nii.gz"),
            "--modes",
            "12",
            "--polarity",
            "auto",
            "--out",
            str(out),
        ]
    )
    assert code == 0
    shown = " ".join(capsys.readouterr().out.split())  # as rich wrapped it
    assert "preset echo (auto, for 2D+time frames" in shown
    assert "edges smoothed 0.5 mm (0.25 voxel; --sigma for voxels)" in shown
    summary = json.loads((out / "summary.json").read_text())
    assert summary["settings"]["polarity"] == "auto"
    assert summary["edge_polarity"] == "against"  # the phantom's blood is bright
    assert summary["preset"] == "echo"  # auto, for a 2D+time clip
    # the preset's smoothing in mm, recorded in this clip's pixels too
    assert summary["settings"]["sigma_mm"] == 0.5
    pixel = float(np.linalg.norm(plane[:3, 0]))
    assert summary["settings"]["sigma_voxels"] == pytest.approx(max(0.5 / pixel, 0.25))
    assert summary["topology"] == "contour"
    assert len(summary["areas_mm2"]) == 4
    assert 10 < summary["fractional_area_change_percent"] < 90
    with np.load(out / "track.npz") as f:
        assert f["nodes"].shape == (4, 64, 3)
        assert f["faces"].shape == (64, 2)
    assert main(["analyze", str(out)]) == 0


def test_animate_a_track(tracked, tmp_path):
    pygltflib = pytest.importorskip("pygltflib")
    _, _, run_dir = tracked
    out = tmp_path / "anim"
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        code = main(
            [
                "animate",
                str(run_dir),
                "--out",
                str(out),
                "--frames",
                "8",
                "--format",
                "glb,vtp,obj,gif,mp4",
            ]
        )
    assert code == 0
    text = stdout.getvalue()
    assert "animated 4 tracked frames into 8" in text
    g = pygltflib.GLTF2().load(str(out / "animation.glb"))
    assert len(g.meshes[0].primitives[0].targets) == 7
    root = ET.parse(out / "animation.pvd").getroot()
    assert len(list(root.iter("DataSet"))) == 8
    assert (out / "animation_0000.obj").is_file()
    assert (out / "animation.gif").is_file()
    assert (out / "animation.mp4").read_bytes()[4:8] == b"ftyp"  # an MP4 container
    # all modes: the tracked frames come back (RMS error at rounding level)
    line = text.split("RMS error at the tracked frames (mm)")[1].split("\n")[0]
    assert float(line.strip(" │|")) < 1e-9


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--format", "stl"], "--format 'stl'"),
        (["--modes", "0"], "--modes 0 is outside"),
        (["--frames", "1"], "--frames 1 must be at least 2"),
        # checked before the frames (or their times) are allocated
        (["--frames", str(10**13)], "nodes would need more than 1 PiB"),
    ],
)
def test_animate_bad_input(tracked, tmp_path, capsys, extra, message):
    _, _, run_dir = tracked
    code = main(["animate", str(run_dir), "--out", str(tmp_path / "a"), *extra])
    assert code == 2
    assert message in capsys.readouterr().err
    code = main(["animate", str(tmp_path), "--out", str(tmp_path / "b")])
    assert code == 2
    assert "no track.npz" in capsys.readouterr().err


def test_huge_sigma_is_refused_before_anything_is_written(capsys, phantom, tmp_path):
    code = main(
        [
            "track",
            str(phantom / "seq.nii.gz"),
            "--mask",
            str(phantom / "seq_mask0.nii.gz"),
            "--sigma",
            "1e6",
            "--out",
            str(tmp_path / "o"),
        ]
    )
    assert code == 2
    assert "--sigma" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize(
    ("damaged", "said"),
    [(2, "the 2 frames before it were saved"), (1, "the frame before it was saved")],
)
def test_a_frame_that_cannot_be_read_keeps_the_frames_before_it(
    capsys, tmp_path, damaged, said
):
    # frames as files, one damaged: the frames before it are saved, exit 2
    from modalmotion.imaging import heart_phantom

    images, affine, mask0, _ = heart_phantom(frames=4, size=32, rng=0)
    for t in range(4):
        save_volume(tmp_path / f"f{t}.nii.gz", images[..., t], affine)
    save_volume(tmp_path / "m.nii.gz", mask0, affine)
    bad = tmp_path / f"f{damaged}.nii.gz"
    bad.write_bytes(bad.read_bytes()[:200])
    code = main(
        [
            "track",
            str(tmp_path / "f*.nii.gz"),
            "--mask",
            str(tmp_path / "m.nii.gz"),
            "--grid",
            "12x24",
            "--modes",
            "20",
            "--out",
            str(tmp_path / "run"),
        ]
    )
    err = capsys.readouterr().err
    assert code == 2
    assert said in err
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["frames_tracked"] == damaged


def test_a_3d_mask_carries_its_valve_plane_unless_told_not_to(
    tracked, phantom, tmp_path
):
    """The sphere's flat base cap (the mask cut at the valve) has no image force."""
    _, _, out = tracked
    summary = json.loads((out / "summary.json").read_text())
    assert summary["topology"] == "sphere"
    assert summary["valve_plane_carried"] is True
    plain = tmp_path / "plain"
    code = main([*_track_args(phantom, plain, "--no-valve-plane"), "--quiet"])
    assert code == 0
    other = json.loads((plain / "summary.json").read_text())
    assert other["valve_plane_carried"] is False
    assert other["base_term"] is False  # no carried cap, no base term
    assert len(summary["base_shift_mm"]) == summary["frames_tracked"]
    # both follow the same ventricle (the phantom's base is dark: an edge)
    assert other["edv_ml"] == pytest.approx(summary["edv_ml"], rel=0.03)
    assert other["ejection_fraction_percent"] == pytest.approx(
        summary["ejection_fraction_percent"], abs=2.0
    )


@pytest.mark.parametrize("where", ["a file", "below a file", "a folder refusing"])
def test_an_output_that_cannot_be_written_is_refused_before_tracking(
    capsys, phantom, tmp_path, monkeypatch, refusing_folder, where
):
    """One line, exit 2, before any frame is tracked (was a traceback at the end)."""
    import modalmotion.cli.track as track_cli

    blocker = tmp_path / "afile"
    blocker.write_text("not a folder")
    out = {"a file": blocker, "below a file": blocker / "run"}.get(
        where, tmp_path / "run"
    )
    if where == "a folder refusing":  # a read-only or special file system
        refusing_folder(tmp_path, PermissionError(13, "Permission denied"))
    monkeypatch.setattr(
        track_cli,
        "_track_frames",
        lambda *a: pytest.fail("tracked although the output cannot be written"),
    )
    assert main(_track_args(phantom, out)) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert "Traceback" not in err
    assert {
        "a file": "is not a folder",
        "below a file": "which is not a folder",
        "a folder refusing": "Permission denied",
    }[where] in err
    assert blocker.read_text() == "not a folder"


@pytest.mark.parametrize(
    ("flags", "expected"),
    [([], False), (["--predict"], True), (["--no-predict"], False)],
)
def test_predict_reaches_the_settings(flags, expected):
    from modalmotion.cli.main import build_parser
    from modalmotion.cli.track import _settings

    args = build_parser().parse_args(["track", "seq.nii.gz", "--out", "o", *flags])
    assert _settings(args, 1152, (64, 64, 64)).predict is expected
    preset = build_parser().parse_args(
        ["track", "c.dcm", "--out", "o", "--preset", "echo", *flags]
    )
    assert _settings(preset, 64, (90, 80, 1)).predict is expected


@pytest.mark.parametrize(
    ("flags", "phantom", "echo"),
    [
        ([], False, True),
        (["--free-scale"], True, True),
        (["--no-free-scale"], False, False),
    ],
)
def test_free_scale_reaches_the_settings(flags, phantom, echo):
    # off by default, on in the echo preset, either way from the command line
    from modalmotion.cli.main import build_parser
    from modalmotion.cli.track import _settings

    args = build_parser().parse_args(["track", "seq.nii.gz", "--out", "o", *flags])
    assert _settings(args, 1152, (64, 64, 64)).free_scale is phantom
    preset = build_parser().parse_args(
        ["track", "c.dcm", "--out", "o", "--preset", "echo", *flags]
    )
    assert _settings(preset, 64, (90, 80, 1)).free_scale is echo
    with pytest.raises(InputError, match="free_scale needs the modal model"):
        TrackingSettings(model="nodal", free_scale=True)


@pytest.mark.parametrize(
    ("flags", "sigma", "sigma_mm"),
    [
        ([], 1.0, 0.5),
        (["--sigma", "2"], 2.0, None),
        (["--sigma-mm", "0.8"], 1.0, 0.8),
    ],
)
def test_the_smoothing_in_voxels_or_mm_reaches_the_settings(flags, sigma, sigma_mm):
    # the echo preset smooths 0.5 mm; --sigma gives voxels instead, --sigma-mm mm
    from modalmotion.cli.main import build_parser
    from modalmotion.cli.track import _settings

    args = build_parser().parse_args(
        ["track", "c.dcm", "--out", "o", "--preset", "echo", *flags]
    )
    got = _settings(args, 64, (90, 80, 1))
    assert (got.sigma, got.sigma_mm) == (sigma, sigma_mm)


def test_sigma_and_sigma_mm_together_are_refused(capsys, phantom, tmp_path):
    code, _, err = _run_track(
        capsys, phantom, tmp_path, "--sigma", "1", "--sigma-mm", "0.5"
    )
    assert code == 2
    assert "--sigma (voxels) or --sigma-mm (mm), not both" in err
    assert len(err.strip().splitlines()) == 1
    code, _, err = _run_track(capsys, phantom, tmp_path, "--sigma-mm", "1e7")
    assert code == 2
    assert "sigma_mm=1e+07 mm is over a metre" in err
    assert not (tmp_path / "o").exists()


def _run_track(capsys, phantom, tmp_path, *extra):
    code = main(
        [
            "track",
            str(phantom / "seq.nii.gz"),
            "--mask",
            str(phantom / "seq_mask0.nii.gz"),
            *extra,
            "--out",
            str(tmp_path / "o"),
        ]
    )
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_a_label_map_mask_tracks_the_chosen_label_and_is_refused_without(
    capsys, phantom, tmp_path
):
    """An ACDC-like label map (1 RV beside, 2 the wall, 3 the LV cavity).

    ``--label 3`` tracks the same nodes as the binary mask of the cavity;
    without ``--label`` every non-zero voxel would merge the three, so the
    map is refused in one line that lists its labels.
    """
    from scipy import ndimage as ndi

    from modalmotion.io.images import load_volume

    mask, affine = load_volume(phantom / "seq_mask0.nii.gz")
    cavity = mask > 0.5
    labels = np.zeros(mask.shape, dtype=np.uint8)
    labels[ndi.binary_dilation(cavity, iterations=2)] = 2
    labels[cavity] = 3
    beside = np.roll(ndi.binary_dilation(cavity, iterations=1), 14, axis=0)
    labels[beside & (labels == 0)] = 1
    save_volume(tmp_path / "labels.nii.gz", labels, affine)
    base = ["track", str(phantom / "seq.nii.gz"), "--grid", "12x24", "--modes", "30"]
    nodes = {}
    for name, region in (
        ("binary", ["--mask", str(phantom / "seq_mask0.nii.gz")]),
        ("label", ["--mask", str(tmp_path / "labels.nii.gz"), "--label", "3"]),
    ):
        out = tmp_path / name
        assert main([*base, *region, "--out", str(out), "--quiet"]) == 0
        with np.load(out / "track.npz") as f:
            nodes[name] = f["nodes"]
    np.testing.assert_array_equal(nodes["label"], nodes["binary"])
    capsys.readouterr()
    refused = [
        ["--mask", str(tmp_path / "labels.nii.gz")],
        ["--mask", str(tmp_path / "labels.nii.gz"), "--label", "4"],
        ["--seed", "0,0,0", "--label", "3"],
    ]
    for region, what in zip(
        refused, ("labels 1, 2, 3", "label '4' is not in", "give --mask"), strict=True
    ):
        assert main([*base, *region, "--out", str(tmp_path / "no")]) == 2
        err = capsys.readouterr().err
        assert what in err, err
        assert err.count("\n") == 1
        assert "Traceback" not in err
    assert not (tmp_path / "no").exists()


def test_masks_are_each_frames_region_on_the_image_grid(capsys, phantom, tmp_path):
    """``--masks``: a 4D uint8 NIfTI of the tracked region, the volumes the track's.

    Frame 0's region is the start mask's (Dice > 0.95), and every frame's voxel
    count is the tracked surface's volume (within 3 %).
    """
    import nibabel as nib

    from modalmotion.io.images import load_volume

    out = tmp_path / "run"
    assert main(_track_args(phantom, out, "--masks", "--quiet")) == 0
    img = nib.load(out / "masks.nii.gz")
    masks = np.asarray(img.dataobj)
    seq_img = nib.load(phantom / "seq.nii.gz")
    assert masks.dtype == np.uint8
    assert masks.shape == seq_img.shape
    np.testing.assert_allclose(img.affine, seq_img.affine, atol=1e-6)
    start, _ = load_volume(phantom / "seq_mask0.nii.gz")
    m0, s0 = masks[..., 0] > 0, start > 0.5
    assert 2 * (m0 & s0).sum() / (m0.sum() + s0.sum()) > 0.95
    voxel_ml = abs(np.linalg.det(img.affine[:3, :3])) / 1e3
    with np.load(out / "track.npz") as f:
        volumes = f["volumes_ml"]
    np.testing.assert_allclose(masks.sum(axis=(0, 1, 2)) * voxel_ml, volumes, rtol=0.03)


def test_a_4d_mask_outlines_the_start_frame(capsys, phantom, tmp_path):
    """A mask a frame (``--masks``, a 4D segmentation): its start frame's is read.

    Before, any 4D mask was refused ("a volume must be 3D"), its own
    ``--masks`` and a frame-0 label saved on a 4D image (a fourth axis of 1).
    """
    import nibabel as nib

    first = tmp_path / "first"
    assert main(_track_args(phantom, first, "--masks", "--quiet")) == 0
    masks = first / "masks.nii.gz"
    # frame 2 of the written masks as the start of a track from frame 2, the
    # same as that frame's mask saved alone
    img = nib.load(masks)
    alone = tmp_path / "frame2.nii.gz"
    nib.save(nib.Nifti1Image(np.asarray(img.dataobj)[..., 2], img.affine), alone)
    nodes = []
    for mask in (masks, alone):
        out = tmp_path / f"from_{mask.name.split('.')[0]}"
        args = _track_args(phantom, out, "--start-frame", "2", "--quiet")
        args[args.index("--mask") + 1] = str(mask)
        assert main(args) == 0, capsys.readouterr().err
        with np.load(out / "track.npz") as f:
            nodes.append(f["nodes"])
    assert len(nodes[0]) == 2  # frames 2 and 3
    np.testing.assert_array_equal(nodes[0], nodes[1])
    # a fourth axis of one: that mask, whatever the start frame
    one = tmp_path / "one.nii.gz"
    nib.save(nib.Nifti1Image(np.asarray(img.dataobj)[..., 2:3], img.affine), one)
    args = _track_args(phantom, tmp_path / "one", "--start-frame", "2", "--quiet")
    args[args.index("--mask") + 1] = str(one)
    assert main(args) == 0
    with np.load(tmp_path / "one" / "track.npz") as f:
        np.testing.assert_array_equal(f["nodes"], nodes[1])
    # a fourth axis that is not the sequence's frames (one-hot channels, two
    # of four frames): one line, never its first channel taken as the mask
    two = tmp_path / "two.nii.gz"
    nib.save(nib.Nifti1Image(np.asarray(img.dataobj)[..., :2], img.affine), two)
    args = _track_args(phantom, tmp_path / "late", "--start-frame", "1")
    args[args.index("--mask") + 1] = str(two)
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "holds 2 masks along its fourth axis and the sequence 4 frames" in err
    assert err.count("\n") == 1
    from modalmotion.errors import InputError
    from modalmotion.io.masks import load_mask

    assert load_mask(two, frame=1)[0].shape == img.shape[:3]
    with pytest.raises(InputError, match="holds 2 frames of masks; the start frame 3"):
        load_mask(two, frame=3)


def test_masks_of_a_2d_clip_hold_its_tracked_areas(tmp_path):
    """The echo phantom: each frame's mask is the tracked contour's area (2 %)."""
    import nibabel as nib

    clip = tmp_path / "echo.nii.gz"
    assert main(["phantom", "echo", "--out", str(clip), "--frames", "8",
                 "--beats", "1", "--pixel", "1.0"]) == 0  # fmt: skip
    out = tmp_path / "run"
    args = ["track", str(clip), "--contour", str(tmp_path / "echo_start.json")]
    assert main([*args, "--masks", "--quiet", "--out", str(out)]) == 0
    img = nib.load(out / "masks.nii.gz")
    pixel_mm2 = abs(np.linalg.det(img.affine[:2, :2]))
    with np.load(out / "track.npz") as f:
        areas = f["areas_mm2"]
    counted = np.asarray(img.dataobj).sum(axis=(0, 1, 2)) * pixel_mm2
    np.testing.assert_allclose(counted, areas, rtol=0.02)


def _tracked_runs(tmp_path, runs, options):
    """``track`` of each ``{name: [SEQ, ...]}`` with ``options``: nodes, summary."""
    nodes, summaries = {}, {}
    for name, source in runs.items():
        out = tmp_path / name
        assert main(["track", *source, *options, "--out", str(out)]) == 0
        with np.load(out / "track.npz") as f:
            nodes[name] = f["nodes"]
        summaries[name] = json.loads((out / "summary.json").read_text())
    return nodes, summaries


def test_both_ways_tracks_back_to_frame_0_as_a_reversed_clip(tmp_path):
    """``--start-frame K --both-ways``: the whole clip, from frame K's outline.

    Frames K on as without it, frames K - 1 back to 0 as the track of a copy
    of the clip reversed from K, node for node; every frame's area within
    5 % of the echo phantom's true cavity.
    """
    from modalmotion.io.images import open_sequence, save_sequence

    clip = tmp_path / "echo.nii.gz"
    assert main(["phantom", "echo", "--out", str(clip), "--frames", "10",
                 "--beats", "1", "--pixel", "1.0"]) == 0  # fmt: skip
    seq = open_sequence(clip)
    with np.load(tmp_path / "echo_truth.npz") as f:
        cavity = f["cavity"]
    save_volume(tmp_path / "mask5.nii.gz", cavity[..., 5].astype(np.uint8), seq.affine)
    back = np.stack([seq.frame(t) for t in range(5, -1, -1)], axis=-1)
    save_sequence(tmp_path / "back.nii.gz", back, seq.affine,
                  frame_duration=seq.frame_duration)  # fmt: skip
    mask = ["--mask", str(tmp_path / "mask5.nii.gz"), "--quiet"]
    runs = {
        "both": [str(clip), "--start-frame", "5", "--both-ways"],
        "ahead": [str(clip), "--start-frame", "5"],
        "back": [str(tmp_path / "back.nii.gz")],
    }
    nodes, summaries = _tracked_runs(tmp_path, runs, mask)
    both = summaries["both"]
    np.testing.assert_array_equal(nodes["both"][5:], nodes["ahead"])
    np.testing.assert_array_equal(nodes["both"][:6], nodes["back"][::-1])
    assert (both["first_frame"], both["start_frame"]) == (0, 5)
    assert both["frames_tracked"] == both["frames_total"] == seq.n_frames
    np.testing.assert_allclose(both["frame_times_s"], seq.times)
    pixel_mm2 = abs(np.linalg.det(seq.affine[:2, :2]))
    true = cavity.sum(axis=(0, 1, 2)) * pixel_mm2
    np.testing.assert_allclose(both["areas_mm2"], true, rtol=0.05)


def test_start_frame_tracks_as_the_clip_cut_at_that_frame(capsys, tmp_path):
    """``--start-frame K`` with frame K's outline: the clip from K on, as if cut.

    The echo phantom's true cavity at frame 5 is the mask; the track of the
    whole clip from frame 5 equals the track of a copy holding frames 5 on,
    node for node, and its summary says which frame it started at.
    """
    from modalmotion.io.images import open_sequence, save_sequence

    clip = tmp_path / "echo.nii.gz"
    assert main(["phantom", "echo", "--out", str(clip), "--frames", "10",
                 "--beats", "1", "--pixel", "1.0"]) == 0  # fmt: skip
    seq = open_sequence(clip)
    with np.load(tmp_path / "echo_truth.npz") as f:
        cavity = f["cavity"][..., 5]
    save_volume(tmp_path / "mask5.nii.gz", cavity.astype(np.uint8), seq.affine)
    frames = np.stack([seq.frame(t) for t in range(5, seq.n_frames)], axis=-1)
    save_sequence(tmp_path / "cut.nii.gz", frames, seq.affine,
                  frame_duration=seq.frame_duration)  # fmt: skip
    mask = ["--mask", str(tmp_path / "mask5.nii.gz"), "--quiet"]
    runs = {
        "whole": [str(clip), "--start-frame", "5"],
        "cut": [str(tmp_path / "cut.nii.gz")],
    }
    nodes, summaries = _tracked_runs(tmp_path, runs, mask)
    np.testing.assert_array_equal(nodes["whole"], nodes["cut"])
    assert summaries["whole"]["first_frame"] == 5
    assert summaries["whole"]["frames_total"] == seq.n_frames
    assert summaries["whole"]["frames_tracked"] == seq.n_frames - 5
    np.testing.assert_allclose(summaries["whole"]["frame_times_s"], seq.times[5:])
    capsys.readouterr()
    bad = [
        "track",
        str(clip),
        *mask,
        "--start-frame",
        "99",
        "--out",
        str(tmp_path / "no"),
    ]
    assert main(bad) == 2
    err = capsys.readouterr().err
    assert f"--start-frame 99 is outside 0..{seq.n_frames - 1}" in err, err


def test_frames_where_the_base_term_sees_no_wall_end_are_named(tmp_path, capsys):
    """A frame without its myocardium: said on the terminal and in summary.json."""
    from scenes import ventricle

    image, cavity = ventricle()
    affine = np.eye(4)
    affine[:3, 3] = -31.5
    frames = [image, image, np.where(image == 0.35, 0.08, image), image]
    for t, frame in enumerate(frames):
        save_volume(tmp_path / f"f{t}.nii.gz", frame.astype(np.float32), affine)
    save_volume(tmp_path / "m.nii.gz", cavity.astype(np.uint8), affine)
    out = tmp_path / "run"
    args = ["track", str(tmp_path / "f*.nii.gz"), "--mask", str(tmp_path / "m.nii.gz")]
    code = main([*args, "--grid", "12x24", "--levels", "1", "--out", str(out)])
    assert code == 0
    said = " ".join(capsys.readouterr().out.split())
    assert "the base term found no wall end at 1 frame(s) (2)" in said
    summary = json.loads((out / "summary.json").read_text())
    assert summary["base_term"] is True
    assert summary["base_unmatched_frames"] == [2]
    assert summary["base_shift_mm"][0] is None
    assert summary["base_shift_mm"][2] is None
    assert abs(summary["base_shift_mm"][1]) < 0.5


def test_a_valve_plane_carried_across_thick_slices_is_said_to_be_coarse(
    tmp_path, capsys
):
    """An atrium above the mask's flat end, 8 mm slices: the base to about a slice."""
    seq = tmp_path / "seq.nii.gz"
    code = main(
        [
            *("phantom", "heart", "--out", str(seq), "--frames", "2", "--atrium"),
            *("--spacing", "3,3,8", "--noise", "0"),
        ]
    )
    assert code == 0
    capsys.readouterr()
    out = tmp_path / "run"
    code = main(_track_args(tmp_path, out))
    assert code == 0
    printed = " ".join(capsys.readouterr().out.split())
    summary = json.loads((out / "summary.json").read_text())
    assert summary["valve_plane_carried"] is True
    assert summary["base_axial_sampling_mm"] == pytest.approx(8.0, rel=0.02)
    assert summary["base_axis_coarse"] is True
    assert "carried across voxels 8.0 mm apart along the long axis" in printed


def test_a_valve_plane_carried_across_isotropic_voxels_is_not_coarse(tracked):
    code, stdout, folder = tracked
    summary = json.loads((folder / "summary.json").read_text())
    assert code == 0
    assert summary["valve_plane_carried"] is True  # the mask's flat base
    assert summary["base_axial_sampling_mm"] == pytest.approx(3.6, rel=0.02)
    assert summary["base_axis_coarse"] is False
    assert "carried across voxels" not in stdout


def test_no_carried_valve_plane_no_base_sampling(phantom, tmp_path):
    out = tmp_path / "run"
    assert main([*_track_args(phantom, out, "--no-valve-plane"), "--quiet"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["valve_plane_carried"] is False
    assert summary["base_axial_sampling_mm"] is None
    assert summary["base_axis_coarse"] is False


def test_a_dropped_frame_is_flagged_and_the_track_goes_on(tmp_path, capsys):
    """A black frame in the clip: flagged, carried, said; a black first: refused."""
    from modalmotion.io.images import open_sequence, save_sequence

    clip = tmp_path / "echo.nii.gz"
    assert main(["phantom", "echo", "--out", str(clip), "--frames", "8",
                 "--beats", "1", "--pixel", "1.0"]) == 0  # fmt: skip
    seq = open_sequence(clip)
    frames = np.stack([seq.frame(t) for t in range(seq.n_frames)], axis=-1)
    start = ["--contour", str(tmp_path / "echo_start.json")]
    for name, dropped in (("dropped", 4), ("black", 0)):
        images = frames.copy()
        images[..., dropped] = 0
        path = tmp_path / f"{name}.nii.gz"
        save_sequence(path, images, seq.affine, frame_duration=seq.frame_duration)
        capsys.readouterr()
        code = main(["track", str(path), *start, "--out", str(tmp_path / name)])
        if dropped == 0:
            assert code == 2
            err = capsys.readouterr().err.strip()
            assert err.startswith("error: the first frame holds the one value 0")
            assert len(err.splitlines()) == 1
            assert not (tmp_path / name).exists()
            continue
        assert code == 0
        out = capsys.readouterr().out
        summary = json.loads((tmp_path / name / "summary.json").read_text())
        assert summary["flagged_frames"] == [4]
        assert not summary["reliable"]
        assert summary["frames_tracked"] == seq.n_frames
        assert summary["frame_quality"][4]["reasons"][0].startswith("blank frame")
        assert "unreliable: 1 frame(s) flagged (4)" in out
