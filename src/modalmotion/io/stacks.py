"""Sequences held in one MetaImage / NRRD file: 4D files and Slicer sequences.

- A 4D MetaImage or NRRD file (``NDims = 4``): frames along its fourth axis.
- A 3D Slicer sequence (``.seq.nrrd``, what the Sequences module and
  SlicerHeart write for 3D echo and cine volumes): NRRD whose first axis is
  a ``list`` of frames, their times in ``axis 0 index values`` (unit in
  ``axis 0 unit``).

These files are read whole (the formats have no frame-by-frame access in
SimpleITK), after a check that they fit in memory. MetaImage and plain 4D
NRRD carry no time unit, so their fourth spacing is not read as seconds:
the frames are 1 s apart unless ``frame_duration`` is given. (A 2D+time clip
saved as a volume, its third axis time, is read by
:func:`~modalmotion.io.images.open_sequence` with ``time_axis="z"``.)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core._validate import check_fits_in_memory
from modalmotion.errors import InputError
from modalmotion.io._itk import _itk_affine, _itk_header, _itk_image, _sitk
from modalmotion.io.sequence import ImageSequence

__all__ = ["open_stack", "stack_frames"]

_STACKS = (".mha", ".mhd", ".nrrd", ".nhdr")
_SECONDS = {"s": 1.0, "sec": 1.0, "second": 1.0, "seconds": 1.0, "ms": 1e-3}


def stack_frames(path: str | Path) -> int | None:
    """The frames a MetaImage / NRRD file holds as a stack (``None``: one volume).

    Reads the header only.
    """
    p = Path(path)
    if not p.is_file() or not p.name.lower().endswith(_STACKS):
        return None
    return _frames_in(_itk_header(p))


def _frames_in(reader: Any) -> int | None:
    """:func:`stack_frames` from a header already read (``None``: unreadable)."""
    if reader is None:
        return None
    if reader.GetDimension() == 4:
        return int(reader.GetSize()[3])
    if reader.GetNumberOfComponents() > 1 and _is_time_list(reader):
        return int(reader.GetNumberOfComponents())
    return None


def _meta(reader: Any, key: str) -> str | None:
    return reader.GetMetaData(key).strip() if reader.HasMetaDataKey(key) else None


def _is_time_list(reader: Any) -> bool:
    """A NRRD whose list axis holds frames (not colour, not a vector field)."""
    if (_meta(reader, "NRRD_kinds[pixel]") or "").lower() != "list":
        return False
    quantity = (_meta(reader, "axis 0 quantity") or "").lower()
    return quantity in ("", "time") or _meta(reader, "axis 0 index values") is not None


def _list_times(reader: Any, n: int, path: Path) -> FloatArray | None:
    """A Slicer sequence's frame times (s) from its list axis, if it names them."""
    text = _meta(reader, "axis 0 index values")
    if not text:
        return None
    unit = (_meta(reader, "axis 0 unit") or "s").lower()
    try:
        values = np.array([float(v) for v in text.split()], dtype=np.float64)
    except ValueError:
        return None  # not numbers (frame names): evenly spaced
    if unit not in _SECONDS or values.shape != (n,):
        return None
    times = (values - values[0]) * _SECONDS[unit]
    if n > 1 and not np.all(np.diff(times) > 0):
        raise InputError(
            f"sequence {str(path)!r} has frame times that do not increase "
            f"({text[:60]}); give --frame-duration"
        )
    return np.asarray(times, dtype=np.float64)


def open_stack(
    path: str | Path, *, frame_duration: float | None = None
) -> ImageSequence:
    """Open a sequence held in one MetaImage / NRRD file (4D, or a Slicer sequence).

    Parameters
    ----------
    path : str or Path
        A 4D MetaImage / NRRD file or a 3D Slicer sequence (``.seq.nrrd``).
    frame_duration : float, optional
        Seconds between frames; default the file's frame times (Slicer
        sequences), else 1.0.

    Returns
    -------
    ImageSequence
        Frames ``(X, Y, Z)``.
    """
    p = Path(path)
    reader = _itk_header(p) if p.is_file() else None
    n = _frames_in(reader)
    if reader is None or n is None:
        raise InputError(
            f"sequence {str(p)!r} holds one volume, not frames; give one file per "
            "frame, a 4D file, or --time-axis z if its third axis is time"
        )
    size = [int(v) for v in reader.GetSize()]
    nbytes = int(np.prod(size)) * max(1, reader.GetNumberOfComponents()) * 8
    check_fits_in_memory(nbytes, f"sequence {str(p)!r}", "give one file per frame")
    sitk = _sitk()
    img = _itk_image(p)  # a damaged file: one line
    arr = sitk.GetArrayFromImage(img)  # (T, Z, Y, X) or (Z, Y, X, T)
    if arr.ndim != 4:
        raise InputError(
            f"sequence {str(p)!r} has {img.GetNumberOfComponentsPerPixel()} "
            "components per voxel in each frame; give a scalar image"
        )
    listed = img.GetDimension() == 3
    times = _list_times(reader, n, p) if listed else None
    frames = np.moveaxis(arr, -1, 0) if listed else arr  # (T, Z, Y, X)
    if frames.dtype.kind not in "biuf":
        raise InputError(
            f"sequence {str(p)!r} has voxels of type {frames.dtype}; give a scalar "
            "image"
        )
    step = 1.0
    if frame_duration is not None:
        step, times = float(frame_duration), None
    elif times is not None and n > 1:
        step = float(np.median(np.diff(times)))
    return ImageSequence(
        path=p,
        shape=(int(frames.shape[3]), int(frames.shape[2]), int(frames.shape[1])),
        n_frames=n,
        affine=_itk_affine(img),
        frame_duration=step,
        _read=lambda t: frames[t].T,
        times=times,
        info={"format": "Slicer sequence" if listed else "4D " + p.suffix[1:]},
    )
