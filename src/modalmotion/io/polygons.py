"""Polygons drawn by hand, in world mm (JSON), for outlining a region.

Format: a JSON list of points, or an object with a ``"points"`` list::

    {"points": [[x, y], [x, y], ...], "units": "mm"}

Each point is ``[x, y]`` or ``[x, y, z]`` in world mm (the image's affine
frame); the polygon closes itself. Other keys are ignored. ``"units"`` is
``"mm"`` (the default) or ``"pixels"`` (also ``"voxels"``): points read off
an image viewer, ``[column, row]`` (or ``[i, j, k]``), the 0-based indices of
the image's first two (three) array axes at pixel centres, turned into
world mm by the image's affine::

    {"points": [[352, 160], [330, 240], ...], "units": "pixels"}

3D Slicer's markups files (``.mrk.json``: a closed curve, curve or point
list drawn on the image) are read too: the control points of the file's
first markup with three placed points or more, converted from its
``coordinateSystem`` (``"LPS"``, what Slicer writes, or ``"RAS"``) to
modalmotion's RAS world, which is Slicer's
for images with a patient frame (NIfTI, DICOM MR / CT). Points Slicer marks
as not placed (``positionStatus`` ``"undefined"`` or ``"missing"``) are left
out.

Text tables (``.csv``, ``.tsv``, ``.txt``: what spreadsheets and tracing
tools export) hold one point a line, two or three numbers separated by
commas, semicolons, tabs or spaces; ``#`` starts a comment. A first line of
names is a header: ``x, y[, z]`` (or ``x_mm``...) for mm, ``column, row``
(or ``col``, ``i, j[, k]``) for pixels::

    column,row
    352,160
    330,240
"""

from __future__ import annotations

import json
import math
import os
import re
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError

__all__ = ["load_polygon"]

_MAX_BYTES = 16 * 2**20
_MAX_POINTS = 100_000


_PIXELS = ("pixels", "voxels")


def load_polygon(path: str | os.PathLike[str], *, affine: Any = None) -> FloatArray:
    """Read a polygon file: vertices ``(K, 2)`` or ``(K, 3)`` in mm, ``K >= 3``.

    Parameters
    ----------
    path : path
        The JSON file (see the module notes).
    affine : array_like, shape (4, 4), optional
        Voxel to world (mm) of the image the polygon is drawn on: needed for
        points given in pixels, which come back as world ``(K, 3)``.
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(f"polygon file {str(p)!r} does not exist")
    if p.stat().st_size > _MAX_BYTES:
        raise InputError(
            f"polygon file {str(p)!r} is over {_MAX_BYTES // 2**20} MiB; a polygon "
            "is a list of points"
        )
    data: Any
    if p.name.lower().endswith(_TABLES):
        rows, table_units = _table(p)
        data = {"points": rows, "units": table_units}
    else:
        try:
            data = json.loads(
                p.read_text(encoding="utf-8"),
                parse_constant=lambda c: math.nan,  # NaN / Infinity: refused below
            )
        except (json.JSONDecodeError, UnicodeDecodeError, RecursionError) as exc:
            raise InputError(
                f"polygon file {str(p)!r} is not valid JSON ({exc})"
            ) from None
    units = "mm"
    if isinstance(data, dict) and "markups" in data:
        return _slicer_markups(p, data["markups"])
    if isinstance(data, dict):
        units = data.get("units", "mm")
        if units != "mm" and units not in _PIXELS:
            raise InputError(
                f'polygon file {str(p)!r} has units {units!r}; give "mm" (world) '
                'or "pixels" (array indices)'
            )
        data = data.get("points")
    if not isinstance(data, list) or not 3 <= len(data) <= _MAX_POINTS:
        raise InputError(
            f"polygon file {str(p)!r} must hold a list of 3 to {_MAX_POINTS} points "
            '(or {"points": [...]})'
        )
    width = len(data[0]) if isinstance(data[0], list) else 0
    if width not in (2, 3) or not _numbers(data, width):
        raise InputError(
            f"polygon file {str(p)!r}: every point must be [x, y] or [x, y, z] numbers"
            " (mm), all of one length"
        )
    points = _finite(data, f"polygon file {str(p)!r}")
    if units in _PIXELS:
        if affine is None:
            raise InputError(
                f"polygon file {str(p)!r} is in {units}; its image's affine is needed "
                "to place it (or give the points in mm)"
            )
        a = np.asarray(affine, dtype=np.float64)
        index = np.zeros((len(points), 3))
        index[:, : points.shape[1]] = points
        return np.asarray(index @ a[:3, :3].T + a[:3, 3])
    return points


_TABLES = (".csv", ".tsv", ".txt")
_MM_NAMES = {"x", "y", "z", "x_mm", "y_mm", "z_mm", "x (mm)", "y (mm)", "z (mm)"}
_PIXEL_NAMES = {"column", "row", "col", "i", "j", "k", "slice"}


def _table(p: Path) -> tuple[list[list[float]], str]:
    """A text table's points (one a line) and their units (``"mm"``, ``"pixels"``)."""
    try:
        text = p.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(f"polygon file {str(p)!r} is not text ({exc})") from None
    rows, units = [], "mm"
    for number, line in enumerate(text.splitlines(), start=1):
        fields = [f for f in re.split(r"[,;\t ]+", line.split("#")[0].strip()) if f]
        if not fields:
            continue
        try:
            rows.append([float(f) for f in fields])
        except ValueError:
            names = {f.strip().strip('"').lower() for f in fields}
            if rows or not (names <= _MM_NAMES or names <= _PIXEL_NAMES):
                raise InputError(
                    f"polygon file {str(p)!r} line {number}: {line.strip()[:60]!r} is "
                    "not two or three numbers (a first line of names may be x,y[,z] "
                    "or column,row)"
                ) from None
            units = "mm" if names <= _MM_NAMES else "pixels"
    return rows, units


_LPS_TO_RAS = np.array([-1.0, -1.0, 1.0])


def _slicer_markups(path: Path, markups: Any) -> FloatArray:
    """World RAS points ``(K, 3)`` of a 3D Slicer markups file's markup."""
    name = str(path)
    if not isinstance(markups, list) or not all(isinstance(m, dict) for m in markups):
        raise InputError(f"markups file {name!r}: 'markups' must be a list of objects")

    def placed(markup: dict[str, Any]) -> list[Any]:
        points = markup.get("controlPoints") or []
        if not isinstance(points, list):
            return []
        return [
            pt.get("position")
            for pt in points
            if isinstance(pt, dict)
            and pt.get("positionStatus", "defined") not in ("undefined", "missing")
            and pt.get("position") is not None
        ]

    usable = [(m, pts) for m in markups if len(pts := placed(m)) >= 3]
    if not usable:
        raise InputError(
            f"markups file {name!r} has no markup with 3 or more placed control "
            "points; draw a closed curve round the region"
        )
    markup, positions = usable[0]
    system = markup.get("coordinateSystem", "LPS")
    if system not in ("LPS", "RAS"):
        raise InputError(
            f"markups file {name!r} has coordinateSystem {system!r}; Slicer writes "
            '"LPS" or "RAS"'
        )
    if markup.get("coordinateUnits", "mm") != "mm":
        raise InputError(
            f"markups file {name!r} has coordinateUnits "
            f"{markup.get('coordinateUnits')!r}; give the points in mm"
        )
    if len(positions) > _MAX_POINTS or not _numbers(positions, 3):
        raise InputError(
            f"markups file {name!r}: every control point's position must be "
            f"[x, y, z] numbers (mm), 3 to {_MAX_POINTS} of them"
        )
    points = _finite(positions, f"markups file {name!r}")
    return points * _LPS_TO_RAS if system == "LPS" else points


def _numbers(points: list[Any], width: int) -> bool:
    """Whether every point is a list of ``width`` numbers (booleans are not)."""
    return all(
        isinstance(pt, list)
        and len(pt) == width
        and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in pt)
        for pt in points
    )


def _finite(points: list[Any], what: str) -> FloatArray:
    """The points as float64 ``(K, width)``, refused with NaN or infinities."""
    out = np.asarray(points, dtype=np.float64)
    if not np.all(np.isfinite(out)):
        raise InputError(f"{what} has NaN or infinite coordinates")
    return out
