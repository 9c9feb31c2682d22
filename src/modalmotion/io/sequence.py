"""A lazily read 3D+time image: the one type every image reader returns.

:func:`~modalmotion.io.images.open_sequence` (NIfTI, MetaImage, NRRD, frame
files) and :func:`~modalmotion.io.dicom.open_dicom_sequence` (multi-frame
files, cine folders) both return an :class:`ImageSequence`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core._validate import check_fits_in_memory
from modalmotion.errors import InputError

__all__ = ["ImageSequence", "check_affine"]


def non_finite_detail(data: Any) -> str:
    """How many voxels of ``data`` are NaN or infinite, where the first is, the fix.

    The tail of a refusal: ``" (3 of 1000; the first at voxel (4, 0, 2)): fill
    them with the background value first (numpy.nan_to_num, for one)"``.
    """
    bad = ~np.isfinite(np.asarray(data))
    first = tuple(int(i) for i in np.argwhere(bad)[0]) if bad.any() else ()
    return (
        f" ({int(bad.sum())} of {bad.size}; the first at voxel {first}): fill them "
        "with the background value first (numpy.nan_to_num, for one)"
    )


def check_affine(what: str, affine: Any) -> FloatArray:
    """``affine`` as a float64 (4, 4) voxel-to-world matrix that maps a volume.

    A header with a zero voxel size or two parallel axes (a damaged or
    hand-edited sform, a spacing of 0) maps the whole image onto a plane: no
    world point has a voxel, and every later step would fail far from the
    cause.

    Parameters
    ----------
    what : str
        The file or option, as messages name it (``"image 'a.nii'"``).
    affine : array_like, shape (4, 4)
        Voxel to world (mm).

    Returns
    -------
    ndarray of float64, shape (4, 4)

    Raises
    ------
    InputError
        Not finite, not (4, 4), or its 3x3 part singular (its smallest
        singular value under 1e-6 of its largest).
    """
    a = np.asarray(affine, dtype=np.float64)
    if a.shape != (4, 4) or not np.all(np.isfinite(a)):
        raise InputError(
            f"{what} has a voxel-to-world affine of shape {a.shape} that is not a "
            "finite 4x4 matrix; fix its header (sform / qform, or spacing, origin "
            "and direction)"
        )
    sv = np.linalg.svd(a[:3, :3], compute_uv=False)
    if not sv[-1] > 1e-6 * sv[0]:
        sizes = "x".join(f"{v:g}" for v in np.linalg.norm(a[:3, :3], axis=0))
        raise InputError(
            f"{what} has a singular voxel-to-world affine (voxel sizes {sizes} mm, "
            "axes in one plane): no world point has a voxel; fix its header "
            "(sform / qform, or spacing and direction)"
        )
    return a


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
    first_frame : int
        The file's frame that is frame 0 here (:meth:`from_frame`; 0 for a
        whole sequence); messages name the file's frame numbers.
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
    first_frame: int = 0

    def __post_init__(self) -> None:
        """Fill the frame times, check the affine and the valid mask."""
        object.__setattr__(
            self, "affine", check_affine(f"image {str(self.path)!r}", self.affine)
        )
        check_fits_in_memory(  # one frame as float64, before any is read
            8 * math.prod(self.shape),
            f"a frame of image {str(self.path)!r} (shape {tuple(self.shape)}, float64)",
            "check the file: its header may be damaged",
        )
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
        number = self.first_frame + t  # the file's
        try:
            data = np.asarray(self._read(t), dtype=np.float64)
        except (OSError, EOFError, ValueError) as exc:
            raise InputError(
                f"image {str(self.path)!r}: frame {number} cannot be read ({exc}); "
                "the file may be truncated"
            ) from None
        if not np.all(np.isfinite(data)):
            raise InputError(
                f"image {str(self.path)!r}: frame {number} has NaN or infinite voxels"
                f"{non_finite_detail(data)}"
            )
        return data

    def from_frame(self, first: int) -> ImageSequence:
        """The sequence from frame ``first`` on (a view: nothing is read).

        Frame ``t`` of the view is frame ``first + t`` of this sequence; the
        times are this sequence's own (the view's first time is
        ``times[first]``), and :attr:`first_frame` counts from the file's.

        Parameters
        ----------
        first : int
            ``0 <= first < n_frames``.

        Returns
        -------
        ImageSequence
        """
        if isinstance(first, bool) or not isinstance(first, (int, np.integer)):
            raise InputError(f"first frame {first!r} must be a frame number")
        k = int(first)
        if not 0 <= k < self.n_frames:
            raise InputError(
                f"first frame {k} is outside 0..{self.n_frames - 1} (the sequence "
                f"has {self.n_frames} frames)"
            )
        if k == 0:
            return self
        assert self.times is not None
        read = self._read
        return replace(
            self,
            n_frames=self.n_frames - k,
            _read=lambda t: read(k + t),
            times=np.asarray(self.times)[k:],
            first_frame=self.first_frame + k,
        )

    @property
    def spacing(self) -> FloatArray:
        """Voxel size (mm) along each array axis."""
        return np.asarray(np.linalg.norm(self.affine[:3, :3], axis=0))
