"""Embedded modes against the lattice's own vectors, least squares and numeric_modes."""

import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import given
from hypothesis import strategies as st

from modalmotion.core import Lattice, numeric_modes
from modalmotion.core.embedded import EmbeddedModes, axis_factors
from modalmotion.core.modes import axis_vectors
from modalmotion.errors import InputError


def _nodes(lattice, origin, size):
    """World positions of the lattice nodes in the box, C order."""
    h = np.asarray(size) / np.asarray(lattice.shape)
    axes = [
        origin[a] + h[a] * (np.arange(n) + 0.5) for a, n in enumerate(lattice.shape)
    ]
    return np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)


@given(st.integers(1, 9), st.booleans())
def test_axis_factors_at_the_nodes_are_the_axis_vectors(n, closed):
    k = np.arange(n)
    s = np.arange(n) + 0.5
    np.testing.assert_allclose(
        axis_factors(n, k, s, closed=closed), axis_vectors(n, k, closed=closed),
        atol=1e-12,
    )  # fmt: skip


@pytest.mark.parametrize(
    "closed", [(False, False, False), (False, True, False), (True, True, True)]
)
def test_at_the_nodes_they_equal_the_lattice_modes(closed):
    lattice = Lattice.volume(
        5, 6, 4, closed=closed, stiffness=(1.0, 2.0, 0.5), mass=2.0
    )
    modes = lattice.lowest_modes(40)
    origin, size = np.array([-10.0, 3.0, 7.0]), np.array([20.0, 9.0, 12.0])
    emb = EmbeddedModes(modes, origin, size)
    x = _nodes(lattice, origin, size)
    np.testing.assert_allclose(emb.evaluate(x), modes.vectors, atol=1e-12)
    q = np.random.default_rng(0).standard_normal((40, 3))
    np.testing.assert_allclose(emb.reconstruct(x, q), modes.reconstruct(q), atol=1e-11)
    u = modes.reconstruct(q)
    np.testing.assert_allclose(
        emb.project(x, u, weights=np.full(len(x), 2.0)), q, atol=1e-9
    )
    np.testing.assert_allclose(emb.omega2, modes.omega2)


def test_a_box_shaped_object_deforms_with_its_own_lattices_modes():
    # points on a 12x8x6 grid filling the box: the modes of the object's own lattice
    own = Lattice.volume(12, 8, 6, closed=False)
    origin, size = np.zeros(3), np.array([60.0, 40.0, 30.0])
    x = _nodes(own, origin, size)
    emb = EmbeddedModes(own.lowest_modes(30), origin, size)
    np.testing.assert_allclose(
        emb.evaluate(x), own.lowest_modes(30).vectors, atol=1e-12
    )


def test_between_nodes_the_modes_are_the_smooth_continuation():
    lattice = Lattice.volume(6, 5, 4, closed=(False, True, False))
    emb = EmbeddedModes(
        lattice.lowest_modes(12), np.zeros(3), np.array([6.0, 5.0, 4.0])
    )
    rng = np.random.default_rng(1)
    x = rng.uniform(0, 1, (200, 3)) * emb.size
    phi = emb.evaluate(x)
    # the product of cosines, written out for each mode
    for j, (k0, k1, k2) in enumerate(emb.wavenumbers):
        f0 = np.cos(np.pi * k0 * x[:, 0] / 6) * (
            1 / np.sqrt(6) if k0 == 0 else np.sqrt(2 / 6)
        )
        jj = (k1 + 1) // 2
        if k1 == 0:
            f1 = np.full(len(x), 1 / np.sqrt(5))
        elif k1 % 2 == 1:
            f1 = np.sqrt(2 / 5) * np.cos(2 * np.pi * jj * (x[:, 1] - 0.5) / 5)
        else:
            f1 = np.sqrt(2 / 5) * np.sin(2 * np.pi * jj * (x[:, 1] - 0.5) / 5)
        f2 = np.cos(np.pi * k2 * x[:, 2] / 4) * (
            1 / np.sqrt(4) if k2 == 0 else np.sqrt(2 / 4)
        )
        np.testing.assert_allclose(phi[:, j], f0 * f1 * f2, atol=1e-12)
    # smooth: the closed axis is periodic over the box
    a = x.copy()
    b = x.copy()
    b[:, 1] += 5.0
    np.testing.assert_allclose(emb.evaluate(a), emb.evaluate(b), atol=1e-12)


def test_least_squares_projection_recovers_a_field_in_the_span_at_random_points():
    rng = np.random.default_rng(2)
    x = rng.normal(size=(3000, 3)) * [30, 20, 10]
    emb = EmbeddedModes.around(x, 25, nodes=10)
    q = rng.standard_normal((25, 3))
    u = emb.reconstruct(x, q, chunk=777)  # chunks must not matter
    np.testing.assert_allclose(u, emb.evaluate(x) @ q, atol=1e-12)
    np.testing.assert_allclose(emb.project(x, u), q, atol=1e-8)
    # against numpy's least squares on the dense matrix, with noise and weights
    noisy = u + rng.normal(scale=0.1, size=u.shape)
    w = rng.uniform(0.5, 2.0, len(x))
    ref = np.linalg.lstsq(
        emb.evaluate(x) * np.sqrt(w)[:, None], noisy * np.sqrt(w)[:, None], rcond=None
    )[0]
    np.testing.assert_allclose(emb.project(x, noisy, weights=w), ref, atol=1e-8)
    gram = emb.gram(x, weights=w)
    np.testing.assert_allclose(
        gram, emb.evaluate(x).T @ (w[:, None] * emb.evaluate(x)), atol=1e-9
    )


def test_points_on_a_plane_get_the_minimum_norm_solution():
    rng = np.random.default_rng(3)
    x = np.column_stack(
        [rng.uniform(0, 10, 500), rng.uniform(0, 10, 500), np.full(500, 5.0)]
    )
    x[0, 2], x[1, 2] = 0.0, 10.0  # a box of some height around the plane
    emb = EmbeddedModes.around(x, 20, nodes=6)
    u = rng.normal(size=(500, 3))
    q = emb.project(x, u)
    assert np.all(np.isfinite(q))
    ref = np.linalg.lstsq(emb.evaluate(x), u, rcond=1e-10)[0]
    np.testing.assert_allclose(emb.evaluate(x) @ q, emb.evaluate(x) @ ref, atol=1e-6)


def test_lowest_frequencies_against_numeric_modes_of_a_voxelised_sphere():
    # different models: the sphere's own spring graph vs its embedding block;
    # the block's lowest nonzero frequencies bound and approach the sphere's
    n = 12
    c = (np.arange(n) + 0.5) - n / 2
    g = np.stack(np.meshgrid(c, c, c, indexing="ij"), -1).reshape(-1, 3)
    inside = np.linalg.norm(g, axis=1) <= n / 2
    idx = -np.ones(len(g), dtype=int)
    idx[inside] = np.arange(inside.sum())
    grid = idx.reshape(n, n, n)
    rows, cols = [], []
    for axis in range(3):
        a = np.take(grid, np.arange(n - 1), axis=axis).ravel()
        b = np.take(grid, np.arange(1, n), axis=axis).ravel()
        keep = (a >= 0) & (b >= 0)
        rows += [a[keep], b[keep]]
        cols += [b[keep], a[keep]]
    r, cc = np.concatenate(rows), np.concatenate(cols)
    m = int(inside.sum())
    adj = sp.csr_array((np.ones(len(r)), (r, cc)), shape=(m, m))
    k_graph = sp.diags_array(np.asarray(adj.sum(axis=1)).ravel()) - adj
    ref = numeric_modes(k_graph, sp.eye_array(m), 10, rng=0)
    emb = EmbeddedModes.around(g[inside], 10, nodes=n, margin=0.0)
    sphere, block = ref.omega2[1:4], emb.omega2[1:4]
    ratio = sphere / block  # measured 1.61 (omega: 1.27), the three bends alike
    assert np.all(ratio > 1.0)  # the sphere is smaller than its block: stiffer
    assert np.all(ratio < 1.8)
    np.testing.assert_allclose(ratio, ratio[0], rtol=1e-6)


def test_bad_input_is_refused():
    emb = EmbeddedModes.around(np.random.default_rng(0).normal(size=(10, 3)), 5)
    with pytest.raises(InputError, match="not finite"):
        emb.reconstruct(np.array([[0.0, np.nan, 0.0]]), np.zeros((5, 3)))
    with pytest.raises(InputError, match="amplitudes"):
        emb.reconstruct(np.zeros((2, 3)), np.zeros((4, 3)))
    with pytest.raises(InputError, match="coincide"):
        EmbeddedModes.around(np.ones((5, 3)), 3)
    with pytest.raises(InputError, match="3D volume lattice"):
        EmbeddedModes(Lattice.plane(4, 4).lowest_modes(3), np.zeros(3), np.ones(3))
    with pytest.raises(InputError, match="margin"):
        EmbeddedModes.around(np.eye(3), 3, margin=-1.0)


@pytest.mark.parametrize("closed", [False, True])
def test_axis_factors_of_long_axes_keep_their_accuracy(closed):
    n = 400
    k = np.arange(0, 60)  # the recurrence's range
    s = np.arange(n) + 0.5
    np.testing.assert_allclose(
        axis_factors(n, k, s, closed=closed), axis_vectors(n, k, closed=closed),
        atol=1e-13,
    )  # fmt: skip
    k = np.array([0, 150, 399])  # sparse and high: directly
    np.testing.assert_allclose(
        axis_factors(n, k, s, closed=closed), axis_vectors(n, k, closed=closed),
        atol=1e-12,
    )  # fmt: skip
