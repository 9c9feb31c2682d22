"""Reading ``track.npz``: the archive ``modalmotion track`` writes, checked whole.

One reader for every command that takes a track (``analyze``, ``animate``,
``view``, ``cohort``): a missing, truncated or damaged archive, a missing key
or sizes that disagree get one :class:`~modalmotion.errors.InputError` naming
the file, never a traceback.
"""

from __future__ import annotations

import math
import zipfile
import zlib
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion.errors import InputError

__all__ = ["load_track"]


def load_track(path: str | Path) -> dict[str, Any]:
    """The arrays of a ``track.npz``, checked.

    Parameters
    ----------
    path : path-like
        The archive.

    Returns
    -------
    dict of str to ndarray
        ``nodes (T, N, 3)`` mm, ``grid`` (1, 2 or 3 sizes), ``times (T,)`` s,
        and whatever else the archive holds (``faces``, ``box`` of an
        embedded track, ``topology``...).
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{str(p)!r} does not exist; run 'modalmotion track' first")
    if not zipfile.is_zipfile(p):  # numpy would call it pickled data
        raise InputError(
            f"{str(p)!r} is not a track file (not a .npz archive); give the "
            "track.npz that 'modalmotion track' writes"
        )
    try:
        # the file handle is ours: closed even when a damaged archive makes
        # numpy raise halfway (no unclosed file left for the collector)
        with p.open("rb") as handle, np.load(handle, allow_pickle=False) as f:
            data = {k: f[k] for k in f.files}
    except (
        OSError,
        ValueError,
        EOFError,
        KeyError,
        SyntaxError,
        zipfile.BadZipFile,
        zlib.error,
        NotImplementedError,
    ) as exc:  # a damaged archive raises any of these
        raise InputError(
            f"{str(p)!r} is not a readable track file ({type(exc).__name__}: {exc})"
        ) from None
    for key in ("nodes", "grid", "times"):
        if key not in data:
            raise InputError(f"{str(p)!r} lacks {key!r}; it is not a track file")
    nodes, grid_values, times = data["nodes"], data["grid"], data["times"]
    for key, values in (("nodes", nodes), ("times", times)):
        if values.dtype.kind not in "iuf":  # complex, bool, text, objects
            raise InputError(
                f"{str(p)!r}: {key} of type {values.dtype} must be real numbers "
                "(mm and s); give the track.npz that 'modalmotion track' writes"
            )
    if grid_values.ndim != 1 or not np.issubdtype(grid_values.dtype, np.integer):
        raise InputError(f"{str(p)!r}: grid {grid_values!r} is not a list of sizes")
    grid = tuple(int(v) for v in grid_values)
    if nodes.ndim != 3 or nodes.shape[2] != 3 or times.shape != (nodes.shape[0],):
        raise InputError(
            f"{str(p)!r}: nodes {nodes.shape} and times {times.shape} must be "
            "(T, N, 3) and (T,)"
        )
    if not (np.all(np.isfinite(nodes)) and np.all(np.isfinite(times))):
        raise InputError(f"{str(p)!r} holds NaN or infinite nodes or times")
    if len(grid) == 3:
        if "box" not in data or data["box"].shape != (2, 3):
            raise InputError(f"{str(p)!r}: an embedded track without its box")
    elif len(grid) not in (1, 2) or nodes.shape[1] != math.prod(grid):
        raise InputError(f"{str(p)!r}: nodes {nodes.shape} do not match grid {grid}")
    faces = data.get("faces")
    if faces is not None and (
        faces.ndim != 2
        or faces.shape[1] not in (2, 3)  # a contour's segments, a surface's triangles
        or (faces.size and not 0 <= faces.min() <= faces.max() < nodes.shape[1])
    ):
        raise InputError(f"{str(p)!r}: faces do not index its nodes")
    return data
