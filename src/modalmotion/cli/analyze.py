"""``modalmotion analyze DIR``: the modal analysis of a tracked motion, into DIR."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console
from rich.table import Table

from modalmotion._typing import FloatArray
from modalmotion.cli.options import track_folder
from modalmotion.core import Lattice
from modalmotion.errors import InputError
from modalmotion.imaging.analysis import motion_spectrum
from modalmotion.io import save_json, save_npz
from modalmotion.io.tracks import load_track

__all__ = ["register"]


def _modal_analysis(
    data: Any, nodes: FloatArray, requested: int | None
) -> tuple[Any, Any, FloatArray, int]:
    """The spectrum, the fitted modes, their amplitudes ``(T, p, 3)`` and the total.

    A contour's modes are a closed chain's, a lattice surface's a cylinder's,
    a surface embedded in a volume lattice the lowest 100 of that lattice.
    """
    grid = tuple(int(v) for v in data["grid"])
    u = nodes - nodes[:1]
    if len(grid) == 3:  # a surface embedded in a volume lattice
        from modalmotion.core import EmbeddedModes
        from modalmotion.imaging.analysis import embedded_spectrum

        lattice = Lattice.volume(*grid, closed=False)
        top = min(100, lattice.n_nodes, nodes.shape[1])
        p = top if requested is None else requested
        if not 1 <= p <= top:
            raise InputError(f"--modes {requested} is outside 1..{top}")
        box = data["box"]
        emb = EmbeddedModes(lattice.lowest_modes(top), box[0], box[1])
        spectrum = embedded_spectrum(emb, nodes[0], nodes)
        fit = (
            emb if p == top else EmbeddedModes(lattice.lowest_modes(p), box[0], box[1])
        )
        amplitudes = np.stack([fit.project(nodes[0], ut) for ut in u])
        return spectrum, fit.modes, amplitudes, top
    lattice = (
        Lattice.chain(grid[0], closed=True)
        if len(grid) == 1
        else Lattice.cylinder(*grid)
    )
    spectrum = motion_spectrum(lattice, nodes)
    p = lattice.n_nodes if requested is None else requested
    if not 1 <= p <= lattice.n_nodes:
        raise InputError(f"--modes {requested} is outside 1..{lattice.n_nodes}")
    modes = lattice.lowest_modes(p)
    amplitudes = np.stack([modes.project(ut) for ut in u])
    return spectrum, modes, amplitudes, lattice.n_nodes


def run_analyze(args: argparse.Namespace) -> int:
    """Energy spectrum, modes for 95/99 %, errors against p, dominant amplitudes."""
    from modalmotion.io.figures import plot_dominant_modes, plot_truncation_error

    folder = track_folder(args.folder)
    data = load_track(folder / "track.npz")
    summary = _read_summary(folder)  # a damaged one refused before any output
    nodes, times = data["nodes"], data["times"]
    if nodes.shape[0] < 2:
        raise InputError("the track has a single frame; there is no motion to analyse")
    spectrum, modes, amplitudes, n_total = _modal_analysis(data, nodes, args.modes)
    plot_dominant_modes(
        times,
        amplitudes,
        modes,
        folder / "dominant_modes.png",
        title="dominant modal amplitudes over the cycle",
    )
    rel = spectrum.rms_error_mm / spectrum.rms_displacement_mm
    plot_truncation_error(
        {"tracked motion": rel},
        folder / "error_vs_modes.png",
        title="RMS reconstruction error / RMS displacement",
    )
    displacement = np.linalg.norm(nodes - nodes[:1], axis=-1)  # (T, N)
    save_npz(
        folder / "analysis.npz",
        energy=spectrum.energy,
        cumulative=spectrum.cumulative,
        rms_error_mm=spectrum.rms_error_mm,
        wavenumbers=spectrum.wavenumbers,
        amplitudes=amplitudes,
        node_displacement_mm=displacement,
    )
    checkpoints = [m for m in (1, 5, 10, 20, 60, 100) if m <= n_total]
    summary = _updated_summary(
        folder, summary, spectrum, rel, checkpoints, displacement
    )
    _print_analysis(folder, spectrum, rel, checkpoints, summary, quiet=args.quiet)
    return 0


def _read_summary(folder: Path) -> dict[str, Any]:
    """The track's ``summary.json`` (empty when missing), read before any output.

    A damaged one (not a JSON object) is refused, never replaced: it holds
    the track's own figures (the EF, the confidence), which the analysis
    cannot rebuild.
    """
    summary_path = folder / "summary.json"
    if not summary_path.is_file():
        return {}
    try:
        summary = json.loads(summary_path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputError(
            f"{str(summary_path)!r} is not valid JSON ({exc}); it holds the "
            "track's figures, so it is not replaced: restore it (run "
            "'modalmotion track' again) or move it away"
        ) from None
    if not isinstance(summary, dict):
        raise InputError(
            f"{str(summary_path)!r} holds a JSON {type(summary).__name__}, not "
            "the object 'modalmotion track' writes; restore it or move it away"
        )
    return summary


def _updated_summary(
    folder: Path,
    summary: dict[str, Any],
    spectrum: Any,
    rel: FloatArray,
    checkpoints: list[int],
    displacement: FloatArray,
) -> dict[str, Any]:
    """``summary`` with the analysis's figures added, saved as ``summary.json``."""
    summary_path = folder / "summary.json"
    summary.update(
        {
            "modes_for_95_percent": spectrum.modes_for(0.95),
            "modes_for_99_percent": spectrum.modes_for(0.99),
            "rms_displacement_mm": spectrum.rms_displacement_mm,
            "rms_error_mm_at_p": {
                str(m): float(spectrum.rms_error_mm[m]) for m in checkpoints
            },
            "rms_error_percent_at_p": {
                str(m): float(100 * rel[m]) for m in checkpoints
            },
            "max_node_displacement_mm": float(displacement.max()),
        }
    )
    save_json(summary_path, summary)
    return summary


def _print_analysis(
    folder: Path,
    spectrum: Any,
    rel: FloatArray,
    checkpoints: list[int],
    summary: dict[str, Any],
    *,
    quiet: bool,
) -> None:
    console = Console(highlight=False, quiet=quiet)
    table = Table(title=f"modal analysis of {folder / 'track.npz'}")
    table.add_column("modes p", justify="right")
    table.add_column("energy", justify="right")
    table.add_column("RMS error mm", justify="right")
    table.add_column("% of RMS displacement", justify="right")
    for m in checkpoints:
        table.add_row(
            str(m),
            f"{100 * spectrum.cumulative[m]:.2f} %",
            f"{spectrum.rms_error_mm[m]:.4g}",
            f"{100 * rel[m]:.3g}",
        )
    console.print(table)
    console.print(
        f"95 % of the energy: {summary['modes_for_95_percent']} modes; "
        f"99 %: {summary['modes_for_99_percent']} modes"
    )


def register(sub: Any) -> None:
    """Add the ``analyze`` subcommand."""
    p = sub.add_parser(
        "analyze",
        help="modal analysis of a tracked motion (DIR from 'track')",
        description="Energy spectrum of the tracked motion U_t = X_t - X_0 over all "
        "modes, the modes needed for 95 and 99 %% of it, the reconstruction error "
        "against the number of modes, and the dominant amplitudes over the cycle; "
        "written into DIR (analysis.npz, PNGs, summary.json).",
    )
    p.add_argument("folder", metavar="DIR", help="output folder of 'modalmotion track'")
    p.add_argument(
        "--modes", type=int, help="modes for the amplitude plot (default all)"
    )
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(run=run_analyze)
