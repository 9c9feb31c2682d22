"""``modalmotion analyze DIR``: the modal analysis of a tracked motion, into DIR."""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console
from rich.table import Table

from modalmotion.core import Lattice
from modalmotion.errors import InputError
from modalmotion.imaging.analysis import motion_spectrum
from modalmotion.io import save_json, save_npz

__all__ = ["register"]


def _load_track(folder: Path) -> dict[str, Any]:
    path = folder / "track.npz"
    if not path.is_file():
        raise InputError(
            f"{str(folder)!r} has no track.npz; run 'modalmotion track' first"
        )
    try:
        with np.load(path, allow_pickle=False) as f:
            data = {k: f[k] for k in f.files}
    except (OSError, ValueError, EOFError) as exc:
        raise InputError(
            f"{str(path)!r} is not a readable track file ({exc})"
        ) from None
    for key in ("nodes", "grid", "times"):
        if key not in data:
            raise InputError(f"{str(path)!r} lacks {key!r}; it is not a track file")
    nodes, grid = data["nodes"], tuple(int(v) for v in data["grid"])
    if len(grid) == 3:
        if "box" not in data or data["box"].shape != (2, 3) or nodes.ndim != 3:
            raise InputError(f"{str(path)!r}: an embedded track without its box")
        return data
    if (
        len(grid) not in (1, 2)
        or nodes.ndim != 3
        or nodes.shape[1:]
        != (
            math.prod(grid),
            3,
        )
    ):
        raise InputError(f"{str(path)!r}: nodes {nodes.shape} do not match grid {grid}")
    return data


def run_analyze(args: argparse.Namespace) -> int:
    """Energy spectrum, modes for 95/99 %, errors against p, dominant amplitudes."""
    from modalmotion.io.figures import plot_dominant_modes, plot_truncation_error

    folder = Path(args.folder)
    data = _load_track(folder)
    nodes, grid, times = (
        data["nodes"],
        tuple(int(v) for v in data["grid"]),
        data["times"],
    )
    if nodes.shape[0] < 2:
        raise InputError("the track has a single frame; there is no motion to analyse")
    u = nodes - nodes[:1]
    if len(grid) == 3:  # a surface embedded in a volume lattice
        from modalmotion.core import EmbeddedModes
        from modalmotion.imaging.analysis import embedded_spectrum

        lattice = Lattice.volume(*grid, closed=False)
        top = min(100, lattice.n_nodes, nodes.shape[1])
        p = top if args.modes is None else args.modes
        if not 1 <= p <= top:
            raise InputError(f"--modes {args.modes} is outside 1..{top}")
        emb = EmbeddedModes(lattice.lowest_modes(top), data["box"][0], data["box"][1])
        spectrum = embedded_spectrum(emb, nodes[0], nodes)
        fit = (
            emb
            if p == top
            else EmbeddedModes(lattice.lowest_modes(p), data["box"][0], data["box"][1])
        )
        modes = fit.modes
        amplitudes = np.stack([fit.project(nodes[0], ut) for ut in u])  # (T, p, 3)
        n_modes_total = top
    else:
        # a contour (one size) is a closed chain, a surface a cylinder lattice
        lattice = (
            Lattice.chain(grid[0], closed=True)
            if len(grid) == 1
            else Lattice.cylinder(*grid)
        )
        spectrum = motion_spectrum(lattice, nodes)
        p = lattice.n_nodes if args.modes is None else args.modes
        if not 1 <= p <= lattice.n_nodes:
            raise InputError(f"--modes {args.modes} is outside 1..{lattice.n_nodes}")
        modes = lattice.lowest_modes(min(p, lattice.n_nodes))
        amplitudes = np.stack([modes.project(ut) for ut in u])  # (T, p, 3)
        n_modes_total = lattice.n_nodes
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
    displacement = np.linalg.norm(u, axis=-1)  # (T, N)
    save_npz(
        folder / "analysis.npz",
        energy=spectrum.energy,
        cumulative=spectrum.cumulative,
        rms_error_mm=spectrum.rms_error_mm,
        wavenumbers=spectrum.wavenumbers,
        amplitudes=amplitudes,
        node_displacement_mm=displacement,
    )
    summary_path = folder / "summary.json"
    summary: dict[str, Any] = {}
    if summary_path.is_file():
        try:
            summary = json.loads(summary_path.read_text(encoding="utf-8"))
        except json.JSONDecodeError:
            summary = {}
    checkpoints = [m for m in (1, 5, 10, 20, 60, 100) if m <= n_modes_total]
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
    console = Console(highlight=False, quiet=args.quiet)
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
    return 0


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
