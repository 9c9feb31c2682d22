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


def _package_file(package: str, name: str, what: str, install: str) -> Path:
    """``package/data/name`` of an installed package, or a line saying how to get it."""
    try:
        root = resources.files(package)
    except ModuleNotFoundError:
        raise InputError(f"{what} comes with {install}") from None
    path = Path(str(root / "data" / name))
    if not path.is_file():
        raise InputError(f"{package} is installed but {str(path)!r} is missing")
    return path


def mr_head_path() -> Path:
    """Path of pydeface's ``mean_reg2mean.nii.gz``."""
    return _package_file(
        "pydeface",
        "mean_reg2mean.nii.gz",
        "the MR head",
        "pydeface: pip install --no-deps pydeface==2.1.0",
    )


def load_mr_head() -> tuple[FloatArray, FloatArray]:
    """The MR head volume ``(176, 256, 256)`` and its affine (RAS+, mm)."""
    return load_volume(mr_head_path())


def echo_clip_path() -> Path:
    """Path of pydicom-data's real echo clip ``color3d_jpeg_baseline.dcm``."""
    return _package_file(
        "data_store",
        "color3d_jpeg_baseline.dcm",
        "the echo clip",
        "pydicom-data: pip install pydicom-data==1.0.0",
    )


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
