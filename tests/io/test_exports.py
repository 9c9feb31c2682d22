"""glTF (.glb), OBJ/PLY series and GIF exports, read back by independent readers."""

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from modalmotion import InputError
from modalmotion.imaging import cylinder_faces
from modalmotion.io.gltf import save_glb
from modalmotion.io.meshes import save_mesh_series
from modalmotion.io.render import render_gif


def frames(t=4, rings=5, around=8):
    psi = 2 * np.pi * np.arange(around) / around
    z = np.linspace(-10, 10, rings)
    base = np.stack(
        np.broadcast_arrays(20 * np.cos(psi)[None], 20 * np.sin(psi)[None], z[:, None]),
        axis=-1,
    ).reshape(-1, 3)
    scale = 1 + 0.2 * np.sin(np.linspace(0, np.pi, t))
    return base[None] * scale[:, None, None], cylinder_faces(rings, around)


def test_glb_reads_back_in_pygltflib(tmp_path):
    pygltflib = pytest.importorskip("pygltflib")
    x, f = frames()
    times = np.array([0.0, 0.1, 0.2, 0.3])
    save_glb(tmp_path / "a.glb", x, f, times)
    g = pygltflib.GLTF2().load(str(tmp_path / "a.glb"))
    blob = g.binary_blob()

    def read(index, dtype, width):
        acc = g.accessors[index]
        view = g.bufferViews[acc.bufferView]
        raw = blob[view.byteOffset : view.byteOffset + view.byteLength]
        return np.frombuffer(raw, dtype=dtype).reshape(acc.count, width)

    prim = g.meshes[0].primitives[0]
    base = read(prim.attributes.POSITION, "<f4", 3)
    assert_allclose(base, x[0] * 1e-3, rtol=1e-6)
    assert_array_equal(read(prim.indices, "<u4", 1).reshape(-1, 3), f)
    assert len(prim.targets) == 3
    for k, target in enumerate(prim.targets, start=1):
        delta = read(target["POSITION"], "<f4", 3)
        assert_allclose(base + delta, x[k] * 1e-3, rtol=1e-5, atol=1e-8)
        acc = g.accessors[target["POSITION"]]
        assert_allclose(acc.min, delta.min(axis=0), rtol=1e-6)  # required min/max
    anim = g.animations[0]
    sampler = anim.samplers[0]
    assert_allclose(read(sampler.input, "<f4", 1)[:, 0], times, rtol=1e-6)
    weights = read(sampler.output, "<f4", 1).reshape(4, 3)
    assert_array_equal(weights, np.vstack([np.zeros(3), np.eye(3)]))
    assert anim.channels[0].target.path == "weights"


def test_glb_header_and_alignment(tmp_path):
    x, f = frames(t=1)
    save_glb(tmp_path / "s.glb", x, f, [0.0])
    data = (tmp_path / "s.glb").read_bytes()
    assert data[:4] == b"glTF"
    assert int.from_bytes(data[4:8], "little") == 2
    assert int.from_bytes(data[8:12], "little") == len(data)
    json_len = int.from_bytes(data[12:16], "little")
    assert json_len % 4 == 0
    assert data[16:20] == b"JSON"
    assert data[20 + json_len + 4 : 20 + json_len + 8] == b"BIN\x00"


def test_obj_and_ply_series(tmp_path):
    meshio = pytest.importorskip("meshio")
    x, f = frames(t=3)
    for fmt in ("obj", "ply"):
        paths = save_mesh_series(tmp_path, "heart", x, f, fmt=fmt)
        assert [p.name for p in paths] == [f"heart_{t:04d}.{fmt}" for t in range(3)]
        for t, p in enumerate(paths):
            assert_allclose(meshio.read(p).points, x[t], rtol=1e-8)


def test_gif_has_every_frame(tmp_path):
    from PIL import Image

    x, f = frames(t=5)
    render_gif(tmp_path / "a.gif", x, f, fps=5, size=(2, 2), dpi=40)
    with Image.open(tmp_path / "a.gif") as im:
        assert im.n_frames == 5
        im.seek(2)
        rgb = np.asarray(im.convert("RGB")).reshape(-1, 3)
        assert len(np.unique(rgb, axis=0)) > 10  # not blank


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (
            lambda p: save_glb(p, np.zeros((2, 4, 3)), np.array([[0, 1, 9]]), [0, 1]),
            r"outside 0\.\.3",
        ),
        (
            lambda p: save_glb(p, np.zeros((2, 4, 3)), np.array([[0, 1, 2]]), [1, 0]),
            r"increasing",
        ),
        (
            lambda p: save_mesh_series(
                p.parent, "m", np.zeros((2, 4, 3)), np.array([[0, 1, 2]]), fmt="stl"
            ),
            r"obj or ply",
        ),
    ],
)
def test_bad_exports(tmp_path, call, message):
    with pytest.raises(InputError, match=message):
        call(tmp_path / "x.glb")
    assert not list(tmp_path.iterdir())
