"""``modalmotion track``: fit and track a lattice surface through a 3D+time sequence."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np
import scipy.ndimage as ndi
from rich.console import Console
from rich.progress import Progress

from modalmotion.cli._output import print_summary
from modalmotion.cli.options import parse_shape
from modalmotion.errors import InputError
from modalmotion.imaging import LatticeSurface, cylinder_from_mask, sphere_from_mask
from modalmotion.imaging.analysis import motion_spectrum
from modalmotion.imaging.contour import (
    LatticeContour,
    contour_from_mask,
    polygon_mask,
)
from modalmotion.imaging.pipeline import TrackingSettings, track
from modalmotion.io import refuse_overwrite, save_json, save_npz
from modalmotion.io.images import load_volume, open_sequence
from modalmotion.io.meshes import save_vtp_series
from modalmotion.io.polygons import load_polygon

__all__ = ["register"]


def _seed_mask(
    frame: np.ndarray, affine: np.ndarray, seed: str, threshold: float | None
) -> Any:
    try:
        point = np.array([float(v) for v in seed.split(",")])
    except ValueError:
        raise InputError(f"--seed {seed!r} is not x,y,z in mm") from None
    if point.shape != (3,):
        raise InputError(f"--seed {seed!r} must be three numbers x,y,z (mm)")
    ijk = np.rint(np.linalg.solve(affine, np.append(point, 1.0))[:3]).astype(int)
    if np.any(ijk < 0) or np.any(ijk >= np.array(frame.shape)):
        raise InputError(f"--seed {seed!r} (voxel {ijk.tolist()}) is outside the image")
    smooth = ndi.gaussian_filter(frame, 1.0)
    level = 0.5 * float(smooth[tuple(ijk)]) if threshold is None else float(threshold)
    labels, _ = ndi.label(smooth > level)
    if labels[tuple(ijk)] == 0:
        raise InputError(f"--seed {seed!r} lies below the threshold {level:.4g}")
    return ndi.binary_fill_holes(labels == labels[tuple(ijk)])


def run_track(args: argparse.Namespace) -> int:
    """Track a surface through the sequence and write track.npz and summary.json."""
    out = Path(args.out)
    outputs = [out / "track.npz", out / "summary.json", out / "surface.pvd"]
    inputs = [args.sequence] + [v for v in (args.mask, args.contour) if v]
    refuse_overwrite(outputs, inputs)  # type: ignore[arg-type]
    if sum(v is not None for v in (args.mask, args.seed, args.contour)) != 1:
        raise InputError(
            "give exactly one of --mask MASK, --contour POINTS.json or --seed x,y,z"
        )
    seq = open_sequence(
        args.sequence, frame_duration=args.frame_duration, pixel_size=args.pixel_size
    )
    planar = seq.shape[2] == 1  # a 2D+time sequence: track a closed contour
    grid = parse_shape(args.grid or ("64" if planar else "24x48"))
    if len(grid) != (1 if planar else 2):
        raise InputError(
            f"--grid {args.grid!r} must be "
            + (
                "one size, the contour's nodes (2D images)"
                if planar
                else "two sizes, rings x around"
            )
        )
    first = seq.frame(0)
    if args.mask is not None:
        mask, mask_affine = load_volume(args.mask)
        if mask.shape != seq.shape or not np.allclose(
            mask_affine, seq.affine, atol=1e-4
        ):
            raise InputError(
                f"--mask {args.mask!r} is on another grid (shape {mask.shape}) than "
                f"the sequence (shape {seq.shape}); give a mask on the first frame's "
                "grid"
            )
        region = mask > 0.5
    elif args.contour is not None:
        region = polygon_mask(load_polygon(args.contour), seq.shape, seq.affine)
    else:
        region = _seed_mask(first, seq.affine, args.seed, args.threshold)
    start: LatticeSurface | LatticeContour
    if planar:
        topology = "contour"
        start = contour_from_mask(region, seq.affine, n_nodes=grid[0])
    else:
        topology = args.topology
        build = sphere_from_mask if topology == "sphere" else cylinder_from_mask
        start = build(region, seq.affine, grid=(grid[0], grid[1]))
    lattice = start.lattice
    if not 1 <= args.modes <= lattice.n_nodes:
        raise InputError(f"--modes {args.modes} is outside 1..{lattice.n_nodes}")
    settings = TrackingSettings(
        n_modes=args.modes,
        stiffness=args.stiffness,
        sigma=args.sigma,
        margin=None if args.margin == 0 else args.margin,
        levels=args.levels,
        appearance=args.appearance,
        patch_radius=args.patch_radius,
    )
    out.mkdir(parents=True, exist_ok=True)
    nodes: list[np.ndarray] = []
    distances: list[float] = []
    elapsed: list[float] = []
    qualities: list[dict[str, Any]] = []
    console = Console(highlight=False)
    status = 0
    frames = (first if t == 0 else seq.frame(t) for t in range(seq.n_frames))
    with Progress(console=console, transient=True) as progress:
        task = progress.add_task("tracking frames", total=seq.n_frames)
        try:
            for done in track(frames, seq.affine, start, settings, valid=seq.valid):
                nodes.append(done.fit.surface.nodes.copy())
                qualities.append(done.quality.as_dict())
                distances.append(done.fit.mean_distance)
                elapsed.append(done.seconds_forces + done.seconds_fit)
                progress.update(task, completed=done.index + 1)
        except KeyboardInterrupt:
            status = 130
    if not nodes:
        raise InputError(
            "interrupted before the first frame was tracked; nothing written"
        )
    x = np.array(nodes)
    assert seq.times is not None
    times = seq.times[: len(nodes)]
    summary: dict[str, Any] = {
        "sequence": str(args.sequence),
        "frames_tracked": len(nodes),
        "frames_total": seq.n_frames,
        "topology": topology,
        "grid": list(grid),
        "modes": args.modes,
    }
    if isinstance(start, LatticeContour):
        sizes = np.array([start.with_nodes(xt).area() for xt in x])
        change = float(100 * (1 - sizes.min() / sizes.max()))
        summary["areas_mm2"] = sizes.tolist()
        summary["fractional_area_change_percent"] = change
        cells = start.segments()
    else:
        sizes = np.array([start.with_nodes(xt).volume() / 1e3 for xt in x])
        summary["volumes_ml"] = sizes.tolist()
        summary["edv_ml"] = float(sizes.max())
        summary["esv_ml"] = float(sizes.min())
        ef = float(100 * (1 - sizes.min() / sizes.max()))
        summary["ejection_fraction_percent"] = ef
        cells = start.faces()
    flagged = [t for t, q in enumerate(qualities) if q["flagged"]]
    metric = "fractional area change" if planar else "ejection fraction"
    summary |= {
        "frame_times_s": times.tolist(),
        "confidence": [q["confidence"] for q in qualities],
        "frame_quality": qualities,
        "flagged_frames": flagged,
        "reliable": not flagged,
        "reliability": (
            f"the {metric} is unreliable: {len(flagged)} frame(s) flagged "
            f"({', '.join(str(t) for t in flagged[:10])}"
            f"{', ...' if len(flagged) > 10 else ''})"
            if flagged
            else "every frame passed the confidence checks"
        ),
        "source": seq.info,
        "mean_edge_distance_mm": distances,
        "seconds_per_frame": float(np.median(elapsed)),
        "settings": {
            "stiffness": settings.stiffness,
            "sigma_voxels": settings.sigma,
            "margin_mm": settings.margin,
            "metric": settings.metric,
            "levels": settings.levels,
            "appearance": settings.appearance,
            "patch_radius_mm": settings.patch_radius,
        },
    }
    if len(nodes) > 1 and np.ptp(x, axis=0).max() > 0:
        spectrum = motion_spectrum(lattice, x)
        summary["modes_for_95_percent"] = spectrum.modes_for(0.95)
        summary["modes_for_99_percent"] = spectrum.modes_for(0.99)
    save_npz(
        outputs[0],
        nodes=x,
        faces=cells,
        grid=np.array(grid),
        topology=np.array(topology),
        times=times,
        **({"areas_mm2": sizes} if planar else {"volumes_ml": sizes}),
    )
    displacement = x - x[0]
    save_vtp_series(
        out,
        "surface",
        x,
        cells,
        times,
        point_data={
            "displacement_magnitude": np.linalg.norm(displacement, axis=-1),
            "displacement": displacement,
        },
    )
    save_json(outputs[1], summary)
    keys = (
        "edv_ml",
        "esv_ml",
        "ejection_fraction_percent",
        "fractional_area_change_percent",
        "modes_for_95_percent",
        "modes_for_99_percent",
        "seconds_per_frame",
    )
    print_summary(
        console,
        f"tracked {len(nodes)} of {seq.n_frames} frames",
        [(k, summary[k]) for k in keys if k in summary],
        outputs,
    )
    style = "bold red" if flagged else "green"
    console.print(f"[{style}]{summary['reliability']}[/]")
    if status:
        console.print(f"interrupted: the {len(nodes)} frames done were saved")
    return status


def register(sub: Any) -> None:
    """Add the ``track`` subcommand."""
    p = sub.add_parser(
        "track",
        help="fit and track a lattice surface through a 3D+time sequence",
        description="Fit a lattice surface (modal model, image forces toward 3D edges) "
        "to the first frame from a mask or a seed, and track it through the sequence; "
        "writes DIR/track.npz, DIR/summary.json and DIR/surface.pvd with one "
        ".vtp per frame (ParaView).",
    )
    p.add_argument(
        "sequence",
        metavar="SEQ",
        help="4D NIfTI (X, Y, Z, T), or one 3D file per frame (a folder or a quoted "
        "glob; NIfTI, MetaImage, NRRD or DICOM); 2D+time as (X, Y, 1, T)",
    )
    p.add_argument(
        "--mask", help="binary mask of the region in the first frame (same grid)"
    )
    p.add_argument("--seed", help="a point inside the region, x,y,z in mm")
    p.add_argument(
        "--contour",
        metavar="POINTS.json",
        help="the region as a polygon in world mm, for 2D+time images: a JSON list "
        '[[x, y], ...] or {"points": [...]}',
    )
    p.add_argument(
        "--pixel-size",
        type=float,
        metavar="MM",
        help="mm per pixel, only for a DICOM file without calibration",
    )
    p.add_argument(
        "--threshold",
        type=float,
        help="intensity threshold with --seed (default half the seed's)",
    )
    p.add_argument(
        "--topology",
        choices=["cylinder", "sphere"],
        default="sphere",
        help="sphere: closed (poles at both ends; default); cylinder: open end",
    )
    p.add_argument(
        "--grid",
        help="rings x nodes around (default 24x48); for 2D images (X, Y, 1, T) the "
        "contour's nodes (default 64)",
    )
    p.add_argument(
        "--frame-duration",
        type=float,
        help="seconds between frames (default: the file's, or 1)",
    )
    p.add_argument("--modes", type=int, default=60, help="number of modes (default 60)")
    p.add_argument(
        "--stiffness",
        type=float,
        default=0.3,
        help="spring stiffness relative to the image force (default 0.3)",
    )
    p.add_argument(
        "--sigma",
        type=float,
        default=1.0,
        help="edge smoothing in voxels along each axis (default 1.0)",
    )
    p.add_argument(
        "--margin",
        type=float,
        default=15.0,
        help="image forces on the surface's box grown by this, mm (0: whole frame; "
        "default 15)",
    )
    p.add_argument(
        "--levels",
        type=int,
        default=1,
        choices=[1, 2],
        help="2: fit a half-resolution image first, for few frames a cycle "
        "(large motion between frames; default 1)",
    )
    p.add_argument(
        "--appearance",
        type=float,
        default=TrackingSettings().appearance,
        help="weight of the patch-matching term against the previous frame "
        "(speckle tracking) relative to the edges (default %(default)s)",
    )
    p.add_argument(
        "--patch-radius",
        type=float,
        default=TrackingSettings().patch_radius,
        help="radius of the matched patches, mm (default %(default)s)",
    )
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.set_defaults(run=run_track)
