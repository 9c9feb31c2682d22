"""Cohorts on Dask: subjects per minute with 1 and 2 workers, the scheduler's overhead.

A phantom cohort (``modalmotion phantom cohort``) is tracked three ways, in
the same run: one subject after the other in this process (the same task
function, no Dask: the baseline), then on a ``distributed.LocalCluster`` of
1 and of 2 worker processes (one thread each, BLAS pinned to 1 thread).
Workers are warmed (modalmotion imported) before the clock starts; the
clock runs from the first submission to the last result. The scheduler's
overhead per subject is the 1-worker wall time minus the sum of the tasks'
own times (measured inside each task), over ``n``: submission, scheduling,
transfers of options and rows, result gathering. Everything a worker
process adds beyond that (its event loop, its environment) shows in the
ratio of the 1-worker time to the in-process serial time. Peak memory per worker is the largest
resident-set peak a worker reported (``ru_maxrss``).
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from modalmotion.cli.batch import (
    _fingerprint,
    local_cluster,
    track_defaults,
    track_subject,
)
from modalmotion.cli.manifest import read_manifest


def _tasks(folder: Path, out: Path) -> list[dict]:
    subjects = read_manifest(folder / "manifest.csv", {}, track_defaults())
    return [
        {
            "id": s.id,
            "folder": str(out / s.id),
            "options": s.options,
            "fingerprint": _fingerprint(s),
        }
        for s in subjects
    ]


def _warm() -> int:
    import modalmotion.cli.analyze
    import modalmotion.cli.track  # noqa: F401

    return os.getpid()


def _dask(tasks: list[dict], workers: int) -> tuple[float, list[dict]]:
    from distributed import Client, wait

    with (
        local_cluster(workers, dashboard=False) as cluster,
        Client(cluster) as client,
    ):
        client.run(_warm)
        t0 = time.perf_counter()
        futures = [client.submit(track_subject, t, pure=False) for t in tasks]
        wait(futures)
        elapsed = time.perf_counter() - t0
        return elapsed, [f.result() for f in futures]


def rows(*, quick: bool = False) -> list[dict]:
    n = 6 if quick else 12
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "cohort"
        subprocess.run(
            [sys.executable, "-m", "modalmotion.cli", "phantom", "cohort", "--n", str(n),
             "--size", "40", "--frames", "10", "--out", str(folder)],
            check=True, capture_output=True,
        )  # fmt: skip
        results = {}
        out = Path(tmp) / "serial"
        out.mkdir()
        t0 = time.perf_counter()
        serial = [track_subject(t) for t in _tasks(folder, out)]
        results["serial"] = (time.perf_counter() - t0, serial)
        for workers in (1, 2):
            out = Path(tmp) / f"dask{workers}"
            out.mkdir()
            results[workers] = _dask(_tasks(folder, out), workers)
    t_serial, serial_rows = results["serial"]
    t1, rows1 = results[1]
    t2, rows2 = results[2]
    per_subject = t_serial / n
    peak = {}
    for r in rows1 + rows2:
        peak[r["worker"]] = max(peak.get(r["worker"], 0.0), r["peak_memory_mb"])
    return [
        {
            "subjects": n,
            "seconds_per_subject_serial": per_subject,
            "median_task_seconds": statistics.median(r["seconds"] for r in serial_rows),
            "per_minute_serial": 60 * n / t_serial,
            "per_minute_1_worker": 60 * n / t1,
            "per_minute_2_workers": 60 * n / t2,
            "scaling_2_over_1": t1 / t2,
            "scheduling_seconds_per_subject": (t1 - sum(r["seconds"] for r in rows1))
            / n,
            "scheduling_percent": 100 * (t1 - sum(r["seconds"] for r in rows1)) / t1,
            "worker_over_serial": t1 / t_serial,
            "peak_worker_mb": max(peak.values()),
            "failed": sum(r["status"] == "failed" for r in serial_rows + rows1 + rows2),
        }
    ]


def table(rows: list[dict]) -> str:
    lines = [
        "| subjects | s / subject (serial) | subjects/min serial | 1 worker | 2 workers "
        "| 2 / 1 workers | scheduling / subject | 1 worker / serial | peak MiB / worker |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['subjects']} | {r['seconds_per_subject_serial']:.2f} "
            f"| {r['per_minute_serial']:.1f} | {r['per_minute_1_worker']:.1f} "
            f"| {r['per_minute_2_workers']:.1f} | {r['scaling_2_over_1']:.2f}x "
            f"| {1e3 * r['scheduling_seconds_per_subject']:.1f} ms "
            f"({r['scheduling_percent']:.2f} %) | {r['worker_over_serial']:.2f} "
            f"| {r['peak_worker_mb']:.0f} |"
        )
    return "\n".join(lines)


def atlas_rows(*, quick: bool = False) -> list[dict]:
    """The cohort analysis of 24-subject phantom cohorts against their truth."""
    import csv
    import json

    import numpy as np

    out = []
    for seed in (0,) if quick else (0, 1, 2):
        with tempfile.TemporaryDirectory() as tmp:
            folder, batch = Path(tmp) / "cohort", Path(tmp) / "batch"
            for argv in (
                [
                    "phantom",
                    "cohort",
                    "--n",
                    "24",
                    "--seed",
                    str(seed),
                    "--out",
                    str(folder),
                ],
                [
                    "batch",
                    str(folder / "manifest.csv"),
                    "--out",
                    str(batch),
                    "--workers",
                    "2",
                ],
            ):
                subprocess.run(
                    [sys.executable, "-m", "modalmotion.cli", *argv],
                    check=True,
                    capture_output=True,
                )
            with open(folder / "truth.csv", newline="") as f:
                truth = {r["id"]: r for r in csv.DictReader(f)}
            with open(batch / "cohort" / "scores.csv", newline="") as f:
                scores = {r["id"]: r for r in csv.DictReader(f)}
            summary = json.loads((batch / "cohort" / "cohort.json").read_text())
            ids = sorted(scores)
            ef = np.array([float(truth[i]["ejection_fraction_percent"]) for i in ids])
            pc1 = np.array([float(scores[i]["score_1_mm"]) for i in ids])
            tracked = np.array([float(scores[i]["metric_percent"]) for i in ids])
            out.append(
                {
                    "seed": seed,
                    "subjects": len(ids),
                    "r_mode1_true_ef": float(np.corrcoef(pc1, ef)[0, 1]),
                    "mode1_explained": summary["explained_variance"][0],
                    "true_mean_ef": float(ef.mean()),
                    "subjects_mean_ef": summary["subjects_mean_metric"],
                    "mean_motion_ef": summary["mean_motion_metric"],
                    "max_ef_error": float(np.abs(tracked - ef).max()),
                    "outliers": summary["outliers"],
                }
            )
    return out


def atlas_table(rows: list[dict]) -> str:
    lines = [
        "| cohort seed | subjects | r(mode 1 score, true EF) | mode 1 variance "
        "| true mean EF | tracked mean EF | mean motion's EF | worst EF error | outliers |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['seed']} | {r['subjects']} | {r['r_mode1_true_ef']:+.3f} "
            f"| {100 * r['mode1_explained']:.0f} % | {r['true_mean_ef']:.1f} % "
            f"| {r['subjects_mean_ef']:.1f} % | {r['mean_motion_ef']:.1f} % "
            f"| {r['max_ef_error']:.1f} points | {', '.join(r['outliers']) or 'none'} |"
        )
    return "\n".join(lines)


if __name__ == "__main__":
    quick = "--quick" in sys.argv
    print(table(rows(quick=quick)))
    print(atlas_table(atlas_rows(quick=quick)))
