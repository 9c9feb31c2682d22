"""The manifest of ``modalmotion batch``: one CSV row per subject, checked whole.

Columns: ``id``, ``sequence`` and one of ``mask``, ``seed``, ``contour`` or
``surface``
(paths relative to the manifest's folder), and optionally any option of
``modalmotion track`` (``frame_duration``, ``modes``, ``valve_plane``...,
with ``_`` or ``-``). An empty cell takes the batch's value. Every row is
checked before anything is written; the first problem is one line naming
the row (its line in the file and its id) and the column.
"""

from __future__ import annotations

import argparse
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from modalmotion.cli.track import add_model_options, add_subject_options
from modalmotion.errors import InputError
from modalmotion.io.tables import read_csv

__all__ = ["Subject", "model_dests", "read_manifest"]

_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,99}")
_PATHS = ("sequence", "mask", "contour", "surface")
_REGION = ("mask", "seed", "contour", "surface")
_TRUE, _FALSE = {"1", "true", "yes", "y"}, {"0", "false", "no", "n"}


class _RaisingParser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        raise InputError(message)


def _row_parser() -> argparse.ArgumentParser:
    p = _RaisingParser(add_help=False, exit_on_error=False)
    add_subject_options(p, suppress=True)
    add_model_options(p, suppress=True)
    return p


def model_dests() -> list[str]:
    """Option names (``argparse`` dests) that ``batch`` passes on to ``track``."""
    p = _RaisingParser(add_help=False)
    add_model_options(p, suppress=True)
    return [a.dest for a in p._actions]


@dataclass(frozen=True)
class Subject:
    """One row of the manifest, ready for ``track``.

    Attributes
    ----------
    id : str
        The subject's folder name under the batch's output.
    line : int
        Line of the row in the manifest.
    options : dict
        ``track``'s options (argparse dests) for this subject, paths absolute.
    inputs : tuple of Path
        The files the subject reads.
    """

    id: str
    line: int
    options: dict[str, Any]
    inputs: tuple[Path, ...]


def _where(path: Path, line: int, sid: str, column: str | None = None) -> str:
    ident = f" (id {sid!r})" if sid else ""
    col = f", column {column!r}" if column else ""
    return f"manifest {str(path)!r} line {line}{ident}{col}"


def read_manifest(
    path: str | Path, base: dict[str, Any], defaults: dict[str, Any]
) -> list[Subject]:
    """Read and check a manifest.

    Parameters
    ----------
    path : path
        The CSV file.
    base : dict
        Options given on the batch's command line (they apply to every row
        whose cell is empty).
    defaults : dict
        Every ``track`` option's default.

    Returns
    -------
    list of Subject
        In the manifest's order.

    Raises
    ------
    InputError
        One line naming the row and column: a missing column, an unknown
        column, an empty or duplicate id, a path that does not exist, none or
        several of mask / seed / contour, a value ``track`` refuses.
    """
    manifest = Path(path)
    if not manifest.is_file():
        raise InputError(f"manifest {str(path)!r} is not a file")
    header, rows = read_csv(manifest)
    parser = _row_parser()
    known = {a.dest: a for a in parser._actions}
    columns = _check_columns(manifest, header, known)
    if not rows:
        raise InputError(f"manifest {str(path)!r} has no subject rows")
    folder = manifest.resolve().parent
    seen: dict[str, int] = {}
    subjects = []
    for row in rows:
        line = int(row["__line__"])
        cells = {columns[h]: row[h] for h in header if row[h] != ""}
        sid = _check_id(manifest, line, cells.get("id", ""), seen)
        inputs = _resolve_paths(manifest, line, sid, cells, folder)
        options = dict(defaults) | dict(base)
        options["sequence"] = cells.pop("sequence")
        cells.pop("id")
        for c in _REGION:
            options.pop(c, None)
        for c, value in cells.items():
            options[c] = _cell_value(manifest, line, sid, c, value, parser, known[c])
        for c in _REGION:
            options.setdefault(c, None)
        subjects.append(Subject(sid, line, options, tuple(inputs)))
    return subjects


def _check_columns(
    manifest: Path, header: list[str], known: dict[str, Any]
) -> dict[str, str]:
    """The header's columns as option names; refuse missing and unknown ones."""
    columns = {h: h.replace("-", "_") for h in header}
    for needed in ("id", "sequence"):
        if needed not in columns.values():
            raise InputError(
                f"manifest {str(manifest)!r} has no {needed!r} column (its columns: "
                f"{', '.join(header)}); the header needs id, sequence and one of "
                "mask, seed or contour"
            )
    if not any(c in columns.values() for c in _REGION):
        raise InputError(
            f"manifest {str(manifest)!r} has none of the columns mask, seed, contour "
            "or surface; each subject needs its first-frame region"
        )
    for h, c in columns.items():
        if c not in ("id", "sequence") and c not in known:
            raise InputError(
                f"manifest {str(manifest)!r} has an unknown column {h!r}; columns are "
                f"id, sequence and track's options: {', '.join(sorted(known))}"
            )
    return columns


def _check_id(manifest: Path, line: int, sid: str, seen: dict[str, int]) -> str:
    """A usable, unique subject id (``seen``: the ids so far and their lines)."""
    if not _ID.fullmatch(sid):
        raise InputError(
            f"{_where(manifest, line, sid, 'id')}: {sid!r} is not a usable folder "
            "name (letters, digits, '.', '_', '-'; 1-100 characters, starting "
            "with a letter or digit)"
        )
    if sid in seen:
        raise InputError(
            f"{_where(manifest, line, sid, 'id')}: the id repeats line "
            f"{seen[sid]}; ids name the output folders and must be unique"
        )
    seen[sid] = line
    return sid


def _resolve_paths(
    manifest: Path, line: int, sid: str, cells: dict[str, str], folder: Path
) -> list[Path]:
    """The row's paths, relative to the manifest's folder, that must exist.

    Also refuses a row with none or several of its first-frame regions.
    """
    given = [c for c in _REGION if c in cells]
    if len(given) != 1:
        what = " and ".join(given) if given else "none"
        raise InputError(
            f"{_where(manifest, line, sid)}: {what} of mask / seed / contour / "
            "surface given; give exactly one"
        )
    inputs = []
    for c in _PATHS:
        if c in cells:
            p = Path(cells[c])
            p = p if p.is_absolute() else folder / p
            if "*" not in cells[c] and not p.exists():
                raise InputError(
                    f"{_where(manifest, line, sid, c)}: {str(p)!r} does not exist"
                )
            cells[c] = str(p)
            inputs.append(p)
    return inputs


def _cell_value(
    manifest: Path,
    line: int,
    sid: str,
    column: str,
    value: str,
    parser: argparse.ArgumentParser,
    action: Any,
) -> Any:
    """One cell as ``track`` would parse its option (a flag: true / false)."""
    if action.nargs == 0:
        v = value.lower()
        if v not in _TRUE | _FALSE:
            raise InputError(
                f"{_where(manifest, line, sid, column)}: {value!r} is not true or false"
            )
        return v in _TRUE
    try:
        parsed = parser.parse_args([action.option_strings[0], value])
    except (InputError, argparse.ArgumentError) as exc:
        raise InputError(f"{_where(manifest, line, sid, column)}: {exc}") from None
    return getattr(parsed, column)
