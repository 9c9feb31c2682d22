"""``modalmotion simulate``: the response of a lattice to nodal forces."""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console

from modalmotion.cli._output import print_summary, progress_bar
from modalmotion.cli.options import (
    add_lattice_options,
    check_count,
    check_named,
    lattice_from_args,
)
from modalmotion.core import Lattice
from modalmotion.dynamics import (
    ModalTrajectory,
    SimulationInterrupted,
    damping_coefficients,
    simulate,
)
from modalmotion.errors import InputError
from modalmotion.io import refuse_overwrite, save_npz
from modalmotion.io.atomic import check_output_files

__all__ = ["register"]


def parse_force(
    text: str, lattice: Lattice
) -> tuple[tuple[int, ...], np.ndarray, float, float]:
    """Parse ``I,J:FX,FY,FZ[@T0-T1]`` into (node, force (3,), t0, t1)."""
    usage = "use I,J:FX,FY,FZ[@T0-T1] (a grid index, a force, a time window)"
    node_part, sep, rest = text.partition(":")
    if not sep:
        raise InputError(f"--force {text!r} has no ':'; {usage}")
    force_part, at, window = rest.partition("@")
    try:
        node = tuple(int(v) for v in node_part.split(","))
    except ValueError:
        raise InputError(
            f"--force {text!r}: node {node_part!r} is not integers; {usage}"
        ) from None
    if len(node) != lattice.ndim:
        raise InputError(
            f"--force {text!r}: node {node_part!r} has {len(node)} indices for a "
            f"lattice with {lattice.ndim} axes"
        )
    if any(not 0 <= i < n for i, n in zip(node, lattice.shape, strict=True)):
        shape = "x".join(map(str, lattice.shape))
        raise InputError(
            f"--force {text!r}: node {node} is outside the {shape} lattice; "
            f"indices run from 0 to size-1 per axis"
        )
    try:
        force = np.array([float(v) for v in force_part.split(",")])
    except ValueError:
        raise InputError(
            f"--force {text!r}: {force_part!r} is not numbers; {usage}"
        ) from None
    if force.shape != (3,) or not np.all(np.isfinite(force)):
        raise InputError(f"--force {text!r}: give three finite components FX,FY,FZ")
    t0, t1 = 0.0, math.inf
    if at:
        lo, dash, hi = window.partition("-")
        try:
            t0, t1 = float(lo), float(hi) if dash else float(lo)
        except ValueError:
            raise InputError(
                f"--force {text!r}: window {window!r} is not T0-T1"
            ) from None
        if not (math.isfinite(t0) and t0 >= 0 and t1 >= t0):
            raise InputError(
                f"--force {text!r}: window {window!r} needs 0 <= T0 <= T1 (finite T0)"
            )
    return node, force, t0, t1


def _pulses(
    lattice: Lattice, forces: list[Any]
) -> list[tuple[np.ndarray, float, float]]:
    """Each --force as a rectangular pulse: a nodal force held from T0 to T1."""
    out = []
    for node, vector, t0, t1 in forces:
        nodal = np.zeros((lattice.n_nodes, 3))
        nodal[np.ravel_multi_index(node, lattice.shape)] = vector
        out.append((nodal, t0, t1))
    return out


def _save_run(path: str, traj: ModalTrajectory, lattice: Lattice) -> None:
    save_npz(
        path,
        times=np.asarray(traj.times),
        displacements=traj.displacements(),
        amplitudes=np.asarray(traj.amplitudes),
        velocities=np.asarray(traj.velocities),
        energy=traj.energy,
        omega2=np.asarray(traj.modes.omega2),
        wavenumbers=np.asarray(traj.modes.wavenumbers),
        damping=np.asarray(traj.damping),
        shape=np.asarray(lattice.shape, dtype=np.int64),
        closed=np.asarray(lattice.closed, dtype=bool),
        completed=np.asarray(traj.completed),
    )


def _plots(out: Path, traj: ModalTrajectory) -> list[Path]:
    from modalmotion.io.figures import plot_dominant_modes, plot_energy

    stem = out.with_suffix("")
    return [
        plot_dominant_modes(
            traj.times,
            traj.amplitudes,
            traj.modes,
            stem.with_name(stem.name + "_amplitudes.png"),
            title="dominant modal amplitudes",
        ),
        plot_energy(
            traj.times,
            traj.energy,
            stem.with_name(stem.name + "_energy.png"),
            title="modal energy",
        ),
    ]


def _time_step(text: str) -> float:
    """``--dt``: a finite number > 0."""
    try:
        dt = float(text)
    except ValueError:
        raise InputError(f"--dt {text!r} is not a number") from None
    if not (math.isfinite(dt) and dt > 0):
        raise InputError(f"--dt {text!r} must be a finite number > 0")
    return dt


def _rayleigh(text: str | None) -> tuple[float, float]:
    """``--damping ALPHA[,BETA]``: the Rayleigh coefficients (0, 0 when absent)."""
    if text is None:
        return 0.0, 0.0
    parts = text.split(",")
    if len(parts) > 2:
        raise InputError(f"--damping {text!r}: give ALPHA,BETA (two numbers)")
    try:
        return float(parts[0]), float(parts[1]) if len(parts) > 1 else 0.0
    except ValueError:
        raise InputError(f"--damping {text!r} is not ALPHA,BETA") from None


def run_simulate(args: argparse.Namespace) -> int:
    """Simulate the response of a lattice to nodal forces."""
    refuse_overwrite([args.out], [])
    check_named("--out", args.out, ".npz")
    check_output_files(args.out)
    lattice = lattice_from_args(args)
    p = check_count(args.modes, lattice)
    forces = [parse_force(text, lattice) for text in args.force]
    dt = _time_step(args.dt)
    if args.steps < 1:
        raise InputError(f"--steps {args.steps} must be an integer >= 1")
    alpha, beta = _rayleigh(args.damping)
    bytes_needed = 8 * (args.steps + 1) * lattice.n_nodes * 3
    from modalmotion.core._validate import check_fits_in_memory

    check_fits_in_memory(
        bytes_needed,
        "displacements of the run",
        "use fewer --steps or a smaller lattice",
    )
    modes = lattice.lowest_modes(p)
    damping = damping_coefficients(modes.omega2, alpha=alpha, beta=beta)
    console = Console(highlight=False)
    status = 0
    with progress_bar(console) as progress:
        task = progress.add_task("simulating", total=args.steps)
        try:
            traj = simulate(
                modes,
                dt=dt,
                n_steps=args.steps,
                pulses=_pulses(lattice, forces),
                damping=damping,
                method=args.method,
                callback=lambda k: progress.update(task, completed=k),
            )
        except SimulationInterrupted as exc:
            traj = exc.partial
            status = 130
    _save_run(args.out, traj, lattice)
    written = [Path(args.out)]
    if args.plot:
        written += _plots(Path(args.out), traj)
    disp = np.linalg.norm(traj.displacement(-1), axis=1)
    print_summary(
        console,
        f"{lattice.topology} {'x'.join(map(str, lattice.shape))}, "
        f"{p} modes, {args.method} step",
        [
            ("steps done", f"{traj.times.size - 1} of {args.steps}"),
            ("dt", f"{dt:g}"),
            ("final time", f"{traj.times[-1]:g}"),
            ("final energy", f"{traj.energy[-1]:.6g}"),
            ("max |U| at the end", f"{disp.max():.6g}"),
        ],
        written,
    )
    if status:
        console.print("interrupted: the steps done were saved")
    return status


def register(sub: Any) -> None:
    """Add the ``simulate`` subcommand."""
    p = sub.add_parser(
        "simulate",
        help="response of a lattice to nodal forces (modal dynamics)",
        description="Integrate the modal equations q'' + c q' + omega^2 q = Phi^T F of "
        "the lowest modes, with forces held at grid nodes over time windows "
        "(rectangular pulses, integrated exactly at any --dt).",
    )
    add_lattice_options(p)
    p.add_argument("--modes", type=int, required=True, help="number of modes p, 1..N")
    p.add_argument(
        "--force",
        action="append",
        default=[],
        metavar="I,J:FX,FY,FZ[@T0-T1]",
        help="a force at a grid node, held from T0 to T1 (default: the whole run); "
        "repeatable",
    )
    p.add_argument(
        "--damping",
        metavar="ALPHA,BETA",
        help="Rayleigh damping C = ALPHA M + BETA K (default none)",
    )
    p.add_argument("--dt", required=True, help="time step > 0")
    p.add_argument("--steps", type=int, required=True, help="number of steps >= 1")
    p.add_argument(
        "--method",
        choices=["exact", "newmark"],
        default="exact",
        help="closed-form exact step (default) or Newmark average acceleration",
    )
    p.add_argument("--out", required=True, metavar="RUN.npz", help="output .npz")
    p.add_argument(
        "--plot",
        action="store_true",
        help="also write RUN_amplitudes.png and RUN_energy.png",
    )
    p.set_defaults(run=run_simulate)
