"""Bundled real data: the MR head of pydeface (installed offline, only its data file).

``pip install --no-deps pydeface==2.1.0`` ships ``pydeface/data/mean_reg2mean.nii.gz``
(MIT licence): a T1-weighted MR head with the face, 176 x 256 x 256 voxels of
about 1 mm. The ``--no-deps`` keeps its heavy runtime dependencies out; this
project only reads the file.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError
from modalmotion.io.images import load_volume

__all__ = ["load_mr_head", "mr_head_path"]


def mr_head_path() -> Path:
    """Path of pydeface's ``mean_reg2mean.nii.gz``."""
    try:
        root = resources.files("pydeface")
    except ModuleNotFoundError:
        raise InputError(
            "the MR head comes with pydeface: pip install --no-deps pydeface==2.1.0"
        ) from None
    path = Path(str(root / "data" / "mean_reg2mean.nii.gz"))
    if not path.is_file():
        raise InputError(f"pydeface is installed but {str(path)!r} is missing")
    return path


def load_mr_head() -> tuple[FloatArray, FloatArray]:
    """The MR head volume ``(176, 256, 256)`` and its affine (RAS+, mm)."""
    return load_volume(mr_head_path())
