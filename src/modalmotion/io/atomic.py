"""Atomic output files: write to a temporary sibling, then rename.

A reader never sees a half-written file, and an interrupted write leaves the
previous file (if any) untouched.
"""

from __future__ import annotations

import contextlib
import json
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion.errors import InputError

__all__ = [
    "atomic_path",
    "refuse_overwrite",
    "save_bytes",
    "save_json",
    "save_npy",
    "save_npz",
]


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it to ``path`` on success.

    The temporary file is ``.{name}.tmp-{pid}{suffix}`` in the same folder
    (so the rename is atomic); it is removed if the body raises.
    """
    target = Path(path)
    if target.is_dir():
        raise InputError(f"output {str(target)!r} is a folder; give a file name")
    parent = target.parent
    if not parent.exists():
        raise InputError(
            f"output folder {str(parent)!r} does not exist; create it first"
        )
    tmp = parent / f".{target.name}.tmp-{os.getpid()}{target.suffix}"
    try:
        yield tmp
        os.replace(tmp, target)
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()


def refuse_overwrite(
    outputs: list[str | os.PathLike[str] | None], inputs: list[str | os.PathLike[str]]
) -> None:
    """Refuse, before anything is read, an output path that is also an input."""
    resolved = {Path(p).resolve() for p in inputs}
    for out in outputs:
        if out is not None and Path(out).resolve() in resolved:
            raise InputError(
                f"output {str(out)!r} is also an input; choose another output name"
            )


def save_npz(path: str | os.PathLike[str], **arrays: Any) -> Path:
    """Write arrays to an uncompressed ``.npz`` file atomically."""
    target = Path(path)
    with atomic_path(target) as tmp, open(tmp, "wb") as f:
        np.savez(f, **arrays)
    return target


def save_npy(path: str | os.PathLike[str], array: Any) -> Path:
    """Write one array to a ``.npy`` file atomically."""
    target = Path(path)
    with atomic_path(target) as tmp, open(tmp, "wb") as f:
        np.save(f, np.asarray(array), allow_pickle=False)
    return target


def save_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write bytes atomically."""
    target = Path(path)
    with atomic_path(target) as tmp:
        tmp.write_bytes(data)
    return target


def save_json(path: str | os.PathLike[str], data: Any) -> Path:
    """Write JSON (indented, UTF-8) atomically."""
    target = Path(path)
    with atomic_path(target) as tmp:
        tmp.write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")
    return target
