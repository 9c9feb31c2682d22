"""Entry point of the ``modalmotion`` command line.

Every error that modalmotion raises on purpose becomes one line on stderr
(``error: ...``) and exit status 2; ``--traceback`` shows the traceback too.
Ctrl-C exits with status 130.
"""

from __future__ import annotations

import argparse
import errno
import sys
import traceback
from collections.abc import Sequence

from modalmotion import __version__
from modalmotion.cli import commands
from modalmotion.errors import ModalMotionError
from modalmotion.io.atomic import guarding_inputs

__all__ = ["build_parser", "main"]


class _Parser(argparse.ArgumentParser):
    """ArgumentParser whose usage errors are one line and exit status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"error: {message} (see '{self.prog} --help')\n")


def build_parser() -> argparse.ArgumentParser:
    """Return the parser of the ``modalmotion`` command and its subcommands."""
    parser = _Parser(
        prog="modalmotion",
        description="Modal analysis of non-rigid motion in 3D images: analytic "
        "lattice modes and fast modal transforms, tracking of hearts in 3D+time "
        "images and echo clips, cohorts on Dask, animation of any mesh, a browser "
        "viewer.",
    )
    parser.add_argument(
        "--version", action="version", version=f"modalmotion {__version__}"
    )
    parser.add_argument(
        "--traceback", action="store_true", help="show the full traceback of an error"
    )
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    commands.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        with guarding_inputs():  # no write of this command replaces an input
            return int(args.run(args))
    except ModalMotionError as exc:
        if args.traceback:
            traceback.print_exc()
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        if exc.errno != errno.ENAMETOOLONG:  # a file system's own limit: one line
            raise
        if args.traceback:
            traceback.print_exc()
        print(
            f"error: the file name {exc.filename!r} is longer than the file system "
            "allows; give a shorter one",
            file=sys.stderr,
        )
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
