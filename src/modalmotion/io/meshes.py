"""Triangle-mesh files: VTK XML PolyData (``.vtp``) + ``.pvd`` series, OBJ, PLY.

ParaView and 3D Slicer open ``.vtp``; a ``.pvd`` collection of ``.vtp``
files (one per time step) opens in ParaView as a time series. The VTK XML
files are written with a raw little-endian appended block (``header_type``
UInt64, Float64 points, Int64 connectivity), the layout of VTK's own
``vtkXMLPolyDataWriter`` in "appended raw" mode (VTK file-format
specification, "XML File Formats"); the tests read them back with VTK's
``vtkXMLPolyDataReader``. VTK itself (about 140 MB) is not needed to write
them. Every file is written atomically.

Points are ``(N, 3)`` float64 world mm, faces ``(F, 3)`` node indices, point
data ``(N,)`` or ``(N, k)`` arrays named by their keys.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any
from xml.sax.saxutils import quoteattr

import numpy as np

from modalmotion.errors import InputError
from modalmotion.io.atomic import atomic_path

__all__ = [
    "save_mesh_series",
    "save_obj",
    "save_ply",
    "save_pvd",
    "save_vtp",
    "save_vtp_series",
]

_VTK_TYPES = {
    np.dtype("<f8"): "Float64",
    np.dtype("<f4"): "Float32",
    np.dtype("<i8"): "Int64",
    np.dtype("<i4"): "Int32",
    np.dtype("uint8"): "UInt8",
}


def _mesh(
    points: Any, faces: Any, sizes: tuple[int, ...] = (3,)
) -> tuple[np.ndarray, np.ndarray]:
    x = np.asarray(points, dtype="<f8")
    if x.ndim != 2 or x.shape[1] != 3 or not np.all(np.isfinite(x)):
        raise InputError(f"points of shape {x.shape} must be finite (N, 3)")
    f = np.asarray(faces)
    if f.ndim != 2 or f.shape[1] not in sizes or f.dtype.kind not in "iu":
        what = " or ".join(f"(F, {k})" for k in sizes)
        raise InputError(f"faces of shape {f.shape} must be integer {what}")
    if f.size and (f.min() < 0 or f.max() >= len(x)):
        raise InputError(
            f"faces index nodes {int(f.min())}..{int(f.max())}, outside 0..{len(x) - 1}"
        )
    return x, f.astype("<i8")


def _point_data(data: Mapping[str, Any] | None, n: int) -> dict[str, np.ndarray]:
    out: dict[str, np.ndarray] = {}
    for name, values in (data or {}).items():
        arr = np.asarray(values)
        arr = arr.astype("<f8") if arr.dtype.kind == "f" else arr.astype("<i8")
        if arr.shape[0] != n or arr.ndim not in (1, 2):
            raise InputError(
                f"point data {name!r} of shape {arr.shape} must be ({n},) or ({n}, k)"
            )
        out[name] = arr
    return out


def save_vtp(
    path: str | os.PathLike[str],
    points: Any,
    faces: Any,
    *,
    point_data: Mapping[str, Any] | None = None,
) -> Path:
    """Write a triangle mesh as VTK XML PolyData (``.vtp``), atomically.

    Parameters
    ----------
    path : path
        Output file.
    points : array_like, shape (N, 3)
        Node positions (mm).
    faces : array_like of int, shape (F, 3) or (F, 2)
        Triangles, or line segments (a contour).
    point_data : mapping of str to array_like (N,) or (N, k), optional
        Named arrays on the nodes (for instance ``displacement (N, 3)`` and
        ``displacement_magnitude (N,)``); the first scalar and the first
        3-vector become the active ones.
    """
    x, f = _mesh(points, faces, (3, 2))
    per_cell = f.shape[1]
    cell = "Polys" if per_cell == 3 else "Lines"
    data = _point_data(point_data, len(x))
    blocks: list[bytes] = []
    offset = 0

    def array(arr: np.ndarray, name: str | None, components: int) -> str:
        nonlocal offset
        raw = np.ascontiguousarray(arr).tobytes()
        blocks.append(np.uint64(len(raw)).astype("<u8").tobytes() + raw)
        attrs = f'type="{_VTK_TYPES[arr.dtype]}"'
        if name is not None:
            attrs += f" Name={quoteattr(name)}"
        attrs += (
            f' NumberOfComponents="{components}" format="appended" offset="{offset}"'
        )
        offset += len(blocks[-1])
        return f"        <DataArray {attrs}/>\n"

    scalars = next((k for k, v in data.items() if v.ndim == 1), None)
    vectors = next(
        (k for k, v in data.items() if v.ndim == 2 and v.shape[1] == 3), None
    )
    active = "".join(
        f" {kind}={quoteattr(name)}"
        for kind, name in (("Scalars", scalars), ("Vectors", vectors))
        if name is not None
    )
    xml = [
        '<?xml version="1.0"?>\n',
        '<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
        'header_type="UInt64">\n',
        "  <PolyData>\n",
        f'    <Piece NumberOfPoints="{len(x)}" NumberOfVerts="0" '
        f'NumberOfLines="{len(f) if per_cell == 2 else 0}" NumberOfStrips="0" '
        f'NumberOfPolys="{len(f) if per_cell == 3 else 0}">\n',
        f"      <PointData{active}>\n",
        *(array(v, k, 1 if v.ndim == 1 else v.shape[1]) for k, v in data.items()),
        "      </PointData>\n      <Points>\n",
        array(x, "Points", 3),
        f"      </Points>\n      <{cell}>\n",
        array(f.reshape(-1), "connectivity", 1),
        array(
            np.arange(per_cell, per_cell * len(f) + 1, per_cell, dtype="<i8"),
            "offsets",
            1,
        ),
        f"      </{cell}>\n    </Piece>\n  </PolyData>\n",
        '  <AppendedData encoding="raw">\n   _',
    ]
    target = Path(path)
    with atomic_path(target) as tmp, open(tmp, "wb") as out:
        out.write("".join(xml).encode("utf-8"))
        for block in blocks:
            out.write(block)
        out.write(b"\n  </AppendedData>\n</VTKFile>\n")
    return target


def save_pvd(
    path: str | os.PathLike[str], files: Sequence[str | os.PathLike[str]], times: Any
) -> Path:
    """Write a ParaView ``.pvd`` collection: one dataset per time step.

    ``files`` are written relative to the ``.pvd``'s folder when inside it.
    """
    target = Path(path)
    t = np.asarray(times, dtype=np.float64)
    if t.shape != (len(files),) or not np.all(np.isfinite(t)):
        raise InputError(f"times of shape {t.shape} must be ({len(files)},) and finite")
    lines = [
        '<?xml version="1.0"?>\n',
        '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">\n',
        "  <Collection>\n",
    ]
    for time, file in zip(t, files, strict=True):
        name = Path(file)
        try:
            name = name.resolve().relative_to(target.parent.resolve())
        except ValueError:
            pass
        lines.append(
            f'    <DataSet timestep="{float(time)!r}" group="" part="0" '
            f"file={quoteattr(name.as_posix())}/>\n"
        )
    lines.append("  </Collection>\n</VTKFile>\n")
    with atomic_path(target) as tmp:
        tmp.write_text("".join(lines), encoding="utf-8")
    return target


def save_vtp_series(
    folder: str | os.PathLike[str],
    stem: str,
    points: Any,
    faces: Any,
    times: Any,
    *,
    point_data: Mapping[str, Any] | None = None,
) -> Path:
    """Write ``stem_0000.vtp ...`` (one per frame) and ``stem.pvd`` in ``folder``.

    Parameters
    ----------
    folder : path
        An existing folder.
    stem : str
        File name stem.
    points : array_like, shape (T, N, 3)
        Node positions per frame (mm).
    faces : array_like of int, shape (F, 3)
    times : array_like, shape (T,)
        Seconds.
    point_data : mapping of str to array_like (T, N) or (T, N, k), optional
        Per-frame arrays on the nodes.

    Returns
    -------
    Path
        The ``.pvd`` file.
    """
    x = np.asarray(points, dtype=np.float64)
    if x.ndim != 3 or x.shape[2] != 3:
        raise InputError(f"points of shape {x.shape} must be (T, N, 3)")
    data = {k: np.asarray(v) for k, v in (point_data or {}).items()}
    for k, v in data.items():
        if v.shape[:2] != x.shape[:2]:
            raise InputError(
                f"point data {k!r} of shape {v.shape} must start with {x.shape[:2]}"
            )
    root = Path(folder)
    files = []
    for t in range(len(x)):
        name = root / f"{stem}_{t:04d}.vtp"
        save_vtp(name, x[t], faces, point_data={k: v[t] for k, v in data.items()})
        files.append(name)
    return save_pvd(root / f"{stem}.pvd", files, times)


def save_obj(path: str | os.PathLike[str], points: Any, faces: Any) -> Path:
    """Write a Wavefront OBJ triangle mesh (1-based indices), atomically."""
    x, f = _mesh(points, faces)
    target = Path(path)
    with atomic_path(target) as tmp, open(tmp, "w", encoding="ascii") as out:
        out.write("# modalmotion mesh (mm)\n")
        np.savetxt(out, x, fmt="v %.9g %.9g %.9g")
        np.savetxt(out, f + 1, fmt="f %d %d %d")
    return target


def save_ply(path: str | os.PathLike[str], points: Any, faces: Any) -> Path:
    """Write a binary little-endian PLY triangle mesh, atomically."""
    x, f = _mesh(points, faces)
    header = (
        "ply\nformat binary_little_endian 1.0\ncomment modalmotion mesh (mm)\n"
        f"element vertex {len(x)}\nproperty double x\nproperty double y\n"
        f"property double z\nelement face {len(f)}\n"
        "property list uchar int vertex_indices\nend_header\n"
    )
    rows = np.empty(len(f), dtype=[("n", "u1"), ("v", "<i4", (3,))])
    rows["n"] = 3
    rows["v"] = f
    target = Path(path)
    with atomic_path(target) as tmp, open(tmp, "wb") as out:
        out.write(header.encode("ascii"))
        out.write(x.astype("<f8").tobytes())
        out.write(rows.tobytes())
    return target


def save_mesh_series(
    folder: str | os.PathLike[str], stem: str, points: Any, faces: Any, *, fmt: str
) -> list[Path]:
    """Write ``stem_0000.obj`` (or ``.ply``), one per frame of ``points (T, N, 3)``."""
    writer = {"obj": save_obj, "ply": save_ply}.get(fmt)
    if writer is None:
        raise InputError(f"format {fmt!r} must be obj or ply")
    x = np.asarray(points, dtype=np.float64)
    if x.ndim != 3:
        raise InputError(f"points of shape {x.shape} must be (T, N, 3)")
    root = Path(folder)
    return [writer(root / f"{stem}_{t:04d}.{fmt}", x[t], faces) for t in range(len(x))]
