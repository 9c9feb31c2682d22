"""Validation of binary region masks, shared by edges and surfaces."""

from __future__ import annotations

from typing import Any

import numpy as np

from modalmotion._typing import BoolArray
from modalmotion.errors import InputError

__all__ = ["as_region", "as_support"]


def as_region(mask: Any) -> BoolArray:
    """A 3D boolean mask that outlines a region (neither empty nor everything)."""
    m = np.asarray(mask)
    if m.ndim != 3:
        raise InputError(f"mask of shape {m.shape} must be 3D (X, Y, Z)")
    m = m.astype(bool)
    if not m.any() or m.all():
        raise InputError("mask is empty or all foreground; it must outline a region")
    return m


def as_support(support: Any, n: int) -> Any:
    """Image-force weights ``(n,)`` in [0, 1] as float64, or None (1 everywhere)."""
    if support is None:
        return None
    w = np.asarray(support, dtype=np.float64)
    if w.shape != (n,) or not np.all((w >= 0) & (w <= 1)):
        raise InputError(f"support of shape {w.shape} must be {n} weights in [0, 1]")
    return w
