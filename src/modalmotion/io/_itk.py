"""SimpleITK reading shared by the readers: LPS+ to RAS+, arrays to ``(X, Y, Z)``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError

_LPS_TO_RAS = np.diag([-1.0, -1.0, 1.0])


def _sitk() -> Any:
    import SimpleITK

    return SimpleITK


def _read_itk(path: Path) -> tuple[Any, FloatArray]:
    """Read with SimpleITK (a file, or a folder of one DICOM series)."""
    img = _itk_image(path)
    if img.GetDimension() > 3:
        raise InputError(
            f"image {str(path)!r} has {img.GetDimension()} dimensions (size "
            f"{tuple(img.GetSize())}); a volume must be 3D (a 4D file is a "
            "sequence: give it as the sequence)"
        )
    if img.GetNumberOfComponentsPerPixel() != 1:
        raise InputError(
            f"image {str(path)!r} has {img.GetNumberOfComponentsPerPixel()} "
            "components per voxel; give a scalar image"
        )
    return _itk_array(img)


def _itk_header(path: Path) -> Any:
    """A SimpleITK reader that has read a file's header only (``None``: unreadable).

    An unreadable file is left for the full read, whose message says why.
    """
    sitk = _sitk()
    reader = sitk.ImageFileReader()
    reader.SetFileName(str(path))
    try:
        reader.ReadImageInformation()
    except RuntimeError:
        return None
    return reader


def _itk_image(path: Path) -> Any:
    """The SimpleITK image of a file or a folder of one DICOM series."""
    sitk = _sitk()

    try:
        if path.is_dir():
            reader = sitk.ImageSeriesReader()
            ids = reader.GetGDCMSeriesIDs(str(path))
            if not ids:
                raise InputError(f"folder {str(path)!r} holds no DICOM series")
            if len(ids) > 1:
                raise InputError(
                    f"folder {str(path)!r} holds {len(ids)} DICOM series; give a "
                    "folder with one"
                )
            reader.SetFileNames(reader.GetGDCMSeriesFileNames(str(path), ids[0]))
            img = reader.Execute()
        else:
            img = sitk.ReadImage(str(path))
    except RuntimeError as exc:
        first = str(exc).strip().splitlines()[-1] if str(exc).strip() else ""
        raise InputError(
            f"image {str(path)!r} is not a readable image ({first})"
        ) from None
    return img


def _itk_array(img: Any) -> tuple[Any, FloatArray]:
    """A scalar SimpleITK image's voxels ``(X, Y, Z)`` and RAS+ affine."""
    data = _sitk().GetArrayFromImage(img).T  # a copy, (X, Y, Z) order
    return data, _itk_affine(img)


def _itk_affine(img: Any) -> FloatArray:
    """RAS+ voxel-to-world affine of a SimpleITK image's first three axes.

    A 2D image gets a unit third axis; a 4D one (frames along the fourth)
    its first three.
    """
    dim = img.GetDimension()
    k = min(dim, 3)
    direction = np.eye(3)
    spacing = np.ones(3)
    origin = np.zeros(3)
    direction[:k, :k] = np.reshape(img.GetDirection(), (dim, dim))[:k, :k]
    spacing[:k] = img.GetSpacing()[:k]
    origin[:k] = img.GetOrigin()[:k]
    affine = np.eye(4)
    affine[:3, :3] = _LPS_TO_RAS @ direction @ np.diag(spacing)
    affine[:3, 3] = _LPS_TO_RAS @ origin
    return affine
