"""Parsing of the shared lattice options (``--topology``, ``--shape``, ...)."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from modalmotion.core import TOPOLOGIES, Lattice
from modalmotion.errors import InputError

__all__ = ["add_lattice_options", "lattice_from_args", "parse_shape"]


def check_named(flag: str, path: str | None, *suffixes: str) -> None:
    """Refuse an output file named for another kind of file, in one line.

    ``suffixes`` are what the command writes (the first is the one named
    in the message): a PNG or an archive written over ``run/summary.json``
    or a mesh destroyed a result the command itself does not read. ``None``
    (an output not asked for) passes.
    """
    if path is not None and not str(path).lower().endswith(suffixes):
        raise InputError(
            f"{flag} {str(path)!r} must be a {suffixes[0]} file name (it is what is "
            "written); give one"
        )


def track_folder(given: str) -> Path:
    """The folder that ``modalmotion track`` wrote, from the folder or its track.npz.

    Raises
    ------
    InputError
        ``given`` is neither (another file, a folder without ``track.npz``).
    """
    path = Path(given)
    if path.name == "track.npz" and path.is_file():
        return path.parent
    if not (path / "track.npz").is_file():
        what = "is a file" if path.is_file() else "has no track.npz"
        raise InputError(
            f"{given!r} {what}; give the folder 'modalmotion track' wrote (it holds "
            "track.npz), or run 'modalmotion track' first"
        )
    return path


def parse_shape(text: str) -> tuple[int, ...]:
    """Parse ``7x9``, ``7,9`` or ``7`` into a tuple of sizes."""
    parts = text.lower().replace("x", ",").split(",")
    sizes = []
    for part in parts:
        part = part.strip()
        try:
            value = int(part)
        except ValueError:
            raise InputError(
                f"--shape {text!r}: {part!r} is not an integer; sizes are integers "
                ">= 1, as in 7x9 or 7,9"
            ) from None
        if value < 1:
            raise InputError(
                f"--shape {text!r}: size {value} is below 1; sizes are integers >= 1"
            )
        sizes.append(value)
    return tuple(sizes)


def _parse_floats(flag: str, text: str) -> list[float]:
    out = []
    for part in text.split(","):
        try:
            value = float(part)
        except ValueError:
            raise InputError(f"{flag} {text!r}: {part!r} is not a number") from None
        if not (math.isfinite(value) and value > 0):
            raise InputError(f"{flag} {text!r}: {part!r} must be a finite number > 0")
        out.append(value)
    return out


def _parse_closed(text: str) -> tuple[bool, ...]:
    flags = []
    for part in text.split(","):
        if part.strip() not in ("0", "1"):
            raise InputError(
                f"--closed {text!r}: {part!r} is not 0 or 1; give one 0 (open) or 1 "
                "(closed) per axis, as in 0,0,1"
            )
        flags.append(part.strip() == "1")
    return tuple(flags)


def add_lattice_options(
    parser: argparse.ArgumentParser, *, required: bool = True
) -> None:
    """Add ``--topology --shape --closed --stiffness --mass`` to a subcommand."""
    group = parser.add_argument_group("lattice")
    group.add_argument(
        "--topology",
        required=required,
        metavar="NAME",
        help=f"one of {', '.join(TOPOLOGIES)}",
    )
    group.add_argument(
        "--shape",
        required=required,
        help="nodes per axis, as 7x9 or 7,9 (one size per axis)",
    )
    group.add_argument(
        "--closed",
        help="for --topology volume: 0 (open) or 1 (closed) per axis, as 0,0,1",
    )
    group.add_argument(
        "--stiffness",
        default="1.0",
        help="spring stiffness, one number or one per axis (default 1.0)",
    )
    group.add_argument("--mass", default="1.0", help="mass of every node (default 1.0)")


def lattice_from_args(args: argparse.Namespace) -> Lattice:
    """Build the lattice that the parsed options describe."""
    if args.topology not in TOPOLOGIES:
        raise InputError(
            f"--topology {args.topology!r} is unknown; use one of "
            f"{', '.join(TOPOLOGIES)}"
        )
    shape = parse_shape(args.shape)
    if args.closed is not None and args.topology != "volume":
        raise InputError(
            f"--closed is only for --topology volume; {args.topology!r} fixes its "
            "closed axes"
        )
    closed = _parse_closed(args.closed) if args.closed is not None else None
    if args.topology == "volume" and closed is not None and len(closed) != len(shape):
        raise InputError(
            f"--closed {args.closed!r} has {len(closed)} flags for --shape "
            f"{args.shape!r} with {len(shape)} axes; give one per axis"
        )
    if args.topology == "volume" and closed is None:
        raise InputError("--topology volume needs --closed, one 0/1 per axis, as 0,0,1")
    stiffness = _parse_floats("--stiffness", args.stiffness)
    mass = _parse_floats("--mass", args.mass)
    if len(mass) != 1:
        raise InputError(
            f"--mass {args.mass!r}: give one number, the mass of every node"
        )
    if len(stiffness) not in (1, len(shape)):
        raise InputError(
            f"--stiffness {args.stiffness!r} has {len(stiffness)} values for "
            f"{len(shape)} axes; give one number or one per axis"
        )
    try:
        return Lattice.from_topology(
            args.topology,
            shape,
            closed=closed,
            stiffness=stiffness[0] if len(stiffness) == 1 else stiffness,
            mass=mass[0],
        )
    except InputError as exc:
        raise InputError(f"--shape {args.shape!r}: {exc}") from None


def check_count(count: int, lattice: Lattice) -> int:
    """Validate ``--count`` against the lattice size."""
    n = lattice.n_nodes
    if not 1 <= count <= n:
        shape = "x".join(map(str, lattice.shape))
        raise InputError(
            f"--count {count} is outside 1..{n} for a {shape} lattice of {n} nodes; "
            f"pass 1 <= --count <= {n}"
        )
    return count
