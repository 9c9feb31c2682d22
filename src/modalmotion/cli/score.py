"""``modalmotion score DIR --reference REF.json``: a track against traced references."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any, cast

import numpy as np
from rich.console import Console
from rich.table import Table

from modalmotion.cli.analyze import _read_summary
from modalmotion.cli.options import track_folder
from modalmotion.errors import InputError
from modalmotion.imaging.scoring import score_track, score_track_on_masks
from modalmotion.io import refuse_overwrite, save_json
from modalmotion.io.atomic import check_output_files
from modalmotion.io.references import (
    ReferenceContour,
    ReferenceMask,
    load_references,
)
from modalmotion.io.tracks import load_track

__all__ = ["register"]


def run_score(args: argparse.Namespace) -> int:
    """Score a track against reference outlines; print a table, optionally JSON."""
    folder = track_folder(args.folder)
    inputs = [folder / "track.npz", folder / "summary.json", Path(args.reference)]
    refuse_overwrite([args.json], [p for p in inputs if p.exists()])
    check_output_files(args.json)
    kind, references = load_references(args.reference, label=args.label)
    data = load_track(folder / "track.npz")
    planar = len(data["grid"]) == 1
    if not planar and kind == "contours":
        raise InputError(
            f"{str(folder)!r} holds a surface and {args.reference!r} contours; score "
            "a volume's surface against masks, a 2D clip's contour against contours "
            "or masks"
        )
    summary = _read_summary(folder)
    first = summary.get("first_frame", 0)
    if not isinstance(first, int) or isinstance(first, bool) or first < 0:
        raise InputError(
            f"{str(folder / 'summary.json')!r}: first_frame {first!r} is not a frame"
        )
    n = len(data["nodes"])
    if kind == "contours":
        outlines = cast(list[ReferenceContour], references)
        result = score_track(data["nodes"], outlines, first_frame=first)
    else:
        masks = cast(list[ReferenceMask], references)
        shape_at = (lambda t: data["nodes"][t]) if planar else _triangles(folder, data)
        result = score_track_on_masks(
            shape_at, n, masks, first_frame=first, planar=planar
        )
    result = {"track": str(folder), "reference": str(args.reference)} | result
    if args.json is not None:
        save_json(args.json, result)
    _print(result, start=summary.get("start_frame"), quiet=args.quiet)
    return 0


def _triangles(folder: Path, data: dict[str, Any]) -> Any:
    """``t -> (F, 3, 3)``: the track's closed surface at frame ``t`` (mm)."""
    from modalmotion.imaging.surface import LatticeSurface

    nodes, grid = data["nodes"], tuple(int(v) for v in data["grid"])
    if len(grid) == 2:  # a lattice surface, its end rings fanned as its volume
        return lambda t: LatticeSurface(nodes=nodes[t], grid=grid).closed_triangles()
    faces = np.asarray(data.get("faces", np.zeros((0, 3))))
    if faces.ndim != 2 or faces.shape[1] != 3 or len(faces) == 0:
        raise InputError(f"{str(folder)!r}: the track's surface has no triangles")
    edges = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    if np.any(counts != 2):
        raise InputError(
            f"{str(folder)!r}: the tracked surface is open (edges not shared by two "
            "triangles); it encloses no region to compare with a mask"
        )
    return lambda t: nodes[t][faces]


def _print(result: dict[str, Any], *, start: Any, quiet: bool) -> None:
    console = Console(highlight=False, quiet=quiet)
    area = "area_mm2" in result["frames"][0]
    size, unit, spec = ("area", "mm2", ".0f") if area else ("volume", "ml", ".1f")
    table = Table(
        title=f"{result['track']} against {result['reference']}",
        caption=f"{size}: tracked and traced, its error; mean / max: the mean and the "
        "Hausdorff distance between the two boundaries",
    )
    for name in (
        "frame",
        "phase",
        "Dice",
        f"{size} {unit}",
        f"traced {unit}",
        "error %",
        "mean mm",
        "max mm",
    ):
        table.add_column(name, justify="right")
    for r in result["frames"]:
        phase = "" if r["phase"] is None else str(r["phase"])[:12]
        if r["frame"] == start and "start" not in phase:
            phase = f"{phase} (start)".strip()
        table.add_row(
            str(r["frame"]),
            phase,
            f"{r['dice']:.3f}",
            f"{r[f'{size}_{unit}']:{spec}}",
            f"{r[f'reference_{size}_{unit}']:{spec}}",
            f"{r[f'{size}_error_percent']:+.1f}",
            f"{r['mean_distance_mm']:.2f}",
            f"{r['hausdorff_mm']:.2f}",
        )
    console.print(table)
    change, what = (
        ("fac", "fractional area change") if area else ("ef", "ejection fraction")
    )
    for b in result["beats"]:
        console.print(
            f"beat {b['beat']} (ED {b['ed_frame']}, ES {b['es_frame']}): {what} "
            f"{b[f'{change}_percent']:.1f} % tracked, "
            f"{b[f'reference_{change}_percent']:.1f} % traced "
            f"({b['difference_points']:+.1f} points)"
        )
    for line in result.get("warnings", []):
        console.print(f"[yellow]warning:[/yellow] {line}")
    console.print(
        f"min Dice {result['min_dice']:.3f}, largest {size} error "
        f"{result[f'max_abs_{size}_error_percent']:.1f} %, mean distance "
        f"{result['mean_distance_mm']:.2f} mm over {len(result['frames'])} frames"
    )


def register(sub: Any) -> None:
    """Add the ``score`` subcommand."""
    p = sub.add_parser(
        "score",
        help="a track against outlines or masks traced on some frames",
        description="Compare a track (DIR from 'track') with references traced on "
        "some of its frames, listed in a JSON file: a 2D clip's contour with "
        'outlines in world mm ({"contours": [{"frame": t, "phase": "ED", "beat": 1, '
        '"points": [[x, y], ...]}, ...]}, as modalmotion\'s manual contours of the '
        'echo clip), a volume\'s surface with masks ({"masks": [{"frame": t, '
        '"path": "ed.nii.gz", ...}, ...]}, paths relative to the JSON file). '
        "Prints the Dice, the area (volume) error, the mean and Hausdorff distance "
        "at each traced frame and the fractional area change (ejection fraction) "
        "of each beat with an ED and an ES.",
    )
    p.add_argument("folder", metavar="DIR", help="output folder of 'modalmotion track'")
    p.add_argument(
        "--reference",
        required=True,
        metavar="REF.json",
        help="the traced outlines or masks (frames numbered as the track's summary)",
    )
    p.add_argument(
        "--label",
        metavar="VALUE|NAME",
        help="the structure of label-map masks without their own label: its value "
        "(ACDC's LV cavity: 3, CAMUS's: 1) or a .seg.nrrd segment's name",
    )
    p.add_argument(
        "--json", metavar="OUT.json", help="also write the scores to this JSON file"
    )
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(run=run_score)
