"""Analytic modes against independent numerical eigensolvers, and their invariants."""

import numpy as np
import pytest
import scipy.linalg
import scipy.sparse.linalg as spla
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose, assert_array_equal
from reference import EPS, clusters, dense_matrices, subspace_error

from modalmotion import InputError, Lattice
from modalmotion.core import CLUSTER_RTOL, axis_omega2, axis_vectors, mode_order

# Every topology, sizes 1, 2 and 3, odd and even, isotropic and anisotropic.
DENSE_CASES = [
    ((n,), (c,), (1.0,)) for n in (1, 2, 3, 4, 7, 8) for c in (False, True)
] + [
    ((7, 9), (False, False), (1.0, 1.0)),
    ((6, 6), (False, False), (1.0, 1.0)),
    ((7, 9), (False, True), (1.0, 1.0)),
    ((8, 8), (False, True), (1.0, 1.0)),
    ((9, 7), (True, False), (1.3, 0.4)),
    ((7, 9), (True, True), (1.0, 1.0)),
    ((6, 6), (True, True), (1.0, 1.0)),
    ((8, 6), (True, True), (2.0, 0.5)),
    ((1, 1), (True, False), (1.0, 1.0)),
    ((1, 5), (False, True), (1.0, 3.0)),
    ((2, 2), (True, True), (1.0, 1.0)),
    ((2, 3), (False, True), (1.0, 1.0)),
    ((3, 2), (True, False), (1.0, 1.0)),
    ((3, 3), (False, False), (1.0, 2.0)),
    ((4, 5, 6), (False, False, False), (1.0, 1.0, 1.0)),
    ((4, 5, 6), (True, False, True), (1.0, 1.0, 1.0)),
    ((6, 6, 6), (True, True, True), (1.0, 1.0, 1.0)),
    ((3, 4, 2), (False, True, True), (0.5, 1.0, 2.0)),
    ((2, 3, 1), (True, True, False), (1.0, 1.0, 1.0)),
]


def _ids(case):
    shape, closed, k = case
    flags = "".join("c" if c else "o" for c in closed)
    return f"{'x'.join(map(str, shape))}-{flags}-k{'_'.join(f'{v:g}' for v in k)}"


@pytest.mark.parametrize("case", DENSE_CASES, ids=_ids)
@pytest.mark.parametrize("mass", [1.0, 2.5])
def test_all_modes_match_dense_generalised_eigh(case, mass):
    shape, closed, stiffness = case
    lat = Lattice(shape, closed=closed, stiffness=stiffness, mass=mass)
    K, M = dense_matrices(shape, closed, stiffness, mass)
    w2_ref, vec_ref = scipy.linalg.eigh(K, M)  # ascending, M-orthonormal
    n = lat.n_nodes
    modes = lat.lowest_modes(n)
    scale = 4 * sum(stiffness) / mass  # upper bound of the spectrum
    # eigenvalues to 1e-10 relative (zero eigenvalue: relative to the scale)
    assert_allclose(modes.omega2, w2_ref, rtol=1e-10, atol=1e-12 * scale)
    phi = modes.vectors
    assert phi.shape == (n, n)
    assert_allclose(phi.T @ M @ phi, np.eye(n), atol=1e-12)
    assert np.abs(K @ phi - (M @ phi) * modes.omega2).max() <= 1e-12 * scale
    err = subspace_error(w2_ref, vec_ref, phi, M, tol=1e-9 * scale)
    assert err < 1e-9
    # multiplicities: the size of each reference cluster
    expected = np.zeros(n, dtype=int)
    for sl in clusters(w2_ref, 1e-9 * scale):
        expected[sl] = sl.stop - sl.start
    assert_array_equal(modes.multiplicity, expected)
    assert not modes.cuts_cluster


SPARSE_CASES = [
    Lattice.plane(40, 31),
    Lattice.cylinder(32, 32),
    Lattice.cylinder(45, 20, stiffness=(2.0, 0.7)),
    Lattice.torus(30, 30),
    Lattice.volume(12, 13, 14, closed=(False, True, True), mass=2.0),
]


@pytest.mark.parametrize("lat", SPARSE_CASES, ids=repr)
def test_lowest_modes_match_eigsh_shift_invert(lat):
    K, M = lat.stiffness_matrix(), lat.mass_matrix()
    p = 40
    scale = 4 * sum(lat.stiffness) / lat.mass
    # Raw ARPACK (with many extra Lanczos vectors) as the independent reference.
    w2_ref, vec_ref = spla.eigsh(
        K.tocsc(),
        k=p + 20,
        M=M.tocsc(),
        sigma=-1e-3,
        which="LM",
        ncv=4 * p + 40,
        v0=np.ones(lat.n_nodes),
    )
    order = np.argsort(w2_ref)
    w2_ref, vec_ref = w2_ref[order], vec_ref[:, order]
    modes = lat.lowest_modes(p)
    m = p if not modes.cuts_cluster else p - int(modes.multiplicity[-1])
    assert_allclose(modes.omega2[:m], w2_ref[:m], rtol=1e-10, atol=1e-12 * scale)
    phi = modes.vectors
    assert subspace_error(w2_ref, vec_ref, phi[:, :m], M, tol=1e-8 * scale) < 1e-7
    resid = K @ phi - (M @ phi) * modes.omega2
    assert np.abs(resid).max() <= 1e-12 * scale
    assert_allclose(phi.T @ (M @ phi), np.eye(p), atol=1e-12)


def test_order_is_ascending_with_lexicographic_ties():
    lat = Lattice.torus(6, 6)
    modes = lat.lowest_modes(36)
    assert np.all(np.diff(modes.omega2) >= -CLUSTER_RTOL * modes.omega2[1:])
    for sl in modes.degenerate_clusters():
        ks = [tuple(k) for k in modes.wavenumbers[sl]]
        assert ks == sorted(ks)
    # the lowest non-rigid cluster of a square torus: (0,1),(0,2),(1,0),(2,0)
    assert_array_equal(modes.wavenumbers[1:5], [[0, 1], [0, 2], [1, 0], [2, 0]])
    assert_array_equal(modes.multiplicity[:5], [1, 4, 4, 4, 4])


def test_cylinder_clusters_mix_open_and_closed_axes():
    # open mode 2j has the frequency of closed mode j when the sizes agree
    modes = Lattice.cylinder(8, 8).lowest_modes(4)
    assert_array_equal(modes.wavenumbers, [[0, 0], [1, 0], [0, 1], [0, 2]])
    assert_array_equal(modes.multiplicity, [1, 1, 3, 3])
    assert modes.cuts_cluster  # (2, 0) completes the cluster
    modes = Lattice.cylinder(8, 8).lowest_modes(5)
    assert_array_equal(modes.wavenumbers[2:], [[0, 1], [0, 2], [2, 0]])
    assert not modes.cuts_cluster


def test_cuts_cluster_is_reported():
    modes = Lattice.torus(8, 8).lowest_modes(3)
    assert modes.cuts_cluster
    assert modes.multiplicity[-1] == 4
    assert modes.degenerate_clusters() == [slice(0, 1), slice(1, 3)]
    assert not Lattice.torus(8, 8).lowest_modes(5).cuts_cluster


def test_size_one_lattice_has_the_rigid_mode_only():
    modes = Lattice((1, 1, 1), closed=True).lowest_modes(1)
    assert modes.omega2.tolist() == [0.0]
    assert_allclose(modes.vectors, [[1.0]])


@given(
    shape=st.lists(st.integers(1, 13), min_size=1, max_size=3),
    closed_bits=st.integers(0, 7),
    stiffness=st.lists(
        st.sampled_from([0.5, 1.0, 1.0, 2.0, 3.7]), min_size=3, max_size=3
    ),
    mass=st.sampled_from([0.3, 1.0, 4.0]),
    frac=st.floats(0.0, 1.0),
    start=st.sampled_from([1, 2, 3, 256]),
    heap=st.sampled_from([0, 10**9]),
)
def test_both_searches_equal_sorting_all_modes(
    shape, closed_bits, stiffness, mass, frac, start, heap
):
    # heap 0: the threshold search, its per-axis prefixes widened from start
    # (< shape); 10**9: the best-first heap
    from modalmotion.core.ordering import _cluster_ids, _search

    closed = tuple(bool(closed_bits >> a & 1) for a in range(len(shape)))
    lat = Lattice(shape, closed=closed, stiffness=stiffness[: len(shape)], mass=mass)
    n = lat.n_nodes
    p = max(1, min(n, int(frac * n)))
    flat, values = mode_order(lat)
    ids = _cluster_ids(values)
    r = int(np.searchsorted(ids, ids[p - 1], side="right"))  # p plus the cut cluster
    from modalmotion.core.ordering import _order

    index, vals = _search(lat, p, start=start, heap=heap)
    got = np.ravel_multi_index(tuple(index.T), lat.shape)
    order = _order(vals, got)
    got, vals = got[order], vals[order]
    assert_array_equal(got, flat[:r])
    assert_allclose(vals, values[:r], rtol=1e-15, atol=0)
    modes = lat.lowest_modes(p)
    assert_array_equal(
        np.ravel_multi_index(tuple(modes.wavenumbers.T), lat.shape), flat[:p]
    )
    assert_allclose(modes.omega2, values[:p], rtol=1e-15, atol=0)


@given(
    shape=st.lists(st.integers(1, 12), min_size=1, max_size=3),
    closed_bits=st.integers(0, 7),
    stiffness=st.floats(1e-3, 1e3),
    mass=st.floats(1e-3, 1e3),
)
def test_modes_solve_the_generalised_eigenproblem(shape, closed_bits, stiffness, mass):
    closed = tuple(bool(closed_bits >> a & 1) for a in range(len(shape)))
    lat = Lattice(shape, closed=closed, stiffness=stiffness, mass=mass)
    p = min(lat.n_nodes, 25)
    modes = lat.lowest_modes(p)
    K, M = lat.stiffness_matrix(), lat.mass_matrix()
    phi = modes.vectors
    scale = 4 * len(shape) * stiffness / mass  # bound of omega^2
    k_norm = 4 * len(shape) * stiffness  # bound of |K|, the size of K phi and M phi w2
    n = lat.n_nodes
    residual = np.abs(K @ phi - (M @ phi) * modes.omega2).max()
    assert residual <= 100 * n * EPS * k_norm * np.abs(phi).max()
    assert_allclose(phi.T @ (M @ phi), np.eye(p), atol=100 * n * EPS)
    assert modes.omega2[0] == 0.0
    assert np.all(np.diff(modes.omega2) >= -CLUSTER_RTOL * scale)
    assert set(modes.multiplicity[modes.multiplicity > 0]) <= set(range(1, 49))


def test_lowest_modes_cost_does_not_grow_with_n():
    # 10^12 nodes: only O(p) per-axis values are ever computed
    modes = Lattice.plane(10**6, 10**6).lowest_modes(50)
    assert modes.n_modes == 50
    assert_array_equal(modes.wavenumbers[:3], [[0, 0], [0, 1], [1, 0]])
    lam1 = 4 * np.sin(np.pi / (2 * 10**6)) ** 2
    assert_allclose(modes.omega2[1], lam1, rtol=1e-14)
    with pytest.raises(
        InputError, match=r"vectors of 1000000000000 x 50 float64 would need"
    ):
        _ = modes.vectors


def test_axis_vectors_keep_full_accuracy_for_large_n():
    n = 10**6
    k = np.array([n - 1])
    v = axis_vectors(n, k, closed=False)[:, 0]
    i = np.array([0, 1, n // 3, n - 1])
    exact = np.sqrt(2.0 / n) * np.cos(
        np.pi * (((n - 1) * (2 * i + 1)) % (4 * n)) / (2 * n)
    )
    assert_allclose(v[i], exact, rtol=1e-15, atol=1e-18)
    assert abs(np.linalg.norm(v) - 1.0) < 1e-12


def test_results_are_read_only():
    modes = Lattice.plane(4, 5).lowest_modes(6)
    for array in (
        modes.omega2,
        modes.wavenumbers,
        modes.multiplicity,
        modes.vectors,
        modes.omega,
    ):
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 1


def test_axis_omega2_prefix():
    full = axis_omega2(9, closed=True, stiffness=2.0)
    assert_array_equal(axis_omega2(9, closed=True, stiffness=2.0, n_values=4), full[:4])
    assert_array_equal(
        axis_omega2(3, closed=False, n_values=10), axis_omega2(3, closed=False)
    )


@pytest.mark.parametrize(
    ("n_modes", "message"),
    [
        (0, r"n_modes=0 is out of range; it must be an integer in 1\.\.12"),
        (13, r"n_modes=13 is out of range; it must be an integer in 1\.\.12"),
        (2.5, r"n_modes=2\.5 must be an integer"),
        (True, r"n_modes=True must be an integer >= 1, not a bool"),
    ],
)
def test_bad_mode_count(n_modes, message):
    with pytest.raises(InputError, match=message):
        Lattice.chain(12, closed=False).lowest_modes(n_modes)


def test_subspace_check_detects_a_wrong_mode():
    # the reference check itself can fail: swap one vector of a cluster for another mode
    lat = Lattice.torus(6, 6)
    K, M = dense_matrices(lat.shape, lat.closed, 1.0, 1.0)
    w2, vec = scipy.linalg.eigh(K, M)
    phi = np.array(lat.lowest_modes(36).vectors)
    assert subspace_error(w2, vec, phi, M, tol=1e-9) < 1e-12
    phi[:, 1] = phi[:, 10]
    assert subspace_error(w2, vec, phi, M, tol=1e-9) > 0.5
