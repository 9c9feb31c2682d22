"""``modalmotion demo``: a tour of the analytic modes, dispersion and fast transform.

Every file is written atomically, so an interrupted demo keeps what it
finished. Later issues extend this into the full imaging pipeline.
"""

from __future__ import annotations

import csv
import json
import shutil
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import scipy.fft
from rich.console import Console
from rich.table import Table

from modalmotion.cli._output import progress_bar
from modalmotion.core import (
    Lattice,
    dispersion_along_axis,
    numeric_modes,
    truncation_error,
)
from modalmotion.errors import InputError
from modalmotion.io import save_json
from modalmotion.io.atomic import check_output_folder
from modalmotion.io.figures import (
    plot_dispersion,
    plot_mode_shapes,
    plot_truncation_error,
)

__all__ = ["run"]


def _median_time(fn: Any, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def _smooth_field(shape: tuple[int, ...], rng: np.random.Generator) -> np.ndarray:
    """A smooth displacement field (mm): a few broad Gaussian bumps plus 0.1 % noise."""
    grids = np.meshgrid(*[np.linspace(0.0, 1.0, n) for n in shape], indexing="ij")
    field = np.zeros((*shape, 3))
    for _ in range(4):
        centre = rng.uniform(0.2, 0.8, size=len(shape))
        width = rng.uniform(0.15, 0.3)
        r2 = sum((g - c) ** 2 for g, c in zip(grids, centre, strict=True))
        field += np.exp(-r2 / (2 * width**2))[..., None] * rng.normal(0.0, 2.0, size=3)
    return field + 1e-3 * rng.standard_normal(field.shape)


def _dynamics(out: Path, files: list[str]) -> dict[str, Any]:
    """Tap the centre of a 32x32 membrane and let 40 damped modes ring down."""
    from modalmotion.dynamics import damping_coefficients, simulate, static_response
    from modalmotion.io.figures import plot_dominant_modes, plot_energy

    lat = Lattice.plane(32, 32)
    modes = lat.lowest_modes(40)
    tap = np.zeros((lat.n_nodes, 3))
    tap[np.ravel_multi_index((16, 16), lat.shape), 2] = 1.0
    tap[:, 2] -= tap[:, 2].mean()  # no net force: the membrane does not drift away
    steps, dt = 400, 0.25
    times = dt * np.arange(steps + 1)
    force = (times <= 2.0).astype(float)[:, None, None] * tap[None]
    damping = damping_coefficients(modes.omega2, alpha=0.02, beta=0.05)
    traj = simulate(modes, dt=dt, n_steps=steps, force=force, damping=damping)
    plot_dominant_modes(
        times,
        traj.amplitudes,
        modes,
        out / "dynamics_amplitudes.png",
        title="membrane 32x32 tapped at its centre: dominant modes",
    )
    plot_energy(
        times,
        traj.energy,
        out / "dynamics_energy.png",
        title="energy: input during the tap, then Rayleigh damping",
    )
    files += ["dynamics_amplitudes.png", "dynamics_energy.png"]
    static = static_response(modes, tap)
    return {
        "lattice": "plane 32x32",
        "n_modes": 40,
        "peak_energy": float(traj.energy.max()),
        "final_energy": float(traj.energy[-1]),
        "static_peak_displacement": float(np.abs(static.displacements).max()),
    }


def _heart(out: Path, files: list[str], *, quick: bool) -> dict[str, Any]:
    """Track the phantom's endocardium and analyse its motion in modal space."""
    from modalmotion.imaging import heart_phantom, sphere_from_mask
    from modalmotion.imaging.pipeline import track
    from modalmotion.io.meshes import save_vtp_series

    frames, size = (6, 40) if quick else (10, 64)
    images, affine, mask0, truth = heart_phantom(frames=frames, size=size, rng=0)
    voxel = float(np.diag(affine)[0])
    start = sphere_from_mask(mask0, affine)
    fits = [
        done.fit
        for done in track((images[..., t] for t in range(frames)), affine, start)
    ]
    nodes = np.array([f.surface.nodes for f in fits])
    save_vtp_series(
        out,
        "heart",
        nodes,
        start.faces(),
        truth.times,
        point_data={"displacement": nodes - nodes[0]},
    )
    files.append("heart.pvd")
    from modalmotion.cli.demo_media import heart_media

    volumes = np.array([f.surface.volume() / 1e3 for f in fits])
    media = heart_media(out, files, nodes, start.faces(), truth.times, volumes)
    true_ef = 1 - truth.volumes_ml.min() / truth.volumes_ml.max()
    return {
        **media,
        **_heart_spectra(out, files, start, nodes, truth),
        "frames": frames,
        "voxel_mm": voxel,
        "volumes_ml": volumes.tolist(),
        "true_volumes_ml": truth.volumes_ml.tolist(),
        "ejection_fraction_percent": float(100 * (1 - volumes.min() / volumes.max())),
        "true_ejection_fraction_percent": float(100 * true_ef),
    }


def _heart_spectra(
    out: Path, files: list[str], start: Any, nodes: Any, truth: Any
) -> dict[str, Any]:
    """The modal analysis of the tracked and the true motion, with its figure."""
    from modalmotion.imaging.analysis import motion_spectrum
    from modalmotion.io.figures import plot_truncation_error

    lattice = Lattice.cylinder(*start.grid)
    tracked = motion_spectrum(lattice, nodes)
    # the truth's endocardial material points on the same 24x48 lattice
    true = motion_spectrum(lattice, truth.endocardium.reshape(len(nodes), -1, 3))
    plot_truncation_error(
        {
            "true material motion": true.rms_error_mm / true.rms_displacement_mm,
            "tracked nodes": tracked.rms_error_mm / tracked.rms_displacement_mm,
        },
        out / "heart_error_vs_modes.png",
        title="heart phantom: relative RMS error against the number of modes",
    )
    files.append("heart_error_vs_modes.png")
    return {
        "true_motion_modes_for_95_99": [true.modes_for(0.95), true.modes_for(0.99)],
        "tracked_motion_modes_for_95_99": [
            tracked.modes_for(0.95),
            tracked.modes_for(0.99),
        ],
    }


def _area(points: Any) -> float:
    """Area (mm^2) of a polygon ``(K, 2)`` by the shoelace formula."""
    p = np.asarray(points, dtype=np.float64)
    x, y = p[:, 0], p[:, 1]
    return float(0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def _echo_figures(
    out: Path,
    seq: Any,
    images: list[Any],
    x: Any,
    manual: dict[int, Any],
    shown: list[int],
    summary: dict[str, Any],
) -> None:
    """The echo clip's contours over its annotated frames, and its area curve."""
    from modalmotion.io.figures import plot_contours_over_frames, plot_size_curve

    px = float(seq.spacing[0])
    extent = (
        -0.5 * px,
        (seq.shape[0] - 0.5) * px,
        (seq.shape[1] - 0.5) * px,
        -0.5 * px,
    )
    plot_contours_over_frames(
        [images[t][:, :, 0] for t in shown],
        extent,
        [x[t] for t in shown],
        [f"frame {t}: {manual[t]['phase']}" for t in shown],
        out / "echo_contours.png",
        manual=[manual[t]["points_mm"] for t in shown],
        window=(140.0, 225.0, 40.0, 150.0),
    )
    beats = summary.get("cycle", {}).get("beats", [])
    sizes = np.asarray(summary["areas_mm2"])
    plot_size_curve(
        summary["frame_times_s"],
        sizes,
        out / "echo_area.png",
        ed=[b["ed_frame"] for b in beats],
        es=[b["es_frame"] for b in beats],
        flagged=summary["flagged_frames"],
        reference=[(float(seq.times[t]), _area(manual[t]["points_mm"])) for t in shown],
        title="real echo clip (pydicom-data): LV cavity area, tracked with the "
        "echo preset",
    )


def _echo(out: Path, files: list[str], *, quick: bool) -> dict[str, Any]:
    """Track the real echo clip from its DICOM, against the shipped manual contours."""
    from modalmotion.imaging.contour import contour_from_polygon
    from modalmotion.imaging.pipeline import TrackingSettings, track
    from modalmotion.imaging.record import TrackRecord
    from modalmotion.imaging.scoring import score_track
    from modalmotion.io.data import echo_clip_path, echo_manual_contours
    from modalmotion.io.images import open_sequence
    from modalmotion.io.references import ReferenceContour

    seq = open_sequence(echo_clip_path())
    manual = {c["frame"]: c for c in echo_manual_contours()["contours"]}
    frames = 40 if quick else seq.n_frames
    start = contour_from_polygon(manual[0]["points_mm"], seq.affine, valve_plane=True)
    settings = TrackingSettings.preset("echo")
    assert seq.times is not None
    record = TrackRecord(start=start, times=seq.times, settings=settings)
    images = [seq.frame(t) for t in range(frames)]
    for done in track(iter(images), seq.affine, start, settings, valid=seq.valid):
        record.add(done)
    summary = record.summary()
    x = record.positions()
    annotated = [t for t in sorted(manual) if 0 < t < frames]
    # what 'modalmotion score' prints: each traced frame, each traced beat
    scored = score_track(
        x,
        [
            ReferenceContour(
                t,
                np.asarray(manual[t]["points_mm"]),
                manual[t]["phase"],
                manual[t]["beat"],
            )
            for t in annotated
        ],
    )
    px = float(seq.spacing[0])
    _echo_figures(out, seq, images, x, manual, [0, *annotated], summary)
    files += ["echo_contours.png", "echo_area.png"]
    return {
        "frames_tracked": frames,
        "pixel_size_mm": px,
        "dropped_repeated_frames": seq.info["duplicate_frames_dropped"],
        "against_manual": scored["frames"],
        "fac_against_manual": scored["beats"],
        "per_beat_fac_percent": summary.get("per_beat_change_percent", []),
        "heart_rate_bpm": summary.get("cycle", {}).get("heart_rate_bpm"),
        "flagged_frames": summary["flagged_frames"],
        "seconds_per_frame": summary["seconds_per_frame"],
    }


def _run_cli(argv: list[str]) -> None:
    """Run a modalmotion command in a child process (its own progress display)."""
    r = subprocess.run(
        [sys.executable, "-m", "modalmotion.cli", *argv],
        capture_output=True,
        text=True,
        check=False,
    )
    if r.returncode != 0:
        last = (r.stderr.strip() or r.stdout.strip()).splitlines()[-1:]
        raise InputError(f"demo: 'modalmotion {argv[0]}' failed: {last}")


def _cohort(out: Path, files: list[str], *, quick: bool) -> dict[str, Any]:
    """A small phantom cohort tracked by ``batch`` on a local Dask cluster."""
    phantom, batch = out / "cohort_phantom", out / "cohort_batch"
    for folder in (phantom, batch):  # the demo's own outputs of an earlier run
        if folder.is_dir() and not folder.is_symlink():
            shutil.rmtree(folder)
    n = 6
    steps = [
        ["phantom", "cohort", "--n", str(n), "--size", "32", "--frames", "8",
         "--out", str(phantom)],
        ["batch", str(phantom / "manifest.csv"), "--out", str(batch),
         "--workers", "2"],
    ]  # fmt: skip
    t0 = time.perf_counter()
    for argv in steps:
        _run_cli(argv)
    seconds = time.perf_counter() - t0

    def table(path: Path) -> dict[str, dict[str, str]]:
        with open(path, newline="", encoding="utf-8") as f:
            return {r["id"]: r for r in csv.DictReader(f)}

    rows, truth = table(batch / "cohort.csv"), table(phantom / "truth.csv")
    scores = table(batch / "cohort" / "scores.csv")
    analysis = json.loads((batch / "cohort" / "cohort.json").read_text("utf-8"))
    ids = list(rows)
    true_ef = np.array([float(truth[i]["ejection_fraction_percent"]) for i in ids])
    pc1 = np.array([float(scores[i]["score_1_mm"]) for i in ids])
    files += ["cohort_batch/cohort/cohort.png", "cohort_batch/cohort.csv"]
    return {
        "subjects": [
            {
                "id": i,
                "status": rows[i]["status"],
                "ejection_fraction_percent": float(
                    rows[i]["ejection_fraction_percent"]
                ),
                "true_ejection_fraction_percent": float(
                    truth[i]["ejection_fraction_percent"]
                ),
                "edv_ml": float(rows[i]["edv_ml"]),
                "true_edv_ml": float(truth[i]["edv_ml"]),
                "voxel_mm": truth[i]["voxel_mm"],
                "frames": int(truth[i]["frames"]),
                "seconds": float(rows[i]["seconds"]),
                "worker": rows[i]["worker"],
            }
            for i in ids
        ],
        "seconds": seconds,
        "subjects_mean_ef_percent": analysis["subjects_mean_metric"],
        "mean_motion_ef_percent": analysis["mean_motion_metric"],
        "mode1_explained": analysis["explained_variance"][0],
        "mode1_correlation_with_true_ef": float(np.corrcoef(pc1, true_ef)[0, 1]),
        "mode1_2sd_ef_percent": [
            analysis["mode1_minus_2sd_metric"],
            analysis["mode1_plus_2sd_metric"],
        ],
        "outliers": analysis["outliers"],
    }


def _whole_head(out: Path, files: list[str], *, quick: bool) -> dict[str, Any]:
    """The pydeface head through ``modalmotion head``: the whole skin, pushed."""
    from modalmotion.io.data import mr_head_path

    folder = out / "head_whole"
    if folder.is_dir() and not folder.is_symlink():
        shutil.rmtree(folder)  # the demo's own output of an earlier run
    frames = "8" if quick else "16"
    argv = ["head", str(mr_head_path()), "--out", str(folder), "--pushes", "nose",
            "--frames", frames, "--size", "384x384"]  # fmt: skip
    _run_cli(argv)
    figures = json.loads((folder / "head.json").read_text("utf-8"))
    files += [
        "head_whole/head_nose.gif",
        "head_whole/head_nose.mp4",
        "head_whole/head.html",
    ]
    return {
        "vertices": figures["vertices"],
        "faces": figures["faces"],
        "lattice": figures["lattice"],
        "modes": figures["modes"],
        "setup_seconds": figures["setup_seconds"],
        "reconstruct_seconds_per_frame": figures["pushes"]["nose"][
            "reconstruct_seconds_per_frame"
        ],
    }


def _phonons(out: Path, files: list[str]) -> None:
    """Branches of the bundled coupling examples along the usual paths."""
    from modalmotion.core.dynmat import Couplings, bands, kpath
    from modalmotion.io.figures import plot_branches

    examples = {
        "simple cubic (1st + 2nd neighbours)": (_SC, "G-X-M-G-R"),
    }
    for title, (pairs, path) in examples.items():
        couplings = Couplings.from_blocks(np.eye(3), pairs)
        k, distance, ticks = kpath(couplings, path)
        plot_branches(
            distance,
            bands(couplings, k).omega,
            ticks,
            out / "phonons_simple_cubic.png",
            title=f"{title}: {path}",
        )
        files.append("phonons_simple_cubic.png")


def _central(direction: tuple[int, int, int], k: float) -> np.ndarray:
    u = np.asarray(direction, dtype=float)
    u /= np.linalg.norm(u)
    return np.asarray(-k * np.outer(u, u))


_SC = [
    ((1, 0, 0), _central((1, 0, 0), 1.0)),
    ((0, 1, 0), _central((0, 1, 0), 1.0)),
    ((0, 0, 1), _central((0, 0, 1), 1.0)),
] + [
    (r, _central(r, 0.5))
    for r in ((1, 1, 0), (1, -1, 0), (1, 0, 1), (1, 0, -1), (0, 1, 1), (0, 1, -1))
]


def _lattices() -> dict[str, Lattice]:
    """One lattice of each topology of the report (and a mixed volume)."""
    return {
        "open-chain": Lattice.chain(6, closed=False),
        "closed-chain": Lattice.chain(6, closed=True),
        "plane": Lattice.plane(20, 20),
        "cylinder": Lattice.cylinder(16, 32),
        "torus": Lattice.torus(32, 32),
        "volume": Lattice.volume(8, 8, 8, closed=(False, False, True)),
    }


def _modes_step(out: Path, files: list[str], *, quick: bool) -> dict[str, Any]:
    """The lowest modes of each topology, against eigsh / eigh."""
    del out, files, quick
    summary = {}
    for name, lat in _lattices().items():
        p = min(12, lat.n_nodes)
        modes = lat.lowest_modes(p)
        ref = numeric_modes(lat.stiffness_matrix(), lat.mass_matrix(), p, rng=0)
        summary[name] = {
            "shape": list(lat.shape),
            "closed": list(lat.closed),
            "omega2": modes.omega2.tolist(),
            "multiplicity": modes.multiplicity.tolist(),
            "max_abs_error_vs_numeric": float(np.abs(ref.omega2 - modes.omega2).max()),
        }
    return summary


_ARTICLE = {"closed-chain": "a closed chain", "open-chain": "an open chain"}


def _dispersion_step(out: Path, files: list[str], *, quick: bool) -> None:
    """Dispersion curves of the chains and of an anisotropic cylinder."""
    del quick
    for name in ("closed-chain", "open-chain"):
        lat = Lattice.chain(6, closed=name == "closed-chain")
        path = out / f"dispersion_{name}.png"
        plot_dispersion(
            [dispersion_along_axis(lat, 0)],
            path,
            title=f"dispersion curve of {_ARTICLE[name]} (N=6)",
            labels=[name],
        )
        files.append(path.name)
    aniso = Lattice.cylinder(12, 24, stiffness=(1.0, 2.5))
    path = out / "dispersion_cylinder_anisotropic.png"
    plot_dispersion(
        [dispersion_along_axis(aniso, a) for a in range(2)],
        path,
        title="cylinder 12x24, stiffness (1, 2.5)",
        labels=["axis 0 open, K=1", "axis 1 closed, K=2.5"],
    )
    files.append(path.name)


def _mode_shapes_step(out: Path, files: list[str], *, quick: bool) -> None:
    """The lowest 12 mode shapes of a plane, a cylinder and a torus."""
    del quick
    for name, lat in (
        ("plane", Lattice.plane(24, 24)),
        ("cylinder", Lattice.cylinder(24, 48)),
        ("torus", Lattice.torus(32, 32)),
    ):
        path = out / f"modes_{name}.png"
        shape = "x".join(map(str, lat.shape))
        plot_mode_shapes(
            lat,
            lat.lowest_modes(12),
            path,
            title=f"lowest 12 modes of the {name} {shape}",
        )
        files.append(path.name)


def _fast_shape(quick: bool) -> tuple[int, int]:
    return (128, 128) if quick else (512, 512)


def _transform_step(out: Path, files: list[str], *, quick: bool) -> dict[str, Any]:
    """The fast transform against a bare DCT and a dense projection; errors vs p."""
    fast_shape = _fast_shape(quick)
    rng = np.random.default_rng(2026)
    timings, errors = {}, {}
    for name in ("plane", "cylinder", "torus"):
        lat = Lattice.from_topology(name, fast_shape)
        field = _smooth_field(fast_shape, rng).reshape(lat.n_nodes, 3)
        basis = lat.lowest_modes(50).vectors
        t_fast = _median_time(lambda lat=lat, f=field: lat.transform(f), 5)
        t_inv = _median_time(lambda lat=lat, f=field: lat.inverse_transform(f), 5)
        t_dct = _median_time(
            lambda f=field: scipy.fft.dctn(
                f.reshape(*fast_shape, 3), axes=(0, 1), norm="ortho"
            ),
            5,
        )
        t_dense = _median_time(lambda b=basis, f=field: b.T @ f, 5)
        err = truncation_error(lat, field)
        errors[name] = err
        timings[name] = {
            "forward_over_bare_dctn": t_fast / t_dct,
            "inverse_over_bare_dctn": t_inv / t_dct,
            "dense_projection_50_modes_over_forward_all_modes": t_dense / t_fast,
            "relative_error_at_p": {str(p): float(err[p]) for p in (10, 50, 200, 1000)},
            "p_for_5_percent_error": int(np.argmax(err <= 0.05)),
            "p_for_1_percent_error": int(np.argmax(err <= 0.01)),
        }
    path = out / "truncation_error.png"
    plot_truncation_error(
        errors, path, title=f"smooth field on {fast_shape}: error vs p"
    )
    files.append(path.name)
    return {"shape": list(fast_shape), "timings": timings}


def _head_step(out: Path, files: list[str], *, quick: bool) -> Any:
    from modalmotion.cli.demo_media import head_media

    return head_media(out, files, quick=quick)


def _quiet(step: Any) -> Any:
    """A step of the signature ``(out, files)`` as one of ``(out, files, quick=)``."""

    def run_step(out: Path, files: list[str], *, quick: bool) -> Any:
        del quick
        return step(out, files)

    return run_step


#: The demo's steps: summary key (None: nothing to keep), progress line, function.
_STEPS: tuple[tuple[str | None, str, Any], ...] = (
    ("modes", "lowest modes, checked against eigsh/eigh", _modes_step),
    (None, "dispersion curves", _dispersion_step),
    (None, "mode shapes", _mode_shapes_step),
    ("transform", "fast transform", _transform_step),
    ("dynamics", "modal dynamics: a tap on a membrane", _quiet(_dynamics)),
    (None, "phonon branches of 3x3 couplings", _quiet(_phonons)),
    ("heart", "heart phantom: track and modal analysis", _heart),
    ("echo", "real echo clip: LV tracked from its DICOM", _echo),
    ("cohort", "a phantom cohort on a local Dask cluster", _cohort),
    ("head", "MR head: face lattice, a push, viewer", _head_step),
    ("head_whole", "the whole MR head: embedded modes", _whole_head),
)


def run(out: Path, *, console: Console, quick: bool = False) -> int:
    """Write the tour to ``out`` and print a summary; return the exit status."""
    from modalmotion.cli.demo_media import write_report

    if out.exists() and not out.is_dir():
        raise InputError(f"--out {str(out)!r} is a file; give a folder")
    check_output_folder(out)
    out.mkdir(parents=True, exist_ok=True)
    summary: dict[str, Any] = {"files": []}
    with progress_bar(console) as progress:
        task = progress.add_task("demo", total=len(_STEPS) + 1)
        for key, description, step in _STEPS:
            progress.update(task, description=description)
            result = step(out, summary["files"], quick=quick)
            if key is not None:
                summary[key] = result
            progress.advance(task)
        progress.update(task, description="summary and report page")
        summary["files"] += ["summary.json", "index.html"]
        save_json(out / "summary.json", summary)
        write_report(out, summary)
        progress.advance(task)
    _print_tables(console, summary, out)
    return 0


def _echo_line(echo: dict[str, Any]) -> str:
    """The real clip's line of the summary: its scores against the manual contours."""
    rows = echo["against_manual"]
    beats = echo["fac_against_manual"]
    errors = [r["area_error_percent"] for r in rows]
    return (
        f"real echo clip ({echo['frames_tracked']} frames from its DICOM, "
        f"{echo['pixel_size_mm']:.3g} mm pixels, {len(echo['flagged_frames'])} "
        f"flagged) against the manual contours: min Dice "
        f"{min(r['dice'] for r in rows):.3f}, area error {min(errors):+.1f} to "
        f"{max(errors):+.1f} %; FAC per beat "
        + " / ".join(f"{b['fac_percent']:.0f}" for b in beats)
        + " % (traced "
        + " / ".join(f"{b['reference_fac_percent']:.0f}" for b in beats)
        + ")"
    )


def _print_tables(console: Console, summary: dict[str, Any], out: Path) -> None:
    """The terminal's summary: modes, transform, heart, echo clip, cohort."""
    table = Table(title="lowest modes (omega^2) of the report's topologies")
    for col in ("topology", "shape", "lowest omega^2 (multiplicity)"):
        table.add_column(col)
    table.add_column("max |analytic - numeric|", justify="right")
    for name, info in summary["modes"].items():
        firsts = ", ".join(
            f"{w:.4g}({m})"
            for w, m in list(zip(info["omega2"], info["multiplicity"], strict=True))[:6]
        )
        table.add_row(
            name,
            "x".join(map(str, info["shape"])),
            firsts,
            f"{info['max_abs_error_vs_numeric']:.1e}",
        )
    console.print(table)
    shape = tuple(summary["transform"]["shape"])
    t = Table(title=f"fast modal transform of a (N, 3) field on {shape} (median of 5)")
    for col in (
        "topology",
        "forward / bare dctn",
        "inverse / bare dctn",
        "dense 50-mode projection / forward",
        "p for 5 % error",
        "p for 1 % error",
    ):
        t.add_column(col, justify="right")
    for name, info in summary["transform"]["timings"].items():
        t.add_row(
            name,
            f"{info['forward_over_bare_dctn']:.2f}",
            f"{info['inverse_over_bare_dctn']:.2f}",
            f"{info['dense_projection_50_modes_over_forward_all_modes']:.2f}",
            str(info["p_for_5_percent_error"]),
            str(info["p_for_1_percent_error"]),
        )
    console.print(t)
    heart = summary["heart"]
    console.print(
        f"heart phantom ({heart['frames']} frames, {heart['voxel_mm']:.3g} mm voxels): "
        f"tracked EF {heart['ejection_fraction_percent']:.1f} % (truth "
        f"{heart['true_ejection_fraction_percent']:.1f} %); modes for 95/99 % of the "
        f"motion: true {heart['true_motion_modes_for_95_99']}, tracked "
        f"{heart['tracked_motion_modes_for_95_99']}"
    )
    console.print(_echo_line(summary["echo"]))
    c = summary["cohort"]
    console.print(
        f"phantom cohort of {len(c['subjects'])} subjects on 2 Dask workers "
        f"({c['seconds']:.0f} s): mean EF {c['subjects_mean_ef_percent']:.1f} %, the "
        f"mean motion's {c['mean_motion_ef_percent']:.1f} %; mode of variation 1 vs "
        f"true EF r = {c['mode1_correlation_with_true_ef']:+.2f}"
    )
    console.print(
        f"wrote {len(summary['files'])} files to {out}/ (open {out / 'index.html'})"
    )
