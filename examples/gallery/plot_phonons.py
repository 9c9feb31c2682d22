"""
Phonon branches of a body-centred cubic crystal
===============================================

The dynamical matrix ``D(k)`` turns one eigenproblem of size 3N into N
problems of size 3: one per allowed wave vector. The couplings below are the
project's ``examples/bcc.json`` (nearest and next-nearest neighbours).
"""

from pathlib import Path

import matplotlib.pyplot as plt

from modalmotion.core import bands, kpath
from modalmotion.io.couplings import load_couplings

here = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
couplings = load_couplings(here.parent / "bcc.json")
k, distance, ticks = kpath(couplings, "G-H-N-G-P", points_per_segment=60)
b = bands(couplings, k)

fig, ax = plt.subplots(figsize=(6, 3.6), constrained_layout=True)
ax.plot(distance, b.omega, color="tab:blue")
for x, _ in ticks:
    ax.axvline(x, color="0.8", lw=0.8)
ax.set_xticks([x for x, _ in ticks], [n.replace("G", "Γ") for _, n in ticks])
ax.set_xlim(distance[0], distance[-1])
ax.set_ylabel("ω (rad / s)")
ax.set_title("bcc: three branches along Γ-H-N-Γ-P")
print("highest frequency on the path:", float(b.omega.max()))
