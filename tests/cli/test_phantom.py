import numpy as np
import pytest

from modalmotion.cli.main import main
from modalmotion.io.images import load_volume, open_sequence


def test_phantom_heart_writes_sequence_mask_and_truth(capsys, tmp_path):
    out = tmp_path / "seq.nii.gz"
    code = main(
        ["phantom", "heart", "--out", str(out), "--frames", "4", "--size", "32"]
    )
    text = capsys.readouterr().out
    assert code == 0
    assert "ejection fraction" in text
    seq = open_sequence(out)
    assert seq.shape == (32, 32, 32)
    assert seq.n_frames == 4
    assert seq.frame_duration == pytest.approx(0.2)
    mask, affine = load_volume(tmp_path / "seq_mask0.nii.gz")
    assert mask.sum() > 0
    np.testing.assert_allclose(affine, seq.affine)
    with np.load(tmp_path / "seq_truth.npz") as truth:
        assert truth["volumes_ml"].shape == (4,)
        assert truth["endocardium"].shape == (4, 24, 48, 3)
        assert truth["trajectories"].shape == (4, 500, 3)
        assert float(truth["param_ef"]) == pytest.approx(0.6)


def test_phantom_bad_output_name(capsys, tmp_path):
    code = main(["phantom", "heart", "--out", str(tmp_path / "seq.png")])
    assert code == 2
    assert "must end in .nii.gz or .nii" in capsys.readouterr().err


def test_phantom_echo_tracked_from_the_command_line(tmp_path, capsys):
    """The echo phantom, then track --contour START --valve-plane --preset echo."""
    import json

    import numpy as np

    from modalmotion.cli.main import main

    seq = tmp_path / "echo.nii.gz"
    args = ["--frames", "12", "--beats", "1", "--pixel", "0.8", "--seed", "4"]
    assert main(["phantom", "echo", "--out", str(seq), *args]) == 0
    start = tmp_path / "echo_start.json"
    truth = np.load(tmp_path / "echo_truth.npz")
    assert "--contour" in capsys.readouterr().out
    run = tmp_path / "run"
    code = main(
        [
            *("track", str(seq), "--contour", str(start), "--valve-plane"),
            *("--preset", "echo", "--out", str(run), "--quiet"),
        ]
    )
    assert code == 0
    summary = json.loads((run / "summary.json").read_text())
    areas = np.array(summary["areas_mm2"])
    np.testing.assert_allclose(areas, truth["areas_mm2"], rtol=0.06)
    true_fac = 100 * (1 - truth["areas_mm2"].min() / truth["areas_mm2"].max())
    assert summary["fractional_area_change_percent"] == pytest.approx(true_fac, abs=3)
    assert summary["reliable"]


def test_phantom_echo_bad_input_is_one_line(tmp_path, capsys):
    from modalmotion.cli.main import main

    code = main(
        ["phantom", "echo", "--out", str(tmp_path / "e.nii.gz"), "--pixel", "0"]
    )
    assert code == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ")
    assert "pixel" in err
    assert "Traceback" not in err


@pytest.mark.parametrize("kind", ["heart", "echo"])
@pytest.mark.parametrize("where", ["a folder refusing files", "a missing folder"])
def test_an_output_that_cannot_be_written_is_refused_before_drawing(
    capsys, tmp_path, monkeypatch, kind, where
):
    """One line, exit 2, before any frame is drawn (was an error after them all)."""
    import os

    import modalmotion.cli.phantom as phantom_cli
    import modalmotion.io.atomic as atomic

    folder = tmp_path / ("refusing" if where.startswith("a folder") else "missing")
    if where.startswith("a folder"):
        folder.mkdir()
        real_open = os.open

        def refusing_open(path, *args, **kwargs):  # a read-only file system
            if os.path.dirname(os.fspath(path)) == str(folder):
                raise OSError(30, "Read-only file system")
            return real_open(path, *args, **kwargs)

        monkeypatch.setattr(atomic.os, "open", refusing_open)
    for name in ("heart_phantom", "HeartPhantom"):
        monkeypatch.setattr(
            phantom_cli, name, lambda *a, **k: pytest.fail("drawn before the check")
        )
    monkeypatch.setattr(
        "modalmotion.imaging.echo_phantom",
        lambda *a, **k: pytest.fail("drawn before the check"),
    )
    args = ["phantom", kind, "--out", str(folder / "seq.nii.gz")]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert "Traceback" not in err
    assert ("Read-only" if where.startswith("a folder") else "does not exist") in err
    if folder.exists():
        assert list(folder.iterdir()) == []  # no temporary left behind


def test_piped_output_has_no_empty_line_where_the_progress_bar_was(tmp_path):
    """Off a terminal rich draws no bar, but it left an empty first line."""
    import subprocess
    import sys

    out = tmp_path / "seq.nii.gz"
    argv = ["phantom", "heart", "--out", str(out), "--size", "24", "--frames", "3"]
    done = subprocess.run(
        [sys.executable, "-m", "modalmotion.cli", *argv],
        capture_output=True,
        encoding="utf-8",
        check=True,
    )
    assert done.stdout.splitlines()[0].strip(), done.stdout
