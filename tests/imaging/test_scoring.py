"""Scores of outlines against references: closed forms, quadrature, invariances."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.integrate import quad
from scipy.spatial.transform import Rotation

from modalmotion.errors import InputError
from modalmotion.imaging.scoring import fractional_change, score_contour


def circle(r, centre=(0.0, 0.0), n=720):
    t = 2 * np.pi * np.arange(n) / n
    return np.column_stack((centre[0] + r * np.cos(t), centre[1] + r * np.sin(t)))


def test_concentric_circles_match_the_closed_forms():
    s = score_contour(circle(20.0), circle(18.0))
    assert_allclose(s.dice, 2 * 18**2 / (20**2 + 18**2), atol=1e-3)
    assert_allclose(s.area_error_percent, 100 * (20**2 / 18**2 - 1), rtol=1e-4)
    assert_allclose(s.area_mm2, np.pi * 400, rtol=1e-4)
    assert_allclose(s.mean_distance_mm, 2.0, atol=1e-3)
    assert_allclose(s.hausdorff_mm, 2.0, atol=1e-3)


def test_shifted_circles_match_the_lens_area_and_a_quadrature():
    r, d = 20.0, 3.0
    s = score_contour(circle(r), circle(r, (d, 0.0)))
    half = math.acos(d / (2 * r))
    lens = 2 * r * r * half - 0.5 * d * math.sqrt(4 * r * r - d * d)
    assert_allclose(s.dice, lens / (math.pi * r * r), atol=1e-3)

    # from a point of one circle to the other: |distance to its centre - r|
    def gap(theta):
        return abs(math.hypot(r * math.cos(theta) - d, r * math.sin(theta)) - r)

    mean = quad(gap, 0.0, 2 * np.pi, limit=200)[0] / (2 * np.pi)
    assert_allclose(s.mean_distance_mm, mean, atol=2e-3)
    assert_allclose(s.hausdorff_mm, d, atol=1e-3)
    assert abs(s.area_error_percent) < 1e-9


def test_a_far_vertex_is_the_hausdorff_distance():
    square = np.array([[0, 0], [10, 0], [10, 10], [0, 10]], float)
    spike = np.array([[0, 0], [10, 0], [10, 10], [5, 16], [0, 10]], float)
    s = score_contour(spike, square)
    assert_allclose(s.hausdorff_mm, 6.0, atol=1e-9)
    assert_allclose(s.area_mm2, 130.0)
    assert_allclose(s.dice, 200 / 230, atol=2e-3)


@settings(max_examples=25, deadline=None)
@given(
    angles=st.lists(st.floats(-np.pi, np.pi), min_size=3, max_size=3),
    shift=st.lists(st.floats(-500, 500), min_size=3, max_size=3),
    offset=st.floats(0.0, 6.0),
    start=st.integers(0, 99),
)
def test_the_scores_follow_the_outlines_not_the_frame_nor_the_order(
    angles, shift, offset, start
):
    a = circle(15.0, n=100) * [1.0, 1.3]
    b = circle(14.0, (offset, 1.0), n=80)
    plain = score_contour(a, b)
    turn = Rotation.from_euler("xyz", angles)

    def moved(p):
        return turn.apply(np.column_stack((p, np.zeros(len(p))))) + shift

    # both in a plane anywhere in the world, the traced one from another
    # vertex and the other way round
    there = score_contour(moved(a), np.roll(moved(b), start, axis=0)[::-1])
    for name in ("dice", "mean_distance_mm", "hausdorff_mm"):
        assert_allclose(getattr(there, name), getattr(plain, name), atol=2e-3)
    assert_allclose(there.area_error_percent, plain.area_error_percent, atol=1e-6)
    # symmetric figures
    back = score_contour(b, a)
    for name in ("dice", "mean_distance_mm", "hausdorff_mm"):
        assert_allclose(getattr(back, name), getattr(plain, name), atol=2e-3)


def test_xy_points_are_placed_on_an_oblique_plane():
    normal = np.array([0.0, 0.6, 0.8])
    e1, e2 = np.array([1.0, 0.0, 0.0]), np.cross(normal, [1.0, 0.0, 0.0])
    a = circle(20.0)
    tracked = a[:, :1] * e1 + a[:, 1:] * e2 + [5.0, 2.0, 40.0]
    reference = circle(18.0)
    traced = reference[:, :1] * e1 + reference[:, 1:] * e2 + [5.0, 2.0, 40.0]
    s3 = score_contour(tracked, traced)
    s2 = score_contour(tracked, traced[:, :2])  # z from the plane
    assert_allclose(s3.dice, 2 * 18**2 / (20**2 + 18**2), atol=1e-3)
    assert_allclose(s2.dice, s3.dice, atol=1e-9)


def test_bad_outlines_get_one_line():
    a = circle(10.0)
    lifted = np.column_stack((circle(9.0), np.full(720, 2.5)))
    with pytest.raises(InputError, match=r"2\.5 mm off the tracked contour's plane"):
        score_contour(a, lifted)
    with pytest.raises(InputError, match="on a line"):
        score_contour(a, np.column_stack((np.arange(5.0), np.arange(5.0))))
    with pytest.raises(InputError, match="NaN"):
        score_contour(a, [[0, 0], [1, np.nan], [1, 1]])
    with pytest.raises(InputError, match="must be"):
        score_contour(a, [[0, 0], [1, 1]])
    with pytest.raises(InputError, match="beyond 1e"):
        score_contour(a, [[1e308, 1e308], [-1e308, 1e308], [0, -1e308]])
    upright = np.column_stack((a[:, 0], np.zeros(720), a[:, 1]))  # x-z plane
    with pytest.raises(InputError, match="nearly parallel to world z"):
        score_contour(upright, circle(9.0))


def test_fractional_change():
    assert_allclose(fractional_change(100.0, 53.0), 47.0)
    with pytest.raises(InputError, match="must be > 0"):
        fractional_change(0.0, 1.0)


def test_an_outline_against_its_image_mask_matches_the_outline_against_the_circle():
    from modalmotion.imaging.scoring import score_contour_on_mask

    pixel = 0.25
    affine = np.diag([pixel, pixel, 1.0, 1.0])
    centre = np.array([30.0, 30.0])
    world = np.indices((240, 240)).transpose(1, 2, 0) * pixel
    disc = np.hypot(*(world - centre).transpose(2, 0, 1)) < 18.0
    tracked = circle(20.0, tuple(centre))
    on_mask = score_contour_on_mask(tracked, disc, affine)
    exact = score_contour(tracked, circle(18.0, tuple(centre)))
    assert_allclose(on_mask.dice, exact.dice, atol=0.01)
    assert_allclose(on_mask.mean_distance_mm, exact.mean_distance_mm, atol=pixel)
    assert_allclose(on_mask.hausdorff_mm, exact.hausdorff_mm, atol=2 * pixel)
    assert_allclose(on_mask.reference_area_mm2, disc.sum() * pixel**2)
    assert_allclose(on_mask.area_mm2, exact.area_mm2)
    with pytest.raises(InputError, match="is empty"):
        score_contour_on_mask(tracked, np.zeros_like(disc), affine)
    with pytest.raises(InputError, match="same image"):
        score_contour_on_mask(tracked + 500.0, disc, affine)
    with pytest.raises(InputError, match="is a volume"):
        score_contour_on_mask(tracked, np.ones((4, 4, 3), bool), np.eye(4))


def test_a_track_is_scored_frame_by_frame_and_beat_by_beat_from_any_outlines():
    """score_track: score_contour at each traced frame, each beat's FAC from the areas.

    References are duck-typed (a named tuple here, not io's class); beats are
    paired by their numbers where given, else each ES with the ED before it.
    """
    from collections import namedtuple

    from modalmotion.imaging.scoring import score_track

    traced = namedtuple("traced", "frame points phase beat")
    radii = [20.0, 21.0, 15.0, 20.5, 14.0]  # tracked frames 3..7
    flat = [np.column_stack([circle(r, n=256), np.zeros(256)]) for r in radii]
    nodes = np.stack(flat)
    manual = {4: 22.0, 5: 16.0, 6: 21.0, 7: 14.5}
    phases = {4: "ED", 5: "ES", 6: "ED", 7: "ES"}
    refs = [traced(t, circle(r), phases[t], None) for t, r in manual.items()]
    out = score_track(nodes, refs, first_frame=3)
    assert [r["frame"] for r in out["frames"]] == [4, 5, 6, 7]
    for row, t in zip(out["frames"], manual, strict=True):
        direct = score_contour(nodes[t - 3], circle(manual[t])).as_dict()
        assert {k: row[k] for k in direct} == direct
    fac = [(b["fac_percent"], b["reference_fac_percent"]) for b in out["beats"]]
    # closed forms: areas of the circles (polygon areas within 1e-4)
    expect = [
        (100 * (1 - (15 / 21) ** 2), 100 * (1 - (16 / 22) ** 2)),
        (100 * (1 - (14 / 20.5) ** 2), 100 * (1 - (14.5 / 21) ** 2)),
    ]
    assert_allclose(fac, expect, atol=0.05)
    assert_allclose(
        out["max_fac_difference_points"],
        max(abs(a - b) for a, b in expect),
        atol=0.05,
    )
    assert out["min_dice"] == min(r["dice"] for r in out["frames"])
    # numbered beats pair across frames; an ED without its ES is no beat
    numbered = [traced(4, circle(22.0), "ED", 1), traced(7, circle(14.5), "ES", 1)]
    numbered.append(traced(6, circle(21.0), "ED", 2))
    beats = score_track(nodes, numbered, first_frame=3)["beats"]
    assert [(b["beat"], b["ed_frame"], b["es_frame"]) for b in beats] == [(1, 4, 7)]
    with pytest.raises(InputError, match="frame 9 was not tracked"):
        score_track(nodes, [traced(9, circle(20.0), "ED", None)], first_frame=3)
    with pytest.raises(InputError, match="no traced frame"):
        score_track(nodes, [])


def test_a_reference_outline_that_crosses_itself_is_refused():
    """A figure of eight of unequal lobes: refused, not scored.

    Its area is the lobes' difference, which was scored as if it were the
    outline's.
    """
    square = np.array([[0, 0], [20, 0], [20, 20], [0, 20]], float)
    eight = np.array([[0, 0], [20, 10], [20, 0], [0, 20]], float)  # two triangles
    eight = np.vstack((eight, [[-10, 25], [-10, -5]]))  # one lobe larger
    with pytest.raises(InputError, match="reference outline crosses itself"):
        score_contour(square, eight)
    assert score_contour(square, square * 0.9 + 1.0).dice > 0.85  # in order: scored
