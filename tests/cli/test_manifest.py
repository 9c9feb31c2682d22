"""Bad manifests: one line naming the row and the column, exit 2, nothing written."""

import pytest
from clitools import run

from modalmotion.errors import InputError


@pytest.fixture
def files(tmp_path):
    for name in ("a.nii.gz", "a_mask.nii.gz", "b.nii.gz", "b_mask.nii.gz"):
        (tmp_path / name).write_bytes(b"not read before the manifest is checked")
    return tmp_path


def _batch(capsys, folder, text):
    manifest = folder / "m.csv"
    manifest.write_text(text)
    out = folder / "out"
    code, _stdout, err = run(capsys, "batch", str(manifest), "--out", str(out))
    assert not out.exists()  # nothing written
    return code, err


GOOD = "a,a.nii.gz,a_mask.nii.gz\nb,b.nii.gz,b_mask.nii.gz\n"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("id,mask\na,a_mask.nii.gz\n", "no 'sequence' column"),
        ("sequence,mask\na.nii.gz,a_mask.nii.gz\n", "no 'id' column"),
        (
            "id,sequence\na,a.nii.gz\n",
            "none of the columns mask, seed, contour or surface",
        ),
        (
            "id,sequence,mask,colour\na,a.nii.gz,a_mask.nii.gz,red\n",
            "unknown column 'colour'",
        ),
        (
            "id,sequence,mask\n" + GOOD + "a,b.nii.gz,b_mask.nii.gz\n",
            "line 4 (id 'a'), column 'id': the id repeats line 2",
        ),
        (
            "id,sequence,mask\na,a.nii.gz,missing.nii.gz\n",
            "line 2 (id 'a'), column 'mask'",
        ),
        ("id,sequence,mask\na,nope.nii.gz,a_mask.nii.gz\n", "column 'sequence'"),
        (
            'id,sequence,mask,seed\na,a.nii.gz,a_mask.nii.gz,"1,2,3"\n',
            "line 2 (id 'a'): mask and seed",
        ),
        (
            "id,sequence,mask,seed\na,a.nii.gz,,\n",
            "none of mask / seed / contour / surface",
        ),
        ("id,sequence,mask,modes\na,a.nii.gz,a_mask.nii.gz,many\n", "column 'modes'"),
        (
            "id,sequence,mask,valve_plane\na,a.nii.gz,a_mask.nii.gz,maybe\n",
            "'maybe' is not true or false",
        ),
        (
            "id,sequence,mask\n../up,a.nii.gz,a_mask.nii.gz\n",
            "not a usable folder name",
        ),
        ("id,sequence,mask\n", "no subject rows"),
        ("", "is empty"),
        ("id,sequence,mask\na,a.nii.gz,a_mask.nii.gz,extra\n", "line 2 has 4 fields"),
    ],
)
def test_bad_manifest_is_one_line_naming_row_and_column(capsys, files, text, expected):
    code, err = _batch(capsys, files, text)
    assert code == 2
    assert expected in err
    assert err.startswith("error: ")
    assert err.count("\n") == 1


def test_output_folder_holding_an_input_is_refused(capsys, files):
    (files / "a").mkdir()
    (files / "a" / "seq.nii.gz").write_bytes(b"x")
    manifest = files / "m.csv"
    manifest.write_text("id,sequence,mask\na,a/seq.nii.gz,a_mask.nii.gz\n")
    code, _, err = run(capsys, "batch", str(manifest), "--out", str(files))
    assert code == 2
    assert "lies inside the output folder" in err
    assert (files / "a" / "seq.nii.gz").read_bytes() == b"x"


def test_bad_batch_options_are_refused(capsys, files):
    manifest = files / "m.csv"
    manifest.write_text("id,sequence,mask\n" + GOOD)
    for argv, expected in (
        (["--workers", "0"], "--workers 0"),
        # before a cluster is started (it spawned processes until killed)
        (["--workers", "10000000"], "--workers 10000000 local worker processes"),
        (["--retries", "-1"], "--retries -1"),
        (["--retries", "9" * 400], "must be 0 to 100"),  # it hung the scheduler
        (["--cohort-modes", "0"], "--cohort-modes 0"),
    ):
        code, _, err = run(
            capsys, "batch", str(manifest), "--out", str(files / "o"), *argv
        )
        assert code == 2
        assert expected in err
        assert not (files / "o").exists()


def test_unreachable_scheduler_leaves_nothing_behind(capsys, files):
    manifest = files / "m.csv"
    manifest.write_text("id,sequence,mask\n" + GOOD)
    out = files / "o"
    code, _, err = run(
        capsys, "batch", str(manifest), "--out", str(out), "--scheduler", "nowhere"
    )
    assert code == 2
    assert "cannot reach a Dask scheduler" in err
    assert not out.exists()


def test_a_label_column_chooses_each_subjects_label(files):
    """A cohort of label maps (CAMUS: 1 the cavity; ACDC: 3): a ``label`` column."""
    from modalmotion.cli.manifest import read_manifest

    manifest = files / "m.csv"
    manifest.write_text(
        "id,sequence,mask,label\na,a.nii.gz,a_mask.nii.gz,1\nb,b.nii.gz,b_mask.nii.gz,\n"
    )
    subjects = read_manifest(manifest, {"label": "3"}, {"label": None})
    assert [s.options["label"] for s in subjects] == ["1", "3"]


def test_start_frame_and_both_ways_columns_are_each_subjects(files):
    """Each subject traced at its own end-diastole, some tracked back to frame 0."""
    from modalmotion.cli.manifest import read_manifest

    manifest = files / "m.csv"
    manifest.write_text(
        "id,sequence,mask,start_frame,both_ways\n"
        "a,a.nii.gz,a_mask.nii.gz,3,true\nb,b.nii.gz,b_mask.nii.gz,,\n"
    )
    subjects = read_manifest(manifest, {}, {"start_frame": None})
    assert [s.options.get("start_frame") for s in subjects] == [3, None]
    assert [s.options.get("both_ways", False) for s in subjects] == [True, False]
    manifest.write_text(
        "id,sequence,mask,both_ways\na,a.nii.gz,a_mask.nii.gz,sometimes\n"
    )
    with pytest.raises(InputError, match="'sometimes' is not true or false"):
        read_manifest(manifest, {}, {})
