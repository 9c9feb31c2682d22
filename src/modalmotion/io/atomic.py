"""Atomic output files: write to a temporary sibling, then rename.

A reader never sees a half-written file, and an interrupted write leaves the
previous file (if any) untouched. An output that is a symbolic link is written
through it (the file it points to is replaced, the link stays); an output
that exists and is not a regular file (a FIFO, a device such as
``/dev/null``, a socket) is refused, never replaced. Within
:func:`guarding_inputs` (every command of the CLI), every write refuses a
file that :func:`refuse_overwrite` was given as an input, whatever name or
link leads to it: the files a command names only once it has run (one per
frame) are checked too.
"""

from __future__ import annotations

import contextlib
import contextvars
import glob
import json
import os
import shutil
import stat
import uuid
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion.core._validate import format_bytes
from modalmotion.errors import InputError

__all__ = [
    "atomic_folder",
    "atomic_path",
    "check_fits_on_disk",
    "check_output_files",
    "check_output_folder",
    "guarding_inputs",
    "output_folder",
    "refuse_inside",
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
    target, tmp = _writable(Path(path))
    try:
        yield tmp
        os.replace(tmp, target)
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()


def check_output_files(*paths: str | os.PathLike[str] | None) -> None:
    """Refuse, before any work, an output file that could not be written.

    The checks of :func:`atomic_path` (a folder, a special file, a missing
    or read-only folder) for each path (``None``, an output not asked for,
    is skipped), its temporary file created and removed at once, so that a
    long run does not end in an error when its result is saved.

    Raises
    ------
    InputError
        As :func:`atomic_path` would.
    """
    for path in paths:
        if path is not None:
            _, tmp = _writable(Path(path))
            tmp.unlink()


_Inputs = tuple[frozenset[Path], frozenset[tuple[int, int]]]
_INPUTS: contextvars.ContextVar[_Inputs | None] = contextvars.ContextVar(
    "modalmotion_inputs", default=None
)
"""The guarded inputs' resolved paths and (device, inode) pairs, or None."""


@contextlib.contextmanager
def guarding_inputs() -> Iterator[None]:
    """Within: no write replaces a file given to :func:`refuse_overwrite` as an input.

    :func:`refuse_overwrite` checks the outputs a command knows before it
    runs; the inputs it is given are kept here, and every later write
    (:func:`atomic_path`) refuses a target that is one of them, through
    symbolic and hard links, so that a file named only once the work is done
    (``surface_0001.vtp`` in a user's folder, a link to the image) never
    replaces one. The files a glob pattern matches count as inputs (a
    folder is itself: a command may write beside what it read there).
    Nothing is kept outside.
    """
    token = _INPUTS.set((frozenset(), frozenset()))
    try:
        yield
    finally:
        _INPUTS.reset(token)


def _input_files(given: Path) -> list[Path]:
    """``given``, or the files a glob pattern matches (a folder stays itself)."""
    text = str(given)
    if any(c in text for c in "*?[") and not given.exists():
        return [Path(p) for p in glob.glob(text)]
    return [given]


def _guarded(target: Path) -> bool:
    """Whether ``target`` is one of the inputs of :func:`guarding_inputs`."""
    kept = _INPUTS.get()
    if kept is None or not target.exists():
        return False
    return target.resolve() in kept[0] or _identity(target) in kept[1]


def _writable(given: Path) -> tuple[Path, Path]:
    """``(target, tmp)`` of :func:`atomic_path`, the empty ``tmp`` created."""
    target = _place(given)
    parent = target.parent
    tmp = parent / f".{target.name}.tmp-{os.getpid()}{target.suffix}"
    try:  # the folder may refuse files (read-only, a special file system)
        os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o666))
    except OSError as exc:
        raise InputError(
            f"cannot write {str(given)!r} ({exc.strerror}); give a file in a "
            "folder you may write in"
        ) from exc
    return target, tmp


def _place(given: Path) -> Path:
    """The file an output ``given`` replaces (through a link), its refusals checked.

    Not an input of :func:`guarding_inputs`, a folder or a special file,
    and inside an existing folder.
    """
    target = Path(os.path.realpath(given)) if given.is_symlink() else given
    if _guarded(target):
        raise InputError(
            f"output {str(given)!r} is also an input"
            + (f" (a link to {str(target)!r})" if target != given else "")
            + "; choose another output name or folder"
        )
    if target.is_dir():
        raise InputError(f"output {str(given)!r} is a folder; give a file name")
    if target.exists() and not target.is_file():
        raise InputError(
            f"output {str(given)!r} is not a regular file ({_kind(target)}); it is "
            "never replaced: give a file name"
        )
    parent = target.parent
    if not parent.exists():
        raise InputError(
            f"output folder {str(parent)!r} does not exist; create it first"
        )
    if not parent.is_dir():
        raise InputError(
            f"output {str(given)!r} is inside {str(parent)!r}, which is not a "
            "folder; give a file in a folder"
        )
    return target


@contextlib.contextmanager
def atomic_folder(
    path: str | os.PathLike[str], *, replace: bool = False, staging: Path | None = None
) -> Iterator[Path]:
    """Yield a temporary folder; rename it to ``path`` when the body succeeds.

    A folder of results appears whole or not at all: the body writes into
    ``.{name}.partial-{random}`` beside ``path`` (or inside ``staging``, a
    folder on the same file system), removed if the body raises.

    Parameters
    ----------
    path : path
        The folder to create. It must not exist unless ``replace``.
    replace : bool, default False
        Swap out an existing folder (``path`` is renamed aside, the new one
        renamed in, then the old one removed): readers see the old or the new
        folder, never a mixture.
    staging : path, optional
        Where the temporary folder lives (default: beside ``path``).

    Raises
    ------
    InputError
        ``path`` exists and is not a folder, or exists and ``replace`` is
        false, or its parent does not exist.
    FileExistsError
        Another writer created ``path`` while the body ran (``replace``
        false): the other folder is kept, ours removed.
    """
    target = Path(path)
    if target.is_symlink() or (target.exists() and not target.is_dir()):
        raise InputError(
            f"output folder {str(target)!r} exists and is not a folder; it is never "
            "replaced: give another name"
        )
    if target.exists() and not replace:
        raise InputError(
            f"output folder {str(target)!r} exists; remove it or give another name"
        )
    if not target.parent.is_dir():
        raise InputError(
            f"output folder {str(target.parent)!r} does not exist; create it first"
        )
    where = staging if staging is not None else target.parent
    tmp = where / f".{target.name}.partial-{uuid.uuid4().hex[:12]}"
    try:  # the folder may refuse files (read-only, a special file system)
        where.mkdir(parents=True, exist_ok=True)
        tmp.mkdir()
    except OSError as exc:
        raise _cannot_create(target, exc) from exc
    try:
        yield tmp
        if replace and target.is_dir():
            old = where / f".{target.name}.old-{uuid.uuid4().hex[:12]}"
            os.rename(target, old)
            os.rename(tmp, target)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.rename(tmp, target)  # fails if another writer finished first
    except OSError as exc:
        if target.is_dir() and not replace:
            raise FileExistsError(str(target)) from exc
        raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


@contextlib.contextmanager
def output_folder(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Where a command writes its files: a new folder appears only when complete.

    A folder that does not exist yet is built with :func:`atomic_folder`
    (nothing there until the body succeeds). Into one that exists (the
    user's) the body writes in a hidden folder inside it; when it succeeds,
    every file's place is checked (not a folder, a special file or an input
    of :func:`guarding_inputs`, through links) before any is moved in, so
    that a refusal leaves the folder as it was. A file whose place is a
    link replaces the file the link points to, as :func:`atomic_path` does.
    """
    target = Path(path)
    check_output_folder(target)
    if target.exists():
        stage = target / f".modalmotion-partial-{uuid.uuid4().hex[:12]}"
        try:
            stage.mkdir()
            yield stage
            _move_in(stage, target)
        finally:
            shutil.rmtree(stage, ignore_errors=True)
        return
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:  # checked above; changed since
        raise _cannot_create(target, exc) from exc
    with atomic_folder(target) as tmp:
        yield tmp


def _move_in(stage: Path, target: Path) -> None:
    """Move the files written in ``stage`` to their places in ``target``.

    Every place is checked first (:func:`_place`'s refusals; the folder
    takes files, the stage was written in it), then the files are renamed
    in (a rename within one file system: each appears whole).
    """
    moves = []
    for f in sorted(stage.rglob("*")):
        if f.is_file() and not f.is_symlink():
            place = target / f.relative_to(stage)
            # a new subfolder holds nothing to check
            moves.append((f, _place(place) if place.parent.exists() else place))
    for f, dest in moves:
        dest.parent.mkdir(parents=True, exist_ok=True)
        os.replace(f, dest)


def _cannot_create(target: Path, exc: OSError) -> InputError:
    """The one-line error of a folder the file system refused to create."""
    return InputError(
        f"cannot create the output folder {str(target)!r} ({exc.strerror}); "
        "give a folder you may write in"
    )


def _nearest_existing(path: Path) -> Path:
    """``path`` or the nearest of its parents that exists (or is a link)."""
    here = path
    while not here.exists() and not here.is_symlink() and here != here.parent:
        here = here.parent
    return here


def check_output_folder(path: str | os.PathLike[str]) -> None:
    """Refuse, before any work, an output folder that could not be written.

    ``path`` must be a folder or not exist yet, and the nearest existing
    folder at or above it must take new entries (tried: a hidden empty
    folder made there and removed at once), so that a long run does not end
    in an error when its results are saved.

    Raises
    ------
    InputError
        ``path`` is a file or a link to one, lies below a file, or cannot be
        written (read-only, a special file system such as ``/proc``).
    """
    target = Path(path)
    if (target.exists() or target.is_symlink()) and not target.is_dir():
        raise InputError(f"output {str(target)!r} is not a folder; give a folder")
    here = _nearest_existing(target)
    if not here.is_dir():
        raise InputError(
            f"output {str(target)!r} is inside {str(here)!r}, which is not a "
            "folder; give a folder"
        )
    probe = here / f".modalmotion-probe-{uuid.uuid4().hex[:12]}"
    try:
        probe.mkdir()
        probe.rmdir()
    except OSError as exc:
        raise InputError(
            f"cannot write into {str(here)!r} ({exc.strerror}); give an output "
            "folder you may write in"
        ) from exc


def check_fits_on_disk(
    nbytes: int, path: str | os.PathLike[str], what: str, hint: str
) -> None:
    """Refuse, before any work, output that would not fit on its file system.

    ``nbytes`` (an upper bound of what will be written) against the free
    space of the nearest existing folder at or above ``path``.

    Raises
    ------
    InputError
        Naming ``what``, its size, the free space and ``hint``.
    """
    here = _nearest_existing(Path(path))
    try:
        free = shutil.disk_usage(here if here.is_dir() else here.parent).free
    except OSError:  # no usage to read (a special file system): nothing to check
        return
    if nbytes > free:
        raise InputError(
            f"{what} would need {format_bytes(nbytes)} of disk, more than the "
            f"{format_bytes(free)} free in {str(here)!r}; {hint}"
        )


def refuse_inside(
    folders: Sequence[str | os.PathLike[str]], inputs: Sequence[str | os.PathLike[str]]
) -> None:
    """Refuse an input that lies inside an output folder (which may be replaced).

    Compared on resolved paths (through symbolic links).
    """
    for folder in folders:
        f = Path(folder).resolve()
        for given in inputs:
            p = Path(given).resolve()
            if p == f or f in p.parents:
                raise InputError(
                    f"input {str(given)!r} lies inside the output folder "
                    f"{str(folder)!r}, which is written anew; move it or choose "
                    "another output folder"
                )


def _kind(path: Path) -> str:
    """What a non-regular file is, in words."""
    mode = path.stat().st_mode
    for test, word in (
        (stat.S_ISFIFO, "a FIFO"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    ):
        if test(mode):
            return word
    return "not a regular file"


def _identity(path: Path) -> tuple[int, int] | None:
    """``(device, inode)`` of an existing file (through links), else None."""
    try:
        st = path.stat()
    except OSError:
        return None
    return (st.st_dev, st.st_ino)


def refuse_overwrite(
    outputs: list[str | os.PathLike[str] | None], inputs: list[str | os.PathLike[str]]
) -> None:
    """Refuse, before anything is read, an output that is also an input.

    Compared through symbolic links (resolved paths) and hard links (the same
    device and inode); an output that exists and is not a regular file is
    refused too (see :func:`atomic_path`).
    """
    files = [f for p in inputs for f in _input_files(Path(p))]
    resolved = {f.resolve() for f in files}
    identities = {i for i in (_identity(f) for f in files) if i is not None}
    kept = _INPUTS.get()
    if kept is not None:  # for the writes named later (guarding_inputs)
        _INPUTS.set((kept[0] | resolved, kept[1] | identities))
    for out in outputs:
        if out is None:
            continue
        o = Path(out)
        same = o.resolve() in resolved or (_identity(o) in identities)
        if same:
            raise InputError(
                f"output {str(out)!r} is also an input; choose another output name"
            )
        if o.exists() and not o.is_file() and not o.is_dir():
            raise InputError(
                f"output {str(out)!r} is not a regular file ({_kind(o)}); it is never "
                "replaced: give a file name"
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
