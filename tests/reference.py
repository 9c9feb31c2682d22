"""Slow, obvious references, independent of the code under test.

The matrices are assembled spring by spring with Python loops over the grid
(not by Kronecker products as in ``modalmotion.core.assembly``).
"""

import itertools

import numpy as np

EPS = np.finfo(np.float64).eps


def lattice_springs(shape, closed):
    """All springs (a, b, axis) of a lattice, listed node by node."""
    springs = []
    for node in itertools.product(*[range(n) for n in shape]):
        for axis, n in enumerate(shape):
            if node[axis] + 1 < n:
                other = list(node)
                other[axis] += 1
            elif closed[axis] and n > 1:
                other = list(node)
                other[axis] = 0
            else:
                continue
            springs.append(
                (
                    np.ravel_multi_index(node, shape),
                    np.ravel_multi_index(other, shape),
                    axis,
                )
            )
    return springs


def dense_matrices(shape, closed, stiffness, mass):
    """Dense K and M of a lattice, assembled spring by spring."""
    shape = tuple(shape)
    stiffness = np.broadcast_to(np.asarray(stiffness, dtype=float), (len(shape),))
    n = int(np.prod(shape))
    K = np.zeros((n, n))
    for a, b, axis in lattice_springs(shape, closed):
        k = stiffness[axis]
        K[a, a] += k
        K[b, b] += k
        K[a, b] -= k
        K[b, a] -= k
    return K, mass * np.eye(n)


def clusters(values, tol):
    """Slices of an ascending array whose neighbours differ by at most tol."""
    out, i = [], 0
    while i < len(values):
        j = i + 1
        while j < len(values) and values[j] - values[j - 1] <= tol:
            j += 1
        out.append(slice(i, j))
        i = j
    return out


def subspace_error(ref_values, ref_vectors, vectors, mass_matrix, tol):
    """Largest gap between the M-orthogonal projectors of each reference cluster.

    For M-orthonormal bases ``V`` and ``W`` of two subspaces of one dimension
    the norm of ``P_V - P_W`` (in the M inner product) is the sine of their
    largest principal angle: the M-norm of ``R = V - W (W^T M V)``, the part
    of ``V`` outside the span of ``W``. Invariant to the sign of a mode and to
    the basis chosen inside a degenerate subspace. ``vectors`` holds the
    first columns being checked; only clusters wholly inside them are compared.
    """
    err = 0.0
    p = vectors.shape[1]
    for sl in clusters(ref_values, tol):
        if sl.stop > p:
            break
        v, w = vectors[:, sl], ref_vectors[:, sl]
        r = v - w @ (w.T @ (mass_matrix @ v))
        gram = r.T @ (mass_matrix @ r)
        err = max(err, float(np.sqrt(max(0.0, np.linalg.eigvalsh(gram).max()))))
    return err
