"""Files in and out: atomic writes, arrays, figures.

Only this layer touches files; heavy dependencies (matplotlib) are imported
inside the functions that need them.
"""

from __future__ import annotations

from modalmotion.io.arrays import load_field
from modalmotion.io.atomic import (
    atomic_path,
    refuse_overwrite,
    save_json,
    save_npy,
    save_npz,
)

__all__ = [
    "atomic_path",
    "load_field",
    "refuse_overwrite",
    "save_json",
    "save_npy",
    "save_npz",
]
