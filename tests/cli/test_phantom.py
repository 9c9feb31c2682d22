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
