"""The dynamical matrix vs the dense 3N x 3N matrix, the scalar lattice, phonopy."""

import math
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose
from reference import clusters, subspace_error

from modalmotion import InputError, Lattice
from modalmotion.core.dynmat import (
    Couplings,
    allowed_kpoints,
    bands,
    dynamical_matrix,
    force_constant_matrix,
    kpath,
    lattice_couplings,
    normal_modes,
)
from modalmotion.io.couplings import load_couplings

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def example(name):
    return load_couplings(EXAMPLES / name)


def dense_force_matrix(c, cells):
    """Assemble the 3N x 3N matrix block by block: Phi[R, R + n] += D(n), wrapping."""
    n = math.prod(cells)
    nodes = np.stack(np.meshgrid(*[np.arange(s) for s in cells], indexing="ij"), -1)
    nodes = nodes.reshape(n, len(cells))
    phi = np.zeros((3 * n, 3 * n))
    for a in range(n):
        phi[3 * a : 3 * a + 3, 3 * a : 3 * a + 3] += c.onsite
        for offset, block in zip(c.offsets, c.blocks, strict=True):
            b = np.ravel_multi_index(
                tuple((nodes[a] + offset) % np.array(cells)), cells
            )
            phi[3 * a : 3 * a + 3, 3 * b : 3 * b + 3] += block
    return phi


CASES = [
    ("simple_cubic.json", (3, 4, 5)),
    ("simple_cubic.json", (4, 4, 4)),
    ("simple_cubic.json", (1, 2, 3)),
    ("bcc.json", (3, 3, 4)),
    ("bcc.json", (2, 2, 2)),
    ("square_shear_2d.json", (5, 6)),
    ("square_shear_2d.json", (4, 4)),
    ("square_shear_2d.json", (1, 7)),
]


@pytest.mark.parametrize(("name", "cells"), CASES)
def test_normal_modes_match_dense_3n_eigensolver(name, cells):
    c = example(name)
    phi = dense_force_matrix(c, cells)
    assert_allclose(phi, phi.T, atol=1e-13)
    assert_allclose(force_constant_matrix(c, cells).toarray(), phi, atol=1e-14)
    w2_ref, vec_ref = np.linalg.eigh(phi / c.mass)
    vec_ref = vec_ref / math.sqrt(c.mass)  # mass-orthonormal
    w2, vec = normal_modes(c, cells)
    scale = float(np.abs(w2_ref).max())
    assert_allclose(w2, w2_ref, atol=1e-12 * scale)
    n3 = 3 * math.prod(cells)
    M = c.mass * np.eye(n3)
    assert_allclose(vec.T @ M @ vec, np.eye(n3), atol=1e-12)
    assert np.abs(phi @ vec - (M @ vec) * w2).max() <= 1e-12 * scale
    assert subspace_error(w2_ref, vec_ref, vec, M, tol=1e-9 * scale) < 1e-9
    assert clusters(w2_ref, 1e-9 * scale)[0].stop >= 3  # the 3 rigid translations


@pytest.mark.parametrize("stiffness", [(1.0, 1.0, 1.0), (1.0, 2.0, 0.5)])
def test_diagonal_blocks_reduce_to_the_scalar_lattice(stiffness):
    cells = (4, 5, 3)
    c = lattice_couplings(3, stiffness=stiffness, mass=1.7)
    k = allowed_kpoints(cells)
    result = bands(c, k)
    lat = Lattice.volume(*cells, closed=True, stiffness=stiffness, mass=1.7)
    scalar = np.sort(lat.omega2_grid().ravel())
    assert_allclose(np.sort(result.omega2[:, 0]), scalar, atol=1e-13)
    # D(k) is diagonal (report eq. 38): the three branches coincide
    assert_allclose(result.omega2[:, 0], result.omega2[:, 2], atol=1e-13)
    dk = dynamical_matrix(c, k)
    assert np.abs(dk - np.einsum("kii->ki", dk)[:, :, None] * np.eye(3)).max() < 1e-14


@pytest.mark.parametrize(
    "name", ["simple_cubic.json", "bcc.json", "square_shear_2d.json"]
)
def test_dynamical_matrix_is_real_symmetric_and_even(name):
    c = example(name)
    k = np.random.default_rng(0).uniform(-0.5, 0.5, (50, c.ndim))
    dk = dynamical_matrix(c, k)
    assert_allclose(dk, dk.transpose(0, 2, 1), atol=1e-14)
    assert_allclose(dynamical_matrix(c, -k), dk, atol=1e-14)
    # explicit sum over R of D(R) exp(-i k.R), on-site block included
    phase = np.exp(-2j * np.pi * (k @ c.offsets.T))
    explicit = c.onsite[None] + np.einsum("kr,rij->kij", phase, c.blocks)
    assert_allclose(explicit.imag, 0.0, atol=1e-13)
    assert_allclose(explicit.real, dk, atol=1e-13)


@pytest.mark.parametrize(
    "name", ["simple_cubic.json", "bcc.json", "square_shear_2d.json"]
)
def test_acoustic_branches_vanish_linearly(name):
    c = example(name)
    direction = np.random.default_rng(1).standard_normal(c.ndim)
    direction /= np.linalg.norm(direction)
    small = bands(c, np.array([1e-4, 2e-4, 4e-4])[:, None] * direction[None, :])
    omega = small.omega
    assert_allclose(bands(c, np.zeros((1, c.ndim))).omega2, 0.0, atol=1e-15)
    # omega(2k) = 2 omega(k) to O(k^2): sound waves
    assert_allclose(omega[1] / omega[0], 2.0, rtol=1e-6)
    assert_allclose(omega[2] / omega[1], 2.0, rtol=1e-6)


def test_path_and_special_points():
    c = example("simple_cubic.json")
    k, distance, ticks = kpath(c, "G-X-M-G-R", points_per_segment=11)
    assert k.shape == (41, 3)
    assert [name for _, name in ticks] == ["G", "X", "M", "G", "R"]
    assert np.all(np.diff(distance) > 0)
    assert_allclose(ticks[1][0], np.pi)  # |G-X| = pi / a for a = 1
    with pytest.raises(InputError, match=r"path 'G-Q' has unknown points \['Q'\]"):
        kpath(c, "G-Q")


@pytest.mark.parametrize(
    ("pairs", "message"),
    [
        (
            [([1, 0, 0], [[-1, 0.2, 0], [0, -1, 0], [0, 0, -1]])],
            r"block at offset \[1, 0, 0\] is not symmetric",
        ),
        (
            [([1, 0, 0], -np.eye(3)), ([-1, 0, 0], -2 * np.eye(3))],
            r"offsets \[1, 0, 0\] and \[-1, 0, 0\] break D\(-R\) = D\(R\)\^T",
        ),
        (
            [([1, 0, 0], -np.eye(3)), ([0, 0, 0], np.eye(3))],
            r"on-site block breaks the acoustic sum rule",
        ),
        (
            [([1, 0, 0], -np.eye(3)), ([1, 0, 0], -np.eye(3))],
            r"offset \[1, 0, 0\] is given twice",
        ),
        ([([0.5, 0, 0], -np.eye(3))], r"offset \[0\.5, 0, 0\] must be 3 integers"),
        ([([1, 0], -np.eye(3))], r"offset \[1, 0\] must be 3 integers"),
        ([([1, 0, 0], -np.eye(2))], r"block at offset \[1, 0, 0\] has shape \(2, 2\)"),
    ],
)
def test_couplings_that_break_the_symmetries_are_refused(pairs, message):
    with pytest.raises(InputError, match=message):
        Couplings.from_blocks(np.eye(3), pairs)


def test_consistent_onsite_block_and_opposites_are_accepted():
    c = Couplings.from_blocks(
        np.eye(3),
        [([1, 0, 0], -np.eye(3)), ([-1, 0, 0], -np.eye(3)), ([0, 0, 0], 2 * np.eye(3))],
    )
    assert_allclose(c.onsite, 2 * np.eye(3))
    with pytest.raises(InputError, match="linearly dependent"):
        Couplings.from_blocks([[1, 0], [2, 0]], [([1, 0], -np.eye(3))])


def test_against_phonopy():
    phonopy = pytest.importorskip(
        "phonopy", reason="phonopy (optional peer, extra 'peers') is not installed"
    )
    from phonopy.structure.atoms import PhonopyAtoms

    c = example("simple_cubic.json")
    n = 4
    unit = PhonopyAtoms(
        symbols=["H"],
        cell=np.eye(3) * 1.0,
        scaled_positions=[[0, 0, 0]],
        masses=[c.mass],
    )
    ph = phonopy.Phonopy(unit, supercell_matrix=np.eye(3, dtype=int) * n)
    cells = np.rint(ph.supercell.scaled_positions * n).astype(int) % n
    ns = len(cells)
    fc = np.zeros((ns, ns, 3, 3))
    for i in range(ns):
        fc[i, i] += c.onsite
        for offset, block in zip(c.offsets, c.blocks, strict=True):
            j = np.flatnonzero((cells == (cells[i] + offset) % n).all(axis=1))[0]
            fc[i, j] += block
    ph.force_constants = fc
    k = allowed_kpoints((n, n, n))
    ours = bands(c, k).omega2
    for q, w2 in zip(k, ours, strict=True):
        ph.dynamical_matrix.run(q)
        theirs = np.linalg.eigvalsh(ph.dynamical_matrix.dynamical_matrix)
        assert_allclose(np.sort(theirs), w2, atol=1e-12 * ours.max())
