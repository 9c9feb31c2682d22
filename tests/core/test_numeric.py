"""The numerical eigensolver: dense and shift-invert paths, and its self-checks."""

import numpy as np
import pytest
import scipy.linalg
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.testing import assert_allclose, assert_array_equal
from reference import dense_matrices, subspace_error

from modalmotion import (
    InputError,
    Lattice,
    NumericalError,
    numeric_modes,
    spring_matrices,
)
from modalmotion.core import count_eigenvalues_below
from modalmotion.core import numeric as numeric_module


@pytest.mark.parametrize(
    "lat",
    [
        Lattice.plane(7, 9),
        Lattice.cylinder(8, 8),
        Lattice.torus(6, 6),
        Lattice.volume(
            4, 5, 6, closed=(True, False, True), stiffness=(1, 2, 3), mass=2.0
        ),
    ],
    ids=repr,
)
def test_dense_path_matches_analytic(lat):
    modes = numeric_modes(lat.stiffness_matrix(), lat.mass_matrix(), 20)
    ref = lat.lowest_modes(20)
    assert_allclose(modes.omega2, ref.omega2, rtol=1e-10, atol=1e-12)
    assert_array_equal(modes.multiplicity, ref.multiplicity)
    assert modes.cuts_cluster == ref.cuts_cluster
    assert modes.wavenumbers.shape == (20, 0)
    assert modes.residual < 1e-13


@pytest.mark.parametrize(
    "lat",
    [Lattice.cylinder(32, 32), Lattice.plane(50, 41), Lattice.torus(40, 40)],
    ids=repr,
)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_shift_invert_path_is_verified_and_complete(lat, seed):
    p = 50
    modes = numeric_modes(
        lat.stiffness_matrix(), lat.mass_matrix(), p, dense_below=0, rng=seed
    )
    ref = lat.lowest_modes(p)
    assert_allclose(modes.omega2, ref.omega2, rtol=1e-9, atol=1e-12)
    assert_array_equal(modes.multiplicity, ref.multiplicity)
    M = lat.mass_matrix()
    m = p - int(ref.multiplicity[-1]) if ref.cuts_cluster else p
    assert subspace_error(ref.omega2, ref.vectors, modes.vectors[:, :m], M, 1e-9) < 1e-7
    assert_allclose(modes.vectors.T @ (M @ modes.vectors), np.eye(p), atol=1e-9)


def test_raw_arpack_can_miss_a_degenerate_copy_that_the_checks_catch(monkeypatch):
    """Drop one eigenpair from every ARPACK answer: the inertia count must notice."""
    real_eigsh = spla.eigsh

    def lossy_eigsh(*args, **kwargs):
        vals, vecs = real_eigsh(*args, **kwargs)
        order = np.argsort(vals)
        keep = np.delete(order, 3)  # lose one copy of the 4-fold cluster at index 1..4
        return vals[keep], vecs[:, keep]

    monkeypatch.setattr(numeric_module.spla, "eigsh", lossy_eigsh)
    lat = Lattice.torus(30, 30)
    with pytest.raises(NumericalError, match=r"inertia count finds \d+ eigenvalues"):
        numeric_modes(
            lat.stiffness_matrix(), lat.mass_matrix(), 10, dense_below=0, max_attempts=1
        )
    with pytest.warns(RuntimeWarning, match="cannot vouch"):
        numeric_modes(
            lat.stiffness_matrix(),
            lat.mass_matrix(),
            10,
            dense_below=0,
            max_attempts=1,
            on_unverified="warn",
        )
    # Merging runs by Rayleigh-Ritz recovers the missing copy.
    modes = numeric_modes(
        lat.stiffness_matrix(), lat.mass_matrix(), 10, dense_below=0, rng=3
    )
    assert_allclose(modes.omega2, lat.lowest_modes(10).omega2, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("tau", [0.01, 0.3, 1.7, 5.0])
def test_inertia_count_matches_dense_spectrum(tau):
    lat = Lattice.cylinder(9, 10, stiffness=(1.0, 1.5), mass=1.3)
    K, M = dense_matrices(lat.shape, lat.closed, (1.0, 1.5), 1.3)
    expected = int(np.sum(scipy.linalg.eigh(K, M, eigvals_only=True) < tau))
    assert (
        count_eigenvalues_below(lat.stiffness_matrix(), lat.mass_matrix(), tau)
        == expected
    )


def test_spring_graph_of_a_mesh_gets_modes():
    # edge graph of an octahedron with unequal springs and masses
    edges = np.array(
        [
            [0, 1],
            [0, 2],
            [0, 3],
            [0, 4],
            [5, 1],
            [5, 2],
            [5, 3],
            [5, 4],
            [1, 2],
            [2, 3],
            [3, 4],
            [4, 1],
        ]
    )
    k = np.linspace(0.5, 2.0, len(edges))
    m = np.linspace(1.0, 2.0, 6)
    K, M = spring_matrices(edges, 6, stiffness=k, mass=m)
    modes = numeric_modes(K, M, 6)
    w2, _vec = scipy.linalg.eigh(K.toarray(), M.toarray())
    assert_allclose(modes.omega2, w2, atol=1e-12)
    U = np.random.default_rng(0).standard_normal((6, 3))
    assert_allclose(modes.reconstruct(modes.project(U)), U, atol=1e-12)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ((np.eye(3), np.eye(4), 1), r"stiffness \(3, 3\) and mass \(4, 4\) differ"),
        (
            (np.ones((2, 3)), np.eye(2), 1),
            r"stiffness has shape \(2, 3\); it must be square",
        ),
        (
            (np.array([[1.0, 2.0], [0.0, 1.0]]), np.eye(2), 1),
            r"stiffness is not symmetric",
        ),
        ((np.eye(2), np.eye(2), 3), r"n_modes=3 is out of range"),
        ((np.eye(2), -np.eye(2), 1), r"mass has a non-positive diagonal"),
        ((np.full((2, 2), np.nan), np.eye(2), 1), r"stiffness has non-finite entries"),
    ],
)
def test_bad_input(args, message):
    with pytest.raises(InputError, match=message):
        numeric_modes(*args)


def test_sparse_inputs_not_modified():
    lat = Lattice.plane(5, 6)
    K, M = lat.stiffness_matrix(), lat.mass_matrix()
    K0, M0 = K.copy(), M.copy()
    numeric_modes(K, M, 4)
    assert abs(K - K0).max() == 0
    assert abs(M - M0).max() == 0
    assert isinstance(K, sp.csr_array)
