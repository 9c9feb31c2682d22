"""``modalmotion head T1.nii.gz --out DIR``: the user's own MR head, whole, animated.

The skin of the whole head by marching cubes at the volume's native
resolution (:func:`~modalmotion.imaging.head.skin_surface`: smoothed
intensity level set, kept to the filled head, its largest piece; every
vertex kept), embedded in a volume lattice around the head and deformed by
its analytic modes: pushes at the nose, the chin and the cheek
(:func:`~modalmotion.imaging.head.face_landmarks`) and a modal
"expression" cycle. Written into DIR: ``head.ply`` (the surface),
``head_nose.glb`` / ``head_chin.glb`` / ``head_cheek.glb`` /
``head_cycle.glb``, ``head_nose.gif`` and ``.mp4`` (shaded, three-quarter
view), ``head.mmscene`` / ``head.html`` (the viewer) and ``head.json``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

from rich.console import Console

from modalmotion.cli._output import print_summary
from modalmotion.cli.mesh import (
    MeshMedia,
    _pair,
    add_animation_options,
    write_mesh_media,
)
from modalmotion.errors import InputError
from modalmotion.io.atomic import output_folder, refuse_overwrite

__all__ = ["register"]

SKIN = (0.87, 0.70, 0.60)
_OUTPUTS = (
    "head.ply",
    "head_nose.glb",
    "head_chin.glb",
    "head_cheek.glb",
    "head_cycle.glb",
    "head_nose.gif",
    "head_nose.mp4",
    "head.mmscene",
    "head.html",
    "head.json",
)


def _pushes(text: str) -> list[str]:
    """``--pushes``: a comma-separated choice among nose, chin and cheek."""
    chosen = [v.strip() for v in text.split(",") if v.strip()]
    unknown = sorted(set(chosen) - {"nose", "chin", "cheek"})
    if unknown or not chosen:
        raise InputError(
            f"--pushes {text!r}: choose among nose, chin and cheek, comma-separated"
        )
    return chosen


def _head_volume(path: str) -> tuple[Any, Any]:
    """One 3D volume (a 4D file with one volume too) and its affine."""
    from modalmotion.io.images import load_volume

    volume, affine = load_volume(path)
    if volume.ndim == 4 and volume.shape[3] == 1:
        volume = volume[..., 0]
    if volume.ndim != 3:
        raise InputError(
            f"{path!r} is {volume.ndim}D {volume.shape}; give one 3D head volume"
        )
    return volume, affine


def _print_head(
    console: Console,
    out: Path,
    figures: dict[str, Any],
    sizes: tuple[int, int],
    extract_s: float,
) -> None:
    """The summary table, the files written and the notes on the landmarks."""
    nose = next(iter(figures["pushes"].values()))
    print_summary(
        console,
        f"the whole head: {sizes[0]:,} vertices, {sizes[1]:,} triangles",
        [
            ("skin extraction (s)", extract_s),
            ("embedding lattice", "x".join(map(str, figures["lattice"]))),
            ("modes", str(figures["modes"])),
            ("modes set-up (s)", figures["setup_seconds"]),
            ("reconstruction per frame (s)", nose["reconstruct_seconds_per_frame"]),
            (
                "pushes at (mm)",
                "; ".join(
                    f"{k} {', '.join(f'{v:.0f}' for v in p['position_mm'])}"
                    for k, p in figures["pushes"].items()
                ),
            ),
        ],
        [out / n for n in ("head.ply", *figures["written"])],
    )
    for note in figures["notes"]:
        console.print(f"note: {note}")


def run_head(args: argparse.Namespace) -> int:
    """Extract the skin, embed it, push it, write the files."""
    from modalmotion.imaging.head import face_landmarks, landmark_notes, skin_surface
    from modalmotion.io.meshes import save_ply

    out = Path(args.out)
    refuse_overwrite([out / n for n in _OUTPUTS], [args.volume])
    chosen = _pushes(args.pushes)
    options = MeshMedia(
        modes=args.modes,
        nodes=args.nodes,
        frames=args.frames,
        duration=args.duration,
        size=_pair(args.size, "--size", int),
        view=_pair(args.view, "--view"),
        color=SKIN,
        amplitude=args.amplitude,
        render=(chosen[0],),
        scene=not args.no_scene,
    )
    if not args.smoothing > 0:
        raise InputError(f"--smoothing {args.smoothing} must be positive (mm)")
    volume, affine = _head_volume(args.volume)
    console = Console(highlight=False)
    t0 = time.perf_counter()
    with console.status("extracting the skin"):
        points, faces = skin_surface(
            volume, affine, threshold=args.threshold, smoothing=args.smoothing
        )
    extract_s = time.perf_counter() - t0
    marks = face_landmarks(points)
    pushes = {k: marks[k] for k in chosen}
    notes = landmark_notes(points, marks)
    with output_folder(out) as folder:
        save_ply(folder / "head.ply", points, faces)
        figures = write_mesh_media(
            folder, "head", points, faces, options, console=console, pushes=pushes,
            notes=notes,
        )  # fmt: skip
    _print_head(console, out, figures, (len(points), len(faces)), extract_s)
    return 0


def register(sub: Any) -> None:
    """Add the ``head`` subcommand."""
    p = sub.add_parser(
        "head",
        help="the whole skin of an MR head, animated by embedded analytic modes",
        description="Extract the skin of the whole head from a T1 volume (NIfTI, "
        "MetaImage, NRRD, DICOM) at its native resolution, embed it in a volume "
        "lattice and push it at the nose, chin and cheek, with a modal expression "
        "cycle; writes the surface (.ply), .glb animations, a shaded GIF / MP4 and "
        "the viewer into DIR.",
    )
    p.add_argument("volume", metavar="T1", help="the head volume")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument(
        "--threshold",
        type=float,
        help="skin intensity level (default Otsu's threshold of the smoothed volume)",
    )
    p.add_argument(
        "--smoothing",
        type=float,
        default=1.0,
        help="Gaussian smoothing before the surface, mm (default 1)",
    )
    p.add_argument(
        "--pushes",
        default="nose,chin,cheek",
        help="where to push, comma-separated (default nose,chin,cheek; the first "
        "is rendered as GIF / MP4)",
    )
    p.add_argument(
        "--no-scene", action="store_true", help="no viewer scene (.mmscene, .html)"
    )
    add_animation_options(p, frames=24, amplitude=10.0, view="10,55")
    p.set_defaults(run=run_head)
