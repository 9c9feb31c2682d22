"""Tracking the heart phantom: time per frame (modal vs nodal) and accuracy against truth.

- ``timing_rows``: a 128^3 phantom (20 frames a cycle, the first 8 tracked),
  24x48 mesh, 60 modes. Per frame: edges
  (3D Canny) + distance map + fit, median over the frames, for the modal
  model on the cropped box (the default), the modal model on the whole frame,
  and the nodal model (every node free, sparse solves) on the same box; mean
  distance to the true cavity boundary beside each (in voxels). Peak memory
  of one frame by tracemalloc.
- ``accuracy_rows``: the phantom at its defaults (96^3, 20 frames), with 2x
  noise, and with 1.5 x 1.5 x 3 mm voxels: the worst frame's mean distance to
  the true endocardium (voxels, the in-plane voxel for anisotropic ones) and
  the ejection fraction against the truth.
- ``spectrum``: the modal analysis of the true material motion of the
  endocardium and of the tracked motion (modes for 95 / 99 %), with its plot.
"""

from __future__ import annotations

import statistics
import time
import tracemalloc

import numpy as np
from scipy.spatial import cKDTree

from modalmotion.core import Lattice
from modalmotion.imaging import HeartPhantom, heart_phantom, sphere_from_mask
from modalmotion.imaging.analysis import motion_spectrum
from modalmotion.imaging.pipeline import TrackingSettings, track


def _distances(out, frames):
    """Mean distance (mm) of each frame's nodes to the true cavity boundary."""
    p = HeartPhantom()
    return [
        float(
            cKDTree(p.cavity_boundary(t / frames)).query(d.fit.surface.nodes)[0].mean()
        )
        for t, d in enumerate(out)
    ]


def _run(images, affine, reference, settings):
    frames = images.shape[-1]
    return list(
        track((images[..., t] for t in range(frames)), affine, reference, settings)
    )


def timing_rows(*, quick: bool = False):
    # a 20-frame cycle (the default frame rate), the first frames tracked
    size, frames = (64, 4) if quick else (128, 8)
    images, affine, mask0, _ = heart_phantom(frames=20, size=size, rng=0)
    images = images[..., :frames]
    voxel = float(affine[0, 0])
    reference = sphere_from_mask(mask0, affine)
    base = TrackingSettings()
    cases = [
        ("modal, cropped box (default)", base),
        ("modal, whole frame", base.with_(margin=None)),
        ("nodal model, cropped box", base.with_(model="nodal")),
    ]
    rows = []
    for name, settings in cases:
        _run(images[..., :1], affine, reference, settings)  # warm-up
        out = _run(images, affine, reference, settings)
        tracemalloc.start()
        _run(images[..., :1], affine, reference, settings)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        d = np.array(_distances(out, 20)) / voxel
        rows.append(
            {
                "case": f"{size}^3, 24x48, {name}",
                "forces_s": statistics.median(f.seconds_forces for f in out),
                "fit_s": statistics.median(f.seconds_fit for f in out),
                "total_s": statistics.median(
                    f.seconds_forces + f.seconds_fit for f in out
                ),
                "iterations": statistics.median(f.fit.iterations for f in out),
                "max_distance_voxels": float(d.max()),
                "mean_distance_voxels": float(d.mean()),
                "peak_mib": peak / 2**20,
            }
        )
    base_total = rows[0]["total_s"]
    for r in rows:
        r["ratio_to_default"] = r["total_s"] / base_total
    return rows


def accuracy_rows(*, quick: bool = False):
    size, frames = (64, 10) if quick else (96, 20)
    cases = [
        ("defaults", {"size": size}, None),
        ("2x noise (0.10)", {"size": size, "noise": 0.10}, None),
        (
            "anisotropic 1.5 x 1.5 x 3 mm"
            if not quick
            else "anisotropic 2.25 x 2.25 x 4.5 mm",
            {"spacing": (1.5, 1.5, 3.0) if not quick else (2.25, 2.25, 4.5)},
            None,
        ),
    ]
    rows, kept = [], None
    for name, phantom, _ in cases:
        t0 = time.perf_counter()
        images, affine, mask0, truth = heart_phantom(frames=frames, rng=0, **phantom)
        reference = sphere_from_mask(mask0, affine)
        out = _run(images, affine, reference, TrackingSettings())
        voxel = float(np.diag(affine)[:3].min())
        d = np.array(_distances(out, frames))
        volumes = np.array([f.fit.surface.volume() / 1e3 for f in out])
        ef = 100 * (1 - volumes.min() / volumes.max())
        true_ef = 100 * (1 - truth.volumes_ml.min() / truth.volumes_ml.max())
        rows.append(
            {
                "case": f"{name}: {images.shape[0]}x{images.shape[1]}x{images.shape[2]}, {frames} frames",
                "max_distance_voxels": float(d.max() / voxel),
                "max_distance_mm": float(d.max()),
                "ef_percent": float(ef),
                "true_ef_percent": float(true_ef),
                "edv_ml": float(volumes.max()),
                "true_edv_ml": float(truth.volumes_ml.max()),
                "seconds_per_frame": statistics.median(
                    f.seconds_forces + f.seconds_fit for f in out
                ),
                "wall_s": time.perf_counter() - t0,
            }
        )
        if kept is None:
            kept = (out, reference, truth)
    return rows, kept


def spectrum(kept, figure=None):
    out, reference, truth = kept
    lattice = Lattice.cylinder(*reference.grid)
    tracked_nodes = np.array([d.fit.surface.nodes for d in out])
    # the truth's endocardial material points on the same 24x48 lattice
    true = motion_spectrum(lattice, truth.endocardium.reshape(len(out), -1, 3))
    tracked = motion_spectrum(lattice, tracked_nodes)
    if figure is not None:
        from modalmotion.io.figures import plot_truncation_error

        plot_truncation_error(
            {
                "true material motion (ground truth)": true.rms_error_mm
                / true.rms_displacement_mm,
                "tracked nodes": tracked.rms_error_mm / tracked.rms_displacement_mm,
            },
            figure,
            title="heart phantom: relative RMS error against the number of modes",
        )
    return {
        "true_95": true.modes_for(0.95),
        "true_99": true.modes_for(0.99),
        "tracked_95": tracked.modes_for(0.95),
        "tracked_99": tracked.modes_for(0.99),
        "n_modes": lattice.n_nodes,
    }


def variant_rows(*, quick: bool = False):
    """Phantoms away from the defaults (no parameter was tuned on them)."""
    from modalmotion.imaging import HeartPhantom as P

    size = 64 if quick else 96
    cases = [
        ("EF 35 %, EDV 180 mL", {"params": P(edv_ml=180, ef=0.35), "size": size}),
        (
            "EF 70 %, EDV 90 mL, wall 12 mm",
            {"params": P(edv_ml=90, ef=0.7, thickness=12), "size": size},
        ),
        ("noise 0.15 (3x)", {"noise": 0.15, "size": size}),
        ("12 frames a cycle, 80^3", {"frames": 12, "size": 80}),
        ("1.2 x 1.2 x 2.5 mm voxels", {"spacing": (1.2, 1.2, 2.5)}),
        (
            "twist 20 deg, shortening 20 %, long axis 50 mm",
            {"params": P(twist=20, shortening=0.2, long_axis=50), "size": size},
        ),
        (
            "blur 1.2 voxel, supersample 3, seed 7",
            {"blur": 1.2, "supersample": 3, "rng": 7, "size": size},
        ),
    ]
    rows = []
    for name, kw in cases:
        kw = dict(kw)
        frames = kw.pop("frames", 10 if quick else 20)
        params = kw.get("params", HeartPhantom())
        kw.setdefault("rng", 0)
        images, affine, mask0, truth = heart_phantom(frames=frames, **kw)
        out = _run(images, affine, sphere_from_mask(mask0, affine), TrackingSettings())
        d = [
            float(
                cKDTree(params.cavity_boundary(t / frames))
                .query(f.fit.surface.nodes)[0]
                .mean()
            )
            for t, f in enumerate(out)
        ]
        v = np.array([f.fit.surface.volume() / 1e3 for f in out])
        rows.append(
            {
                "case": name,
                "max_distance_voxels": max(d) / float(np.diag(affine)[:3].min()),
                "ef_percent": float(100 * (1 - v.min() / v.max())),
                "true_ef_percent": float(
                    100 * (1 - truth.volumes_ml.min() / truth.volumes_ml.max())
                ),
            }
        )
    return rows
