"""Reading array files (``.npy``) with errors that name the file and the fix."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError

__all__ = ["load_field"]


def load_field(path: str | os.PathLike[str]) -> FloatArray:
    """Load a nodal field from a ``.npy`` file as float64.

    Parameters
    ----------
    path : path-like
        A ``.npy`` file holding a real array, usually ``(N, 3)`` or
        ``(*shape, 3)`` displacements in mm. Pickled objects are refused.

    Returns
    -------
    ndarray of float64
        The array, as stored.
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(f"field file {str(p)!r} does not exist")
    try:
        arr = np.load(p, allow_pickle=False)
    except (ValueError, OSError, EOFError) as exc:
        raise InputError(
            f"field file {str(p)!r} is not a readable .npy array ({exc}); "
            "save it with numpy.save"
        ) from None
    if isinstance(arr, np.lib.npyio.NpzFile):  # pragma: no cover - .npz given
        raise InputError(
            f"field file {str(p)!r} is an .npz archive; give one .npy array"
        )
    if not (
        np.issubdtype(arr.dtype, np.floating) or np.issubdtype(arr.dtype, np.integer)
    ):
        raise InputError(
            f"field file {str(p)!r} holds {arr.dtype} values; it must be real"
        )
    return np.asarray(arr, dtype=np.float64)
