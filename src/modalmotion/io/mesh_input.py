"""Reading any triangle mesh, checked: STL, OBJ, PLY, OFF, VTK, VTU, VTP, glTF.

:func:`load_mesh` reads a surface mesh through meshio (PLY, legacy VTK,
VTU), numpy (binary and ASCII STL, the corners merged into vertices; ASCII
OFF of every Geomview kind, COFF included; OBJ's vertex and face lines),
VTK's reader (``.vtp``) or pygltflib (``.gltf``, ``.glb``),
and returns a :class:`Mesh` of triangles (quads and polygons are split into
fans; a volume mesh of tetrahedra, pyramids, wedges or hexahedra, as FE
software writes VTU / VTK, gives the outward triangles of its boundary).
Before anything is parsed, the counts a header declares (PLY, OFF, binary
STL) and the file's size are checked against the memory available; after,
the mesh is checked: no vertices or no triangles, a vertex that is not
finite, faces naming missing vertices, and edges shared by more
than two triangles (non-manifold) are refused with one line that names the
problem. Triangles that repeat a vertex, and vertices no triangle uses, are
dropped (counted).
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import struct
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray, IntArray
from modalmotion.core._validate import check_fits_in_memory
from modalmotion.errors import InputError

__all__ = ["MESH_SUFFIXES", "Mesh", "check_mesh", "load_mesh"]

MESH_SUFFIXES = (
    ".stl",
    ".obj",
    ".ply",
    ".off",
    ".vtk",
    ".vtu",
    ".vtp",
    ".gltf",
    ".glb",
)
_MAX_FACES = 2**31 - 1  # int32 indices (GPUs, glTF)
_BYTES_PER_FACE = 3 * 8 + 64  # int64 indices plus parsing overhead
_BYTES_PER_VERTEX = 3 * 8 + 64


@dataclass(frozen=True, eq=False)
class Mesh:
    """A checked triangle mesh.

    Attributes
    ----------
    points : ndarray, shape (N, 3)
        Vertex positions (the file's units; mm for medical meshes).
    faces : ndarray of int64, shape (F, 3)
        Triangles, vertex indices.
    dropped : int
        Triangles dropped for repeating a vertex.
    unreferenced : int
        Vertices dropped because no triangle uses them (the others
        renumbered in order): a stray point would set the mesh's box, and
        the lattice and the push amplitude with it.
    """

    points: FloatArray
    faces: IntArray
    dropped: int = 0
    unreferenced: int = 0


def _declared_counts(path: Path) -> tuple[int, int] | None:
    """Vertices and faces a PLY, OFF or binary STL header declares (else None)."""
    suffix = path.suffix.lower()
    with open(path, "rb") as f:
        head = f.read(65536)
    if suffix == ".ply":
        # meshio reads header lines until end_header: past the end of a
        # truncated header it would read empty lines forever
        if not head.startswith(b"ply") or b"end_header" not in head:
            raise InputError(
                f"mesh {str(path)!r} is not a complete PLY file: it must begin with "
                "'ply' and its header end with 'end_header' (in the first 64 KiB)"
            )
        text = head.split(b"end_header", 1)[0].decode("ascii", "replace")
        v = re.search(r"element\s+vertex\s+(\d+)", text)
        fc = re.search(r"element\s+face\s+(\d+)", text)
        if v or fc:
            return int(v.group(1)) if v else 0, int(fc.group(1)) if fc else 0
    if suffix == ".off":
        lines = [
            ln.strip()
            for ln in head.decode("ascii", "replace").splitlines()
            if ln.strip() and not ln.strip().startswith("#")
        ]
        if lines and lines[0].upper().endswith("OFF"):
            rest = lines[0][3:].split() or (lines[1].split() if len(lines) > 1 else [])
            if len(rest) >= 2 and rest[0].isdigit() and rest[1].isdigit():
                return int(rest[0]), int(rest[1])
    if (
        suffix == ".stl"
        and len(head) >= 84
        and not head[:80].lstrip().startswith(b"solid")
    ):
        (count,) = struct.unpack("<I", head[80:84])
        size = path.stat().st_size
        if 84 + 50 * count != size:
            raise InputError(
                f"mesh {str(path)!r} is a binary STL declaring {count} triangles "
                f"({84 + 50 * count} bytes) in {size} bytes; the file is truncated "
                "or damaged"
            )
        return 3 * count, count
    return None


def _guard(path: Path) -> None:
    """Refuse, before parsing, a mesh too large for this machine's memory."""
    size = path.stat().st_size
    counts = _declared_counts(path)
    if counts is not None:
        n_vertices, n_faces = counts
        if n_faces > _MAX_FACES:
            raise InputError(
                f"mesh {str(path)!r} declares {n_faces:,} faces, more than "
                f"{_MAX_FACES:,} (32-bit indices); decimate it first"
            )
        check_fits_in_memory(
            n_faces * _BYTES_PER_FACE + n_vertices * _BYTES_PER_VERTEX,
            f"mesh {str(path)!r} of {n_vertices:,} vertices and {n_faces:,} faces",
            "decimate the mesh first",
        )
    check_fits_in_memory(
        6 * size, f"mesh file {str(path)!r} of {size:,} bytes", "decimate it first"
    )


_CELL_FACES: dict[str, tuple[tuple[int, ...], ...]] = {
    "tetra": ((0, 1, 2), (0, 1, 3), (1, 2, 3), (0, 2, 3)),
    "pyramid": ((0, 1, 2, 3), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)),
    "wedge": ((0, 1, 2), (3, 4, 5), (0, 1, 4, 3), (1, 2, 5, 4), (2, 0, 3, 5)),
    "hexahedron": (
        (0, 1, 2, 3),
        (4, 5, 6, 7),
        (0, 1, 5, 4),
        (1, 2, 6, 5),
        (2, 3, 7, 6),
        (3, 0, 4, 7),
    ),
}
"""The faces of the linear volume cells (VTK's vertex order, as meshio reads it)."""


def _boundary(points: FloatArray, cells: list[tuple[str, IntArray]]) -> IntArray:
    """The outward triangles of volume cells' boundary (faces of one cell only).

    Each face is oriented away from its cell's centroid (any vertex order
    of convex cells), quads split into two triangles.
    """
    x = np.asarray(points, dtype=np.float64)
    blocks = []  # (kind, cells (C, k), their centroids (C, 3)), checked once
    for kind, data in cells:
        c = np.asarray(data, dtype=np.int64).reshape(len(data), -1)
        if c.size and (c.min() < 0 or c.max() >= len(x)):
            raise InputError(
                f"{kind} cells name vertices {int(c.min())}..{int(c.max())} of "
                f"{len(x)}; the file is damaged"
            )
        blocks.append((kind, c, x[c].mean(axis=1)))
    out: list[IntArray] = []
    for corners in (3, 4):
        faces, centres = [], []
        for kind, c, middle in blocks:
            for local in _CELL_FACES[kind]:
                if len(local) == corners:
                    faces.append(c[:, list(local)])
                    centres.append(middle)
        if not faces:
            continue
        f = np.concatenate(faces)
        centre = np.concatenate(centres)
        _, first, count = np.unique(
            np.sort(f, axis=1), axis=0, return_index=True, return_counts=True
        )
        f, centre = f[first[count == 1]], centre[first[count == 1]]
        p = x[f]  # (M, corners, 3)
        normal = np.cross(p[:, 2] - p[:, 0], p[:, corners - 1] - p[:, 1])
        inward = np.einsum("ij,ij->i", normal, p.mean(axis=1) - centre) < 0
        f[inward] = f[inward, ::-1]
        out += [f[:, [0, k, k + 1]] for k in range(1, corners - 1)]
    return np.concatenate(out) if out else np.zeros((0, 3), dtype=np.int64)


def _triangles(
    blocks: list[tuple[str, Any]], points: Any = None
) -> tuple[IntArray, list[str]]:
    """Triangles of the surface cells, or else of the volume cells' boundary."""
    tri: list[IntArray] = []
    other: list[str] = []
    volume: list[tuple[str, IntArray]] = []
    for kind, data in blocks:
        if kind in _CELL_FACES:
            volume.append((kind, np.asarray(data, dtype=np.int64)))
        elif kind == "triangle":
            tri.append(np.asarray(data, dtype=np.int64).reshape(-1, 3))
        elif kind == "quad":
            q = np.asarray(data, dtype=np.int64).reshape(-1, 4)
            tri += [q[:, [0, 1, 2]], q[:, [0, 2, 3]]]
        elif kind == "polygon" or kind.startswith("polygon"):
            if len(data) == 0:
                continue
            p = np.asarray(data, dtype=np.int64)
            p = p.reshape(len(p), -1)
            tri += [p[:, [0, k, k + 1]] for k in range(1, p.shape[1] - 1)]
        else:
            other.append(kind)
    if not tri and volume and points is not None:  # a volume mesh: its skin
        return _boundary(points, volume), other
    other += [kind for kind, _ in volume]
    faces = np.concatenate(tri) if tri else np.zeros((0, 3), dtype=np.int64)
    return faces, other


def _read_meshio(path: Path) -> tuple[FloatArray, IntArray, list[str]]:
    import meshio

    failure = None
    with (
        contextlib.redirect_stdout(io.StringIO()),
        contextlib.redirect_stderr(io.StringIO()),
    ):  # meshio prints its own messages before it gives up
        try:
            m = meshio.read(path)
        except Exception as exc:  # meshio raises many kinds on damaged files
            failure = str(exc)
        except SystemExit:  # meshio calls sys.exit on a file no reader takes
            failure = "no reader of its format could parse it"
    if failure is not None:
        raise InputError(
            f"cannot read mesh {str(path)!r}: {failure}; it may be truncated or damaged"
        )
    try:
        faces, other = _triangles([(c.type, c.data) for c in m.cells], m.points)
    except (ValueError, TypeError) as exc:  # ragged or non-integer cells
        raise InputError(
            f"cannot read the faces of mesh {str(path)!r} ({exc}); it may be damaged"
        ) from None
    return np.asarray(m.points, dtype=np.float64), faces, other


def _read_obj(path: Path) -> tuple[FloatArray, IntArray, list[str]]:
    """An OBJ file's vertices and faces (fans), its other lines left out.

    A ``v`` line's first three numbers are the position: the format's weight
    ``w`` or a vertex colour (``r g b [a]``, as MeshLab and photogrammetry
    tools write it) may follow. A face index ``-k`` is the ``k``-th vertex
    before its line (the relative form; meshio read it as absolute, and
    refused vertex lines of mixed lengths). Curves, lines and points
    (``curv``, ``l``, ``p``) are not faces.
    """
    name = f"mesh {str(path)!r}"
    points: list[list[float]] = []
    triangles: list[tuple[int, int, int]] = []
    other: list[str] = []
    with open(path, encoding="utf-8", errors="replace") as lines:
        for number, raw in enumerate(lines, start=1):
            words = raw.split("#", 1)[0].split()
            if not words:
                continue
            try:
                if words[0] == "v":
                    points.append([float(w) for w in words[1:4]])
                    if len(points[-1]) < 3:
                        raise ValueError
                elif words[0] == "f":
                    count = len(points)
                    given = [int(w.split("/", 1)[0]) for w in words[1:]]
                    index = [i - 1 if i > 0 else count + i for i in given]
                    triangles.extend(
                        (index[0], index[k], index[k + 1])
                        for k in range(1, len(index) - 1)
                    )
                elif words[0] in ("l", "p", "curv", "curv2", "surf"):
                    other.append(words[0])
            except ValueError:
                raise InputError(
                    f"{name}, line {number}: not a vertex (three numbers) or a face "
                    "(vertex indices); the file is damaged"
                ) from None
    x = np.array(points, dtype=np.float64).reshape(-1, 3)
    return x, np.array(triangles, dtype=np.int64).reshape(-1, 3), other


_OFF_KEYWORD = re.compile(r"(ST)?(C)?(N)?(4)?(n)?OFF(\s+BINARY)?$", re.IGNORECASE)


def _read_off(path: Path) -> tuple[FloatArray, IntArray, list[str]]:
    """An ASCII OFF file of any Geomview kind (OFF, COFF, NOFF, CNOFF, STOFF).

    meshio reads plain OFF only; MeshLab writes COFF (a colour after each
    vertex and face). Each vertex's first three numbers are its position,
    each face line's first number its vertex count; what follows (colours,
    normals, texture coordinates) is left out. Polygons are split into fans.
    """
    name = f"mesh {str(path)!r}"
    with open(path, encoding="utf-8", errors="replace") as handle:
        rows = [
            (number, line.split("#", 1)[0].split())
            for number, line in enumerate(handle, start=1)
        ]
    rows = [(number, words) for number, words in rows if words]
    if not rows:
        raise InputError(f"{name} is empty")
    number, words = rows[0]
    keyword = _OFF_KEYWORD.match(" ".join(words[:2])) or _OFF_KEYWORD.match(words[0])
    if keyword is None:
        raise InputError(f"{name} does not begin with OFF (or COFF, NOFF, STOFF...)")
    if keyword.group(4) or keyword.group(5) or keyword.group(6):
        raise InputError(
            f"{name} is a {' '.join(words[:2])} file (4D, nD or binary vertices), "
            "which is not read; save it as ASCII OFF, PLY or STL"
        )
    rest = words[2 if keyword.group(6) else 1 :]
    at = 1
    if not rest:  # the counts on the next line
        if len(rows) < 2:
            raise InputError(f"{name} ends before its vertex and face counts")
        number, rest = rows[1]
        at = 2
    try:
        n_vertices, n_faces = int(rest[0]), int(rest[1])
    except (ValueError, IndexError):
        raise InputError(
            f"{name}, line {number}: the vertex and face counts are not two integers"
        ) from None
    if n_vertices < 0 or n_faces < 0 or at + n_vertices + n_faces > len(rows):
        raise InputError(
            f"{name} declares {n_vertices} vertices and {n_faces} faces in "
            f"{len(rows) - at} lines; the file is truncated or damaged"
        )
    points = np.empty((n_vertices, 3))
    triangles: list[tuple[int, int, int]] = []
    line = number  # the line an error names (the loops' variable)
    try:
        for k, (line, words) in enumerate(rows[at : at + n_vertices]):  # noqa: B007
            points[k] = [float(w) for w in words[:3]]
        for line, words in rows[at + n_vertices : at + n_vertices + n_faces]:  # noqa: B007
            count = int(words[0])
            index = [int(w) for w in words[1 : 1 + count]]
            if count < 3 or len(index) < count:
                raise ValueError
            triangles.extend(
                (index[0], index[j], index[j + 1]) for j in range(1, count - 1)
            )
    except (ValueError, IndexError):
        raise InputError(
            f"{name}, line {line}: not a vertex (three numbers) or a face (a count "
            "of 3 or more and as many indices); the file is damaged"
        ) from None
    return points, np.array(triangles, dtype=np.int64).reshape(-1, 3), []


def _read_stl(path: Path) -> tuple[FloatArray, IntArray, list[str]]:
    """Binary or ASCII STL, the triangles' repeated corners merged into vertices."""
    data = path.read_bytes()
    binary = len(data) >= 84 and 84 + 50 * struct.unpack("<I", data[80:84])[0] == len(
        data
    )
    if binary:
        rec = np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
        corners = np.frombuffer(data, dtype=rec, offset=84)["v"].reshape(-1, 3)
    else:
        text = data.decode("ascii", "replace")
        if not text.lstrip().startswith("solid"):
            raise InputError(f"cannot read mesh {str(path)!r}: not an STL file")
        num = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
        found = re.findall(rf"vertex\s+({num})\s+({num})\s+({num})", text)
        corners = np.array(found, dtype=np.float64).reshape(-1, 3)
        if len(corners) % 3:
            raise InputError(
                f"cannot read mesh {str(path)!r}: {len(corners)} vertices do not "
                "make whole triangles"
            )
    points, inverse = np.unique(corners.astype(np.float64), axis=0, return_inverse=True)
    return points, inverse.reshape(-1, 3).astype(np.int64), []


def _read_vtp(path: Path) -> tuple[FloatArray, IntArray, list[str]]:
    try:
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
    except ImportError:
        raise InputError(
            f"reading {str(path)!r} (.vtp) needs VTK: pip install vtk, or save the "
            "mesh as .vtk, .ply or .stl"
        ) from None
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    poly = reader.GetOutput()
    if poly is None or poly.GetNumberOfPoints() == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64), []
    tri_filter = vtk.vtkTriangleFilter()
    tri_filter.SetInputData(poly)
    tri_filter.Update()
    out = tri_filter.GetOutput()
    points = vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
    cells = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).astype(np.int64)
    return points, cells.reshape(-1, 3), []


def _read_gltf(path: Path) -> tuple[FloatArray, IntArray, list[str]]:
    try:
        import pygltflib
    except ImportError:
        raise InputError(
            f"reading {str(path)!r} needs pygltflib: pip install pygltflib"
        ) from None
    try:
        gltf = pygltflib.GLTF2().load(str(path))
        blob = gltf.binary_blob() if path.suffix.lower() == ".glb" else None
        points_all, faces_all, offset = [], [], 0
        for mesh in gltf.meshes:
            for prim in mesh.primitives:
                pos = _accessor(gltf, prim.attributes.POSITION, blob, path).reshape(
                    -1, 3
                )
                if prim.indices is None:
                    idx = np.arange(len(pos))
                else:
                    idx = _accessor(gltf, prim.indices, blob, path).ravel()
                if prim.mode not in (None, 4):  # 4: TRIANGLES
                    continue
                points_all.append(pos.astype(np.float64))
                faces_all.append(idx.astype(np.int64).reshape(-1, 3) + offset)
                offset += len(pos)
    except (ValueError, KeyError, IndexError, AttributeError, TypeError) as exc:
        raise InputError(f"cannot read glTF {str(path)!r}: {exc}") from None
    if not points_all:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64), []
    return np.concatenate(points_all), np.concatenate(faces_all), []


def _accessor(gltf: Any, index: int, blob: bytes | None, path: Path) -> np.ndarray:
    acc = gltf.accessors[index]
    view = gltf.bufferViews[acc.bufferView]
    if blob is None:
        uri = gltf.buffers[view.buffer].uri or ""
        if uri.startswith("data:"):
            import base64

            data = base64.b64decode(uri.split(",", 1)[1])
        else:
            data = (path.parent / uri).read_bytes()
    else:
        data = blob
    types = {5126: "<f4", 5125: "<u4", 5123: "<u2", 5121: "u1"}
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[acc.type]
    dtype = np.dtype(types[acc.componentType])
    start = (view.byteOffset or 0) + (acc.byteOffset or 0)
    return np.frombuffer(data, dtype=dtype, count=acc.count * width, offset=start)


MAX_COORDINATE = 1e12
"""Largest vertex coordinate (mm) a mesh may have: 1000 km, far beyond
anatomy or any object a user animates; beyond, a unit error (and products
of coordinates overflow near 1e154)."""


def check_mesh(points: Any, faces: Any, *, name: str = "mesh") -> Mesh:
    """Check a triangle mesh; drop triangles that repeat a vertex, unused vertices.

    Vertices no triangle uses are dropped (:attr:`Mesh.unreferenced`) before
    the vertices are checked, so a stray or placeholder point neither sets
    the mesh's box nor refuses it; errors name vertices by their index in
    the file.

    Raises
    ------
    InputError
        No vertices or no triangles, a used vertex that is not finite or
        beyond :data:`MAX_COORDINATE`, every triangle of zero area, a face
        naming a missing vertex, or an edge shared by more than two
        triangles (non-manifold).
    """
    x = np.asarray(points, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    if x.ndim != 2 or x.shape[1] != 3 or len(x) == 0:
        raise InputError(f"{name} has no vertices (points {x.shape})")
    if f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
        raise InputError(f"{name} has no triangles; give a surface mesh")
    if f.min() < 0 or f.max() >= len(x):
        raise InputError(
            f"{name}: faces name vertices {int(f.min())}..{int(f.max())} of "
            f"{len(x)}; the file is damaged"
        )
    degenerate = (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])
    f = f[~degenerate]
    if len(f) == 0:
        raise InputError(f"{name}: every triangle repeats a vertex; nothing to show")
    used, inverse = np.unique(f.ravel(), return_inverse=True)  # file indices
    f = inverse.reshape(-1, 3)
    unreferenced = len(x) - len(used)
    x = x[used] if unreferenced else x
    bad = ~np.isfinite(x).all(axis=1)
    if bad.any():
        i = int(np.argmax(bad))
        raise InputError(
            f"{name}: vertex {int(used[i])} is not finite ({x[i].tolist()}); "
            f"{int(bad.sum())} such vertices: repair the mesh"
        )
    reach = float(np.abs(x).max())
    if reach > MAX_COORDINATE:
        raise InputError(
            f"{name}: vertex coordinates reach {reach:.3g}; a mesh in mm lies within "
            f"{MAX_COORDINATE:.0e}: scale it"
        )
    twice_area = np.linalg.norm(
        np.cross(x[f[:, 1]] - x[f[:, 0]], x[f[:, 2]] - x[f[:, 0]]), axis=1
    )
    extent = float(np.ptp(x[f], axis=(0, 1)).max())
    if not np.any(twice_area > 1e-12 * extent**2):
        raise InputError(
            f"{name}: all {len(f)} triangles have zero area (their vertices on a "
            "line or a point); give a surface"
        )
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    key = edges[:, 0] * len(x) + edges[:, 1]
    uniq, counts = np.unique(key, return_counts=True)
    over = counts > 2
    if over.any():
        first = int(uniq[np.argmax(over)])
        a, b = (int(used[v]) for v in divmod(first, len(x)))
        raise InputError(
            f"{name} is not manifold: {int(over.sum())} edges are shared by more than "
            f"two triangles (the first: vertices {a}-{b}, {int(counts[over][0])} "
            "triangles); repair it (e.g. MeshLab, pymeshfix)"
        )
    return Mesh(
        points=x,
        faces=np.ascontiguousarray(f, dtype=np.int64),
        dropped=int(degenerate.sum()),
        unreferenced=unreferenced,
    )


def load_mesh(path: str | os.PathLike[str]) -> Mesh:
    """Read and check a triangle mesh file (see the module notes).

    Parameters
    ----------
    path : path
        ``.stl``, ``.obj``, ``.ply``, ``.off``, ``.vtk``, ``.vtu``, ``.vtp``,
        ``.gltf`` or ``.glb``.

    Returns
    -------
    Mesh
    """
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix not in MESH_SUFFIXES:
        raise InputError(
            f"mesh {str(path)!r}: unknown format {suffix or '(no suffix)'}; give one "
            f"of {', '.join(MESH_SUFFIXES)}"
        )
    if not p.is_file():
        raise InputError(f"mesh {str(path)!r} is not a file")
    _guard(p)
    if suffix == ".vtp":
        x, f, other = _read_vtp(p)
    elif suffix in (".gltf", ".glb"):
        x, f, other = _read_gltf(p)
    elif suffix == ".stl":
        x, f, other = _read_stl(p)
    elif suffix == ".off":
        x, f, other = _read_off(p)
    elif suffix == ".obj":
        x, f, other = _read_obj(p)
    else:
        x, f, other = _read_meshio(p)
    if len(f) == 0 and other:
        raise InputError(
            f"mesh {str(path)!r} has no surface faces (its cells: "
            f"{', '.join(sorted(set(other)))}); give a triangle surface"
        )
    return check_mesh(x, f, name=f"mesh {str(path)!r}")
