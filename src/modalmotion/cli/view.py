"""``modalmotion view``: the real-time browser viewer of a result."""

from __future__ import annotations

import argparse
import shutil
import subprocess
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console

from modalmotion.cli.options import check_named, track_folder
from modalmotion.core import Lattice
from modalmotion.errors import InputError
from modalmotion.io import refuse_overwrite
from modalmotion.io.atomic import atomic_path, check_output_files
from modalmotion.io.tracks import load_track
from modalmotion.viewer.page import serve, write_html
from modalmotion.viewer.scene import (
    MAGIC,
    encode_scene,
    read_scene,
    scene_from_nodes,
)

__all__ = ["register", "scene_bytes"]


def scene_bytes(result: str, n_modes: int) -> tuple[bytes, str]:
    """The scene file's bytes for RESULT (a .mmscene file, a track folder or a mesh)."""
    from modalmotion.io.mesh_input import MESH_SUFFIXES

    path = Path(result)
    if path.suffix.lower() in MESH_SUFFIXES:
        return _mesh_scene_bytes(path, n_modes)
    if path.is_dir() or path.name == "track.npz":
        path = track_folder(result)
        data = load_track(path / "track.npz")
        grid = tuple(int(v) for v in data["grid"])
        if len(grid) != 2:
            raise InputError(
                f"{result!r} holds a {len(grid)}D track (a contour); the viewer shows "
                "surfaces"
            )
        topology = str(data.get("topology", "sphere"))
        lattice = (
            Lattice.plane(*grid) if topology == "plane" else Lattice.cylinder(*grid)
        )
        scene = scene_from_nodes(
            lattice,
            data["nodes"],
            data["times"],
            data["faces"],
            n_modes=min(n_modes, lattice.n_nodes),
            title=f"{path.name}: tracked surface",
        )
        return encode_scene(scene), scene.title
    if path.is_file() and not _is_scene(path):
        raise InputError(
            f"{result!r} is neither a .mmscene file, a track folder nor a mesh "
            f"({', '.join(sorted(MESH_SUFFIXES))}); give one of those (images are "
            "tracked first: modalmotion track)"
        )
    scene = read_scene(path)  # validates
    return path.read_bytes(), scene.title or path.stem


def _is_scene(path: Path) -> bool:
    """Whether ``path`` is named as a scene or starts as one (a renamed file)."""
    if path.suffix.lower() == ".mmscene":
        return True
    try:
        with open(path, "rb") as f:
            return f.read(len(MAGIC)) == MAGIC
    except OSError:
        return False


def _mesh_scene_bytes(path: Path, n_modes: int) -> tuple[bytes, str]:
    """A mesh file as an embedded scene: pushed where it faces the camera."""
    from modalmotion.cli.mesh import facing_vertex, mesh_scene
    from modalmotion.core import EmbeddedModes
    from modalmotion.imaging.surface import vertex_normals
    from modalmotion.io.mesh_input import load_mesh

    mesh = load_mesh(path)
    x, f = mesh.points, mesh.faces
    emb = EmbeddedModes.around(x, min(n_modes, 100), nodes=16)
    eye = (0.4, -1.0, 0.5)  # the viewer's default camera
    scene = mesh_scene(
        emb,
        x,
        f,
        np.linspace(0.0, 3.0, 36),
        vertex_normals(x, f),
        facing_vertex(x, eye),
        peak=0.04 * float(np.ptp(x, axis=0).max()),
        period=1.2,
        title=f"{path.name}: {len(x):,} vertices, embedded modes",
        eye=eye,
    )
    return encode_scene(scene), scene.title


def screenshot(data: bytes, title: str, target: Path, *, browser: str) -> Path:
    """A PNG of the viewer page by headless Chromium (its --screenshot mode)."""
    exe = shutil.which(browser) or (browser if Path(browser).is_file() else None)
    if exe is None:
        raise InputError(
            f"no browser {browser!r} for --screenshot: install Chromium "
            "(apt-get install chromium) or give --browser PATH"
        )
    with tempfile.TemporaryDirectory() as tmp:
        page = write_html(Path(tmp) / "view.html", data, title)
        shot = Path(tmp) / "shot.png"
        cmd = [
            exe,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            f"--user-data-dir={tmp}/profile",
            "--window-size=1000,520",
            "--virtual-time-budget=4000",
            f"--screenshot={shot}",
            page.as_uri(),
        ]
        try:
            subprocess.run(cmd, capture_output=True, timeout=120, check=False)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise InputError(f"the browser {exe!r} failed ({exc})") from None
        if not shot.is_file():
            raise InputError(f"the browser {exe!r} wrote no screenshot")
        with atomic_path(target) as out:
            shutil.copyfile(shot, out)
    return target


def run_view(args: argparse.Namespace) -> int:
    """Write the self-contained page, or serve the viewer until Ctrl-C."""
    source = Path(args.result)
    inputs = [source / "track.npz", source] if source.is_dir() else [source]
    refuse_overwrite([args.html, args.screenshot], inputs)  # type: ignore[arg-type]
    check_named("--html", args.html, ".html", ".htm")
    check_named("--screenshot", args.screenshot, ".png")
    check_output_files(args.html, args.screenshot)
    data, title = scene_bytes(args.result, args.modes)
    console = Console(highlight=False)
    if args.screenshot:
        out = screenshot(data, title, Path(args.screenshot), browser=args.browser)
        console.print(f"wrote {out}")
        return 0
    if args.html:
        out = write_html(args.html, data, title)
        console.print(f"wrote {out} (opens without a server)")
        return 0
    with serve(data, title, port=args.port) as url:
        console.print(f"serving the viewer at {url}  (Ctrl-C to stop)")
        if args.seconds is not None:
            time.sleep(args.seconds)
            return 0
        try:
            while True:
                time.sleep(3600)
        except KeyboardInterrupt:
            return 0


def register(sub: Any) -> None:
    """Add the ``view`` subcommand."""
    p = sub.add_parser(
        "view",
        help="real-time browser viewer of a scene or a track folder",
        description="Serve the viewer on 127.0.0.1 (a free port, URL printed), or "
        "write one self-contained HTML file with --html.",
    )
    p.add_argument(
        "result",
        metavar="RESULT",
        help="a .mmscene file, a track folder, or a mesh file (STL, OBJ, PLY, OFF, "
        "VTK, VTU, VTP, glTF; animated by embedded modes)",
    )
    p.add_argument("--html", metavar="OUT", help="write a self-contained page instead")
    p.add_argument("--port", type=int, default=0, help="port (default: a free one)")
    p.add_argument(
        "--screenshot", metavar="PNG", help="write a PNG of the page instead"
    )
    p.add_argument(
        "--browser",
        default="chromium",
        help="browser for --screenshot (default chromium)",
    )
    p.add_argument(
        "--modes", type=int, default=60, help="modes of a track or a mesh (default 60)"
    )
    p.add_argument(
        "--seconds", type=float, help=argparse.SUPPRESS
    )  # tests: serve, stop
    p.set_defaults(run=run_view)
