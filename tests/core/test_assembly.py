import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from reference import dense_matrices

from modalmotion import InputError, Lattice, spring_matrices
from modalmotion.core import chain_laplacian

CASES = [
    ((1,), (False,)),
    ((1,), (True,)),
    ((2,), (True,)),
    ((3,), (True,)),
    ((5,), (False,)),
    ((4, 3), (False, True)),
    ((3, 4), (True, False)),
    ((2, 2), (True, True)),
    ((1, 5), (False, True)),
    ((3, 2, 4), (False, True, True)),
    ((2, 3, 3), (True, True, True)),
]


@pytest.mark.parametrize(("shape", "closed"), CASES)
def test_kronecker_assembly_matches_spring_by_spring(shape, closed):
    stiffness = [1.5, 0.7, 2.0][: len(shape)]
    lat = Lattice(shape, closed=closed, stiffness=stiffness, mass=3.0)
    K_ref, M_ref = dense_matrices(shape, closed, stiffness, 3.0)
    K, M = lat.stiffness_matrix(), lat.mass_matrix()
    assert K.format == "csr"
    assert M.format == "csr"
    assert K.shape == (lat.n_nodes, lat.n_nodes)
    assert_allclose(K.toarray(), K_ref, rtol=0, atol=1e-14)
    assert_allclose(M.toarray(), M_ref, rtol=0, atol=0)


def test_two_node_ring_has_two_parallel_springs():
    assert_array_equal(chain_laplacian(2, closed=True).toarray(), [[2, -2], [-2, 2]])
    assert_array_equal(chain_laplacian(2, closed=False).toarray(), [[1, -1], [-1, 1]])
    assert_array_equal(chain_laplacian(1, closed=True).toarray(), [[0]])


def test_stiffness_rows_sum_to_zero_rigid_translation():
    K = Lattice.volume(
        4, 5, 3, closed=(True, False, True), stiffness=(1, 2, 3)
    ).stiffness_matrix()
    assert_allclose(K @ np.ones(K.shape[0]), 0.0, atol=1e-13)
    assert abs(K - K.T).max() == 0.0


def test_spring_matrices_of_a_graph():
    edges = np.array([[0, 1], [1, 2], [2, 0], [2, 3]])
    K, M = spring_matrices(edges, 4, stiffness=[1.0, 2.0, 3.0, 4.0], mass=[1, 2, 3, 4])
    K_ref = np.zeros((4, 4))
    for (a, b), k in zip(edges, [1.0, 2.0, 3.0, 4.0], strict=True):
        K_ref[[a, b], [a, b]] += k
        K_ref[a, b] -= k
        K_ref[b, a] -= k
    assert_allclose(K.toarray(), K_ref)
    assert_allclose(M.toarray(), np.diag([1.0, 2, 3, 4]))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"edges": [[0, 4]], "n_nodes": 4}, r"edges name node 4; nodes are 0\.\.3"),
        ({"edges": [[1, 1]], "n_nodes": 4}, r"edge \[1, 1\] joins a node to itself"),
        ({"edges": [0, 1], "n_nodes": 4}, r"edges of shape \(2,\) must be integers"),
        ({"edges": [[0, 1]], "n_nodes": 2, "stiffness": -1.0}, r"stiffness\[0\]=-1\.0"),
        ({"edges": [[0, 1]], "n_nodes": 2, "mass": [1.0, np.nan]}, r"mass\[1\]=nan"),
    ],
)
def test_spring_matrices_bad_input(kwargs, message):
    with pytest.raises(InputError, match=message):
        spring_matrices(**kwargs)
