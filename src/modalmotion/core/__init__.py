"""Core mathematics of modalmotion: lattices, analytic modes, fast transforms.

This layer depends on numpy and scipy only; it knows nothing of images,
files or the command line. Conventions: ``docs/conventions.md``.
"""

from __future__ import annotations

from modalmotion.core.assembly import (
    chain_laplacian,
    mass_matrix,
    spring_matrices,
    stiffness_matrix,
)
from modalmotion.core.dispersion import (
    DispersionCurve,
    allowed_wavenumbers,
    chain_omega,
    dispersion_along_axis,
)
from modalmotion.core.dynmat import (
    SPECIAL_POINTS,
    Couplings,
    PhononBands,
    allowed_kpoints,
    bands,
    dynamical_matrix,
    kpath,
    lattice_couplings,
    normal_modes,
)
from modalmotion.core.embedded import EmbeddedModes, axis_factors
from modalmotion.core.lattice import TOPOLOGIES, Lattice, Topology
from modalmotion.core.modes import (
    CLUSTER_RTOL,
    LatticeModes,
    MatrixModes,
    ModeSet,
    axis_omega2,
    axis_vectors,
    cluster_sizes,
    lowest_modes,
    mode_order,
)
from modalmotion.core.numeric import count_eigenvalues_below, numeric_modes
from modalmotion.core.transform import (
    forward,
    inverse,
    mode_energy,
    project,
    reconstruct,
    truncation_error,
)

__all__ = [
    "CLUSTER_RTOL",
    "SPECIAL_POINTS",
    "TOPOLOGIES",
    "Couplings",
    "DispersionCurve",
    "EmbeddedModes",
    "Lattice",
    "LatticeModes",
    "MatrixModes",
    "ModeSet",
    "PhononBands",
    "Topology",
    "allowed_kpoints",
    "allowed_wavenumbers",
    "axis_factors",
    "axis_omega2",
    "axis_vectors",
    "bands",
    "chain_laplacian",
    "chain_omega",
    "cluster_sizes",
    "count_eigenvalues_below",
    "dispersion_along_axis",
    "dynamical_matrix",
    "forward",
    "inverse",
    "kpath",
    "lattice_couplings",
    "lowest_modes",
    "mass_matrix",
    "mode_energy",
    "mode_order",
    "normal_modes",
    "numeric_modes",
    "project",
    "reconstruct",
    "spring_matrices",
    "stiffness_matrix",
    "truncation_error",
]
