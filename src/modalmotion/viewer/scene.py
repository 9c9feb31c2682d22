r"""The viewer's scene file (``.mmscene``): a JSON header plus little-endian buffers.

Layout (version 1)::

    bytes 0..7    magic b"MMSCENE\0"
    bytes 8..11   uint32 LE: length H of the JSON header (padded with spaces to 4)
    bytes 12..    the header (UTF-8 JSON), then the body: buffers, each 4-byte aligned

The header::

    {"format": "modalmotion-scene", "version": 1, "units": "mm", "title": str,
     "lattice": {"shape": [n0, n1], "closed": [bool, bool], "stiffness": [k0, k1],
                 "mass": m},
     "nodes": N, "modes": p, "frames": T, "damping_ratio": zeta,
     "frequency_scale": s (the in-page oscillators' omega = s sqrt(omega2)),
     "dominant": [mode numbers for the sliders], "eye": [x, y, z] (camera
     direction from the centre), "color_scale": mm at the top of the colour ramp,
     "buffers": {name: {"offset": bytes from the body start, "length": bytes,
                        "dtype": "float32" | "uint32" | "int32", "shape": [...]}}}

Buffers: ``reference (N, 3)`` float32 mm (``X_0``, C node order of the
lattice), ``faces (F, 3)`` uint32, ``mode_index (p, d)`` int32 (the per-axis
mode indices ``k`` of :mod:`modalmotion.core.modes`), ``omega2 (p,)`` float32
(unit lattice), ``times (T,)`` float32 s, ``amplitudes (T, p, 3)`` float32
(``U_t = Phi q_t``, mass-orthonormal modes), and ``check (N, 3)`` float32: the
displacement ``Phi q`` of the last frame computed in Python, against which a
reader verifies its own evaluation of the mode shapes.

An embedded scene (``"kind": "embedded"``: a mesh in the box of a volume
lattice) has ``"embedded": {"shape": [n0, n1, n2], "closed", "stiffness",
"mass", "origin": [mm], "size": [mm]}`` instead of ``"lattice"`` and a
``mode_index (p, 3)``; the viewer evaluates mode ``m`` at each vertex's box
coordinates ``s_a = n_a (x_a - o_a) / L_a`` with the closed form below and
``i_a = s_a - 1/2`` (:mod:`modalmotion.core.embedded`).

The viewer never stores the ``N x p`` basis: mode ``m`` at node
``(i_0, i_1)`` is ``prod_a s_a cos(pi / (2 n_a) * ((A_a i_a + B_a) mod 4 n_a))``
with, for an open axis, ``A = 2k``, ``B = k``, ``s = sqrt((1 if k == 0 else 2) / n)``,
and for a closed axis ``j = (k + 1) // 2``, ``A = 4j``, ``B = -n`` for the
sine members (even ``k > 0`` except the Nyquist mode) and 0 otherwise,
``s = sqrt((1 if j == 0 or 2 j == n else 2) / n)``: the integer-phase form of
:func:`modalmotion.core.modes.axis_vectors`.
"""

from __future__ import annotations

import json
import math
import os
import struct
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core import EmbeddedModes, Lattice, LatticeModes, ModeSet
from modalmotion.core.modes import axis_omega2
from modalmotion.errors import InputError
from modalmotion.io.atomic import save_bytes

__all__ = [
    "MAGIC",
    "MAX_EMBEDDED_MODES",
    "Scene",
    "encode_scene",
    "read_scene",
    "scene_from_nodes",
    "write_scene",
]

MAGIC = b"MMSCENE\x00"
#: Embedded modes the viewer's shader takes (two uniform vec4 a mode; WebGL 2
#: guarantees 224 fragment uniform vectors).
MAX_EMBEDDED_MODES = 100
VERSION = 1
_DTYPES = {"float32": "<f4", "uint32": "<u4", "int32": "<i4"}


@dataclass(frozen=True, eq=False)
class Scene:
    """A lattice mesh, its lowest modes and recorded modal amplitudes.

    Attributes
    ----------
    lattice : Lattice
    reference : ndarray, shape (N, 3)
        ``X_0`` (mm).
    faces : ndarray of int, shape (F, 3)
    mode_index : ndarray of int, shape (p, d)
        Per-axis mode indices of the ``p`` modes.
    omega2 : ndarray, shape (p,)
    times : ndarray, shape (T,)
    amplitudes : ndarray, shape (T, p, 3)
    title : str
    damping_ratio : float
        Damping of the in-page oscillators (pushes, free vibration).
    frequency_scale : float
        Their angular frequencies ``frequency_scale * sqrt(omega2)`` (rad/s),
        as :func:`modalmotion.animate.ring_down` (default 1: the lattice's
        own; the viewer takes it from the header, one source of defaults).
    dominant : list of int
        Modes offered as sliders (largest amplitude range first).
    eye : (float, float, float)
        Direction from the mesh's centre to the camera.
    color_scale : float
        Displacement (mm) at the top of the colour ramp (0: the viewer picks).
    """

    lattice: Lattice | None
    reference: FloatArray
    faces: Any
    mode_index: Any
    omega2: FloatArray
    times: FloatArray
    amplitudes: FloatArray
    title: str = ""
    damping_ratio: float = 0.05
    frequency_scale: float = 1.0
    dominant: tuple[int, ...] = ()
    eye: tuple[float, float, float] = (0.4, -1.0, 0.5)
    color_scale: float = 0.0
    shapes: FloatArray | None = None
    embedded: EmbeddedModes | None = None

    @classmethod
    def from_embedded(
        cls,
        modes: EmbeddedModes,
        reference: Any,
        faces: Any,
        times: Any,
        amplitudes: Any,
        *,
        omega2: Any = None,
        title: str = "",
        damping_ratio: float = 0.05,
        n_sliders: int = 8,
        eye: tuple[float, float, float] = (0.4, -1.0, 0.5),
    ) -> Scene:
        """A scene of any mesh deformed by embedded modes, evaluated by the viewer.

        Nothing of size ``N x p`` goes in the file: the viewer evaluates the
        modes at each vertex from the lattice's wave numbers and its box.
        ``omega2`` (default the lattice's) sets the in-page oscillators.
        """
        x0 = np.asarray(reference, dtype=np.float64)
        q = np.asarray(amplitudes, dtype=np.float64)
        t = np.asarray(times, dtype=np.float64)
        p = modes.n_modes
        if p > MAX_EMBEDDED_MODES:
            raise InputError(
                f"{p} embedded modes: the viewer evaluates at most "
                f"{MAX_EMBEDDED_MODES} (its uniform arrays); keep the lowest ones"
            )
        if x0.ndim != 2 or x0.shape[1] != 3:
            raise InputError(f"reference of shape {x0.shape} must be (N, 3)")
        _check_amplitudes(q, t, p)
        w2 = np.asarray(modes.omega2 if omega2 is None else omega2, dtype=np.float64)
        if w2.shape != (p,):
            raise InputError(f"omega2 of shape {w2.shape} must be ({p},)")
        return cls(
            lattice=None,
            reference=x0,
            faces=np.asarray(faces),
            mode_index=np.asarray(modes.wavenumbers),
            omega2=w2,
            times=t,
            amplitudes=q,
            title=title,
            damping_ratio=float(damping_ratio),
            dominant=_dominant(q, n_sliders),
            eye=(float(eye[0]), float(eye[1]), float(eye[2])),
            color_scale=_peak(lambda qt: modes.reconstruct(x0, qt), q),
            embedded=modes,
        )

    @classmethod
    def from_shapes(
        cls,
        shapes: Any,
        omega2: Any,
        reference: Any,
        faces: Any,
        times: Any,
        amplitudes: Any,
        *,
        title: str = "",
        damping_ratio: float = 0.05,
        n_sliders: int = 8,
        eye: tuple[float, float, float] = (0.4, -1.0, 0.5),
    ) -> Scene:
        """A scene of any triangle mesh with uploaded mode shapes ``(N, p)``.

        For meshes that are not lattices (for instance the modes of a mesh's
        spring graph from :func:`modalmotion.core.numeric_modes`): the viewer
        then reads the ``N x p`` shapes instead of evaluating them.
        """
        phi = np.asarray(shapes, dtype=np.float64)
        x0 = np.asarray(reference, dtype=np.float64)
        q = np.asarray(amplitudes, dtype=np.float64)
        t = np.asarray(times, dtype=np.float64)
        w2 = np.asarray(omega2, dtype=np.float64)
        n, p = phi.shape if phi.ndim == 2 else (0, 0)
        if phi.ndim != 2 or x0.shape != (n, 3) or w2.shape != (p,):
            raise InputError(
                f"shapes {phi.shape}, reference {x0.shape} and omega2 {w2.shape} "
                "must be (N, p), (N, 3) and (p,)"
            )
        _check_amplitudes(q, t, p)
        dominant = _dominant(q, n_sliders)
        peak = _peak(lambda qt: phi @ qt, q)
        return cls(
            lattice=None,
            reference=x0,
            faces=np.asarray(faces),
            mode_index=None,
            omega2=w2,
            times=t,
            amplitudes=q,
            title=title,
            damping_ratio=float(damping_ratio),
            dominant=dominant,
            eye=(float(eye[0]), float(eye[1]), float(eye[2])),
            color_scale=peak,
            shapes=phi,
        )

    @property
    def n_nodes(self) -> int:
        """``N``."""
        return int(self.reference.shape[0])

    @classmethod
    def from_modes(
        cls,
        modes: ModeSet,
        reference: Any,
        faces: Any,
        times: Any,
        amplitudes: Any,
        *,
        title: str = "",
        damping_ratio: float = 0.05,
        n_sliders: int = 8,
        eye: tuple[float, float, float] = (0.4, -1.0, 0.5),
    ) -> Scene:
        """A scene from analytic modes and amplitudes ``(T, p, 3)``."""
        if modes.lattice is None or modes.wavenumbers is None:
            raise InputError("a scene needs analytic lattice modes (ModeSet.lattice)")
        lat = modes.lattice
        if lat.ndim != 2:
            raise InputError(
                f"the viewer shows 2D lattices (surfaces); this is {lat.ndim}D"
            )
        q = np.asarray(amplitudes, dtype=np.float64)
        t = np.asarray(times, dtype=np.float64)
        p = modes.n_modes
        _check_amplitudes(q, t, p)
        dominant = _dominant(q, n_sliders)
        peak = _peak(modes.reconstruct, q)
        return cls(
            lattice=lat,
            reference=np.asarray(reference, dtype=np.float64),
            faces=np.asarray(faces),
            mode_index=np.asarray(modes.wavenumbers),
            omega2=np.asarray(modes.omega2, dtype=np.float64),
            times=t,
            amplitudes=q,
            title=title,
            damping_ratio=float(damping_ratio),
            dominant=dominant,
            eye=(float(eye[0]), float(eye[1]), float(eye[2])),
            color_scale=peak,
        )

    def axis_factors(self) -> tuple[FloatArray, FloatArray]:
        """Per-axis factors X ``(n0, p)``, Y ``(n1, p)``: ``phi_m = X[i, m] Y[j, m]``.

        From the closed form of the module notes (the mass scaling is in ``X``).
        """
        if self.lattice is None:
            raise InputError("a mesh scene has uploaded shapes, not lattice factors")
        out = []
        for axis in (0, 1):
            n = self.lattice.shape[axis]
            a, b, s = axis_terms(n, self.mode_index[:, axis], self.lattice.closed[axis])
            i = np.arange(n)[:, None]
            out.append(s[None, :] * np.cos(np.pi / (2 * n) * np.mod(a * i + b, 4 * n)))
        return out[0] / np.sqrt(self.lattice.mass), out[1]

    def mode_shapes(self) -> FloatArray:
        """The ``(N, p)`` mode matrix (small lattices: it is ``N p`` numbers)."""
        if self.embedded is not None:
            return self.embedded.evaluate(self.reference)
        if self.shapes is not None:
            return self.shapes
        x, y = self.axis_factors()
        return np.asarray(np.einsum("im,jm->ijm", x, y).reshape(-1, x.shape[1]))

    def displacement(self, q: Any) -> FloatArray:
        """``Phi q`` ``(N, 3)`` for amplitudes ``q (p, 3)``, axis by axis (no basis)."""
        if self.embedded is not None:
            return self.embedded.reconstruct(self.reference, q)
        if self.shapes is not None:
            return np.asarray(self.shapes @ np.asarray(q, dtype=np.float64))
        x, y = self.axis_factors()
        u = np.einsum("im,jm,mc->ijc", x, y, np.asarray(q, dtype=np.float64))
        return np.asarray(u.reshape(-1, 3))


def _check_amplitudes(q: FloatArray, t: FloatArray, p: int) -> None:
    """Amplitudes ``(T, p, 3)`` for the ``T`` times."""
    if q.ndim != 3 or q.shape[1:] != (p, 3) or q.shape[0] != t.shape[0]:
        raise InputError(
            f"amplitudes of shape {q.shape} must be ({t.shape[0]}, {p}, 3)"
        )


def _peak(synthesis: Callable[[FloatArray], FloatArray], q: FloatArray) -> float:
    """The largest nodal displacement (mm) over the frames: the colour ramp's top."""
    return max(float(np.linalg.norm(synthesis(qt), axis=1).max()) for qt in q)


def _dominant(q: FloatArray, count: int) -> tuple[int, ...]:
    """The ``count`` modes whose amplitudes vary most over the frames (sliders).

    Spreads are compared relative to the largest, rounded to 9 digits: modes
    that do not move (spreads of rounding noise) and equal pairs (a cos/sin
    pair moving alike) tie, and ties go to the lower mode index, on any CPU
    whatever the last bits of the amplitudes.
    """
    spread = np.ptp(q, axis=0).sum(axis=1) if len(q) > 1 else np.abs(q[0]).sum(1)
    top = float(spread.max(initial=0.0))
    if top > 0:
        spread = np.round(spread / top, 9)
    return tuple(int(i) for i in np.argsort(-spread, kind="stable")[:count])


def axis_terms(n: int, k: Any, closed: bool) -> tuple[Any, Any, Any]:
    """``(A, B, s)`` per mode of one axis: the shader's integer-phase form."""
    kk = np.asarray(k, dtype=np.int64)
    if closed:
        j = (kk + 1) // 2
        sine = (kk % 2 == 0) & (kk > 0) & ~((n % 2 == 0) & (kk == n - 1))
        a, b = 4 * j, np.where(sine, -n, 0)
        single = (j == 0) | (2 * j == n)
    else:
        a, b = 2 * kk, kk
        single = kk == 0
    s = np.where(single, np.sqrt(1.0 / n), np.sqrt(2.0 / n))
    return a, b, s


def write_scene(path: str | os.PathLike[str], scene: Scene) -> Path:
    """Write a scene file atomically (see the module notes for the layout)."""
    return save_bytes(path, encode_scene(scene))


def encode_scene(scene: Scene) -> bytes:
    """The bytes of a scene file (see the module notes for the layout)."""
    check = scene.displacement(scene.amplitudes[-1])
    arrays = {
        "reference": scene.reference.astype("<f4"),
        "faces": np.asarray(scene.faces).astype("<u4"),
        "omega2": scene.omega2.astype("<f4"),
        "times": scene.times.astype("<f4"),
        "amplitudes": scene.amplitudes.astype("<f4"),
        "check": check.astype("<f4"),
    }
    if scene.shapes is None:
        arrays["mode_index"] = np.asarray(scene.mode_index).astype("<i4")
    else:
        arrays["shapes"] = scene.shapes.astype("<f4")
    emb = scene.embedded
    body = bytearray()
    table: dict[str, Any] = {}
    for name, arr in arrays.items():
        raw = np.ascontiguousarray(arr).tobytes()
        table[name] = {
            "offset": len(body),
            "length": len(raw),
            "dtype": {"f": "float32", "u": "uint32", "i": "int32"}[arr.dtype.kind],
            "shape": list(arr.shape),
        }
        body.extend(raw)
        body.extend(b"\x00" * (-len(body) % 4))
    lat = scene.lattice
    header = {
        "format": "modalmotion-scene",
        "version": VERSION,
        "units": "mm",
        "title": scene.title,
        "kind": "lattice" if lat is not None else "embedded" if emb else "mesh",
        "lattice": None
        if lat is None
        else {
            "shape": list(lat.shape),
            "closed": list(lat.closed),
            "stiffness": list(lat.stiffness),
            "mass": lat.mass,
        },
        "embedded": None
        if emb is None
        else {
            "shape": list(emb.lattice.shape),
            "closed": list(emb.lattice.closed),
            "stiffness": list(emb.lattice.stiffness),
            "mass": emb.lattice.mass,
            "origin": [float(v) for v in emb.origin],
            "size": [float(v) for v in emb.size],
        },
        "nodes": scene.n_nodes,
        "modes": len(scene.omega2),
        "frames": len(scene.times),
        "damping_ratio": scene.damping_ratio,
        "frequency_scale": scene.frequency_scale,
        "dominant": list(scene.dominant),
        "eye": list(scene.eye),
        "color_scale": scene.color_scale,
        "buffers": table,
    }
    text = json.dumps(header).encode("utf-8")
    text += b" " * (-len(text) % 4)
    return MAGIC + struct.pack("<I", len(text)) + text + bytes(body)


def read_scene(path: str | os.PathLike[str]) -> Scene:
    """Read and check a scene file; errors name what is wrong.

    Damage the checks do not name (a header field missing, of the wrong
    type or out of range) is one :class:`InputError` too, never a traceback.
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(f"scene {str(p)!r} does not exist")
    data = p.read_bytes()
    try:
        return _decode_scene(p, data)
    except InputError:
        raise
    except (KeyError, TypeError, ValueError, AttributeError, OverflowError) as exc:
        raise InputError(
            f"scene {str(p)!r} has a damaged header ({type(exc).__name__}: {exc}); "
            "write it again"
        ) from None


def _header_number(
    p: Path, header: dict[str, Any], key: str, default: float, *, positive: bool = True
) -> float:
    """A finite header number, > 0 (or >= 0 when not ``positive``)."""
    value = header.get(key, default)
    ok = isinstance(value, int | float) and math.isfinite(value)
    if not ok or value < 0 or (positive and value == 0):
        raise InputError(
            f"scene {str(p)!r}: header {key} {value!r} must be a finite number "
            f"{'> 0' if positive else '>= 0'}; write the scene again"
        )
    return float(value)


def _decode_scene(p: Path, data: bytes) -> Scene:
    if data[:8] != MAGIC or len(data) < 12:
        raise InputError(f"{str(p)!r} is not a modalmotion scene (bad magic)")
    (length,) = struct.unpack("<I", data[8:12])
    try:
        header = json.loads(data[12 : 12 + length].decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError):
        raise InputError(f"scene {str(p)!r} has a damaged header") from None
    if header.get("version") != VERSION:
        raise InputError(
            f"scene {str(p)!r} has version {header.get('version')!r}; this modalmotion "
            f"reads version {VERSION}: write it again with this version"
        )
    body = data[12 + length :]
    arrays: dict[str, Any] = {}
    for name, spec in header["buffers"].items():
        end = spec["offset"] + spec["length"]
        if end > len(body):
            raise InputError(
                f"scene {str(p)!r} is truncated: buffer {name!r} ends at byte {end}, "
                f"the body has {len(body)}"
            )
        raw = body[spec["offset"] : end]
        arrays[name] = np.frombuffer(raw, dtype=_DTYPES[spec["dtype"]]).reshape(
            spec["shape"]
        )
        if arrays[name].dtype.kind == "f" and not np.all(np.isfinite(arrays[name])):
            raise InputError(
                f"scene {str(p)!r}: buffer {name!r} holds non-finite values; the "
                "file is damaged"
            )
    lat = header.get("lattice")
    lattice = (
        None
        if lat is None
        else Lattice(
            tuple(lat["shape"]),
            closed=tuple(lat["closed"]),
            stiffness=lat["stiffness"],
            mass=lat["mass"],
        )
    )
    n, pm, t = header["nodes"], header["modes"], header["frames"]
    emb_spec = header.get("embedded")
    if lattice is not None:
        basis: dict[str, tuple[int, ...]] = {"mode_index": (pm, 2)}
    elif emb_spec is not None:
        basis = {"mode_index": (pm, 3)}
    else:
        basis = {"shapes": (n, pm)}
    expected = {
        "reference": (n, 3),
        **basis,
        "omega2": (pm,),
        "times": (t,),
        "amplitudes": (t, pm, 3),
    }
    for name, shape in expected.items():
        if name not in arrays or arrays[name].shape != shape:
            got = arrays[name].shape if name in arrays else None
            raise InputError(
                f"scene {str(p)!r}: buffer {name!r} has shape {got}, the header's "
                f"sizes give {shape}"
            )
    if lattice is not None and n != lattice.n_nodes:
        raise InputError(
            f"scene {str(p)!r}: {n} nodes for a lattice of {lattice.n_nodes}"
        )
    embedded = None
    if emb_spec is not None:
        emb_lattice = Lattice(
            tuple(emb_spec["shape"]),
            closed=tuple(emb_spec["closed"]),
            stiffness=emb_spec["stiffness"],
            mass=emb_spec["mass"],
        )
        index = arrays["mode_index"].astype(np.int64)
        if index.min(initial=0) < 0 or np.any(index >= np.array(emb_lattice.shape)):
            raise InputError(f"scene {str(p)!r}: mode indices outside the lattice")
        embedded = EmbeddedModes(
            _modes_of(emb_lattice, index), emb_spec["origin"], emb_spec["size"]
        )
    return Scene(
        lattice=lattice,
        reference=arrays["reference"].astype(np.float64),
        faces=arrays["faces"].astype(np.int64),
        mode_index=None
        if lattice is None and embedded is None
        else arrays["mode_index"].astype(np.int64),
        omega2=arrays["omega2"].astype(np.float64),
        times=arrays["times"].astype(np.float64),
        amplitudes=arrays["amplitudes"].astype(np.float64),
        title=str(header.get("title", "")),
        damping_ratio=_header_number(p, header, "damping_ratio", 0.05, positive=False),
        frequency_scale=_header_number(p, header, "frequency_scale", 1.0),
        dominant=tuple(int(i) for i in header.get("dominant", [])),
        eye=tuple(float(v) for v in header.get("eye", (0.4, -1.0, 0.5))),  # type: ignore[arg-type]
        color_scale=float(header.get("color_scale", 0.0)),
        shapes=arrays["shapes"].astype(np.float64)
        if lattice is None and embedded is None
        else None,
        embedded=embedded,
    )


def _modes_of(lattice: Lattice, index: Any) -> ModeSet:
    """The ModeSet of given per-axis mode indices ``(p, d)`` of a lattice."""
    w2 = np.zeros(len(index))
    for a, n in enumerate(lattice.shape):
        per_axis = axis_omega2(
            n,
            closed=lattice.closed[a],
            stiffness=lattice.stiffness[a],
            mass=lattice.mass,
        )
        w2 += per_axis[index[:, a]]
    return LatticeModes(
        omega2=w2,
        wavenumbers=np.asarray(index, dtype=np.int64),
        multiplicity=np.ones(len(index), dtype=np.int64),
        cuts_cluster=False,
        lattice=lattice,
    )


def scene_from_nodes(
    lattice: Lattice,
    nodes: Any,
    times: Any,
    faces: Any,
    *,
    n_modes: int = 60,
    title: str = "",
    damping_ratio: float = 0.05,
) -> Scene:
    """A scene from node trajectories ``(T, N, 3)`` of a 2D lattice (mm, s).

    The amplitudes are the projections of ``U_t = X_t - X_0`` on the lowest
    ``n_modes`` modes (the fast transform).
    """
    x = np.asarray(nodes, dtype=np.float64)
    if x.ndim != 3 or x.shape[1:] != (lattice.n_nodes, 3):
        raise InputError(f"nodes of shape {x.shape} must be (T, {lattice.n_nodes}, 3)")
    if not 1 <= n_modes <= lattice.n_nodes:
        raise InputError(f"n_modes={n_modes} is outside 1..{lattice.n_nodes}")
    modes = lattice.lowest_modes(n_modes)
    q = np.stack([modes.project(xt - x[0]) for xt in x])
    return Scene.from_modes(
        modes, x[0], faces, times, q, title=title, damping_ratio=damping_ratio
    )
