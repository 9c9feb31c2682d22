"""Small synthetic scenes that tests of several layers share."""

from __future__ import annotations

import numpy as np

SIZE = 64


def ventricle(top: float = 8.0) -> tuple[np.ndarray, np.ndarray]:
    """Labels and cavity mask of a ventricle cut at ``z = top`` (1 mm voxels).

    Blood 1.0 in a half ellipsoid (radius 13, depth 30 below ``top``), a
    myocardium 0.35 around it 8 mm thick ending at ``top``, above it a
    narrower atrium (blood, a 2 mm wall), background 0.08: the anatomy of
    the realistic phantoms, built here on its own.
    """
    c = (np.arange(SIZE) - SIZE / 2 + 0.5).astype(np.float64)
    x, y, z = np.meshgrid(c, c, c, indexing="ij")
    rho2 = x * x + y * y
    below = z <= top
    cavity = below & (rho2 / 13.0**2 + (z - top + 4.0) ** 2 / 30.0**2 <= 1.0)
    wall = below & (rho2 / 21.0**2 + (z - top + 4.0) ** 2 / 38.0**2 <= 1.0)
    atrium = ~below & (rho2 <= 11.0**2) & (z < top + 20.0)
    atrial_wall = ~below & (rho2 <= 13.0**2) & (z < top + 22.0) & ~atrium
    out = np.full(x.shape, 0.08)
    out[wall | atrial_wall] = 0.35
    out[cavity | atrium] = 1.0
    return out, cavity
