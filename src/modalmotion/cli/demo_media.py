"""The animation half of ``make demo``: heart, MR head, and the report page.

The heart between diastole and systole, the MR head in real time, and
``demo-out/index.html``.
"""

from __future__ import annotations

import html
from pathlib import Path
from typing import Any

import numpy as np

from modalmotion.animate import ModalAnimation, impulse_response
from modalmotion.core import Lattice
from modalmotion.imaging.surface import plane_faces
from modalmotion.io.atomic import atomic_path, save_bytes
from modalmotion.io.gltf import save_glb
from modalmotion.io.meshes import save_mesh_series
from modalmotion.io.render import render_gif
from modalmotion.viewer.page import write_html
from modalmotion.viewer.scene import Scene, encode_scene, scene_from_nodes

__all__ = ["head_media", "heart_media", "write_report"]


def heart_media(
    out: Path, files: list[str], nodes: Any, faces: Any, times: Any, volumes: Any
) -> dict[str, Any]:
    """Animate the tracked heart (ED <-> ES eased, the cycle looped), export, view."""
    x = np.asarray(nodes)
    grid = (24, 48)
    lattice = Lattice.cylinder(*grid)
    anim = ModalAnimation.from_states(lattice, x, times)
    es = int(np.argmin(volumes))
    pair = ModalAnimation.from_states(lattice, x[[0, es]], [0.0, 1.0])
    # diastole -> systole -> diastole, eased, 24 frames, with 12 modes and all
    t = np.concatenate([np.linspace(0, 1, 12), np.linspace(1, 0, 12)])
    smooth = pair.frames(t, easing="eased", p=12)
    exact = pair.frames([0.0, 1.0], easing="eased")
    period = float(times[-1] + (times[1] - times[0]))
    cycle_t = np.linspace(0.0, period, 32, endpoint=False)
    cycle = anim.frames(cycle_t, easing="periodic")
    save_glb(out / "heart_cycle.glb", cycle, faces, cycle_t)
    save_mesh_series(out, "heart_ed_es", smooth[:12:3], faces, fmt="obj")
    render_gif(
        out / "heart_ed_es.gif",
        smooth,
        faces,
        fps=12,
        title="diastole <-> systole, 12 modes",
        view=(15, -60),
    )
    scene = scene_from_nodes(
        lattice, x, times, faces, n_modes=60, title="heart phantom: tracked cavity"
    )
    data = encode_scene(scene)
    save_bytes(out / "heart.mmscene", data)
    write_html(out / "heart.html", data, scene.title)
    files += [
        "heart_cycle.glb",
        *[f"heart_ed_es_{k:04d}.obj" for k in range(4)],
        "heart_ed_es.gif",
        "heart.mmscene",
        "heart.html",
    ]
    return {
        "end_systole_frame": es,
        "ed_es_error_with_all_modes_mm": float(
            max(np.abs(exact[0] - x[0]).max(), np.abs(exact[1] - x[es]).max())
        ),
    }


def head_media(out: Path, files: list[str], *, quick: bool) -> dict[str, Any]:
    """The MR head: a lattice patch on the face, pushed at the nose, ringing down."""
    from modalmotion.imaging.head import face_patch
    from modalmotion.io.data import load_mr_head

    volume, affine = load_mr_head()
    grid = (96, 96) if quick else (256, 256)
    patch = face_patch(volume, affine, grid=grid)
    lattice = Lattice.plane(*grid)
    p = 400  # the viewer's level of detail goes from 1 to 400 modes
    modes = lattice.lowest_modes(p)
    nose = int(np.argmax(patch.nodes[:, 1]))  # the most anterior skin point
    times = np.linspace(0.0, 4.0, 48)
    q = impulse_response(
        modes, nose, [0.0, -1.0, 0.0], times, damping_ratio=0.08, frequency_scale=40.0
    )
    # scale the push so that the nose moves by 8 mm at most (a unit impulse first)
    nose_path = np.stack([modes.reconstruct(qt)[nose] for qt in q])
    q *= 8.0 / max(float(np.abs(nose_path).max()), 1e-12)
    scene = Scene.from_modes(
        modes,
        patch.nodes,
        patch.faces(),
        times,
        q,
        title=f"MR head: {grid[0]}x{grid[1]} face lattice, {p} modes",
        damping_ratio=0.08,
        eye=(0.35, 1.0, 0.15),  # from the front (RAS+: the face looks along +y)
    )
    data = encode_scene(scene)
    save_bytes(out / "head.mmscene", data)
    write_html(out / "head.html", data, scene.title)
    # exports of a few frames of the ring-down (the full-resolution mesh)
    keys = q[:: len(times) // 8]
    frames = np.stack([patch.nodes + modes.reconstruct(k) for k in keys])
    save_glb(out / "head_push.glb", frames, patch.faces(), times[:: len(times) // 8])
    coarse = np.arange(0, grid[0], 4)  # every 4th node for the software rendering
    sub = (coarse[:, None] * grid[1] + coarse[None, :]).ravel()

    render_gif(
        out / "head_push.gif",
        frames[:, sub],
        plane_faces(len(coarse), len(coarse)),
        fps=6,
        title="MR head: a push at the nose",
        view=(10, 90),  # from the front (RAS+: the face looks along +y)
    )
    files += ["head.mmscene", "head.html", "head_push.glb", "head_push.gif"]
    return {
        "grid": list(grid),
        "nodes": lattice.n_nodes,
        "modes": p,
        "push_node": nose,
        "push_peak_mm": 8.0,
    }


_HEART_ROWS = (
    ("frames", "frames over one cycle", "{:d}"),
    ("voxel_mm", "voxel size", "{:.2f} mm"),
    ("ejection_fraction_percent", "ejection fraction, tracked", "{:.1f} %"),
    ("true_ejection_fraction_percent", "ejection fraction, truth", "{:.1f} %"),
    ("end_systole_frame", "end-systolic frame", "{:d}"),
    (
        "tracked_motion_modes_for_95_99",
        "modes for 95 / 99 % of the tracked motion",
        None,
    ),
    ("true_motion_modes_for_95_99", "modes for 95 / 99 % of the true motion", None),
    (
        "ed_es_error_with_all_modes_mm",
        "ED-ES animation error with every mode",
        "{:.1e} mm",
    ),
)


def _heart_rows(heart: dict[str, Any]) -> list[tuple[str, str]]:
    """The heart's figures in words, with units and sensible digits."""
    rows = []
    for key, label, fmt in _HEART_ROWS:
        if key not in heart:
            continue
        value = heart[key]
        if fmt is None:
            text = " / ".join(str(v) for v in value)
        else:
            text = fmt.format(value)
        rows.append((label, text))
    return rows


def _cohort_html(cohort: dict[str, Any] | None) -> str:
    """The cohort section of the report: the table and the atlas figure."""
    if not cohort:
        return ""
    rows = "".join(
        "<tr>"
        + "".join(
            f"<td>{html.escape(v)}</td>"
            for v in (
                s["id"],
                s["status"],
                f"{s['ejection_fraction_percent']:.1f} % "
                f"({s['true_ejection_fraction_percent']:.1f} %)",
                f"{s['edv_ml']:.0f} mL ({s['true_edv_ml']:.0f} mL)",
                f"{s['voxel_mm']} mm, {s['frames']} frames",
                f"{s['seconds']:.1f} s",
            )
        )
        + "</tr>"
        for s in cohort["subjects"]
    )
    lo, hi = cohort["mode1_2sd_ef_percent"]
    outliers = ", ".join(cohort["outliers"]) or "none"
    return f"""<h2>Phantom cohort on a Dask cluster</h2>
<p>{len(cohort["subjects"])} phantom subjects of different sizes, ejection
fractions, voxel sizes and frame counts (<code>modalmotion phantom cohort</code>),
tracked by <code>modalmotion batch</code> on a local Dask cluster of 2 workers
({cohort["seconds"]:.0f} s with the cluster's start), then compared in the lowest
30 modes of their common lattice (<code>modalmotion cohort</code>).</p>
<table><tr><th>subject</th><th>status</th><th>EF tracked (truth)</th>
<th>EDV tracked (truth)</th><th>images</th><th>time</th></tr>{rows}</table>
<table><tr><td>subjects' mean EF</td>
<td>{cohort["subjects_mean_ef_percent"]:.1f} %</td></tr>
<tr><td>EF of the cohort's mean motion</td>
<td>{cohort["mean_motion_ef_percent"]:.1f} %</td></tr>
<tr><td>first mode of variation: share of the variance, EF at -2 / +2 SD</td>
<td>{100 * cohort["mode1_explained"]:.0f} %, {lo:.0f} % / {hi:.0f} %</td></tr>
<tr><td>correlation of its scores with the true EF</td>
<td>{cohort["mode1_correlation_with_true_ef"]:+.2f}</td></tr>
<tr><td>outliers (Mahalanobis, chi-square 1 %)</td><td>{outliers}</td></tr></table>
<figure><img src="cohort_batch/cohort/cohort.png" alt="cohort atlas"
 style="max-width:960px"><figcaption>EF distribution, the subjects' scores on the
first two modes of variation (colour: EF), the variance per mode, and the volume
curves of the mean motion and of the first mode at -2 / +2 SD. The mean motion
and the first mode at +-2 SD as animations:
<a href="cohort_batch/cohort/mean_motion.glb">mean_motion.glb</a>,
<a href="cohort_batch/cohort/mode1_minus_2sd.glb">-2 SD</a>,
<a href="cohort_batch/cohort/mode1_plus_2sd.glb">+2 SD</a>, and in the
<a href="cohort_batch/cohort/mean_motion.html">viewer</a>.</figcaption></figure>
"""


# what each of the demo's figures shows and what to look for (the report's captions)
_CAPTIONS = {
    "modes_plane.png": "The lowest 12 modes of a free 24x24 plane patch: each a "
    "product of one cosine per axis, the smooth bends first.",
    "modes_cylinder.png": "The lowest 12 modes of a 24x48 cylinder (open along "
    "axis 0, closed around axis 1): cosines along, Fourier pairs around.",
    "modes_torus.png": "The lowest 12 modes of a 32x32 torus (both axes closed): "
    "Fourier terms on both axes, frequencies in degenerate pairs and fours.",
    "dispersion_open-chain.png": "An open chain of 6 nodes: its 6 frequencies on "
    "the curve omega(k) = 2 sin(k / 2), at k = pi n / 6.",
    "dispersion_closed-chain.png": "A closed chain of 6 nodes: the same curve at "
    "k = 2 pi n / 6, the inner frequencies twice (waves running both ways).",
    "dispersion_cylinder_anisotropic.png": "A 12x24 cylinder with stiffness 1 "
    "along and 2.5 around: one curve per axis, the stiffer axis higher.",
    "phonons_simple_cubic.png": "Phonon branches of a simple cubic crystal (first "
    "and second neighbours) along G-X-M-G-R, from its 3x3 dynamical matrix: "
    "degenerate transverse branches along G-X, split along X-M.",
    "truncation_error.png": "A smooth random field on a 512x512 plane, cylinder "
    "and torus kept to its lowest p modes: the relative error falls fast, which "
    "is why a few modes describe a smooth motion.",
    "dynamics_amplitudes.png": "A 32x32 membrane tapped at its centre for 2 s: "
    "the dominant modal amplitudes, each ringing at its own frequency and "
    "decaying with its Rayleigh damping.",
    "dynamics_energy.png": "The membrane's energy: fed during the tap, then "
    "decaying with the damping (no numerical loss: the step is exact).",
    "heart_error_vs_modes.png": "Heart phantom: the motion's relative RMS error "
    "against the number of modes kept, for the true material motion and the "
    "tracked nodes; both fall below 5 % within a handful of modes.",
    "heart_ed_es.gif": "The tracked endocardium between diastole and systole.",
    "head_push.gif": "The MR head's face lattice pushed at the nose, shaded.",
}


def _figures_html(images: list[str]) -> str:
    """The remaining figures, each with its caption (the file name when unknown)."""
    return "".join(
        f'<figure><img src="{html.escape(f)}" alt="{html.escape(f)}">'
        f"<figcaption>{html.escape(_CAPTIONS.get(Path(f).name, f))}</figcaption>"
        "</figure>"
        for f in images
    )


def _echo_html(echo: dict[str, Any] | None) -> str:
    """The real echo clip's section."""
    if not echo:
        return ""
    rows = "".join(
        f"<tr><td>{r['frame']} ({html.escape(str(r['phase']))})</td>"
        f"<td>{r['dice']:.2f}</td><td>{r['area_error_percent']:+.1f} %</td>"
        f"<td>{r['mean_distance_mm']:.1f} mm</td>"
        f"<td>{r['hausdorff_mm']:.1f} mm</td></tr>"
        for r in echo["against_manual"]
    )
    beats = ", ".join(
        f"beat {b['beat']}: {b['fac_percent']:.0f} % (manual "
        f"{b['reference_fac_percent']:.0f} %)"
        for b in echo["fac_against_manual"]
    )
    fac = ", ".join(f"{v:.0f} %" for v in echo["per_beat_fac_percent"])
    flagged = ", ".join(str(t) for t in echo["flagged_frames"]) or "none"
    return f"""<h2>Real echo clip</h2>
<p>The apical 4-chamber clip of pydicom-data, read straight from its DICOM
({echo["frames_tracked"]} frames after dropping the repeated frames
{", ".join(str(t) for t in echo["dropped_repeated_frames"])};
{echo["pixel_size_mm"]:.3f} mm pixels from the ultrasound region), its left
ventricle tracked from the shipped frame-0 contour with the echo preset, and
compared with manual contours at the ED and ES frames of three beats.</p>
<table><tr><th>manual contour at frame</th><th>Dice</th><th>area error</th>
<th>mean distance</th><th>largest distance</th></tr>{rows}</table>
<p>The same figures from the shell: <code>modalmotion score DIR --reference
echo_manual_contours.json</code>.</p>
<table><tr><td>fractional area change per traced beat</td><td>{beats or "-"}</td></tr>
<tr><td>fractional area change per detected beat</td><td>{fac}</td></tr>
<tr><td>heart rate (from the area curve)</td><td>{echo["heart_rate_bpm"]} bpm</td></tr>
<tr><td>frames flagged by the confidence checks</td><td>{flagged}</td></tr>
<tr><td>time per frame</td><td>{1e3 * echo["seconds_per_frame"]:.0f} ms</td></tr>
</table>
<figure><img src="echo_contours.png" alt="tracked and manual contours"
 style="max-width:960px">
<figcaption>Tracked (red) and manual (blue) LV contours at the start and at the
ED / ES frames of the first three beats. Look at the apex: the tracked contour
stays below the manual one at ED.</figcaption></figure>
<figure><img src="echo_area.png" alt="LV area against time" style="max-width:760px">
<figcaption>Tracked LV area against time with the detected ED (red) and ES
(blue) frames, frames flagged by the confidence checks (orange) and the
manual areas (circles).</figcaption></figure>
"""


def _whole_head_html(whole: dict[str, Any] | None) -> str:
    """The whole MR head's section."""
    if not whole:
        return ""
    return f"""<h2>The whole MR head, any mesh</h2>
<p>The pydeface head through <code>modalmotion head</code>: the skin of the whole
head at the volume's native resolution ({whole["vertices"]:,} vertices,
{whole["faces"]:,} triangles), embedded in a {"x".join(map(str, whole["lattice"]))}
volume lattice and pushed at the nose; the lowest {whole["modes"]} analytic modes,
evaluated at every vertex, set up in {1e3 * whole["setup_seconds"]:.0f} ms and
reconstructed in {1e3 * whole["reconstruct_seconds_per_frame"]:.0f} ms a frame.
(<a href="head_whole/head_nose.mp4">MP4</a>)</p>
<figure><img src="head_whole/head_nose.gif" alt="the whole head pushed at the nose"
 style="max-width:384px"><figcaption>Shaded software rendering, three-quarter
view.</figcaption></figure>
"""


def write_report(out: Path, summary: dict[str, Any]) -> Path:
    """``index.html``: the numbers, the plots and the two viewers."""
    heart = summary.get("heart", {})
    images = [f for f in summary.get("files", []) if f.endswith((".png", ".gif"))]
    rows = "".join(
        f"<tr><td>{html.escape(label)}</td><td>{html.escape(value)}</td></tr>"
        for label, value in _heart_rows(heart)
    )
    echo_html = _echo_html(summary.get("echo"))
    cohort_html = _cohort_html(summary.get("cohort"))
    whole_html = _whole_head_html(summary.get("head_whole"))
    images = [i for i in images if not i.startswith(("echo_", "cohort_", "head_whole"))]
    figures = _figures_html(images)
    viewers = "".join(
        f'<h2>{title}</h2><iframe src="{name}" width="960" height="520"></iframe>'
        for name, title in (
            ("heart.html", "Heart"),
            ("head.html", "MR head: the face lattice"),
            ("head_whole/head.html", "MR head, whole: embedded modes in the shader"),
        )
        if name in summary.get("files", [])
    )
    text = f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>modalmotion demo</title>
<style>body{{font:14px system-ui,sans-serif;margin:20px;max-width:1000px}}
figure{{display:inline-block;margin:6px}} img{{max-width:460px}}
td{{padding:2px 8px;border-bottom:1px solid #ddd}}
iframe{{border:1px solid #ccc}}</style>
</head><body><h1>modalmotion demo</h1>
<p>Modal analysis of non-rigid motion: the heart phantom tracked with a lattice
surface and described by its lowest modes, animated between diastole and
systole; the MR head animated in real time by modal superposition on the GPU.
Files: <a href="summary.json">summary.json</a>.</p>
<h2>Heart phantom</h2><table>{rows}</table>
{echo_html}
{cohort_html}
{whole_html}
{viewers}
<h2>Figures</h2>{figures}
</body></html>
"""
    path = out / "index.html"
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return path
