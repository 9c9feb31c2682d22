"""``modalmotion mesh MESH --out DIR``: any mesh animated by embedded analytic modes.

The mesh is embedded in a volume lattice on its bounding box; the lattice's
lowest modes, evaluated at every vertex (:class:`~modalmotion.core.EmbeddedModes`),
deform it. Written into DIR: ``NAME_push.glb`` (a push ringing down),
``NAME_cycle.glb`` (a looping modal "expression"), ``NAME_push.gif`` /
``.mp4`` (shaded renderings), ``NAME.mmscene`` and ``NAME.html`` (the
viewer: an embedded scene, the modes evaluated in the shader from the
lattice's wave numbers and each vertex's position, nothing of size ``N x p``
in the file) and ``NAME.json`` (the figures).
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console

from modalmotion._typing import FloatArray
from modalmotion.animate import (
    cycle_amplitudes,
    frames_of,
    frequency_scale,
    push_amplitudes,
)
from modalmotion.cli._output import print_summary, progress_bar
from modalmotion.core import EmbeddedModes
from modalmotion.errors import InputError
from modalmotion.imaging.surface import vertex_normals
from modalmotion.io.atomic import (
    output_folder,
    refuse_overwrite,
    save_bytes,
    save_json,
)

__all__ = [
    "MeshMedia",
    "add_animation_options",
    "mesh_scene",
    "register",
    "write_mesh_media",
]


class MeshMedia:
    """What :func:`write_mesh_media` needs: the options of a mesh animation."""

    def __init__(
        self,
        *,
        modes: int = 30,
        nodes: int = 16,
        frames: int = 36,
        duration: float = 3.0,
        size: tuple[int, int] = (480, 480),
        view: tuple[float, float] = (15.0, -60.0),
        color: Any = None,
        amplitude: float | None = None,
        render: tuple[str, ...] | None = None,
        keyframes: int = 12,
        scene: bool = True,
        eye: tuple[float, float, float] | None = None,
    ) -> None:
        if not 1 <= modes <= 1000:
            raise InputError(f"--modes {modes} is outside 1..1000")
        if not 2 <= frames <= 600:
            raise InputError(f"--frames {frames} is outside 2..600")
        if not 0.01 <= duration <= 3600:  # 1e-300 s overflowed the ring-down
            raise InputError(
                f"--duration {duration:g} must be in [0.01, 3600]: the animation's "
                "length in seconds"
            )
        if amplitude is not None and not 0 < amplitude <= 1e6:
            raise InputError(
                f"--amplitude {amplitude:g} must be a displacement in (0, 1e6] mm"
            )
        if not all(math.isfinite(v) for v in view):
            raise InputError(f"--view {view[0]:g},{view[1]:g} must be finite degrees")
        if size[0] % 16 or size[1] % 16 or min(size) < 64:
            raise InputError(
                f"--size {size[0]}x{size[1]} must be multiples of 16, >= 64"
            )
        self.modes, self.nodes, self.frames = modes, nodes, frames
        self.duration, self.size, self.view = duration, size, view
        self.color, self.amplitude = color, amplitude
        self.render = render  # which pushes get a GIF and an MP4 (None: all)
        self.keyframes = max(2, keyframes)  # frames kept in a .glb (it interpolates)
        self.scene = scene
        self.eye = eye  # the viewer's camera direction (default: from the view)


SMALL_MESH_MM = 1.0
"""A mesh less than this across (mm) gets a note on its units: no anatomy is
that small, and meshes exported in metres are (a 20 cm head: 0.2)."""


def _unit_notes(extent: float) -> list[str]:
    """A note on the units of a mesh ``extent`` mm across, if it is that small."""
    if extent >= SMALL_MESH_MM:
        return []
    return [  # a CAD or scanner export in metres
        f"the mesh is {extent:.3g} across, read as mm; if its units are metres, "
        "scale it by 1000 (every output is in mm)"
    ]


def facing_vertex(points: Any, toward: Any) -> int:
    """The vertex farthest along ``toward`` (the camera's side), to push."""
    x = np.asarray(points)
    return int(np.argmax((x - x.mean(axis=0)) @ np.asarray(toward, dtype=np.float64)))


def write_mesh_media(
    out: Path,
    name: str,
    points: Any,
    faces: Any,
    options: MeshMedia,
    *,
    console: Console,
    pushes: dict[str, int] | None = None,
    notes: list[str] | None = None,
) -> dict[str, Any]:
    """Embed, animate, render and write the mesh's files; return the figures.

    ``notes`` (what the terminal warns of) go into ``NAME.json`` as well,
    after a note on the units of a mesh under :data:`SMALL_MESH_MM` across.
    """
    from modalmotion.io.render import camera_direction

    x = np.asarray(points, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    t0 = time.perf_counter()
    emb = EmbeddedModes.around(x, options.modes, nodes=options.nodes)
    setup_s = time.perf_counter() - t0
    size = np.ptp(x, axis=0)
    extent = float(size.max())
    said = [*_unit_notes(extent), *(notes or [])]
    peak = options.amplitude if options.amplitude is not None else 0.04 * extent
    times = np.linspace(0.0, options.duration, options.frames)
    toward = camera_direction(*options.view)
    where = pushes or {"push": facing_vertex(x, toward)}
    media = _Media(out, name, emb, x, f, times, peak, options)
    figures: dict[str, Any] = {
        "vertices": len(x),
        "faces": len(f),
        "size_mm": [float(e) for e in size],
        "lattice": list(emb.lattice.shape),
        "modes": emb.n_modes,
        "setup_seconds": setup_s,
        "pushes": {},
        "notes": said,
    }
    with progress_bar(console) as bar:
        task = bar.add_task("animating", total=len(where) + 2)
        for label, vertex in where.items():
            figures["pushes"][label] = media.push(label, vertex, bar, task)
            bar.advance(task)
        bar.update(task, description="modal cycle")
        media.cycle()
        bar.advance(task)
        if options.scene:
            media.scene(where[next(iter(where))], tuple(toward))
        figures["scene"] = options.scene
        bar.advance(task)
    save_json(out / f"{name}.json", figures)
    media.written.append(out / f"{name}.json")
    figures["written"] = [p.name for p in media.written]
    return figures


class _Media:
    """The files of one embedded mesh: pushes, the modal cycle, the scene."""

    def __init__(
        self,
        out: Path,
        name: str,
        emb: EmbeddedModes,
        x: FloatArray,
        faces: Any,
        times: FloatArray,
        peak: float,
        options: MeshMedia,
    ) -> None:
        self.out, self.name, self.emb, self.x, self.faces = out, name, emb, x, faces
        self.times, self.peak, self.options = times, peak, options
        self.period = options.duration / 2.5
        self.normals = vertex_normals(x, faces)
        self.keep = _keys(len(times), options.keyframes)
        self.written: list[Path] = []

    def push(self, label: str, vertex: int, bar: Any, task: Any) -> dict[str, Any]:
        """A push at one vertex: its glTF, and its GIF / MP4 when rendered."""
        from modalmotion.io.gltf import save_glb
        from modalmotion.io.render import render_images, save_gif, save_mp4

        o, x = self.options, self.x
        q = push_amplitudes(
            self.emb,
            x[vertex],
            -self.normals[vertex],
            self.times,
            peak_mm=self.peak,
            points=x,
            period=self.period,
        )
        t1 = time.perf_counter()
        frames = frames_of(self.emb, x, q)
        per_frame = (time.perf_counter() - t1) / len(q)
        stem = self.out / f"{self.name}_{label}"
        save_glb(
            stem.with_suffix(".glb"),
            frames[self.keep],
            self.faces,
            self.times[self.keep],
            name=f"{self.name}_{label}",
        )
        self.written.append(stem.with_suffix(".glb"))
        if o.render is None or label in o.render:
            bar.update(task, description=f"rendering {label}")
            images = render_images(
                frames,
                self.faces,
                view=o.view,
                size=o.size,
                color=o.color,
                tint=o.color is not None,
            )
            fps = o.frames / o.duration
            save_gif(stem.with_suffix(".gif"), images, fps=fps)
            save_mp4(stem.with_suffix(".mp4"), images, fps=fps)
            self.written += [stem.with_suffix(s) for s in (".gif", ".mp4")]
        return {
            "vertex": int(vertex),
            "position_mm": [round(float(v), 3) for v in x[vertex]],
            "peak_mm": self.peak,
            "reconstruct_seconds_per_frame": per_frame,
        }

    def cycle(self) -> None:
        """The modal cycle's glTF."""
        from modalmotion.io.gltf import save_glb

        q = cycle_amplitudes(
            self.emb,
            self.x,
            self.times,
            peak_mm=self.peak,
            period=self.options.duration,
        )
        frames = frames_of(self.emb, self.x, q[self.keep])
        path = self.out / f"{self.name}_cycle.glb"
        save_glb(
            path, frames, self.faces, self.times[self.keep], name=f"{self.name}_cycle"
        )
        self.written.append(path)

    def scene(self, vertex: int, toward: Any) -> None:
        """The viewer's scene (the first push) and its HTML page."""
        from modalmotion.viewer.page import write_html
        from modalmotion.viewer.scene import encode_scene

        emb, x = self.emb, self.x
        scene = mesh_scene(
            emb, x, self.faces, self.times, self.normals, vertex, peak=self.peak,
            period=self.period,
            title=f"{self.name}: {len(x):,} vertices in the modes of a "
            f"{'x'.join(map(str, emb.lattice.shape))} lattice",
            eye=self.options.eye or toward,
        )  # fmt: skip
        data = encode_scene(scene)
        save_bytes(self.out / f"{self.name}.mmscene", data)
        write_html(self.out / f"{self.name}.html", data, scene.title)
        self.written += [
            self.out / f"{self.name}.mmscene",
            self.out / f"{self.name}.html",
        ]


def mesh_scene(
    emb: EmbeddedModes,
    points: Any,
    faces: Any,
    times: Any,
    normals: Any,
    vertex: int,
    *,
    peak: float,
    period: float,
    title: str,
    eye: tuple[float, float, float] = (0.4, -1.0, 0.5),
) -> Any:
    """A viewer scene of a mesh pushed at ``vertex``, its modes evaluated in the page.

    An embedded scene: the lattice's wave numbers and box, nothing of size
    ``N x p``; the in-page oscillators get the push's frequencies.
    """
    from modalmotion.viewer.scene import MAX_EMBEDDED_MODES, Scene

    if emb.n_modes > MAX_EMBEDDED_MODES:  # the viewer shows the lowest ones
        emb = EmbeddedModes(
            emb.lattice.lowest_modes(MAX_EMBEDDED_MODES), emb.origin, emb.size
        )
    q = push_amplitudes(
        emb,
        points[vertex],
        -normals[vertex],
        times,
        peak_mm=peak,
        points=points,
        period=period,
    )
    return Scene.from_embedded(
        emb,
        points,
        faces,
        times,
        q,
        omega2=np.asarray(emb.omega2) * frequency_scale(emb, period) ** 2,
        title=title,
        eye=eye,
    )


def _keys(count: int, keyframes: int) -> Any:
    """Indices of at most ``keyframes`` frames, evenly spread, first and last kept."""
    return np.unique(
        np.round(np.linspace(0, count - 1, min(count, keyframes))).astype(int)
    )


def _pair(text: str, what: str, kind: type = float) -> tuple[Any, Any]:
    parts = text.lower().replace("x", ",").split(",")
    try:
        a, b = (kind(v) for v in parts)
    except ValueError:
        raise InputError(f"{what} {text!r} must be two numbers") from None
    return a, b


def run_mesh(args: argparse.Namespace) -> int:
    """Read, check, embed, animate and write a mesh."""
    from modalmotion.io.mesh_input import load_mesh

    out = Path(args.out)
    name = Path(args.mesh).name.split(".")[0] or "mesh"
    options = MeshMedia(
        modes=args.modes,
        nodes=args.nodes,
        frames=args.frames,
        duration=args.duration,
        size=_pair(args.size, "--size", int),
        view=_pair(args.view, "--view"),
        amplitude=args.amplitude,
    )
    suffixes = (
        "_push.glb",
        "_push.gif",
        "_push.mp4",
        "_cycle.glb",
        ".mmscene",
        ".html",
        ".json",
    )
    refuse_overwrite([out / f"{name}{s}" for s in suffixes], [args.mesh])
    mesh = load_mesh(args.mesh)
    console = Console(highlight=False)
    with output_folder(out) as folder:
        figures = write_mesh_media(
            folder, name, mesh.points, mesh.faces, options, console=console
        )
    push = figures["pushes"]["push"]
    print_summary(
        console,
        f"{name}: {figures['vertices']:,} vertices, {figures['faces']:,} triangles",
        [
            ("size (mm, as read)", " x ".join(f"{e:.3g}" for e in figures["size_mm"])),
            ("embedding lattice", "x".join(map(str, figures["lattice"]))),
            ("modes", str(figures["modes"])),
            ("set-up (s)", figures["setup_seconds"]),
            ("reconstruction per frame (s)", push["reconstruct_seconds_per_frame"]),
            ("push at vertex", str(push["vertex"])),
            ("triangles dropped (repeated vertex)", str(mesh.dropped)),
            ("vertices dropped (in no triangle)", str(mesh.unreferenced)),
        ],
        [out / n for n in figures["written"]],
    )
    for note in figures["notes"]:
        console.print(f"note: {note}")
    return 0


def register(sub: Any) -> None:
    """Add the ``mesh`` subcommand."""
    p = sub.add_parser(
        "mesh",
        help="animate any mesh with the analytic modes of an embedding lattice",
        description="Read a triangle mesh (STL, OBJ, PLY, OFF, VTK, VTU, VTP, glTF), "
        "embed it in a volume lattice on its bounding box and deform it with the "
        "lattice's lowest modes evaluated at every vertex: a push ringing down and "
        "a looping modal cycle, written as .glb, shaded GIF and MP4, and a viewer "
        "scene, into DIR.",
    )
    p.add_argument("mesh", metavar="MESH", help="the mesh file")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    add_animation_options(p, frames=36, amplitude=None, view="15,-60")
    p.set_defaults(run=run_mesh)


def add_animation_options(
    p: Any, *, frames: int, amplitude: float | None, view: str
) -> None:
    """The options of an embedded-mode animation (``mesh`` and ``head``)."""
    p.add_argument("--modes", type=int, default=30, help="modes (default 30)")
    p.add_argument(
        "--nodes",
        type=int,
        default=16,
        help="lattice nodes along the longest side of the box (default 16)",
    )
    p.add_argument(
        "--frames", type=int, default=frames, help=f"frames (default {frames})"
    )
    p.add_argument(
        "--duration", type=float, default=3.0, help="seconds of animation (default 3)"
    )
    p.add_argument(
        "--amplitude",
        type=float,
        default=amplitude,
        help="largest displacement, mm (default "
        + ("4 %% of the mesh's size)" if amplitude is None else f"{amplitude:g})"),
    )
    p.add_argument("--size", default="480x480", help="GIF/MP4 pixels (default 480x480)")
    p.add_argument(
        "--view",
        default=view,
        help=f"camera elevation,azimuth in degrees (default {view})",
    )
