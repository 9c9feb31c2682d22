"""GIF renderings of an animated mesh for slides (matplotlib, Pillow writer).

Software rendering with matplotlib's ``Poly3DCollection`` (no display, no
GPU): faces shaded by a fixed light and coloured by the displacement
magnitude from frame 0. Written atomically.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion.errors import InputError
from modalmotion.io.atomic import atomic_path

__all__ = ["render_gif"]


def render_gif(
    path: str | os.PathLike[str],
    frames: Any,
    faces: Any,
    *,
    fps: float = 10.0,
    title: str = "",
    view: tuple[float, float] = (20.0, -60.0),
    size: tuple[float, float] = (4.0, 4.0),
    dpi: int = 80,
) -> Path:
    """Render ``frames (T, N, 3)`` (mm) of a triangle mesh ``faces (F, 3)`` to a GIF.

    Parameters
    ----------
    path : path
        Output ``.gif``.
    frames : array_like, shape (T, N, 3)
    faces : array_like of int, shape (F, 3)
    fps : float, default 10
        Frames per second of the GIF.
    title : str
    view : (elevation, azimuth)
        Camera angles (degrees).
    size, dpi
        Figure size (inches) and resolution.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import cm
    from matplotlib.animation import FuncAnimation, PillowWriter
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    x = np.asarray(frames, dtype=np.float64)
    if x.ndim != 3 or x.shape[2] != 3 or not np.all(np.isfinite(x)):
        raise InputError(f"frames of shape {x.shape} must be finite (T, N, 3)")
    f = np.asarray(faces, dtype=np.int64)
    if f.ndim != 2 or f.shape[1] != 3 or f.min() < 0 or f.max() >= x.shape[1]:
        raise InputError(f"faces of shape {f.shape} must index the {x.shape[1]} nodes")
    if not fps > 0:
        raise InputError(f"fps={fps} must be positive")
    magnitude = np.linalg.norm(x - x[:1], axis=2)[:, f].mean(axis=2)  # (T, F)
    top = float(magnitude.max()) or 1.0
    light = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    fig = plt.figure(figsize=size, dpi=dpi)
    ax = fig.add_subplot(projection="3d")
    lo, hi = x.reshape(-1, 3).min(axis=0), x.reshape(-1, 3).max(axis=0)
    centre, half = (lo + hi) / 2, float((hi - lo).max()) / 2
    ax.set(
        xlim=(centre[0] - half, centre[0] + half),
        ylim=(centre[1] - half, centre[1] + half),
        zlim=(centre[2] - half, centre[2] + half),
    )
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(*view)
    ax.set_axis_off()
    if title:
        ax.set_title(title, fontsize=9)
    mesh = Poly3DCollection(x[0][f], linewidths=0)
    ax.add_collection3d(mesh)

    def draw(t: int) -> Any:
        tri = x[t][f]
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
        shade = 0.35 + 0.65 * np.abs(n @ light)
        rgba = cm.viridis(magnitude[t] / top)
        rgba[:, :3] *= shade[:, None]
        mesh.set_verts(tri)
        mesh.set_facecolor(rgba)
        return (mesh,)

    anim = FuncAnimation(fig, draw, frames=len(x), blit=False)
    target = Path(path)
    with atomic_path(target) as tmp:
        named = tmp.with_name(tmp.name + ".gif")
        anim.save(str(named), writer=PillowWriter(fps=max(1, round(fps))))
        os.replace(named, tmp)
    plt.close(fig)
    return target
