import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from clitools import run
from numpy.testing import assert_allclose, assert_array_equal

from modalmotion import Lattice
from modalmotion.cli.main import main


def test_modes_json(capsys):
    code, out, err = run(
        capsys,
        "modes",
        "--topology",
        "cylinder",
        "--shape",
        "7x9",
        "--stiffness",
        "1.0,2.0",
        "--count",
        "20",
        "--json",
    )
    assert code == 0, err
    data = json.loads(out)
    ref = Lattice.cylinder(7, 9, stiffness=(1.0, 2.0)).lowest_modes(20)
    assert_allclose(data["omega2"], ref.omega2)
    assert_allclose(data["omega"], ref.omega)
    assert data["wavenumbers"] == ref.wavenumbers.tolist()
    assert data["multiplicity"] == ref.multiplicity.tolist()
    assert data["omega2"] == sorted(data["omega2"])


def test_modes_table_and_save(capsys, tmp_path):
    path = tmp_path / "modes.npz"
    code, out, _ = run(
        capsys,
        "modes",
        "--topology",
        "volume",
        "--shape",
        "4,5,6",
        "--closed",
        "0,1,1",
        "--count",
        "7",
        "--save",
        str(path),
    )
    assert code == 0
    assert "lowest 7 modes of the volume 4x5x6" in out
    with np.load(path) as f:
        assert set(f.files) >= {"omega2", "vectors", "wavenumbers", "shape", "closed"}
        ref = Lattice.volume(4, 5, 6, closed=(False, True, True)).lowest_modes(7)
        assert_allclose(f["vectors"], ref.vectors)
        assert f["vectors"].shape == (120, 7)
        assert_array_equal(f["shape"], [4, 5, 6])
        assert_array_equal(f["closed"], [False, True, True])
    assert not list(tmp_path.glob(".*tmp*"))


def test_modes_note_when_count_cuts_a_cluster(capsys):
    code, out, _ = run(
        capsys, "modes", "--topology", "torus", "--shape", "8x8", "--count", "3"
    )
    assert code == 0
    assert "4-fold degenerate cluster" in out


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--save", "m.npz"], "--save: vectors of 1000000000000000 x 1000000 float64"),
        (["--json"], "--json for 1000000 modes would need 381.5 MiB"),
        ([], "the 1000000 lowest modes of 1000000000000000 nodes would need 91.6 MiB"),
    ],
)
def test_modes_that_would_not_fit_in_memory_are_refused_before_the_search(
    capsys, tmp_path, monkeypatch, extra, message
):
    import modalmotion.core._validate as validate
    from modalmotion.core import ordering

    monkeypatch.setattr(validate, "available_memory", lambda: 64 * 2**20)
    monkeypatch.setattr(ordering, "_lowest_sums", lambda *a: pytest.fail("searched"))
    monkeypatch.chdir(tmp_path)
    code, _, err = run(
        capsys, "modes", "--topology", "volume", "--shape", "100000x100000x100000",
        "--closed", "0,0,1", "--count", "1000000", *extra,
    )  # fmt: skip
    assert code == 2
    assert err.count("\n") == 1
    assert message in err
    assert "more than the 64.0 MiB of memory available" in err
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--topology", "sphere", "--shape", "7"], "--topology 'sphere' is unknown"),
        (["--topology", "plane", "--shape", "7x0"], "size 0 is below 1"),
        (["--topology", "plane", "--shape", "7x2.5"], "'2.5' is not an integer"),
        (
            ["--topology", "plane", "--shape", "7"],
            "has 1 axes, but topology 'plane' needs 2",
        ),
        (
            ["--topology", "plane", "--shape", "3x3", "--count", "10"],
            "--count 10 is outside 1..9",
        ),
        (
            ["--topology", "plane", "--shape", "3x3", "--count", "0"],
            "--count 0 is outside 1..9",
        ),
        (
            ["--topology", "plane", "--shape", "3x3", "--stiffness", "-1"],
            "'-1' must be a finite",
        ),
        (
            ["--topology", "plane", "--shape", "3x3", "--mass", "nan"],
            "'nan' must be a finite",
        ),
        (
            ["--topology", "plane", "--shape", "3x3", "--closed", "0,1"],
            "--closed is only for",
        ),
        (["--topology", "volume", "--shape", "3x3x3"], "needs --closed"),
        (
            ["--topology", "volume", "--shape", "3x3x3", "--closed", "0,2,1"],
            "'2' is not 0 or 1",
        ),
    ],
)
def test_bad_input_is_one_line_exit_2(capsys, argv, message):
    if "--count" not in argv:
        argv = [*argv, "--count", "1"]
    code, out, err = run(capsys, "modes", *argv)
    assert code == 2
    assert out == ""
    assert err.count("\n") == 1
    assert err.startswith("error: ")
    assert message in err


def test_no_traceback_from_the_installed_command():
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "modalmotion.cli",
            "modes",
            "--topology",
            "plane",
            "--shape",
            "0x3",
            "--count",
            "1",
        ],
        capture_output=True,
        encoding="utf-8",
        check=False,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert proc.stderr.strip().startswith("error: --shape '0x3'")


def test_memory_refusal(capsys, tmp_path):
    code, _, err = run(
        capsys,
        "modes",
        "--topology",
        "plane",
        "--shape",
        "100000x100000",
        "--count",
        "1000",
        "--save",
        str(tmp_path / "m.npz"),
    )
    assert code == 2
    assert "would need 72.8 TiB" in err
    assert not (tmp_path / "m.npz").exists()


def test_a_phantom_cohort_beyond_the_disk_is_refused_before_drawing(capsys, tmp_path):
    # 10^12 subjects: drawing their parameters alone ran for minutes
    out = tmp_path / "cohort"
    code, _, err = run(
        capsys, "phantom", "cohort", "--n", str(10**12), "--out", str(out)
    )
    assert code == 2
    assert "a cohort of 1000000000000 phantoms" in err
    assert "of disk, more than the" in err
    assert not out.exists()


def test_transform(capsys, tmp_path):
    lat = Lattice.torus(6, 8)
    U = np.random.default_rng(0).standard_normal((48, 3))
    field, out = tmp_path / "u.npy", tmp_path / "c.npy"
    np.save(field, U)
    code, stdout, err = run(
        capsys,
        "transform",
        str(field),
        "--topology",
        "torus",
        "--shape",
        "6x8",
        "--count",
        "10",
        "--out",
        str(out),
        "--json",
    )
    assert code == 0, err
    data = json.loads(stdout)
    modes = lat.lowest_modes(10)
    assert_allclose(np.load(out), modes.project(U))
    R = modes.reconstruct(modes.project(U))
    assert data["relative_error"] == pytest.approx(
        np.linalg.norm(U - R) / np.linalg.norm(U)
    )
    code, stdout, _ = run(
        capsys,
        "transform",
        str(field),
        "--topology",
        "torus",
        "--shape",
        "6x8",
        "--count",
        "10",
    )
    assert "relative reconstruction error with 10 modes" in stdout


def test_transform_bad_files(capsys, tmp_path):
    field = tmp_path / "u.npy"
    np.save(field, np.zeros((5, 3)))
    base = ["--topology", "torus", "--shape", "6x8", "--count", "3"]
    code, _, err = run(capsys, "transform", str(field), *base)
    assert code == 2
    assert "does not match the lattice's (48, C)" in err
    code, _, err = run(capsys, "transform", str(tmp_path / "missing.npy"), *base)
    assert code == 2
    assert "does not exist" in err
    code, _, err = run(capsys, "transform", str(field), *base, "--out", str(field))
    assert code == 2
    assert "is also an input" in err
    assert np.load(field).shape == (5, 3)  # input untouched
    (tmp_path / "junk.npy").write_bytes(b"not numpy")
    code, _, err = run(capsys, "transform", str(tmp_path / "junk.npy"), *base)
    assert code == 2
    assert "has a damaged .npy header" in err
    # a header that claims more than memory: refused before any allocation
    huge = tmp_path / "huge.npy"
    with huge.open("wb") as f:
        np.lib.format.write_array_header_1_0(
            f, {"descr": "<f8", "fortran_order": False, "shape": (300_000_000_000, 3)}
        )
    code, _, err = run(capsys, "transform", str(huge), *base)
    assert code == 2
    assert "would need" in err


def test_dispersion(capsys, tmp_path):
    png = tmp_path / "curve.png"
    code, out, _ = run(
        capsys,
        "dispersion",
        "--topology",
        "closed-chain",
        "--shape",
        "6",
        "--out",
        str(png),
        "--json",
    )
    assert code == 0
    data = json.loads(out)
    assert len(data["axes"][0]["k_modes"]) == 6
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("sub", ["modes", "dispersion", "transform", "demo"])
def test_help_on_every_subcommand(capsys, sub):
    with pytest.raises(SystemExit) as exc:
        main([sub, "--help"])
    assert exc.value.code == 0
    assert "usage: modalmotion" in capsys.readouterr().out


@pytest.mark.slow
def test_demo_quick(capsys, tmp_path):
    code, out, _ = run(capsys, "demo", "--out", str(tmp_path / "d"), "--quick")
    assert code == 0
    # the terminal names the real clip's scores, as the summary holds them
    assert "real echo clip" in out
    summary = json.loads((tmp_path / "d" / "summary.json").read_text())
    for name, info in summary["modes"].items():
        assert info["max_abs_error_vs_numeric"] < 1e-10, name
    for name in summary["files"]:
        assert (tmp_path / "d" / name).exists()
    # the report page reads like a report: words and units, no raw floats
    page = (tmp_path / "d" / "index.html").read_text()
    assert "ejection fraction, tracked" in page
    assert "ejection_fraction_percent" not in page
    assert not re.search(r"\d\.\d{8,}", page.split("<script")[0])
    assert "echo_contours.png" in page
    # the quick clip's traced frames scored as 'modalmotion score' does
    echo = summary["echo"]
    assert [r["frame"] for r in echo["against_manual"]] == [22, 30]
    assert min(r["dice"] for r in echo["against_manual"]) > 0.85
    assert [b["beat"] for b in echo["fac_against_manual"]] == [1]
    low = min(r["dice"] for r in echo["against_manual"])
    assert f"min Dice {low:.3f}" in " ".join(out.split())
    assert "modalmotion score" in page
    # the cohort: 6 subjects tracked on the local Dask cluster, in the report
    cohort = summary["cohort"]
    assert len(cohort["subjects"]) == 6
    assert all(s["status"] != "failed" for s in cohort["subjects"])
    for s in cohort["subjects"]:
        assert (
            abs(s["ejection_fraction_percent"] - s["true_ejection_fraction_percent"])
            < 6
        )
    assert "Phantom cohort on a Dask cluster" in page
    assert "cohort_batch/cohort/cohort.png" in page


EXAMPLES = __import__("pathlib").Path(__file__).resolve().parents[2] / "examples"


def test_dispersion_couplings_all_k_json(capsys):
    code, out, err = run(
        capsys,
        "dispersion",
        "--couplings",
        str(EXAMPLES / "simple_cubic.json"),
        "--cells",
        "4x4x4",
        "--all-k",
        "--json",
    )
    assert code == 0, err
    data = json.loads(out)
    assert len(data["kpoints"]) == 64
    assert all(len(w) == 3 and w == sorted(w) for w in data["omega2"])
    from modalmotion.core.dynmat import allowed_kpoints, bands
    from modalmotion.io.couplings import load_couplings

    ref = bands(
        load_couplings(EXAMPLES / "simple_cubic.json"), allowed_kpoints((4, 4, 4))
    )
    assert_allclose(data["omega2"], ref.omega2)


def test_dispersion_couplings_path_plot(capsys, tmp_path):
    png = tmp_path / "b.png"
    code, out, _ = run(
        capsys,
        "dispersion",
        "--couplings",
        str(EXAMPLES / "bcc.json"),
        "--path",
        "G-H-N-G-P-H",
        "--out",
        str(png),
    )
    assert code == 0
    assert "branches along G-H-N-G-P-H" in out
    assert png.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--path", "G-Q"], "unknown points ['Q']"),
        (["--all-k"], "--all-k needs --cells"),
        (
            ["--all-k", "--cells", "4x4"],
            "has 2 counts for a lattice with 3 primitive vectors",
        ),
        ([], "give exactly one of --path"),
        (["--path", "G-X", "--topology", "plane"], "not both"),
    ],
)
def test_dispersion_couplings_bad_input(capsys, argv, message):
    code, _, err = run(
        capsys, "dispersion", "--couplings", str(EXAMPLES / "simple_cubic.json"), *argv
    )
    assert code == 2
    assert message in err


def test_coupling_file_errors(capsys, tmp_path):
    bad = tmp_path / "c.json"
    bad.write_text(
        json.dumps(
            {
                "primitive_vectors": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
                "couplings": [
                    {"offset": [1, 0, 0], "block": [[1, 2, 0], [0, 1, 0], [0, 0, 1]]}
                ],
            }
        )
    )
    code, _, err = run(capsys, "dispersion", "--couplings", str(bad), "--path", "G-X")
    assert code == 2
    assert "block at offset [1, 0, 0] is not symmetric" in err
    bad.write_text("{not json")
    code, _, err = run(capsys, "dispersion", "--couplings", str(bad), "--path", "G-X")
    assert code == 2
    assert "is not valid JSON" in err
    bad.write_text(json.dumps({"couplings": []}))
    code, _, err = run(capsys, "dispersion", "--couplings", str(bad), "--path", "G-X")
    assert "lacks primitive_vectors" in err


def test_outputs_never_replace_their_inputs_or_special_files(capsys, tmp_path):
    import shutil

    couplings = tmp_path / "c.json"
    shutil.copy(Path(__file__).parents[2] / "examples" / "simple_cubic.json", couplings)
    before = couplings.read_bytes()
    link = tmp_path / "link.png"
    link.symlink_to(couplings)
    for out in (couplings, link):
        code, _, err = run(
            capsys,
            "dispersion",
            "--couplings",
            str(couplings),
            "--path",
            "G-X-M-G",
            "--out",
            str(out),
        )
        assert code == 2
        assert "is also an input" in err
    assert couplings.read_bytes() == before
    fifo = tmp_path / "pipe.png"
    os.mkfifo(fifo)
    code, _, err = run(
        capsys,
        "dispersion",
        "--topology",
        "closed-chain",
        "--shape",
        "6",
        "--out",
        str(fifo),
    )
    assert code == 2
    assert "not a regular file (a FIFO)" in err


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--seed", "-1"], "--seed -1 must be 0 or more"),
        (["--size", "100000"], "more than the"),
    ],
)
def test_phantom_bad_input_is_one_line(capsys, tmp_path, extra, message):
    code, _, err = run(
        capsys, "phantom", "heart", "--out", str(tmp_path / "s.nii.gz"), *extra
    )
    assert code == 2
    assert message in err
    assert len(err.strip().splitlines()) == 1
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize(
    ("argv", "name"),
    [
        (["modes", "--topology", "plane", "--shape", "8,8", "--count", "4", "--save"],
         "out.npz"),
        (["dispersion", "--topology", "chain", "--shape", "16", "--out"], "out.png"),
    ],
    ids=["modes --save", "dispersion --out"],
)  # fmt: skip
def test_an_output_file_in_a_missing_folder_is_refused_before_the_work(
    capsys, tmp_path, monkeypatch, argv, name
):
    """One line naming the folder, before the modes are computed (was after)."""
    from modalmotion.core import Lattice

    monkeypatch.setattr(
        Lattice, "lowest_modes", lambda *a, **k: pytest.fail("computed first")
    )
    target = tmp_path / "missing" / name
    code, _, err = run(capsys, *argv, str(target))
    assert code == 2
    assert err.count("\n") == 1
    assert "does not exist; create it first" in err


@pytest.mark.parametrize(
    ("argv", "flag", "written"),
    [
        (["modes", "--topology", "plane", "--shape", "8,8", "--count", "4", "--save"],
         "--save", ".npz"),
        (["dispersion", "--topology", "open-chain", "--shape", "16", "--out"], "--out",
         ".png"),
        (["transform", "FIELD", "--topology", "open-chain", "--shape", "5",
          "--count", "3", "--out"], "--out", ".npy"),
        (["simulate", "--topology", "plane", "--shape", "8x8", "--modes", "4",
          "--force", "4,4:0,0,1", "--dt", "0.25", "--steps", "2", "--out"], "--out",
         ".npz"),
    ],
    ids=["modes --save", "dispersion --out", "transform --out", "simulate --out"],
)  # fmt: skip
def test_an_output_named_for_another_kind_of_file_is_refused(
    capsys, tmp_path, argv, flag, written
):
    """A PNG written into summary.json, an archive into a .png: refused, kept."""
    field = tmp_path / "u.npy"
    np.save(field, np.arange(15.0).reshape(5, 3))
    target = tmp_path / "summary.json"
    target.write_text("{}")
    argv = [str(field) if a == "FIELD" else a for a in argv]
    code, _, err = run(capsys, *argv, str(target))
    assert code == 2
    assert err.count("\n") == 1
    assert f"{flag} {str(target)!r} must be a {written} file name" in err
    assert target.read_text() == "{}"
    code, _, err = run(capsys, *argv, str(tmp_path / f"ok{written.upper()}"))
    assert code == 0, err  # the suffix in any case


@pytest.mark.parametrize("where", ["output", "input"])
def test_a_name_longer_than_the_file_system_allows_is_one_line(capsys, tmp_path, where):
    """A 300-character file name: an OSError traceback from ``view --html`` before."""
    long = "x" * 300
    field = tmp_path / "field.npy"
    np.save(field, np.zeros((4, 3)))
    given = str(tmp_path / f"{long}.npy") if where == "input" else str(field)
    out = (
        str(tmp_path / f"{long}.npy") if where == "output" else str(tmp_path / "c.npy")
    )
    argv = ["transform", given, "--topology", "open-chain", "--shape", "4"]
    code, _, err = run(capsys, *argv, "--count", "2", "--out", out)
    assert code == 2
    assert err.startswith("error: ")
    assert "longer than the file system allows" in err
    assert err.count("\n") == 1
