"""Modal dynamics per frame, and the dynamical matrix on a 64^3 cell lattice."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.linalg
import scipy.sparse.linalg as spla
from _harness import measure

from modalmotion import Lattice
from modalmotion.core.dynmat import (
    Couplings,
    allowed_kpoints,
    bands,
    force_constant_matrix,
    normal_modes,
)
from modalmotion.dynamics import damping_coefficients, exact_step_map
from modalmotion.io.couplings import load_couplings

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _example(name):
    return load_couplings(EXAMPLES / name)


def frame_rows(*, quick: bool = False):
    n = 64 if quick else 256
    p = 100
    lat = Lattice.plane(n, n)
    modes = lat.lowest_modes(p)
    c = damping_coefficients(modes.omega2, alpha=0.05, beta=0.01)
    step = exact_step_map(modes.omega2, c, 1.0 / 60.0)
    rng = np.random.default_rng(0)
    q, v, f = rng.standard_normal((3, p, 3))
    basis = np.asarray(modes.vectors)

    def ours():
        q1, _ = step.apply(q, v, f, f)
        return modes.reconstruct(q1)

    def dense():
        q1, _ = step.apply(q, v, f, f)
        return basis @ q1

    # the nodal alternative: one implicit Newmark step of M U'' + C U' + K U = F
    K = lat.stiffness_matrix().tocsc()
    M = lat.mass_matrix().tocsc()
    h = 1.0 / 60.0
    C = 0.05 * M + 0.01 * K
    lu = spla.splu((M + 0.5 * h * C + 0.25 * h * h * K).tocsc())
    U, V, A = rng.standard_normal((3, lat.n_nodes, 3))
    F = rng.standard_normal((lat.n_nodes, 3))

    def nodal():
        rhs = F - C @ (V + 0.5 * h * A) - K @ (U + h * V + 0.25 * h * h * A)
        return lu.solve(rhs)

    t_ours, mib, reps = measure(ours, repeats=21)
    t_step = measure(lambda: step.apply(q, v, f, f), repeats=21)[0]
    t_dense = measure(dense, repeats=21)[0]
    t_nodal = measure(nodal, repeats=7)[0]
    row = {
        "case": f"plane {n}x{n}, p={p}",
        "ours_s": t_ours,
        "step_s": t_step,
        "ours_mib": mib,
        "dense_s": t_dense,
        "nodal_newmark_s": t_nodal,
        "repeats": reps,
    }
    print(
        f"{row['case']}: step+reconstruct {1e3 * t_ours:.2f} ms (step alone "
        f"{1e6 * t_step:.0f} us); dense basis / ours {t_dense / t_ours:.2f}; "
        f"nodal Newmark / ours {t_nodal / t_ours:.1f}",
        flush=True,
    )
    return [row]


def _phonopy_mesh(c: Couplings, n: int):
    try:
        import phonopy
        from phonopy.structure.atoms import PhonopyAtoms
    except ImportError:
        return None
    sc = 4
    unit = PhonopyAtoms(
        symbols=["H"],
        cell=c.primitive_vectors,
        scaled_positions=[[0, 0, 0]],
        masses=[c.mass],
    )
    ph = phonopy.Phonopy(unit, supercell_matrix=np.eye(3, dtype=int) * sc)
    cells = np.rint(ph.supercell.scaled_positions * sc).astype(int) % sc
    ns = len(cells)
    fc = np.zeros((ns, ns, 3, 3))
    for i in range(ns):
        fc[i, i] += c.onsite
        for offset, block in zip(c.offsets, c.blocks, strict=True):
            j = np.flatnonzero((cells == (cells[i] + offset) % sc).all(axis=1))[0]
            fc[i, j] += block
    ph.force_constants = fc
    return lambda: ph.run_mesh(
        [n, n, n], is_gamma_center=True, is_mesh_symmetry=False, with_eigenvectors=True
    )


def dynmat_rows(*, quick: bool = False):
    c = _example("simple_cubic.json")
    out = []
    for n in [6, 10] if quick else [6, 10, 64]:
        k = allowed_kpoints((n, n, n))
        row = {"case": f"simple cubic {n}^3 cells ({3 * n**3} dof)"}
        row["bands_s"], row["bands_mib"], row["repeats"] = measure(
            lambda k=k: bands(c, k), repeats=5
        )
        if n <= 10:
            phi = force_constant_matrix(c, (n, n, n)).toarray() / c.mass
            row["normal_modes_s"] = measure(
                lambda n=n: normal_modes(c, (n, n, n)), repeats=3
            )[0]
            row["dense_eigh_s"] = measure(
                lambda phi=phi: scipy.linalg.eigh(phi), repeats=3
            )[0]
            row["dense_eigvalsh_s"] = measure(
                lambda phi=phi: scipy.linalg.eigvalsh(phi), repeats=3
            )[0]
        mesh = _phonopy_mesh(c, n)
        row["phonopy_mesh_s"] = None if mesh is None else measure(mesh, repeats=3)[0]
        out.append(row)
        parts = [f"{row['case']}: bands {1e3 * row['bands_s']:.1f} ms"]
        if "dense_eigh_s" in row:
            parts.append(
                f"dense eigh / normal_modes {row['dense_eigh_s'] / row['normal_modes_s']:.1f}"
            )
            parts.append(
                f"dense eigvalsh / bands {row['dense_eigvalsh_s'] / row['bands_s']:.1f}"
            )
        if row["phonopy_mesh_s"] is not None:
            parts.append(
                f"phonopy run_mesh / bands {row['phonopy_mesh_s'] / row['bands_s']:.1f}"
            )
        print("; ".join(parts), flush=True)
    return out
