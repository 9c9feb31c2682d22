"""Per-frame CPU cost of the modal superposition of the 256x256 head lattice in Python.

For p = 20, 100 and 400 modes: ``ModeSet.reconstruct`` (separable contraction
axis by axis, or the fast inverse transform, whichever is cheaper) against
the dense basis product ``Phi @ q`` with ``Phi (N, p)`` precomputed, and the
full inverse transform with the other coefficients zero. Medians of repeats,
peak memory by tracemalloc.
"""

from __future__ import annotations

import numpy as np
from _harness import measure

from modalmotion.core import Lattice, mode_order


def rows(*, quick: bool = False):
    n = 128 if quick else 256
    lattice = Lattice.plane(n, n)
    order = mode_order(lattice)[0]
    rng = np.random.default_rng(0)
    out = []
    for p in (20, 100, 400):
        modes = lattice.lowest_modes(p)
        q = rng.standard_normal((p, 3))
        phi = np.ascontiguousarray(modes.vectors)
        full = np.zeros((lattice.n_nodes, 3))
        full[order[:p]] = q
        ours, ours_mib, _ = measure(lambda m=modes, q=q: m.reconstruct(q))
        dense, _, _ = measure(lambda phi=phi, q=q: phi @ q)
        inverse, _, _ = measure(lambda full=full: lattice.inverse_transform(full))
        assert np.allclose(modes.reconstruct(q), phi @ q, atol=1e-10)
        out.append(
            {
                "case": f"plane {n}x{n}, p={p}",
                "reconstruct_s": ours,
                "reconstruct_mib": ours_mib,
                "dense_s": dense,
                "basis_mib": phi.nbytes / 2**20,
                "inverse_transform_s": inverse,
            }
        )
    return out
