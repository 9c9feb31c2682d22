"""
Analytic modes of a cylinder, checked against an eigensolver
============================================================

The vibration modes of a regular lattice are products of per-axis cosines
(open axes) and Fourier terms (closed axes): they cost nothing to compute.
Here the lowest 12 modes of a 16 x 24 cylinder (axis 0 open, axis 1 closed)
against ``scipy``'s eigensolver on the assembled sparse ``K`` and ``M``.
"""

import matplotlib.pyplot as plt
import numpy as np

from modalmotion import Lattice, numeric_modes

lattice = Lattice.cylinder(16, 24)
modes = lattice.lowest_modes(12)
reference = numeric_modes(lattice.stiffness_matrix(), lattice.mass_matrix(), 12)
print(
    "largest |omega^2 analytic - numeric|:",
    np.abs(modes.omega2 - reference.omega2).max(),
)

# %%
# The frequencies agree to rounding; the mode shapes span the same spaces
# (degenerate pairs of a closed axis may come rotated within their pair).

fig, axes = plt.subplots(2, 4, figsize=(9, 4.2), constrained_layout=True)
for m, ax in enumerate(axes.flat):
    shape = modes.vectors[:, m + 1].reshape(lattice.shape)
    ax.imshow(shape, cmap="RdBu_r", aspect="auto")
    k = ", ".join(str(int(v)) for v in modes.wavenumbers[m + 1])
    ax.set_title(f"mode {m + 1}: k = ({k})", fontsize=9)
    ax.set_xlabel("around (closed)", fontsize=8)
    ax.set_ylabel("along (open)", fontsize=8)
    ax.set_xticks([])
    ax.set_yticks([])
fig.suptitle("Cylinder 16 x 24: the lowest modes on the unrolled lattice")

# %%
# Projection onto all modes is one fast transform (DCT-II along the open
# axis, real DFT along the closed one), checked against the explicit basis.

rng = np.random.default_rng(0)
field = rng.standard_normal((lattice.n_nodes, 3))  # (N, 3), mm
q = modes.project(field)  # (12, 3)
explicit = modes.vectors.T @ (lattice.mass_matrix() @ field)
print("fast projection vs explicit Phi^T M U:", np.abs(q - explicit).max())
