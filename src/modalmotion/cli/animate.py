"""``modalmotion animate``: animate a tracked motion in modal space and export it."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console

from modalmotion._typing import FloatArray
from modalmotion.animate import ModalAnimation
from modalmotion.animate.modal import check_frames_fit
from modalmotion.cli._output import print_summary
from modalmotion.cli.options import track_folder
from modalmotion.core import Lattice
from modalmotion.errors import InputError
from modalmotion.io.atomic import check_output_folder, output_folder
from modalmotion.io.tracks import load_track

__all__ = ["register"]

_FORMATS = ("glb", "vtp", "obj", "ply", "gif", "mp4")


def _export(
    out: Path,
    formats: list[str],
    frames: FloatArray,
    faces: Any,
    t: FloatArray,
    *,
    n_frames: int,
) -> list[Path]:
    """Write the animation in each format asked for; return the files."""
    from modalmotion.io.gltf import save_glb
    from modalmotion.io.meshes import save_mesh_series, save_vtp_series
    from modalmotion.io.render import render_gif, render_images, save_mp4

    fps = n_frames / max(t[-1], 1e-9) if t[-1] > 0 else 10
    written: list[Path] = []
    for fmt in formats:
        if fmt == "glb":
            written.append(save_glb(out / "animation.glb", frames, faces, t))
        elif fmt == "vtp":
            u = frames - frames[0]
            written.append(
                save_vtp_series(
                    out, "animation", frames, faces, t, point_data={"displacement": u}
                )
            )
        elif fmt in ("obj", "ply"):
            written += save_mesh_series(out, "animation", frames, faces, fmt=fmt)[:1]
        elif fmt == "mp4":
            images = render_images(frames, faces, size=(480, 480))
            written.append(save_mp4(out / "animation.mp4", images, fps=fps))
        else:
            written.append(render_gif(out / "animation.gif", frames, faces, fps=fps))
    return written


def run_animate(args: argparse.Namespace) -> int:
    """Interpolate the tracked frames' modal amplitudes and write the exports."""
    folder = track_folder(args.result)
    track = folder / "track.npz"
    formats = [f.strip() for f in args.format.split(",") if f.strip()]
    unknown = [f for f in formats if f not in _FORMATS]
    if unknown or not formats:
        raise InputError(
            f"--format {args.format!r}: give some of {', '.join(_FORMATS)}, "
            "comma-separated"
        )
    data = load_track(track)
    nodes, times, grid = data["nodes"], data["times"], data["grid"]
    faces = data.get("faces", np.zeros((0, 3), dtype=np.int64))
    if len(grid) != 2 or len(faces) == 0:
        raise InputError(f"{args.result!r} is a contour track; animate needs a surface")
    if len(nodes) < 2:
        raise InputError("the track has a single frame; there is nothing to animate")
    lattice = Lattice.cylinder(int(grid[0]), int(grid[1]))
    p = lattice.n_nodes if args.modes is None else args.modes
    if not 1 <= p <= lattice.n_nodes:
        raise InputError(f"--modes {args.modes} is outside 1..{lattice.n_nodes}")
    if args.frames < 2:
        raise InputError(f"--frames {args.frames} must be at least 2")
    check_frames_fit(args.frames, lattice.n_nodes, hint="give fewer --frames")
    out = Path(args.out)
    check_output_folder(out)
    anim = ModalAnimation.from_states(lattice, nodes, times)
    step = float(times[1] - times[0])
    if args.easing == "periodic":
        t = np.linspace(times[0], times[-1] + step, args.frames, endpoint=False)
    else:
        t = np.linspace(times[0], times[-1], args.frames)
    frames = anim.frames(t, easing=args.easing, p=p)
    t = t - t[0]
    with output_folder(out) as folder:  # a new folder appears when complete
        written = [
            out / p.relative_to(folder)
            for p in _export(folder, formats, frames, faces, t, n_frames=args.frames)
        ]
    console = Console(highlight=False)
    rms = float(np.sqrt(np.mean((anim.frames(times, p=p) - nodes) ** 2)))
    print_summary(
        console,
        f"animated {len(nodes)} tracked frames into {args.frames} "
        f"({args.easing}, {p} modes)",
        [("RMS error at the tracked frames (mm)", rms)],
        written,
    )
    return 0


def register(sub: Any) -> None:
    """Add the ``animate`` subcommand."""
    p = sub.add_parser(
        "animate",
        help="animate a tracked motion in modal space and export it",
        description="Interpolate the modal amplitudes of a track folder's frames "
        "(level of detail by --modes) and write glTF, VTP+PVD, OBJ, PLY, GIF or MP4.",
    )
    p.add_argument("result", metavar="DIR", help="a track folder (track.npz)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument(
        "--frames", type=int, default=30, help="frames to write (default 30)"
    )
    p.add_argument("--modes", type=int, help="modes kept (default all)")
    p.add_argument(
        "--easing",
        choices=["linear", "eased", "periodic"],
        default="periodic",
        help="interpolation between tracked frames (default periodic: a loop)",
    )
    p.add_argument(
        "--format",
        default="glb,vtp",
        help=f"comma-separated, of {', '.join(_FORMATS)} (default glb,vtp)",
    )
    p.set_defaults(run=run_animate)
