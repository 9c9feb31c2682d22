"""Images in and out: volumes, and 3D+time sequences read frame by frame.

Formats: NIfTI (``.nii``, ``.nii.gz``) through nibabel; MetaImage
(``.mha``, ``.mhd``), NRRD (``.nrrd``, ``.nhdr``) and DICOM volumes (a folder
holding one series, or a single file) through SimpleITK. A sequence is a 4D
NIfTI file, one 3D file per frame (a list of paths, a folder of them, or a
glob pattern such as ``frames/t*.mha``), in time order, or DICOM as scanners
write it: a multi-frame file (ultrasound clip, enhanced MR / CT) or a folder
of cine frames, read through pydicom (:mod:`modalmotion.io.dicom`).

An image is data plus a 4x4 voxel-to-world (mm) affine, in nibabel's axis
order ``(X, Y, Z[, T])`` and RAS+ world axes (see ``docs/conventions.md``).
SimpleITK images (LPS+ world, arrays in ``(Z, Y, X)`` order) are converted:
the affine is ``diag(-1, -1, 1) [D diag(spacing) | origin]`` and the array is
transposed, so a voxel lands at the same physical point whatever the format.
Sequences are opened lazily: :meth:`ImageSequence.frame` reads one frame, so
a long sequence is never loaded whole. Writes are atomic.
"""

from __future__ import annotations

import glob
import math
import os
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core._validate import check_fits_in_memory
from modalmotion.errors import InputError
from modalmotion.io._itk import _LPS_TO_RAS, _read_itk, _sitk
from modalmotion.io.atomic import atomic_path
from modalmotion.io.sequence import ImageSequence, check_affine, non_finite_detail
from modalmotion.io.stacks import open_stack, stack_frames

__all__ = [
    "ImageSequence",
    "load_volume",
    "open_sequence",
    "save_sequence",
    "save_volume",
]


_NIFTI = (".nii", ".nii.gz")
_ITK = (".mha", ".mhd", ".nrrd", ".nhdr", ".dcm")


def _nib() -> Any:
    import nibabel

    return nibabel


def _is_nifti(p: Path) -> bool:
    return p.name.lower().endswith(_NIFTI)


def _load(path: str | os.PathLike[str]) -> Any:
    p = Path(path)
    if not p.is_file():
        raise InputError(f"image {str(p)!r} does not exist")
    nib = _nib()
    try:
        return nib.load(str(p))
    except Exception as exc:  # nibabel raises several unrelated types here
        raise InputError(
            f"image {str(p)!r} is not a readable NIfTI image "
            f"({type(exc).__name__}: {exc})"
        ) from None


def _nifti_data(img: Any, path: Path) -> Any:
    """A NIfTI image's voxels: its header's size checked first, damage one line."""
    shape = tuple(int(n) for n in img.shape)
    check_fits_in_memory(
        8 * math.prod(shape),
        f"image {str(path)!r} of shape {shape} (float64)",
        "check the file: its header may be damaged",
    )
    try:
        return np.asarray(img.dataobj)
    except Exception as exc:  # truncated or damaged data: many unrelated types
        raise InputError(
            f"image {str(path)!r} cannot be read ({type(exc).__name__}: {exc}); "
            "the file may be truncated or damaged"
        ) from None


def _check_scalar(dtype: Any, path: Path) -> None:
    """Refuse voxels that are not one real number each (complex, RGB records)."""
    kind = np.dtype(dtype).kind
    if kind == "c":
        raise InputError(
            f"image {str(path)!r} has complex voxels ({np.dtype(dtype)}); give a "
            "real image, for instance its magnitude"
        )
    if kind not in "biuf":
        raise InputError(
            f"image {str(path)!r} has voxels of type {np.dtype(dtype)}; give a "
            "scalar image (one number a voxel; colour as its luminance)"
        )


_SPACE_UNITS = {"meter": 1000.0, "micron": 1e-3}
"""mm per unit of a NIfTI header's spatial units (``xyzt_units``); mm and
"unknown" (the usual 0, read as mm) are 1."""

_TIME_UNITS = {"msec": 1e-3, "usec": 1e-6}
"""Seconds per unit of a NIfTI header's time units; seconds and "unknown"
are 1 (a frequency or ppm axis, not time, is read as given)."""


def _nifti_affine(img: Any) -> FloatArray:
    """A NIfTI image's voxel-to-world affine in mm, whatever its spatial units.

    nibabel gives the affine in the header's units (``xyzt_units``): a file
    in metres or microns would be tracked 1000 times too small or too large.
    """
    affine = np.asarray(img.affine, dtype=np.float64).copy()
    affine[:3] *= _SPACE_UNITS.get(_units(img)[0], 1.0)
    return affine


def _units(img: Any) -> tuple[str, str]:
    """A NIfTI header's spatial and time units (``"unknown"`` where it has none)."""
    units = getattr(img.header, "get_xyzt_units", None)
    return ("unknown", "unknown") if units is None else tuple(units())


def _read_volume(path: Path) -> tuple[FloatArray, FloatArray]:
    """Any supported 3D volume: data (X, Y, Z) float64 and affine."""
    if path.is_dir() or not _is_nifti(path):
        if not path.exists():
            raise InputError(f"image {str(path)!r} does not exist")
        if path.is_file() and not path.name.lower().endswith(_ITK):
            raise InputError(
                f"image {str(path)!r} has an unknown extension; give NIfTI (.nii, "
                ".nii.gz), MetaImage (.mha, .mhd), NRRD (.nrrd) or DICOM"
            )
        data, affine = _read_itk(path)
    else:
        img = _load(path)
        data = _nifti_data(img, path)
        affine = _nifti_affine(img)
    _check_scalar(np.asarray(data).dtype, path)
    if data.ndim == 2:
        data = data[:, :, None]  # a 2D image: one slice, (X, Y, 1)
    if data.ndim != 3:
        raise InputError(
            f"image {str(path)!r} has shape {data.shape}; a volume must be 3D (X, Y, Z)"
            " or 2D (X, Y)"
        )
    out = np.asarray(data, dtype=np.float64)
    if not np.all(np.isfinite(out)):
        raise InputError(
            f"image {str(path)!r} has NaN or infinite voxels{non_finite_detail(out)}"
        )
    return out, check_affine(f"image {str(path)!r}", affine)


def _frame_files(source: Any) -> list[Path] | None:
    """The per-frame files of a list, a folder of frame files or a glob; else None.

    A folder's or a glob's files are in natural order (:func:`_natural_key`):
    ``frame_2`` before ``frame_10``, as a list gives them.
    """
    if isinstance(source, (list, tuple)):
        return [Path(p) for p in source]
    text = str(source)
    if any(c in text for c in "*?["):
        return [Path(p) for p in sorted(glob.glob(text), key=_natural_key)]
    p = Path(text)
    if p.is_dir():
        files = sorted(
            (
                f
                for f in p.iterdir()
                if f.is_file() and f.name.lower().endswith(_NIFTI + _ITK[:4])
            ),
            key=_natural_key,
        )
        return files or None  # a folder without frame files: a DICOM series
    return None


def _natural_key(path: str | os.PathLike[str]) -> tuple[Any, ...]:
    """Sort key of a path with its digit runs compared as numbers.

    ``frame_2.nii`` sorts before ``frame_10.nii`` (text order puts ``10``
    first: frames written without zero padding would be tracked out of
    time order); zero-padded names keep their order.

    Examples
    --------
    >>> sorted(["f10.nii", "f2.nii", "f1.nii"], key=_natural_key)
    ['f1.nii', 'f2.nii', 'f10.nii']
    """
    parts = re.split(r"(\d+)", os.fspath(path))
    return tuple((0, int(w), w) if w.isdigit() else (1, 0, w) for w in parts)


def _is_dicom_source(path: Path) -> bool:
    """A multi-frame DICOM file, or a folder of DICOM files and no frame files.

    A folder's other files (a ``README``, ``.DS_Store``, a polygon drawn on
    the images, a viewer's thumbnails) do not make it something else: the
    DICOM reader takes the DICOM files' images and leaves the rest. A folder
    that holds NIfTI / MetaImage / NRRD files is a folder of frame files
    (:func:`_frame_files`).
    """
    from modalmotion.io.dicom import is_dicom_file

    if path.is_file():
        return path.name.lower().endswith(".dcm") or is_dicom_file(path)
    if path.is_dir():
        files = [
            f for f in path.iterdir() if f.is_file() and not f.name.startswith(".")
        ]
        if any(f.name.lower().endswith(_NIFTI + _ITK[:4]) for f in files):
            return False
        return any(f.name.lower().endswith(".dcm") or is_dicom_file(f) for f in files)
    return False


def _several(source: Any) -> bool:
    """A list of paths or a glob pattern: several files, not one."""
    return isinstance(source, (list, tuple)) or any(c in str(source) for c in "*?[")


def _is_stack(source: Any) -> bool:
    """One MetaImage / NRRD file holding frames (4D, or a Slicer sequence)."""
    return not _several(source) and stack_frames(str(source)) is not None


def open_sequence(
    source: str | os.PathLike[str] | Sequence[str | os.PathLike[str]],
    *,
    frame_duration: float | None = None,
    pixel_size: float | None = None,
    time_axis: str = "t",
) -> ImageSequence:
    """Open a 3D+time (or 2D+time) sequence without reading its voxels.

    Parameters
    ----------
    source : path, glob pattern or list of paths
        A 4D NIfTI file; one 3D volume per frame in any supported format
        (a list, a folder of them, or a glob pattern), in time order; a
        multi-frame DICOM file; a folder of DICOM cine frames; or a 4D
        MetaImage / NRRD file or 3D Slicer sequence (``.seq.nrrd``), read
        whole (:mod:`modalmotion.io.stacks`).
    frame_duration : float, optional
        Seconds between frames; default the file's (NIfTI ``pixdim[4]``,
        DICOM and Slicer frame times), else 1.0.
    pixel_size : float, optional
        mm per pixel for a DICOM file without calibration (used only then).
    time_axis : {"t", "z"}, default "t"
        ``"z"``: ``source`` is one 3D file whose third axis is time, a
        2D+time clip saved as a volume (CAMUS); its frames are ``(X, Y, 1)``.
    """
    if frame_duration is not None and not (
        math.isfinite(frame_duration) and frame_duration > 0
    ):
        raise InputError(
            f"frame duration {frame_duration!r} must be a positive number of seconds"
        )
    if pixel_size is not None and not (math.isfinite(pixel_size) and pixel_size > 0):
        raise InputError(f"pixel size {pixel_size!r} must be a positive number of mm")
    if time_axis != "t":
        if time_axis != "z":
            raise InputError(f"time axis {time_axis!r} must be 't' or 'z'")
        if _several(source):
            raise InputError(
                f"--time-axis z reads one file whose third axis is time; "
                f"{source!r} names several"
            )
        return _z_as_time(Path(str(source)), frame_duration)
    if _is_stack(source):
        return open_stack(str(source), frame_duration=frame_duration)
    if not isinstance(source, (list, tuple)) and _is_dicom_source(Path(str(source))):
        from modalmotion.io.dicom import open_dicom_sequence

        return open_dicom_sequence(  # type: ignore[no-any-return]
            str(source), pixel_size=pixel_size, frame_duration=frame_duration
        )
    files = _frame_files(source)
    if files is not None:
        return _open_frames(str(source), files, frame_duration)
    path = Path(str(source))
    if not _is_nifti(path):
        raise InputError(
            f"sequence {str(path)!r} must be a 4D NIfTI, MetaImage or NRRD file, a "
            "3D Slicer sequence (.seq.nrrd), a multi-frame DICOM file, a folder of "
            "DICOM cine frames, or one 3D file per frame (a list, a folder or a glob "
            "pattern); a 2D+time clip saved as a volume with --time-axis z"
        )
    img = _load(path)
    _check_scalar(img.get_data_dtype(), path)
    if len(img.shape) != 4:
        raise InputError(
            f"image {str(path)!r} has shape {img.shape}; a 3D+time sequence must be 4D "
            "(X, Y, Z, T)"
            + (
                ", and a 2D+time clip (X, Y, 1, T): if its last axis is time, give "
                "--time-axis z"
                if len(img.shape) == 3
                else ""
            )
        )
    zooms = img.header.get_zooms()
    step = float(zooms[3]) * _TIME_UNITS.get(_units(img)[1], 1.0)  # a 4D image
    duration = step if step > 0 else 1.0
    proxy = img.dataobj
    return ImageSequence(
        path=path,
        shape=tuple(int(v) for v in img.shape[:3]),  # type: ignore[arg-type]
        n_frames=int(img.shape[3]),
        affine=_nifti_affine(img),
        frame_duration=duration if frame_duration is None else float(frame_duration),
        _read=lambda t: proxy[..., t],
    )


def _z_as_time(p: Path, frame_duration: float | None) -> ImageSequence:
    """A volume ``(X, Y, T)`` as a 2D+time clip of ``(X, Y, 1)`` frames."""
    data, affine = _read_volume(p)
    if data.shape[2] < 2:
        raise InputError(
            f"--time-axis z reads the third axis of {str(p)!r} as time; it has "
            f"{data.shape[2]} slice (shape {data.shape})"
        )
    a = affine.copy()
    normal = a[:3, 2] / np.linalg.norm(a[:3, 2])
    a[:3, 2] = normal  # one slice 1 mm thick, along the file's third axis
    step = 1.0 if frame_duration is None else float(frame_duration)
    return ImageSequence(
        path=p,
        shape=(int(data.shape[0]), int(data.shape[1]), 1),
        n_frames=int(data.shape[2]),
        affine=a,
        frame_duration=step,
        _read=lambda t: data[:, :, t : t + 1],
        info={"format": "volume, z as time"},
    )


def _open_frames(
    name: str, files: list[Path], frame_duration: float | None
) -> ImageSequence:
    if not files:
        raise InputError(f"sequence {name!r} matches no image files")
    if len(files) < 2:
        raise InputError(
            f"sequence {name!r} has one frame ({str(files[0])!r}); give two or more"
        )
    first, affine = _read_volume(files[0])

    def read(t: int) -> FloatArray:
        data, a = (first, affine) if t == 0 else _read_volume(files[t])
        if data.shape != first.shape or not np.allclose(a, affine, atol=1e-4):
            raise InputError(
                f"frame {t} ({str(files[t])!r}) has shape {data.shape} and another "
                f"grid than frame 0 (shape {first.shape}); frames must share one grid"
            )
        return data

    return ImageSequence(
        path=Path(name),
        shape=tuple(int(v) for v in first.shape),  # type: ignore[arg-type]
        n_frames=len(files),
        affine=affine,
        frame_duration=1.0 if frame_duration is None else float(frame_duration),
        _read=read,
    )


def load_volume(path: str | os.PathLike[str]) -> tuple[FloatArray, FloatArray]:
    """Read a 3D volume: ``(data (X, Y, Z) float64, affine (4, 4))``.

    NIfTI, MetaImage, NRRD, or DICOM (a series folder or one file); see the
    module notes for the world axes. A 2D image comes back as ``(X, Y, 1)``
    (one slice; 2D+time sequences are ``(X, Y, 1, T)`` or one 2D file per
    frame).
    """
    return _read_volume(Path(path))


def _save(
    path: str | os.PathLike[str], data: Any, affine: Any, zooms: Any = None
) -> Path:
    nib = _nib()
    target = Path(path)
    if target.name.lower().endswith((".mha", ".nrrd")) and np.ndim(data) == 3:
        return _save_itk(target, data, affine)
    if not (target.name.endswith(".nii") or target.name.endswith(".nii.gz")):
        raise InputError(
            f"output {str(target)!r} must end in .nii or .nii.gz (volumes also .mha, "
            ".nrrd)"
        )
    img = nib.Nifti1Image(np.asarray(data), np.asarray(affine, dtype=np.float64))
    img.header.set_xyzt_units("mm", "sec")
    if zooms is not None:
        img.header.set_zooms(zooms)
    with atomic_path(target) as tmp:
        suffix = ".nii.gz" if target.name.endswith(".nii.gz") else ".nii"
        named = tmp.with_name(tmp.name + suffix)
        nib.save(img, str(named))
        os.replace(named, tmp)
    return target


def _save_itk(target: Path, data: Any, affine: Any) -> Path:
    """A 3D volume through SimpleITK (MetaImage or NRRD), LPS+ world."""
    sitk = _sitk()

    a = np.asarray(affine, dtype=np.float64)
    spacing = np.linalg.norm(a[:3, :3], axis=0)
    img = sitk.GetImageFromArray(np.ascontiguousarray(np.asarray(data).T))
    img.SetSpacing(spacing.tolist())
    img.SetOrigin((_LPS_TO_RAS @ a[:3, 3]).tolist())
    img.SetDirection((_LPS_TO_RAS @ a[:3, :3] / spacing).reshape(-1).tolist())
    with atomic_path(target) as tmp:
        named = tmp.with_name(tmp.name + target.suffix)
        sitk.WriteImage(img, str(named), useCompression=False)
        os.replace(named, tmp)
    return target


def save_sequence(
    path: str | os.PathLike[str],
    images: Any,
    affine: Any,
    *,
    frame_duration: float,
    dtype: Any = np.float32,
) -> Path:
    """Write a 4D ``(X, Y, Z, T)`` sequence with its affine and frame time.

    ``dtype`` of the stored voxels: float32 by default, ``uint8`` for masks.
    """
    arr = np.asarray(images, dtype=dtype)
    if arr.ndim != 4:
        raise InputError(f"images of shape {arr.shape} must be 4D (X, Y, Z, T)")
    spacing = np.linalg.norm(np.asarray(affine)[:3, :3], axis=0)
    return _save(path, arr, affine, (*spacing, frame_duration))


def save_volume(path: str | os.PathLike[str], volume: Any, affine: Any) -> Path:
    """Write a 3D volume with its affine (dtype kept: uint8 masks stay uint8).

    ``.nii`` / ``.nii.gz`` through nibabel, ``.mha`` / ``.nrrd`` through SimpleITK.
    """
    arr = np.asarray(volume)
    if arr.ndim != 3:
        raise InputError(f"volume of shape {arr.shape} must be 3D (X, Y, Z)")
    return _save(path, arr, affine)
