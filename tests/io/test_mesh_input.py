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


@pytest.mark.parametrize("extra", ["", " 1.0", " 0.8 0.2 0.1", " 0.8 0.2 0.1 1.0"])
def test_obj_vertices_with_a_weight_or_a_colour_keep_their_position(tmp_path, extra):
    """``v x y z w`` (the format's weight) and ``v x y z r g b [a]`` (MeshLab)."""
    x, f = _octahedron()
    path = tmp_path / "c.obj"
    lines = [f"v {a} {b} {c}{extra}" for a, b, c in x]
    lines += [f"f {i + 1} {j + 1} {k + 1}" for i, j, k in f]
    path.write_text("\n".join(lines) + "\n")
    _same(load_mesh(path), x, f)


def test_obj_relative_indices_count_back_from_each_face_line(tmp_path):
    """``f -3 -2 -1``: the last three vertices before that line, object by object."""
    x, f = _octahedron()
    lines = ["o first"]
    for face in f[:4]:  # each triangle's own three vertices, then the face
        lines += [f"v {a} {b} {c}" for a, b, c in x[face]]
        lines.append("f -3/-3/-3 -2//-2 -1")
    lines.append("o rest")
    lines += [f"v {a} {b} {c}" for a, b, c in x]
    n = len(x)
    lines += [" ".join(["f", *(str(i - n) for i in face)]) for face in f[4:]]
    path = tmp_path / "r.obj"
    path.write_text("\n".join(lines) + "\n")
    mesh = load_mesh(path)
    # the first four triangles, each on its own vertices, then the last four
    np.testing.assert_allclose(mesh.points[mesh.faces[:4]], x[f[:4]], atol=1e-12)
    np.testing.assert_allclose(mesh.points[mesh.faces[4:]], x[f[4:]], atol=1e-12)
    bad = tmp_path / "b.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 x\n")
    with pytest.raises(InputError, match=r"b\.obj"):
        load_mesh(bad)


def test_off_files_of_every_ascii_kind_read_back(tmp_path):
    """COFF (MeshLab: a colour after each vertex and face), NOFF, counts inline."""
    x, f = _octahedron()
    for head, vertex, face in [
        ("OFF\n{} {} 0", "", ""),
        ("COFF {} {} 0", " 255 0 0 255", " 0.5 0.5 0.5"),
        ("# made by hand\nNOFF\n\n{} {} 0", " 0 0 1", ""),
        ("STCOFF\n{} {} 0", " 0.1 0.2 1 1 1 1", ""),
    ]:
        lines = [head.format(len(x), len(f))]
        lines += [f"{a} {b} {c}{vertex}" for a, b, c in x]
        lines += [f"3 {i} {j} {k}{face}" for i, j, k in f]
        path = tmp_path / "m.off"
        path.write_text("\n".join(lines) + "\n")
        _same(load_mesh(path), x, f)
    lines = ["OFF", f"{len(x)} 1 0", *(f"{a} {b} {c}" for a, b, c in x)]
    (tmp_path / "q.off").write_text("\n".join([*lines, "4 0 2 1 3"]) + "\n")
    q = check_mesh(x, np.array([[0, 2, 1], [0, 1, 3]]))
    # a polygon line split into a fan
    assert load_mesh(tmp_path / "q.off").faces.tolist() == q.faces.tolist()
    for text, message in [
        ("OFF BINARY\n", "not read"),
        ("OFF\n6 8 0\n0 0 0\n", "truncated"),
        ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1\n3 0 1 2\n", "line 5"),
        ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "line 6"),
        ("PLY\n", "does not begin with OFF"),
    ]:
        bad = tmp_path / "b.off"
        bad.write_text(text)
        with pytest.raises(InputError, match=message):
            load_mesh(bad)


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


def test_vertices_in_no_triangle_are_dropped_and_the_rest_renumbered(tmp_path):
    # a stray point far away (it set the box: the push was 40 km at 100 m)
    # and a NaN placeholder, neither used by a face, between used vertices
    x, f = _octahedron()
    stray = np.vstack([x[:2], [[1e6, 1e6, 1e6]], x[2:4], [[np.nan] * 3], x[4:]])
    index = np.array([0, 1, 3, 4, 6, 7])  # the octahedron's vertices in the file
    m = check_mesh(stray, index[f])
    assert m.unreferenced == 2
    _same(m, x, f)
    assert m.faces.dtype == np.int64
    assert np.ptp(m.points, axis=0).max() == pytest.approx(60.0)
    path = tmp_path / "stray.ply"
    meshio.write(
        path, meshio.Mesh(np.nan_to_num(stray, nan=5.0), [("triangle", index[f])])
    )
    assert load_mesh(path).unreferenced == 2
    # errors name the vertex by its index in the file
    bad = stray.copy()
    bad[6, 0] = np.inf
    with pytest.raises(InputError, match="vertex 6 is not finite"):
        check_mesh(bad, index[f])
    fin = np.vstack([f, [[0, 2, 1]]])  # three triangles on the edge 0-2
    with pytest.raises(InputError, match=r"not manifold.*vertices 0-3"):
        check_mesh(stray, index[fin])


def _signed_volume(mesh):
    p = mesh.points[mesh.faces]
    return float(np.einsum("ij,ij->", p[:, 0], np.cross(p[:, 1], p[:, 2])) / 6.0)


def _closed(mesh):
    f = mesh.faces
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    return bool(np.all(np.unique(edges, axis=0, return_counts=True)[1] == 2))


def _hex_grid(n=2, h=5.0):
    """``n^3`` hexahedra of side ``h`` (VTK vertex order), some turned over."""
    g = np.arange(n + 1)
    x = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3) * h
    at = lambda i, j, k: (i * (n + 1) + j) * (n + 1) + k  # noqa: E731
    cells = []
    for i, j, k in np.ndindex(n, n, n):
        bottom = [at(i, j, k), at(i + 1, j, k), at(i + 1, j + 1, k), at(i, j + 1, k)]
        top = [at(i, j, k + 1), at(i + 1, j, k + 1), at(i + 1, j + 1, k + 1),
               at(i, j + 1, k + 1)]  # fmt: skip
        cells.append(bottom + top if (i + j + k) % 2 else top + bottom)
    return x, np.array(cells)


@pytest.mark.parametrize("suffix", [".vtu", ".vtk"])
def test_a_volume_mesh_gives_the_outward_triangles_of_its_boundary(tmp_path, suffix):
    # FE software writes volume meshes: hexahedra (some with their vertex
    # order mirrored), and a cube of five tetrahedra
    x, hexes = _hex_grid()
    path = tmp_path / f"hex{suffix}"
    meshio.write(path, meshio.Mesh(x, [("hexahedron", hexes)]))
    m = load_mesh(path)
    assert len(m.faces) == 6 * 4 * 2  # 24 outer quads, two triangles each
    assert m.unreferenced == 1  # the grid's centre vertex, inside
    assert _closed(m)
    assert _signed_volume(m) == pytest.approx(10.0**3)
    cube = np.array(list(np.ndindex(2, 2, 2)), float) * 3.0  # vertex 4i+2j+k
    tets = [[0, 3, 5, 6], [1, 0, 3, 5], [2, 0, 3, 6], [4, 0, 5, 6], [7, 3, 6, 5]]
    meshio.write(tmp_path / "tet.vtu", meshio.Mesh(cube, [("tetra", np.array(tets))]))
    t = load_mesh(tmp_path / "tet.vtu")
    assert len(t.faces) == 12
    assert _closed(t)
    assert _signed_volume(t) == pytest.approx(27.0)
    # with surface triangles too, the file's own surface is the mesh
    ox, of = _octahedron()
    both = meshio.Mesh(ox, [("triangle", of), ("tetra", np.array([[0, 1, 2, 4]]))])
    meshio.write(tmp_path / "both.vtu", both)
    _same(load_mesh(tmp_path / "both.vtu"), ox, of)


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
    lines = tmp_path / "l.vtu"
    meshio.write(lines, meshio.Mesh(np.eye(3), [("line", np.array([[0, 1], [1, 2]]))]))
    with pytest.raises(InputError, match=r"no surface faces.*line"):
        load_mesh(lines)
    flat = tmp_path / "flat.vtu"  # a tetrahedron of four points in a line
    points = np.outer(np.arange(4.0), [1.0, 0.0, 0.0])
    meshio.write(flat, meshio.Mesh(points, [("tetra", np.array([[0, 1, 2, 3]]))]))
    with pytest.raises(InputError, match="zero area"):
        load_mesh(flat)
    far = tmp_path / "far.vtu"  # a cell naming a vertex the file lacks
    meshio.write(far, meshio.Mesh(np.eye(4, 3), [("tetra", np.array([[0, 1, 2, 9]]))]))
    with pytest.raises(InputError, match=r"missing vertices|damaged|cannot read"):
        load_mesh(far)
    junk = tmp_path / "j.ply"
    junk.write_bytes(
        b"ply\nformat binary_little_endian 1.0\nelement vertex 5\nend_header\n\x01"
    )
    with pytest.raises(InputError):
        load_mesh(junk)
