"""The fast modal transform against the explicit projection Phi^T M U."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from numpy.testing import assert_allclose, assert_array_equal

from modalmotion import InputError, Lattice, mode_energy, truncation_error
from modalmotion.core import forward, inverse, mode_order

SHAPES = [
    ((1,), (False,)),
    ((1,), (True,)),
    ((2,), (True,)),
    ((3,), (True,)),
    ((8,), (True,)),
    ((9,), (False,)),
    ((7, 9), (False, True)),
    ((8, 6), (True, True)),
    ((6, 7), (True, False)),
    ((5, 4), (False, False)),
    ((2, 2), (True, True)),
    ((3, 4, 5), (True, False, True)),
    ((4, 4, 2), (True, True, True)),
    ((3, 1, 2), (False, False, False)),
]


def _field(n, c=3, seed=0):
    return np.random.default_rng(seed).standard_normal((n, c))


@pytest.mark.parametrize(("shape", "closed"), SHAPES)
@pytest.mark.parametrize("mass", [1.0, 2.7])
def test_forward_equals_explicit_projection(shape, closed, mass):
    lat = Lattice(
        shape, closed=closed, mass=mass, stiffness=np.linspace(1, 2, len(shape))
    )
    modes = lat.lowest_modes(lat.n_nodes)
    phi, M = modes.vectors, lat.mass_matrix()
    U = _field(lat.n_nodes)
    explicit = phi.T @ (M @ U)  # (N, 3), in mode order
    coeffs = lat.transform(U)  # (N, 3), in the coefficient layout
    flat = np.ravel_multi_index(tuple(modes.wavenumbers.T), lat.shape)
    assert_allclose(coeffs[flat], explicit, rtol=1e-12, atol=1e-13)
    # the inverse is the explicit synthesis Phi C
    assert_allclose(lat.inverse_transform(coeffs), U, atol=1e-13)
    C = _field(lat.n_nodes, seed=1)
    assert_allclose(lat.inverse_transform(C), phi[:, np.argsort(flat)] @ C, atol=1e-12)


@pytest.mark.parametrize(("shape", "closed"), SHAPES)
def test_truncated_projection_and_reconstruction(shape, closed):
    lat = Lattice(shape, closed=closed, mass=1.9)
    p = max(1, lat.n_nodes // 2)
    modes = lat.lowest_modes(p)
    U = _field(lat.n_nodes, seed=2)
    q = modes.project(U)
    assert q.shape == (p, 3)
    assert_allclose(q, modes.vectors.T @ (lat.mass_matrix() @ U), atol=1e-12)
    assert_allclose(modes.reconstruct(q), modes.vectors @ q, atol=1e-12)


def test_gridded_and_flat_layouts_agree():
    lat = Lattice.cylinder(6, 10)
    U = _field(60)
    grid = lat.transform(U.reshape(6, 10, 3))
    assert grid.shape == (6, 10, 3)
    assert_array_equal(grid.reshape(60, 3), lat.transform(U))
    assert lat.inverse_transform(grid).shape == (6, 10, 3)


def test_omega2_grid_matches_coefficient_layout():
    lat = Lattice.volume(
        3, 4, 5, closed=(False, True, True), stiffness=(1, 2, 0.5), mass=3.0
    )
    modes = lat.lowest_modes(lat.n_nodes)
    grid = lat.omega2_grid()
    assert_allclose(grid[tuple(modes.wavenumbers.T)], modes.omega2, rtol=0, atol=0)


def test_inputs_are_never_modified():
    lat = Lattice.torus(8, 9, mass=2.0)
    U = _field(72)
    U0 = U.copy()
    C = lat.transform(U)
    assert_array_equal(U, U0)
    C0 = C.copy()
    lat.inverse_transform(C)
    assert_array_equal(C, C0)
    modes = lat.lowest_modes(5)
    q = modes.project(U)
    q0 = q.copy()
    modes.reconstruct(q)
    assert_array_equal(U, U0)
    assert_array_equal(q, q0)
    assert not np.shares_memory(C, U)


@given(
    shape=st.lists(st.integers(1, 10), min_size=1, max_size=3),
    closed_bits=st.integers(0, 7),
    mass=st.floats(1e-2, 1e2),
    data=st.data(),
)
def test_round_trip_and_parseval(shape, closed_bits, mass, data):
    closed = tuple(bool(closed_bits >> a & 1) for a in range(len(shape)))
    lat = Lattice(shape, closed=closed, mass=mass)
    n = lat.n_nodes
    U = data.draw(
        hnp.arrays(
            np.float64, (n, 3), elements=st.floats(-1e3, 1e3, allow_subnormal=False)
        )
    )
    C = lat.transform(U)
    scale = max(1.0, float(np.abs(U).max()))
    assert_allclose(lat.inverse_transform(C), U, atol=1e-12 * scale * np.sqrt(n))
    # Parseval in the M inner product: |C|^2 = sum(M U . U)
    assert_allclose(
        mode_energy(lat, U).sum(),
        mass * np.sum(U * U),
        rtol=1e-10,
        atol=1e-20 + 1e-12 * mass * n * scale**2,
    )


def test_truncation_error_matches_explicit_reconstruction():
    lat = Lattice.cylinder(7, 8, mass=1.5)
    U = _field(56, seed=4)
    err = truncation_error(lat, U)
    assert err.shape == (57,)
    assert err[0] == pytest.approx(1.0)
    assert err[-1] == pytest.approx(0.0, abs=1e-7)
    assert np.all(np.diff(err) <= 1e-15)
    for p in (1, 5, 17, 56):
        modes = lat.lowest_modes(p)
        R = modes.reconstruct(modes.project(U))
        assert err[p] == pytest.approx(
            np.linalg.norm(U - R) / np.linalg.norm(U), rel=1e-9, abs=1e-12
        )


def test_smooth_fields_need_few_modes():
    # a field made of 3 low modes is recovered exactly by the lowest modes
    lat = Lattice.plane(30, 40)
    modes = lat.lowest_modes(10)
    q = np.zeros((10, 3))
    q[[1, 2, 5], :] = [[1.0, 0, 0], [0, 2.0, 0], [0, 0, 3.0]]
    U = modes.reconstruct(q)
    err = truncation_error(lat, U)
    assert err[6] < 1e-12 < err[5]
    flat, _ = mode_order(lat)
    assert_array_equal(
        flat[:10], np.ravel_multi_index(tuple(modes.wavenumbers.T), lat.shape)
    )


@pytest.mark.parametrize(
    ("field", "message"),
    [
        (
            np.zeros((11, 3)),
            r"field has shape \(11, 3\), which does not match the lattice's "
            r"\(12, C\) or \(3, 4, C\)",
        ),
        (np.zeros((3, 4)), r"field has shape \(3, 4\)"),
        (np.zeros(12), r"field has shape \(12,\)"),
        (
            np.full((12, 3), np.nan),
            r"field has a non-finite value nan at row 0, column 0",
        ),
        (
            np.where(np.arange(36).reshape(12, 3) == 7, np.inf, 0.0),
            r"non-finite value inf at row 2, column 1",
        ),
        ([["a"]], r"field must be a numeric array"),
    ],
)
def test_bad_fields(field, message):
    with pytest.raises(InputError, match=message):
        forward(Lattice.plane(3, 4), field)


def test_bad_coefficients_and_wavenumbers():
    lat = Lattice.plane(3, 4)
    with pytest.raises(InputError, match=r"coefficients has shape \(5, 3\)"):
        inverse(lat, np.zeros((5, 3)))
    modes = lat.lowest_modes(3)
    with pytest.raises(InputError, match=r"amplitudes has shape \(2, 3\)"):
        modes.reconstruct(np.zeros((2, 3)))
    with pytest.raises(InputError, match="zero everywhere"):
        truncation_error(lat, np.zeros((12, 3)))


@pytest.mark.parametrize(("shape", "closed"), SHAPES)
def test_separable_projection_equals_fft_path(shape, closed):
    from modalmotion.core import transform as T

    lat = Lattice(shape, closed=closed, mass=1.7)
    modes = lat.lowest_modes(max(1, lat.n_nodes * 2 // 3))
    U = _field(lat.n_nodes, seed=7)
    index = tuple(modes.wavenumbers.T)
    separable = T._separable_project(lat, U.reshape(*shape, 3), index)
    via_fft = lat.transform(U)[np.ravel_multi_index(index, shape)]
    assert_allclose(separable, via_fft, rtol=1e-12, atol=1e-13)
    assert_allclose(separable, modes.vectors.T @ (lat.mass_matrix() @ U), atol=1e-12)


@pytest.mark.parametrize(("shape", "closed"), SHAPES)
def test_separable_reconstruction_equals_explicit_synthesis(shape, closed):
    from modalmotion.core import transform as T

    lat = Lattice(shape, closed=closed, mass=0.6)
    modes = lat.lowest_modes(max(1, lat.n_nodes * 2 // 3))
    q = _field(modes.n_modes, seed=8)
    index = tuple(modes.wavenumbers.T)
    assert_allclose(
        T._separable_reconstruct(lat, q, index), modes.vectors @ q, atol=1e-12
    )
