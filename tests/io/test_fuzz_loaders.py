"""Every loader, fed damaged bytes: a result or one InputError, never anything else.

Each test builds one valid file, then lets hypothesis truncate it and flip
bytes in it; the loader must either read something sane or raise
:class:`~modalmotion.errors.InputError` (the CLI's one line, exit 2).
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from modalmotion.errors import InputError

FUZZ = settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)


def _damaged(raw: bytes, data: st.DataObject) -> bytes:
    b = bytearray(raw)
    cut = data.draw(st.integers(0, len(b)), label="cut")
    flips = data.draw(st.lists(st.integers(0, max(len(b) - 1, 0)), max_size=8))
    values = data.draw(
        st.lists(st.integers(1, 255), min_size=len(flips), max_size=len(flips))
    )
    for i, v in zip(flips, values, strict=True):
        if b:
            b[i] ^= v
    return bytes(b[:cut])


def _valid_nifti() -> bytes:
    import nibabel as nib

    img = nib.Nifti1Image(
        np.arange(4 * 5 * 6, dtype=np.float32).reshape(4, 5, 6), np.eye(4)
    )
    return img.to_bytes()


def _valid_npy() -> bytes:
    buf = io.BytesIO()
    np.save(buf, np.arange(30, dtype=np.float64).reshape(10, 3))
    return buf.getvalue()


def _valid_obj() -> bytes:
    return b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n"


@given(data=st.data())
@FUZZ
def test_damaged_nifti_volumes(tmp_path, data):
    from modalmotion.io.images import load_volume

    path = tmp_path / "v.nii"
    path.write_bytes(_damaged(_valid_nifti(), data))
    try:
        volume, affine = load_volume(path)
    except InputError:
        return
    assert volume.ndim == 3
    assert np.all(np.isfinite(volume))
    assert affine.shape == (4, 4)


@given(data=st.data())
@FUZZ
def test_damaged_npy_fields(tmp_path, data):
    from modalmotion.io.arrays import load_field

    path = tmp_path / "f.npy"
    path.write_bytes(_damaged(_valid_npy(), data))
    try:
        field = load_field(path)
    except InputError:
        return
    assert np.all(np.isfinite(field))


@given(
    text=st.text(max_size=200)
    | st.lists(
        st.lists(st.floats() | st.integers(-9, 9) | st.text(max_size=4), max_size=4),
        max_size=8,
    ).map(lambda rows: "\n".join(",".join(map(str, r)) for r in rows)),
    name=st.sampled_from(["p.json", "p.csv", "p.txt"]),
)
@FUZZ
def test_any_text_as_a_polygon(tmp_path, text, name):
    from modalmotion.io.polygons import load_polygon

    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    try:
        points = load_polygon(path)
    except InputError:
        return
    assert points.shape[0] >= 3
    assert np.all(np.isfinite(points))


_JSON = st.recursive(
    st.none() | st.booleans() | st.integers(-5, 5) | st.floats() | st.text(max_size=5),
    lambda inner: (
        st.lists(inner, max_size=4)
        | st.dictionaries(st.text(max_size=5), inner, max_size=3)
    ),
    max_leaves=12,
)
_POINT = st.fixed_dictionaries(
    {"position": st.lists(st.floats(-1e3, 1e3), min_size=3, max_size=3) | _JSON},
    optional={"positionStatus": st.sampled_from(["defined", "undefined"]) | _JSON},
)
_MARKUP = st.fixed_dictionaries(
    {"controlPoints": st.lists(_POINT, max_size=6) | _JSON},
    optional={
        "coordinateSystem": st.sampled_from(["LPS", "RAS"]) | _JSON,
        "coordinateUnits": st.just("mm") | _JSON,
        "type": st.just("ClosedCurve"),
    },
)


@given(markups=st.lists(_MARKUP | _JSON, max_size=3) | _JSON)
@FUZZ
def test_any_slicer_markups_file_as_a_polygon(tmp_path, markups):
    """Markups-shaped JSON with anything in its fields: points or one line."""
    import json

    from modalmotion.io.polygons import load_polygon

    path = tmp_path / "curve.mrk.json"
    path.write_text(json.dumps({"markups": markups}), encoding="utf-8")
    try:
        points = load_polygon(path)
    except InputError:
        return
    assert points.shape[0] >= 3
    assert points.shape[1] == 3
    assert np.all(np.isfinite(points))


@pytest.fixture(scope="module")
def scene_bytes() -> bytes:
    from modalmotion.core import Lattice
    from modalmotion.imaging.surface import cylinder_faces
    from modalmotion.viewer.scene import Scene, encode_scene

    lat = Lattice.cylinder(4, 6)
    modes = lat.lowest_modes(3)
    i, j = np.meshgrid(np.arange(4), np.arange(6), indexing="ij")
    angle = 2 * np.pi * j / 6
    reference = np.stack((np.cos(angle), np.sin(angle), i), axis=-1).reshape(-1, 3)
    times = np.arange(3) * 0.1
    amplitudes = np.random.default_rng(0).standard_normal((3, 3, 3)) * 0.01
    scene = Scene.from_modes(modes, reference, cylinder_faces(4, 6), times, amplitudes)
    return encode_scene(scene)


@given(data=st.data())
@FUZZ
def test_damaged_scene_files(tmp_path, data, scene_bytes):
    from modalmotion.viewer.scene import read_scene

    path = tmp_path / "s.mmscene"
    path.write_bytes(_damaged(scene_bytes, data))
    try:
        read_scene(path)
    except InputError:
        return


def test_the_fuzzers_start_from_files_that_load(tmp_path):
    """Undamaged, each file reads (the tests above start from valid bytes)."""
    from modalmotion.io.arrays import load_field
    from modalmotion.io.images import load_volume
    from modalmotion.io.mesh_input import load_mesh

    for name, raw in (
        ("v.nii", _valid_nifti()),
        ("f.npy", _valid_npy()),
        ("m.obj", _valid_obj()),
    ):
        (tmp_path / name).write_bytes(raw)
    assert load_volume(tmp_path / "v.nii")[0].shape == (4, 5, 6)
    assert load_field(tmp_path / "f.npy").shape == (10, 3)
    assert len(load_mesh(tmp_path / "m.obj").faces) == 4
    assert Path(tmp_path / "m.obj").is_file()
    # the meshes' other starting files: the same tetrahedron
    for name, raw in (("r.obj", _valid_relative_obj()), ("c.off", _valid_coff())):
        (tmp_path / name).write_bytes(raw)
        mesh = load_mesh(tmp_path / name)
        assert sorted(map(tuple, np.sort(mesh.faces, axis=1))) == _TETRA


def _valid_track() -> bytes:
    nodes = np.random.default_rng(0).standard_normal((3, 4 * 6, 3))
    buf = io.BytesIO()
    np.savez(buf, nodes=nodes, grid=np.array([4, 6]), times=np.arange(3) * 0.1)
    return buf.getvalue()


@given(data=st.data())
@FUZZ
def test_damaged_track_archives(tmp_path, data):
    from modalmotion.io.tracks import load_track

    (tmp_path / "track.npz").write_bytes(_damaged(_valid_track(), data))
    try:
        track = load_track(tmp_path / "track.npz")
    except InputError:
        return
    assert track["nodes"].ndim == 3


@pytest.mark.parametrize(
    ("key", "values"),
    [
        ("nodes", np.ones((3, 24, 3), dtype=np.complex128) * (1 + 2j)),
        ("nodes", np.full((3, 24, 3), "1")),
        ("nodes", np.ones((3, 24, 3), dtype=bool)),
        ("times", np.array([0, 1, 2], dtype=np.complex64)),
    ],
    ids=["complex nodes", "text nodes", "bool nodes", "complex times"],
)
def test_a_track_of_the_wrong_number_type_is_refused(tmp_path, key, values):
    """Well-formed archives whose nodes or times are not real numbers."""
    from modalmotion.io.tracks import load_track

    arrays = dict(np.load(io.BytesIO(_valid_track())))
    arrays[key] = values
    np.savez(tmp_path / "track.npz", **arrays)
    with pytest.raises(InputError, match=f"{key} of type .* must be real numbers"):
        load_track(tmp_path / "track.npz")


def _valid_binary_stl() -> bytes:
    import struct

    triangles = [
        ((0, 0, 0), (1, 0, 0), (0, 1, 0)),
        ((0, 0, 0), (1, 0, 0), (0, 0, 1)),
        ((0, 0, 0), (0, 1, 0), (0, 0, 1)),
        ((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    ]
    out = bytearray(b"\0" * 80) + struct.pack("<I", len(triangles))
    for tri in triangles:
        out += struct.pack("<3f", 0, 0, 0)
        for v in tri:
            out += struct.pack("<3f", *v)
        out += b"\0\0"
    return bytes(out)


_PLY_HEADER = (
    "ply\nformat {fmt} 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
    "end_header\n"
)
_TETRA = [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]


def _valid_coff() -> bytes:
    body = "".join(f"{v} 255 0 0 255\n" for v in ("0 0 0", "1 0 0", "0 1 0", "0 0 1"))
    faces = "".join(f"3 {a} {b} {c} 0.5 0.5 0.5\n" for a, b, c in _TETRA)
    return ("COFF\n4 4 0\n" + body + faces).encode()


def _valid_relative_obj() -> bytes:
    return (
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1 0.5 0.5 0.5\n"
        b"f -4 -3 -2\nf -4/1 -3/1 -1/1\nf -4//1 -2//1 -1//1\nf -3 -2 -1\n"
    )


def _valid_ascii_ply() -> bytes:
    body = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + "".join(
        f"3 {a} {b} {c}\n" for a, b, c in _TETRA
    )
    return (_PLY_HEADER.format(fmt="ascii") + body).encode()


def _valid_binary_ply() -> bytes:
    import struct

    corners = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    body = b"".join(struct.pack("<3f", *v) for v in corners)
    body += b"".join(struct.pack("<B3i", 3, *f) for f in _TETRA)
    return _PLY_HEADER.format(fmt="binary_little_endian").encode() + body


@pytest.mark.parametrize(
    ("suffix", "make"),
    # ASCII PLY: a header cut before end_header made meshio read empty lines
    # forever (found by this fuzzer; now refused before meshio reads it)
    [
        (".obj", _valid_obj),
        (".obj", _valid_relative_obj),
        (".off", _valid_coff),
        (".stl", _valid_binary_stl),
        (".ply", _valid_ascii_ply),
        (".ply", _valid_binary_ply),
    ],
)
@given(data=st.data())
@FUZZ
def test_damaged_meshes(tmp_path, suffix, make, data):
    from modalmotion.io.mesh_input import load_mesh

    path = tmp_path / f"m{suffix}"
    path.write_bytes(_damaged(make(), data))
    try:
        mesh = load_mesh(path)
    except InputError:
        return
    assert np.all(np.isfinite(mesh.points))
    assert mesh.faces.max() < len(mesh.points)
