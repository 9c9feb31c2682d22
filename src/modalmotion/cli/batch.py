"""``modalmotion batch MANIFEST --out DIR``: a cohort tracked on a Dask cluster.

One Dask task per subject. Each task runs ``track`` and ``analyze`` for its
subject on the worker, reading the images from their paths (shared storage)
and writing ``DIR/<id>/`` itself; only the subject's options go to the
worker and only its table row comes back, never a volume. A subject's
folder is built under ``DIR/.partial/`` and renamed into place when
complete, so a folder that exists is finished: a rerun of the same command
skips those and redoes the rest. A subject whose input is bad is recorded as
``failed`` (the others go on); an unexpected error is retried
(``--retries``) and a worker that dies has its task rerun elsewhere (Dask).
``DIR/.lock`` keeps a second batch from writing the same folder.

Then ``DIR/cohort.csv`` and ``DIR/cohort.parquet`` (one row per subject) and
the cohort's modal analysis in ``DIR/cohort/`` (``modalmotion cohort``).
"""

from __future__ import annotations

import argparse
import contextlib
import fcntl
import json
import logging
import os
import re
import resource
import shutil
import socket
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, TextColumn
from rich.table import Table

from modalmotion.cli._output import progress_bar
from modalmotion.cli.manifest import Subject, model_dests, read_manifest
from modalmotion.cli.track import add_model_options
from modalmotion.core._validate import check_fits_in_memory
from modalmotion.errors import InputError, ModalMotionError
from modalmotion.io.atomic import (
    atomic_folder,
    check_output_folder,
    refuse_inside,
    refuse_overwrite,
    save_json,
)
from modalmotion.io.tables import save_csv, save_parquet

__all__ = [
    "cohort_columns",
    "local_cluster",
    "register",
    "subject_row",
    "track_defaults",
    "track_subject",
]

_PARTIAL = ".partial"


def track_defaults() -> dict[str, Any]:
    """Every option of ``track`` at its default (argparse dests), for one subject."""
    from modalmotion.cli import track

    parser = argparse.ArgumentParser(add_help=False)
    track.register(parser.add_subparsers(dest="command"))
    defaults = vars(parser.parse_args(["track", "SEQ", "--out", "DIR"]))
    for key in ("run", "command", "traceback", "out", "quiet", "sequence"):
        defaults.pop(key, None)
    return defaults


def _worker_name() -> str:
    try:
        from distributed import get_worker

        return str(get_worker().address)
    except (ImportError, ValueError):
        return f"{socket.gethostname()}:{os.getpid()}"


def subject_row(summary: dict[str, Any]) -> dict[str, Any]:
    """The cohort-table figures of one subject from its ``summary.json``."""
    conf = [float(c) for c in summary.get("confidence", [])]
    row: dict[str, Any] = {
        "status": "flagged" if summary.get("flagged_frames") else "ok",
        "error": "",
        "frames": summary.get("frames_tracked"),
        "modes_for_95_percent": summary.get("modes_for_95_percent"),
        "confidence_min": round(min(conf), 4) if conf else None,
        "confidence_median": round(sorted(conf)[len(conf) // 2], 4) if conf else None,
        "flagged_frames": len(summary.get("flagged_frames", [])),
    }
    if "areas_mm2" in summary:
        areas = summary["areas_mm2"]
        row |= {
            "ed_area_mm2": round(max(areas), 3),
            "es_area_mm2": round(min(areas), 3),
            "fractional_area_change_percent": round(
                summary["fractional_area_change_percent"], 4
            ),
        }
    else:
        row |= {
            "edv_ml": round(summary["edv_ml"], 4),
            "esv_ml": round(summary["esv_ml"], 4),
            "ejection_fraction_percent": round(summary["ejection_fraction_percent"], 4),
        }
    return row


def _peak_mb() -> float:
    """Peak resident memory of the current process so far (MB)."""
    return round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0, 1)


def _without_saved_note(message: str) -> str:
    """``track``'s error without its note on the frames saved.

    A failed subject's folder is not kept, nor are the frames it tracked.
    """
    return re.sub(
        r" \(the (\d+ frames|frame) before it (were|was) saved\)$", "", message
    )


def track_subject(task: dict[str, Any]) -> dict[str, Any]:
    """Track and analyse one subject into its folder; return its table row.

    Runs on a worker. ``task`` holds ``id``, ``folder`` (the final
    ``DIR/<id>``), ``options`` (``track``'s namespace) and ``fingerprint``
    (what a rerun compares). Input errors come back as a ``failed`` row;
    anything else raises, for Dask to retry.
    """
    from threadpoolctl import threadpool_limits

    from modalmotion.cli.analyze import run_analyze
    from modalmotion.cli.track import run_track

    start = time.perf_counter()
    sid, final = task["id"], Path(task["folder"])
    row: dict[str, Any] = {"id": sid, "worker": _worker_name()}
    try:
        with (
            threadpool_limits(limits=1),
            atomic_folder(
                final, replace=final.is_dir(), staging=final.parent / _PARTIAL
            ) as tmp,
        ):
            # one thread a worker: the cluster runs the subjects side by side
            options = task["options"] | {"threads": 1}
            ns = argparse.Namespace(**options, out=str(tmp), quiet=True)
            if run_track(ns) != 0:
                raise KeyboardInterrupt
            run_analyze(argparse.Namespace(folder=str(tmp), modes=None, quiet=True))
            summary = json.loads((tmp / "summary.json").read_text(encoding="utf-8"))
            row |= subject_row(summary)
            row |= {
                "seconds": round(time.perf_counter() - start, 3),
                "peak_memory_mb": _peak_mb(),
            }
            save_json(
                tmp / "subject.json",
                {"id": sid, "fingerprint": task["fingerprint"], "row": row},
            )
    except ModalMotionError as exc:
        error = _without_saved_note(str(exc))
        return row | {
            "status": "failed",
            "error": error,
            "seconds": round(time.perf_counter() - start, 3),
            "peak_memory_mb": _peak_mb(),
        }
    except FileExistsError:  # another attempt of this task finished first
        return _done_row(final) or row | {"status": "failed", "error": "lost a race"}
    return row


def _done_row(folder: Path, fingerprint: Any = None) -> dict[str, Any] | None:
    """The row of a complete subject folder (with the same fingerprint), or None."""
    try:
        record = json.loads((folder / "subject.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if fingerprint is not None and record.get("fingerprint") != fingerprint:
        return None
    row = record.get("row")
    return dict(row) if isinstance(row, dict) else None


_BASE = ("id", "status", "error")
_3D = ("edv_ml", "esv_ml", "ejection_fraction_percent")
_2D = ("ed_area_mm2", "es_area_mm2", "fractional_area_change_percent")
_TAIL = (
    "modes_for_95_percent",
    "confidence_min",
    "confidence_median",
    "flagged_frames",
    "frames",
    "seconds",
    "worker",
    "peak_memory_mb",
)


def cohort_columns(rows: list[dict[str, Any]]) -> list[str]:
    """The cohort table's columns: volumes (3D), areas (2D) or both."""
    planar = any("ed_area_mm2" in r for r in rows)
    volumes = any("edv_ml" in r for r in rows) or not planar
    return [*_BASE, *(_3D if volumes else ()), *(_2D if planar else ()), *_TAIL]


@contextlib.contextmanager
def _lock(out: Path) -> Iterator[None]:
    """Hold ``DIR/.lock`` (released by the system if this process dies)."""
    path = out / ".lock"
    with open(path, "a+", encoding="utf-8") as f:
        try:
            fcntl.lockf(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.seek(0)
            holder = f.read().strip() or "another process"
            raise InputError(
                f"another batch ({holder}) is writing {str(out)!r}; wait for it to "
                "finish or give another --out"
            ) from None
        f.seek(0)
        f.truncate()
        f.write(f"pid {os.getpid()} on {socket.gethostname()}\n")
        f.flush()
        try:
            yield
        finally:
            with contextlib.suppress(OSError):
                f.seek(0)
                f.truncate()


def _fingerprint(subject: Subject) -> dict[str, Any]:
    return {k: subject.options[k] for k in sorted(subject.options)}


WORKER_BYTES = 128 * 2**20
"""Memory of one idle local worker: its process with the pipeline imported
(114 MiB resident, measured) and its nanny's (12 MiB)."""


def _local_workers(args: argparse.Namespace, n_tasks: int) -> int:
    """``--workers`` (default: the cores), no more than the subjects to track."""
    return max(1, min(args.workers or os.cpu_count() or 1, n_tasks))


def _client(args: argparse.Namespace, n_tasks: int) -> tuple[Any, Any]:
    """A Dask client on ``--scheduler`` or on a new local cluster."""
    from distributed import Client

    if args.scheduler:
        try:
            if Path(args.scheduler).is_file():  # a scheduler file (Slurm, PBS)
                return Client(scheduler_file=args.scheduler, timeout="20s"), None
            return Client(args.scheduler, timeout="20s"), None
        except (OSError, TimeoutError, ValueError) as exc:
            raise InputError(
                f"--scheduler {args.scheduler!r}: cannot reach a Dask scheduler "
                f"({exc}); start one with 'dask scheduler' or leave --scheduler out"
            ) from None
    cluster = local_cluster(_local_workers(args, n_tasks))
    return Client(cluster), cluster


def local_cluster(workers: int, *, dashboard: bool = True) -> Any:
    """A ``distributed.LocalCluster`` on 127.0.0.1: processes of one thread each.

    The nannies' default ``MALLOC_TRIM_THRESHOLD_=65536`` is left out of the
    workers' environment: setting any of glibc's malloc thresholds turns off
    its dynamic mmap threshold, so that every array of more than 128 KiB is
    mapped and unmapped anew (page faults on each allocation), which made
    tracking 1.25-1.5 times slower in a worker than in a plain process.
    """
    import dask
    from distributed import LocalCluster

    with dask.config.set(
        {"distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None}
    ):
        return LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address="127.0.0.1:0" if dashboard else None,
            silence_logs=logging.ERROR,
        )


def _row_of(fut: Any, sid: str) -> dict[str, Any]:
    """A finished task's row, or a failed row with the task's error."""
    if fut.status == "finished":
        return dict(fut.result())
    exc = fut.exception()  # raised after its retries, or a worker died too often
    return {"id": sid, "status": "failed", "error": f"{type(exc).__name__}: {exc}"}


def _detail(counts: dict[str, int], running: int, seconds: float) -> str:
    """The progress bar's counts, tasks running and subjects a minute."""
    rate = (counts["ok"] + counts["failed"]) / max(seconds / 60.0, 1e-9)
    return (
        f"ok {counts['ok']}  failed {counts['failed']}  "
        f"running {running}  {rate:.1f} subjects/min"
    )


def _run_tasks(
    client: Any,
    tasks: list[dict[str, Any]],
    retries: int,
    console: Console,
    rows: dict[str, dict[str, Any]],
) -> bool:
    """Submit the tasks, collect their rows into ``rows``; False if interrupted."""
    from distributed import wait

    futures = {
        client.submit(
            track_subject,
            t,
            key=f"track-{t['id']}-{os.urandom(4).hex()}",
            retries=retries,
            pure=False,
        ): t["id"]
        for t in tasks
    }
    pending = set(futures)
    started = time.perf_counter()
    counts = {"ok": 0, "failed": 0}
    columns = (
        TextColumn("[bold]subjects"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[detail]}"),
    )
    try:
        with progress_bar(console, *columns) as bar:
            task = bar.add_task("subjects", total=len(futures), detail="")
            while pending:
                try:
                    done, pending = wait(
                        pending, timeout=0.5, return_when="FIRST_COMPLETED"
                    )
                except TimeoutError:
                    done = set()
                for fut in done:
                    row = _row_of(fut, futures[fut])
                    rows[row["id"]] = row
                    counts["failed" if row["status"] == "failed" else "ok"] += 1
                running = min(
                    len(pending),
                    sum(len(v) for v in client.processing().values()),
                )
                bar.update(
                    task,
                    completed=len(futures) - len(pending),
                    detail=_detail(counts, running, time.perf_counter() - started),
                )
    except KeyboardInterrupt:
        client.cancel(list(pending))
        return False
    return True


def _plan(
    subjects: list[Subject], out: Path
) -> tuple[dict[str, dict[str, Any]], list[dict[str, Any]]]:
    """Rows of the subjects already complete, and the tasks of the others."""
    rows: dict[str, dict[str, Any]] = {}
    tasks = []
    for s in subjects:
        fingerprint = _fingerprint(s)
        done = _done_row(out / s.id, fingerprint)
        if done is not None:
            rows[s.id] = done
        else:
            tasks.append(
                {
                    "id": s.id,
                    "folder": str((out / s.id).resolve()),
                    "options": s.options,
                    "fingerprint": fingerprint,
                }
            )
    return rows, tasks


def _close(client: Any, cluster: Any) -> None:
    """Close the client and the local cluster."""
    client.close()
    if cluster is not None:
        cluster.close()


def run_batch(args: argparse.Namespace) -> int:
    """Track every subject of the manifest; write the cohort table and analysis."""
    out = Path(args.out)
    _check_counts(args)
    base = {
        k: getattr(args, k)
        for k in [*model_dests(), "frame_duration", "masks"]
        if hasattr(args, k)
    }
    subjects = read_manifest(args.manifest, base, track_defaults())
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {str(out)!r} exists and is not a folder")
    check_output_folder(out)  # before a cluster is started
    inputs = [Path(args.manifest), *(p for s in subjects for p in s.inputs)]
    refuse_inside([out / s.id for s in subjects] + [out / _PARTIAL], inputs)
    tables = [out / "cohort.csv", out / "cohort.parquet"]
    refuse_overwrite(tables, inputs)  # type: ignore[arg-type]
    console = Console(highlight=False)
    with contextlib.ExitStack() as stack:
        if out.is_dir():  # a rerun: take the lock before starting anything
            stack.enter_context(_lock(out))
        rows, tasks = _plan(subjects, out)
        client = cluster = None
        if tasks:  # connect first: an unreachable scheduler leaves nothing behind
            client, cluster = _client(args, len(tasks))
            closing = stack.enter_context(contextlib.ExitStack())
            closing.callback(_close, client, cluster)
        if not out.is_dir():
            out.mkdir(parents=True)
            stack.enter_context(_lock(out))
            rows, tasks = _plan(subjects, out)
        shutil.rmtree(out / _PARTIAL, ignore_errors=True)  # earlier runs' leftovers
        if rows:
            console.print(
                f"{len(rows)} of {len(subjects)} subjects already complete in "
                f"{str(out)!r}; {len(tasks)} to do"
            )
        finished = True
        if tasks and client is not None:
            where = (
                args.scheduler
                or f"a local cluster of {_local_workers(args, len(tasks))} workers"
            )
            console.print(f"on {where}; dashboard {client.dashboard_link}")
            finished = _run_tasks(client, tasks, args.retries, console, rows)
        if client is not None:
            closing.close()  # stop the cluster before the tables are written
        ordered = _in_order(rows, subjects, out)
        columns = cohort_columns(ordered)
        save_csv(tables[0], ordered, columns)
        save_parquet(tables[1], ordered, columns)
        _print_table(console, ordered, columns)
        if not finished:
            console.print(
                f"interrupted: {len(ordered)} of {len(subjects)} subjects done and "
                "kept; run the same command again to do the rest"
            )
            return 130
        return _conclude(args, out, ordered, tables[0], console)


def _in_order(
    rows: dict[str, dict[str, Any]], subjects: list[Any], out: Path
) -> list[dict[str, Any]]:
    """The rows in manifest order, with tasks that finished while we stopped."""
    for s in subjects:
        if s.id not in rows:
            late = _done_row(out / s.id, _fingerprint(s))
            if late is not None:
                rows[s.id] = late
    return [rows[s.id] for s in subjects if s.id in rows]


def _check_counts(args: argparse.Namespace) -> None:
    """``--workers``, ``--retries`` and ``--cohort-modes`` in range."""
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers {args.workers} must be 1 or more")
    if args.workers is not None:  # each a process before it tracks anything
        check_fits_in_memory(
            args.workers * WORKER_BYTES,
            f"--workers {args.workers} local worker processes",
            "give fewer --workers (or --scheduler for a cluster)",
        )
    if not 0 <= args.retries <= 100:  # a 400-digit count hung the scheduler
        raise InputError(f"--retries {args.retries} must be 0 to 100")
    if args.cohort_modes < 1:
        raise InputError(f"--cohort-modes {args.cohort_modes} must be 1 or more")


def _conclude(
    args: argparse.Namespace,
    out: Path,
    ordered: list[dict[str, Any]],
    table: Path,
    console: Console,
) -> int:
    """The cohort analysis (3 subjects or more), the last line and the exit code."""
    ok = [r for r in ordered if r["status"] != "failed"]
    if not args.no_cohort and len(ok) >= 3:
        from modalmotion.cli.cohort import analyse_cohort

        analyse_cohort(out, console=console, modes=args.cohort_modes)
    failed = len(ordered) - len(ok)
    console.print(
        f"{len(ok)} of {len(ordered)} subjects tracked"
        + (f", {failed} failed (see {table})" if failed else "")
    )
    return 1 if failed else 0


def _print_table(
    console: Console, rows: list[dict[str, Any]], columns: list[str]
) -> None:
    hidden = ("error", "worker", "confidence_median", "peak_memory_mb", "frames")
    shown = [c for c in columns if c not in hidden]
    table = Table(title="cohort")
    for c in shown:
        table.add_column(
            _HEADERS.get(c, c.replace("_", " ")),
            justify="left" if c in _BASE else "right",
        )
    for r in rows[:50]:
        table.add_row(*(_fmt(r.get(c)) for c in shown))
    if len(rows) > 50:
        table.caption = f"... {len(rows) - 50} more rows in cohort.csv"
    console.print(table)
    for r in rows:
        if r["status"] == "failed":
            console.print(f"[red]{r['id']}[/]: {r['error']}")


_HEADERS = {
    "ejection_fraction_percent": "EF %",
    "fractional_area_change_percent": "FAC %",
    "edv_ml": "EDV mL",
    "esv_ml": "ESV mL",
    "ed_area_mm2": "ED mm2",
    "es_area_mm2": "ES mm2",
    "modes_for_95_percent": "modes 95 %",
    "confidence_min": "min conf.",
    "flagged_frames": "flagged",
    "seconds": "s",
}


def _fmt(value: Any) -> str:
    if value is None:
        return ""
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def register(sub: Any) -> None:
    """Add the ``batch`` subcommand."""
    p = sub.add_parser(
        "batch",
        help="track a cohort from a manifest on a Dask cluster",
        description="Track every subject of MANIFEST (CSV: id, sequence and one of "
        "mask / seed / contour, paths relative to the manifest; optionally any "
        "track option as a column, e.g. frame_duration, modes, valve_plane) on a "
        "Dask cluster. Writes DIR/<id>/ as 'track' and 'analyze' do, DIR/cohort.csv "
        "and DIR/cohort.parquet, and the cohort's modal analysis in DIR/cohort/. "
        "A rerun skips the subjects already complete. Exit 0: every subject ok; "
        "1: some failed (the table says why); 2: a bad manifest.",
    )
    p.add_argument("manifest", metavar="MANIFEST", help="the subjects, a CSV file")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument(
        "--masks",
        action="store_true",
        help="also write DIR/<id>/masks.nii.gz, each subject's tracked region a "
        "frame (as track --masks)",
    )
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="a running Dask scheduler (tcp://host:8786) or its scheduler file; "
        "default: a local cluster",
    )
    p.add_argument(
        "--workers",
        type=int,
        help="local workers, one thread each (default: the cores)",
    )
    p.add_argument(
        "--retries",
        type=int,
        default=1,
        help="reruns of a subject that raised an unexpected error (default 1)",
    )
    p.add_argument(
        "--no-cohort",
        action="store_true",
        help="skip the cohort's modal analysis (run 'modalmotion cohort DIR' later)",
    )
    p.add_argument(
        "--cohort-modes",
        type=int,
        default=30,
        help="modes of the cohort analysis (default 30)",
    )
    g = p.add_argument_group("track options for every subject (a column overrides)")
    add_model_options(g, suppress=True)
    g.add_argument(
        "--frame-duration",
        type=float,
        default=argparse.SUPPRESS,
        help="seconds between frames (default: each file's)",
    )
    p.set_defaults(run=run_batch)
