"""A lazily read 3D+time image: the one type every image reader returns.

:func:`~modalmotion.io.images.open_sequence` (NIfTI, MetaImage, NRRD, frame
files) and :func:`~modalmotion.io.dicom.open_dicom_sequence` (multi-frame
files, cine folders) both return an :class:`ImageSequence`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError

__all__ = ["ImageSequence"]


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
        Seconds between frames (NIfTI ``pixdim[4]``; 1.0 when unset; the
        median step when the frames are unevenly spaced).
    times : ndarray, shape (n_frames,)
        Seconds at each frame from the first (default ``t * frame_duration``).
    valid : ndarray of bool, shape (X, Y, Z), or None
        Where the frames hold image data (the ultrasound sector); None: all.
    info : dict
        What the reader found (format, calibration, dropped frames), for
        summaries.
    """

    path: Path
    shape: tuple[int, int, int]
    n_frames: int
    affine: FloatArray
    frame_duration: float
    _read: Callable[[int], Any]
    times: FloatArray | None = None
    valid: Any = None
    info: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        """Fill the frame times, check the valid mask."""
        if self.times is None:
            object.__setattr__(
                self, "times", np.arange(self.n_frames) * self.frame_duration
            )
        times = np.asarray(self.times, dtype=np.float64)
        if times.shape != (self.n_frames,) or not np.all(np.isfinite(times)):
            raise InputError(
                f"frame times of shape {times.shape} must be {self.n_frames} finite "
                "values"
            )
        if self.n_frames > 1 and not np.all(np.diff(times) > 0):
            raise InputError("frame times must increase from frame to frame")
        object.__setattr__(self, "times", times)
        if self.valid is not None and np.shape(self.valid) != self.shape:
            raise InputError(
                f"valid mask of shape {np.shape(self.valid)} must be {self.shape}"
            )

    def frame(self, t: int) -> FloatArray:
        """Frame ``t`` as float64 ``(X, Y, Z)``; NaN or infinite voxels are refused."""
        if not 0 <= t < self.n_frames:
            raise InputError(f"frame {t} is outside 0..{self.n_frames - 1}")
        try:
            data = np.asarray(self._read(t), dtype=np.float64)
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
