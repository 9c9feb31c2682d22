"""Renderings of an animated mesh for slides: GIF and MP4, no display, no GPU.

Two software renderers. :func:`render_gif` draws small meshes with
matplotlib's ``Poly3DCollection`` (painter's algorithm). :func:`render_images`
is a z-buffer rasteriser in numpy for meshes of any size (hundreds of
thousands of triangles): every triangle is sampled at about two points per
pixel it covers (barycentric, at least one), each sample keeps the depth,
the interpolated Lambert shading (two lights, per-vertex normals) and the
colour, the nearest sample wins each pixel; a pixel that the near surface's
samples missed (and that would show the far side) is recognised by its
depth (3 % of the depth range behind a neighbour) and takes the mean of its
neighbours; the image is rendered at twice the size and averaged down
(anti-aliasing). The camera is
orthographic, aimed by elevation and azimuth as in matplotlib (azimuth 0
looks from +x, 90 from +y), fitted to the extent of all frames so that the
mesh does not jump. :func:`save_gif` (Pillow) and :func:`save_mp4`
(imageio-ffmpeg's ffmpeg, H.264) write the frames atomically.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core._validate import check_fits_in_memory
from modalmotion.errors import InputError
from modalmotion.imaging.surface import vertex_normals
from modalmotion.io.atomic import atomic_path

__all__ = ["camera_direction", "render_gif", "render_images", "save_gif", "save_mp4"]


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


def camera_direction(elevation: float, azimuth: float) -> FloatArray:
    """Unit vector from the scene toward the camera of (elevation, azimuth) degrees.

    Matplotlib's convention: azimuth 0 looks from +x, 90 from +y.
    """
    el, az = np.deg2rad(elevation), np.deg2rad(azimuth)
    return np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])


def _camera(elevation: float, azimuth: float) -> FloatArray:
    """Rows: screen right, screen up, toward the viewer (world axes)."""
    toward = camera_direction(elevation, azimuth)
    up0 = np.array([0.0, 0.0, 1.0])
    right = np.cross(up0, toward)
    if np.linalg.norm(right) < 1e-9:
        right = np.array([0.0, 1.0, 0.0])
    right /= np.linalg.norm(right)
    up = np.cross(toward, right)
    return np.stack([right, up, toward])


def render_images(
    frames: Any,
    faces: Any,
    *,
    view: tuple[float, float] = (15.0, -60.0),
    size: tuple[int, int] = (480, 480),
    color: Any = None,
    background: tuple[int, int, int] = (255, 255, 255),
    margin: float = 0.04,
    tint: bool = False,
) -> Any:
    """Shaded images of a triangle mesh's frames, ``(T, H, W, 3)`` uint8.

    Parameters
    ----------
    frames : array_like, shape (T, N, 3)
        Vertex positions (mm) per frame.
    faces : array_like of int, shape (F, 3)
    view : (elevation, azimuth)
        Camera angles (degrees).
    size : (width, height)
        Pixels.
    color : None, (3,) or (T, N) array
        One RGB colour in [0, 1] for the surface (skin, say), or a value per
        vertex and frame mapped through a light blue-grey / sand / vermilion
        ramp; default: the displacement magnitude from frame 0 on that ramp.
    background : (int, int, int)
        RGB of the empty pixels.
    margin : float
        Fraction of the image left around the mesh.
    tint : bool
        With one RGB ``color``: blend it toward vermilion by the
        displacement magnitude from frame 0 (where the surface moves).
    """
    import scipy.ndimage as ndi

    x = np.asarray(frames, dtype=np.float64)
    if x.ndim != 3 or x.shape[2] != 3 or len(x) == 0 or not np.all(np.isfinite(x)):
        raise InputError(f"frames of shape {x.shape} must be finite (T, N, 3)")
    f = np.asarray(faces, dtype=np.int64)
    if f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
        raise InputError(f"faces of shape {f.shape} must be (F >= 1, 3)")
    if f.min() < 0 or f.max() >= x.shape[1]:
        raise InputError(f"faces must index the {x.shape[1]} vertices")
    width, height = (int(v) for v in size)
    if not (16 <= width <= 8192 and 16 <= height <= 8192):
        raise InputError(f"size {size!r} must be 16..8192 pixels each way")
    rot = _camera(*view)
    scr = x @ rot.T  # (T, N, 3): right, up, toward
    lo, hi = (
        scr[..., :2].reshape(-1, 2).min(axis=0),
        scr[..., :2].reshape(-1, 2).max(axis=0),
    )
    sw, sh = 2 * width, 2 * height  # supersampled
    scale = (1 - 2 * margin) * min(
        sw / max(hi[0] - lo[0], 1e-9), sh / max(hi[1] - lo[1], 1e-9)
    )
    centre = (lo + hi) / 2
    if color is None:
        values = np.linalg.norm(x - x[:1], axis=2)
    elif np.ndim(color) == 2:
        values = np.asarray(color, dtype=np.float64)
        if values.shape != x.shape[:2]:
            raise InputError(f"color of shape {values.shape} must be {x.shape[:2]}")
    else:
        values = None
        rgb = np.asarray(color, dtype=np.float64).reshape(3)
    if tint:
        moved = np.linalg.norm(x - x[:1], axis=2)
        moved_top = float(moved.max()) or 1.0
    if values is not None:
        top = float(np.abs(values).max()) or 1.0
        # a light ramp that shading cannot drown: blue-grey, sand, vermilion
        stops = np.array([[0.78, 0.82, 0.90], [0.98, 0.86, 0.50], [0.90, 0.33, 0.22]])
        ramp = np.linspace(0, 1, 256)
        lut = np.stack(
            [np.interp(ramp, [0.0, 0.5, 1.0], stops[:, c]) for c in range(3)], axis=1
        )
    lights = np.array([[0.35, 0.55, 0.75], [-0.6, 0.2, 0.3]])
    lights /= np.linalg.norm(lights, axis=1, keepdims=True)
    lights = lights @ rot  # fixed to the camera
    images = np.empty((len(x), height, width, 3), dtype=np.uint8)
    rng = np.random.default_rng(0)
    tolerance = 0.03 * float(np.ptp(scr[..., 2]) or 1.0)
    # samples fixed on the surface for every frame (no flicker): counts from
    # the largest projected area over the frames
    area = np.zeros(len(f))
    for t in range(len(x)):
        tri = (scr[t, :, :2] * scale)[f]
        area = np.maximum(
            area,
            0.5
            * np.abs(
                (tri[:, 1, 0] - tri[:, 0, 0]) * (tri[:, 2, 1] - tri[:, 0, 1])
                - (tri[:, 2, 0] - tri[:, 0, 0]) * (tri[:, 1, 1] - tri[:, 0, 1])
            ),
        )
    count = np.maximum(np.ceil(2.0 * area).astype(np.int64), 1)
    total = int(count.sum())  # at most 8 samples per pixel whatever the triangles
    if total > 8 * sw * sh + len(f):
        count = np.maximum((count * ((8 * sw * sh) / total)).astype(np.int64), 1)
    check_fits_in_memory(  # the samples' weights, indices and per-frame values
        int(count.sum() + len(x)) * 160 + sw * sh * 64,
        f"a {width}x{height} rendering of {len(f):,} triangles",
        "render fewer triangles or a smaller size",
    )
    owner = np.repeat(np.arange(len(f)), count)
    a, b = rng.random(len(owner)), rng.random(len(owner))
    fold = a + b > 1  # uniform in the triangle: fold the unit square
    a, b = np.where(fold, 1 - a, a), np.where(fold, 1 - b, b)
    first = np.concatenate(([0], np.cumsum(count)[:-1]))[count == 1]
    a[first], b[first] = 1.0 / 3.0, 1.0 / 3.0  # one sample: the centroid
    w0, w1, w2 = 1 - a - b, a, b
    c0, c1, c2 = f[owner, 0], f[owner, 1], f[owner, 2]

    def blend(values: Any, at: Any = None) -> Any:
        if at is None:
            return w0 * values[c0] + w1 * values[c1] + w2 * values[c2]
        i0, i1, i2 = c0[at], c1[at], c2[at]
        return (
            w0[at, None] * values[i0]
            + w1[at, None] * values[i1]
            + w2[at, None] * values[i2]
        )

    for t in range(len(x)):
        p2 = (scr[t, :, :2] - centre) * scale + [sw / 2, sh / 2]
        depth = scr[t, :, 2]
        normals = vertex_normals(x[t], f)
        lam = np.clip(normals @ lights.T, 0.0, None)
        back = (normals @ rot[2]) < 0  # seen from behind: light the other side
        lam = np.where(back[:, None], np.clip(-(normals @ lights.T), 0, None), lam)
        shade = 0.22 + 0.62 * lam[:, 0] + 0.22 * lam[:, 1]
        if values is not None:
            idx = np.clip((values[t] / top * 255).astype(int), 0, 255)
            vcol = lut[idx] * shade[:, None]
        elif tint:
            m = np.clip(moved[t] / moved_top, 0.0, 1.0)[:, None]
            red = np.array([0.92, 0.28, 0.18])
            vcol = (rgb[None, :] * (1 - 0.7 * m) + red[None, :] * 0.7 * m) * shade[
                :, None
            ]
        else:
            vcol = rgb[None, :] * shade[:, None]
        # the samples, then the vertices (so that slivers leave no holes)
        u = np.concatenate([blend(p2[:, 0]), p2[:, 0]])
        v = sh - np.concatenate([blend(p2[:, 1]), p2[:, 1]])
        z = np.concatenate([blend(depth), depth])
        ui, vi = np.floor(u).astype(np.int64), np.floor(v).astype(np.int64)
        ok = np.nonzero((ui >= 0) & (ui < sw) & (vi >= 0) & (vi < sh))[0]
        pix = vi[ok] * sw + ui[ok]
        zbuf = np.full(sh * sw, -np.inf)
        np.maximum.at(zbuf, pix, z[ok])  # the nearest depth at each pixel
        win = ok[z[ok] >= zbuf[pix]]
        n_samples = len(owner)
        from_sample = win[win < n_samples]
        from_vertex = win[win >= n_samples] - n_samples
        canvas = np.zeros((sh * sw, 3))
        canvas[vi[from_sample] * sw + ui[from_sample]] = blend(vcol, from_sample)
        canvas[vi[from_vertex + n_samples] * sw + ui[from_vertex + n_samples]] = vcol[
            from_vertex
        ]
        depth_image = zbuf.reshape(sh, sw)
        filled = np.isfinite(depth_image)
        # a pixel that no sample of the near surface hit shows the far one:
        # much deeper than a neighbour, it is a hole of the near surface
        near = ndi.maximum_filter(depth_image, size=3, mode="constant", cval=-np.inf)
        front = filled & (depth_image >= near - tolerance)
        big = _fill_holes(canvas.reshape(sh, sw, 3), front)
        big[~_covered(front)] = np.asarray(background) / 255.0
        big = np.clip(big, 0, 1)
        small = big.reshape(height, 2, width, 2, 3).mean(axis=(1, 3))
        images[t] = np.round(255 * small).astype(np.uint8)
    return images


def _covered(filled: Any) -> Any:
    """Pixels of the surface: the samples' pixels and the pin-holes between them."""
    import scipy.ndimage as ndi

    return filled | ndi.binary_closing(filled, structure=np.ones((3, 3)))


def _fill_holes(image: Any, filled: Any) -> Any:
    """Pixels no sample fell in take the mean of their filled neighbours."""
    import scipy.ndimage as ndi

    weight = ndi.uniform_filter(filled.astype(np.float64), size=3, mode="constant")
    out = image.copy()
    holes = ~filled & (weight > 0)
    for c in range(3):
        mean = ndi.uniform_filter(image[..., c] * filled, size=3, mode="constant")
        out[..., c][holes] = mean[holes] / weight[holes]
    return out


def save_gif(path: str | os.PathLike[str], images: Any, *, fps: float = 12.0) -> Path:
    """Write ``images (T, H, W, 3)`` uint8 as a looping GIF (Pillow), atomically."""
    from PIL import Image

    frames = _images(images)
    if not fps > 0:
        raise InputError(f"fps={fps} must be positive")
    pics = [
        Image.fromarray(im).quantize(colors=255, method=Image.Quantize.MEDIANCUT)
        for im in frames
    ]
    target = Path(path)
    with atomic_path(target) as tmp:
        pics[0].save(
            tmp,
            format="GIF",
            save_all=True,
            append_images=pics[1:],
            duration=max(20, round(1000 / fps)),
            loop=0,
        )
    return target


def save_mp4(path: str | os.PathLike[str], images: Any, *, fps: float = 24.0) -> Path:
    """Write ``images (T, H, W, 3)`` uint8 as an H.264 MP4 (imageio-ffmpeg), atomically.

    Width and height must be multiples of 16 (the codec's blocks).
    """
    import imageio_ffmpeg

    frames = _images(images)
    h, w = frames.shape[1:3]
    if h % 16 or w % 16:
        raise InputError(f"MP4 frames of {w}x{h} pixels must be multiples of 16")
    if not fps > 0:
        raise InputError(f"fps={fps} must be positive")
    target = Path(path)
    with atomic_path(target) as tmp:
        writer = imageio_ffmpeg.write_frames(
            str(tmp),
            (w, h),
            fps=fps,
            codec="libx264",
            quality=8,
            pix_fmt_out="yuv420p",
            macro_block_size=16,
            output_params=["-f", "mp4"],
        )
        writer.send(None)  # start ffmpeg
        try:
            for frame in frames:
                writer.send(np.ascontiguousarray(frame))
        finally:
            writer.close()
    return target


def _images(images: Any) -> Any:
    a = np.asarray(images)
    if a.ndim != 4 or a.shape[3] != 3 or a.dtype != np.uint8 or len(a) == 0:
        raise InputError(
            f"images of shape {a.shape} ({a.dtype}) must be (T, H, W, 3) uint8"
        )
    return a
