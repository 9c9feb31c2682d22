"""Reference outlines and masks traced on some frames: what ``modalmotion score`` reads.

One JSON file lists the traced frames, world mm, frames numbered as
``modalmotion track`` numbers the sequence's (0-based, repeated frames
dropped). For a 2D clip, the outlines themselves (``"points"`` or
``"points_mm"``, as modalmotion's bundled manual contours of the real echo
clip hold them)::

    {"contours": [
        {"frame": 22, "phase": "ED", "beat": 1, "points": [[x, y], ...]},
        {"frame": 30, "phase": "ES", "beat": 1, "points": [[x, y], ...]}
    ]}

Or mask files, for a volume or a 2D clip (any format
:func:`~modalmotion.io.masks.load_mask` reads, a path relative to the JSON
file's folder), with the label of a label map (ACDC's LV cavity is 3,
CAMUS's 1; ``"label"`` at the top applies to all)::

    {"label": 3, "masks": [
        {"frame": 0, "phase": "ED", "beat": 1, "path": "patient001_frame01_gt.nii.gz"},
        {"frame": 11, "phase": "ES", "beat": 1, "path": "patient001_frame12_gt.nii.gz"}
    ]}

A contour's ``"path"`` may name a file of its own instead of ``"points"``
(relative to the JSON file's folder): any outline ``track --contour`` reads,
a JSON or text table of points in mm or a 3D Slicer markups file
(``.mrk.json``, the closed curve drawn on the frame)::

    {"contours": [{"frame": 22, "phase": "ED", "path": "ed.mrk.json"}]}

``"phase"`` and ``"beat"`` are optional; an ``"ED"`` and an ``"ES"`` of one
beat give its fractional area change (contours) or ejection fraction
(masks). The phases may be spelled in any case, and as ``"end-diastole"``,
``"end systolic"`` and the like; other labels are kept as given. A file holds
``"contours"`` or ``"masks"``, not both. Other keys are ignored.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import BoolArray, FloatArray
from modalmotion.errors import InputError
from modalmotion.io.polygons import _numbers, load_polygon

__all__ = [
    "ReferenceContour",
    "ReferenceMask",
    "load_reference_contours",
    "load_reference_masks",
    "load_references",
]

_MAX_BYTES = 256 * 2**20
_MAX_ITEMS = 100_000
_MAX_POINTS = 100_000


@dataclass(frozen=True)
class ReferenceContour:
    """One traced outline.

    Attributes
    ----------
    frame : int
        The sequence's frame (0-based, as ``modalmotion track`` numbers them).
    points : ndarray, shape (K, 2) or (K, 3)
        Vertices in order, world mm; the outline closes itself.
    phase : str or None
        ``"ED"``, ``"ES"`` or any other label given (None: none).
    beat : int or None
        The beat the frame belongs to, where given.
    """

    frame: int
    points: FloatArray
    phase: str | None = None
    beat: int | None = None


@dataclass(frozen=True)
class ReferenceMask:
    """One traced region of a volume, read when asked (:meth:`load`).

    Attributes
    ----------
    frame, phase, beat
        As :class:`ReferenceContour`'s.
    path : Path
        The mask file.
    label : int, str or None
        The label of a label map (or a Slicer segment's name).
    """

    frame: int
    path: Path
    label: int | str | None = None
    phase: str | None = None
    beat: int | None = None

    def load(self) -> tuple[BoolArray, FloatArray]:
        """The region ``(X, Y, Z)`` (values above 0.5) and the mask's affine (mm)."""
        from modalmotion.io.masks import load_mask

        data, affine = load_mask(self.path, label=self.label)
        return np.asarray(data > 0.5), affine


def _read(path: str | os.PathLike[str]) -> tuple[dict[str, Any], str]:
    p = Path(path)
    name = str(p)
    if not p.is_file():
        raise InputError(f"reference file {name!r} does not exist")
    if p.stat().st_size > _MAX_BYTES:
        raise InputError(f"reference file {name!r} is over {_MAX_BYTES // 2**20} MiB")
    try:
        data = json.loads(
            p.read_text(encoding="utf-8"), parse_constant=lambda c: math.nan
        )
    except (json.JSONDecodeError, UnicodeDecodeError, RecursionError) as exc:
        raise InputError(f"reference file {name!r} is not valid JSON ({exc})") from None
    if isinstance(data, dict) and "contours" in data and "masks" in data:
        raise InputError(
            f"reference file {name!r} holds both 'contours' and 'masks'; keep one "
            "list (score against each in a file of its own)"
        )
    if not isinstance(data, dict) or not (
        isinstance(data.get("contours"), list) or isinstance(data.get("masks"), list)
    ):
        raise InputError(
            f'reference file {name!r} must hold {{"contours": [{{"frame": t, '
            '"points": [[x, y], ...]}, ...]}} (a 2D clip) or {"masks": [{"frame": '
            't, "path": "mask.nii.gz"}, ...]} (volumes)'
        )
    return data, name


def load_references(
    path: str | os.PathLike[str], *, label: int | str | None = None
) -> tuple[str, list[ReferenceContour] | list[ReferenceMask]]:
    """A reference file read once: its kind (``"contours"``, ``"masks"``) and list.

    As :func:`load_reference_contours` or :func:`load_reference_masks`
    (``label`` for the masks), whichever list the file has.
    """
    data, name = _read(path)
    if isinstance(data.get("contours"), list):
        return "contours", _contours(data, name, path)
    return "masks", _masks(data, name, path, label)


def _common(
    item: Any, where: str, seen: set[int]
) -> tuple[int, str | None, int | None]:
    """An entry's frame (new), phase and beat."""
    if not isinstance(item, dict):
        raise InputError(f"{where} is not an object with a 'frame'")
    frame = item.get("frame")
    if not isinstance(frame, int) or isinstance(frame, bool) or frame < 0:
        raise InputError(f"{where}: frame {frame!r} must be an integer >= 0")
    if frame in seen:
        raise InputError(f"{where}: frame {frame} is traced twice; keep one")
    seen.add(frame)
    phase = item.get("phase")
    beat = item.get("beat")
    if beat is not None and (not isinstance(beat, int) or isinstance(beat, bool)):
        raise InputError(f"{where}: beat {beat!r} must be an integer")
    return frame, None if phase is None else _phase(str(phase)), beat


_PHASES = {
    "ED": ("ed", "enddiastole", "enddiastolic", "diastole"),
    "ES": ("es", "endsystole", "endsystolic", "systole"),
}


def _phase(given: str) -> str:
    """``"ED"`` or ``"ES"`` for their usual spellings, else the label as given."""
    key = "".join(c for c in given.lower() if c.isalnum())
    return next((p for p, names in _PHASES.items() if key in names), given)


def _items(data: dict[str, Any], key: str, name: str) -> list[Any]:
    items = data.get(key)
    if not isinstance(items, list) or not items or len(items) > _MAX_ITEMS:
        raise InputError(
            f"reference file {name!r} has no {key!r} list of 1 to {_MAX_ITEMS} entries"
        )
    return items


def load_reference_contours(path: str | os.PathLike[str]) -> list[ReferenceContour]:
    """The traced outlines of a reference file (see the module notes), in its order.

    Raises
    ------
    InputError
        A missing, oversized or malformed file, a frame given twice, points
        in other units (pixels) or not finite.
    """
    return _contours(*_read(path), path)


def _contours(data: dict[str, Any], name: str, path: Any) -> list[ReferenceContour]:
    out: list[ReferenceContour] = []
    seen: set[int] = set()
    for k, item in enumerate(_items(data, "contours", name)):
        where = f"reference file {name!r}, contour {k}"
        frame, phase, beat = _common(item, where, seen)
        if "path" in item and "points" not in item and "points_mm" not in item:
            out.append(
                ReferenceContour(frame, _outline_file(item, where, path), phase, beat)
            )
            continue
        points = item.get("points", item.get("points_mm"))
        if item.get("units", "mm") != "mm" or (points is None and "points_px" in item):
            raise InputError(
                f"{where} is in pixels; give its points in world mm ('points' or "
                "'points_mm'; x = column * pixel size for an echo clip)"
            )
        if not isinstance(points, list) or not 3 <= len(points) <= _MAX_POINTS:
            raise InputError(
                f"{where}: 'points' must be a list of 3 to {_MAX_POINTS} points (mm)"
            )
        width = len(points[0]) if isinstance(points[0], list) else 0
        if width not in (2, 3) or not _numbers(points, width):
            raise InputError(
                f"{where}: every point must be [x, y] or [x, y, z] numbers (mm), all "
                "of one length"
            )
        array = np.asarray(points, dtype=np.float64)
        if not np.all(np.isfinite(array)):
            raise InputError(f"{where} has NaN or infinite coordinates")
        out.append(ReferenceContour(frame, array, phase, beat))
    return out


def _outline_file(item: dict[str, Any], where: str, path: Any) -> FloatArray:
    """The outline of a contour entry's ``"path"``: a polygon file, read in mm."""
    given = item.get("path")
    if not isinstance(given, str) or not given:
        raise InputError(f"{where}: 'path' must name the outline's file")
    file = Path(given) if Path(given).is_absolute() else Path(path).parent / given
    if not file.is_file():
        what = "is not a file" if file.exists() else "does not exist"
        raise InputError(f"{where}: outline file {str(file)!r} {what}")
    return load_polygon(file)


def load_reference_masks(
    path: str | os.PathLike[str], *, label: int | str | None = None
) -> list[ReferenceMask]:
    """The traced masks of a reference file (see the module notes), in its order.

    Parameters
    ----------
    path : path-like
        The JSON file; each mask's path is relative to its folder.
    label : int or str, keyword-only, optional
        The label of every mask without its own (and without a top-level
        ``"label"``).

    Raises
    ------
    InputError
        A missing or malformed file, a frame given twice, a mask file that
        does not exist (the masks themselves are read by
        :meth:`ReferenceMask.load`).
    """
    return _masks(*_read(path), path, label)


def _masks(
    data: dict[str, Any], name: str, path: Any, label: int | str | None
) -> list[ReferenceMask]:
    folder = Path(path).parent
    top = data.get("label", label)
    out: list[ReferenceMask] = []
    seen: set[int] = set()
    for k, item in enumerate(_items(data, "masks", name)):
        where = f"reference file {name!r}, mask {k}"
        frame, phase, beat = _common(item, where, seen)
        given = item.get("path")
        if not isinstance(given, str) or not given:
            raise InputError(f"{where}: 'path' must name the mask file")
        mask = Path(given) if Path(given).is_absolute() else folder / given
        if not mask.is_file():
            what = "is not a file" if mask.exists() else "does not exist"
            raise InputError(f"{where}: mask file {str(mask)!r} {what}")
        chosen = item.get("label", top)
        if chosen is not None and (
            isinstance(chosen, bool) or not isinstance(chosen, (int, str))
        ):
            raise InputError(f"{where}: label {chosen!r} must be a value or a name")
        out.append(ReferenceMask(frame, mask, chosen, phase, beat))
    return out
