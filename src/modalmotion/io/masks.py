"""Masks from files: binary masks, label maps and 3D Slicer segmentations.

A mask file outlines the region to track. Binary masks (0 / 1, 0 / 255) and
soft ones (values in ``[0, 1]``) are read as they are: the region is where
the value is above 0.5. A label map holds several structures, one integer
each: the CAMUS echo data set's 1 (left-ventricular cavity), 2
(myocardium) and 3 (atrium), ACDC's cine MR 1 (RV), 2 (myocardium) and 3
(LV cavity), or a 3D Slicer segmentation (``.seg.nrrd``, its segments named
in the header, overlapping ones in layers along a fourth axis). Taking
every non-zero voxel would merge them, so a label map is refused unless the
label to track is chosen, by value or, for a Slicer segmentation, by its
segment's name.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError
from modalmotion.io._itk import _itk_array, _itk_header, _itk_image, _sitk
from modalmotion.io.images import _read_volume

__all__ = ["Segment", "load_mask", "segments"]

_NRRD = (".nrrd", ".nhdr")
_KEY = re.compile(r"Segment(\d+)_(Name|LabelValue|Layer)$")


@dataclass(frozen=True)
class Segment:
    """One segment of a 3D Slicer segmentation file.

    Attributes
    ----------
    name : str
        Its name in Slicer.
    value : int
        Its label value in its layer.
    layer : int
        The layer (the fourth axis of a file whose segments overlap; 0 in
        a file of one layer).
    """

    name: str
    value: int
    layer: int = 0


def segments(path: str | os.PathLike[str]) -> list[Segment]:
    """The segments a 3D Slicer ``.seg.nrrd`` names in its header.

    Parameters
    ----------
    path : str or path-like
        Any image file; only NRRD files carry segments.

    Returns
    -------
    list of Segment
        In the header's order; empty for a file without segments.
    """
    return _header(Path(path))[0]


def _header(p: Path) -> tuple[list[Segment], int]:
    """A NRRD file's segments and its components per voxel (``[], 1`` otherwise)."""
    if not p.name.lower().endswith(_NRRD) or not p.is_file():
        return [], 1
    reader = _itk_header(p)
    if reader is None:
        return [], 1  # unreadable: reading the image says why
    fields: dict[int, dict[str, str]] = {}
    for key in reader.GetMetaDataKeys():
        m = _KEY.match(key)
        if m:
            fields.setdefault(int(m[1]), {})[m[2]] = reader.GetMetaData(key).strip()
    out = []
    for _, f in sorted(fields.items()):
        try:
            value, layer = int(f.get("LabelValue", "1")), int(f.get("Layer", "0"))
        except ValueError:
            raise InputError(
                f"segmentation {str(p)!r} has a segment whose label value or layer "
                f"is not a number ({f}); save it again from 3D Slicer"
            ) from None
        out.append(Segment(name=f.get("Name", ""), value=value, layer=layer))
    return out, int(reader.GetNumberOfComponents())


def _labels(data: Any) -> list[int] | None:
    """The non-zero labels of an integer-valued volume; ``None`` if not integers."""
    d = np.asarray(data)
    # slice by slice: no copy of the whole volume (a 512^3 mask is 1 GiB)
    if not all(np.array_equal(part, np.rint(part)) for part in d):
        return None  # a soft mask
    lo, hi = float(d.min()), float(d.max())
    if lo >= 0 and hi < 2**16:
        counts = np.zeros(int(hi) + 1, dtype=np.int64)
        for part in d:
            counts += np.bincount(part.astype(np.int64).ravel(), minlength=len(counts))
        present = np.flatnonzero(counts)
    else:
        present = np.unique(d).astype(np.int64)
    return [int(v) for v in present if v != 0]


def _listing(labels: list[int], named: list[Segment]) -> str:
    names = {s.value: s.name for s in named if s.layer == 0}
    shown = [f"{v} {names[v]!r}" if v in names else str(v) for v in labels[:12]]
    more = f" and {len(labels) - 12} more" if len(labels) > 12 else ""
    return ", ".join(shown) + more


def _chosen(
    label: int | str, named: list[Segment], path: Path
) -> tuple[int, int | None]:
    """The label value and (for a Slicer segment) its layer that ``label`` names."""
    text = str(label).strip()
    if re.fullmatch(r"[+-]?\d+", text):
        return int(text), None
    hits = [s for s in named if s.name.casefold() == text.casefold()]
    if not hits:
        known = ", ".join(repr(s.name) for s in named)
        raise InputError(
            f"label {text!r} names no segment of {str(path)!r}; "
            + (
                f"its segments are {known}"
                if named
                else "it has no segment names (a 3D Slicer .seg.nrrd has); give "
                "the label's value"
            )
        )
    return hits[0].value, hits[0].layer


def _layer_of(value: int, named: list[Segment], path: Path, components: int) -> int:
    """The layer of the segment labelled ``value`` (a name where that is ambiguous)."""
    hits = [s for s in named if s.value == value]
    if components > 1 and len({s.layer for s in hits}) > 1:
        names = ", ".join(repr(s.name) for s in hits)
        raise InputError(
            f"label {value} of {str(path)!r} is the value of segments in several "
            f"layers ({names}); choose the region by its segment's name"
        )
    return hits[0].layer if hits else 0


def _layered(
    path: Path, layer: int | None, named: list[Segment], n: int
) -> tuple[FloatArray, FloatArray]:
    """A Slicer segmentation's voxels in one of its ``n`` layers."""
    sitk = _sitk()
    if layer is None:
        listing = ", ".join(f"{s.name!r} (layer {s.layer}, {s.value})" for s in named)
        raise InputError(
            f"mask {str(path)!r} is a 3D Slicer segmentation whose segments overlap "
            f"({n} layers: {listing}); choose the region by its segment's name "
            "(--label NAME)"
        )
    if not 0 <= layer < n:
        raise InputError(
            f"segmentation {str(path)!r} puts a segment in layer {layer} of {n}; "
            "save it again from 3D Slicer"
        )
    img = _itk_image(path)
    data, affine = _itk_array(sitk.VectorIndexSelectionCast(img, layer))
    return np.asarray(data, dtype=np.float64), affine


def _frame_of_sequence(
    p: Path, frame: int, frames: int | None
) -> tuple[FloatArray, FloatArray] | None:
    """Frame ``frame`` of a mask file holding one mask a frame; ``None`` if 3D.

    A 4D NIfTI, MetaImage or NRRD file (``track --masks`` writes one); a
    fourth axis of one (a mask drawn on one frame of a 4D image, saved
    with its axes) is the mask of whichever frame starts.
    """
    from modalmotion.io.images import _is_nifti, _load, open_sequence
    from modalmotion.io.stacks import stack_frames

    if not p.is_file():
        return None
    if _is_nifti(p):
        if len(_load(p).shape) != 4:
            return None
    elif stack_frames(str(p)) is None:
        return None
    seq = open_sequence(p)
    if seq.n_frames == 1:  # a fourth axis of one: a 3D mask, whatever the frame
        frame = 0
    elif frames is not None and seq.n_frames != frames:
        # a fourth axis that is not the sequence's frames: channels of a
        # one-hot segmentation, another study's masks
        raise InputError(
            f"mask {str(p)!r} holds {seq.n_frames} masks along its fourth axis and "
            f"the sequence {frames} frames; a mask a frame needs one for each (or "
            "one): give the start frame's mask as a 3D file"
        )
    if not 0 <= frame < seq.n_frames:
        raise InputError(
            f"mask {str(p)!r} holds {seq.n_frames} frame"
            f"{'' if seq.n_frames == 1 else 's'} of masks; the start frame {frame} is "
            "not one of them (give --start-frame within them, or a 3D mask)"
        )
    return np.asarray(seq.frame(frame), dtype=np.float64), seq.affine


def load_mask(
    path: str | os.PathLike[str],
    *,
    label: int | str | None = None,
    frame: int = 0,
    frames: int | None = None,
) -> tuple[FloatArray, FloatArray]:
    """A mask file's region: ``(data (X, Y, Z) float64, affine (4, 4))``.

    Parameters
    ----------
    path : str or path-like
        A binary or soft mask, a label map, or a 3D Slicer segmentation, in
        any format :func:`~modalmotion.io.images.load_volume` reads; or a
        4D file of one such mask a frame (``(X, Y, Z, T)``, as ``track
        --masks`` writes them), of which frame ``frame`` is read (``T = 1``:
        that one, whatever ``frame``).
    label : int or str, optional
        The structure to track: a label value, or a Slicer segment's name
        (case-insensitive). Required for a label map (more than one non-zero
        integer value) and for a segmentation whose segments overlap.
    frame : int, default 0
        The frame of a 4D mask file to read (the sequence's start frame);
        a 3D mask is the start's whatever it is.
    frames : int, optional
        The sequence's number of frames: a 4D mask file must hold as many
        (or one), else it is refused (its fourth axis is something else,
        the channels of a one-hot segmentation); any number if omitted.

    Returns
    -------
    data : ndarray of float64, shape (X, Y, Z)
        With ``label``: 1 in that label's voxels, 0 elsewhere; without: the
        file's values (the region is where they are above 0.5).
    affine : ndarray, shape (4, 4)
        Voxel to world (mm).

    Raises
    ------
    InputError
        A label map without ``label`` (the message lists its labels and
        segment names), a ``label`` the file does not hold, or a file that
        is not readable.
    """
    p = Path(path)
    named, components = _header(p)
    value, layer = (None, None) if label is None else _chosen(label, named, p)
    if value is not None and layer is None and named:
        layer = _layer_of(value, named, p, components)
    if named and components > 1:  # overlapping segments, one layer each
        data, affine = _layered(p, layer, named, components)
    else:
        framed = None if named else _frame_of_sequence(p, int(frame), frames)
        data, affine = _read_volume(p) if framed is None else framed
    labels = _labels(data)
    if value is None:
        if labels is not None and len(labels) > 1:
            raise InputError(
                f"mask {str(p)!r} is a label map (labels {_listing(labels, named)}); "
                "choose the region to track by its label (--label VALUE or NAME)"
            )
        return data, affine
    if labels is None:
        raise InputError(
            f"--label {label!r} chooses a label of a label map; mask {str(p)!r} "
            "holds values that are not integers (a soft mask: give it without "
            "--label)"
        )
    if value not in labels:
        raise InputError(
            f"label {label!r} is not in mask {str(p)!r} (its labels: "
            f"{_listing(labels, named) or 'none'})"
        )
    return (data == value).astype(np.float64), affine
