"""``modalmotion cohort DIR``: the modal atlas of a batch's subjects.

Reads ``DIR/cohort.csv`` and each tracked subject's ``DIR/<id>/track.npz``
(all on one lattice) and writes ``DIR/cohort/`` (replaced whole when
complete): ``cohort.json`` (the figures), ``scores.csv`` (one row per
subject: metric, scores on the modes of variation, distance to the mean,
outlier), ``model.npz`` (the arrays of
:class:`~modalmotion.imaging.cohort.CohortModel`), ``cohort.png`` (EF
distribution, scores, variance, mean +- 2 SD curves), the mean motion and
the first mode of variation at -2 / +2 SD as looped ``.glb`` animations
and as viewer scenes (``mean_motion.mmscene`` / ``.html``,
``mode1_minus_2sd.*``, ``mode1_plus_2sd.*``).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console

from modalmotion.cli._output import print_summary
from modalmotion.errors import InputError
from modalmotion.imaging.cohort import CohortModel, cohort_model, shape_sizes
from modalmotion.io.atomic import atomic_folder, save_json
from modalmotion.io.tables import read_csv, save_csv
from modalmotion.io.tracks import load_track

__all__ = ["analyse_cohort", "register"]

_SCORES = 5


def _load_subjects(
    out: Path,
) -> tuple[list[str], list[Any], list[Any], tuple[int, ...]]:
    table = out / "cohort.csv"
    if not table.is_file():
        raise InputError(
            f"{str(out)!r} has no cohort.csv; run 'modalmotion batch MANIFEST --out "
            f"{out}' first"
        )
    _, rows = read_csv(table)
    ids, nodes, times, grids = [], [], [], {}
    for row in rows:
        if row.get("status") == "failed":
            continue
        path = out / row["id"] / "track.npz"
        data = load_track(path)
        nodes.append(data["nodes"])
        times.append(data["times"])
        grids[row["id"]] = tuple(int(v) for v in data["grid"])
        ids.append(row["id"])
    if len(ids) < 3:
        raise InputError(
            f"{str(out)!r} has {len(ids)} tracked subjects; the cohort analysis needs "
            "3 or more"
        )
    kinds = sorted(set(grids.values()))
    if len(kinds) > 1:
        a, b = (next(i for i, g in grids.items() if g == k) for k in kinds[:2])
        raise InputError(
            f"subjects {a!r} (grid {grids[a]}) and {b!r} (grid {grids[b]}) were "
            "tracked on different lattices; the cohort analysis needs one --grid for "
            "every subject"
        )
    return ids, nodes, times, kinds[0]


def _change(sizes: Any) -> float:
    v = np.asarray(sizes)
    return float(100.0 * (1.0 - v.min() / v.max()))


def analyse_cohort(
    out: Path,
    *,
    console: Console,
    modes: int = 30,
    phases: int = 20,
    normalise: str = "size",
) -> dict[str, Any]:
    """Build the cohort model of a batch folder and write ``DIR/cohort/``."""
    ids, nodes, times, grid = _load_subjects(out)
    model = cohort_model(
        ids, nodes, times, grid, n_modes=modes, phases=phases, normalise=normalise
    )
    planar = len(grid) == 1
    metric_name = "fractional area change (%)" if planar else "ejection fraction (%)"
    metric = np.array([_change(shape_sizes(x, grid)) for x in nodes])
    mean_shapes = model.motion()
    plus = model.motion({0: 2.0})
    minus = model.motion({0: -2.0})
    # size curves over the cycle of the mean and of mode 1 at -2 / +2 SD
    labels = ("mean", "mode 1, -2 SD", "mode 1, +2 SD")
    shapes = (mean_shapes, minus, plus)
    curves = {n: shape_sizes(m, grid) for n, m in zip(labels, shapes, strict=True)}
    mean_change, minus_change, plus_change = (_change(v) for v in curves.values())
    distance = model.distances_mm()
    maha, k_used = model.mahalanobis()
    outliers = model.outliers()
    k = min(_SCORES, model.scores.shape[1])
    r1 = float(np.corrcoef(model.scores[:, 0], metric)[0, 1]) if np.ptp(metric) else 0.0
    summary: dict[str, Any] = {
        "subjects": len(ids),
        "grid": list(grid),
        "modes": model.n_modes,
        "phases": phases,
        "normalise": normalise,
        "metric": metric_name,
        "subjects_mean_metric": float(metric.mean()),
        "subjects_sd_metric": float(metric.std(ddof=1)),
        "mean_motion_metric": mean_change,
        "mode1_minus_2sd_metric": minus_change,
        "mode1_plus_2sd_metric": plus_change,
        "explained_variance": [round(float(v), 5) for v in model.explained[:10]],
        "mode1_correlation_with_metric": r1,
        "mahalanobis_components": k_used,
        "outliers": [i for i, o in zip(ids, outliers, strict=True) if o],
        "mean_period_s": float(model.periods_s.mean()),
    }
    rows, columns = _score_rows(ids, model, metric, distance, maha, outliers, k)
    with atomic_folder(out / "cohort", replace=True) as tmp:
        save_json(tmp / "cohort.json", summary)
        save_csv(tmp / "scores.csv", rows, columns)
        _save_model(tmp / "model.npz", model)
        _media(tmp, model, metric, summary, shapes, curves, outliers)
    _print_cohort(console, out, grid, model, summary)
    return summary


def _score_rows(
    ids: list[str],
    model: CohortModel,
    metric: Any,
    distance: Any,
    maha: Any,
    outliers: Any,
    k: int,
) -> tuple[list[dict[str, Any]], list[str]]:
    """``scores.csv``: each subject's metric, first ``k`` scores, distances, flag."""
    rows = [
        {
            "id": sid,
            "metric_percent": round(float(metric[i]), 4),
            **{
                f"score_{j + 1}_mm": round(float(model.scores[i, j]), 5)
                for j in range(k)
            },
            "distance_to_mean_mm": round(float(distance[i]), 5),
            "mahalanobis": round(float(maha[i]), 4),
            "outlier": bool(outliers[i]),
            "scale": round(float(model.scales[i]), 5),
        }
        for i, sid in enumerate(ids)
    ]
    columns = [
        "id",
        "metric_percent",
        *[f"score_{j + 1}_mm" for j in range(k)],
        "distance_to_mean_mm",
        "mahalanobis",
        "outlier",
        "scale",
    ]
    return rows, columns


def _print_cohort(
    console: Console,
    out: Path,
    grid: tuple[int, ...],
    model: CohortModel,
    summary: dict[str, Any],
) -> None:
    """The terminal's summary of the cohort model."""
    planar = len(grid) == 1
    mean_change = summary["mean_motion_metric"]
    r1 = summary["mode1_correlation_with_metric"]
    console.print(
        f"cohort of {summary['subjects']} subjects in the lowest {model.n_modes} "
        "modes of the "
        f"{'x'.join(map(str, grid))} lattice"
    )
    short = "FAC" if planar else "EF"
    print_summary(
        console,
        "cohort modal analysis",
        [
            (f"subjects' mean {short} (%)", f"{summary['subjects_mean_metric']:.1f}"),
            (f"mean motion's {short} (%)", f"{mean_change:.1f}"),
            (
                f"mode 1 at -2 / +2 SD: {short} (%)",
                f"{summary['mode1_minus_2sd_metric']:.1f} / "
                f"{summary['mode1_plus_2sd_metric']:.1f}",
            ),
            ("variance in mode 1", f"{100 * model.explained[0]:.1f} %"),
            (f"correlation of mode 1 with {short}", f"{r1:+.3f}"),
            ("outliers", ", ".join(summary["outliers"]) or "none"),
        ],
        [out / "cohort" / n for n in ("cohort.json", "scores.csv", "cohort.png")],
    )


def _save_model(path: Path, model: CohortModel) -> None:
    from modalmotion.io import save_npz

    save_npz(
        path,
        ids=np.array(model.ids),
        grid=np.array(model.grid),
        phases=model.phases,
        reference=model.reference,
        amplitudes=model.amplitudes,
        mean=model.mean,
        components=model.components,
        variances=model.variances,
        scores=model.scores,
        scales=model.scales,
        periods_s=model.periods_s,
    )


def _media(
    folder: Path,
    model: CohortModel,
    metric: Any,
    summary: dict[str, Any],
    motions: tuple[Any, Any, Any],
    curves: dict[str, Any],
    outliers: Any,
) -> None:
    from modalmotion.io.figures import plot_cohort

    grid = model.grid
    planar = len(grid) == 1
    plot_cohort(
        folder / "cohort.png",
        metric=metric,
        scores=model.scores,
        explained=model.explained,
        phases=model.phases,
        curves=curves,
        metric_name=summary["metric"],
        size_name="area (mm$^2$)" if planar else "volume (mL)",
        outliers=outliers,
        title=f"cohort of {summary['subjects']} subjects, lowest {model.n_modes} modes",
    )
    if planar:
        return
    from modalmotion.imaging.surface import cylinder_faces
    from modalmotion.io.atomic import save_bytes
    from modalmotion.io.gltf import save_glb
    from modalmotion.viewer.page import write_html
    from modalmotion.viewer.scene import encode_scene, scene_from_nodes

    faces = cylinder_faces(*grid)
    period = float(summary["mean_period_s"])
    t = model.phases * period
    for name, m in zip(
        ("mean_motion", "mode1_minus_2sd", "mode1_plus_2sd"), motions, strict=True
    ):
        save_glb(folder / f"{name}.glb", m, faces, t, name=name)
    labels = ("mean motion", "mode 1 at -2 SD", "mode 1 at +2 SD")
    for name, label, m in zip(
        ("mean_motion", "mode1_minus_2sd", "mode1_plus_2sd"),
        labels,
        motions,
        strict=True,
    ):
        scene = scene_from_nodes(
            model.lattice,
            m,
            t,
            faces,
            n_modes=model.n_modes,
            title=f"cohort {label} ({summary['subjects']} subjects)",
        )
        data = encode_scene(scene)
        save_bytes(folder / f"{name}.mmscene", data)
        write_html(folder / f"{name}.html", data, scene.title)


def run_cohort(args: argparse.Namespace) -> int:
    """The cohort analysis of a batch folder."""
    out = Path(args.folder)
    if not out.is_dir():
        raise InputError(f"{str(out)!r} is not a folder of 'modalmotion batch'")
    analyse_cohort(
        out,
        console=Console(highlight=False),
        modes=args.modes,
        phases=args.phases,
        normalise=args.normalise,
    )
    return 0


def register(sub: Any) -> None:
    """Add the ``cohort`` subcommand."""
    p = sub.add_parser(
        "cohort",
        help="modal atlas of a batch: mean motion, modes of variation, outliers",
        description="Every tracked subject of DIR (from 'modalmotion batch') "
        "resampled to one cycle (end-diastole at phase 0), its size removed, and "
        "expressed in the lowest modes of the common lattice; then the mean motion, "
        "its principal modes of variation, each subject's scores and distance to "
        "the mean, outliers, plots and animations, written to DIR/cohort/.",
    )
    p.add_argument("folder", metavar="DIR", help="output folder of 'modalmotion batch'")
    p.add_argument("--modes", type=int, default=30, help="modes p (default 30)")
    p.add_argument(
        "--phases", type=int, default=20, help="samples of the cycle (default 20)"
    )
    p.add_argument(
        "--normalise",
        choices=["size", "none"],
        default="size",
        help="size: remove each subject's size (EDV^(1/3)) before comparing "
        "(default); none: compare motions in mm as tracked",
    )
    p.set_defaults(run=run_cohort)
