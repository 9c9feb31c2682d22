"""``batch``, ``cohort`` and ``phantom cohort``: real Dask processes, real files.

The batch runs in a subprocess (as a user runs it) on a real
``distributed.LocalCluster`` or on a ``dask scheduler`` and ``dask worker``
processes started here, all bound to 127.0.0.1.
"""

import csv
import fcntl
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from clitools import run

pytestmark = pytest.mark.slow

BIN = Path(sys.executable).parent


def _modalmotion(*argv, **kw):
    return subprocess.run(
        [sys.executable, "-m", "modalmotion.cli", *argv],
        capture_output=True,
        encoding="utf-8",
        timeout=600,
        **kw,
    )


def _rows(path):
    with open(path, newline="", encoding="utf-8") as f:
        return {r["id"]: r for r in csv.DictReader(f)}


@pytest.fixture(scope="module")
def cohort(tmp_path_factory):
    """A 6-subject phantom cohort (32^3-ish, 6-12 frames) with its manifest."""
    folder = tmp_path_factory.mktemp("cohort") / "c"
    r = _modalmotion(
        "phantom",
        "cohort",
        "--n",
        "6",
        "--size",
        "32",
        "--frames",
        "8",
        "--out",
        str(folder),
    )
    assert r.returncode == 0, r.stderr
    return folder


def _copy(cohort, tmp_path):
    dst = tmp_path / "c"
    shutil.copytree(cohort, dst)
    return dst


def test_phantom_cohort_writes_varied_subjects_truth_and_manifest(cohort):
    truth = _rows(cohort / "truth.csv")
    manifest = _rows(cohort / "manifest.csv")
    assert (
        sorted(truth) == sorted(manifest) == [f"subject-{i:03d}" for i in range(1, 7)]
    )
    ef = [float(r["ejection_fraction_percent"]) for r in truth.values()]
    edv = [float(r["edv_ml"]) for r in truth.values()]
    assert 28 <= min(ef)
    assert max(ef) <= 72
    assert np.ptp(ef) > 15
    assert 78 <= min(edv)
    assert max(edv) <= 202
    assert np.ptp(edv) > 40
    assert len({r["voxel_mm"] for r in truth.values()}) == 6
    assert len({r["frames"] for r in truth.values()}) > 1
    assert sum(int(r["realistic"]) for r in truth.values()) == 1
    for r in manifest.values():
        assert (cohort / r["sequence"]).is_file()
        assert (cohort / r["mask"]).is_file()
    assert not list(cohort.parent.glob(".*partial*"))


def test_a_truncated_subject_fails_alone_and_the_others_equal_single_runs(
    cohort, tmp_path, capsys
):
    c = _copy(cohort, tmp_path)
    bad = c / "subject-003.nii.gz"
    with open(bad, "r+b") as f:
        f.truncate(bad.stat().st_size // 2)
    out = tmp_path / "b"
    r = _modalmotion(
        "batch", str(c / "manifest.csv"), "--out", str(out), "--workers", "2"
    )
    assert r.returncode == 1, r.stdout + r.stderr
    rows = _rows(out / "cohort.csv")
    assert rows["subject-003"]["status"] == "failed"
    assert "truncated" in rows["subject-003"]["error"]
    assert not (out / "subject-003").exists()
    ok = [i for i, row in rows.items() if row["status"] != "failed"]
    assert len(ok) == 5
    workers = {rows[i]["worker"] for i in ok}
    assert all(w.startswith("tcp://127.0.0.1:") for w in workers)
    # each subject's EF equals a single 'track' run of the same subject
    for sid in ok[:2]:
        single = tmp_path / f"single-{sid}"
        code, _, err = run(
            capsys,
            "track",
            str(c / f"{sid}.nii.gz"),
            "--mask",
            str(c / f"{sid}_mask0.nii.gz"),
            "--valve-plane",
            "--out",
            str(single),
            "--quiet",
        )
        assert code == 0, err
        want = json.loads((single / "summary.json").read_text())
        got = json.loads((out / sid / "summary.json").read_text())
        assert got["ejection_fraction_percent"] == want["ejection_fraction_percent"]
        assert float(rows[sid]["ejection_fraction_percent"]) == pytest.approx(
            want["ejection_fraction_percent"], abs=1e-4
        )
        assert (out / sid / "analysis.npz").is_file()
    # Parquet holds the same table
    import pyarrow.parquet as pq

    table = pq.read_table(out / "cohort.parquet").to_pylist()
    assert [t["id"] for t in table] == list(rows)
    assert table[2]["status"] == "failed"
    assert table[2]["edv_ml"] is None
    # the cohort analysis ran on the 5 tracked subjects
    summary = json.loads((out / "cohort" / "cohort.json").read_text())
    assert summary["subjects"] == 5
    for name in (
        "scores.csv",
        "cohort.png",
        "mean_motion.glb",
        "mean_motion.html",
        "mode1_minus_2sd.html",
        "mode1_plus_2sd.mmscene",
    ):
        assert (out / "cohort" / name).stat().st_size > 0
    # a rerun skips every complete subject, retries the failed one (still failed)
    stamp = (out / "subject-001" / "subject.json").stat().st_mtime_ns
    r = _modalmotion(
        "batch", str(c / "manifest.csv"), "--out", str(out), "--workers", "3"
    )
    assert r.returncode == 1
    assert "5 of 6 subjects already complete" in r.stdout
    assert "on a local cluster of 1 workers" in r.stdout  # one subject to do
    assert (out / "subject-001" / "subject.json").stat().st_mtime_ns == stamp


def _wait_for(predicate, timeout=300):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.2)
    return False


def _complete(out):
    return sorted(p.parent.name for p in out.glob("*/subject.json"))


def test_interrupted_batch_keeps_what_is_done_and_a_rerun_does_the_rest(
    cohort, tmp_path
):
    out = tmp_path / "b"
    argv = [
        sys.executable,
        "-m",
        "modalmotion.cli",
        "batch",
        str(cohort / "manifest.csv"),
        "--out",
        str(out),
        "--workers",
        "1",
        "--no-cohort",
    ]
    proc = subprocess.Popen(
        argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, encoding="utf-8"
    )
    try:
        assert _wait_for(lambda: len(_complete(out)) >= 2)
        proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == 130, stdout + stderr
    assert "interrupted" in stdout
    done = _complete(out)
    assert 2 <= len(done) < 6
    assert set(_rows(out / "cohort.csv")) == set(done)
    stamps = {d: (out / d / "subject.json").stat().st_mtime_ns for d in done}
    r = _modalmotion(
        "batch",
        str(cohort / "manifest.csv"),
        "--out",
        str(out),
        "--workers",
        "1",
        "--no-cohort",
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"{len(done)} of 6 subjects already complete" in r.stdout
    assert {d: (out / d / "subject.json").stat().st_mtime_ns for d in done} == stamps
    assert len(_complete(out)) == 6
    assert len(_rows(out / "cohort.csv")) == 6
    assert not (out / ".partial").exists() or not list((out / ".partial").iterdir())


def test_a_worker_killed_mid_batch_has_its_subjects_rerun_elsewhere(cohort, tmp_path):
    scheduler_file = tmp_path / "scheduler.json"
    env = {**os.environ, "DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": "3"}
    procs = [
        subprocess.Popen(
            [
                str(BIN / "dask"),
                "scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                "0",
                "--no-dashboard",
                "--scheduler-file",
                str(scheduler_file),
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            env=env,
        )
    ]
    try:
        assert _wait_for(scheduler_file.is_file, 60)
        procs.extend(
            subprocess.Popen(
                [
                    str(BIN / "dask"),
                    "worker",
                    "--scheduler-file",
                    str(scheduler_file),
                    "--nthreads",
                    "1",
                    "--no-nanny",
                    "--host",
                    "127.0.0.1",
                    "--no-dashboard",
                ],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
                env=env,
            )
            for _ in range(2)
        )
        out = tmp_path / "b"
        batch = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "modalmotion.cli",
                "batch",
                str(cohort / "manifest.csv"),
                "--out",
                str(out),
                "--scheduler",
                str(scheduler_file),
                "--no-cohort",
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            encoding="utf-8",
        )
        procs.append(batch)
        # kill one worker (by its PID) once the batch is under way
        assert _wait_for(lambda: len(_complete(out)) >= 1)
        assert batch.poll() is None
        os.kill(procs[1].pid, signal.SIGKILL)
        stdout, stderr = batch.communicate(timeout=300)
        assert batch.returncode == 0, stdout + stderr
        rows = _rows(out / "cohort.csv")
        assert len(rows) == 6
        assert all(r["status"] != "failed" for r in rows.values())
        assert len(_complete(out)) == 6
    finally:
        for p in procs:
            p.kill()
            p.wait()


def test_two_batches_never_write_one_folder(cohort, tmp_path):
    out = tmp_path / "b"
    out.mkdir()
    with open(out / ".lock", "a+") as f:
        fcntl.lockf(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        f.write("pid 1 on elsewhere\n")
        f.flush()
        r = _modalmotion("batch", str(cohort / "manifest.csv"), "--out", str(out))
    assert r.returncode == 2
    assert "another batch" in r.stderr
    assert "Traceback" not in r.stderr
    assert sorted(p.name for p in out.iterdir()) == [".lock"]


def test_cohort_atlas_of_24_phantom_subjects_follows_their_true_ef(tmp_path):
    # a seed the benchmark does not report (0-2 there)
    folder, out = tmp_path / "c", tmp_path / "b"
    r = _modalmotion(
        "phantom", "cohort", "--n", "24", "--seed", "7", "--out", str(folder)
    )
    assert r.returncode == 0, r.stderr
    r = _modalmotion(
        "batch", str(folder / "manifest.csv"), "--out", str(out), "--workers", "2"
    )
    assert r.returncode == 0, r.stdout + r.stderr
    truth = _rows(folder / "truth.csv")
    scores = _rows(out / "cohort" / "scores.csv")
    ids = sorted(scores)
    assert len(ids) == 24
    ef = np.array([float(truth[i]["ejection_fraction_percent"]) for i in ids])
    pc1 = np.array([float(scores[i]["score_1_mm"]) for i in ids])
    assert abs(np.corrcoef(pc1, ef)[0, 1]) >= 0.9
    summary = json.loads((out / "cohort" / "cohort.json").read_text())
    assert abs(summary["mean_motion_metric"] - summary["subjects_mean_metric"]) <= 3
    assert abs(summary["subjects_mean_metric"] - ef.mean()) <= 3
    # mode 1 at -2 / +2 SD spans the cohort's EF range
    lo, hi = sorted(
        [summary["mode1_minus_2sd_metric"], summary["mode1_plus_2sd_metric"]]
    )
    assert lo < ef.min() + 10
    assert hi > ef.max() - 10
    with np.load(out / "cohort" / "model.npz") as model:
        assert model["amplitudes"].shape == (24, 20, 30, 3)


def test_cohort_command_refuses_a_folder_it_cannot_read(tmp_path, capsys):
    code, _, err = run(capsys, "cohort", str(tmp_path))
    assert code == 2
    assert "has no cohort.csv" in err
    (tmp_path / "cohort.csv").write_text("id,status\na,ok\n")
    code, _, err = run(capsys, "cohort", str(tmp_path))
    assert code == 2
    assert "a/track.npz' does not exist" in err
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "track.npz").write_bytes(b"PK\x03\x04 truncated")
    code, _, err = run(capsys, "cohort", str(tmp_path))
    assert code == 2
    assert "is not a track file (not a .npz archive)" in err  # numpy: "pickled"


def test_batch_masks_reach_each_subjects_track(cohort, tmp_path):
    """``batch --masks``: the option reaches each subject's track (on a worker).

    The subject's task is run here as a worker runs it (``track_subject``),
    from the manifest read with the batch's options.
    """
    from modalmotion.cli.batch import _fingerprint, track_defaults, track_subject
    from modalmotion.cli.manifest import read_manifest

    subjects = read_manifest(cohort / "manifest.csv", {"masks": True}, track_defaults())
    subject = subjects[0]
    assert subject.options["masks"] is True
    task = {
        "id": subject.id,
        "folder": str(tmp_path / subject.id),
        "options": subject.options,
        "fingerprint": _fingerprint(subject),
    }
    row = track_subject(task)
    assert row.get("status") != "failed", row
    assert (tmp_path / subject.id / "masks.nii.gz").is_file()
    plain = read_manifest(cohort / "manifest.csv", {}, track_defaults())[0]
    assert plain.options["masks"] is False
    assert _fingerprint(plain) != _fingerprint(subject)  # a rerun redoes it


@pytest.mark.parametrize(
    "note", [" (the 3 frames before it were saved)", " (the frame before it was saved)"]
)
def test_a_failed_subject_s_error_drops_the_note_on_frames_saved(note):
    from modalmotion.cli.batch import _without_saved_note

    said = "image 'a.nii.gz': frame 3 has NaN or infinite voxels"
    assert _without_saved_note(said + note) == said
    assert _without_saved_note(said) == said
