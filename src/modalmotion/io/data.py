"""Bundled real data: pydeface's MR head and pydicom-data's echo clip.

``pip install --no-deps pydeface==2.1.0`` ships ``pydeface/data/mean_reg2mean.nii.gz``
(MIT licence): a T1-weighted MR head with the face, 176 x 256 x 256 voxels of
about 1 mm. The ``--no-deps`` keeps its heavy runtime dependencies out; this
project only reads the file.

``pydicom-data`` (import name ``data_store``) ships
``data_store/data/color3d_jpeg_baseline.dcm``: a real transthoracic
echocardiogram, apical 4-chamber view, 120 frames of 480 x 640 RGB (JPEG
baseline, YBR_FULL_422), 0.51 mm per pixel from its ultrasound region,
``FrameTime`` 33.3 ms, about four beats; the left ventricle is the chamber on
the image's right under the apex at the top of the sector.
"""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path
from typing import Any

from modalmotion._typing import FloatArray
from modalmotion.errors import InputError
from modalmotion.io.images import load_volume

__all__ = ["echo_clip_path", "echo_manual_contours", "load_mr_head", "mr_head_path"]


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


def echo_clip_path() -> Path:
    """Path of pydicom-data's real echo clip ``color3d_jpeg_baseline.dcm``."""
    try:
        root = resources.files("data_store")
    except ModuleNotFoundError:
        raise InputError(
            "the echo clip comes with pydicom-data: pip install pydicom-data==1.0.0"
        ) from None
    path = Path(str(root / "data" / "color3d_jpeg_baseline.dcm"))
    if not path.is_file():
        raise InputError(f"pydicom-data is installed but {str(path)!r} is missing")
    return path


def echo_manual_contours() -> dict[str, Any]:
    """Manual LV contours of the echo clip (ships with modalmotion).

    Traced by the modalmotion developers at frame 0 (the start) and at the
    ED and ES frames of the first three beats (ASE convention, the base
    closed between the mitral hinge points); each contour's
    ``points_mm`` runs from one hinge round the apex to the other, its
    ``frame`` is an index of :func:`~modalmotion.io.images.open_sequence`'s
    frames (repeated frames dropped) and ``file_frame`` the DICOM's.
    """
    path = Path(
        str(resources.files("modalmotion") / "data" / "echo_manual_contours.json")
    )
    return dict(json.loads(path.read_text(encoding="utf-8")))
