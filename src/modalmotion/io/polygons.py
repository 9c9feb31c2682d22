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
"""

from __future__ import annotations

import json
import math
import os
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
    try:
        data = json.loads(
            p.read_text(encoding="utf-8"),
            parse_constant=lambda c: math.nan,  # NaN / Infinity: refused below
        )
    except (json.JSONDecodeError, UnicodeDecodeError, RecursionError) as exc:
        raise InputError(f"polygon file {str(p)!r} is not valid JSON ({exc})") from None
    units = "mm"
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
