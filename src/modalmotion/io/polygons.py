"""Polygons drawn by hand, in world mm (JSON), for outlining a region.

Format: a JSON list of points, or an object with a ``"points"`` list::

    {"points": [[x, y], [x, y], ...], "units": "mm"}

Each point is ``[x, y]`` or ``[x, y, z]`` in world mm (the image's affine
frame); the polygon closes itself. Other keys are ignored; ``"units"``, if
given, must be ``"mm"``.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError

__all__ = ["load_polygon"]

_MAX_BYTES = 16 * 2**20
_MAX_POINTS = 100_000


def load_polygon(path: str | os.PathLike[str]) -> FloatArray:
    """Read a polygon file: vertices ``(K, 2)`` or ``(K, 3)`` in mm, ``K >= 3``."""
    p = Path(path)
    if not p.is_file():
        raise InputError(f"polygon file {str(p)!r} does not exist")
    if p.stat().st_size > _MAX_BYTES:
        raise InputError(
            f"polygon file {str(p)!r} is over {_MAX_BYTES // 2**20} MiB; a polygon "
            "is a list of points"
        )
    try:
        data = json.loads(
            p.read_text(encoding="utf-8"),
            parse_constant=lambda c: math.nan,  # NaN / Infinity: refused below
        )
    except (json.JSONDecodeError, UnicodeDecodeError, RecursionError) as exc:
        raise InputError(f"polygon file {str(p)!r} is not valid JSON ({exc})") from None
    if isinstance(data, dict):
        units = data.get("units", "mm")
        if units != "mm":
            raise InputError(
                f"polygon file {str(p)!r} has units {units!r}; give points in mm"
            )
        data = data.get("points")
    if not isinstance(data, list) or not 3 <= len(data) <= _MAX_POINTS:
        raise InputError(
            f"polygon file {str(p)!r} must hold a list of 3 to {_MAX_POINTS} points "
            '(or {"points": [...]})'
        )
    width = len(data[0]) if isinstance(data[0], list) else 0
    ok = width in (2, 3) and all(
        isinstance(pt, list)
        and len(pt) == width
        and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in pt)
        for pt in data
    )
    if not ok:
        raise InputError(
            f"polygon file {str(p)!r}: every point must be [x, y] or [x, y, z] numbers"
            " (mm), all of one length"
        )
    points = np.asarray(data, dtype=np.float64)
    if not np.all(np.isfinite(points)):
        raise InputError(f"polygon file {str(p)!r} has NaN or infinite coordinates")
    return points
