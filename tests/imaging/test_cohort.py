"""The cohort's modal description against direct computations on synthetic motions."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from modalmotion.core import Lattice
from modalmotion.errors import InputError
from modalmotion.imaging.cohort import cohort_model, normalised_cycle, shape_sizes
from modalmotion.imaging.surface import _world_reference

GRID = (12, 24)


def _ellipsoid(a, c):
    """Nodes of a closed prolate spheroid on the 12x24 ring lattice (apex first)."""
    n0, n1 = GRID
    theta = np.pi * (np.arange(n0) + 0.5) / n0  # ring polar angles
    psi = 2 * np.pi * np.arange(n1) / n1
    th, ps = np.meshgrid(theta, psi, indexing="ij")
    x = np.stack(
        [a * np.sin(th) * np.cos(ps), a * np.sin(th) * np.sin(ps), -c * np.cos(th)], -1
    )
    return x.reshape(-1, 3)


def _contraction(phase):
    """0 at ED (phase 0), 1 at ES (phase 0.5), smooth and periodic."""
    return 0.5 * (1 - np.cos(2 * np.pi * phase))


def _subject(ef_like, *, frames=16, size=1.0, shift=(0, 0, 0), start=0.0, twist=0.0):
    """Trajectories (T, N, 3): radial and axial contraction scaled by ef_like."""
    phase = (start + np.arange(frames) / frames) % 1.0
    out = []
    for p in phase:
        e = _contraction(p)
        x = _ellipsoid(25 * (1 - 0.3 * ef_like * e), 40 * (1 - 0.15 * ef_like * e))
        ang = np.deg2rad(twist * e) * (x[:, 2] + 40) / 80
        rot = np.stack(
            [
                x[:, 0] * np.cos(ang) - x[:, 1] * np.sin(ang),
                x[:, 0] * np.sin(ang) + x[:, 1] * np.cos(ang),
                x[:, 2],
            ],
            -1,
        )
        out.append(size * rot + np.asarray(shift))
    return np.array(out), np.arange(frames) * 0.05


def test_shape_sizes_volume_of_an_ellipsoid_and_area_of_a_circle():
    x = _ellipsoid(20.0, 30.0)[None]
    exact = 4 / 3 * np.pi * 20 * 20 * 30 / 1e3
    assert shape_sizes(x, GRID)[0] == pytest.approx(exact, rel=0.03)
    t = 2 * np.pi * np.arange(256) / 256
    circle = np.stack([10 * np.cos(t), 10 * np.sin(t), np.zeros_like(t)], -1)[None]
    assert shape_sizes(circle, (256,))[0] == pytest.approx(np.pi * 100, rel=1e-3)


def test_normalised_cycle_puts_end_diastole_first_whatever_the_first_frame():
    x, t = _subject(1.0, frames=20)
    sizes = shape_sizes(x, GRID)
    ref, period = normalised_cycle(x, t, sizes, phases=20)
    assert period == pytest.approx(1.0)
    np.testing.assert_allclose(ref, x, atol=1e-5)  # already ED first, same phases
    # a clip starting at a quarter of the cycle: the same cycle comes back
    y, _ = _subject(1.0, frames=20, start=0.25)
    got, _ = normalised_cycle(y, t, shape_sizes(y, GRID), phases=20)
    np.testing.assert_allclose(got, x, atol=1e-5)


def test_normalised_cycle_of_several_beats_takes_the_first_complete_beat():
    x, _ = _subject(1.0, frames=20)
    clip = np.concatenate([x[5:], x, x, x[:3]])  # starts mid-beat, 2.9 beats
    t = np.arange(len(clip)) * 0.05
    got, period = normalised_cycle(clip, t, shape_sizes(clip, GRID), phases=20)
    assert period == pytest.approx(1.0, abs=0.051)
    np.testing.assert_allclose(got, x, atol=0.05 * np.abs(x).max())


def _cohort(efs, **kw):
    subjects = [_subject(e, **kw) for e in efs]
    return [s[0] for s in subjects], [s[1] for s in subjects]


def test_first_mode_of_variation_follows_contraction_and_mean_is_the_mean():
    rng = np.random.default_rng(3)
    efs = np.linspace(0.3, 1.0, 8)
    nodes, times = [], []
    for e in efs:  # sizes, positions and twist vary independently of contraction
        x, t = _subject(
            e,
            size=rng.uniform(0.8, 1.3),
            shift=rng.uniform(-20, 20, 3),
            twist=rng.uniform(0, 4),
        )
        nodes.append(x)
        times.append(t)
    ids = [f"s{i}" for i in range(len(efs))]
    model = cohort_model(ids, nodes, times, GRID, n_modes=40, phases=16)
    r = np.corrcoef(model.scores[:, 0], efs)[0, 1]
    assert abs(r) > 0.99
    assert model.explained[0] > 0.9
    # the mean motion's amplitudes are the mean of the subjects' amplitudes
    np.testing.assert_allclose(model.mean, model.amplitudes.mean(axis=0), atol=1e-12)
    # PCA against the eigenvalues of the explicit covariance matrix
    flat = model.amplitudes.reshape(len(ids), -1)
    eig = np.sort(np.linalg.eigvalsh(np.cov(flat.T)))[::-1][: len(model.variances)]
    np.testing.assert_allclose(model.variances, eig, rtol=1e-8, atol=1e-9 * eig[0])
    # reconstruction from the scores is exact (all K = S - 1 components)
    back = model.mean[None] + np.einsum("sk,kpmc->spmc", model.scores, model.components)
    np.testing.assert_allclose(back, model.amplitudes, atol=1e-9)
    # the mean motion starts at the mean ED shape
    np.testing.assert_allclose(model.motion()[0], model.reference, atol=1e-9)


def test_size_and_position_are_removed_and_kept_with_none():
    nodes, times = _cohort([0.5, 0.7, 0.9])
    big = [nodes[0] * 1.7 + 30.0, nodes[1], nodes[2]]
    a = cohort_model(["a", "b", "c"], nodes, times, GRID, n_modes=20)
    b = cohort_model(["a", "b", "c"], big, times, GRID, n_modes=20)
    # relative to the others, the enlarged subject is shrunk by 1.7
    relative = (b.scales[0] / b.scales[1]) / (a.scales[0] / a.scales[1])
    assert relative == pytest.approx(1 / 1.7, rel=1e-9)
    # once scaled to the cohort's size the first subject's motion is the same
    ratio = a.scales[1] / b.scales[1]
    np.testing.assert_allclose(b.amplitudes[0] * ratio, a.amplitudes[0], atol=1e-8)
    raw = cohort_model(["a", "b", "c"], big, times, GRID, n_modes=20, normalise="none")
    np.testing.assert_allclose(raw.scales, 1.0)
    ratio = np.abs(raw.amplitudes[0]).max() / np.abs(a.amplitudes[0]).max()
    assert ratio == pytest.approx(1.7 * a.scales[0] ** -1, rel=1e-6)


def test_an_odd_motion_is_an_outlier():
    rng = np.random.default_rng(0)
    efs = rng.uniform(0.4, 1.0, 14)
    nodes, times = _cohort(efs)
    odd, t = _subject(0.7, twist=60.0)  # a wildly twisting heart
    model = cohort_model(
        [f"s{i}" for i in range(15)], [*nodes, odd], [*times, t], GRID, n_modes=30
    )
    d = model.distances_mm()
    assert int(np.argmax(d)) == 14
    assert model.outliers()[14]
    assert not model.outliers()[:14].any()


@given(st.permutations(list(range(5))))
def test_subject_order_only_permutes_the_scores(order):
    nodes, times = _cohort([0.4, 0.55, 0.7, 0.85, 1.0], frames=8)
    ids = [f"s{i}" for i in range(5)]
    a = cohort_model(ids, nodes, times, GRID, n_modes=10, phases=8)
    b = cohort_model(
        [ids[i] for i in order],
        [nodes[i] for i in order],
        [times[i] for i in order],
        GRID,
        n_modes=10,
        phases=8,
    )
    np.testing.assert_allclose(b.variances, a.variances, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(b.mean, a.mean, atol=1e-9)
    # component signs are fixed by the largest entry: scores agree up to ties
    np.testing.assert_allclose(
        np.abs(b.scores[:, 0]), np.abs(a.scores[list(order), 0]), atol=1e-6
    )


def test_bad_cohorts_are_refused():
    nodes, times = _cohort([0.5, 0.7, 0.9])
    with pytest.raises(InputError, match="3 subjects or more"):
        cohort_model(["a", "b"], nodes[:2], times[:2], GRID)
    with pytest.raises(InputError, match="not on grid"):
        cohort_model(["a", "b", "c"], [nodes[0][:, :10], *nodes[1:]], times, GRID)
    with pytest.raises(InputError, match="normalise"):
        cohort_model(["a", "b", "c"], nodes, times, GRID, normalise="mm")
    with pytest.raises(InputError, match="n_modes"):
        cohort_model(["a", "b", "c"], nodes, times, GRID, n_modes=10_000)
    # cohort --phases 99999999999 was a MemoryError traceback
    for phases in (1, 99_999_999_999):
        with pytest.raises(InputError, match=rf"phases={phases} must be 2 to 10000"):
            cohort_model(["a", "b", "c"], nodes, times, GRID, phases=phases)


@given(
    st.floats(-0.25, 0.25),
    st.floats(-0.25, 0.25),
    st.sampled_from([1.0, -1.0]),
)
def test_angular_origin_is_the_same_for_long_axes_tilted_either_way(tx, ty, sign):
    # hearts of a cohort tilted a little: the origin must not jump between x and y
    axis = np.array([tx, ty, sign])
    axis /= np.linalg.norm(axis)
    e1 = _world_reference(axis)
    assert abs(e1 @ axis) < 1e-12
    assert e1[0] > 0.95  # x made orthogonal to the axis, never y
    lattice = Lattice.cylinder(*GRID)
    assert lattice.n_nodes == np.prod(GRID)


def test_contours_of_a_2d_cohort_compare_by_fractional_area_change():
    n, frames = 64, 12
    t = 2 * np.pi * np.arange(n) / n
    changes = np.array([0.2, 0.35, 0.5, 0.65])
    nodes, times = [], []
    for k, c in enumerate(changes):
        r = (20 + 3 * k) * np.sqrt(1 - c * _contraction(np.arange(frames) / frames))
        x = np.stack(
            [
                r[:, None] * np.cos(t),
                (r[:, None] * 1.3) * np.sin(t),
                np.zeros((frames, n)),
            ],
            -1,
        )
        nodes.append(x)
        times.append(np.arange(frames) * 0.07)
    model = cohort_model(
        ["a", "b", "c", "d"], nodes, times, (n,), n_modes=16, phases=12
    )
    assert model.lattice.topology == "closed-chain"
    fac = [1 - shape_sizes(x, (n,)).min() / shape_sizes(x, (n,)).max() for x in nodes]
    np.testing.assert_allclose(fac, changes, atol=0.02)
    assert abs(np.corrcoef(model.scores[:, 0], changes)[0, 1]) > 0.99
