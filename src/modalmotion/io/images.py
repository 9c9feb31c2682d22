"""NIfTI images in and out (nibabel): volumes, 3D+time sequences read frame by frame.

An image is data plus a 4x4 voxel-to-world (mm) affine, in nibabel's axis
order ``(X, Y, Z[, T])`` (see ``docs/conventions.md``). Sequences are opened
lazily: :meth:`ImageSequence.frame` reads one frame, so a long sequence is
never loaded whole. Writes are atomic.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError
from modalmotion.io.atomic import atomic_path

__all__ = [
    "ImageSequence",
    "load_volume",
    "open_sequence",
    "save_sequence",
    "save_volume",
]


def _nib() -> Any:
    import nibabel

    return nibabel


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


@dataclass(frozen=True, eq=False)
class ImageSequence:
    """A lazily read 3D+time image.

    Attributes
    ----------
    path : Path
    shape : tuple of int
        ``(X, Y, Z)`` of every frame.
    n_frames : int
    affine : ndarray, shape (4, 4)
        Voxel to world (mm).
    frame_duration : float
        Seconds between frames (NIfTI ``pixdim[4]``; 1.0 when unset).
    """

    path: Path
    shape: tuple[int, int, int]
    n_frames: int
    affine: FloatArray
    frame_duration: float
    _proxy: Any

    def frame(self, t: int) -> FloatArray:
        """Frame ``t`` as float64 ``(X, Y, Z)``; NaN or infinite voxels are refused."""
        if not 0 <= t < self.n_frames:
            raise InputError(f"frame {t} is outside 0..{self.n_frames - 1}")
        try:
            data = np.asarray(self._proxy[..., t], dtype=np.float64)
        except (OSError, EOFError, ValueError) as exc:
            raise InputError(
                f"image {str(self.path)!r}: frame {t} cannot be read ({exc}); "
                "the file may be truncated"
            ) from None
        if not np.all(np.isfinite(data)):
            raise InputError(
                f"image {str(self.path)!r}: frame {t} has NaN or infinite voxels"
            )
        return data

    @property
    def spacing(self) -> FloatArray:
        """Voxel size (mm) along each array axis."""
        return np.asarray(np.linalg.norm(self.affine[:3, :3], axis=0))


def open_sequence(path: str | os.PathLike[str]) -> ImageSequence:
    """Open a 4D NIfTI file as a sequence without reading its voxels."""
    img = _load(path)
    if len(img.shape) != 4:
        raise InputError(
            f"image {str(path)!r} has shape {img.shape}; a 3D+time sequence must be 4D "
            "(X, Y, Z, T)"
        )
    zooms = img.header.get_zooms()
    duration = float(zooms[3]) if len(zooms) > 3 and zooms[3] > 0 else 1.0
    return ImageSequence(
        path=Path(path),
        shape=tuple(int(v) for v in img.shape[:3]),  # type: ignore[arg-type]
        n_frames=int(img.shape[3]),
        affine=np.asarray(img.affine, dtype=np.float64),
        frame_duration=duration,
        _proxy=img.dataobj,
    )


def load_volume(path: str | os.PathLike[str]) -> tuple[FloatArray, FloatArray]:
    """Read a 3D NIfTI volume: ``(data (X, Y, Z) float64, affine (4, 4))``."""
    img = _load(path)
    if len(img.shape) != 3:
        raise InputError(
            f"image {str(path)!r} has shape {img.shape}; a volume must be 3D (X, Y, Z)"
        )
    data = np.asarray(img.dataobj, dtype=np.float64)
    if not np.all(np.isfinite(data)):
        raise InputError(f"image {str(path)!r} has NaN or infinite voxels")
    return data, np.asarray(img.affine, dtype=np.float64)


def _save(
    path: str | os.PathLike[str], data: Any, affine: Any, zooms: Any = None
) -> Path:
    nib = _nib()
    target = Path(path)
    if not (target.name.endswith(".nii") or target.name.endswith(".nii.gz")):
        raise InputError(f"output {str(target)!r} must end in .nii or .nii.gz")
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


def save_sequence(
    path: str | os.PathLike[str], images: Any, affine: Any, *, frame_duration: float
) -> Path:
    """Write a 4D ``(X, Y, Z, T)`` sequence (float32) with its affine and frame time."""
    arr = np.asarray(images, dtype=np.float32)
    if arr.ndim != 4:
        raise InputError(f"images of shape {arr.shape} must be 4D (X, Y, Z, T)")
    spacing = np.linalg.norm(np.asarray(affine)[:3, :3], axis=0)
    return _save(path, arr, affine, (*spacing, frame_duration))


def save_volume(path: str | os.PathLike[str], volume: Any, affine: Any) -> Path:
    """Write a 3D volume with its affine (dtype kept: uint8 masks stay uint8)."""
    arr = np.asarray(volume)
    if arr.ndim != 3:
        raise InputError(f"volume of shape {arr.shape} must be 3D (X, Y, Z)")
    return _save(path, arr, affine)
