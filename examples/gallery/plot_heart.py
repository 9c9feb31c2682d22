"""
Tracking the beating-heart phantom
==================================

A phantom with known motion (its true cavity volume per frame is exact), a
deformable sphere-like lattice started from the first frame's mask, tracked
through one cycle; then the modal analysis of the tracked motion: how many
modes carry 95 % and 99 % of it.
"""

import matplotlib.pyplot as plt
import numpy as np

from modalmotion.imaging import TrackingSettings, heart_phantom, sphere_from_mask, track
from modalmotion.imaging.analysis import motion_spectrum

frames = 10
images, affine, mask0, truth = heart_phantom(frames=frames, size=48)  # (X, Y, Z, T)
start = sphere_from_mask(mask0, affine)  # closed 24 x 48 lattice, nodes in mm
tracked = list(
    track((images[..., t] for t in range(frames)), affine, start, TrackingSettings())
)
volumes = np.array([f.fit.surface.volume() / 1e3 for f in tracked])  # mL


def ef(v):
    """Ejection fraction (%) of a volume curve."""
    return 100 * (v.max() - v.min()) / v.max()


print(f"EF tracked {ef(volumes):.1f} %, true {ef(truth.volumes_ml):.1f} %")

fig, ax = plt.subplots(figsize=(5.5, 3.4), constrained_layout=True)
ax.plot(truth.times, truth.volumes_ml, "k-", label="truth")
ax.plot(truth.times, volumes, "o", color="tab:red", label="tracked")
ax.set_xlabel("time (s)")
ax.set_ylabel("cavity volume (mL)")
ax.legend()
ax.set_title("Phantom at 48^3: the cavity volume through one cycle")

# %%
# The motion in modal space: the displacement of every frame from the first,
# projected onto the lattice's modes by the fast transform.

nodes = np.array([f.fit.surface.nodes for f in tracked])  # (T, N, 3) mm
spectrum = motion_spectrum(start.lattice, nodes)
print(
    "modes for 95 % / 99 % of the motion:",
    spectrum.modes_for(0.95),
    spectrum.modes_for(0.99),
)
