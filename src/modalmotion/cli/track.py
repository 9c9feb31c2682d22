"""``modalmotion track``: fit and track a lattice surface through a 3D+time sequence."""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console

from modalmotion.cli._output import print_summary, progress_bar
from modalmotion.cli.options import parse_shape
from modalmotion.core._validate import check_fits_in_memory
from modalmotion.errors import InputError
from modalmotion.imaging import cylinder_from_mask, sphere_from_mask
from modalmotion.imaging._masks import regions
from modalmotion.imaging.base import axial_sampling
from modalmotion.imaging.contour import (
    contour_from_mask,
    contour_from_polygon,
    polygon_mask,
)
from modalmotion.imaging.pipeline import PRESETS, TrackingSettings, auto_preset, track
from modalmotion.imaging.raster import region_mask
from modalmotion.imaging.record import (
    TrackRecord,
    region_from_seed,
    region_on_grid,
    require_on_image,
)
from modalmotion.io import refuse_overwrite, save_json, save_npz
from modalmotion.io.atomic import check_output_folder, output_folder
from modalmotion.io.images import open_sequence, save_sequence
from modalmotion.io.masks import load_mask
from modalmotion.io.meshes import save_vtp_series
from modalmotion.io.polygons import load_polygon

__all__ = ["register"]


def _grid(shape: Any, affine: Any) -> str:
    """A grid in words: shape, voxel size (mm) and the first voxel's centre (mm)."""
    a = np.asarray(affine, dtype=np.float64)
    size = "x".join(f"{v:.4g}" for v in np.linalg.norm(a[:3, :3], axis=0))
    origin = ", ".join(f"{v:.4g}" for v in a[:3, 3])
    return f"shape {tuple(shape)}, voxels {size} mm, origin ({origin}) mm"


def _on_sequence_grid(
    args: argparse.Namespace, mask: Any, mask_affine: Any, seq: Any
) -> Any:
    """The mask's region (above 0.5) on the sequence's grid, resampled if need be."""
    if mask.shape == seq.shape and np.allclose(mask_affine, seq.affine, atol=1e-4):
        return mask > 0.5
    # a segmentation cropped to its extent, a finer label map: the same world
    region = region_on_grid(mask, mask_affine, seq.shape, seq.affine)
    theirs, ours = _grid(mask.shape, mask_affine), _grid(seq.shape, seq.affine)
    if not region.any() and np.any(mask > 0.5):
        raise InputError(
            f"--mask {args.mask!r} ({theirs}) lies beside the sequence ({ours}): "
            "no voxel of its region falls on the image; give a mask of this image"
        )
    Console(highlight=False, quiet=getattr(args, "quiet", False)).print(
        f"--mask: on another grid ({theirs}); resampled onto the sequence's ({ours})"
    )
    return region


def _opened(args: argparse.Namespace) -> Any:
    """The whole sequence SEQ, as the frame options read it."""
    return open_sequence(
        args.sequence,
        frame_duration=args.frame_duration,
        pixel_size=args.pixel_size,
        time_axis=getattr(args, "time_axis", None) or "t",
    )


def _from_start_frame(args: argparse.Namespace, seq: Any) -> Any:
    """The sequence from --start-frame on (the frame the region outlines)."""
    k = getattr(args, "start_frame", None)
    if k is None or k == 0:
        return seq
    if not 0 <= k < seq.n_frames:
        raise InputError(
            f"--start-frame {k} is outside 0..{seq.n_frames - 1} ({args.sequence!r} "
            f"has {seq.n_frames} frames)"
        )
    return seq.from_frame(k)


def _region(args: argparse.Namespace, seq: Any, first: np.ndarray) -> Any:
    """The first frame's region from --mask or --seed (mask voxels)."""
    label = getattr(args, "label", None)
    if label is not None and args.mask is None:
        raise InputError(f"--label {label!r} chooses a label of --mask; give --mask")
    if args.mask is not None:
        frame = getattr(args, "start_frame", None) or 0  # of a 4D mask file
        mask, mask_affine = load_mask(
            args.mask, label=label, frame=frame, frames=seq.first_frame + seq.n_frames
        )
        region = _on_sequence_grid(args, mask, mask_affine, seq)
        if not region.any() or region.all():
            lo, hi = float(np.min(mask)) + 0.0, float(np.max(mask)) + 0.0  # no -0
            what = "no voxel" if not region.any() else "every voxel"
            raise InputError(
                f"--mask {args.mask!r} has {what} above 0.5 (its values span {lo:g} "
                f"to {hi:g}); give 1 inside the region and 0 outside"
            )
        largest, count = regions(region)
        if count > 1:  # the shapes take the largest
            kept = int(largest.sum())
            Console(highlight=False, quiet=getattr(args, "quiet", False)).print(
                f"--mask: {count} separate regions; the largest ({kept:,} voxels) is "
                "tracked"
            )
        return region
    try:
        point = [float(v) for v in args.seed.split(",")]
    except ValueError:
        raise InputError(f"--seed {args.seed!r} is not x,y,z in mm") from None
    if len(point) != 3:
        raise InputError(f"--seed {args.seed!r} must be three numbers x,y,z (mm)")
    return region_from_seed(first, seq.affine, point, threshold=args.threshold)


def _from_polygon(args: argparse.Namespace, seq: Any, grid: Any, planar: bool) -> Any:
    """The start contour from --contour: a polygon on the 2D image (world mm)."""
    points = load_polygon(args.contour, affine=seq.affine)
    if not planar:
        raise InputError(
            f"--contour outlines a region in a 2D image; {args.sequence!r} is "
            f"{seq.shape} (give --mask for volumes)"
        )
    polygon_mask(points, seq.shape, seq.affine)  # refuses polygons off the image
    start = contour_from_polygon(
        points, seq.affine, n_nodes=grid[0], valve_plane=bool(args.valve_plane)
    )
    # its nodes lie on the image plane, whatever the plane's tilt
    require_on_image(
        start.nodes,
        seq.shape,
        seq.affine,
        what=f"--contour {args.contour!r} (as {len(start.nodes)} nodes)",
    )
    return start


def _start(args: argparse.Namespace, seq: Any, first: np.ndarray) -> tuple[Any, Any]:
    """The reference shape on the first frame, and its grid."""
    planar = seq.shape[2] == 1  # a 2D+time sequence: track a closed contour
    grid = parse_shape(args.grid or ("64" if planar else "24x48"))
    if len(grid) != (1 if planar else 2):
        what = "one size, the contour's nodes (2D images)"
        raise InputError(
            f"--grid {args.grid!r} must be "
            + (what if planar else "two sizes, rings x around")
        )
    if args.contour is not None:
        return _from_polygon(args, seq, grid, planar), grid
    if getattr(args, "surface", None) is not None:
        from modalmotion.imaging.surface import EmbeddedSurface
        from modalmotion.io.mesh_input import load_mesh

        if planar:
            raise InputError("--surface is a 3D mesh; this sequence is 2D")
        mesh = load_mesh(args.surface)
        require_on_image(
            mesh.points, seq.shape, seq.affine, what=f"--surface {args.surface!r}"
        )
        given = EmbeddedSurface.around(mesh.points, mesh.faces)
        return given, given.shape
    region = _region(args, seq, first)
    if not planar and args.topology == "any":
        from modalmotion.imaging.surface import embedded_from_mask

        embedded = embedded_from_mask(region, seq.affine)
        return embedded, embedded.shape
    if planar or args.topology != "sphere":
        if args.valve_plane:  # asked for (None: the default, off here)
            raise InputError(
                "--valve-plane needs --contour (2D: the polygon's closing side) or a "
                "3D mask with --topology sphere (its flat end)"
            )
        if planar:
            return contour_from_mask(region, seq.affine, n_nodes=grid[0]), grid
        return cylinder_from_mask(region, seq.affine, grid=(grid[0], grid[1])), grid
    # a ventricle's mask cut at its valve plane: carried by default (the atrium's
    # blood continues the cavity's, so the cap has no edge to follow)
    carried = True if args.valve_plane is None else bool(args.valve_plane)
    surface = sphere_from_mask(
        region, seq.affine, grid=(grid[0], grid[1]), valve_plane=carried
    )
    return surface, grid


_OPTIONS = {
    "modes": "n_modes",
    "stiffness": "stiffness",
    "sigma": "sigma",
    "sigma_mm": "sigma_mm",
    "levels": "levels",
    "appearance": "appearance",
    "matching": "matching",
    "anchor": "anchor",
    "region": "region",
    "base": "base",
    "search": "search",
    "predict": "predict",
    "free_scale": "free_scale",
    "patch_radius": "patch_radius",
    "patch_offset": "patch_offset",
    "polarity": "polarity",
    "threads": "threads",
    "max_aspect": "max_aspect",
}


def _preset(args: argparse.Namespace, frame_shape: tuple[int, ...]) -> str:
    """The preset named by ``--preset``, or for ``auto`` the one for these frames."""
    name = str(getattr(args, "preset", "auto"))
    return auto_preset(frame_shape) if name == "auto" else name


def _settings(
    args: argparse.Namespace, n_nodes: int, frame_shape: tuple[int, ...]
) -> TrackingSettings:
    """The preset (``auto``: for ``frame_shape``) with every option given."""
    preset = _preset(args, frame_shape)
    changes = {
        f: getattr(args, a) for a, f in _OPTIONS.items() if getattr(args, a) is not None
    }
    if args.margin is not None:
        changes["margin"] = None if args.margin == 0 else args.margin
    if changes.get("max_aspect") == 0:
        changes["max_aspect"] = None
    if args.as_drawn:
        changes["fit_first"] = False
    if "sigma" in changes and "sigma_mm" in changes:
        raise InputError(
            "give --sigma (voxels) or --sigma-mm (mm), not both: they set one smoothing"
        )
    modes = changes.get("n_modes", PRESETS[preset].get("n_modes", 60))
    if not 1 <= modes <= n_nodes:
        raise InputError(f"--modes {modes} is outside 1..{n_nodes}")
    return TrackingSettings.preset(preset, **changes)


def _voxel_sigma(settings: TrackingSettings, seq: Any) -> TrackingSettings:
    """The settings with the edge smoothing in this sequence's voxels (recorded)."""
    sigma = settings.voxel_sigma(seq.shape, seq.affine)
    if sigma > max(seq.shape):
        given = (
            f"--sigma {sigma:g} voxels"
            if settings.sigma_mm is None
            else f"the edge smoothing of {settings.sigma_mm:g} mm ({sigma:g} voxels)"
        )
        raise InputError(
            f"{given} exceeds the image ({seq.shape}); give a few voxels (--sigma), "
            "or check the voxel size"
        )
    return replace(settings, sigma=sigma)


def _smoothing(settings: TrackingSettings) -> str:
    """``"; edges smoothed 0.5 mm (0.98 voxel)"`` where the smoothing is in mm."""
    if settings.sigma_mm is None:
        return ""
    return (
        f"; edges smoothed {settings.sigma_mm:g} mm ({settings.sigma:.2g} voxel; "
        "--sigma for voxels)"
    )


def _write(
    out: Path,
    outputs: list[Path],
    record: TrackRecord,
    summary: dict[str, Any],
    grid: Any,
) -> None:
    """track.npz, the ParaView series and summary.json (last: the run is complete)."""
    x = record.positions()
    times = record.times[: len(x)]
    cells = record.cells()
    topology = summary["topology"]
    sizes = record.sizes()
    save_npz(
        outputs[0],
        nodes=x,
        faces=cells,
        grid=np.array(grid),
        topology=np.array(topology),
        times=times,
        **({"areas_mm2": sizes} if record.planar else {"volumes_ml": sizes}),
        **(
            {"box": np.stack([record.start.origin, record.start.size])}
            if len(grid) == 3
            else {}
        ),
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
            "confidence": np.repeat(
                np.array(summary["confidence"])[:, None], x.shape[1], axis=1
            ),
        },
    )
    save_json(outputs[1], summary)


def _write_masks(path: Path, record: TrackRecord, seq: Any) -> None:
    """Every tracked frame's region on the image grid, a 4D uint8 NIfTI."""
    x = record.positions()
    shape = tuple(int(v) for v in seq.shape)
    check_fits_in_memory(
        int(np.prod(shape)) * len(x), "--masks", "track fewer frames or crop"
    )
    masks = np.zeros((*shape, len(x)), dtype=np.uint8)
    for t, nodes in enumerate(x):
        region = region_mask(record.start.with_nodes(nodes), shape, seq.affine)
        masks[..., t] = region
    save_sequence(
        path, masks, seq.affine, frame_duration=seq.frame_duration, dtype=np.uint8
    )


_SHOWN = (
    "edv_ml",
    "esv_ml",
    "ejection_fraction_percent",
    "fractional_area_change_percent",
    "per_beat_change_percent",
    "modes_for_95_percent",
    "modes_for_99_percent",
    "seconds_per_frame",
)


def _print_reliability(console: Console, summary: dict[str, Any]) -> None:
    """The confidence checks' verdict, and the frames the base term did not see."""
    style = "bold red" if summary["flagged_frames"] else "green"
    console.print(f"[{style}]{summary['reliability']}[/]")
    if summary.get("base_axis_coarse"):
        console.print(
            "[yellow]the valve plane is carried across voxels "
            f"{summary['base_axial_sampling_mm']:.1f} mm apart along the long axis: "
            "the base, and the volume near it, are placed to about that[/]"
        )
    if unmatched := summary["base_unmatched_frames"]:
        listed = ", ".join(str(t) for t in unmatched[:10])
        more = ", ..." if len(unmatched) > 10 else ""
        console.print(
            f"[yellow]the base term found no wall end at {len(unmatched)} frame(s) "
            f"({listed}{more}): the carried base followed the model alone there[/]"
        )


def run_track(args: argparse.Namespace) -> int:
    """Track a surface through the sequence and write track.npz and summary.json."""
    out = Path(args.out)
    outputs = [out / "track.npz", out / "summary.json", out / "surface.pvd"]
    masks = [out / "masks.nii.gz"] if getattr(args, "masks", False) else []
    inputs = [args.sequence] + [
        v for v in (args.mask, args.contour, getattr(args, "surface", None)) if v
    ]
    refuse_overwrite(outputs + masks, inputs)  # type: ignore[arg-type]
    check_output_folder(out)  # before the frames are tracked, not after
    given = (args.mask, args.seed, args.contour, getattr(args, "surface", None))
    if sum(v is not None for v in given) != 1:
        raise InputError(
            "give exactly one of --mask MASK, --contour POINTS.json, --seed x,y,z or "
            "--surface MESH"
        )
    whole = _opened(args)
    seq = _from_start_frame(args, whole)
    first = seq.frame(0)
    start, grid = _start(args, seq, first)
    settings = _voxel_sigma(_settings(args, start.lattice.n_nodes, seq.shape), seq)
    console = Console(highlight=False, quiet=args.quiet)
    if getattr(args, "preset", "auto") == "auto":
        kind = "2D+time frames" if seq.shape[2] == 1 else "volumes"
        console.print(
            f"preset {_preset(args, seq.shape)} (auto, for {kind}; --preset names "
            f"another){_smoothing(settings)}"
        )
    record, status, failure, seq = _tracked(
        args, whole, seq, (first, start, settings), console
    )
    summary = _run_summary(args, seq, record, settings, start, grid)
    with output_folder(out) as folder:  # a new folder appears when complete
        _write(folder, [folder / o.name for o in outputs], record, summary, grid)
        if getattr(args, "masks", False):
            _write_masks(folder / "masks.nii.gz", record, seq)
    print_summary(
        console,
        f"tracked {len(record.nodes)} of {seq.n_frames} frames",
        [(k, summary[k]) for k in _SHOWN if k in summary],
        outputs + masks,
    )
    _print_reliability(console, summary)
    if status:
        console.print(f"interrupted: the {len(record.nodes)} frames done were saved")
    if failure is not None:
        n = len(record.nodes)
        done = f"the {n} frames before it were" if n != 1 else "the frame before it was"
        raise InputError(f"{failure} ({done} saved)")
    return status


def _tracked(
    args: argparse.Namespace,
    whole: Any,
    seq: Any,
    begun: tuple[Any, Any, TrackingSettings],
    console: Console,
) -> tuple[TrackRecord, int, InputError | None, Any]:
    """:func:`_track_frames` of ``seq``, then with --both-ways back to frame 0.

    ``begun``: ``seq``'s first frame, the start shape and the settings.
    Returns the record, the status and failure of :func:`_track_frames`,
    and the sequence the record's frames are (from the earliest tracked).
    """
    first, start, settings = begun
    record, status, failure = _track_frames(seq, first, start, settings, console)
    k = seq.first_frame
    if not getattr(args, "both_ways", False) or k == 0 or status or failure:
        return record, status, failure, seq
    back, status, failure = _track_frames(
        whole, first, start, settings, console, order=range(k, -1, -1)
    )
    if len(back.nodes) < 2:  # not one frame before k: the run ahead alone
        return record, status, failure, seq
    view = whole.from_frame(k - (len(back.nodes) - 1))
    return record.after(back, view.times), status, failure, view


def _track_frames(
    seq: Any,
    first: Any,
    start: Any,
    settings: TrackingSettings,
    console: Console,
    *,
    order: range | None = None,
) -> tuple[TrackRecord, int, InputError | None]:
    """Track every frame with a progress bar; Ctrl-C or a bad frame keep those done.

    ``order``: the frames of ``seq`` in the order tracked, the first of them
    ``first`` (default: all, from 0; backward from the start frame with
    --both-ways, where a run interrupted before its second frame keeps
    nothing and raises nothing). Returns the record, the exit status (130
    when interrupted) and the error of a frame that could not be read (None
    if none).
    """
    assert seq.times is not None
    record = TrackRecord(start=start, times=seq.times, settings=settings)
    status = 0
    failure: InputError | None = None
    frames_in = range(seq.n_frames) if order is None else order
    frames = (first if i == 0 else seq.frame(t) for i, t in enumerate(frames_in))
    label = "tracking frames" if order is None else f"back to frame {order[-1]}"
    with progress_bar(console) as progress:
        task = progress.add_task(label, total=len(frames_in))
        try:
            for done in track(frames, seq.affine, start, settings, valid=seq.valid):
                record.add(done)
                progress.update(task, completed=done.index + 1)
        except KeyboardInterrupt:
            status = 130
        except InputError as exc:  # a frame that cannot be read: keep those done
            failure = exc
    if not record.nodes and order is None:
        raise failure or InputError(
            "interrupted before the first frame was tracked; nothing written"
        )
    return record, status, failure


def _base_sampling(start: Any, affine: Any) -> dict[str, Any]:
    """How finely the image samples a carried valve plane's long axis (mm).

    ``base_axial_sampling_mm`` and ``base_axis_coarse``: the two of
    :func:`~modalmotion.imaging.base.axial_sampling` (``None`` and false
    without a carried cap).
    """
    found = axial_sampling(start, affine)
    if found is None:
        return {"base_axial_sampling_mm": None, "base_axis_coarse": False}
    return {"base_axial_sampling_mm": round(found[0], 4), "base_axis_coarse": found[1]}


def _run_summary(
    args: argparse.Namespace,
    seq: Any,
    record: TrackRecord,
    settings: TrackingSettings,
    start: Any,
    grid: tuple[int, ...],
) -> dict[str, Any]:
    """``summary.json``: the run's inputs and shape, then the record's figures."""
    if record.planar:
        topology = "contour"
    else:
        topology = "any" if len(grid) == 3 else args.topology
    return {
        "sequence": str(args.sequence),
        "frames_tracked": len(record.nodes),
        "frames_total": seq.n_frames + seq.first_frame,
        # frame t of this summary (and of track.npz, the series, the masks) is
        # the sequence's frame first_frame + t
        "first_frame": seq.first_frame,
        # the frame the region outlines (--both-ways: tracked back from it)
        "start_frame": getattr(args, "start_frame", None) or 0,
        "topology": topology,
        "grid": list(grid),
        "modes": settings.n_modes,
        "valve_plane_carried": bool(np.any(getattr(start, "support", None) == 0)),
        **_base_sampling(start, seq.affine),
        "preset": _preset(args, seq.shape),
        "preset_requested": str(getattr(args, "preset", "auto")),
        "source": seq.info,
    } | record.summary()


def register(sub: Any) -> None:
    """Add the ``track`` subcommand."""
    p = sub.add_parser(
        "track",
        help="fit and track a lattice surface through a 3D+time sequence",
        description="Fit a lattice surface (modal model, image forces toward 3D edges) "
        "to the first frame from a mask or a seed, and track it through the sequence; "
        "writes DIR/track.npz, DIR/summary.json and DIR/surface.pvd with one "
        ".vtp per frame (ParaView), and with --masks DIR/masks.nii.gz.",
    )
    p.add_argument(
        "sequence",
        metavar="SEQ",
        help="4D NIfTI (X, Y, Z, T), or one 3D file per frame (a folder or a quoted "
        "glob; NIfTI, MetaImage, NRRD or DICOM; a 4D MetaImage / NRRD or a 3D "
        "Slicer .seq.nrrd); 2D+time as (X, Y, 1, T); a multi-frame DICOM (an "
        "ultrasound clip or 3D+time volume, enhanced MR / CT) or a DICOM cine "
        "folder",
    )
    add_subject_options(p)
    add_model_options(p)
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument(
        "--masks",
        action="store_true",
        help="also write DIR/masks.nii.gz: the tracked region of every frame on "
        "the image grid (X, Y, Z, T), 1 inside, for Slicer, ITK-SNAP or a Dice",
    )
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.set_defaults(run=run_track)


def add_subject_options(p: Any, *, suppress: bool = False) -> None:
    """The options that describe one subject's input: its region and calibration.

    With ``suppress`` the options have no defaults (absent from the
    namespace unless given), for the manifest rows of ``batch``.
    """
    d: dict[str, Any] = {"default": argparse.SUPPRESS} if suppress else {}
    p.add_argument(
        "--mask",
        help="binary mask of the region in the first frame (same world; another "
        "grid is resampled), or a label map or 3D Slicer segmentation with --label",
        **d,
    )
    p.add_argument(
        "--label",
        metavar="VALUE|NAME",
        help="the structure to track in a --mask label map: its value (CAMUS: 1 "
        "for the LV cavity; ACDC: 3), or a segment's name in a .seg.nrrd",
        **d,
    )
    p.add_argument("--seed", help="a point inside the region, x,y,z in mm", **d)
    p.add_argument(
        "--surface",
        metavar="MESH",
        help="the first frame's shape as a triangle mesh in world mm (STL, OBJ, PLY, "
        "OFF, VTK, VTU, VTP, glTF), any topology, deformed by the modes of a volume "
        "lattice on its box",
        **d,
    )
    p.add_argument(
        "--contour",
        metavar="POINTS.json",
        help="the region as a polygon in world mm, for 2D+time images: a JSON list "
        '[[x, y], ...] or {"points": [...]}; with "units": "pixels", [column, '
        "row] indices; a text table (.csv, .tsv, .txt: x,y a line, or a "
        "column,row header); or a 3D Slicer markups file (.mrk.json, a closed "
        "curve)",
        **d,
    )
    _add_frame_options(p, d)


def _add_frame_options(p: Any, d: dict[str, Any]) -> None:
    """The options of the sequence's frames: calibration, time, the first frame."""
    p.add_argument(
        "--pixel-size",
        type=float,
        metavar="MM",
        help="mm per pixel, only for a DICOM file without calibration",
        **d,
    )
    p.add_argument(
        "--frame-duration",
        type=float,
        help="seconds between frames (default: the file's, or 1)",
        **d,
    )
    p.add_argument(
        "--start-frame",
        type=int,
        metavar="K",
        help="the frame the region outlines (an end-diastole traced at frame K): "
        "frames K to the last are tracked, and the outputs' frame t is frame K + t "
        "(default 0)",
        **d,
    )
    p.add_argument(
        "--both-ways",
        action="store_true",
        help="with --start-frame K, also track from frame K back to frame 0 (from "
        "the same outline): the outputs then hold every frame, frame t is frame t "
        "(nothing to add at K = 0)",
        **d,
    )
    p.add_argument(
        "--time-axis",
        choices=("t", "z"),
        help="z: SEQ is one 3D file whose third axis is time, a 2D+time clip "
        "saved as a volume (CAMUS *_sequence.mhd); default t",
        **d,
    )


def add_model_options(p: Any, *, suppress: bool = False) -> None:
    """The options of the model and the tracking (shared by ``track`` and ``batch``).

    With ``suppress`` the options have no defaults (absent from the
    namespace unless given): ``batch`` applies only those given.
    """
    d: dict[str, Any] = {"default": argparse.SUPPRESS} if suppress else {}
    _add_shape_options(p, d, suppress=suppress)
    _add_fit_options(p, d, suppress=suppress)
    _add_edge_options(p, d)
    _add_force_options(p, d, suppress=suppress)


def _add_shape_options(p: Any, d: dict[str, Any], *, suppress: bool) -> None:
    """The first frame's shape: threshold, topology, grid, valve plane, as drawn."""
    p.add_argument(
        "--threshold",
        type=float,
        help="intensity threshold with --seed (default half the seed's)",
        **d,
    )
    p.add_argument(
        "--topology",
        choices=["cylinder", "sphere", "any"],
        **({} if suppress else {"default": "sphere"}),
        help="sphere: closed (poles at both ends; default); cylinder: open end; "
        "any: the mask's boundary whatever its topology (both ventricles, holes), "
        "deformed by the modes of a volume lattice on its box",
        **d,
    )
    p.add_argument(
        "--grid",
        help="rings x nodes around (default 24x48); for 2D images (X, Y, 1, T) the "
        "contour's nodes (default 64)",
        **d,
    )
    p.add_argument(
        "--valve-plane",
        action=argparse.BooleanOptionalAction,
        default=argparse.SUPPRESS if suppress else None,
        help="the valve plane carried by the model, without image force: with "
        "--contour the polygon's closing side (last point to first, between the "
        "mitral hinges; off unless given); with a 3D mask and --topology sphere "
        "the mask's flat end (on unless --no-valve-plane: an atrium continuous "
        "with the cavity gives the cap no edge)",
    )
    p.add_argument(
        "--as-drawn",
        action="store_true",
        help="take the first frame's outline as drawn instead of fitting it to "
        "the edges (the echo preset does)",
        **d,
    )


def _add_fit_options(p: Any, d: dict[str, Any], *, suppress: bool) -> None:
    """The model and its fit: preset, modes, stiffness, free scale, levels."""
    p.add_argument(
        "--preset",
        choices=["auto", *sorted(PRESETS)],
        **({} if suppress else {"default": "auto"}),
        help="settings for a kind of image (default auto: echo for 2D+time, "
        "phantom for volumes; phantom: edges; echo: block matching, region term "
        "and a smoother model for 2D echo; texture: the patch term in the wall "
        "for 3D images whose wall carries speckle or tags, which follows its "
        "twist); the options below change single fields",
        **d,
    )
    p.add_argument(
        "--modes",
        type=int,
        help="number of modes (default 60; echo preset 12)",
        **d,
    )
    p.add_argument(
        "--stiffness",
        type=float,
        help="spring stiffness relative to the image force (default 0.3; echo 3)",
        **d,
    )
    p.add_argument(
        "--free-scale",
        action=argparse.BooleanOptionalAction,
        default=argparse.SUPPRESS if suppress else None,
        help="measure the model's elastic energy from the first shape scaled to "
        "the current size, so that only changes of shape cost (default off; echo on)",
    )
    p.add_argument(
        "--levels",
        type=int,
        choices=[1, 2, 3, 4],
        help="2-4: fit images halved 1-3 times first (large motion between frames; "
        "default 1: a lost frame is fitted again from voxels of about 6 mm)",
        **d,
    )


def _add_edge_options(p: Any, d: dict[str, Any]) -> None:
    """The edges: their smoothing (voxels or mm), the crop, the polarity kept."""
    p.add_argument(
        "--sigma",
        type=float,
        help="edge smoothing in voxels (default 1), along longer voxels in half-slices",
        **d,
    )
    p.add_argument(
        "--sigma-mm",
        type=float,
        metavar="MM",
        help="edge smoothing in mm instead, the same at any pixel size (echo 0.5)",
        **d,
    )
    p.add_argument(
        "--margin",
        type=float,
        help="image forces on the surface's box grown by this, mm (0: whole frame; "
        "default 15)",
        **d,
    )
    p.add_argument(
        "--polarity",
        choices=["any", "along", "against", "auto"],
        help="edges kept: any (default), along / against (the intensity rising "
        "outward / inward), auto (learned on the first frame: the echo preset)",
        **d,
    )


def _add_force_options(p: Any, d: dict[str, Any], *, suppress: bool) -> None:
    """The image forces beyond edges: patches, block matching, anchor, region, base."""
    p.add_argument(
        "--appearance",
        type=float,
        help="weight of the patch term (Lucas-Kanade against the previous frame) "
        "relative to the edges (default 0)",
        **d,
    )
    p.add_argument(
        "--matching",
        type=float,
        help="weight of block matching against the previous frame (speckle "
        "tracking; default 0, echo 1)",
        **d,
    )
    p.add_argument(
        "--anchor",
        type=float,
        help="weight of block matching against the first frame, against drift "
        "(default 0, echo 1)",
        **d,
    )
    p.add_argument(
        "--region",
        type=float,
        help="weight of the inside/outside intensity term learned on the first "
        "frame (default 0, echo 1)",
        **d,
    )
    p.add_argument(
        "--base",
        type=float,
        help="weight of the base term: a carried valve plane's ring held where the "
        "wall outside it ends, along the long axis (default 1; 0: off)",
        **d,
    )
    _add_search_options(p, d, suppress=suppress)
    p.add_argument(
        "--max-aspect",
        type=float,
        help="largest ratio of a voxel's sides the forces see: longer voxels (thick "
        "slices of a short-axis stack) are interpolated linearly along that axis "
        "(default 2; 0: as given)",
        **d,
    )


def _add_search_options(p: Any, d: dict[str, Any], *, suppress: bool) -> None:
    """How the patches are searched: reach, centre, size, offset, threads."""
    p.add_argument(
        "--search",
        type=float,
        help="block-matching window half-width, mm (default 6)",
        **d,
    )
    p.add_argument(
        "--predict",
        action=argparse.BooleanOptionalAction,
        default=argparse.SUPPRESS if suppress else None,
        help="centre each block-matching window on the node's position predicted "
        "from its last displacement, searching half of --search around it "
        "(default off: faster, and keeps up with large motion, but measured worse on "
        "the speckled phantom and the real echo clip)",
    )
    p.add_argument(
        "--patch-radius",
        type=float,
        help="radius of the matched patches, mm (default 4)",
        **d,
    )
    p.add_argument(
        "--patch-offset",
        type=float,
        help="patch centres this far along the outward normals, into the wall, mm "
        "(default 0; texture preset 4)",
        **d,
    )
    p.add_argument(
        "--threads",
        type=int,
        help="threads a frame may use: block matching beside the edges, its "
        "transforms on several cores (default: the cores; the results are the same)",
        **d,
    )
