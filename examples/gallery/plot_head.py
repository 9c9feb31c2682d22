"""
A real MR head pushed by the modes of an embedding lattice
==========================================================

The whole skin of ``pydeface``'s mean head (a real T1 volume) by marching
cubes at its native resolution, embedded in a 16-node volume lattice around
it: every vertex moves with the lattice's analytic modes, evaluated at its
position (nothing of size N x p is stored). A push at the nose, rendered as
the displacement's magnitude on a slice of the surface's vertices.
"""

import matplotlib.pyplot as plt
import numpy as np

from modalmotion.animate.embedded import frames_of, push_amplitudes
from modalmotion.core import EmbeddedModes
from modalmotion.imaging.head import face_landmarks, skin_surface
from modalmotion.io.data import mr_head_path
from modalmotion.io.images import load_volume

volume, affine = load_volume(mr_head_path())
points, faces = skin_surface(volume, affine)  # (N, 3) mm, (F, 3)
print(f"{len(points)} vertices, {len(faces)} triangles")
emb = EmbeddedModes.around(points, 30, nodes=16)
nose = face_landmarks(points)["nose"]
q = push_amplitudes(
    emb, points[nose], [0.0, -1.0, 0.0], [0.0, 0.1, 0.2], peak_mm=10.0, points=points
)
moved = frames_of(emb, points, q[1:2])[0]  # (N, 3) mm, 0.1 s after the push
u = np.linalg.norm(moved - points, axis=1)

# %%
# Every vertex keeps its own displacement; the picture shows one in 20 of
# them, seen from the side, coloured by how far each moved.

pick = slice(None, None, 20)
fig, ax = plt.subplots(figsize=(5.6, 5), constrained_layout=True)
art = ax.scatter(moved[pick, 1], moved[pick, 2], c=u[pick], s=0.5, cmap="viridis")
ax.set_aspect("equal")
ax.set_xlabel("y (mm, anterior)")
ax.set_ylabel("z (mm, superior)")
fig.colorbar(art, label="displacement (mm)")
ax.set_title("The head 0.1 s after a push at the nose")
