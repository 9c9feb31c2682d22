"""``modalmotion mesh``: any mesh file in, embedded-mode animations out, checked."""

import json

import meshio
import numpy as np
import pygltflib
import pytest
from clitools import run
from numpy.testing import assert_allclose
from skimage.measure import marching_cubes

from modalmotion.animate import frames_of, push_amplitudes
from modalmotion.core import EmbeddedModes


def _blob(n=28):
    c = np.linspace(-1.3, 1.3, n)
    x, y, z = np.meshgrid(c, c, c, indexing="ij")
    field = np.sqrt(x**2 + (1.4 * y) ** 2 + (0.8 * z) ** 2) - 1.0 - 0.1 * np.sin(3 * x)
    verts, faces, _, _ = marching_cubes(field, 0.0, spacing=(4.0, 4.0, 4.0))
    return verts, faces


def _glb_frames(path):
    g = pygltflib.GLTF2().load(str(path))
    blob = g.binary_blob()

    def read(index):
        acc = g.accessors[index]
        view = g.bufferViews[acc.bufferView]
        raw = blob[view.byteOffset : view.byteOffset + view.byteLength]
        return np.frombuffer(raw, dtype="<f4").reshape(acc.count, 3)

    prim = g.meshes[0].primitives[0]
    base = read(prim.attributes.POSITION)
    return np.stack([base] + [base + read(t["POSITION"]) for t in prim.targets]) * 1e3


@pytest.mark.parametrize("suffix", [".stl", ".ply", ".obj"])
def test_mesh_file_is_animated_by_the_embedded_modes(capsys, tmp_path, suffix):
    verts, faces = _blob()
    path = tmp_path / f"blob{suffix}"
    meshio.write(path, meshio.Mesh(verts, [("triangle", faces.astype(np.int32))]))
    out = tmp_path / "out"
    code, _, err = run(
        capsys, "mesh", str(path), "--out", str(out), "--frames", "5",
        "--size", "128x128", "--modes", "20",
    )  # fmt: skip
    assert code == 0, err
    for name in ("push.glb", "push.gif", "push.mp4", "cycle.glb"):
        assert (out / f"blob_{name}").stat().st_size > 0
    assert (out / "blob.html").is_file()
    figures = json.loads((out / "blob.json").read_text())
    assert figures["modes"] == 20
    push = figures["pushes"]["push"]
    # the glb's frames are the embedded modes' push, recomputed independently here
    frames = _glb_frames(out / "blob_push.glb")
    if suffix != ".stl":  # STL merges corners: vertex order differs
        emb = EmbeddedModes.around(verts, 20, nodes=16)
        normals = np.zeros_like(verts)
        tri = verts[faces]
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        for k in range(3):
            np.add.at(normals, faces[:, k], n)
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        v = push["vertex"]
        q = push_amplitudes(
            emb, verts[v], -normals[v], np.linspace(0, 3.0, 5),
            peak_mm=push["peak_mm"], points=verts, period=3.0 / 2.5,
        )  # fmt: skip
        want = frames_of(emb, verts, q)
        assert_allclose(frames, want, atol=2e-3 * np.ptp(verts))
    moved = np.linalg.norm(frames - frames[:1], axis=2).max()
    assert moved == pytest.approx(push["peak_mm"], rel=1e-3)  # as asked, in mm


def _write_ply(path, points, faces):
    header = (
        f"ply\nformat ascii 1.0\nelement vertex {len(points)}\nproperty float x\n"
        f"property float y\nproperty float z\nelement face {len(faces)}\n"
        "property list uchar int vertex_indices\nend_header\n"
    )
    body = "".join(f"{a} {b} {c}\n" for a, b, c in points)
    body += "".join(f"3 {a} {b} {c}\n" for a, b, c in faces)
    path.write_text(header + body)


@pytest.mark.parametrize(
    ("points", "faces", "expected"),
    [
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [], "no triangles"),
        ([[0, 0, 0], ["nan", 0, 0], [0, 1, 0]], [[0, 1, 2]], "vertex 1 is not finite"),
        (
            [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]],
            [[0, 1, 2], [1, 0, 3], [0, 1, 4]],
            "not manifold",
        ),
    ],
)
def test_hostile_meshes_exit_2_with_one_line_and_write_nothing(
    capsys, tmp_path, points, faces, expected
):
    path = tmp_path / "bad.ply"
    _write_ply(path, points, faces)
    out = tmp_path / "out"
    code, _, err = run(capsys, "mesh", str(path), "--out", str(out))
    assert code == 2
    assert expected in err
    assert err.count("\n") == 1
    assert not out.exists()


@pytest.mark.parametrize(
    ("option", "expected"),
    [
        (
            ["--amplitude", "nan"],
            "--amplitude nan must be a displacement in (0, 1e6] mm",
        ),
        (["--amplitude", "1e300"], "--amplitude 1e+300 must be a displacement"),
        (["--amplitude", "-2"], "--amplitude -2 must be a displacement"),
        (["--duration", "1e308"], "--duration 1e+308 must be in [0.01, 3600]"),
        # an OverflowError traceback from the ring-down's frequencies before
        (["--duration", "1e-300"], "--duration 1e-300 must be in [0.01, 3600]"),
        (["--view", "nan,0"], "--view nan,0 must be finite degrees"),
    ],
)
def test_hostile_animation_options_name_the_option(capsys, tmp_path, option, expected):
    """The option's own name and range (the library's names leaked before)."""
    path = tmp_path / "tet.ply"
    tet = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
    _write_ply(path, tet, [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    out = tmp_path / "out"
    code, _, err = run(capsys, "mesh", str(path), "--out", str(out), *option)
    assert code == 2
    assert expected in err
    assert err.count("\n") == 1
    assert not out.exists()


def test_a_billion_faces_are_refused_before_reading(capsys, tmp_path):
    path = tmp_path / "huge.ply"
    path.write_text(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1000000000\nproperty list uchar int "
        "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    )
    code, _, err = run(capsys, "mesh", str(path), "--out", str(tmp_path / "o"))
    assert code == 2
    assert "1,000,000,000 faces" in err


def test_view_opens_a_mesh_file_directly_as_an_embedded_scene(capsys, tmp_path):
    from modalmotion.viewer.scene import read_scene

    verts, faces = _blob(20)
    path = tmp_path / "blob.obj"
    meshio.write(path, meshio.Mesh(verts, [("triangle", faces.astype(np.int32))]))
    page = tmp_path / "blob.html"
    code, _, err = run(capsys, "view", str(path), "--html", str(page), "--modes", "16")
    assert code == 0, err
    assert page.stat().st_size > 0
    # the mesh command's scene: embedded, nothing N x p inside
    out = tmp_path / "out"
    code, _, err = run(
        capsys, "mesh", str(path), "--out", str(out), "--frames", "4",
        "--size", "64x64", "--modes", "16",
    )  # fmt: skip
    assert code == 0, err
    scene = read_scene(out / "blob.mmscene")
    assert scene.embedded is not None
    assert scene.shapes is None
    emb = EmbeddedModes.around(verts, 16, nodes=16)
    assert_allclose(
        scene.displacement(scene.amplitudes[-1]),
        emb.reconstruct(verts, scene.amplitudes[-1]),
        atol=1e-3,
    )


def test_the_summary_gives_the_size_read_and_a_note_on_a_mesh_in_metres(
    capsys, tmp_path
):
    """The size as read (mm) is printed; a mesh under 1 mm across gets a note."""
    verts, faces = _blob(16)
    extent = np.ptp(verts, axis=0)
    for key, scale, noted in (("mm", 1.0, False), ("metres", 1e-3, True)):
        path = tmp_path / f"blob_{key}.obj"
        meshio.write(path, meshio.Mesh(verts * scale, [("triangle", faces)]))
        code, out, err = run(
            capsys, "mesh", str(path), "--out", str(tmp_path / key),
            "--frames", "2", "--size", "64x64", "--modes", "6",
        )  # fmt: skip
        assert code == 0, err
        text = " ".join(out.split())
        assert " x ".join(f"{e * scale:.3g}" for e in extent) in text
        assert ("scale it by 1000" in text) is noted
        figures = json.loads((tmp_path / key / f"blob_{key}.json").read_text())
        assert_allclose(figures["size_mm"], extent * scale, rtol=1e-9)
        assert bool(figures["notes"]) is noted
