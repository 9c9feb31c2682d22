"""``modalmotion dispersion --couplings``: branches of the dynamical matrix."""

from __future__ import annotations

import argparse
import json

import numpy as np
from rich.console import Console
from rich.table import Table

from modalmotion.cli.options import parse_shape
from modalmotion.core.dynmat import Couplings, allowed_kpoints, bands, kpath
from modalmotion.errors import InputError
from modalmotion.io.couplings import load_couplings

__all__ = ["run_phonon_dispersion"]


def run_phonon_dispersion(args: argparse.Namespace) -> int:
    """Branches omega_s(k) of a lattice with 3x3 couplings."""
    if args.topology is not None:
        raise InputError("give either --couplings or --topology, not both")
    couplings = load_couplings(args.couplings)
    if (args.path is None) == (not args.all_k):
        raise InputError("give exactly one of --path (as G-X-M-G) or --all-k")
    if args.all_k:
        return _all_wave_vectors(args, couplings)
    kpoints, distance, ticks = kpath(couplings, args.path)
    result = bands(couplings, kpoints)
    if args.out is not None:
        from modalmotion.io.figures import plot_branches

        plot_branches(
            distance,
            result.omega,
            ticks,
            args.out,
            title=f"{args.couplings}: {args.path}",
        )
    if args.json:
        print(
            json.dumps(
                {
                    "kpoints": result.kpoints.tolist(),
                    "omega2": result.omega2.tolist(),
                    "distance": distance.tolist(),
                    "ticks": [[float(t), name] for t, name in ticks],
                }
            )
        )
        return 0
    console = Console(highlight=False)
    table = Table(title=f"branches along {args.path}")
    for name in ("point", "k (fractional)", "omega_1", "omega_2", "omega_3"):
        table.add_column(name, justify="right")
    for t, name in ticks:
        i = int(np.argmin(np.abs(distance - t)))
        table.add_row(
            name,
            str(np.round(kpoints[i], 4).tolist()),
            *[f"{v:.6g}" for v in result.omega[i]],
        )
    console.print(table)
    if args.out is not None:
        console.print(f"wrote {args.out}")
    return 0


def _all_wave_vectors(args: argparse.Namespace, couplings: Couplings) -> int:
    """``--all-k``: each branch's range over the wave vectors of ``--cells``."""
    if args.cells is None:
        raise InputError("--all-k needs --cells, one count per axis, as 8x8x8")
    cells = parse_shape(args.cells)
    if len(cells) != couplings.ndim:
        raise InputError(
            f"--cells {args.cells!r} has {len(cells)} counts for a lattice with "
            f"{couplings.ndim} primitive vectors"
        )
    result = bands(couplings, allowed_kpoints(cells))
    if args.json:
        print(
            json.dumps(
                {"kpoints": result.kpoints.tolist(), "omega2": result.omega2.tolist()}
            )
        )
        return 0
    w = result.omega
    console = Console(highlight=False)
    table = Table(title=f"{len(w)} allowed wave vectors of {args.couplings}")
    for name in ("branch", "min omega", "max omega"):
        table.add_column(name, justify="right")
    for s in range(3):
        table.add_row(str(s), f"{w[:, s].min():.6g}", f"{w[:, s].max():.6g}")
    console.print(table)
    return 0
