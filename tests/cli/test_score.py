"""``modalmotion score``: a track against traced outlines and masks."""

import json

import nibabel as nib
import numpy as np
import pytest
from clitools import run
from numpy.testing import assert_allclose

from modalmotion.imaging.surface import LatticeSurface
from modalmotion.io import save_json, save_npz
from modalmotion.io.data import echo_manual_contours


def _circle(r, n=64, z=None):
    t = 2 * np.pi * np.arange(n) / n
    p = np.column_stack((40 + r * np.cos(t), 50 + r * np.sin(t), np.zeros(n)))
    return p if z is None else p[:, :2]


def _contour_track(folder, radii, *, first_frame=0):
    folder.mkdir()
    nodes = np.stack([_circle(r, 64) for r in radii])
    save_npz(
        folder / "track.npz",
        nodes=nodes,
        grid=np.array([64]),
        times=np.arange(len(radii)) * 0.04,
        faces=np.column_stack((np.arange(64), np.roll(np.arange(64), -1))),
    )
    save_json(folder / "summary.json", {"first_frame": first_frame, "start_frame": 0})
    return folder


def _reference(path, entries):
    path.write_text(json.dumps({"contours": entries}))
    return path


def test_a_contour_track_against_traced_outlines(tmp_path, capsys):
    track = _contour_track(tmp_path / "run", [20, 18, 14, 19, 15])
    ref = _reference(
        tmp_path / "ref.json",
        [  # traced a little off: 20 / 15 traced where 18 / 14 were tracked
            {"frame": 1, "phase": "ED", "beat": 1, "points": _circle(20, z=0).tolist()},
            {"frame": 2, "phase": "ES", "beat": 1, "points": _circle(15).tolist()},
            {"frame": 4, "phase": "ES", "points": _circle(15).tolist()},
        ],
    )
    out = tmp_path / "scores.json"
    code, stdout, err = run(
        capsys, "score", str(track), "--reference", str(ref), "--json", str(out)
    )
    assert code == 0, err
    s = json.loads(out.read_text())
    dice = [r["dice"] for r in s["frames"]]
    assert_allclose(
        dice, [2 * 18**2 / (18**2 + 20**2), 2 * 14**2 / (14**2 + 15**2), 1.0], atol=2e-3
    )
    assert_allclose(
        [r["mean_distance_mm"] for r in s["frames"]], [2, 1, 0], atol=0.03
    )  # 64-gons: sagitta 0.024 mm

    # the area ratio of the inscribed 64-gons, not the circles'
    def gon(r, n):
        return 0.5 * n * r * r * np.sin(2 * np.pi / n)

    assert_allclose(
        s["frames"][0]["area_error_percent"],
        100 * (gon(18, 64) / gon(20, 64) - 1),
        rtol=1e-9,
    )
    (beat,) = s["beats"]  # frame 4 has no beat of an ED
    assert_allclose(beat["fac_percent"], 100 * (1 - 14**2 / 18**2), atol=0.1)
    assert_allclose(beat["reference_fac_percent"], 100 * (1 - 15**2 / 20**2), atol=0.1)
    assert "fractional area change" in stdout
    assert "min Dice" in stdout


def test_first_frame_numbers_the_sequence_and_untracked_frames_are_refused(
    tmp_path, capsys
):
    track = _contour_track(tmp_path / "run", [20, 18], first_frame=10)
    ok = _reference(
        tmp_path / "ok.json", [{"frame": 11, "points": _circle(18).tolist()}]
    )
    code, _, err = run(capsys, "score", str(track), "--reference", str(ok))
    assert code == 0, err
    late = _reference(
        tmp_path / "late.json", [{"frame": 2, "points": _circle(18).tolist()}]
    )
    code, _, err = run(capsys, "score", str(track), "--reference", str(late))
    assert code == 2
    assert "reference frame 2 was not tracked (the track holds frames 10 to 11)" in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize(
    ("entries", "message"),
    [
        ([{"frame": 0, "points_px": [[1, 2], [3, 4], [5, 1]]}], "is in pixels"),
        ([{"frame": -1, "points": [[1, 2], [3, 4], [5, 1]]}], "frame -1 must be"),
        ([{"frame": 0, "points": [[1, 2], [3, 4]]}], "3 to"),
        ([{"frame": 0, "points": [[1, 2], [3, 4], [5, "a"]]}], "numbers"),
        (
            [{"frame": 0, "points": _circle(5).tolist()}] * 2,
            "frame 0 is traced twice",
        ),
    ],
)
def test_bad_references_get_one_line(tmp_path, capsys, entries, message):
    track = _contour_track(tmp_path / "run", [20])
    ref = _reference(tmp_path / "ref.json", entries)
    code, _, err = run(capsys, "score", str(track), "--reference", str(ref))
    assert code == 2
    assert message in err
    assert len(err.strip().splitlines()) == 1


def test_outputs_never_replace_inputs_and_missing_masks_are_named(tmp_path, capsys):
    track = _contour_track(tmp_path / "run", [20])
    ref = _reference(
        tmp_path / "ref.json", [{"frame": 0, "points": _circle(5).tolist()}]
    )
    before = ref.read_bytes()
    code, _, err = run(
        capsys, "score", str(track), "--reference", str(ref), "--json", str(ref)
    )
    assert code == 2
    assert "is also an input" in err
    assert ref.read_bytes() == before
    code, _, err = run(
        capsys,
        "score",
        str(track),
        "--reference",
        str(ref),
        "--json",
        str(track / "track.npz"),
    )
    assert code == 2
    assert "is also an input" in err
    masks = tmp_path / "masks.json"
    masks.write_text(json.dumps({"masks": [{"frame": 0, "path": "nowhere.nii.gz"}]}))
    code, _, err = run(capsys, "score", str(track), "--reference", str(masks))
    assert code == 2
    assert "nowhere.nii.gz' does not exist" in err
    (tmp_path / "bad.json").write_text("{not json")
    code, _, err = run(
        capsys, "score", str(track), "--reference", str(tmp_path / "bad.json")
    )
    assert code == 2
    assert "not valid JSON" in err


def _sphere(r, c, n0=40, n1=80):
    th = np.pi * np.arange(n0) / (n0 - 1)
    ps = 2 * np.pi * np.arange(n1) / n1
    d = np.stack(
        [
            np.sin(th)[:, None] * np.cos(ps),
            np.sin(th)[:, None] * np.sin(ps),
            np.cos(th)[:, None] * np.ones(n1),
        ],
        -1,
    ).reshape(-1, 3)
    return c + r * d


def test_a_surface_track_against_label_map_masks(tmp_path, capsys):
    spacing = 1.5
    affine = np.diag([spacing, spacing, spacing, 1.0])
    affine[:3, 3] = [-10.0, 5.0, 2.0]
    centre = affine[:3, 3] + spacing * 31.5
    folder = tmp_path / "run"
    folder.mkdir()
    nodes = np.stack([_sphere(r, centre) for r in (18.0, 15.0, 12.0)])
    save_npz(
        folder / "track.npz",
        nodes=nodes,
        grid=np.array([40, 80]),
        times=np.arange(3) * 0.05,
        faces=LatticeSurface(nodes=nodes[0], grid=(40, 80)).faces(),
    )
    save_json(folder / "summary.json", {"first_frame": 0})
    world = np.indices((64, 64, 64)).transpose(1, 2, 3, 0) * spacing + affine[:3, 3]
    radius = np.linalg.norm(world - centre, axis=-1)
    entries, counts = [], []
    for frame, r, phase in ((0, 18.0, "ED"), (2, 13.0, "ES")):
        labels = np.where(radius < r, 3, np.where(radius < r + 4, 2, 0)).astype(
            np.uint8
        )
        nib.save(nib.Nifti1Image(labels, affine), tmp_path / f"f{frame}.nii.gz")
        counts.append(int((labels == 3).sum()))
        entries.append({"frame": frame, "phase": phase, "path": f"f{frame}.nii.gz"})
    ref = tmp_path / "masks.json"
    ref.write_text(json.dumps({"masks": entries}))
    code, _, err = run(capsys, "score", str(folder), "--reference", str(ref))
    assert code == 2  # the LV among the myocardium: choose
    assert "label map" in err
    out = tmp_path / "s.json"
    code, stdout, err = run(
        capsys,
        "score",
        str(folder),
        "--reference",
        str(ref),
        "--label",
        "3",
        "--json",
        str(out),
    )
    assert code == 0, err
    s = json.loads(out.read_text())
    ed, es = s["frames"]
    assert ed["dice"] > 0.99
    assert ed["mean_distance_mm"] < 0.3 * spacing
    assert_allclose(es["dice"], 2 * 12**3 / (12**3 + 13**3), atol=0.02)
    assert_allclose(es["mean_distance_mm"], 1.0, atol=0.5 * spacing)
    assert_allclose(ed["reference_volume_ml"], 4 / 3 * np.pi * 18**3 / 1000, rtol=0.01)
    (beat,) = s["beats"]
    assert_allclose(beat["ef_percent"], 100 * (1 - (12 / 18) ** 3), atol=0.5)
    assert_allclose(beat["reference_ef_percent"], 100 * (1 - counts[1] / counts[0]))
    assert_allclose(es["reference_volume_ml"], counts[1] * spacing**3 / 1000)
    assert "ejection fraction" in stdout
    outlines = _reference(
        tmp_path / "c.json", [{"frame": 0, "points": _circle(5).tolist()}]
    )
    code, _, err = run(capsys, "score", str(folder), "--reference", str(outlines))
    assert code == 2
    assert "holds a surface" in err


def test_a_contour_track_against_label_masks_of_its_image(tmp_path, capsys):
    """CAMUS's references: label maps of the clip's ED and ES frames (LV = 1)."""
    pixel = 0.3
    affine = np.diag([pixel, pixel, 1.0, 1.0])
    track = _contour_track(tmp_path / "run", [20, 17, 13])
    world = np.indices((300, 340)).transpose(1, 2, 0) * pixel
    radius = np.hypot(world[..., 0] - 40, world[..., 1] - 50)
    entries, counts = [], []
    for frame, r, phase in ((0, 20.0, "ED"), (2, 14.0, "ES")):
        labels = np.where(radius < r, 1, np.where(radius < r + 3, 2, 0))
        nib.save(
            nib.Nifti1Image(labels[:, :, None].astype(np.uint8), affine),
            tmp_path / f"m{frame}.nii.gz",
        )
        counts.append(int((labels == 1).sum()))
        entries.append({"frame": frame, "phase": phase, "path": f"m{frame}.nii.gz"})
    ref = tmp_path / "masks.json"
    ref.write_text(json.dumps({"label": 1, "masks": entries}))
    out = tmp_path / "s.json"
    code, stdout, err = run(
        capsys, "score", str(track), "--reference", str(ref), "--json", str(out)
    )
    assert code == 0, err
    ed, es = json.loads(out.read_text())["frames"]
    assert ed["dice"] > 0.99
    assert ed["mean_distance_mm"] < 1.5 * pixel
    assert_allclose(es["dice"], 2 * 13**2 / (13**2 + 14**2), atol=0.01)
    assert_allclose(es["mean_distance_mm"], 1.0, atol=pixel)
    assert_allclose(es["reference_area_mm2"], counts[1] * pixel**2)
    assert "fractional area change" in stdout


@pytest.mark.slow
def test_the_real_echo_clip_tracked_and_scored_against_the_bundled_contours(
    tmp_path, capsys
):
    """The bundled manual contours, as they are, score a track of the clip."""
    from modalmotion.io.data import echo_clip_path

    manual = echo_manual_contours()
    contours = {c["frame"]: c for c in manual["contours"]}
    ref = tmp_path / "manual.json"
    ref.write_text(json.dumps(manual))
    out = {}
    for k in (0, 22):
        start = tmp_path / f"lv{k}.json"
        start.write_text(json.dumps({"points": contours[k]["points_mm"]}))
        out[k] = tmp_path / f"run{k}"
        code, _, err = run(
            capsys,
            "track",
            str(echo_clip_path()),
            "--contour",
            str(start),
            "--valve-plane",
            "--start-frame",
            str(k),
            "--out",
            str(out[k]),
            "--quiet",
        )
        assert code == 0, err
    scores = tmp_path / "scores.json"
    code, stdout, err = run(
        capsys, "score", str(out[0]), "--reference", str(ref), "--json", str(scores)
    )
    assert code == 0, err
    s = json.loads(scores.read_text())
    assert [r["frame"] for r in s["frames"]] == sorted(contours)
    assert s["frames"][0]["dice"] > 0.99  # the start: the traced outline itself
    # docs/tracking.md's real-clip table, measured on the image's pixels
    assert s["min_dice"] > 0.86
    assert s["max_abs_area_error_percent"] < 15
    assert [b["beat"] for b in s["beats"]] == [1, 2, 3]
    assert "beat 2 (ED 46, ES 56)" in stdout
    # from frame 22 the track holds frames 22 on: frame 0 was not tracked
    code, _, err = run(capsys, "score", str(out[22]), "--reference", str(ref))
    assert code == 2
    assert "reference frame 0 was not tracked" in err


def test_an_embedded_mesh_track_against_a_mask_and_an_open_mesh_refused(
    tmp_path, capsys
):
    """A track of any closed mesh (``track --surface``): its own triangles."""
    from skimage.measure import marching_cubes

    spacing = 1.0
    affine = np.eye(4)
    world = np.indices((48, 48, 48)).transpose(1, 2, 3, 0) * spacing
    radius = np.linalg.norm(world - 23.5, axis=-1)
    verts, faces, _, _ = marching_cubes(
        np.pad(radius, 1, constant_values=99.0), 15.0, spacing=(spacing,) * 3
    )
    verts -= spacing  # the padding
    folder = tmp_path / "run"
    folder.mkdir()
    save_npz(
        folder / "track.npz",
        nodes=verts[None],
        grid=np.array([4, 4, 4]),
        times=np.zeros(1),
        faces=faces,
        box=np.array([[0.0, 0.0, 0.0], [48.0, 48.0, 48.0]]),
    )
    mask = (radius < 15.0).astype(np.uint8)
    nib.save(nib.Nifti1Image(mask, affine), tmp_path / "m.nii.gz")
    ref = tmp_path / "masks.json"
    ref.write_text(json.dumps({"masks": [{"frame": 0, "path": "m.nii.gz"}]}))
    out = tmp_path / "s.json"
    code, _, err = run(
        capsys, "score", str(folder), "--reference", str(ref), "--json", str(out)
    )
    assert code == 0, err
    (row,) = json.loads(out.read_text())["frames"]
    assert row["dice"] > 0.98
    assert abs(row["volume_error_percent"]) < 2.0
    save_npz(
        folder / "track.npz",
        nodes=verts[None],
        grid=np.array([4, 4, 4]),
        times=np.zeros(1),
        faces=faces[10:],
        box=np.array([[0.0, 0.0, 0.0], [48.0, 48.0, 48.0]]),
    )
    code, _, err = run(capsys, "score", str(folder), "--reference", str(ref))
    assert code == 2
    assert "the tracked surface is open" in err


def test_damaged_reference_files_get_one_line_or_a_score(tmp_path, capsys):
    """Entries with wrong types, huge, NaN or collinear points, truncated JSON."""
    import copy
    import random

    track = _contour_track(tmp_path / "run", [20, 18, 14, 19])
    base = {
        "contours": [
            {"frame": t, "phase": p, "beat": 1, "points": _circle(r).tolist()}
            for t, p, r in ((0, "ED", 20), (2, "ES", 15), (3, None, 18))
        ]
    }
    values = [None, True, -1, 0, 1.5, "x", [], {}, [[1, 2]], 10**30, "ED"]
    values += [[[float("nan"), 1], [1, 2], [3, 4]], [[1, 1], [1, 1], [1, 1]]]
    values += [[[1e308, 1e308], [-1e308, 1e308], [0, -1e308]], [[0, 0, 5]] * 3]
    rng = random.Random(0)
    for _ in range(120):
        doc = copy.deepcopy(base)
        for _ in range(rng.randint(1, 3)):
            entry = rng.choice(doc["contours"])
            key = rng.choice(["frame", "points", "phase", "beat", "units"])
            entry[key] = rng.choice(values)
        if rng.random() < 0.1:
            doc["contours"] = rng.choice(values)
        text = json.dumps(doc)
        if rng.random() < 0.15:
            text = text[: rng.randint(0, len(text))]
        ref = tmp_path / "ref.json"
        ref.write_text(text)
        code, _, err = run(capsys, "score", str(track), "--reference", str(ref))
        assert code in (0, 2), err
        if code == 2:
            assert len(err.strip().splitlines()) == 1, err


def test_outlines_in_files_of_their_own_slicer_markups_and_tables(tmp_path, capsys):
    """What a user draws in 3D Slicer, one markups file a traced frame."""
    track = _contour_track(tmp_path / "run", [20, 18, 14])
    ras = _circle(18)  # modalmotion's world is RAS; Slicer writes LPS
    lps = ras * [-1.0, -1.0, 1.0]
    markups = {
        "markups": [
            {
                "type": "ClosedCurve",
                "coordinateSystem": "LPS",
                "controlPoints": [{"position": p.tolist()} for p in lps],
            }
        ]
    }
    (tmp_path / "f1.mrk.json").write_text(json.dumps(markups))
    rows = "x,y\n" + "\n".join(f"{x},{y}" for x, y, _ in _circle(14))
    (tmp_path / "f2.csv").write_text(rows)
    ref = _reference(
        tmp_path / "ref.json",
        [
            {"frame": 1, "phase": "ED", "path": "f1.mrk.json"},
            {"frame": 2, "phase": "ES", "path": "f2.csv"},
        ],
    )
    out = tmp_path / "s.json"
    code, _, err = run(
        capsys, "score", str(track), "--reference", str(ref), "--json", str(out)
    )
    assert code == 0, err
    s = json.loads(out.read_text())
    assert [round(r["dice"], 6) for r in s["frames"]] == [1.0, 1.0]
    assert s["frames"][0]["mean_distance_mm"] < 1e-9
    missing = _reference(tmp_path / "m.json", [{"frame": 1, "path": "nowhere.csv"}])
    code, _, err = run(capsys, "score", str(track), "--reference", str(missing))
    assert code == 2
    assert "outline file" in err
    assert "does not exist" in err


def test_references_far_off_or_unpaired_are_warned_and_both_lists_refused(
    tmp_path, capsys
):
    """Pixels taken for mm get a units hint, phases any spelling, one list a file.

    A reference outline at twice its mm coordinates (pixels of 0.5 mm) lies
    far from every frame the contour went: scored (Dice 0), with a warning
    naming the frame and the fix, in the JSON too. ED and ES that pair into
    no beat are warned of; "end-diastole" and "End Systole" are ED and ES.
    """
    track = _contour_track(tmp_path / "run", [20, 15])
    pixels = _circle(20, z=0) * 2.0
    ref = _reference(
        tmp_path / "px.json",
        [
            {"frame": 0, "phase": "end-diastole", "points": pixels.tolist()},
            {"frame": 1, "phase": "End Systole", "points": _circle(15).tolist()},
        ],
    )
    out = tmp_path / "scores.json"
    code, stdout, err = run(
        capsys, "score", str(track), "--reference", str(ref), "--json", str(out)
    )
    assert code == 0, err
    s = json.loads(out.read_text())
    assert s["frames"][0]["dice"] == 0.0
    assert [r["phase"] for r in s["frames"]] == ["ED", "ES"]
    assert len(s["beats"]) == 1
    (warning,) = s["warnings"]
    assert "frame 0 does not overlap" in warning
    assert "in pixels" in warning
    assert "warning:" in stdout
    assert "in pixels" in stdout
    # a lost track (frame 1 gone 100 mm off): Dice 0, but no units warning
    lost = _contour_track(tmp_path / "lost", [20, 15])
    data = dict(np.load(lost / "track.npz"))
    data["nodes"][1, :, 0] += 100.0
    save_npz(lost / "track.npz", **data)
    ref = _reference(
        tmp_path / "at.json", [{"frame": 1, "points": _circle(15).tolist()}]
    )
    code, stdout, err = run(
        capsys, "score", str(lost), "--reference", str(ref), "--json", str(out)
    )
    assert code == 0, err
    s = json.loads(out.read_text())
    assert s["frames"][0]["dice"] == 0.0
    assert s["warnings"] == []
    assert "warning" not in stdout
    # an ED and an ES of different beats: no beat, and it says so
    apart = _reference(
        tmp_path / "apart.json",
        [
            {"frame": 0, "phase": "ED", "beat": 1, "points": _circle(20).tolist()},
            {"frame": 1, "phase": "ES", "beat": 2, "points": _circle(15).tolist()},
        ],
    )
    code, stdout, err = run(capsys, "score", str(track), "--reference", str(apart))
    assert code == 0, err
    assert "pair into no beat" in stdout
    both = tmp_path / "both.json"
    entry = {"frame": 0, "points": _circle(20).tolist()}
    both.write_text(json.dumps({"contours": [entry], "masks": [entry]}))
    code, _, err = run(capsys, "score", str(track), "--reference", str(both))
    assert code == 2
    assert "both 'contours' and 'masks'" in err
    assert len(err.strip().splitlines()) == 1


def test_a_mask_apart_from_the_track_is_warned_of(tmp_path, capsys):
    """A mask of the image's grid whose region lies beyond everywhere tracked.

    The track's circle (centre 40, 50 mm) and a region traced at 80, 90 mm
    (another structure, or a mask shifted by another origin): scored, Dice 0,
    with a warning naming the frame and the affine; a mask on the track is
    not warned of.
    """
    pixel = 0.5
    affine = np.diag([pixel, pixel, 1.0, 1.0])
    track = _contour_track(tmp_path / "run", [20, 17])
    world = np.indices((240, 240)).transpose(1, 2, 0) * pixel
    entries = []
    for frame, centre in ((0, (40, 50)), (1, (80, 95))):
        region = np.hypot(world[..., 0] - centre[0], world[..., 1] - centre[1]) < 12
        nib.save(
            nib.Nifti1Image(region[:, :, None].astype(np.uint8), affine),
            tmp_path / f"m{frame}.nii.gz",
        )
        entries.append({"frame": frame, "path": f"m{frame}.nii.gz"})
    ref = tmp_path / "masks.json"
    ref.write_text(json.dumps({"masks": entries}))
    out = tmp_path / "s.json"
    code, stdout, err = run(
        capsys, "score", str(track), "--reference", str(ref), "--json", str(out)
    )
    assert code == 0, err
    s = json.loads(out.read_text())
    assert [r["dice"] > 0.5 for r in s["frames"]] == [True, False]
    (warning,) = s["warnings"]
    assert "the reference mask of frame 1 does not overlap the track" in warning
    assert "affine" in warning
    assert "warning:" in stdout
