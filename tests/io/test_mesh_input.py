"""Reading meshes of every format back to the same triangles; hostile meshes refused."""

import meshio
import numpy as np
import pytest

from modalmotion.errors import InputError
from modalmotion.io.gltf import save_glb
from modalmotion.io.mesh_input import check_mesh, load_mesh
from modalmotion.io.meshes import save_vtp


def _octahedron():
    x = np.array(
        [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float
    ) * [10.0, 20.0, 30.0]
    f = np.array(
        [
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ]
    )
    return x, f


def _same(mesh, x, f):
    np.testing.assert_allclose(mesh.points, x, atol=1e-5)
    assert sorted(map(tuple, np.sort(mesh.faces, axis=1))) == sorted(
        map(tuple, np.sort(f, axis=1))
    )


@pytest.mark.parametrize(
    ("suffix", "binary"),
    [(".stl", True), (".stl", False), (".obj", False), (".ply", True), (".off", False),
     (".vtk", True), (".vtu", True)],
)  # fmt: skip
def test_meshio_formats_read_back(tmp_path, suffix, binary):
    x, f = _octahedron()
    path = tmp_path / f"m{suffix}"
    kw = {"binary": binary} if suffix in (".stl", ".ply", ".vtk") else {}
    meshio.write(path, meshio.Mesh(x, [("triangle", f)]), **kw)
    mesh = load_mesh(path)
    if suffix == ".stl":  # STL repeats vertices per triangle: compare the surface
        tri = mesh.points[mesh.faces]
        assert len(tri) == 8
        np.testing.assert_allclose(
            np.sort(np.unique(tri.reshape(-1, 3), axis=0), axis=0),
            np.sort(x, axis=0),
            atol=1e-5,
        )
    else:
        _same(mesh, x, f)


def test_quads_are_split_into_triangles(tmp_path):
    x = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], float)
    path = tmp_path / "q.obj"
    meshio.write(path, meshio.Mesh(x, [("quad", np.array([[0, 1, 2, 3]]))]))
    assert load_mesh(path).faces.tolist() == [[0, 1, 2], [0, 2, 3]]


def test_vtp_and_glb_written_here_read_back(tmp_path):
    x, f = _octahedron()
    save_glb(tmp_path / "m.glb", x[None], f, [0.0], scale=1.0)
    _same(load_mesh(tmp_path / "m.glb"), x, f)
    pytest.importorskip("vtk")
    save_vtp(tmp_path / "m.vtp", x, f)
    _same(load_mesh(tmp_path / "m.vtp"), x, f)


def test_hostile_meshes_are_one_line_errors(tmp_path):
    x, f = _octahedron()
    with pytest.raises(InputError, match="no triangles"):
        check_mesh(x, np.zeros((0, 3), int))
    with pytest.raises(InputError, match="no vertices"):
        check_mesh(np.zeros((0, 3)), f)
    bad = x.copy()
    bad[3, 1] = np.nan
    with pytest.raises(InputError, match="vertex 3 is not finite"):
        check_mesh(bad, f)
    fin = np.vstack([f, [[0, 2, 1]]])  # a fin on edge 0-2: three triangles
    with pytest.raises(InputError, match=r"not manifold.*vertices 0-2"):
        check_mesh(x, fin)
    with pytest.raises(InputError, match="damaged"):
        check_mesh(x, f + 3)
    m = check_mesh(x, np.vstack([f, [[1, 1, 2]]]))
    assert m.dropped == 1
    assert len(m.faces) == 8
    # every triangle of zero area (distinct vertices on a line, or at one
    # point): was an internal 'direction must be a non-zero 3-vector' error
    line = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]])
    with pytest.raises(InputError, match="all 1 triangles have zero area"):
        check_mesh(line, [[0, 1, 2]])
    with pytest.raises(InputError, match="zero area"):
        check_mesh(np.zeros((3, 3)), [[0, 1, 2]])
    # coordinates of a unit error (products overflowed in the modes' set-up)
    with pytest.raises(InputError, match=r"coordinates reach \de\+30\d; .* scale it"):
        check_mesh(x * 1e300, f)
    assert len(check_mesh(x * 1e6, f).faces) == 8  # 1 km: still a mesh


def test_a_header_claiming_a_billion_faces_is_refused_before_parsing(tmp_path):
    ply = tmp_path / "huge.ply"
    ply.write_text(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1000000000\nproperty list uchar int "
        "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    )
    with pytest.raises(InputError, match="1,000,000,000 faces"):
        load_mesh(ply)
    off = tmp_path / "huge.off"
    off.write_text("OFF\n3 3000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    with pytest.raises(InputError, match="3,000,000,000 faces"):
        load_mesh(off)
    stl = tmp_path / "cut.stl"
    stl.write_bytes(b"\0" * 80 + (10**9).to_bytes(4, "little") + b"\0" * 100)
    with pytest.raises(InputError, match="truncated"):
        load_mesh(stl)


def test_files_that_are_not_surface_meshes(tmp_path):
    with pytest.raises(InputError, match="unknown format"):
        load_mesh(tmp_path / "m.xyz")
    with pytest.raises(InputError, match="not a file"):
        load_mesh(tmp_path / "missing.ply")
    empty = tmp_path / "e.obj"
    empty.write_text("# nothing\n")
    with pytest.raises(InputError, match=r"no vertices|no triangles|cannot read"):
        load_mesh(empty)
    tet = tmp_path / "t.vtu"
    meshio.write(tet, meshio.Mesh(np.eye(4, 3), [("tetra", np.array([[0, 1, 2, 3]]))]))
    with pytest.raises(InputError, match=r"no surface faces.*tetra"):
        load_mesh(tet)
    junk = tmp_path / "j.ply"
    junk.write_bytes(
        b"ply\nformat binary_little_endian 1.0\nelement vertex 5\nend_header\n\x01"
    )
    with pytest.raises(InputError):
        load_mesh(junk)
