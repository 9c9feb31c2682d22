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
                if n * n <= (1024 if quick else 10_000):
                    res = measure_with_timeout(
                        functools.partial(_dense_factory, topology, n),
                        timeout_s=TIMEOUT_S,
                    )
                    row["dense_s"] = None if res is None else res[0]
                elif n * n <= 10_000:  # minutes at 100x100: not in a quick run
                    row["dense_s"] = "not quick"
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


# --- the lowest-mode search on its own (no vectors) --------------------------

SEARCH_CASES = (
    ("volume 10^5 x 10^5 x 10^5 (0,0,1)", (10**5, 10**5, 10**5), (0, 0, 1), 1.0),
    ("volume 300 x 400 x 500 (1,1,0), stiffness 1 / 2 / 0.5", (300, 400, 500),
     (1, 1, 0), (1.0, 2.0, 0.5)),
    ("cylinder 4000 x 3000, stiffness 1 / 5", (4000, 3000), (0, 1), (1.0, 5.0)),
    ("open chain 10^7", (10**7,), (0,), 1.0),
)  # fmt: skip
"""Lattices of :func:`search_rows`: from 10^7 to 10^15 nodes, 1 to 3 axes."""

SEARCH_COUNTS = (50, 10**3, 10**4, 10**5, 10**6)


def search_rows(*, quick: bool = False):
    """The threshold search (``_search`` with ``heap=0``) against the best-first heap.

    The heap was the only search before; ``lowest_modes`` now takes it up to
    ``ordering.HEAP_MODES`` modes and the threshold search beyond. Both find
    the ``p`` lowest multi-indices and the rest of the last cluster; the
    sets are checked equal. Median seconds (3 repeats, 1 for
    the heap above 10^5 modes; 1 with ``quick``), peak traced MiB and the
    ratio, side by side in one run. The heap stops at 10^5 modes in
    ``--quick``.
    """
    from modalmotion.core.ordering import _heap_search, _search

    counts = SEARCH_COUNTS[:4] if quick else SEARCH_COUNTS
    repeats = 1 if quick else 3
    out = []
    for name, shape, closed, stiffness in SEARCH_CASES:
        lat = Lattice(shape, closed=[bool(c) for c in closed], stiffness=stiffness)
        for p in counts:
            ours, ours_mib, _ = measure(
                functools.partial(_search, lat, p, heap=0), repeats=repeats
            )
            heap, heap_mib, _ = measure(
                functools.partial(_heap_search, lat, p),
                repeats=1 if p > 10**5 else repeats,
            )
            a, b = _search(lat, p, heap=0), _heap_search(lat, p)
            key_a = np.ravel_multi_index(tuple(a[0].T), shape)
            key_b = np.ravel_multi_index(tuple(b[0].T), shape)
            same = np.array_equal(np.sort(key_a), np.sort(key_b))
            row = {
                "case": name,
                "n_modes": p,
                "ours_s": ours,
                "ours_mib": ours_mib,
                "heap_s": heap,
                "heap_mib": heap_mib,
                "same": bool(same),
            }
            out.append(row)
            print(row, flush=True)
    return out


def search_table(rows):
    lines = [
        "| lowest-mode search (no vectors) | modes | threshold ms | MiB | heap "
        "ms | MiB | heap / threshold | same modes |",
        "|---|---:|---:|---:|---:|---:|---:|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {r['n_modes']:,} | {1e3 * r['ours_s']:.1f} | "
            f"{r['ours_mib']:.1f} | {1e3 * r['heap_s']:.1f} | {r['heap_mib']:.1f} | "
            f"{r['heap_s'] / r['ours_s']:.1f} | {'yes' if r['same'] else 'NO'} |"
        )
    return "\n".join(lines)
