"""``modalmotion phantom heart``: write the beating-heart phantom and its truth."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console

from modalmotion.cli._output import print_summary, progress_bar
from modalmotion.errors import InputError
from modalmotion.imaging import HeartPhantom, draw_cohort, heart_phantom
from modalmotion.io import save_npz
from modalmotion.io.atomic import (
    atomic_folder,
    check_fits_on_disk,
    check_output_files,
    save_json,
)
from modalmotion.io.images import save_sequence, save_volume
from modalmotion.io.tables import save_csv

__all__ = ["register"]


def _stem(out: Path) -> str:
    name = out.name
    for suffix in (".nii.gz", ".nii"):
        if name.endswith(suffix):
            return name[: -len(suffix)]
    raise InputError(f"--out {str(out)!r} must end in .nii.gz or .nii")


def _outputs(args: argparse.Namespace, *suffixes: str) -> tuple[Path, list[Path]]:
    """``--out`` and its sibling files ``STEM_suffix``; ``--seed`` checked."""
    if args.seed < 0:
        raise InputError(f"--seed {args.seed} must be 0 or more")
    out = Path(args.out)
    stem = _stem(out)
    siblings = [out.with_name(f"{stem}_{suffix}") for suffix in suffixes]
    check_output_files(out, *siblings)  # before the frames are drawn, not after
    return out, siblings


def run_phantom(args: argparse.Namespace) -> int:
    """Generate the phantom sequence, the first-frame mask and the truth."""
    out, (mask_path, truth_path) = _outputs(args, "mask0.nii.gz", "truth.npz")
    spacing = None
    if args.spacing is not None:
        try:
            spacing = [float(v) for v in args.spacing.split(",")]
        except ValueError:
            raise InputError(
                f"--spacing {args.spacing!r} is not three numbers (mm)"
            ) from None
    console = Console(highlight=False)
    with progress_bar(console) as progress:
        task = progress.add_task("phantom frames", total=args.frames)
        images, affine, mask0, truth = heart_phantom(
            frames=args.frames,
            size=args.size,
            spacing=spacing,
            noise=args.noise,
            rng=args.seed,
            params=HeartPhantom(
                atrium=args.atrium or args.realistic,
                papillary=args.papillary or args.realistic,
                apex_recession=args.apex_recession,
                breathing=args.breathing,
                speckle=args.speckle,
                tags=args.tags,
            ),
            on_frame=lambda t, _img: progress.update(task, completed=t + 1),
        )
    duration = float(truth.times[1] - truth.times[0])
    save_sequence(out, images, affine, frame_duration=duration)
    save_volume(mask_path, mask0, affine)
    save_npz(truth_path, affine=affine, **truth.as_arrays())
    v = truth.volumes_ml
    thickening = truth.wall_thickness.max() / truth.wall_thickness[0] - 1
    shortening = 1 - truth.long_axis_length.min() / truth.long_axis_length[0]
    rows: list[tuple[str, Any]] = [
        ("voxel size (mm)", ", ".join(f"{s:.3g}" for s in np.diag(affine)[:3])),
        ("EDV / ESV (mL)", f"{v.max():.1f} / {v.min():.1f}"),
        ("ejection fraction", f"{100 * (1 - v.min() / v.max()):.1f} %"),
        ("wall thickening", f"{100 * thickening:.0f} %"),
        ("long-axis shortening", f"{100 * shortening:.0f} %"),
        ("twist (deg)", f"{truth.params['twist']:.1f}"),
    ]
    print_summary(
        console,
        f"heart phantom {images.shape[:3]} x {images.shape[3]} frames",
        rows,
        (out, mask_path, truth_path),
    )
    return 0


def run_echo(args: argparse.Namespace) -> int:
    """Generate the 2D+time echo phantom, its starting polygon and its truth."""
    from modalmotion.imaging import echo_phantom

    out, (start_path, truth_path) = _outputs(args, "start.json", "truth.npz")
    e = echo_phantom(
        frames=args.frames,
        beats=args.beats,
        pixel=args.pixel,
        speckle=args.speckle,
        clutter=args.clutter,
        reverberation=args.reverberation,
        ramp=args.ramp,
        noise=args.noise,
        first_phase=args.first_phase,
        params=HeartPhantom(
            atrium=True, papillary=args.papillary, apex_recession=args.apex_recession
        ),
        rng=args.seed,
    )
    duration = float(e.times[1] - e.times[0])
    save_sequence(out, e.images, e.affine, frame_duration=duration)
    save_json(
        start_path,
        {
            "points": [[round(float(v), 4) for v in pt] for pt in e.start],
            "units": "mm",
            "valve_plane": "the closing side (last point to first) is the valve plane",
        },
    )
    save_npz(
        truth_path,
        affine=e.affine,
        cavity=e.cavity,
        valid=e.valid,
        areas_mm2=e.areas_mm2,
        times=e.times,
    )
    a = e.areas_mm2[: args.frames]
    console = Console(highlight=False)
    print_summary(
        console,
        f"echo phantom {e.images.shape[:2]} pixels x {e.images.shape[3]} frames",
        [
            ("pixel (mm)", f"{args.pixel:g}"),
            ("ED / ES area (mm^2)", f"{a.max():.0f} / {a.min():.0f}"),
            ("fractional area change", f"{100 * (1 - a.min() / a.max()):.1f} %"),
            (
                "track it with",
                f"modalmotion track {out} --contour {start_path} --valve-plane "
                "--preset echo --out RUN",
            ),
        ],
        (out, start_path, truth_path),
    )
    return 0


_TRUTH_COLUMNS = (
    "id",
    "edv_ml",
    "esv_ml",
    "ejection_fraction_percent",
    "ef_parameter_percent",
    "thickness_mm",
    "thickening_percent",
    "shortening_percent",
    "twist_deg",
    "period_s",
    "frames",
    "voxel_mm",
    "noise",
    "realistic",
)


def _write_subject(tmp: Path, subject: Any, *, rng: int) -> dict[str, Any]:
    """One cohort subject's sequence, mask and truth files; its truth.csv row."""
    images, affine, mask0, truth = heart_phantom(
        frames=subject.frames,
        spacing=subject.spacing,
        noise=subject.noise,
        rng=rng,
        params=subject.params,
    )
    name = subject.id
    duration = float(truth.times[1] - truth.times[0])
    save_sequence(tmp / f"{name}.nii.gz", images, affine, frame_duration=duration)
    save_volume(tmp / f"{name}_mask0.nii.gz", mask0, affine)
    save_npz(tmp / f"{name}_truth.npz", affine=affine, **truth.as_arrays())
    v = truth.volumes_ml
    p = subject.params
    return {
        "id": name,
        "edv_ml": round(float(v.max()), 3),
        "esv_ml": round(float(v.min()), 3),
        "ejection_fraction_percent": round(float(100 * (1 - v.min() / v.max())), 3),
        "ef_parameter_percent": round(100 * p.ef, 3),
        "thickness_mm": round(p.thickness, 3),
        "thickening_percent": round(100 * p.thickening, 2),
        "shortening_percent": round(100 * p.shortening, 2),
        "twist_deg": round(p.twist, 2),
        "period_s": round(p.period_s, 4),
        "frames": subject.frames,
        "voxel_mm": "x".join(f"{h:.3g}" for h in subject.spacing),
        "noise": round(subject.noise, 4),
        "realistic": int(subject.valve_plane),
    }


def _check_cohort(args: argparse.Namespace, out: Path) -> None:
    """``phantom cohort``'s counts in range, and its files within the free disk."""
    if args.seed < 0:
        raise InputError(f"--seed {args.seed} must be 0 or more")
    for name, value, low in (("--n", args.n, 1), ("--size", args.size, 16),
                             ("--frames", args.frames, 4)):  # fmt: skip
        if value < low:
            raise InputError(f"{name} {value} must be {low} or more")
    # before drawing: float32 frames (gzip barely shrinks their noise), a mask
    check_fits_on_disk(
        args.n * args.size**3 * (4 * args.frames + 4),
        out,
        f"a cohort of {args.n} phantoms of {args.size}^3 x {args.frames} frames",
        "use a smaller --n, --size or --frames",
    )


def run_cohort(args: argparse.Namespace) -> int:
    """Write a varied phantom cohort, its truth and ``manifest.csv`` into a folder."""
    out = Path(args.out)
    _check_cohort(args, out)
    subjects = draw_cohort(args.n, size=args.size, frames=args.frames, rng=args.seed)
    console = Console(highlight=False)
    truth_rows: list[dict[str, Any]] = []
    manifest: list[dict[str, Any]] = []
    with atomic_folder(out) as tmp, progress_bar(console) as bar:
        task = bar.add_task("phantom subjects", total=len(subjects))
        for k, subject in enumerate(subjects):
            truth_rows.append(_write_subject(tmp, subject, rng=args.seed * 1000 + k))
            # every subject's first-frame cavity ends in the flat base plane: one
            # lattice parametrisation (valve plane carried) for all, so that node
            # n is the same place in every heart
            manifest.append(
                {
                    "id": subject.id,
                    "sequence": f"{subject.id}.nii.gz",
                    "mask": f"{subject.id}_mask0.nii.gz",
                    "valve_plane": "true",
                }
            )
            bar.update(task, completed=k + 1)
        save_csv(
            tmp / "manifest.csv", manifest, ("id", "sequence", "mask", "valve_plane")
        )
        save_csv(tmp / "truth.csv", truth_rows, _TRUTH_COLUMNS)
        save_json(
            tmp / "cohort_phantom.json",
            {
                "n": len(subjects),
                "size": args.size,
                "frames": args.frames,
                "seed": args.seed,
            },
        )
    efs = [r["ejection_fraction_percent"] for r in truth_rows]
    edvs = [r["edv_ml"] for r in truth_rows]
    print_summary(
        console,
        f"phantom cohort of {len(subjects)} subjects",
        [
            ("EF range (%)", f"{min(efs):.1f} - {max(efs):.1f}"),
            ("EDV range (mL)", f"{min(edvs):.0f} - {max(edvs):.0f}"),
            ("realistic anatomy", str(sum(r["realistic"] for r in truth_rows))),
        ],
        (out / "manifest.csv", out / "truth.csv"),
    )
    return 0


def register(sub: Any) -> None:
    """Add the ``phantom`` subcommand (``phantom heart``)."""
    p = sub.add_parser(
        "phantom",
        help="synthetic images with known motion",
        description="Synthetic images with known motion.",
    )
    kinds = p.add_subparsers(dest="kind", required=True, parser_class=type(p))
    _register_heart(kinds)
    _register_echo(kinds)
    _register_cohort(kinds)


def _register_echo(kinds: Any) -> None:
    """``phantom echo``: the apical long-axis echo view, 2D+time."""
    e = kinds.add_parser(
        "echo",
        help="a 2D+time apical echo clip of the phantom heart (NIfTI + start + truth)",
        description="The heart phantom's apical long-axis view as an echo clip: a "
        "40-degree sector, dark blood, bright speckled wall, the atrium continuous "
        "with the cavity; writes SEQ.nii.gz (X, Y, 1, T), SEQ_start.json (the first "
        "frame's outline from one mitral hinge round the apex to the other, world "
        "mm) and SEQ_truth.npz (the cavity at every frame).",
    )
    e.add_argument("--out", required=True, metavar="SEQ.nii.gz", help="the clip")
    e.add_argument("--frames", type=int, default=30, help="frames a beat (default 30)")
    e.add_argument("--beats", type=int, default=2, help="beats (default 2)")
    e.add_argument("--pixel", type=float, default=0.5, help="pixel, mm (default 0.5)")
    e.add_argument(
        "--speckle", type=float, default=0.8, help="speckle 0..1 (default 0.8)"
    )
    e.add_argument(
        "--clutter", type=float, default=0.3, help="near-field haze (default 0.3)"
    )
    e.add_argument(
        "--reverberation",
        type=float,
        default=0.0,
        help="near-field clutter that stays still, speckled (default 0: none)",
    )
    e.add_argument(
        "--ramp",
        type=float,
        default=0.0,
        help="grey in the blood next to the wall, 0..1 (default 0: none)",
    )
    e.add_argument("--noise", type=float, default=0.03, help="noise (default 0.03)")
    e.add_argument(
        "--first-phase",
        type=float,
        default=0.0,
        help="phase of the first frame, 0..1 (default 0: end-diastole)",
    )
    e.add_argument("--papillary", action="store_true", help="papillary muscles")
    e.add_argument(
        "--apex-recession", type=float, default=0.0, metavar="MM", help="apex motion"
    )
    e.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    e.set_defaults(run=run_echo)


def _register_heart(kinds: Any) -> None:
    """``phantom heart``: one beating ventricle and its truth."""
    h = kinds.add_parser(
        "heart",
        help="a beating left ventricle over one cardiac cycle (4D NIfTI + truth)",
        description="A beating left ventricle (EDV 120 mL, EF 60 %, wall thickening "
        "40 %, long-axis shortening 15 %, twist 12 degrees) with a right-ventricle "
        "blob, MR-like image formation (partial volume, blur, Rician noise). Writes "
        "OUT, OUT_mask0.nii.gz (first-frame cavity) and OUT_truth.npz.",
    )
    h.add_argument("--out", required=True, metavar="SEQ.nii.gz", help="the 4D sequence")
    h.add_argument(
        "--frames", type=int, default=20, help="frames per cycle (default 20)"
    )
    h.add_argument("--size", type=int, default=96, help="voxels per axis (default 96)")
    h.add_argument(
        "--spacing", help="voxel size in mm, as 1.5,1.5,3 (overrides --size)"
    )
    h.add_argument(
        "--noise", type=float, default=0.05, help="Rician noise (default 0.05)"
    )
    h.add_argument(
        "--seed", type=int, default=0, help="random seed, 0 or more (default 0)"
    )
    _add_anatomy_options(h)
    h.set_defaults(run=run_phantom)


def _add_anatomy_options(h: Any) -> None:
    """``phantom heart``'s realistic anatomy and wall textures."""
    h.add_argument(
        "--atrium",
        action="store_true",
        help="a left atrium and aortic outflow continuous with the cavity (no edge "
        "at the valve plane)",
    )
    h.add_argument(
        "--papillary", action="store_true", help="two papillary muscles in the cavity"
    )
    h.add_argument(
        "--realistic", action="store_true", help="--atrium and --papillary together"
    )
    h.add_argument(
        "--apex-recession",
        type=float,
        default=0.0,
        metavar="MM",
        help="apex motion toward the base at end-systole (default 0)",
    )
    h.add_argument(
        "--breathing",
        type=float,
        default=0.0,
        metavar="MM",
        help="amplitude of a rigid breathing shift (period 4 s; default 0)",
    )
    h.add_argument(
        "--speckle",
        type=float,
        default=0.0,
        help="speckle in [0, 1]: a texture attached to the myocardium, fresh in the "
        "blood every frame (default 0)",
    )
    h.add_argument(
        "--tags",
        type=float,
        default=0.0,
        metavar="MM",
        help="SPAMM tag spacing as in tagged MR: a grid of dark lines in the "
        "myocardium that deforms with it and fades over the cycle (0: none)",
    )


def _register_cohort(kinds: Any) -> None:
    """``phantom cohort``: varied subjects, their truth and a batch manifest."""
    c = kinds.add_parser(
        "cohort",
        help="varied beating-heart subjects with their truth and a batch manifest",
        description="N phantom subjects (EF 30-70 %%, EDV 80-200 mL, wall thickness, "
        "thickening, twist, heart rate, noise, voxel size and frame count varied; "
        "every sixth with the realistic anatomy) written into DIR: SUBJECT.nii.gz, "
        "SUBJECT_mask0.nii.gz, SUBJECT_truth.npz, truth.csv and manifest.csv for "
        "'modalmotion batch'. DIR appears only when complete.",
    )
    c.add_argument("--out", required=True, metavar="DIR", help="a new folder")
    c.add_argument("--n", type=int, default=24, help="subjects (default 24)")
    c.add_argument(
        "--size", type=int, default=48, help="typical voxels per axis (default 48)"
    )
    c.add_argument(
        "--frames", type=int, default=12, help="typical frames per cycle (default 12)"
    )
    c.add_argument(
        "--seed", type=int, default=0, help="random seed, 0 or more (default 0)"
    )
    c.set_defaults(run=run_cohort)
