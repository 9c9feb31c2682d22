"""Validation helpers shared by the public functions of :mod:`modalmotion.core`.

Every helper raises :class:`~modalmotion.errors.InputError` with a one-line
message that names the offending value and what is allowed.
"""

from __future__ import annotations

import math
import operator
import os
from collections.abc import Sequence
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError

__all__ = [
    "as_count",
    "as_field",
    "as_non_negative",
    "as_positive",
    "check_fits_in_memory",
    "format_bytes",
]


def _show(value: Any) -> str:
    """``repr`` of a value, with numpy scalars shown as plain Python numbers."""
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, int) and value.bit_length() > 200:  # repr would be slow
        return f"an integer of {value.bit_length()} bits"
    text = repr(value)
    return text if len(text) <= 60 else f"{text[:40]}... ({len(text)} characters)"


MAX_COUNT = 2**53
"""The largest count accepted (an int beyond it is not exact as a float)."""


def as_count(name: str, value: Any, *, low: int = 1, high: int | None = None) -> int:
    """Return ``value`` as an ``int`` in ``low..high`` or raise InputError."""
    if isinstance(value, bool | np.bool_):
        raise InputError(f"{name}={value!r} must be an integer >= {low}, not a bool")
    try:
        n = operator.index(value)
    except TypeError:
        raise InputError(f"{name}={_show(value)} must be an integer >= {low}") from None
    if n < low or (high is not None and n > high):
        allowed = f">= {low}" if high is None else f"in {low}..{high}"
        raise InputError(
            f"{name}={_show(n)} is out of range; it must be an integer {allowed}"
        )
    if n > MAX_COUNT:  # no count of anything here is larger (nor exact as a float)
        raise InputError(f"{name}={_show(n)} is too large; counts go up to 2**53")
    return n


def as_positive(name: str, value: Any) -> float:
    """Return ``value`` as a finite, strictly positive ``float`` or raise."""
    shown = _show(value)
    if isinstance(value, bool | np.bool_):
        raise InputError(f"{name}={shown} must be a finite number > 0, not a bool")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name}={shown} must be a finite number > 0") from None
    if not (math.isfinite(x) and x > 0.0):
        raise InputError(f"{name}={shown} must be a finite number > 0")
    return x


def as_non_negative(name: str, value: Any) -> float:
    """Return ``value`` as a finite ``float >= 0`` or raise InputError."""
    shown = _show(value)
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name}={shown} must be a finite number >= 0") from None
    if isinstance(value, bool | np.bool_) or not (math.isfinite(x) and x >= 0.0):
        raise InputError(f"{name}={shown} must be a finite number >= 0")
    return x


def as_field(
    name: str, value: Any, *, n_nodes: int, grid_shape: Sequence[int] | None = None
) -> FloatArray:
    """Return a read-only float64 view or copy of a nodal field of shape ``(N, C)``.

    Accepts ``(N, C)`` or, when ``grid_shape`` is given, ``(*grid_shape, C)``;
    the result is always ``(N, C)`` in C node order. NaN or infinite values are
    refused. The input is never modified (a view is marked read-only).
    """
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(
            f"{name} must be a numeric array, got {type(value).__name__}"
        ) from None
    expected = f"({n_nodes}, C)"
    if grid_shape is not None and len(grid_shape) > 1:
        expected += f" or ({', '.join(map(str, grid_shape))}, C)"
    if arr.ndim == 2 and arr.shape[0] == n_nodes and arr.shape[1] >= 1:
        flat = arr
    elif (
        grid_shape is not None
        and arr.ndim == len(grid_shape) + 1
        and tuple(arr.shape[:-1]) == tuple(grid_shape)
        and arr.shape[-1] >= 1
    ):
        flat = arr.reshape(n_nodes, arr.shape[-1])
    else:
        raise InputError(
            f"{name} has shape {arr.shape}, which does not match the lattice's "
            f"{expected} (C components, usually 3)"
        )
    # One summing pass finds any NaN or inf (a huge finite sum may overflow:
    # only then is the elementwise test needed).
    if not np.isfinite(flat.sum()) and not np.all(np.isfinite(flat)):
        bad = np.argwhere(~np.isfinite(flat))[0]
        raise InputError(
            f"{name} has a non-finite value {_show(flat[tuple(bad)])} at row {bad[0]}, "
            f"column {bad[1]}; fields must be finite"
        )
    view = flat.view()
    view.flags.writeable = False
    return view


def format_bytes(n: float) -> str:
    """Format a byte count with a binary unit (``'1.5 GiB'``)."""
    if abs(n) >= 1024.0**5:  # beyond any machine: no float overflow on huge ints
        return "more than 1 PiB"
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if abs(n) < 1024.0 or unit == "TiB":
            return f"{n:.1f} {unit}" if unit != "B" else f"{int(n)} B"
        n /= 1024.0
    raise AssertionError("unreachable")  # pragma: no cover


def available_memory() -> int:
    """Bytes of memory the system reports as available (``MemAvailable``)."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:  # pragma: no cover - not Linux
        pass
    try:  # pragma: no cover - not Linux
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):  # pragma: no cover
        return 1 << 62


def check_fits_in_memory(nbytes: int, what: str, hint: str) -> None:
    """Refuse up front a request whose result would not fit in available memory."""
    if nbytes < 64 * 2**20:  # small requests: not worth reading /proc/meminfo
        return
    avail = available_memory()
    if nbytes > avail:
        raise InputError(
            f"{what} would need {format_bytes(nbytes)}, more than the "
            f"{format_bytes(avail)} of memory available; {hint}"
        )
