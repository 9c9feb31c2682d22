"""``track`` on multi-frame ultrasound DICOM: 2D clips from polygons, 3D volumes."""

import json
import sys
from pathlib import Path

import numpy as np
import pytest
from clitools import run

from modalmotion.errors import InputError

pytest.importorskip("pydicom")
sys.path.insert(0, str(Path(__file__).parents[1] / "io"))
from test_dicom import MR, _dataset, us_clip


def beating_disc(frames=12, rows=80, cols=90, seed=0):
    """A dark cavity of known radius in speckled tissue, inside a sector."""
    rng = np.random.default_rng(seed)
    r, c = np.mgrid[:rows, :cols]
    radius = 14 + 4 * np.cos(2 * np.pi * np.arange(frames) / frames)
    out = np.zeros((frames, rows, cols, 3), np.uint8)
    tissue = 90 + 60 * rng.random((rows, cols))
    for t in range(frames):
        inside = np.hypot(r - 40, c - 45) < radius[t]
        grey = np.where(inside, 15.0, tissue)
        out[t] = np.stack([grey] * 3, -1).astype(np.uint8)
    return out, radius


def test_track_a_dicom_clip_from_a_polygon(tmp_path, capsys):
    frames, radius = beating_disc()
    clip = tmp_path / "clip.dcm"
    us_clip(frames).save_as(clip, enforce_file_format=True)
    # the clip's pixels are 0.4 x 0.5 mm (region calibration): draw in mm
    psi = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    pts = [[0.4 * (45 + 17 * np.cos(a)), 0.5 * (40 + 17 * np.sin(a))] for a in psi]
    (tmp_path / "lv0.json").write_text(json.dumps({"points": pts, "units": "mm"}))
    # edges alone (the auto preset of a 2D clip is echo, whose block matching
    # follows texture: this disc's is fixed while its rim moves, which no
    # tissue does; the same clip with the auto preset: 12-25 % low)
    code, out, err = run(
        capsys,
        "track",
        str(clip),
        "--contour",
        str(tmp_path / "lv0.json"),
        "--grid",
        "32",
        "--modes",
        "12",
        "--preset",
        "phantom",
        "--out",
        str(tmp_path / "run"),
    )
    assert code == 0, err
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert (summary["preset"], summary["preset_requested"]) == ("phantom", "phantom")
    assert summary["source"]["calibration"] == "SequenceOfUltrasoundRegions"
    assert summary["frame_times_s"][1] == pytest.approx(0.04)
    assert len(summary["confidence"]) == 12
    assert "reliability" in summary
    assert "every frame passed" in out or "unreliable" in out
    # against the known motion: each frame's area within 8 % of the disc's
    true_area = np.pi * radius**2 * 0.4 * 0.5
    areas = np.array(summary["areas_mm2"])
    assert np.max(np.abs(areas / true_area - 1)) < 0.08, areas / true_area


def test_a_polygon_in_pixels_or_from_slicer_is_the_same_polygon_in_mm(tmp_path, capsys):
    from modalmotion.io.polygons import load_polygon

    frames, _ = beating_disc(frames=3)
    clip = tmp_path / "clip.dcm"
    us_clip(frames).save_as(clip, enforce_file_format=True)
    psi = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    cols, rows = 45 + 17 * np.cos(psi), 40 + 17 * np.sin(psi)  # a viewer's readout
    mm = {"points": np.column_stack((0.4 * cols, 0.5 * rows)).tolist()}
    px = {"points": np.column_stack((cols, rows)).tolist(), "units": "pixels"}
    # a closed curve drawn in 3D Slicer, saved in its LPS convention
    lps = np.column_stack((-0.4 * cols, -0.5 * rows, np.zeros_like(cols)))
    slicer = {"markups": [{"type": "ClosedCurve", "coordinateSystem": "LPS",
              "controlPoints": [{"position": p} for p in lps.tolist()]}]}  # fmt: skip
    nodes = []
    for name, polygon in (("mm", mm), ("px", px), ("slicer", slicer)):
        path = tmp_path / f"{name}.json"
        path.write_text(json.dumps(polygon))
        out = tmp_path / name
        code, _, err = run(capsys, "track", str(clip), "--contour", str(path),
                           "--out", str(out), "--quiet")  # fmt: skip
        assert code == 0, err
        with np.load(out / "track.npz") as f:
            nodes.append(f["nodes"])
    np.testing.assert_allclose(nodes[0], nodes[1], atol=1e-9)
    np.testing.assert_allclose(nodes[0], nodes[2], atol=1e-9)
    # pixels need the image's affine; unknown units are named
    with pytest.raises(InputError, match="affine is needed"):
        load_polygon(tmp_path / "px.json")
    (tmp_path / "in.json").write_text(
        json.dumps({"points": px["points"], "units": "in"})
    )
    inches = str(tmp_path / "in.json")
    code, _, err = run(capsys, "track", str(clip), "--contour", inches,
                       "--out", str(tmp_path / "o"))  # fmt: skip
    assert code == 2
    assert 'has units \'in\'; give "mm" (world) or "pixels"' in err


def test_a_2d_clip_gets_the_echo_preset_unless_one_is_named(tmp_path, capsys):
    frames, _ = beating_disc(frames=3)
    clip = tmp_path / "clip.dcm"
    us_clip(frames).save_as(clip, enforce_file_format=True)
    psi = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    pts = [[0.4 * (45 + 17 * np.cos(a)), 0.5 * (40 + 17 * np.sin(a))] for a in psi]
    (tmp_path / "lv0.json").write_text(json.dumps(pts))
    code, out, err = run(
        capsys,
        "track",
        str(clip),
        *("--contour", str(tmp_path / "lv0.json"), "--out", str(tmp_path / "run")),
    )
    assert code == 0, err
    assert "preset echo (auto, for 2D+time frames" in out
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert (summary["preset"], summary["preset_requested"]) == ("echo", "auto")
    assert summary["modes"] == 12  # the echo preset's


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--contour", "missing.json"], "does not exist"),
        (["--contour", "bad.json"], "not valid JSON"),
        (["--contour", "few.json"], "3 to"),
        (["--contour", "far.json"], "encloses no voxel centre"),
        (["--contour", "beside.json"], "points lie off the image, the first at"),
    ],
)
def test_bad_polygons_are_refused_in_one_line(tmp_path, capsys, args, message):
    frames, _ = beating_disc(frames=3)
    clip = tmp_path / "clip.dcm"
    us_clip(frames).save_as(clip, enforce_file_format=True)
    (tmp_path / "bad.json").write_text("{[")
    (tmp_path / "few.json").write_text("[[1, 2], [3, 4]]")
    (tmp_path / "far.json").write_text("[[1e4, 1e4], [10005, 1e4], [1e4, 10005]]")
    # encloses the whole image, two of its corners far beside it
    (tmp_path / "beside.json").write_text("[[0.5, 0.5], [1e4, 0.5], [0.5, 1e4]]")
    argv = [str(tmp_path / a) if a.endswith(".json") else a for a in args]
    code, _, err = run(capsys, "track", str(clip), *argv, "--out", str(tmp_path / "o"))
    assert code == 2
    assert message in err
    assert len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_a_flipped_copy_of_a_2d_clip_tracks_to_the_same_contour(tmp_path):
    # the same world image stored with its columns reversed (another affine)
    from modalmotion.imaging.contour import contour_from_polygon
    from modalmotion.imaging.pipeline import TrackingSettings, track

    frames, _ = beating_disc(frames=6)
    grey = frames[..., 0].astype(float).transpose(0, 2, 1)[..., None]  # (T, X, Y, 1)
    affine = np.diag([0.4, 0.5, 1.0, 1.0])
    flipped = grey[:, ::-1]
    flip = np.diag([-1.0, 1.0, 1.0, 1.0])
    flip[0, 3] = grey.shape[1] - 1
    psi = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    pts = np.column_stack(
        (0.4 * (45 + 17 * np.cos(psi)), 0.5 * (40 + 17 * np.sin(psi)))
    )
    runs = []
    for images, aff in ((grey, affine), (flipped, affine @ flip)):
        start = contour_from_polygon(pts, aff, n_nodes=32)
        out = track(iter(images), aff, start, TrackingSettings.preset("echo"))
        runs.append(np.array([f.fit.surface.nodes for f in out]))
    assert np.abs(runs[0] - runs[1]).max() < 0.05 * 0.4


def test_a_polygon_on_an_oblique_slice_starts_where_it_was_drawn(tmp_path, capsys):
    """A cine MR long-axis slice lies oblique in the world: (x, y, z) count.

    The polygon in pixels (read back as world mm), in world mm with ``z``
    and as a 3D Slicer closed curve: the same start, on the disc drawn.
    Until the points were projected onto the plane along its normal, the
    first two dropped ``z`` and started 10-25 mm off the disc.
    """
    import nibabel as nib
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(0)
    shape, frames = (90, 80), 3
    i, j = np.mgrid[: shape[0], : shape[1]]
    radius = 14 + 2 * np.arange(frames)  # pixels
    tissue = 90 + 60 * rng.random(shape)
    disc = np.hypot(i - 45, j - 40)[..., None] < radius
    images = np.where(disc, 15.0, tissue[..., None])[:, :, None, :]
    affine = np.eye(4)
    turn = Rotation.from_euler("xyz", [35, -20, 50], degrees=True).as_matrix()
    affine[:3, :3] = turn @ np.diag([0.8, 0.8, 6.0])
    affine[:3, 3] = [-40.0, 20.0, 15.0]
    clip = tmp_path / "slice.nii.gz"
    nib.save(nib.Nifti1Image(images.astype(np.float32), affine), clip)
    psi = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    px = np.column_stack((45 + 15 * np.cos(psi), 40 + 15 * np.sin(psi)))
    world = np.column_stack((px, np.zeros(len(px)))) @ affine[:3, :3].T + affine[:3, 3]
    lps = world * [-1, -1, 1]
    polygons = {
        "px": {"points": px.tolist(), "units": "pixels"},
        "mm": {"points": world.tolist()},
        "slicer": {"markups": [{"type": "ClosedCurve", "coordinateSystem": "LPS",
                   "controlPoints": [{"position": p} for p in lps.tolist()]}]},
    }  # fmt: skip
    centre = np.array([45.0, 40.0, 0.0]) @ affine[:3, :3].T + affine[:3, 3]
    nodes = []
    for name, polygon in polygons.items():
        path = tmp_path / f"{name}.json"
        path.write_text(json.dumps(polygon))
        code, _, err = run(capsys, "track", str(clip), "--contour", str(path),
                           "--preset", "phantom", "--grid", "32", "--modes", "12",
                           "--quiet",
                           "--out", str(tmp_path / name))  # fmt: skip
        assert code == 0, err
        with np.load(tmp_path / name / "track.npz") as f:
            nodes.append(f["nodes"])
        # every frame's nodes on the disc's rim (its radius in mm), in the plane
        for t in range(frames):
            r = np.linalg.norm(nodes[-1][t] - centre, axis=1) / 0.8
            assert np.abs(r - radius[t]).max() < 1.5, (name, t, r.min(), r.max())
    np.testing.assert_allclose(nodes[0], nodes[1], atol=1e-6)
    np.testing.assert_allclose(nodes[0], nodes[2], atol=1e-6)


def test_a_long_axis_cine_folder_tracks_from_a_polygon_beside_its_images(
    tmp_path, capsys
):
    """One oblique cine MR slice, one file a phase, the polygon in its folder.

    The folder's reader leaves the polygon (not DICOM), the slice's plane is
    turned in the world, the polygon is in pixels: the nodes follow the disc.
    """
    rows, cols, frames = 60, 70, 4
    row_dir = np.array([0.82, 0.28, 0.50])
    row_dir /= np.linalg.norm(row_dir)
    col_dir = np.cross(row_dir, [0.2, 0.3, 0.9])
    col_dir /= np.linalg.norm(col_dir)
    rng = np.random.default_rng(0)
    r, c = np.mgrid[:rows, :cols]
    radius = 12 + 1.5 * np.arange(frames)  # pixels
    for t in range(frames):
        ds = _dataset(MR, rows, cols)
        ds.BitsAllocated, ds.BitsStored, ds.HighBit = 16, 16, 15
        ds.Modality, ds.SamplesPerPixel = "MR", 1
        ds.PhotometricInterpretation = "MONOCHROME2"
        ds.ImageOrientationPatient = [float(v) for v in (*row_dir, *col_dir)]
        ds.ImagePositionPatient = [-30.0, 12.0, 40.0]
        ds.PixelSpacing = [0.9, 0.9]
        ds.TriggerTime, ds.InstanceNumber = 40.0 * t, t + 1
        disc = np.hypot(r - 30, c - 35) < radius[t]
        grey = np.where(disc, 1500, 400) + rng.integers(0, 60, (rows, cols))
        ds.PixelData = grey.astype(np.uint16).tobytes()
        ds.save_as(tmp_path / f"im{t:02d}.dcm", enforce_file_format=True)
    psi = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    drawn = np.column_stack((35 + 13 * np.cos(psi), 30 + 13 * np.sin(psi)))
    polygon = tmp_path / "lv0.json"  # (column, row), as a viewer shows them
    polygon.write_text(json.dumps({"points": drawn.tolist(), "units": "pixels"}))
    code, _, err = run(capsys, "track", str(tmp_path), "--contour", str(polygon),
                       "--preset", "phantom", "--grid", "32", "--modes", "12",
                       "--quiet", "--out", str(tmp_path / "run"))  # fmt: skip
    assert code == 0, err
    from modalmotion.imaging._sampling import to_voxels
    from modalmotion.io.images import open_sequence

    affine = open_sequence(tmp_path).affine
    with np.load(tmp_path / "run" / "track.npz") as f:
        nodes = f["nodes"]
    for t in range(frames):
        v = to_voxels(affine, nodes[t])
        assert np.abs(v[:, 2]).max() < 1e-6  # in the slice's plane
        rim = np.hypot(v[:, 0] - 35, v[:, 1] - 30)
        assert np.abs(rim - radius[t]).max() < 1.0, (t, rim.min(), rim.max())


def test_track_a_3d_ultrasound_volume_dicom_from_a_mask(tmp_path, capsys):
    """3D+time echo as an Enhanced US Volume, straight from the DICOM.

    A dark ellipsoidal cavity in a speckled wall, nothing outside the
    scanner's pyramid (zeros), its apex in the near field; the planes placed
    in the volume frame and the phases timed by their offsets.
    """
    import nibabel as nib
    from pydicom.dataset import Dataset
    from test_dicom import ENHANCED_US_VOLUME

    rng = np.random.default_rng(4)
    n, h, frames = 40, 2.0, 8
    ax = (np.arange(n) - n / 2 + 0.5) * h
    x, y, z = np.meshgrid(ax, ax, ax, indexing="ij")
    depth = z + 46.0  # the transducer above the apex (z = -30)
    pyramid = (np.hypot(x, y) < 0.8 * depth) & (depth > 0)
    semi = [
        np.array([16.0, 14.0, 30.0]) * (1 - np.array([0.16, 0.16, 0.08]) * s)
        for s in (1 - np.cos(2 * np.pi * np.arange(frames) / frames)) / 2
    ]
    stack = []
    for a in semi:
        r_in = np.sqrt((x / a[0]) ** 2 + (y / a[1]) ** 2 + (z / a[2]) ** 2)
        r_out = np.sqrt(
            (x / (a[0] + 8)) ** 2 + (y / (a[1] + 8)) ** 2 + (z / (a[2] + 8)) ** 2
        )
        grey = np.where(r_in < 1, 25.0, np.where(r_out < 1, 160.0, 70.0))
        grey *= rng.rayleigh(0.8, grey.shape)  # speckle, drawn anew each frame
        stack.append(np.where(pyramid, np.clip(grey, 0, 255), 0).astype(np.uint8))
    ds = _dataset(ENHANCED_US_VOLUME, n, n)
    ds.Modality, ds.SamplesPerPixel = "US", 1
    ds.PhotometricInterpretation = "MONOCHROME2"
    ds.NumberOfFrames = frames * n
    shared, measures, plane = Dataset(), Dataset(), Dataset()
    measures.PixelSpacing = [h, h]
    plane.ImageOrientationVolume = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
    shared.PixelMeasuresSequence = [measures]
    shared.PlaneOrientationVolumeSequence = [plane]
    ds.SharedFunctionalGroupsSequence = [shared]
    groups = []
    for t in range(frames):
        for k in range(n):
            g, pos, when = Dataset(), Dataset(), Dataset()
            pos.ImagePositionVolume = [0.0, 0.0, h * k]
            when.TemporalPositionTimeOffset = 0.05 * t
            g.PlanePositionVolumeSequence = [pos]
            g.TemporalPositionSequence = [when]
            groups.append(g)
    ds.PerFrameFunctionalGroupsSequence = groups
    # plane k of frame t: rows along y, columns along x
    ds.PixelData = np.stack(
        [stack[t][:, :, k].T for t in range(frames) for k in range(n)]
    ).tobytes()
    clip = tmp_path / "echo3d.dcm"
    ds.save_as(clip, enforce_file_format=True)
    # the first frame's cavity, drawn on the sequence's own grid
    from modalmotion.io.images import open_sequence

    affine = open_sequence(clip).affine
    a0 = semi[0]
    cavity = (x / a0[0]) ** 2 + (y / a0[1]) ** 2 + (z / a0[2]) ** 2 < 1
    nib.save(nib.Nifti1Image(cavity.astype(np.uint8), affine), tmp_path / "lv0.nii.gz")
    code, _, err = run(
        capsys,
        "track",
        str(clip),
        "--mask",
        str(tmp_path / "lv0.nii.gz"),
        "--out",
        str(tmp_path / "run"),
    )
    assert code == 0, err
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["frame_times_s"][1] == pytest.approx(0.05)
    true = np.array([4 / 3 * np.pi * np.prod(a) / 1e3 for a in semi])
    volumes = np.array(summary["volumes_ml"])
    # measured: every volume within 4.1 % (2 mm voxels, strong speckle), EF
    # 35.8 against 35.1 %, nothing flagged
    assert np.max(np.abs(volumes / true - 1)) < 0.06, volumes / true
    true_ef = 100 * (1 - true.min() / true.max())
    assert abs(summary["ejection_fraction_percent"] - true_ef) < 2.0
    assert summary["flagged_frames"] == []
