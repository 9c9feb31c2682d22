"""Tables in and out: CSV (the standard library) and Parquet (pyarrow), atomic.

A table is a list of rows, each a ``dict`` from column name to a value
(``str``, ``int``, ``float``, ``bool`` or ``None``), with the column order
given separately. Missing values are written as empty CSV fields and as
Parquet nulls.
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from modalmotion.errors import InputError
from modalmotion.io.atomic import atomic_path

__all__ = ["read_csv", "save_csv", "save_parquet"]


def _cell(value: Any) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def save_csv(
    path: str | os.PathLike[str],
    rows: Iterable[dict[str, Any]],
    columns: Sequence[str],
) -> Path:
    """Write rows as a CSV file with a header (atomically).

    Parameters
    ----------
    path : path
        Output ``.csv``.
    rows : iterable of dict
        One mapping per row; keys outside ``columns`` are ignored, missing
        ones are empty.
    columns : sequence of str
        Column order.
    """
    target = Path(path)
    with atomic_path(target) as tmp, open(tmp, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow(columns)
        for row in rows:
            writer.writerow([_cell(row.get(c)) for c in columns])
    return target


def save_parquet(
    path: str | os.PathLike[str],
    rows: Sequence[dict[str, Any]],
    columns: Sequence[str],
) -> Path:
    """Write rows as a Parquet file (pyarrow; column types inferred, atomically)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    data = {c: [_plain(r.get(c)) for r in rows] for c in columns}
    table = pa.table(data)
    target = Path(path)
    with atomic_path(target) as tmp:
        pq.write_table(table, tmp)
    return target


def _plain(value: Any) -> Any:
    if isinstance(value, float) and math.isnan(value):
        return None
    return value


def read_csv(path: str | os.PathLike[str]) -> tuple[list[str], list[dict[str, str]]]:
    """Read a CSV file with a header: ``(columns, rows)``, values as stripped text.

    Raises
    ------
    InputError
        The file cannot be read, is empty, has an empty or repeated column
        name, or a row with more fields than the header (named by its line).
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read {str(path)!r}: {exc}") from None
    reader = csv.reader(text.splitlines())
    try:
        header = [h.strip() for h in next(reader)]
    except StopIteration:
        raise InputError(f"{str(path)!r} is empty; it needs a header row") from None
    except csv.Error as exc:
        raise InputError(f"{str(path)!r} line 1: {exc}") from None
    if any(not h for h in header):
        raise InputError(f"{str(path)!r} has an empty column name in its header")
    repeated = sorted({h for h in header if header.count(h) > 1})
    if repeated:
        raise InputError(f"{str(path)!r} repeats the column {repeated[0]!r}")
    rows: list[dict[str, str]] = []
    line = 1
    try:
        for fields in reader:
            line += 1
            if not any(f.strip() for f in fields):
                continue
            if len(fields) > len(header):
                raise InputError(
                    f"{str(path)!r} line {line} has {len(fields)} fields for "
                    f"{len(header)} columns"
                )
            values = [f.strip() for f in fields] + [""] * (len(header) - len(fields))
            row = dict(zip(header, values, strict=True))
            row["__line__"] = str(line)
            rows.append(row)
    except csv.Error as exc:
        raise InputError(f"{str(path)!r} line {line}: {exc}") from None
    return header, rows
