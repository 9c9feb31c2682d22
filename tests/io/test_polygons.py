"""Polygons drawn by hand: JSON in mm or pixels, and 3D Slicer's markups files."""

import json

import numpy as np
import pytest
from numpy.testing import assert_allclose

from modalmotion import InputError
from modalmotion.io.polygons import load_polygon


def _markups(points, *, system="LPS", kind="ClosedCurve", status=None, **extra):
    """A markups file as 3D Slicer 5 writes it (``.mrk.json``), one markup."""
    control = [
        {"id": str(i + 1), "label": f"C-{i + 1}", "position": list(map(float, p)),
         "positionStatus": "defined" if status is None else status[i]}
        for i, p in enumerate(points)
    ]  # fmt: skip
    return {
        "type": kind,
        "coordinateSystem": system,
        "coordinateUnits": "mm",
        "locked": False,
        "controlPoints": control,
        "display": {"visibility": True, "color": [0.4, 1.0, 1.0]},
        **extra,
    }


def _write(tmp_path, *markups, name="curve.mrk.json"):
    path = tmp_path / name
    schema = "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#"
    path.write_text(json.dumps({"@schema": schema, "markups": list(markups)}))
    return path


RAS = np.array([[10.0, -20.0, 5.0], [14.0, -18.0, 5.0], [12.0, -14.0, 5.5],
                [8.0, -15.0, 5.0]])  # fmt: skip


def test_slicer_markups_in_lps_and_ras_are_the_same_world_points(tmp_path):
    lps = RAS * [-1, -1, 1]  # what Slicer writes for these RAS points
    assert_allclose(load_polygon(_write(tmp_path, _markups(lps))), RAS)
    ras = _write(tmp_path, _markups(RAS, system="RAS"), name="ras.mrk.json")
    assert_allclose(load_polygon(ras), RAS)


def test_the_first_markup_with_three_placed_points_is_taken(tmp_path):
    """A point list of two landmarks first; a curve with a point not placed."""
    landmarks = _markups(RAS[:2], kind="Fiducial")
    status = ["defined", "undefined", "defined", "defined", "defined"]
    points = np.insert(RAS, 1, [99.0, 99.0, 99.0], axis=0)
    curve = _markups(points * [-1, -1, 1], status=status)
    assert_allclose(load_polygon(_write(tmp_path, landmarks, curve)), RAS)


@pytest.mark.parametrize(
    ("markup", "message"),
    [
        (_markups(RAS[:2]), "no markup with 3 or more placed control points"),
        (_markups(RAS, system="IJK"), "coordinateSystem 'IJK'"),
        (_markups(RAS, coordinateUnits="um"), "coordinateUnits 'um'"),
        ({"type": "ClosedCurve", "controlPoints": [{"position": [1, 2]}] * 3},
         "must be \\[x, y, z\\] numbers"),
    ],
)  # fmt: skip
def test_bad_markups_files_are_named_in_one_line(tmp_path, markup, message):
    with pytest.raises(InputError, match=message):
        load_polygon(_write(tmp_path, markup))
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"markups": {"type": "ClosedCurve"}}))
    with pytest.raises(InputError, match="must be a list of objects"):
        load_polygon(path)


@pytest.mark.parametrize(
    ("text", "name"),
    [
        ("10,-20\n14,-18\n12,-14\n8,-15\n", "p.csv"),
        ("x,y\n10,-20\n14,-18\n# a comment\n12,-14\n8,-15\n", "p.csv"),
        ('"x_mm";"y_mm"\n10;-20\n14;-18\n12;-14\n8;-15\n', "p.csv"),
        ("10\t-20\n14\t-18\n\n12\t-14\n8\t-15\n", "p.tsv"),
        ("\ufeffx y\n10 -20\n14 -18\n12 -14\n8 -15\n", "p.txt"),
    ],
)
def test_a_text_table_is_the_same_polygon_as_its_json(tmp_path, text, name):
    """Spreadsheet and tracing-tool exports: one point a line, any separator."""
    (tmp_path / name).write_text(text, encoding="utf-8")
    (tmp_path / "p.json").write_text(json.dumps(RAS[:, :2].tolist()))
    assert_allclose(
        load_polygon(tmp_path / name), load_polygon(tmp_path / "p.json"), atol=0
    )


def test_a_text_table_in_pixels_is_placed_by_the_affine(tmp_path):
    affine = np.diag([0.5, 0.25, 1.0, 1.0])
    affine[:3, 3] = [3.0, 4.0, 0.0]
    (tmp_path / "px.csv").write_text("column,row\n0,0\n4,0\n4,8\n")
    (tmp_path / "px.json").write_text(
        json.dumps({"points": [[0, 0], [4, 0], [4, 8]], "units": "pixels"})
    )
    assert_allclose(
        load_polygon(tmp_path / "px.csv", affine=affine),
        load_polygon(tmp_path / "px.json", affine=affine),
    )


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("x,y\n1,2\nthree,4\n5,6\n", "line 3: 'three,4' is not two or three numbers"),
        ("a,b\n1,2\n3,4\n5,6\n", "line 1"),
        ("1,2\n3,4\n", "3 to"),
        ("1,2\n3,4,5\n6,7\n", "all of one length"),
        ("1,2\nnan,4\n5,6\n", "finite"),
    ],
)
def test_bad_text_tables_are_named_in_one_line(tmp_path, text, message):
    (tmp_path / "bad.csv").write_text(text)
    with pytest.raises(InputError, match=message):
        load_polygon(tmp_path / "bad.csv")
