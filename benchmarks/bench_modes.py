"""Lowest 50 modes with vectors: analytic vs eigsh, dense eigh and LaplacianNd."""

from __future__ import annotations

import functools

import numpy as np
import scipy.linalg
import scipy.sparse.linalg as spla
from _harness import format_ratio, measure, measure_with_timeout

from modalmotion import Lattice

P = 50
TIMEOUT_S = 180.0
SIZES = [32, 100, 316, 1000]
TOPOLOGIES = ["plane", "cylinder", "torus"]


def _analytic(topology: str, n: int):
    lat = Lattice.from_topology(topology, (n, n))
    return lambda: np.asarray(lat.lowest_modes(P).vectors)


def _eigsh_factory(topology: str, n: int):
    lat = Lattice.from_topology(topology, (n, n))
    K, M = lat.stiffness_matrix().tocsc(), lat.mass_matrix().tocsc()
    v0 = np.ones(lat.n_nodes)
    return lambda: spla.eigsh(K, k=P, M=M, sigma=-1e-3 / n, which="LM", v0=v0)


def _dense_factory(topology: str, n: int):
    lat = Lattice.from_topology(topology, (n, n))
    K = lat.stiffness_matrix().toarray()
    return lambda: scipy.linalg.eigh(K, subset_by_index=[0, P - 1], driver="evr")


def _laplacian_nd(topology: str, n: int):
    bc = {"plane": "neumann", "torus": "periodic"}.get(topology)
    if bc is None:
        return None
    op = spla.LaplacianNd((n, n), boundary_conditions=bc)
    return lambda: op.eigenvectors(P)


def _bare_write(n: int):
    return lambda: np.ones((n * n, P))


def rows(*, quick: bool = False):
    sizes = [32, 100] if quick else SIZES
    out = []
    for n in [*sizes, *([] if quick else [2000])]:
        for topology in TOPOLOGIES:
            ours, mem, reps = measure(_analytic(topology, n), repeats=7)
            row = {
                "case": f"{topology} {n}x{n}",
                "ours_s": ours,
                "ours_mib": mem,
                "repeats": reps,
            }
            if n <= 1000:
                res = measure_with_timeout(
                    functools.partial(_eigsh_factory, topology, n), timeout_s=TIMEOUT_S
                )
                row["eigsh_s"] = None if res is None else res[0]
                if n * n <= 10_000:
                    res = measure_with_timeout(
                        functools.partial(_dense_factory, topology, n),
                        timeout_s=TIMEOUT_S,
                    )
                    row["dense_s"] = None if res is None else res[0]
                else:
                    row["dense_s"] = "memory"  # (N, N) float64: 80 GB at 316x316
            fn = _laplacian_nd(topology, n)
            if fn is not None and n <= 1000:
                row["laplaciannd_s"] = measure(fn, repeats=5)[0]
            row["bare_write_s"] = measure(_bare_write(n), repeats=5)[0]
            out.append(row)
            print(_format(row), flush=True)
    return out


def _format(row):
    return (
        f"{row['case']:<18} {1e3 * row['ours_s']:>10.2f} {row['ours_mib']:>9.1f}"
        f"  eigsh {format_ratio(row.get('eigsh_s', 'n/a'), row['ours_s'], 'x'):>9}"
        f"  dense {format_ratio(row.get('dense_s', 'n/a'), row['ours_s'], 'x'):>9}"
        f"  LaplacianNd {format_ratio(row.get('laplaciannd_s', 'n/a'), row['ours_s'], 'x'):>8}"
        f"  ours/bare write {row['ours_s'] / row['bare_write_s']:.2f}"
    )
