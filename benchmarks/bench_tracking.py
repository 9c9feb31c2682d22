"""Tracking the heart phantom: time per frame (modal vs nodal) and accuracy against truth.

- ``timing_rows``: a 128^3 phantom (20 frames a cycle, the first 8 tracked),
  24x48 mesh, 60 modes. Per frame: edges
  (3D Canny) + distance map + fit, median over the frames, for the modal
  model on the cropped box (the default), the modal model on the whole frame,
  the nodal model (every node free, sparse solves) on the same box, the
  forces beyond edges in one thread and with the block matching beside the
  edge maps (``threads``), and the ``texture`` preset; mean
  distance to the true cavity boundary beside each (in voxels). Peak memory
  of one frame by tracemalloc.
- ``accuracy_rows``: the phantom at its defaults (96^3, 20 frames), with 2x
  noise, and with 1.5 x 1.5 x 3 mm voxels: the worst frame's mean distance to
  the true endocardium (voxels, the in-plane voxel for anisotropic ones) and
  the ejection fraction against the truth.
- ``force_rows``: one Gauss-Newton step's edge force, patch force and modal
  solve, this release's way against the earlier code's, side by side.
- ``search_rows``: one frame's block-matching search, the pipeline's way
  (one set of windows, the first frame's patches kept) against a search per
  reference frame.
- ``spectrum``: the modal analysis of the true material motion of the
  endocardium and of the tracked motion (modes for 95 / 99 %), with its plot.
"""

from __future__ import annotations

import contextlib
import math
import statistics
import time
import tracemalloc
from typing import Any

import numpy as np
from scipy.spatial import cKDTree
from threadpoolctl import threadpool_limits

from modalmotion.core import Lattice
from modalmotion.imaging import HeartPhantom, heart_phantom, sphere_from_mask
from modalmotion.imaging.analysis import motion_spectrum
from modalmotion.imaging.pipeline import TrackingSettings, track
from modalmotion.imaging.quality import turned_area_fraction


def _distances(out, frames):
    """Mean distance (mm) of each frame's nodes to the true cavity boundary."""
    p = HeartPhantom()
    return [
        float(
            cKDTree(p.cavity_boundary(t / frames)).query(d.fit.surface.nodes)[0].mean()
        )
        for t, d in enumerate(out)
    ]


def _truth_distances(out, truth, p):
    """Each frame's node distances (mm) to the phantom's true cavity boundary."""
    return [
        cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)[0]
        for t, f in enumerate(out)
    ]


def _run(images, affine, reference, settings):
    frames = images.shape[-1]
    return list(
        track((images[..., t] for t in range(frames)), affine, reference, settings)
    )


def timing_rows(*, quick: bool = False, repeats: int | None = None):
    """The cases of the module docstring, each tracked ``repeats`` times, interleaved.

    The machines are shared and noisy: every case runs once per round, the
    rounds one after another (5 by default, 1 quick), and each figure is the
    median over the rounds of the per-frame medians; ``ratio_to_default`` is
    the median of each round's ratio to that round's default, ``total_range_s``
    the rounds' fastest and slowest.
    """
    # a 20-frame cycle (the default frame rate), the first frames tracked
    size, frames = (64, 4) if quick else (128, 8)
    rounds = repeats if repeats is not None else (1 if quick else 5)
    images, affine, mask0, _ = heart_phantom(frames=20, size=size, rng=0)
    images = images[..., :frames]
    voxel = float(affine[0, 0])
    reference = sphere_from_mask(mask0, affine)
    base = TrackingSettings()
    forces = base.with_(matching=1.0, anchor=1.0, region=1.0)
    cases = [
        ("modal, cropped box (default)", base),
        ("modal, whole frame", base.with_(margin=None)),
        ("nodal model, cropped box", base.with_(model="nodal")),
        ("+ block matching, anchor, region, 1 thread", forces.with_(threads=1)),
        ("+ block matching, anchor, region, matching beside the edges", forces),
        ("texture preset (patch term in the wall)", TrackingSettings.preset("texture")),
    ]
    runs: list[list[dict]] = [[] for _ in cases]
    tracked: list = [None] * len(cases)  # the first round's frames (distances)
    for _ in range(rounds):
        for k, (_, settings) in enumerate(cases):
            _run(images[..., :1], affine, reference, settings)  # warm-up
            out = _run(images, affine, reference, settings)
            tracked[k] = tracked[k] or out
            runs[k].append(
                {
                    "forces_s": statistics.median(f.seconds_forces for f in out),
                    "fit_s": statistics.median(f.seconds_fit for f in out),
                    "total_s": statistics.median(
                        f.seconds_forces + f.seconds_fit for f in out
                    ),
                }
            )
    rows = []
    for (name, settings), done, out in zip(cases, runs, tracked, strict=True):
        tracemalloc.start()
        _run(images[..., :1], affine, reference, settings)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        d = np.array(_distances(out, 20)) / voxel
        totals = [r["total_s"] for r in done]
        rows.append(
            {
                "case": f"{size}^3, 24x48, {name}",
                "rounds": rounds,
                "forces_s": statistics.median(r["forces_s"] for r in done),
                "fit_s": statistics.median(r["fit_s"] for r in done),
                "total_s": statistics.median(totals),
                "total_range_s": [min(totals), max(totals)],
                "ratio_to_default": statistics.median(
                    r["total_s"] / b["total_s"]
                    for r, b in zip(done, runs[0], strict=True)
                ),
                "iterations": statistics.median(f.fit.iterations for f in out),
                "max_distance_voxels": float(d.max()),
                "mean_distance_voxels": float(d.mean()),
                "peak_mib": peak / 2**20,
            }
        )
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


def _ring_rotation(a, b):
    """Mean rotation (degrees) about z of each ring from nodes ``a`` to ``b`` (R, A, 3).

    About each ring's own centroid, so that a translation (breathing) is no
    rotation.
    """
    a = a - a.mean(axis=-2, keepdims=True)
    b = b - b.mean(axis=-2, keepdims=True)
    cross = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    dot = a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1]
    return np.degrees(np.arctan2(cross, dot)).mean(axis=-1)


def _twist(nodes, reference, truth):
    """Apex-to-base twist (degrees) from frame 0 to ES: tracked and true.

    Between the tracked rings 3 and 15 (on the wall, below the base cap),
    and between the true material rings at the same heights.
    """
    frames = len(nodes)
    es = int(np.argmin(truth.volumes_ml))
    x = np.asarray(nodes).reshape(frames, *reference.grid, 3)
    rot = _ring_rotation(x[0], x[es])
    true_rot = _ring_rotation(truth.endocardium[0], truth.endocardium[es])
    z_rings = x[0, :, :, 2].mean(axis=1)
    z_true = truth.endocardium[0, :, :, 2].mean(axis=1)
    near = [int(np.argmin(np.abs(z_true - z_rings[r]))) for r in (3, 15)]
    return float(rot[3] - rot[15]), float(true_rot[near[0]] - true_rot[near[1]])


def search_rows(*, quick: bool = False):
    """One frame's block-matching search, the pipeline's way against two searches.

    At the phantom's 1.125 mm voxels (96^3 with ``quick``) on the cropped
    frame, 384 nodes, 4 mm patches, +-6 mm: the baseline runs
    :func:`~modalmotion.imaging.appearance.block_match` for the previous
    frame's patches and again for the first frame's (windows built and
    patches transformed for each); the pipeline builds the windows once,
    transforms the previous frame's patches and reuses the first frame's,
    transformed once (``SearchWindows.patches`` / ``find``). Alternating
    calls, medians; peak traced memory of one call each; the matched
    targets of both ways compared.
    """
    from modalmotion.imaging._sampling import smooth_frame
    from modalmotion.imaging.appearance import block_match, search_windows
    from modalmotion.imaging.pipeline import (
        MATCHED_NODES,
        PATCH_SIGMA,
        _sample_of,
        crop_box,
    )

    size = 96 if quick else 128
    images, affine, mask0, _ = heart_phantom(frames=20, size=size, rng=0)
    nodes = sphere_from_mask(mask0, affine).nodes
    x = nodes[_sample_of(len(nodes), MATCHED_NODES)]
    box, a = crop_box(images.shape[:3], affine, nodes, 10.0)
    first, previous, current = (
        smooth_frame(np.ascontiguousarray(images[..., t][box], float), PATCH_SIGMA)
        for t in (0, 1, 2)
    )
    kept = search_windows(current, a, x).patches(first, a, x)

    def twice():
        return (
            block_match(previous, a, x, current, a, sigma=0.0),
            block_match(first, a, x, current, a, sigma=0.0, floor=0.6),
        )

    def once():
        windows = search_windows(current, a, x)
        return windows.match(previous, a, x), windows.find(kept, floor=0.6)

    cases = [("two searches (block_match per reference)", twice)]
    cases.append(("one set of windows, the first frame's patches kept", once))
    times: dict[str, list[float]] = {name: [] for name, _ in cases}
    for _ in range(5 if quick else 15):
        for name, fn in cases:
            t0 = time.perf_counter()
            fn()
            times[name].append(time.perf_counter() - t0)
    rows = []
    results = {}
    for name, fn in cases:
        tracemalloc.start()
        results[name] = fn()
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        rows.append(
            {
                "case": f"{size}^3, {len(x)} nodes, {name}",
                "seconds": statistics.median(times[name]),
                "peak_mib": peak / 2**20,
            }
        )
    base = rows[0]["seconds"]
    (a1, b1), (a2, b2) = results.values()
    differ = max(
        float(np.abs(a1.targets - a2.targets).max()),
        float(np.abs(b1.targets - b2.targets).max()),
    )
    for r in rows:
        r["speedup"] = base / r["seconds"]
        r["max_target_difference_mm"] = differ
    return rows


def search_table(rows):
    lines = [
        "| block-matching search, one frame | ms | speed-up | MiB | targets differ (mm) |",
        "|---|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {1e3 * r['seconds']:.0f} | {r['speedup']:.2f} | "
            f"{r['peak_mib']:.0f} | {r['max_target_difference_mm']:.1e} |"
        )
    return "\n".join(lines)


def _edge_force_einsum(emap, x):
    """The edge force (plane metric) as the earlier code summed it: (C, N, 3) einsums."""
    flat, weight = emap._corners(x)
    edge = emap._nearest_at(flat.reshape(-1)).reshape(weight.shape)
    e, n = emap.points[edge], emap.normals[edge]
    h = float(np.linalg.norm(emap.affine[:3, :3], axis=0).max())
    d = e - x[None]
    tangential = d - np.einsum("cij,cij->ci", d, n)[..., None] * n
    t = np.sqrt(np.einsum("cij,cij->ci", tangential, tangential))
    w = np.clip((t - h) / h, 0.0, 1.0) ** 2
    u, iso = weight * (1.0 - w), weight * w
    un = u[..., None] * n
    a = np.einsum("cni,cnj->nij", un, n) + iso.sum(axis=0)[:, None, None] * np.eye(3)
    b = np.einsum("cni,cn->ni", un, np.einsum("cij,cij->ci", n, e))
    return a, b + np.einsum("cn,cni->ni", iso, e)


def _patch_force_float64(amap, channels, x, scale):
    """The patch force as the earlier code summed it: float64, every sample.

    ``channels`` the frame and its gradient stacked in float64, ``x`` the
    patch centres, ``scale`` the normaliser of ``A``.
    """
    samples = channels.patches(x, amap.offsets)
    g = samples[..., 1:]
    wg = (amap.weights[..., None] * g).transpose(0, 2, 1)
    a = np.matmul(wg, g) / scale
    residual = samples[..., 0] - amap.template
    pull = -np.matmul(wg, residual[..., None])[..., 0] / scale
    return a, np.matmul(a, x[..., None])[..., 0] + pull


def force_rows(*, quick: bool = False):
    """One Gauss-Newton step's pieces, this release's way against the earlier code.

    A 128^3 phantom (96^3 with ``quick``), frame 1 cropped as the pipeline
    does, its 1,152 nodes (the patch force on the pipeline's 384): the
    frame's edge map, Canny and the map sharing the suppression's samples
    (``edges._canny_edge_map``) against the two in
    turn; the edge force (plane metric) summed component
    by component against the earlier code's einsums over ``(C, N, 3)``
    arrays (kept here as the baseline, on the same nearest edges); the
    texture preset's patch force, float32 channels on the patch's
    body-centred half, against float64 and every sample; the modal step's
    ``Phi^T A Phi`` in float32 against float64 (60 modes). Alternating calls,
    medians; the largest difference of the results (for the patch force,
    whose samples differ by design, the median relative difference of
    ``A``).
    """
    from modalmotion.imaging._sampling import Channels
    from modalmotion.imaging.appearance import appearance_map
    from modalmotion.imaging.edges import _canny_edge_map, canny_edges, edge_map
    from modalmotion.imaging.edges import _spacing as affine_spacing
    from modalmotion.imaging.fit import _modal_solve, stiff_lattice
    from modalmotion.imaging.pipeline import (
        MATCHED_NODES,
        _patch_frame,
        _sample_of,
        crop_box,
        image_forces,
    )

    size = 96 if quick else 128
    images, affine, mask0, _ = heart_phantom(frames=20, size=size, rng=0)
    reference = sphere_from_mask(mask0, affine)
    x = reference.nodes
    s = TrackingSettings.preset("texture")
    box, a_crop = crop_box(images.shape[:3], affine, x, s.margin)
    frames = [np.ascontiguousarray(images[..., t][box], float) for t in (0, 1)]
    smoothed, gradient = _patch_frame(frames[1], a_crop, s)
    emap = image_forces(frames[1], a_crop, s, gradient=gradient)
    emap.prefetch(x)
    # the patch term on the pipeline's MATCHED_NODES evenly spread nodes
    watched = _sample_of(len(x), MATCHED_NODES)
    y = x[watched]
    shift = reference.normals()[watched] * s.patch_offset
    before, _ = _patch_frame(frames[0], a_crop, s)
    amap = appearance_map(
        before, a_crop, y, smoothed, a_crop, radius=s.patch_radius, sigma=0.0,
        shift=shift,
    )  # fmt: skip
    # every sample's own normaliser: the median trace of A where the patches
    # were taken (as the term's)
    channels = Channels(
        amap._matched.data.astype(np.float64), amap.image.shape, amap.affine
    )
    a_full = _patch_force_float64(amap, channels, y + shift, 1.0)[0]
    traces = np.trace(a_full, axis1=1, axis2=2)
    full_scale = float(np.median(traces[traces > 0]))
    modes = stiff_lattice(reference, s.stiffness).lowest_modes(60)
    phi = reference.mode_values(modes)
    gram = phi.astype(np.float32)
    proj, pull = emap.linear_force(x, metric="plane")
    diagonal = np.repeat(np.asarray(modes.omega2), 3) + 0.01
    extra = np.zeros((modes.n_modes, 3))
    edge_kw = {"sigma": tuple(s.sigma * affine_spacing(a_crop)), "low": s.low,
               "high": s.high, "gradient": gradient}  # fmt: skip
    pairs = [
        (
            "edge map of the crop (Canny, then the map)",
            lambda: (
                edge_map(
                    canny_edges(frames[1], a_crop, **edge_kw)[0],
                    a_crop,
                    gradient=gradient,
                ).points
            ),
            lambda: (
                _canny_edge_map(
                    frames[1],
                    a_crop,
                    sigma=edge_kw["sigma"],
                    low=s.low,
                    high=s.high,
                    gradient=gradient,
                ).points
            ),
        ),
        (
            "edge force (plane), 1152 nodes",
            lambda: _edge_force_einsum(emap, x),
            lambda: emap.linear_force(x, metric="plane"),
        ),
        (
            f"patch force (texture preset), {len(y)} nodes",
            lambda: _patch_force_float64(amap, channels, y + shift, full_scale),
            lambda: amap.linear_force(y),
        ),
        (
            "modal step, 60 modes",
            lambda: _modal_solve(phi, proj, pull, x, diagonal, extra),
            lambda: _modal_solve(phi, proj, pull, x, diagonal, extra, gram=gram),
        ),
    ]
    rows = []
    for name, old, new in pairs:
        with threadpool_limits(limits=1, user_api="blas"):  # as the fit has it
            old(), new()  # warm
            times = {"old": [], "new": []}
            for _ in range(7 if quick else 25):
                for key, fn in (("old", old), ("new", new)):
                    t0 = time.perf_counter()
                    fn()
                    times[key].append(time.perf_counter() - t0)
            r_old, r_new = old(), new()
        if name.startswith("patch"):
            a_old, a_new = r_old[0], r_new[0]
            scale = np.linalg.norm(a_old, axis=(1, 2))
            ok = scale > 0
            diff = float(
                np.median(np.linalg.norm(a_new - a_old, axis=(1, 2))[ok] / scale[ok])
            )
            what = "median relative difference of A"
        else:
            pieces = r_old if isinstance(r_old, tuple) else (r_old,)
            news = r_new if isinstance(r_new, tuple) else (r_new,)
            diff = max(
                float(np.abs(p - q).max() / np.abs(p).max())
                for p, q in zip(pieces, news, strict=True)
            )
            what = "largest difference, relative"
        t_old, t_new = statistics.median(times["old"]), statistics.median(times["new"])
        rows.append(
            {
                "case": f"{size}^3, {name}",
                "earlier_ms": 1e3 * t_old,
                "now_ms": 1e3 * t_new,
                "ratio": t_new / t_old,
                "difference": diff,
                "difference_kind": what,
            }
        )
    return rows


def force_table(rows):
    lines = [
        "| a frame's piece (the edge map once a frame, the rest once a step) "
        "| earlier code ms | this release ms "
        "| ratio | results differ |",
        "|---|---:|---:|---:|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {r['earlier_ms']:.2f} | {r['now_ms']:.2f} | "
            f"{r['ratio']:.2f} | {r['difference']:.1e} ({r['difference_kind']}) |"
        )
    return "\n".join(lines)


def twist_rows(*, quick: bool = False):
    """The twist of a textured wall at 1.1 mm voxels: speckle (two seeds), tags.

    The phantom with Rayleigh speckle 0.8 attached to the myocardium, or
    with SPAMM tags 8 mm apart (tagged MR), 128^3
    (1.125 mm; 64^3 with ``quick``), 10 frames a cycle: the defaults (edges),
    the defaults with two levels (the motion between frames is up to 4
    voxels), and the ``texture`` preset (the patch term on patches in the
    wall). At 2.25 mm (the anatomy rows) the speckle's grain (about 1.6 mm
    round the wall) is below the voxel: no method sees the twist there.
    """
    from modalmotion.imaging import HeartPhantom

    size, frames = (64 if quick else 128), 10
    methods = [
        ("defaults (edges)", TrackingSettings()),
        ("defaults, 2 levels", TrackingSettings(levels=2)),
        ("texture preset", TrackingSettings.preset("texture")),
    ]
    rows = []
    walls = [
        ("speckle seed 0", HeartPhantom(speckle=0.8), 0),
        ("speckle seed 1", HeartPhantom(speckle=0.8), 1),
        ("SPAMM tags 8 mm", HeartPhantom(tags=8.0), 0),
    ]
    for wall, p, seed in walls:
        images, affine, mask0, truth = heart_phantom(
            frames=frames, size=size, rng=seed, params=p
        )
        reference = sphere_from_mask(mask0, affine)
        voxel = float(np.diag(affine)[:3].min())
        for name, settings in methods:
            out = _run(images, affine, reference, settings)
            dist = [
                cKDTree(truth.cavity_boundary(p, t)).query(f.fit.surface.nodes)[0]
                / voxel
                for t, f in enumerate(out)
            ]
            twist, true_twist = _twist(
                [f.fit.surface.nodes for f in out], reference, truth
            )
            rows.append(
                {
                    "case": f"{size}^3, {wall}, {name}",
                    "worst_mean_voxels": float(max(d.mean() for d in dist)),
                    "worst_p95_voxels": float(max(np.percentile(d, 95) for d in dist)),
                    "twist_deg": twist,
                    "true_twist_deg": true_twist,
                    "seconds_per_frame": statistics.median(
                        f.seconds_forces + f.seconds_fit for f in out[1:]
                    ),
                }
            )
    return rows


def twist_table(rows):
    lines = [
        "| textured phantom, 10 frames | worst frame: mean / p95 distance (voxels) "
        "| twist deg tracked / true | error deg | s / frame |",
        "|---|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {r['worst_mean_voxels']:.3f} / {r['worst_p95_voxels']:.2f} "
            f"| {r['twist_deg']:.1f} / {r['true_twist_deg']:.1f} "
            f"| {r['twist_deg'] - r['true_twist_deg']:+.1f} "
            f"| {r['seconds_per_frame']:.2f} |"
        )
    return "\n".join(lines)


def _against_truth(out, affine, truth, params):
    """Worst frame's mean and p95 node distance to the true cavity (voxels), EF."""
    voxel = float(np.linalg.norm(np.asarray(affine)[:3, :3], axis=0).min())
    dist = [d / voxel for d in _truth_distances(out, truth, params)]
    volumes = np.array([f.fit.surface.volume() / 1e3 for f in out])
    return {
        "worst_mean_voxels": float(max(d.mean() for d in dist)),
        "worst_p95_voxels": float(max(np.percentile(d, 95) for d in dist)),
        "ef_percent": float(100 * (1 - volumes.min() / volumes.max())),
        "true_ef_percent": float(
            100 * (1 - truth.volumes_ml.min() / truth.volumes_ml.max())
        ),
    }


def anatomy_rows(*, quick: bool = False):
    """Realistic-anatomy phantoms (defaults of the tracker, none tuned per case).

    Worst frame's mean and 95th-percentile node distance to the true cavity
    boundary (voxels), EF, the modal analysis of the tracked motion, and, on a
    speckled phantom, the apex-to-base twist recovered between rings 3 and 15
    (on the wall, below the base cap) against the truth at the same heights.
    """
    from modalmotion.imaging import HeartPhantom

    size = 48 if quick else 64
    frames = 10
    cases = [
        (
            "atrium + outflow + papillary, valve plane carried",
            {"atrium": True, "papillary": True},
            {},
        ),
        (
            "... + apex recedes 8 mm + breathing 4 mm, valve plane carried",
            {
                "atrium": True,
                "papillary": True,
                "apex_recession": 8.0,
                "breathing": 4.0,
            },
            {},
        ),
        (
            "atrium + aortic outflow + papillary muscles",
            {"atrium": True, "papillary": True},
            {},
        ),
        (
            "... + apex recedes 8 mm",
            {"atrium": True, "papillary": True, "apex_recession": 8.0},
            {},
        ),
        (
            "... + breathing 4 mm",
            {
                "atrium": True,
                "papillary": True,
                "apex_recession": 8.0,
                "breathing": 4.0,
            },
            {},
        ),
        ("speckle 0.8, edges only", {"speckle": 0.8}, {}),
        (
            "speckle 0.8, block matching",
            {"speckle": 0.8},
            {"matching": 1.0, "search": 4.0},
        ),
    ]
    rows = []
    for name, params, settings in cases:
        p = HeartPhantom(**params)
        images, affine, mask0, truth = heart_phantom(
            frames=frames, size=size, rng=0, params=p
        )
        reference = sphere_from_mask(mask0, affine, valve_plane="carried" in name)
        out = _run(images, affine, reference, TrackingSettings(**settings))
        nodes = np.array([f.fit.surface.nodes for f in out])
        spec = motion_spectrum(Lattice.cylinder(*reference.grid), nodes)
        twist, true_twist = _twist(nodes, reference, truth)
        rows.append(
            {
                "case": name,
                "size": size,
                "frames": frames,
                **_against_truth(out, affine, truth, p),
                "modes_95_99": [spec.modes_for(0.95), spec.modes_for(0.99)],
                "twist_deg": twist,
                "true_twist_deg": true_twist,
                "flagged": sum(f.quality.flagged for f in out),
                "seconds_per_frame": statistics.median(
                    f.seconds_forces + f.seconds_fit for f in out
                ),
            }
        )
    return rows


UNSEEN = (
    ("small ventricle: EDV 70 ml, EF 0.5", {"edv_ml": 70.0, "ef": 0.5}, 3, {}),
    ("dilated: EDV 200 ml, EF 0.3", {"edv_ml": 200.0, "ef": 0.3}, 4, {}),
    ("hyperdynamic: EF 0.72, twist 20 deg", {"ef": 0.72, "twist": 20.0}, 5, {}),
    (
        "thick wall 13 mm, shortening 0.25",
        {"thickness": 13.0, "shortening": 0.25},
        6,
        {},
    ),
    ("thin wall 6 mm, long axis 55 mm", {"thickness": 6.0, "long_axis": 55.0}, 7, {}),
    (
        "atrium + papillary, apex recedes 12 mm, breathing 6 mm, carried",
        {"atrium": True, "papillary": True, "apex_recession": 12.0, "breathing": 6.0},
        8,
        {"valve_plane": True},
    ),
    (
        "atrium + papillary, apex recedes 12 mm, carried",
        {"atrium": True, "papillary": True, "apex_recession": 12.0},
        8,
        {"valve_plane": True},
    ),
    (
        "atrium, EDV 160 ml, EF 0.4, carried",
        {"atrium": True, "edv_ml": 160.0, "ef": 0.4},
        9,
        {"valve_plane": True},
    ),
    (
        "atrium, speckle 0.5, carried",
        {"atrium": True, "speckle": 0.5},
        10,
        {"valve_plane": True},
    ),
    ("noise 0.12", {}, 11, {"noise": 0.12}),
    (
        "1.5 x 1.5 x 3 mm voxels, atrium + papillary, carried",
        {"atrium": True, "papillary": True},
        12,
        {"valve_plane": True, "spacing": (1.5, 1.5, 3.0)},
    ),
)
"""Phantom variants never used to choose a setting (other seeds, sizes, walls,
motions), for :func:`unseen_rows`."""


SLICES = (
    # the variants that showed the edges' smoothing along slices up to twice
    # as thick (a sigma of their own voxels) and chose pipeline.edge_sigma
    ("2 x 2 x 4 mm, atrium, carried", {"atrium": True}, 27, (2.0, 2.0, 4.0)),
    ("2 x 2 x 4 mm, atrium, carried", {"atrium": True}, 30, (2.0, 2.0, 4.0)),
    ("2 x 2 x 3.9 mm, atrium, carried", {"atrium": True}, 44, (2.0, 2.0, 3.9)),
    (
        "2 x 2 x 4 mm, atrium, apex recedes 12 mm, carried",
        {"atrium": True, "apex_recession": 12.0},
        45,
        (2.0, 2.0, 4.0),
    ),
    ("2 x 2 x 4 mm", {}, 27, (2.0, 2.0, 4.0)),
    ("1 x 1 x 2 mm, atrium, carried", {"atrium": True}, 41, (1.0, 1.0, 2.0)),
    ("1.75 x 1.75 x 3.5 mm, atrium, carried", {"atrium": True}, 43, (1.75, 1.75, 3.5)),
    # held out: run once the rule was chosen
    (
        "1.25 x 1.25 x 2.5 mm, atrium + papillary, carried",
        {"atrium": True, "papillary": True},
        71,
        (1.25, 1.25, 2.5),
    ),
    (
        "1.8 x 1.8 x 3.6 mm, atrium, breathing 5 mm, carried",
        {"atrium": True, "breathing": 5.0},
        72,
        (1.8, 1.8, 3.6),
    ),
    ("2.25 x 2.25 x 4.5 mm, atrium, carried", {"atrium": True}, 73, (2.25, 2.25, 4.5)),
    ("2.25 x 2.25 x 4.5 mm", {}, 74, (2.25, 2.25, 4.5)),
    (
        "1.5 x 1.5 x 2.25 mm, atrium, EF 0.45, carried",
        {"atrium": True, "ef": 0.45},
        75,
        (1.5, 1.5, 2.25),
    ),
    (
        "2 x 2 x 3 mm, atrium + papillary, apex recedes 15 mm, carried",
        {"atrium": True, "papillary": True, "apex_recession": 15.0},
        76,
        (2.0, 2.0, 3.0),
    ),
    (
        "2 x 2 x 4 mm, atrium, speckle 0.5, carried",
        {"atrium": True, "speckle": 0.5},
        77,
        (2.0, 2.0, 4.0),
    ),
    ("2 x 4 x 2 mm (thick y), atrium, carried", {"atrium": True}, 78, (2.0, 4.0, 2.0)),
    (
        "1.4 x 1.4 x 2.8 mm, atrium, EDV 180 ml, EF 0.35, carried",
        {"atrium": True, "edv_ml": 180.0, "ef": 0.35},
        79,
        (1.4, 1.4, 2.8),
    ),
)
"""Voxels up to twice as long along one axis as across (:func:`slice_rows`):
the first seven found the edges' smoothing of a voxel along z too wide, the
rest were held out until the rule was chosen."""


def slice_rows(*, quick: bool = False):
    """The defaults on :data:`SLICES` (10 frames), as :func:`unseen_rows` reports."""
    cases = [
        (
            name,
            params,
            seed,
            {"spacing": spacing, "valve_plane": params.get("atrium", False)},
        )
        for name, params, seed, spacing in (SLICES[:2] if quick else SLICES)
    ]
    return unseen_rows(cases=cases)


OBLIQUE = (
    # (name, phantom, seed, turn of the grid in the world: xyz degrees, voxels mm)
    ("isotropic 1.5 mm", {}, 120, (35.0, -20.0, 50.0), (1.5, 1.5, 1.5)),
    ("isotropic 2 mm", {}, 121, (60.0, 10.0, -30.0), (2.0, 2.0, 2.0)),
    ("1.5 x 1.5 x 3 mm", {}, 122, (35.0, -20.0, 50.0), (1.5, 1.5, 3.0)),
    ("1.5 x 1.5 x 3 mm", {}, 123, (0.0, 45.0, 0.0), (1.5, 1.5, 3.0)),
    ("1.5 x 1.5 x 3 mm, long axis across the slices", {}, 124, (90.0, 0.0, 0.0),
     (1.5, 1.5, 3.0)),
    ("isotropic 1.5 mm, atrium + papillary, carried",
     {"atrium": True, "papillary": True}, 125, (35.0, -20.0, 50.0), (1.5, 1.5, 1.5)),
    ("1.5 x 1.5 x 3 mm, atrium, carried", {"atrium": True}, 126, (0.0, 45.0, 0.0),
     (1.5, 1.5, 3.0)),
    ("isotropic 1.5 mm, EF 0.35, EDV 180 ml, twist 20", {"ef": 0.35, "edv_ml": 180.0,
     "twist": 20.0}, 127, (-40.0, 25.0, 70.0), (1.5, 1.5, 1.5)),
    ("1.2 x 1.2 x 2.4 mm, atrium, apex recedes 10 mm, breathing 5 mm, carried",
     {"atrium": True, "apex_recession": 10.0, "breathing": 5.0}, 128,
     (20.0, 30.0, -15.0), (1.2, 1.2, 2.4)),
    ("isotropic 1.5 mm, speckle 0.6", {"speckle": 0.6}, 129, (15.0, -35.0, 40.0),
     (1.5, 1.5, 1.5)),
)  # fmt: skip
"""The left ventricle at an angle to the voxels (a CT or 3D echo volume, or a
3D acquisition not planned along the heart): each phantom, built on 1.5 mm
voxels with its long axis along z, resampled (trilinear) on a grid turned
in the world; the truth stays in world mm. Seeds never used before; none
of these chose a setting."""


def on_turned_grid(images, affine, mask0, angles, spacing):
    """Frames and mask resampled on a grid turned by ``angles`` (xyz degrees).

    The new grid has ``spacing`` mm voxels, is centred where the old one is
    and spans 0.8 of its extent (the corners of a turned box would reach
    past it); world coordinates are the same, so the phantom's truth holds.
    Returns ``(images (X, Y, Z, T), affine, mask (X, Y, Z) bool)``.
    """
    import scipy.ndimage as ndi
    from scipy.spatial.transform import Rotation

    old = np.asarray(affine, dtype=np.float64)
    shape0 = np.array(images.shape[:3])
    centre = old[:3, :3] @ ((shape0 - 1) / 2) + old[:3, 3]
    extent = 0.8 * shape0 * np.linalg.norm(old[:3, :3], axis=0)
    shape = np.ceil(extent / np.asarray(spacing)).astype(int)
    turned = np.eye(4)
    turned[:3, :3] = Rotation.from_euler("xyz", angles, degrees=True).as_matrix()
    turned[:3, :3] = turned[:3, :3] @ np.diag(spacing)
    turned[:3, 3] = centre - turned[:3, :3] @ ((shape - 1) / 2)
    m = np.linalg.solve(old, turned)  # new voxel -> old voxel

    def resample(volume):
        return ndi.affine_transform(
            volume, m[:3, :3], m[:3, 3], output_shape=tuple(shape), order=1,
            mode="nearest",
        )  # fmt: skip

    frames = np.stack([resample(images[..., t]) for t in range(images.shape[-1])], -1)
    return frames, turned, resample(mask0.astype(np.float64)) > 0.5


def oblique_rows(*, quick: bool = False):
    """The defaults on :data:`OBLIQUE` (10 frames), the columns of :func:`unseen_rows`."""
    rows = []
    for name, params, seed, angles, spacing in OBLIQUE[:2] if quick else OBLIQUE:
        p = HeartPhantom(**params)
        images, affine, mask0, truth = heart_phantom(
            frames=10, rng=seed, params=p, size=48 if quick else 96
        )
        frames, turned, mask = on_turned_grid(images, affine, mask0, angles, spacing)
        reference = sphere_from_mask(mask, turned, valve_plane=p.atrium)
        out = _run(frames, turned, reference, TrackingSettings())
        rows.append(
            _variant_row(
                f"{name}, turned {angles}, seed {seed}",
                out,
                turned,
                truth,
                p,
                reference,
            )
        )
    return rows


def _variant_row(case, out, affine, truth, params, reference):
    """One row of :func:`unseen_rows`' columns for a tracked phantom variant."""
    return {
        "case": case,
        **_against_truth(out, affine, truth, params),
        "refitted": sum(f.refitted for f in out),
        "flagged": sum(f.quality.flagged for f in out),
        "turned_percent": 100
        * max(turned_area_fraction(f.fit.surface, reference) for f in out),
    }


def random_variants(
    count: int = 14, *, seed: int = 2026, first: int = 100
) -> list[tuple[Any, ...]]:
    """Phantom variants drawn at random (:func:`random_rows`), as :data:`UNSEEN` lists them.

    EDV 60-220 ml, EF 0.25-0.75, walls 6-13 mm, long axes 40-65 mm, twist
    0-25 degrees, shortening 0.08-0.25; six in ten with an atrium (its valve
    plane carried), papillary muscles half of those, the apex receding 0-14
    mm and breathing 0-7 mm; four in ten noisier (0.04-0.15). Phantom seeds
    ``first`` on (100: the first draw's, 5100 the second's).
    """
    import random

    r = random.Random(seed)
    cases = []
    for k in range(count):
        params: dict[str, Any] = {
            "edv_ml": round(r.uniform(60, 220)),
            "ef": round(r.uniform(0.25, 0.75), 2),
            "thickness": round(r.uniform(6, 13), 1),
            "long_axis": round(r.uniform(40, 65)),
            "twist": round(r.uniform(0, 25)),
            "shortening": round(r.uniform(0.08, 0.25), 2),
        }
        extra: dict[str, Any] = {}
        if r.random() < 0.6:
            params |= {
                "atrium": True,
                "papillary": r.random() < 0.5,
                "apex_recession": round(r.uniform(0, 14)),
                "breathing": round(r.uniform(0, 7)),
            }
            extra["valve_plane"] = True
        if r.random() < 0.4:
            extra["noise"] = round(r.uniform(0.04, 0.15), 2)
        words = [f"EDV {params['edv_ml']}, EF {params['ef']}"]
        words.append(f"wall {params['thickness']}, twist {params['twist']}")
        if params.get("atrium"):
            words.append(
                "atrium"
                + (" + papillary" if params["papillary"] else "")
                + f", apex {params['apex_recession']}, breathing {params['breathing']}"
            )
        if "noise" in extra:
            words.append(f"noise {extra['noise']}")
        cases.append((", ".join(words), params, first + k, extra))
    return cases


def random_rows(*, quick: bool = False):
    """The defaults on :func:`random_variants` (64^3, 10 frames), as :func:`unseen_rows`."""
    return unseen_rows(cases=random_variants(3 if quick else 14))


def carried_valve_rows(*, quick: bool = False):
    """The defaults and the ``texture`` preset on a third, held-out draw.

    The first 12 variants with a carried valve plane (an atrium) of
    ``random_variants(30, seed=2032, first=6100)``, 64^3, 10 frames: the
    defaults lose a base there that the preset's patch term, in the wall,
    holds; the preset's ejection fractions run lower. Rows of
    :func:`unseen_rows` with ``settings`` naming which.
    """
    cases = [
        c for c in random_variants(30, seed=2032, first=6100) if c[3].get("valve_plane")
    ]
    cases = cases[: 2 if quick else 12]
    rows = []
    for label, settings in (
        ("defaults", TrackingSettings()),
        ("texture preset", TrackingSettings.preset("texture")),
    ):
        rows += [
            r | {"case": f"{r['case']}, {label}"}
            for r in unseen_rows(cases=cases, settings=settings)
        ]
    return rows


def random_rows_second(*, quick: bool = False):
    """A second draw of :func:`random_variants` (24, another seed), run once as it came.

    Drawn after every setting had been chosen, to see how the first draw's
    13 of 14 holds on cases nobody had looked at.
    """
    return unseen_rows(cases=random_variants(3 if quick else 24, seed=2031, first=5100))


BASE_DRAWS = (
    ("first draw", 14, 2026, 100, None),
    ("second draw", 24, 2031, 5100, None),
    ("third draw", 30, 2032, 6100, 12),
    ("fourth draw", 40, 2033, 7100, 16),
    ("fifth draw", 40, 2034, 8100, 16),
)
"""The random draws whose carried-valve variants :func:`base_rows` tracks:
(name, count, seed, first phantom seed, how many carried ones at most).
The fourth was drawn while the base term was built (a profile 10 mm either
side of the ring lost one of it; that chose the window), the fifth after
every setting was chosen, and run once."""


def base_cases(*, quick: bool = False) -> list[tuple[Any, ...]]:
    """The carried-valve variants of :data:`BASE_DRAWS` and :data:`SLICES`."""
    cases = []
    for name, count, seed, first, most in BASE_DRAWS:
        carried = [
            (f"{name}: {c[0]}", *c[1:])
            for c in random_variants(count, seed=seed, first=first)
            if c[3].get("valve_plane")
        ]
        cases += carried[: (1 if quick else most)]
    cases += [
        (f"slices {n}", params, seed, {"spacing": spacing, "valve_plane": True})
        for n, params, seed, spacing in SLICES
        if params.get("atrium")
    ][: 1 if quick else None]
    return cases


def base_rows(*, quick: bool = False):
    """The defaults with the base term off and on, side by side, per carried case.

    :func:`base_cases` (the valve plane carried, an atrium above it), 64^3
    or the slices' voxels, 10 frames: rows of :func:`unseen_rows` with
    ``base`` 0 or 1 (the default).
    """
    cases = base_cases(quick=quick)
    rows = []
    for weight in (0.0, 1.0):
        for r in unseen_rows(cases=cases, settings=TrackingSettings(base=weight)):
            rows.append(r | {"base": weight})
    return rows


def _met(r) -> bool:
    return (
        r["worst_mean_voxels"] <= 0.4
        and r["worst_p95_voxels"] <= 1.2
        and abs(r["ef_percent"] - r["true_ef_percent"]) <= 2
    )


def _side_by_side(off, on, head):
    """Rows of one setting ``off`` and ``on`` (lists, the same cases), one line a case."""
    by_case = {r["case"]: r for r in on}
    lines = [head, "|---|---:|---:|---|"]
    for a in off:
        b = by_case[a["case"]]
        cells = [
            f"{r['worst_mean_voxels']:.3f} / {r['worst_p95_voxels']:.2f}, "
            f"{r['ef_percent']:.1f} / {r['true_ef_percent']:.1f}"
            for r in (a, b)
        ]
        marks = " / ".join("met" if _met(r) else "not met" for r in (a, b))
        lines.append(f"| {a['case']} | {cells[0]} | {cells[1]} | {marks} |")
    lines.append(
        f"| **targets met** | {sum(map(_met, off))} of {len(off)} "
        f"| {sum(map(_met, on))} of {len(on)} | |"
    )
    return "\n".join(lines)


def base_table(rows):
    """:func:`base_rows` as one line a case, off and on side by side."""
    return _side_by_side(
        [r for r in rows if r["base"] == 0.0],
        [r for r in rows if r["base"] != 0.0],
        "| carried valve plane (10 frames) | base off: mean / p95 (voxels), EF "
        "tracked / true | base on (the default) | met off / on |",
    )


def random_rows_all_kinds(*, quick: bool = False):
    """A draw of all kinds (24, seed 2035, phantom seeds 9100 on), run once as it came.

    Drawn with the fifth (:data:`BASE_DRAWS`) after the base term was chosen:
    carried valve planes and not, the defaults.
    """
    return unseen_rows(cases=random_variants(3 if quick else 24, seed=2035, first=9100))


def seventh_draw_rows(*, quick: bool = False):
    """A seventh draw of all kinds (24, seed 2037, phantom seeds 9300 on), run once.

    Drawn after every setting was chosen (the base term, the refit of the
    boundary's own polarity): :func:`unseen_rows` at the defaults.
    """
    return unseen_rows(cases=random_variants(3 if quick else 24, seed=2037, first=9300))


def turned_refit_rows(*, quick: bool = False):
    """A sixth draw of all kinds, the turned-wall refit off and on, side by side.

    ``random_variants(24, seed=2036, first=9200)``, drawn after the refit
    (:data:`~modalmotion.imaging.pipeline.TURNED_REFIT`) was chosen on the
    all-kinds draw's seed 9121, run once as it came: rows of
    :func:`unseen_rows` with ``turned_refit`` False (the threshold raised past
    1, so that no frame is fitted again) or True (the default).
    """
    import modalmotion.imaging.pipeline as pipeline

    cases = random_variants(3 if quick else 24, seed=2036, first=9200)
    rows = []
    kept = pipeline.TURNED_REFIT
    try:
        for on in (False, True):
            pipeline.TURNED_REFIT = kept if on else math.inf
            rows += [r | {"turned_refit": on} for r in unseen_rows(cases=cases)]
    finally:
        pipeline.TURNED_REFIT = kept
    return rows


def turned_refit_table(rows):
    """:func:`turned_refit_rows`, one line a case, off and on side by side."""
    return _side_by_side(
        [r for r in rows if not r["turned_refit"]],
        [r for r in rows if r["turned_refit"]],
        "| a sixth draw (10 frames) | refit off: mean / p95 (voxels), EF tracked "
        "/ true | refit on (the default) | met off / on |",
    )


def unseen_rows(
    *,
    quick: bool = False,
    settings: TrackingSettings | None = None,
    cases: Any = None,
):
    """The defaults (or ``settings``) on :data:`UNSEEN`: 64^3 (or the given voxels), 10 frames.

    Worst frame's mean and 95th-percentile node distance to the true cavity
    boundary (voxels of the shortest side), EF tracked and true, frames
    refitted and flagged. ``cases``: others than :data:`UNSEEN`, as it
    lists them.
    """
    rows = []
    if cases is None:
        cases = UNSEEN[:3] if quick else UNSEEN
    for name, params, seed, extra in cases:
        p = HeartPhantom(**params)
        kw = {"noise": extra["noise"]} if "noise" in extra else {}
        if "spacing" in extra:
            kw["spacing"] = extra["spacing"]
        else:
            kw["size"] = 48 if quick else 64
        images, affine, mask0, truth = heart_phantom(
            frames=10, rng=seed, params=p, **kw
        )
        reference = sphere_from_mask(
            mask0, affine, valve_plane=extra.get("valve_plane", False)
        )
        out = _run(images, affine, reference, settings or TrackingSettings())
        rows.append(
            _variant_row(f"{name}, seed {seed}", out, affine, truth, p, reference)
        )
    return rows


FOUR_TERMS = {"matching": 1.0, "anchor": 1.0, "region": 1.0}
"""Edges + block matching + anchor + region (the echo preset's forces)."""


def four_term_rows(*, quick: bool = False):
    """:data:`UNSEEN` tracked with all four terms (64^3, 10 frames a cycle).

    The columns of :func:`unseen_rows`. At 10 frames a cycle the motion
    between frames is 4-5 mm at the apex, most of the block matching's
    +-6 mm search: the case where a match peaking on its window's border
    (no maximum found) pulled the anchor along the wall.
    """
    return unseen_rows(quick=quick, settings=TrackingSettings(**FOUR_TERMS))


THICK = (
    ("1.5 x 1.5 x 5 mm", (1.5, 1.5, 5.0), 13, {}),
    ("1.5 x 1.5 x 8 mm", (1.5, 1.5, 8.0), 13, {}),
    ("1.2 x 1.2 x 10 mm", (1.2, 1.2, 10.0), 15, {}),
    ("1.5 x 1.5 x 8 mm, atrium + papillary, carried", (1.5, 1.5, 8.0), 14,
     {"atrium": True, "papillary": True}),
)  # fmt: skip
"""Stacks of thick slices (cine MR short-axis stacks), seeds never used before."""


def thick_rows(*, quick: bool = False):
    """:data:`THICK` tracked as given and interpolated (``max_aspect`` None / 2).

    10 frames a cycle, the defaults otherwise; worst frame's mean and p95
    node distance to the true cavity boundary in mm (voxels are not one
    length here), EF tracked and true, flagged frames, seconds a frame.
    """
    rows = []
    for name, spacing, seed, params in THICK[:2] if quick else THICK:
        p = HeartPhantom(**params)
        images, affine, mask0, truth = heart_phantom(
            frames=10, rng=seed, params=p, spacing=spacing
        )
        reference = sphere_from_mask(mask0, affine, valve_plane=p.atrium)
        for aspect in (None, 2.0):
            t0 = time.perf_counter()
            out = _run(images, affine, reference, TrackingSettings(max_aspect=aspect))
            seconds = (time.perf_counter() - t0) / len(out)
            d = _truth_distances(out, truth, p)
            volumes = np.array([f.fit.surface.volume() for f in out])
            rows.append(
                {
                    "case": f"{name}, seed {seed}",
                    "max_aspect": aspect,
                    "worst_mean_mm": float(max(x.mean() for x in d)),
                    "worst_p95_mm": float(max(np.percentile(x, 95) for x in d)),
                    "ef_percent": float(100 * (1 - volumes.min() / volumes.max())),
                    "true_ef_percent": float(
                        100 * (1 - truth.volumes_ml.min() / truth.volumes_ml.max())
                    ),
                    "flagged": sum(f.quality.flagged for f in out),
                    "seconds_per_frame": seconds,
                }
            )
    return rows


JUMP_SIZES = (48, 64, 96, 128, 192)
"""Grid sizes of :func:`jump_rows` (144 mm across: 3 to 0.75 mm voxels)."""


def jump_rows(*, quick: bool = False):
    """End-diastole to end-systole in one frame (4 frames a cycle), by voxel size.

    The defaults, whose flagged frames are fitted again from a coarse image
    (``pipeline.refit_levels``: halved toward 6 mm voxels), against the refit
    before, from half resolution whatever the voxels (``refit_levels``
    replaced by 2 for that run, and no second refit one level coarser), and
    ``levels=2`` on every frame: the
    end-systolic volume tracked and true, the worst frame's mean node
    distance to the true cavity boundary (voxels), frames refitted / flagged.
    """
    from unittest import mock

    from modalmotion.imaging import pipeline

    rows = []
    for size in JUMP_SIZES[1:3] if quick else JUMP_SIZES:
        images, affine, mask0, truth = heart_phantom(frames=4, size=size, rng=0)
        reference = sphere_from_mask(mask0, affine)
        voxel = float(affine[0, 0])
        cases = [
            ("refit from half resolution (before)", TrackingSettings(), True),
            ("levels 2 on every frame", TrackingSettings(levels=2), False),
            ("defaults: refit from about 6 mm voxels", TrackingSettings(), False),
        ]
        for name, settings, before in cases:
            with contextlib.ExitStack() as stack:
                if before:
                    stack.enter_context(
                        mock.patch.object(pipeline, "refit_levels", return_value=2)
                    )
                    stack.enter_context(
                        mock.patch.object(
                            pipeline, "_coarser_refit", return_value=False
                        )
                    )
                out = _run(images, affine, reference, settings)
            d = np.array(_distances(out, 4)) / voxel
            rows.append(
                {
                    "case": f"{size}^3, {voxel:g} mm voxels, {name}",
                    "refit_levels": pipeline.refit_levels((size, size, size), affine),
                    "es_ml": float(out[1].fit.surface.volume() / 1e3),
                    "true_es_ml": float(truth.volumes_ml[1]),
                    "worst_mean_voxels": float(d.max()),
                    "refitted": sum(f.refitted for f in out),
                    "flagged": sum(f.quality.flagged for f in out),
                }
            )
    return rows


CT_CASES = (
    ("MR-like: the phantom's grey levels, noise 0.05", None, 0.05),
    ("CT: fat beyond the epicardium (-100 HU), noise 25 HU", -100.0, 25.0),
    ("CT: lung beyond the epicardium (-800 HU), noise 25 HU", -800.0, 25.0),
    ("CT: lung beyond the epicardium, noise 50 HU", -800.0, 50.0),
)
"""The cases of :func:`ct_rows`: the background's level (HU) and the noise."""


def ct_rows(*, quick: bool = False):
    """The heart phantom in CT-like grey levels, the edges' scale before and now.

    The noise-free phantom's blood, myocardium and background mapped to
    350 / 100 / ``background`` HU (piecewise linear), Gaussian noise added;
    the defaults with the hysteresis thresholds scaled by the largest
    gradient (``edges.boundary_fraction`` replaced by 1: before) and by the
    drawn boundary's contrast (now). Worst frame's mean / p95 node distance
    to the true cavity boundary (voxels), EF tracked and true, flagged.
    """
    from unittest import mock

    from modalmotion.imaging import pipeline

    size = 64 if quick else 96
    p = HeartPhantom()
    images, affine, mask0, truth = heart_phantom(
        frames=10, size=size, rng=0, params=p, noise=0.0
    )
    reference = sphere_from_mask(mask0, affine)
    rows = []
    for name, background, noise in CT_CASES:
        rng = np.random.default_rng(1)
        if background is None:
            grey = images.copy()
        else:
            grey = np.where(
                images >= 0.35,
                100 + (images - 0.35) / 0.65 * 250,
                background + (images - 0.08) / 0.27 * (100 - background),
            )
        grey += noise * rng.standard_normal(grey.shape)
        for way in ("largest gradient (before)", "drawn boundary's contrast"):
            before = way.endswith("(before)")
            with (
                mock.patch.object(pipeline, "boundary_fraction", return_value=1.0)
                if before
                else contextlib.nullcontext()
            ):
                out = _run(grey, affine, reference, TrackingSettings())
            rows.append(
                {
                    "case": f"{size}^3, {name}",
                    "scale": way,
                    **_against_truth(out, affine, truth, p),
                    "flagged": sum(f.quality.flagged for f in out),
                }
            )
    return rows


def ct_table(rows):
    lines = [
        "| grey levels (defaults, 10 frames) | hysteresis scale | worst frame: "
        "mean / p95 distance (voxels) | EF % tracked / true | flagged |",
        "|---|---|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {r['scale']} | {r['worst_mean_voxels']:.3f} / "
            f"{r['worst_p95_voxels']:.2f} | {r['ef_percent']:.1f} / "
            f"{r['true_ef_percent']:.1f} | {r['flagged']} |"
        )
    return "\n".join(lines)


def jump_table(rows):
    lines = [
        "| end-diastole to end-systole in one frame (4 frames a cycle) | "
        "end-systolic volume ml tracked / true | worst frame: mean distance "
        "(voxels) | refitted | flagged |",
        "|---|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {r['es_ml']:.1f} / {r['true_es_ml']:.1f} | "
            f"{r['worst_mean_voxels']:.2f} | {r['refitted']} | {r['flagged']} |"
        )
    return "\n".join(lines)


def thick_table(rows):
    lines = [
        "| thick-slice stack (defaults, 10 frames) | max_aspect | worst frame: mean "
        "/ p95 distance (mm) | EF % tracked / true | flagged | s / frame |",
        "|---|---|---:|---:|---:|---:|",
    ]
    for r in rows:
        aspect = "as given" if r["max_aspect"] is None else f"{r['max_aspect']:g}"
        lines.append(
            f"| {r['case']} | {aspect} | {r['worst_mean_mm']:.2f} / "
            f"{r['worst_p95_mm']:.2f} | {r['ef_percent']:.1f} / "
            f"{r['true_ef_percent']:.1f} | {r['flagged']} | "
            f"{r['seconds_per_frame']:.2f} |"
        )
    return "\n".join(lines)


def unseen_table(rows, *, label="defaults"):
    lines = [
        f"| unseen phantom variant ({label}, 10 frames) | worst frame: mean / p95 "
        "distance (voxels) | EF % tracked / true | refitted | flagged | targets "
        "| area turned % |",
        "|---|---:|---:|---:|---:|---|---:|",
    ]
    for r in rows:
        ok = _met(r)
        lines.append(
            f"| {r['case']} | {r['worst_mean_voxels']:.3f} / "
            f"{r['worst_p95_voxels']:.2f} | {r['ef_percent']:.1f} / "
            f"{r['true_ef_percent']:.1f} | {r['refitted']} | {r['flagged']} "
            f"| {'met' if ok else 'not met'} | {r['turned_percent']:.2f} |"
        )
    return "\n".join(lines)


def anatomy_table(rows):
    size, frames = (rows[0]["size"], rows[0]["frames"]) if rows else (64, 10)
    lines = [
        f"| realistic phantom ({size}^3, {frames} frames) | worst frame: mean / p95 distance (voxels) "
        "| EF % tracked / true | modes 95 / 99 % | twist deg tracked / true | flagged | s / frame |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        # edges cannot see twist: shown only where the wall has a texture
        twist = (
            f"{r['twist_deg']:.1f} / {r['true_twist_deg']:.1f}"
            if "speckle" in r["case"]
            else "n/a"
        )
        lines.append(
            f"| {r['case']} | {r['worst_mean_voxels']:.3f} / {r['worst_p95_voxels']:.2f} "
            f"| {r['ef_percent']:.1f} / {r['true_ef_percent']:.1f} "
            f"| {r['modes_95_99'][0]} / {r['modes_95_99'][1]} "
            f"| {twist} | {r['flagged']} "
            f"| {r['seconds_per_frame']:.2f} |"
        )
    return "\n".join(lines)


if __name__ == "__main__":
    print(anatomy_table(anatomy_rows()))
