"""Reading array files (``.npy``) with errors that name the file and the fix."""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core._validate import check_fits_in_memory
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
    _check_npy_header(p)
    try:
        arr = np.load(p, allow_pickle=False)
    except (ValueError, OSError, EOFError, SyntaxError) as exc:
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


def _check_npy_header(p: Path) -> None:
    """Refuse a damaged ``.npy`` header, or one that claims more than memory or file.

    The header is read alone (numpy's own reader), before any array is made:
    a header claiming 3e11 elements is refused with the size it would need.
    """
    fmt = np.lib.format
    try:
        with p.open("rb") as f:
            version = fmt.read_magic(f)
            if version == (1, 0):
                shape, _, dtype = fmt.read_array_header_1_0(f)
            else:
                shape, _, dtype = fmt.read_array_header_2_0(f)
            offset = f.tell()
    except Exception as exc:  # numpy's header parser raises many unrelated types
        if p.suffix.lower() == ".npz" or p.read_bytes()[:2] == b"PK":
            return  # an .npz archive: refused with its own message below
        raise InputError(
            f"field file {str(p)!r} has a damaged .npy header "
            f"({type(exc).__name__}: {exc}); save it with numpy.save"
        ) from None
    count = math.prod(int(n) for n in shape)
    check_fits_in_memory(
        8 * count,
        f"field file {str(p)!r} of shape {tuple(shape)} (float64)",
        "check the file: its header may be damaged",
    )
    if dtype.hasobject:
        return  # refused by np.load(allow_pickle=False), with numpy's message
    if p.stat().st_size < offset + count * dtype.itemsize:
        raise InputError(
            f"field file {str(p)!r} is truncated: its header's shape {tuple(shape)} "
            f"needs {offset + count * dtype.itemsize} bytes, the file has "
            f"{p.stat().st_size}"
        )
