"""Fast modal transform of a (1000x1000, 3) field vs bare scipy.fft and dense projection."""

from __future__ import annotations

import numpy as np
import scipy.fft
from _harness import measure

from modalmotion import Lattice

P = 50


def rows(*, quick: bool = False):
    n = 200 if quick else 1000
    rng = np.random.default_rng(313)
    field = rng.standard_normal((n * n, 3))
    grid = field.reshape(n, n, 3)
    bare_fwd = measure(lambda: scipy.fft.dctn(grid, axes=(0, 1), norm="ortho"))
    bare_inv = measure(lambda: scipy.fft.idctn(grid, axes=(0, 1), norm="ortho"))
    out = []
    for topology in ("plane", "cylinder", "torus"):
        lat = Lattice.from_topology(topology, (n, n))
        fwd = measure(lambda lat=lat: lat.transform(field))
        inv = measure(lambda lat=lat: lat.inverse_transform(field))
        basis = np.asarray(lat.lowest_modes(P).vectors)
        dense = measure(lambda b=basis: b.T @ field)
        modes = lat.lowest_modes(P)
        trunc = measure(lambda m=modes: m.project(field))
        q = rng.standard_normal((P, 3))
        synth = measure(lambda m=modes, q=q: m.reconstruct(q))
        dense_synth = measure(lambda b=basis, q=q: b @ q)
        out.append(
            {
                "case": f"{topology} ({n}x{n}, 3)",
                "forward_s": fwd[0],
                "forward_mib": fwd[1],
                "inverse_s": inv[0],
                "inverse_mib": inv[1],
                "bare_dctn_s": bare_fwd[0],
                "bare_idctn_s": bare_inv[0],
                "bare_mib": bare_fwd[1],
                "dense_50_s": dense[0],
                "project_50_s": trunc[0],
                "reconstruct_50_s": synth[0],
                "dense_synth_50_s": dense_synth[0],
                "repeats": fwd[2],
            }
        )
        r = out[-1]
        print(
            f"{r['case']:<24} forward/dctn {r['forward_s'] / r['bare_dctn_s']:.2f}  "
            f"inverse/idctn {r['inverse_s'] / r['bare_idctn_s']:.2f}  "
            f"dense50/forward {r['dense_50_s'] / r['forward_s']:.2f}",
            flush=True,
        )
    return out
