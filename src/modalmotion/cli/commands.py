"""The subcommands ``modes``, ``dispersion``, ``transform`` and ``demo``."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console
from rich.table import Table

from modalmotion.cli.options import (
    add_lattice_options,
    check_count,
    check_named,
    lattice_from_args,
)
from modalmotion.core import Lattice, ModeSet, dispersion_along_axis, truncation_error
from modalmotion.core._validate import check_fits_in_memory
from modalmotion.errors import InputError
from modalmotion.io import load_field, refuse_overwrite, save_npy, save_npz
from modalmotion.io.atomic import check_output_files

__all__ = ["register"]

_MAX_ROWS = 40


def _console() -> Console:
    return Console(highlight=False)


def _modes_table(modes: ModeSet, title: str, *, max_rows: int = _MAX_ROWS) -> Table:
    table = Table(title=title)
    for name in ("#", "omega^2", "omega", "wavenumbers", "multiplicity"):
        table.add_column(name, justify="right")
    for i in range(min(modes.n_modes, max_rows)):
        k = ", ".join(str(int(v)) for v in modes.wavenumbers[i])
        table.add_row(
            str(i),
            f"{modes.omega2[i]:.10g}",
            f"{modes.omega[i]:.10g}",
            f"({k})",
            str(int(modes.multiplicity[i])),
        )
    if modes.n_modes > max_rows:
        table.caption = (
            f"... {modes.n_modes - max_rows} more modes (use --json for all)"
        )
    return table


def _lattice_json(lattice: Lattice) -> dict[str, Any]:
    return {
        "topology": lattice.topology,
        "shape": list(lattice.shape),
        "closed": list(lattice.closed),
        "stiffness": list(lattice.stiffness),
        "mass": lattice.mass,
    }


def _cut_note(modes: ModeSet) -> str:
    last = int(modes.multiplicity[-1])
    return (
        f"note: the last mode belongs to a {last}-fold degenerate cluster that --count "
        f"{modes.n_modes} cuts; the subspace of the lowest {modes.n_modes} modes is "
        "not "
        "unique (the tie rule picks by wave index)"
    )


LONG_SEARCH = 10**6
"""Modes from which ``modes`` shows a spinner while it searches (about a second)."""

JSON_BYTES = 400
"""Bytes of memory a mode takes in ``modes --json`` (measured 290: lists and text)."""


def _check_modes_request(
    args: argparse.Namespace, lattice: Lattice, count: int
) -> None:
    """The output and memory checks of ``modes``, before the search (not after)."""
    if args.save is not None:
        refuse_overwrite([args.save], [])
        check_named("--save", args.save, ".npz")
        check_output_files(args.save)
        check_fits_in_memory(
            8 * lattice.n_nodes * count,
            f"--save: vectors of {lattice.n_nodes} x {count} float64",
            "ask for fewer modes, or leave out --save (the table needs no vectors)",
        )
    if args.json:
        check_fits_in_memory(
            JSON_BYTES * count,
            f"--json for {count} modes",
            "ask for fewer modes, or use --save (binary)",
        )


def _search_modes(lattice: Lattice, count: int) -> ModeSet:
    """The lowest modes, with a spinner on stderr from :data:`LONG_SEARCH` modes."""
    if count < LONG_SEARCH:
        return lattice.lowest_modes(count)
    with Console(stderr=True, highlight=False).status(
        f"searching the {count} lowest modes of {lattice.n_nodes} nodes"
    ):
        return lattice.lowest_modes(count)


def run_modes(args: argparse.Namespace) -> int:
    """Print the lowest modes of a lattice."""
    lattice = lattice_from_args(args)
    count = check_count(args.count, lattice)
    _check_modes_request(args, lattice, count)
    modes = _search_modes(lattice, count)
    if args.save is not None:
        save_npz(
            args.save,
            omega2=np.asarray(modes.omega2),
            vectors=np.asarray(modes.vectors),
            wavenumbers=np.asarray(modes.wavenumbers),
            multiplicity=np.asarray(modes.multiplicity),
            shape=np.asarray(lattice.shape, dtype=np.int64),
            closed=np.asarray(lattice.closed, dtype=bool),
            stiffness=np.asarray(lattice.stiffness),
            mass=np.asarray(lattice.mass),
        )
    if args.json:
        payload = {
            **_lattice_json(lattice),
            "n_modes": modes.n_modes,
            "omega2": modes.omega2.tolist(),
            "omega": modes.omega.tolist(),
            "wavenumbers": modes.wavenumbers.tolist(),
            "multiplicity": modes.multiplicity.tolist(),
            "cuts_cluster": modes.cuts_cluster,
        }
        print(json.dumps(payload))
        return 0
    console = _console()
    shape = "x".join(map(str, lattice.shape))
    console.print(
        _modes_table(
            modes, f"lowest {modes.n_modes} modes of the {lattice.topology} {shape}"
        )
    )
    if modes.cuts_cluster:
        console.print(_cut_note(modes))
    if args.save is not None:
        console.print(f"saved {args.save}")
    return 0


def run_dispersion(args: argparse.Namespace) -> int:
    """Plot (and optionally print) the dispersion curves along each axis."""
    from modalmotion.io.figures import plot_dispersion

    refuse_overwrite([args.out], [args.couplings] if args.couplings else [])
    check_named("--out", args.out, ".png")
    check_output_files(args.out)
    if args.couplings is not None:
        from modalmotion.cli.phonons import run_phonon_dispersion

        return run_phonon_dispersion(args)
    if args.topology is None or args.shape is None:
        raise InputError(
            "dispersion needs --topology and --shape (a spring lattice) or --couplings "
            "with --cells (3x3 couplings)"
        )
    if args.cells is not None or args.path is not None or args.all_k:
        raise InputError("--cells, --path and --all-k go with --couplings")
    lattice = lattice_from_args(args)
    curves = [dispersion_along_axis(lattice, a) for a in range(lattice.ndim)]
    labels = [
        f"axis {c.axis} ({'closed' if c.closed else 'open'}, "
        f"N={lattice.shape[c.axis]}, "
        f"K={lattice.stiffness[c.axis]:g})"
        for c in curves
    ]
    shape = "x".join(map(str, lattice.shape))
    if args.out is not None:
        plot_dispersion(
            curves,
            args.out,
            title=f"dispersion of the {lattice.topology} {shape}",
            labels=labels,
        )
    if args.json:
        print(json.dumps(_dispersion_json(lattice, curves)))
        return 0
    _print_dispersion(curves, labels, args.out)
    return 0


def _dispersion_json(lattice: Lattice, curves: list[Any]) -> dict[str, Any]:
    """The ``--json`` record of the dispersion curves along each axis."""
    return {
        **_lattice_json(lattice),
        "axes": [
            {
                "axis": c.axis,
                "closed": c.closed,
                "k_modes": c.k_modes.tolist(),
                "omega_modes": c.omega_modes.tolist(),
            }
            for c in curves
        ],
    }


def _print_dispersion(curves: list[Any], labels: list[str], out: Any) -> None:
    """One table of (k, omega) per axis, then the figure written."""
    console = _console()
    for c, label in zip(curves, labels, strict=True):
        table = Table(title=label)
        table.add_column("k (rad/spacing)", justify="right")
        table.add_column("omega", justify="right")
        for k, w in zip(c.k_modes[:_MAX_ROWS], c.omega_modes[:_MAX_ROWS], strict=True):
            table.add_row(f"{k:.6g}", f"{w:.6g}")
        console.print(table)
    if out is not None:
        console.print(f"wrote {out}")


def run_transform(args: argparse.Namespace) -> int:
    """Project a displacement field onto the lowest modes."""
    refuse_overwrite([args.out], [args.field])
    check_named("--out", args.out, ".npy")
    check_output_files(args.out)
    lattice = lattice_from_args(args)
    count = check_count(args.count, lattice)
    field = load_field(args.field)
    try:
        modes = lattice.lowest_modes(count)
        amplitudes = modes.project(field)
        error = float(truncation_error(lattice, field)[count])
    except InputError as exc:
        raise InputError(f"{args.field}: {exc}") from None
    if args.out is not None:
        save_npy(args.out, amplitudes)
    if args.json:
        print(
            json.dumps(
                {
                    **_lattice_json(lattice),
                    "n_modes": count,
                    "amplitudes": amplitudes.tolist(),
                    "wavenumbers": modes.wavenumbers.tolist(),
                    "relative_error": error,
                }
            )
        )
        return 0
    console = _console()
    table = Table(
        title=f"amplitudes of {Path(args.field).name} on the lowest {count} modes"
    )
    for name in (
        "#",
        "wavenumbers",
        "omega^2",
        *[f"q[{c}]" for c in range(amplitudes.shape[1])],
    ):
        table.add_column(name, justify="right")
    for i in range(min(count, _MAX_ROWS)):
        k = ", ".join(str(int(v)) for v in modes.wavenumbers[i])
        table.add_row(
            str(i),
            f"({k})",
            f"{modes.omega2[i]:.6g}",
            *[f"{v:.6g}" for v in amplitudes[i]],
        )
    console.print(table)
    console.print(
        f"relative reconstruction error with {count} modes: {100 * error:.4g} %"
    )
    if args.out is not None:
        console.print(f"saved {args.out} (shape {amplitudes.shape})")
    return 0


def run_demo(args: argparse.Namespace) -> int:
    """Run the main job on bundled data and write its report page."""
    from modalmotion.cli.demo import run

    return run(Path(args.out), console=_console(), quick=args.quick)


def register(sub: Any) -> None:
    """Add the subcommands to an argparse subparsers object.

    One way for all: each subcommand has a ``register(sub)`` function, called
    in the order ``--help`` lists them.
    """
    from modalmotion.cli import (
        analyze,
        animate,
        batch,
        cohort,
        head,
        mesh,
        phantom,
        score,
        simulate,
        track,
        view,
    )

    for registrar in (
        simulate.register,
        phantom.register,
        track.register,
        analyze.register,
        score.register,
        batch.register,
        mesh.register,
        head.register,
        cohort.register,
        view.register,
        animate.register,
        _register_modes,
        _register_dispersion,
        _register_transform,
        _register_demo,
    ):
        registrar(sub)


def _register_modes(sub: Any) -> None:
    p = sub.add_parser(
        "modes",
        help="lowest analytic vibration modes of a lattice",
        description="Lowest analytic vibration modes of a lattice (ascending omega, "
        "ties by wave index).",
    )
    add_lattice_options(p)
    p.add_argument("--count", type=int, required=True, help="number of modes, 1..N")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument(
        "--save", metavar="MODES.npz", help="write omega2, vectors, wavenumbers"
    )
    p.set_defaults(run=run_modes)


def _register_dispersion(sub: Any) -> None:
    p = sub.add_parser(
        "dispersion",
        help="dispersion curves omega(k): spring lattices or 3x3 couplings",
        description="Dispersion curves omega(k): along each axis of a spring lattice "
        "(--topology, --shape), or the three branches of a lattice with 3x3 couplings "
        "(--couplings FILE.json with --path G-X-M-G-R, or --all-k with --cells 8x8x8).",
    )
    add_lattice_options(p, required=False)
    group = p.add_argument_group("3x3 couplings (dynamical matrix)")
    group.add_argument(
        "--couplings", metavar="FILE.json", help="coupling file (examples/*.json)"
    )
    group.add_argument("--cells", help="cells per axis, as 8x8x8 (Born-von Karman)")
    group.add_argument("--path", help="named points joined by '-', as G-X-M-G-R")
    group.add_argument(
        "--all-k",
        action="store_true",
        help="every allowed wave vector of the first Brillouin zone (needs --cells)",
    )
    p.add_argument("--out", metavar="CURVE.png", help="write the plot as PNG")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run_dispersion)


def _register_transform(sub: Any) -> None:
    p = sub.add_parser(
        "transform",
        help="modal amplitudes of a displacement field",
        description="Project a displacement field (.npy, (N, 3) or (*shape, 3)) onto "
        "the lowest modes and report the reconstruction error.",
    )
    p.add_argument("field", metavar="FIELD.npy", help="the displacement field")
    add_lattice_options(p)
    p.add_argument("--count", type=int, required=True, help="number of modes p, 1..N")
    p.add_argument("--out", metavar="COEFFS.npy", help="write the (p, 3) amplitudes")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run_transform)


def _register_demo(sub: Any) -> None:
    p = sub.add_parser(
        "demo",
        help="the main job on bundled data, with a report page",
        description="Run the main job on bundled data and write a report page: the "
        "analytic modes against eigsh, dispersion curves, the fast transform, modal "
        "dynamics, phonons, the heart phantom tracked, the real echo clip from its "
        "DICOM, a phantom cohort on Dask, the MR head (a face patch and the whole "
        "skin).",
    )
    p.add_argument("--out", default="demo-out", help="output folder (default demo-out)")
    p.add_argument("--quick", action="store_true", help="smaller sizes, for tests")
    p.set_defaults(run=run_demo)
