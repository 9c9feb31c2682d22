"""Embedded modes on big meshes: set-up, reconstruction, memory; numeric_modes beside.

Meshes are the isosurfaces (scikit-image marching cubes) of a closed blob
at increasing resolution. Ours: ``EmbeddedModes.around`` (the lowest 100
modes of a 16-node-long volume lattice on the mesh's box: set-up) and the
displacement of 100 modes at every vertex (reconstruction, chunked, median
of repeats, peak traced memory). Baselines measured in the same run: the
dense ``N x p`` matrix times the amplitudes (what an explicit mode basis
costs, and its memory) and ``numeric_modes`` (shift-invert ``eigsh``) of
the mesh's own spring graph for its lowest 100 modes, at 10^4 to 10^5
vertices, extrapolated to 10^6 by the power law fitted to those sizes.
"""

from __future__ import annotations

import sys

import numpy as np
from _harness import measure, measure_with_timeout
from skimage.measure import marching_cubes

from modalmotion.core import EmbeddedModes, numeric_modes, spring_matrices

P = 100


def blob_mesh(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (mm) and faces of a lumpy closed surface from an ``n^3`` grid."""
    c = np.linspace(-1.2, 1.2, n, dtype=np.float32)
    x, y, z = c[:, None, None], c[None, :, None], c[None, None, :]
    field = np.sqrt(x**2 + (1.3 * y) ** 2 + (0.8 * z) ** 2)
    field -= 0.9 + 0.1 * np.sin(3 * x) * np.cos(2 * y) * np.sin(4 * z)
    verts, faces, _, _ = marching_cubes(field, 0.0, spacing=(200.0 / n,) * 3)
    return verts.astype(np.float64), faces.astype(np.int64)


def _edges(faces: np.ndarray) -> np.ndarray:
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    e.sort(axis=1)
    return np.unique(e, axis=0)


def _grid_for(vertices: int) -> int:
    """Grid size whose blob has about ``vertices`` vertices (area ~ n^2)."""
    return max(16, round(float(np.sqrt(vertices / 2.6))))


class _Numeric:
    """Picklable factory: the mesh's spring graph, its lowest P modes by eigsh."""

    def __init__(self, n: int) -> None:
        self.n = n

    def __call__(self):
        verts, faces = blob_mesh(self.n)
        k, m = spring_matrices(_edges(faces), len(verts))
        return lambda: numeric_modes(k, m, P, rng=0)


def rows(*, quick: bool = False) -> dict:
    out: dict = {"ours": [], "numeric": []}
    targets = (10**4, 10**5) if quick else (10**4, 10**5, 10**6)
    rng = np.random.default_rng(0)
    q = rng.standard_normal((P, 3))
    for target in targets:
        verts, _faces = blob_mesh(_grid_for(target))
        n = len(verts)
        setup_s, setup_mib, _ = measure(
            lambda v=verts: EmbeddedModes.around(v, P), repeats=5
        )
        emb = EmbeddedModes.around(verts, P)
        rec_s, rec_mib, _ = measure(
            lambda e=emb, v=verts: e.reconstruct(v, q), repeats=7
        )
        row = {
            "vertices": n,
            "setup_s": setup_s,
            "setup_mib": setup_mib,
            "reconstruct_s": rec_s,
            "reconstruct_mib": rec_mib,
            "field_mib": 8 * 3 * n / 2**20,
        }
        if n <= 2 * 10**5:
            dense = emb.evaluate(verts)
            row["dense_s"], row["dense_mib"], _ = measure(
                lambda d=dense: d @ q, repeats=7
            )
            row["dense_basis_mib"] = dense.nbytes / 2**20
            del dense
        else:
            row["dense_basis_mib"] = 8 * n * P / 2**20
        out["ours"].append(row)
    sizes = (10**4, 3 * 10**4) if quick else (10**4, 3 * 10**4, 10**5)
    for target in sizes:
        grid = _grid_for(target)
        res = measure_with_timeout(_Numeric(grid), timeout_s=600, repeats=1, budget_s=1)
        verts, _ = blob_mesh(grid)
        out["numeric"].append(
            {"vertices": len(verts), "seconds": None if res is None else res[0]}
        )
    done = [r for r in out["numeric"] if r["seconds"] is not None]
    if len(done) >= 2:
        lx = np.log([r["vertices"] for r in done])
        ly = np.log([r["seconds"] for r in done])
        slope, intercept = np.polyfit(lx, ly, 1)
        out["numeric_fit"] = {
            "exponent": float(slope),
            "seconds_at_1e6": float(np.exp(intercept + slope * np.log(1e6))),
        }
    return out


def table(res: dict) -> str:
    lines = [
        f"| vertices | set-up (lowest {P} modes) ms | reconstruct {P} modes ms | its peak MiB "
        "| the (N, 3) field MiB | dense N x p basis MiB | dense Phi q / ours |",
        "|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in res["ours"]:
        ratio = (
            f"{r['dense_s'] / r['reconstruct_s']:.2f}"
            if "dense_s" in r
            else "n/a (not formed)"
        )
        lines.append(
            f"| {r['vertices']:,} | {1e3 * r['setup_s']:.1f} | {1e3 * r['reconstruct_s']:.0f} "
            f"| {r['reconstruct_mib']:.0f} | {r['field_mib']:.0f} | {r['dense_basis_mib']:.0f} "
            f"| {ratio} |"
        )
    lines += [
        "",
        f"| mesh vertices | numeric_modes (eigsh, lowest {P}) s |",
        "|---:|---:|",
    ]
    for r in res["numeric"]:
        s = ">600" if r["seconds"] is None else f"{r['seconds']:.1f}"
        lines.append(f"| {r['vertices']:,} | {s} |")
    fit = res.get("numeric_fit")
    if fit:
        lines.append(
            f"| 10^6 (extrapolated, time ~ N^{fit['exponent']:.2f}) | {fit['seconds_at_1e6']:.0f} |"
        )
    return "\n".join(lines)


if __name__ == "__main__":
    print(table(rows(quick="--quick" in sys.argv)))
