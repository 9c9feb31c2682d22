"""``modalmotion phantom heart``: write the beating-heart phantom and its truth."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np
from rich.console import Console
from rich.progress import Progress

from modalmotion.cli._output import print_summary
from modalmotion.errors import InputError
from modalmotion.imaging import HeartPhantom, heart_phantom
from modalmotion.io import save_npz
from modalmotion.io.images import save_sequence, save_volume

__all__ = ["register"]


def _stem(out: Path) -> str:
    name = out.name
    for suffix in (".nii.gz", ".nii"):
        if name.endswith(suffix):
            return name[: -len(suffix)]
    raise InputError(f"--out {str(out)!r} must end in .nii.gz or .nii")


def run_phantom(args: argparse.Namespace) -> int:
    """Generate the phantom sequence, the first-frame mask and the truth."""
    out = Path(args.out)
    stem = _stem(out)
    mask_path = out.with_name(f"{stem}_mask0.nii.gz")
    truth_path = out.with_name(f"{stem}_truth.npz")
    if args.seed < 0:
        raise InputError(f"--seed {args.seed} must be 0 or more")
    spacing = None
    if args.spacing is not None:
        try:
            spacing = [float(v) for v in args.spacing.split(",")]
        except ValueError:
            raise InputError(
                f"--spacing {args.spacing!r} is not three numbers (mm)"
            ) from None
    console = Console(highlight=False)
    with Progress(console=console, transient=True) as progress:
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


def register(sub: Any) -> None:
    """Add the ``phantom`` subcommand (``phantom heart``)."""
    p = sub.add_parser(
        "phantom",
        help="synthetic images with known motion",
        description="Synthetic images with known motion.",
    )
    kinds = p.add_subparsers(dest="kind", required=True, parser_class=type(p))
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
    h.set_defaults(run=run_phantom)
