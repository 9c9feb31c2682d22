"""Mesh files read back by independent readers: VTK (vtp), xml.etree (pvd), meshio."""

import xml.etree.ElementTree as ET

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from modalmotion import InputError
from modalmotion.imaging import cylinder_faces
from modalmotion.io.meshes import save_obj, save_ply, save_vtp, save_vtp_series

vtk = pytest.importorskip("vtk", reason="VTK (the peers extra) reads the .vtp files")
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402


def mesh(rings=5, around=7, seed=0):
    rng = np.random.default_rng(seed)
    return rng.standard_normal((rings * around, 3)) * 10, cylinder_faces(rings, around)


def read_vtp(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    assert reader.GetErrorCode() == 0
    poly = reader.GetOutput()
    pts = vtk_to_numpy(poly.GetPoints().GetData())
    polys = poly.GetPolys()
    conn = vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3)
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    data = {
        poly.GetPointData().GetArrayName(i): vtk_to_numpy(
            poly.GetPointData().GetArray(i)
        )
        for i in range(poly.GetPointData().GetNumberOfArrays())
    }
    return pts, conn, offsets, data, poly


def test_vtp_reads_back_in_vtk(tmp_path):
    x, f = mesh()
    disp = np.random.default_rng(1).standard_normal(x.shape)
    save_vtp(
        tmp_path / "m.vtp",
        x,
        f,
        point_data={"displacement": disp, "magnitude": np.linalg.norm(disp, axis=1)},
    )
    pts, conn, offsets, data, poly = read_vtp(tmp_path / "m.vtp")
    assert_array_equal(pts, x)  # float64, bit for bit
    assert_array_equal(conn, f)
    assert_array_equal(offsets, np.arange(0, 3 * len(f) + 1, 3))
    assert_array_equal(data["displacement"], disp)
    assert_allclose(data["magnitude"], np.linalg.norm(disp, axis=1))
    assert poly.GetPointData().GetScalars().GetName() == "magnitude"
    assert poly.GetPointData().GetVectors().GetName() == "displacement"
    assert not list(tmp_path.glob(".*tmp*"))  # atomic: no temporary left


def test_pvd_series_lists_every_frame(tmp_path):
    x, f = mesh()
    frames = np.stack([x + t for t in range(4)])
    times = np.array([0.0, 0.04, 0.08, 0.12])
    pvd = save_vtp_series(
        tmp_path, "surface", frames, f, times, point_data={"u": frames - x}
    )
    root = ET.parse(pvd).getroot()
    assert root.get("type") == "Collection"
    sets = root.find("Collection").findall("DataSet")
    assert [float(s.get("timestep")) for s in sets] == times.tolist()
    for t, s in enumerate(sets):
        assert s.get("file") == f"surface_{t:04d}.vtp"  # relative to the .pvd
        pts, _, _, data, _ = read_vtp(tmp_path / s.get("file"))
        assert_array_equal(pts, frames[t])
        assert_array_equal(data["u"], frames[t] - x)


def test_obj_and_ply_read_back_in_meshio(tmp_path):
    meshio = pytest.importorskip("meshio")
    x, f = mesh()
    save_obj(tmp_path / "m.obj", x, f)
    save_ply(tmp_path / "m.ply", x, f)
    for name, tol in (("m.obj", 1e-8), ("m.ply", 0.0)):
        m = meshio.read(tmp_path / name)
        assert_allclose(m.points, x, rtol=tol, atol=tol)
        assert_array_equal(m.cells_dict["triangle"], f)


@pytest.mark.parametrize(
    ("points", "faces", "message"),
    [
        (np.zeros((4, 2)), np.zeros((1, 3), int), r"points of shape \(4, 2\)"),
        (np.zeros((4, 3)), np.array([[0, 1, 4]]), r"outside 0\.\.3"),
        (np.zeros((4, 3)), np.zeros((1, 3)), r"must be integer"),
    ],
)
def test_bad_meshes(tmp_path, points, faces, message):
    with pytest.raises(InputError, match=message):
        save_vtp(tmp_path / "m.vtp", points, faces)
    assert not list(tmp_path.iterdir())


def test_contour_lines_read_back_in_vtk(tmp_path):
    psi = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    x = np.column_stack([np.cos(psi), np.sin(psi), np.zeros(12)])
    segments = np.column_stack([np.arange(12), (np.arange(12) + 1) % 12])
    save_vtp(tmp_path / "c.vtp", x, segments)
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(tmp_path / "c.vtp"))
    reader.Update()
    poly = reader.GetOutput()
    assert poly.GetNumberOfLines() == 12
    assert poly.GetNumberOfPolys() == 0
    conn = vtk_to_numpy(poly.GetLines().GetConnectivityArray()).reshape(-1, 2)
    assert_array_equal(conn, segments)
