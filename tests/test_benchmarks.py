"""The benchmarks that reach private helpers run, so that a rename cannot rot them.

``benchmarks/`` prints tables and is run by ``make bench``, not by the test
suite; the pieces that call the library's private functions (and keep an
earlier implementation as their baseline) are run here at their ``quick``
size, their results checked, their timings not.
"""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))


@pytest.mark.slow
def test_force_rows_compare_each_piece_with_its_baseline():
    from bench_tracking import force_rows, force_table

    rows = force_rows(quick=True)
    assert [r["case"].split(", ", 1)[1].split(" ")[0] for r in rows] == [
        "edge",
        "edge",
        "patch",
        "modal",
    ]
    edge_map, edge, patch, modal = (r["difference"] for r in rows)
    assert edge_map == 0.0  # the same edge points to the bit
    assert edge < 1e-12  # the same sums, another order
    assert patch < 0.05  # half the samples and float32, by design
    assert modal < 1e-4  # the float32 Gram
    assert all(r["earlier_ms"] > 0 and r["now_ms"] > 0 for r in rows)
    assert force_table(rows).count("\n") == len(rows) + 1


@pytest.mark.slow
def test_auto_rows_score_both_presets_on_every_clip(monkeypatch):
    import bench_echo

    # the real clip's two tracks at the quick size, one phantom case
    monkeypatch.setattr(bench_echo, "AUTO_PHANTOMS", bench_echo.AUTO_PHANTOMS[:1])
    rows = bench_echo.auto_rows(quick=True)
    assert [r["preset"] for r in rows] == ["echo (auto)", "phantom"] * 2
    for r in rows:
        assert 0.0 <= r["min_dice"] <= r["median_dice"] <= 1.0
    real_echo, real_edges, phantom_echo, _ = rows
    # the quick real clip (32 frames) holds the first beat: the edges alone
    # are already lost there, the echo preset is not
    assert real_echo["min_dice"] > 0.85 > real_edges["min_dice"]
    assert phantom_echo["min_dice"] > 0.9
    assert bench_echo.auto_table(rows).count("\n") == len(rows) + 1


def test_tracing_offset_rows_sample_both_sides_of_the_manual_contours():
    """The region statistics along the manual contours (private helpers)."""
    import bench_echo

    rows = bench_echo.tracing_offset_rows(quick=True)
    assert [r["frame"] for r in rows] == [22, 30]
    for r in rows:
        assert r["blood"][0] < r["wall"][0]  # a dark cavity
        inside = [r["blood_like"][d] for d in (-3, -2, -1)]
        outside = [r["blood_like"][d] for d in (1, 2, 3)]
        assert min(inside) > max(outside)  # blood inside, wall outside
    assert bench_echo.tracing_offset_table(rows).count("\n") == len(rows) + 1


def test_apical_rows_split_the_fac_at_the_long_axis():
    """The apical third against the rest (private helpers, the first beat)."""
    import bench_echo

    rows = bench_echo.apical_rows(quick=True)
    assert [r["beat"] for r in rows] == [bench_echo.BEATS[0]]
    (r,) = rows
    assert 60 < r["long_axis_mm"] < 100  # an adult's end-diastolic LV
    # where the walls sweep the image changes more than in still blood
    assert r["swept_change_rest"] > 3 * r["blood_change"]
    # the pixel FAC of the manual contours is the polygons' (bench_echo._score)
    contours = {c["frame"]: c["points_mm"] for c in bench_echo.manual_contours()}
    ed, es = r["beat"]
    polygon = 100 * (
        1 - bench_echo._area(contours[es]) / bench_echo._area(contours[ed])
    )
    assert abs(r["fac_whole"][0] - polygon) < 1.0
    # the base and mid segments lose less of their area than the whole
    assert r["fac_without_apical"][0] < r["fac_whole"][0]
    assert bench_echo.apical_table(rows).count("\n") == len(rows) + 1


def test_the_random_variants_are_fixed_valid_and_varied():
    """``random_variants`` draws the same cases every run, each a valid phantom."""
    from bench_tracking import random_variants

    from modalmotion.imaging import HeartPhantom

    cases = random_variants()
    assert cases == random_variants()  # a fixed seed
    assert len(cases) == 14
    assert [seed for _, _, seed, _ in cases] == list(range(100, 114))
    for _, params, _, extra in cases:
        HeartPhantom(**params)  # valid parameters
        assert extra.get("valve_plane", False) == params.get("atrium", False)
    carried = sum(bool(p.get("atrium")) for _, p, _, _ in cases)
    assert 0 < carried < len(cases)
    edv = [p["edv_ml"] for _, p, _, _ in cases]
    assert 60 <= min(edv)
    assert max(edv) <= 220
    assert len(set(edv)) > len(cases) // 2
    assert all(0.25 <= p["ef"] <= 0.75 for _, p, _, _ in cases)
    # the second draw: other cases, phantom seeds of their own
    second = random_variants(24, seed=2031, first=5100)
    assert [seed for _, _, seed, _ in second] == list(range(5100, 5124))
    assert [c[1] for c in second[:14]] != [c[1] for c in cases]
    third = random_variants(30, seed=2032, first=6100)
    with_valve = [c for c in third if c[3].get("valve_plane")]
    assert len(with_valve) >= 12  # carried_valve_rows takes the first 12


def test_the_base_cases_all_carry_their_valve_plane():
    """``base_cases``: every draw's carried variants, each seed once, none without."""
    from bench_tracking import BASE_DRAWS, base_cases

    cases = base_cases()
    assert all(extra["valve_plane"] for *_, extra in cases)
    assert all(params.get("atrium") for _, params, _, _ in cases)
    seeds = [seed for _, _, seed, _ in cases]
    assert len(seeds) == len(set(seeds))
    for name, *_ in BASE_DRAWS:  # every draw has some
        assert any(case.startswith(name) for case, *_ in cases)
    assert len(base_cases(quick=True)) == len(BASE_DRAWS) + 1


def test_the_turned_grid_keeps_the_world():
    """``on_turned_grid`` resamples in world mm: a linear field, a sphere.

    Trilinear interpolation reproduces a linear function exactly, so the
    turned copy of ``f(x) = g . x + c`` (world mm) holds ``f`` at its own
    voxel centres; a ball's mask stays the ball.
    """
    import numpy as np
    from bench_tracking import on_turned_grid

    affine = np.diag([1.5, 1.5, 1.5, 1.0])
    affine[:3, 3] = [-30.0, -20.0, -25.0]
    ijk = np.stack(np.indices((40, 40, 40)), -1).reshape(-1, 3)
    world = ijk @ affine[:3, :3].T + affine[:3, 3]
    g, c = np.array([0.3, -0.7, 0.2]), 5.0
    field = (world @ g + c).reshape(40, 40, 40)
    centre = world.mean(axis=0)
    ball = (np.linalg.norm(world - centre, axis=1) < 15.0).reshape(40, 40, 40)
    frames, turned, mask = on_turned_grid(
        np.stack([field, 2 * field], -1), affine, ball, (35, -20, 50), (1.2, 1.2, 2.4)
    )
    assert not np.allclose(turned[:3, :3], np.diag(np.diag(turned[:3, :3])))
    new_ijk = np.stack(np.indices(mask.shape), -1).reshape(-1, 3)
    new_world = new_ijk @ turned[:3, :3].T + turned[:3, 3]
    # where the turned voxels fall inside the first grid (its corners reach
    # past it: edge values there)
    old_ijk = np.linalg.solve(affine[:3, :3], (new_world - affine[:3, 3]).T).T
    inside = np.all((old_ijk >= 0) & (old_ijk <= 39), axis=1)
    assert inside.mean() > 0.8
    values = frames[..., 0].ravel()
    np.testing.assert_allclose(values[inside], (new_world @ g + c)[inside], atol=1e-9)
    np.testing.assert_allclose(frames[..., 1], 2 * frames[..., 0], atol=1e-9)
    r = np.linalg.norm(new_world - centre, axis=1).reshape(mask.shape)
    assert mask[r < 15.0 - 2.4].all()
    assert not mask[r > 15.0 + 2.4].any()


@pytest.mark.slow
def test_an_apex_lost_in_one_frame_is_refitted_from_a_coarser_level():
    """The turned-grid variant whose apex rises 6 mm from frame 0 to frame 1.

    Its first refit (from 4.8 mm voxels) was off the edges too and the apex
    stayed on the wall's outer side (worst mean 3.3 voxels, 8 frames
    flagged); still flagged, the frame is refitted once more from one level
    coarser (9.6 mm), and every frame meets the targets.
    """
    from bench_tracking import _against_truth, _run, on_turned_grid

    from modalmotion.imaging import HeartPhantom, heart_phantom, sphere_from_mask
    from modalmotion.imaging.pipeline import TrackingSettings

    p = HeartPhantom(atrium=True, apex_recession=10.0, breathing=5.0)
    images, affine, mask0, truth = heart_phantom(frames=10, rng=128, params=p, size=96)
    frames, turned, mask = on_turned_grid(  # the first three of 10 frames a cycle
        images[..., :3], affine, mask0, (20.0, 30.0, -15.0), (1.2, 1.2, 2.4)
    )
    reference = sphere_from_mask(mask, turned, valve_plane=True)
    out = _run(frames, turned, reference, TrackingSettings())
    scores = _against_truth(out, turned, truth, p)
    assert scores["worst_mean_voxels"] <= 0.4, scores
    assert scores["worst_p95_voxels"] <= 1.2, scores
    assert out[1].refitted
    assert not any(f.quality.flagged for f in out)


def test_the_noise_variants_change_the_clip_by_their_level_and_repeat():
    """``Variant(noise=e, seed=s)``: frames times ``1 + e n``, the same for a seed."""
    import bench_echo
    import numpy as np

    class Clip:  # what Variant reads of a sequence
        spacing = (0.5, 0.5, 1.0)
        shape = (40, 30, 1)
        affine = np.diag([0.5, 0.5, 1.0, 1.0])
        valid = None

    frame = np.full((40, 30, 1), 100.0)
    first, again, other = (
        bench_echo.Variant(Clip(), noise=1e-2, seed=s).image(frame) for s in (1, 1, 2)
    )
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first, other)
    relative = first / frame - 1.0
    assert abs(relative.std() - 1e-2) < 1e-3
    assert abs(relative.mean()) < 1e-3
    assert bench_echo.NOISE_VARIANTS[0][0].startswith("as read")


@pytest.mark.slow
def test_term_pull_rows_evaluate_every_term_at_both_contours():
    """The echo preset's terms kept from its fits (a private loop, wrapped)."""
    import bench_echo
    import numpy as np

    rows = bench_echo.term_pull_rows(quick=True)
    assert [r["frame"] for r in rows] == [22, 30]
    for r in rows:
        for where in ("tracked", "manual"):
            assert list(r[where]) == list(bench_echo.TERM_NAMES)
            assert np.all(np.isfinite(list(r[where].values())))
    # the same terms at two places: the edge map's pull differs between them
    assert rows[0]["tracked"]["edges"] != rows[0]["manual"]["edges"]
    assert bench_echo.term_pull_table(rows).count("\n") == len(rows) + 1


def test_the_random_echo_phantoms_are_fixed_valid_and_varied():
    """``bench_echo.random_phantoms``: the same draw every run, every case renders."""
    from bench_echo import random_phantoms

    cases = random_phantoms()
    assert [c[0] for c in cases] == [c[0] for c in random_phantoms()]
    assert [c[3] for c in cases] == list(range(900, 910))
    assert len({c[1].edv_ml for c in cases}) > 5
    assert all(c[1].atrium for c in cases)
    assert all(0.4 <= c[2]["pixel"] <= 0.8 for c in cases)
    assert 0 < sum(c[1].papillary for c in cases) < len(cases)


def test_the_turned_refit_rows_run_each_case_off_then_on(monkeypatch):
    """``turned_refit_rows``: the threshold past 1 (off), then the default; restored."""
    import bench_tracking

    import modalmotion.imaging.pipeline as pipeline

    seen = []

    def fake(*, cases):
        seen.append(pipeline.TURNED_REFIT)
        return [
            {
                "case": c[0],
                "worst_mean_voxels": 0.2,
                "worst_p95_voxels": 0.5 if seen[-1] < 1 else 3.0,
                "ef_percent": 50.0,
                "true_ef_percent": 50.0,
            }
            for c in cases
        ]

    monkeypatch.setattr(bench_tracking, "unseen_rows", fake)
    default = pipeline.TURNED_REFIT
    rows = bench_tracking.turned_refit_rows(quick=True)
    assert seen == [float("inf"), default]
    assert pipeline.TURNED_REFIT == default
    assert [r["turned_refit"] for r in rows] == [False] * 3 + [True] * 3
    table = bench_tracking.turned_refit_table(rows)
    assert "| **targets met** | 0 of 3 | 3 of 3 | |" in table


def test_search_rows_compare_the_threshold_search_with_the_heap(monkeypatch):
    import bench_modes

    monkeypatch.setattr(bench_modes, "SEARCH_COUNTS", (1, 7, 300))
    rows = bench_modes.search_rows(quick=True)
    assert len(rows) == 3 * len(bench_modes.SEARCH_CASES)
    assert all(r["same"] for r in rows)  # the same modes as the heap found
    assert all(r["ours_s"] > 0 and r["heap_s"] > 0 for r in rows)
    assert bench_modes.search_table(rows).count("\n") == len(rows) + 1


def test_block_variants_average_pixels_and_keep_the_world():
    """``Variant(block=b)``: b x b pixel means, the affine's pixel b times, centred."""
    import bench_echo
    import numpy as np

    class Clip:
        spacing = (0.5, 0.5, 1.0)
        shape = (7, 6, 1)
        affine = np.diag([0.5, 0.5, 1.0, 1.0])
        valid = np.ones((7, 6, 1), bool)

    frame = np.arange(42.0).reshape(7, 6, 1)
    v = bench_echo.Variant(Clip(), block=3)
    out = v.image(frame)
    assert out.shape == (2, 2, 1)
    assert out[0, 0, 0] == frame[:3, :3, 0].mean()
    # coarse pixel 0's centre is fine pixel 1's: the block's middle, in mm
    np.testing.assert_allclose(v.affine @ [0, 0, 0, 1], [0.5, 0.5, 0, 1])
    np.testing.assert_allclose(np.diag(v.affine)[:2], [1.5, 1.5])
    assert v.valid.shape == (2, 2, 1)
    assert v.valid.all()
    names = [name for name, _ in bench_echo.PIXEL_VARIANTS]
    assert names[0] == "as read"
    assert names[1] == "2 x 2 pixels averaged (1.02 mm)"


def test_the_spread_table_gives_medians_ranges_and_counts():
    """``spread_table``: one row a smoothing, the draws' medians and ranges."""
    import bench_echo

    rows = [
        {
            "smoothing": "0.5 mm",
            "min_dice": [0.879, 0.881, 0.883],
            "max_area": [9.8, 10.5, 11.4],
            "fac": [[35.1, 52.0, 37.6], [36.2, 52.1, 39.0], [37.3, 53.9, 42.0]],
        }
    ]
    (line,) = bench_echo.spread_table(rows).splitlines()[2:]
    assert line == (
        "| 0.5 mm | 0.881 (0.879-0.883) | 2 of 3 | 10.5 (9.8-11.4) "
        "| 36.2 (35.1-37.3) / 52.1 (52.0-53.9) / 39.0 (37.6-42.0) |"
    )
