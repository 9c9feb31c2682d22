"""glTF 2.0 binary (``.glb``) export of an animated triangle mesh (morph targets).

The mesh is frame 0; every later frame ``t`` is a morph target holding
``X_t - X_0``; one animation samples the target weights at the frame times
(weight 1 on target ``t`` at time ``t``, linear in between), so Blender,
three.js and the Khronos glTF viewer play the frames as recorded. Positions
are float32 in metres, glTF's unit: mm are scaled by 1e-3
(``scale`` changes that). Indices are uint32. Layout per the glTF 2.0
specification (Khronos): a 12-byte header, a JSON chunk padded with spaces,
a BIN chunk padded with zeros, every buffer view 4-byte aligned, POSITION
accessors with their ``min`` / ``max``. Written atomically.
"""

from __future__ import annotations

import json
import os
import struct
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion.errors import InputError
from modalmotion.io.atomic import atomic_path

__all__ = ["save_glb"]

_FLOAT, _UINT = 5126, 5125  # componentType
_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963


def save_glb(
    path: str | os.PathLike[str],
    frames: Any,
    faces: Any,
    times: Any,
    *,
    scale: float = 1e-3,
    name: str = "modalmotion",
) -> Path:
    """Write frames of a triangle mesh as a ``.glb`` with a morph-target animation.

    Parameters
    ----------
    path : path
        Output ``.glb``.
    frames : array_like, shape (T, N, 3)
        Node positions per frame (mm).
    faces : array_like of int, shape (F, 3)
        Triangles.
    times : array_like, shape (T,)
        Frame times (s), increasing.
    scale : float, default 1e-3
        Multiplies positions (mm to glTF's metres).
    name : str
        Name of the mesh, node and animation.
    """
    x = np.asarray(frames, dtype=np.float64)
    if x.ndim != 3 or x.shape[2] != 3 or len(x) < 1 or not np.all(np.isfinite(x)):
        raise InputError(f"frames of shape {x.shape} must be finite (T, N, 3)")
    f = np.asarray(faces)
    if f.ndim != 2 or f.shape[1] != 3 or f.dtype.kind not in "iu":
        raise InputError(f"faces of shape {f.shape} must be integer (F, 3)")
    if f.size and (f.min() < 0 or f.max() >= x.shape[1]):
        raise InputError(f"faces index nodes outside 0..{x.shape[1] - 1}")
    t = np.asarray(times, dtype=np.float64)
    if t.shape != (len(x),) or np.any(np.diff(t) <= 0):
        raise InputError(f"times of shape {t.shape} must be ({len(x)},), increasing")
    pos = (x * scale).astype("<f4")
    blob = bytearray()
    views: list[dict[str, Any]] = []
    accessors: list[dict[str, Any]] = []

    def add(data: np.ndarray, kind: str, ctype: int, target: int | None) -> int:
        raw = np.ascontiguousarray(data).tobytes()
        while len(blob) % 4:
            blob.append(0)
        view: dict[str, Any] = {
            "buffer": 0,
            "byteOffset": len(blob),
            "byteLength": len(raw),
        }
        if target is not None:
            view["target"] = target
        blob.extend(raw)
        views.append(view)
        acc: dict[str, Any] = {
            "bufferView": len(views) - 1,
            "componentType": ctype,
            "count": int(data.shape[0]),
            "type": kind,
        }
        if kind in ("VEC3", "SCALAR") and ctype == _FLOAT:
            acc["min"] = np.asarray(data.min(axis=0)).reshape(-1).astype(float).tolist()
            acc["max"] = np.asarray(data.max(axis=0)).reshape(-1).astype(float).tolist()
        accessors.append(acc)
        return len(accessors) - 1

    base = add(pos[0], "VEC3", _FLOAT, _ARRAY_BUFFER)
    indices = add(f.astype("<u4").reshape(-1), "SCALAR", _UINT, _ELEMENT_ARRAY_BUFFER)
    targets = [
        {"POSITION": add(pos[k] - pos[0], "VEC3", _FLOAT, _ARRAY_BUFFER)}
        for k in range(1, len(x))
    ]
    primitive: dict[str, Any] = {
        "attributes": {"POSITION": base},
        "indices": indices,
        "mode": 4,
    }
    mesh: dict[str, Any] = {"name": name, "primitives": [primitive]}
    doc: dict[str, Any] = {
        "asset": {"version": "2.0", "generator": "modalmotion"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": name}],
        "meshes": [mesh],
    }
    if targets:
        primitive["targets"] = targets
        mesh["weights"] = [0.0] * len(targets)
        mesh["extras"] = {"targetNames": [f"frame_{k}" for k in range(1, len(x))]}
        weights = np.zeros((len(x), len(targets)), dtype="<f4")
        weights[np.arange(1, len(x)), np.arange(len(targets))] = 1.0
        inp = add((t - t[0]).astype("<f4"), "SCALAR", _FLOAT, None)
        out = add(weights.reshape(-1), "SCALAR", _FLOAT, None)
        accessors[out].pop("min", None)
        accessors[out].pop("max", None)
        doc["animations"] = [
            {
                "name": name,
                "samplers": [{"input": inp, "output": out, "interpolation": "LINEAR"}],
                "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}],
            }
        ]
    while len(blob) % 4:
        blob.append(0)
    doc["buffers"] = [{"byteLength": len(blob)}]
    doc["bufferViews"] = views
    doc["accessors"] = accessors
    text = json.dumps(doc, separators=(",", ":")).encode("utf-8")
    text += b" " * (-len(text) % 4)
    total = 12 + 8 + len(text) + 8 + len(blob)
    target = Path(path)
    with atomic_path(target) as tmp, open(tmp, "wb") as fh:
        fh.write(struct.pack("<4sII", b"glTF", 2, total))
        fh.write(struct.pack("<I4s", len(text), b"JSON"))
        fh.write(text)
        fh.write(struct.pack("<I4s", len(blob), b"BIN\x00"))
        fh.write(bytes(blob))
    return target
