"""modalmotion: modal analysis of non-rigid motion in 3D images.

The package root re-exports the core mathematics; images, files, animation
and the command line live in their own subpackages (see the README).
"""

from __future__ import annotations

from modalmotion.core import (
    TOPOLOGIES,
    Couplings,
    DispersionCurve,
    Lattice,
    LatticeModes,
    MatrixModes,
    ModeSet,
    dispersion_along_axis,
    lowest_modes,
    mode_energy,
    mode_order,
    numeric_modes,
    spring_matrices,
    truncation_error,
)
from modalmotion.errors import InputError, ModalMotionError, NumericalError

__version__ = "0.1.0"

__all__ = [
    "TOPOLOGIES",
    "Couplings",
    "DispersionCurve",
    "InputError",
    "Lattice",
    "LatticeModes",
    "MatrixModes",
    "ModalMotionError",
    "ModeSet",
    "NumericalError",
    "__version__",
    "dispersion_along_axis",
    "lowest_modes",
    "mode_energy",
    "mode_order",
    "numeric_modes",
    "spring_matrices",
    "truncation_error",
]
