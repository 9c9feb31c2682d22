"""The real echo clip: tracking against manual contours, side by side with SimpleITK demons.

pydicom-data's ``color3d_jpeg_baseline.dcm`` (apical 4-chamber, about four
beats) is read straight from its DICOM. Every method starts from the same
manual frame-0 contour (``modalmotion/data/echo_manual_contours.json``) and is
compared, at the ED and ES frames of the first three beats, with the manual
contours traced there: Dice, area error, fractional area change (FAC) per
beat, and the spread of the ED areas over the beats (drift). Seconds per
frame are medians over the frames, all methods in the same run.

Methods: modalmotion with its defaults (edges), with the patch term
(``appearance=1``), with the ``echo`` preset
(:meth:`~modalmotion.imaging.pipeline.TrackingSettings.preset`) and with it
with its size held by its springs (``free_scale=False``, as before that
option), and
SimpleITK's fast symmetric-forces demons registering each frame to the one
before and carrying the contour's points along (the usual baseline).
"""

from __future__ import annotations

import statistics
import time
from typing import Any

import numpy as np

from modalmotion.imaging.contour import contour_from_polygon, polygon_mask
from modalmotion.imaging.cycles import dice
from modalmotion.imaging.pipeline import TrackingSettings, track
from modalmotion.io.data import echo_clip_path, echo_manual_contours
from modalmotion.io.images import open_sequence

BEATS = ((22, 30), (46, 56), (74, 82))


def manual_contours():
    return echo_manual_contours()["contours"]


def _area(points):
    p = np.asarray(points)[:, :2]
    return 0.5 * abs(
        np.dot(p[:, 0], np.roll(p[:, 1], -1)) - np.dot(p[:, 1], np.roll(p[:, 0], -1))
    )


def _mask(seq, points):
    """A 2D clip's pixels inside a polygon (mm), ``(X, Y)``."""
    return polygon_mask(points, seq.shape, seq.affine)[:, :, 0]


def _ours(seq, frames, settings, valve_plane):
    start = contour_from_polygon(
        manual_contours()[0]["points_mm"], seq.affine, valve_plane=valve_plane
    )
    nodes, seconds = [], []
    images = (seq.frame(t) for t in range(frames))
    t0 = time.perf_counter()
    for done in track(images, seq.affine, start, settings, valid=seq.valid):
        nodes.append(done.fit.surface.nodes[:, :2].copy())
        t1 = time.perf_counter()
        seconds.append(t1 - t0)
        t0 = t1
    return np.array(nodes), statistics.median(seconds[1:])


def _demons(seq, frames, start_points=None):
    import SimpleITK as sitk

    if start_points is None:
        start_points = manual_contours()[0]["points_mm"]
    start = contour_from_polygon(start_points, seq.affine)
    px = float(seq.spacing[0])

    def image(t):
        a = np.ascontiguousarray(seq.frame(t)[:, :, 0].T, dtype=np.float32)
        im = sitk.GetImageFromArray(a)  # (rows, cols): ITK x = column, as our x
        im.SetSpacing((px, px))
        return sitk.SmoothingRecursiveGaussian(im, 1.0)

    points = start.nodes[:, :2].copy()
    nodes, seconds = [points.copy()], []
    previous = image(0)
    for t in range(1, frames):
        t0 = time.perf_counter()
        current = image(t)
        demons = sitk.FastSymmetricForcesDemonsRegistrationFilter()
        demons.SetNumberOfIterations(50)
        demons.SetStandardDeviations(2.0)
        field = demons.Execute(previous, current)  # maps frame t-1 into frame t
        moved = sitk.DisplacementFieldTransform(
            sitk.Cast(field, sitk.sitkVectorFloat64)
        )
        points = np.array([moved.TransformPoint(tuple(map(float, p))) for p in points])
        seconds.append(time.perf_counter() - t0)
        nodes.append(points.copy())
        previous = current
    return np.array(nodes), statistics.median(seconds)


def _score(seq, name, nodes, seconds):
    contours = {c["frame"]: c for c in manual_contours()}
    masks = {}

    frames = [t for t in contours if 0 < t < len(nodes)]
    per_frame = []
    for t in frames:
        truth = masks.setdefault(t, _mask(seq, contours[t]["points_mm"]))
        ours = _mask(seq, nodes[t].tolist())
        per_frame.append(
            {
                "frame": t,
                "phase": contours[t]["phase"],
                "dice": dice(truth, ours),
                "area_error_percent": 100
                * (_area(nodes[t]) / _area(contours[t]["points_mm"]) - 1),
            }
        )
    fac = []
    for ed, es in BEATS:
        if es < len(nodes):
            manual = 100 * (
                1 - _area(contours[es]["points_mm"]) / _area(contours[ed]["points_mm"])
            )
            fac.append((manual, 100 * (1 - _area(nodes[es]) / _area(nodes[ed]))))
    eds = [_area(nodes[ed]) for ed, _ in BEATS if ed < len(nodes)]
    first, last = BEATS[0][0], BEATS[-1][0]
    drift = (
        float(np.linalg.norm(nodes[last] - nodes[first], axis=1).mean())
        if last < len(nodes)
        else float("nan")
    )
    return {
        "ed_drift_mm": drift,
        "method": name,
        "frames": per_frame,
        "min_dice": min(r["dice"] for r in per_frame),
        "max_abs_area_error_percent": max(
            abs(r["area_error_percent"]) for r in per_frame
        ),
        "fac_manual_tracked": fac,
        "ed_area_spread_percent": 100 * (max(eds) - min(eds)) / np.mean(eds)
        if len(eds) > 1
        else 0.0,
        "seconds_per_frame": seconds,
    }


def manual_ed_distance_mm():
    """Mean symmetric distance (mm) between the manual ED contours of beats 1 and 3.

    What the ventricle itself changes between the two beats (and our tracing
    differs): the scale against which a tracked ED-to-ED node distance is drift.
    """
    from scipy.spatial import cKDTree

    contours = {
        c["frame"]: np.asarray(c["points_mm"])[:, :2] for c in manual_contours()
    }

    def dense(p):
        closed = np.vstack((p, p[:1]))
        f = np.linspace(0, 1, 20, endpoint=False)[None, :, None]
        return (closed[:-1, None] + (closed[1:, None] - closed[:-1, None]) * f).reshape(
            -1, 2
        )

    a, b = dense(contours[BEATS[0][0]]), dense(contours[BEATS[-1][0]])
    return float(0.5 * (cKDTree(b).query(a)[0].mean() + cKDTree(a).query(b)[0].mean()))


def rows(*, quick: bool = False):
    seq = open_sequence(echo_clip_path())
    frames = 32 if quick else BEATS[-1][1] + 1
    out = []
    cases = [
        ("modalmotion, defaults (edges)", TrackingSettings(), False),
        ("modalmotion, edges + patch term", TrackingSettings(appearance=1.0), False),
        (
            "modalmotion, echo preset, size held (free_scale off)",
            TrackingSettings.preset("echo", free_scale=False),
            True,
        ),
        ("modalmotion, echo preset", TrackingSettings.preset("echo"), True),
    ]
    for name, settings, valve in cases:
        nodes, seconds = _ours(seq, frames, settings, valve)
        out.append(_score(seq, name, nodes, seconds))
    nodes, seconds = _demons(seq, frames)
    out.append(_score(seq, "SimpleITK demons, frame to frame", nodes, seconds))
    return out


START_CASES = (
    (
        "echo preset, every edge (polarity any), size held",
        {"polarity": "any", "free_scale": False},
    ),
    (
        "echo preset, size held by the springs (free_scale off)",
        {"free_scale": False},
    ),
    ("echo preset (size free: free_scale)", {}),
    (
        "echo preset + patches 3 mm into the wall (tried, left out)",
        {"patch_offset": 3.0},
    ),
)


def start_rows(*, quick: bool = False):
    """Every annotated frame as the start, scored at the annotated frames after it.

    The real-clip table starts from the frame-0 contour only; a user starts
    from whichever frame they traced. Each of the manual contours of frames
    0, 22, 30, 46 and 56 (two starts with ``quick``) is the start of a track
    to frame 82, compared at every annotated frame after it (20 pairs):
    Dice and area error, for each settings case of :data:`START_CASES`.
    """
    seq = open_sequence(echo_clip_path())
    contours = {c["frame"]: c["points_mm"] for c in manual_contours()}
    starts = (0, 22) if quick else (0, 22, 30, 46, 56)
    last = BEATS[-1][1]
    frames = [seq.frame(t) for t in range(last + 1)]

    truth = {t: _mask(seq, p) for t, p in contours.items()}
    out = []
    for name, changes in START_CASES:
        settings = TrackingSettings.preset("echo", **changes)
        pairs = []
        for first in starts:
            start = contour_from_polygon(contours[first], seq.affine, valve_plane=True)
            tracked = list(
                track(frames[first:], seq.affine, start, settings, valid=seq.valid)
            )
            for t in sorted(contours):
                if first < t <= last:
                    x = tracked[t - first].fit.surface.nodes[:, :2]
                    pairs.append(
                        {
                            "start": first,
                            "frame": t,
                            "dice": dice(_mask(seq, x.tolist()), truth[t]),
                            "area_error_percent": 100
                            * (_area(x) / _area(contours[t]) - 1),
                        }
                    )
        d = np.array([p["dice"] for p in pairs])
        e = np.abs([p["area_error_percent"] for p in pairs])
        out.append(
            {
                "method": name,
                "pairs": pairs,
                "mean_dice": float(d.mean()),
                "median_dice": float(np.median(d)),
                "min_dice": float(d.min()),
                "from_frame_0_min_dice": float(
                    min(p["dice"] for p in pairs if p["start"] == 0)
                ),
                "mean_abs_area_error_percent": float(e.mean()),
                "max_abs_area_error_percent": float(e.max()),
            }
        )
    return out


def start_table(results):
    lines = [
        "| settings (every annotated frame as the start) | pairs | mean / median "
        "/ min Dice | min Dice from frame 0 | mean / max area error % |",
        "|---|---:|---:|---:|---:|",
    ]
    for r in results:
        lines.append(
            f"| {r['method']} | {len(r['pairs'])} | {r['mean_dice']:.3f} / "
            f"{r['median_dice']:.3f} / {r['min_dice']:.3f} "
            f"| {r['from_frame_0_min_dice']:.3f} "
            f"| {r['mean_abs_area_error_percent']:.1f} / "
            f"{r['max_abs_area_error_percent']:.0f} |"
        )
    return "\n".join(lines)


def both_ways_rows(*, quick: bool = False):
    """Each annotated ED / ES frame as the start, tracked ahead and back from it.

    What ``track --start-frame K --both-ways`` does: the clip from each
    manual contour of frames 22, 30, 46, 56, 74 and 82 (two with ``quick``)
    tracked ahead to frame 82 and back to frame 0 with the echo preset, and
    scored at every other annotated frame (Dice, area error; ``back``: the
    frame lies before the start).
    """
    seq = open_sequence(echo_clip_path())
    contours = {c["frame"]: c["points_mm"] for c in manual_contours()}
    last = BEATS[-1][1]
    starts = (22, 30) if quick else (22, 30, 46, 56, 74, 82)
    settings = TrackingSettings.preset("echo")
    truth = {t: _mask(seq, p) for t, p in contours.items()}  # once for all starts
    rows = []
    for k in starts:
        start = contour_from_polygon(contours[k], seq.affine, valve_plane=True)

        def nodes(order, start=start):
            frames = (seq.frame(t) for t in order)
            done = track(frames, seq.affine, start, settings, valid=seq.valid)
            return [f.fit.surface.nodes[:, :2] for f in done]

        at = dict(zip(range(k, last + 1), nodes(range(k, last + 1)), strict=True))
        at |= dict(zip(range(k, -1, -1), nodes(range(k, -1, -1)), strict=True))
        for t in sorted(contours):
            if t != k and t <= last:
                rows.append(
                    {
                        "start": k,
                        "frame": t,
                        "back": t < k,
                        "dice": dice(_mask(seq, at[t].tolist()), truth[t]),
                        "area_error_percent": 100
                        * (_area(at[t]) / _area(contours[t]) - 1),
                    }
                )
    return rows


def both_ways_table(rows):
    frames = sorted({r["frame"] for r in rows} | {r["start"] for r in rows})
    phase = {c["frame"]: c["phase"].split(" (")[0] for c in manual_contours()}
    lines = [
        "| start | " + " | ".join(f"{t} ({phase.get(t, '')})" for t in frames) + " |",
        "|---|" + "---|" * len(frames),
    ]
    for k in sorted({r["start"] for r in rows}):
        cells = {
            r["frame"]: f"{'<' if r['back'] else '>'} {r['dice']:.2f} / "
            f"{r['area_error_percent']:+.0f} %"
            for r in rows
            if r["start"] == k
        }
        lines.append(
            f"| {k} ({phase[k]}) | "
            + " | ".join(cells.get(t, "") for t in frames)
            + " |"
        )
    return "\n".join(lines)


def tracing_offset_rows(*, quick: bool = False):
    """Where the manual contours lie against the blood / wall statistics.

    The region statistics the echo preset learns on frame 0 (blood and wall
    grey levels, from the frame-0 manual contour) sampled along the manual
    contours' outward normals at every annotated ED / ES frame: the fraction
    of the contour's wall nodes whose smoothed intensity looks like blood
    (log-ratio above 0), 3 to 1 mm inside and 1 to 3 mm outside.
    """
    from modalmotion.imaging._sampling import sample_profiles
    from modalmotion.imaging.pipeline import _wall_region
    from modalmotion.imaging.region import _smooth

    seq = open_sequence(echo_clip_path())
    contours = {c["frame"]: c for c in manual_contours()}
    first = contour_from_polygon(contours[0]["points_mm"], seq.affine, valve_plane=True)
    model = _wall_region(first, seq.frame(0), seq.affine, seq.valid, 5.0)
    frames = (22, 30) if quick else sorted(t for t in contours if t > 0)
    mm = (-3, -2, -1, 1, 2, 3)
    rows = []
    for t in frames:
        c = contour_from_polygon(contours[t]["points_mm"], seq.affine, valve_plane=True)
        image = _smooth(seq.frame(t), seq.affine, model.sigma)
        wall = np.asarray(c.support) > 0
        profiles = sample_profiles(
            image, seq.affine, c.nodes[wall], c.normals()[wall], mm
        )
        blood = model.log_ratio(profiles) > 0  # (nodes, offsets)
        rows.append(
            {
                "frame": t,
                "phase": contours[t]["phase"],
                "blood": [float(v) for v in model.inside],
                "wall": [float(v) for v in model.outside],
                "blood_like": {d: float(blood[:, j].mean()) for j, d in enumerate(mm)},
            }
        )
    return rows


def tracing_offset_table(rows):
    mm = (-3, -2, -1, 1, 2, 3)
    lines = [
        "| manual contour | "
        + " | ".join(f"{abs(d)} mm {'in' if d < 0 else 'out'}" for d in mm)
        + " |",
        "|---|" + "---:|" * len(mm),
    ]
    for r in rows:
        lines.append(
            f"| {r['frame']} ({r['phase']}) | "
            + " | ".join(f"{100 * r['blood_like'][d]:.0f} %" for d in mm)
            + " |"
        )
    return "\n".join(lines)


APICAL_FRACTION = 1 / 3
"""The apical segment of an apical view: the third of the long axis at the apex (ASE)."""


def _long_axis(points):
    """The valve's midpoint, the apex (the point farthest from it) and their distance.

    ``points`` (M, 2) run from one mitral hinge round the apex to the other,
    as the manual contours do: the first and last are the hinges.
    """
    p = np.asarray(points, dtype=np.float64)[:, :2]
    mid = 0.5 * (p[0] + p[-1])
    apex = p[np.argmax(np.linalg.norm(p - mid, axis=1))]
    return mid, apex, float(np.linalg.norm(apex - mid))


def _fac(masks, keep, ed, es):
    """The FAC (%) of ``masks[ed]`` to ``masks[es]``, counting the pixels ``keep``."""
    return float(100 * (1 - (masks[es] & keep).sum() / (masks[ed] & keep).sum()))


def apical_rows(*, quick: bool = False, fraction: float = APICAL_FRACTION):
    """Where the echo preset's FAC falls short: the apical third against the rest.

    The echo preset tracked from the frame-0 contour (as in :func:`rows`).
    For each of the first three beats (one with ``quick``) the ED manual
    contour's long axis, from the valve's midpoint to the apex, splits the
    image at ``1 - fraction`` of its length: the apical segment beyond, the
    basal and mid segments before (ASE). Two figures on each side:

    - How much the image changes where the manual contours say the boundary
      passed: over the pixels inside the ED contour and outside the ES one,
      the mean of each pixel's grey-level range (max - min) over the
      systole's frames (smoothed 1 mm), beside the same for the blood deep
      in the cavity (5 mm or more inside the ES contour), which no boundary
      crosses.
    - The FAC of the manual and the tracked contours, from their pixel
      areas, over the whole cavity and over the part before the apical
      segment alone.
    """
    import scipy.ndimage as ndi

    seq = open_sequence(echo_clip_path())
    contours = {c["frame"]: c["points_mm"] for c in manual_contours()}
    beats = BEATS[:1] if quick else BEATS
    nodes, _ = _ours(seq, beats[-1][1] + 1, TrackingSettings.preset("echo"), True)
    a = seq.affine
    i, j = np.meshgrid(np.arange(seq.shape[0]), np.arange(seq.shape[1]), indexing="ij")
    x = a[0, 0] * i + a[0, 1] * j + a[0, 3]
    y = a[1, 0] * i + a[1, 1] * j + a[1, 3]
    pixel = float(np.asarray(seq.spacing)[0])
    out = []
    for ed, es in beats:
        mid, apex, length = _long_axis(contours[ed])
        u = (apex - mid) / length
        apical = ((x - mid[0]) * u[0] + (y - mid[1]) * u[1]) / length > 1 - fraction
        frames = np.stack(
            [
                ndi.gaussian_filter(seq.frame(t)[:, :, 0], 1.0 / pixel)
                for t in range(ed, es + 1)
            ],
            axis=-1,
        )
        change = np.ptp(frames, axis=-1)
        manual = {t: _mask(seq, contours[t]) for t in (ed, es)}
        tracked = {t: _mask(seq, nodes[t].tolist()) for t in (ed, es)}
        swept = manual[ed] & ~manual[es]
        deep = ndi.binary_erosion(manual[es], iterations=max(1, round(5.0 / pixel)))

        whole = np.ones_like(apical)
        out.append(
            {
                "beat": (ed, es),
                "long_axis_mm": length,
                "swept_change_apical": float(change[swept & apical].mean()),
                "swept_change_rest": float(change[swept & ~apical].mean()),
                "blood_change": float(change[deep].mean()),
                "fac_whole": (
                    _fac(manual, whole, ed, es),
                    _fac(tracked, whole, ed, es),
                ),
                "fac_without_apical": (
                    _fac(manual, ~apical, ed, es),
                    _fac(tracked, ~apical, ed, es),
                ),
            }
        )
    return out


def apical_table(rows):
    lines = [
        "| beat (ED -> ES) | grey-level change over systole where our contours "
        "sweep: apical third / basal two-thirds / deep blood | FAC % manual:tracked, "
        "whole cavity | the same without the apical third |",
        "|---|---:|---:|---:|",
    ]
    for r in rows:
        (m, t), (m2, t2) = r["fac_whole"], r["fac_without_apical"]
        lines.append(
            f"| {r['beat'][0]} -> {r['beat'][1]} | {r['swept_change_apical']:.0f} / "
            f"{r['swept_change_rest']:.0f} / {r['blood_change']:.0f} | {m:.1f}:{t:.1f} "
            f"| {m2:.1f}:{t2:.1f} |"
        )
    return "\n".join(lines)


TERM_NAMES = ("edges", "block matching", "anchor", "region")


def _normal_pull(force, x, normals):
    """Each node's pull along its outward normal (mm x weight): ``n . (b - A x)``."""
    a, b = force
    return np.einsum("ni,ni->n", b - np.einsum("nij,nj->ni", a, x), normals)


def term_pull_rows(*, quick: bool = False):
    """What each term of the echo preset says at the tracked and the manual contours.

    The clip tracked from its frame-0 contour; at each annotated frame the
    terms of that frame's last fit (edges, block matching, the anchor, the
    region term, weighted) are evaluated at the tracked nodes and at the
    manual contour resampled to as many nodes: the mean pull along the
    outward normals (mm), positive outward, over the wall's nodes. At the
    tracked contour the pulls balance against the model's stiffness; at the
    manual one the edges and the region term are image evidence (block
    matching and the anchor pull toward where they moved the previous nodes).
    Frames up to 30 with ``quick``. The fit's private Gauss-Newton loop is
    wrapped to keep each fit's terms (as ``bench_tracking.jump_rows`` mocks
    a private step).
    """
    from unittest import mock

    import modalmotion.imaging.fit as fit

    seq = open_sequence(echo_clip_path())
    contours = {c["frame"]: c for c in manual_contours()}
    fits = []
    plain = fit._iterate

    def kept(positions, step, c, edges, reference, polarity, metric, *rest):
        # (alpha, iters, tolerance, extra, beside), as fit_surface passes them
        out = plain(positions, step, c, edges, reference, polarity, metric, *rest)
        fits.append(
            (positions(out[0]), edges, list(rest[3]), reference, polarity, metric)
        )
        return out

    last = 30 if quick else BEATS[-1][1]
    with mock.patch.object(fit, "_iterate", kept):
        nodes, _ = _ours(seq, last + 1, TrackingSettings.preset("echo"), True)
    rows = []
    for t in sorted(k for k in contours if 0 < k <= last):
        x, edges, extra, reference, polarity, metric = min(
            fits, key=lambda f: float(np.abs(f[0][:, :2] - nodes[t]).max())
        )
        manual = contour_from_polygon(
            contours[t]["points_mm"], seq.affine, n_nodes=len(x), valve_plane=True
        )
        row = {"frame": t, "phase": contours[t]["phase"]}
        for where, shape in (("tracked", reference.with_nodes(x)), ("manual", manual)):
            at, normals = shape.nodes, shape.normals()
            forces = [
                edges.linear_force(
                    at, normals=normals, polarity=polarity, metric=metric
                )
            ] + [
                tuple(w * f for f in term.linear_force(at, normals))
                for w, term in extra
            ]
            wall = np.asarray(shape.support) > 0
            row[where] = {
                name: float(_normal_pull(f, at, normals)[wall].mean())
                for name, f in zip(TERM_NAMES, forces, strict=True)
            }
        rows.append(row)
    return rows


def term_pull_table(rows):
    lines = [
        "| frame | at the tracked contour: "
        + " / ".join(TERM_NAMES)
        + " | at the manual contour: "
        + " / ".join(TERM_NAMES)
        + " |",
        "|---|---|---|",
    ]
    for r in rows:
        cells = [
            " / ".join(f"{r[w][n]:+.2f}" for n in TERM_NAMES)
            for w in ("tracked", "manual")
        ]
        lines.append(f"| {r['frame']} ({r['phase']}) | {cells[0]} | {cells[1]} |")
    return "\n".join(lines)


class Variant:
    """The real clip under a change that keeps its truth (the manual contours follow).

    ``order(last)`` gives the clip's frames in tracking order,
    ``image(frame)`` changes one frame, ``points(p)`` moves a contour's
    points (mm, ``(K, 2)``) as the image moved, and ``affine`` / ``valid``
    describe the changed grid. ``noise`` multiplies each frame by ``1 +
    noise * n``, ``n`` standard normal drawn from ``seed`` frame after frame
    (a change no one would see at 1e-3: the clip's grey levels are whole
    numbers up to 255).
    """

    def __init__(
        self,
        seq,
        *,
        step=1,
        reverse=False,
        rotate=0.0,
        mirror=False,
        block=1,
        tone=None,
        noise=0.0,
        seed=0,
    ):
        self.step, self.reverse, self.tone, self.block = step, reverse, tone, block
        self.noise, self.rng = noise, np.random.default_rng(seed)
        dx = float(seq.spacing[0])
        shape = np.array(seq.shape[:2])
        self.centre = 0.5 * (shape - 1) * dx  # the rotation's centre (mm)
        th = np.deg2rad(rotate)
        r = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
        if mirror:  # left-right about the frame's centre
            r = np.diag([-1.0, 1.0]) @ r
        self.r, self.dx = r, dx
        self.affine = np.array(seq.affine, dtype=np.float64)
        self.valid = None if seq.valid is None else np.asarray(seq.valid)
        if block > 1:  # block means of b x b pixels: a scanner at b times the pixel
            self.affine[:3, :2] *= block
            self.affine[:2, 3] += 0.5 * (block - 1) * dx
        if self.valid is not None:  # the sector moved as the frames are
            v = self.valid.astype(np.float64)
            if rotate or mirror:
                v = self._moved(v, order=0)
            self.valid = (self._blocks(v) == 1.0) if block > 1 else v > 0.5

    def order(self, last):
        """The clip's frames, in tracking order, from 0 (or ``last``) on."""
        t = list(range(0, last + 1, self.step))
        return t[::-1] if self.reverse else t

    def _moved(self, img, order=1):
        from scipy.ndimage import affine_transform

        # output pixel p (mm) samples the input at r^-1 (p - c) + c (r orthogonal)
        inv = self.r.T
        c = self.centre / self.dx
        return affine_transform(img[:, :, 0], inv, offset=c - inv @ c, order=order)[
            :, :, None
        ]

    def _blocks(self, img):
        b = self.block
        x, y = img.shape[0] // b * b, img.shape[1] // b * b
        return img[:x, :y].reshape(x // b, b, y // b, b, 1).mean(axis=(1, 3))

    def image(self, frame):
        out = np.asarray(frame, dtype=np.float64)
        if not np.allclose(self.r, np.eye(2)):
            out = self._moved(out)
        if self.block > 1:
            out = self._blocks(out)
        if self.tone is not None:
            out = self.tone(out)
        if self.noise:
            out = out * (1.0 + self.noise * self.rng.standard_normal(out.shape))
        return out

    def points(self, p):
        p = np.asarray(p, dtype=np.float64)[:, :2]
        return (p - self.centre) @ self.r.T + self.centre


VARIANTS = (
    ("as read (30 frames/s)", {}),
    ("every second frame (15 frames/s)", {"step": 2}),
    ("time reversed, from frame 82", {"reverse": True}),
    ("mirrored left-right", {"mirror": True}),
    ("rotated 15 degrees (the probe turned)", {"rotate": 15.0}),
    ("rotated -15 degrees", {"rotate": -15.0}),
    ("2 x 2 pixels averaged (1.02 mm)", {"block": 2}),
    ("3 x 3 pixels averaged (1.53 mm)", {"block": 3}),
    (
        "another grey map: sqrt, gain 3, offset 10",
        {"tone": lambda x: 3.0 * np.sqrt(np.maximum(x, 0.0)) + 10.0},
    ),
)


NOISE_VARIANTS = (
    ("as read (30 frames/s)", {}),
    *(
        (f"x (1 + {level:g} n), draw {seed}", {"noise": level, "seed": seed})
        for level in (1e-3, 1e-2)
        for seed in (1, 2, 3)
    ),
)
"""The clip as read and times ``1 + e n`` (``n`` standard normal, three draws
each of ``e`` = 0.1 % and 1 %): how far its figures move for changes that
no reader of the clip would see (:func:`noise_rows`)."""


def noise_rows(*, quick: bool = False):
    """:func:`variant_rows` of :data:`NOISE_VARIANTS`: the figures' noise floor."""
    return variant_rows(quick=quick, cases=NOISE_VARIANTS)


def variant_rows(*, quick: bool = False, cases=VARIANTS, settings=None):
    """The echo preset on the real clip changed in ways that keep its truth.

    The clip as read first (the baseline of the same run), then each change
    of :data:`VARIANTS`: fewer frames a second, time reversed (from the
    manual contour of frame 82 back to frame 0), mirrored, rotated, coarser
    pixels, another grey map. The manual contours are moved with the image
    and every method starts from the first tracked frame's manual contour;
    Dice and area error at the annotated frames after it (frames 0-30 with
    ``quick``). ``settings``: in place of the echo preset.
    """
    seq = open_sequence(echo_clip_path())
    contours = {c["frame"]: c["points_mm"] for c in manual_contours()}
    last = 30 if quick else BEATS[-1][1]
    clip = {t: seq.frame(t) for t in range(last + 1)}
    out = []
    for name, change in cases:
        v = Variant(seq, **change)
        order = v.order(last)
        frames = [v.image(clip[t]) for t in order]
        grid = frames[0].shape
        moved = {t: v.points(p) for t, p in contours.items()}
        start = contour_from_polygon(
            moved[order[0]].tolist(), v.affine, valve_plane=True
        )
        chosen = settings or TrackingSettings.preset("echo")
        tracked, seconds = [], []
        t0 = time.perf_counter()
        for done in track(iter(frames), v.affine, start, chosen, valid=v.valid):
            tracked.append((done.fit.surface.nodes[:, :2].copy(), done.quality.flagged))
            t1 = time.perf_counter()
            seconds.append(t1 - t0)
            t0 = t1
        scores = []
        for k, t in enumerate(order):
            if k == 0 or t not in moved:
                continue
            x, _ = tracked[k]
            truth = polygon_mask(moved[t].tolist(), grid, v.affine)
            scores.append(
                {
                    "frame": t,
                    "dice": dice(polygon_mask(x.tolist(), grid, v.affine), truth),
                    "area_error_percent": 100 * (_area(x) / _area(moved[t]) - 1),
                }
            )
        out.append(
            {
                "variant": name,
                "frames": scores,
                "min_dice": min(r["dice"] for r in scores),
                "median_dice": float(np.median([r["dice"] for r in scores])),
                "max_abs_area_error_percent": max(
                    abs(r["area_error_percent"]) for r in scores
                ),
                "flagged": sum(f for _, f in tracked),
                "tracked_frames": len(tracked),
                "seconds_per_frame": statistics.median(seconds[1:]),
            }
        )
    return out


PIXEL_VARIANTS = tuple(
    (
        f"{b} x {b} pixels averaged ({0.5105 * b:.2f} mm)" if b > 1 else "as read",
        {"block": b},
    )
    for b in (1, 2, 3, 4)
)
"""The real clip at its pixel and averaged over 2 x 2 to 4 x 4 (:func:`pixel_rows`)."""


def pixel_rows(*, quick: bool = False, draws: int = 3):
    """The edge smoothing in voxels (before) and in mm (the echo preset's 0.5 mm).

    :func:`variant_rows` of :data:`PIXEL_VARIANTS` with each smoothing, each
    clip also times ``1 + 0.001 n`` for ``draws`` draws of ``n`` (standard
    normal; the figures' noise floor, :data:`NOISE_VARIANTS`): one row a
    clip and smoothing, the min Dice and largest area error of each draw.
    """
    voxels = TrackingSettings.preset("echo", sigma_mm=None)  # sigma 1 voxel
    mm = TrackingSettings.preset("echo")
    out = []
    for name, change in PIXEL_VARIANTS:
        for label, settings in (("1 voxel (before)", voxels), ("0.5 mm", mm)):
            cases = [
                (name, {**change, "noise": 1e-3 * (d > 0), "seed": d})
                for d in range(draws + 1)
            ]
            rows = variant_rows(quick=quick, cases=cases, settings=settings)
            out.append(
                {
                    "variant": name,
                    "smoothing": label,
                    "min_dice": [r["min_dice"] for r in rows],
                    "max_abs_area_error_percent": [
                        r["max_abs_area_error_percent"] for r in rows
                    ],
                    "flagged": [r["flagged"] for r in rows],
                }
            )
    return out


def pixel_table(rows):
    lines = [
        "| the real clip | edge smoothing | min Dice: as read; x (1 + 0.001 n), draws "
        "1-3 | max area error % | flagged |",
        "|---|---|---|---|---|",
    ]
    for r in rows:
        dices = "; ".join(f"{d:.3f}" for d in r["min_dice"])
        errors = "; ".join(f"{e:.1f}" for e in r["max_abs_area_error_percent"])
        flagged = "; ".join(str(f) for f in r["flagged"])
        lines.append(
            f"| {r['variant']} | {r['smoothing']} | {dices} | {errors} | {flagged} |"
        )
    return "\n".join(lines)


def spread_rows(*, quick: bool = False, draws: int = 10, first_seed: int = 101):
    """The clip as read times ``1 + 0.001 n``, ``draws`` fresh draws, both smoothings.

    The echo preset with the edges smoothed one pixel (before) and 0.5 mm,
    from the frame-0 manual contour (frames 0-30 and 3 draws with
    ``quick``): the spread of the issue's figures under a change no reader
    would see (seeds ``first_seed`` on, drawn after the smoothing was
    chosen), for each smoothing the min Dice, the largest area error and
    the FAC per beat of every draw.
    """
    seq = open_sequence(echo_clip_path())
    frames = 31 if quick else BEATS[-1][1] + 1
    clip = [seq.frame(t) for t in range(frames)]
    start = contour_from_polygon(
        manual_contours()[0]["points_mm"], seq.affine, valve_plane=True
    )
    out = []
    for label, settings in (
        ("1 voxel (before)", TrackingSettings.preset("echo", sigma_mm=None)),
        ("0.5 mm", TrackingSettings.preset("echo")),
    ):
        row = {"smoothing": label, "min_dice": [], "max_area": [], "fac": []}
        for d in range(3 if quick else draws):
            v = Variant(seq, noise=1e-3, seed=first_seed + d)
            images = (v.image(f) for f in clip)
            x = np.array(
                [
                    done.fit.surface.nodes[:, :2].copy()
                    for done in track(
                        images, seq.affine, start, settings, valid=seq.valid
                    )
                ]
            )
            r = _score(seq, label, x, [0.0, 0.0])
            row["min_dice"].append(r["min_dice"])
            row["max_area"].append(r["max_abs_area_error_percent"])
            row["fac"].append([tracked for _, tracked in r["fac_manual_tracked"]])
        out.append(row)
    return out


def spread_table(rows):
    lines = [
        "| echo preset, edges smoothed | min Dice: median (range) | draws >= 0.88 "
        "| largest area error %: median (range) | FAC % per beat: median (range) |",
        "|---|---|---:|---|---|",
    ]
    for r in rows:
        d, a = np.array(r["min_dice"]), np.array(r["max_area"])
        fac = np.array(r["fac"])
        facs = " / ".join(
            f"{np.median(f):.1f} ({f.min():.1f}-{f.max():.1f})" for f in fac.T
        )
        lines.append(
            f"| {r['smoothing']} | {np.median(d):.3f} ({d.min():.3f}-{d.max():.3f}) "
            f"| {int((d >= 0.88).sum())} of {len(d)} | {np.median(a):.1f} "
            f"({a.min():.1f}-{a.max():.1f}) | {facs} |"
        )
    return "\n".join(lines)


def variant_table(results):
    lines = [
        "| the real clip, echo preset from the first frame's manual contour | "
        "Dice at the annotated frames | min / median Dice | max area error % "
        "| flagged / frames | s / frame |",
        "|---|---|---:|---:|---:|---:|",
    ]
    for r in results:
        dices = " ".join(f"{f['frame']}:{f['dice']:.2f}" for f in r["frames"])
        lines.append(
            f"| {r['variant']} | {dices} | {r['min_dice']:.3f} / "
            f"{r['median_dice']:.3f} | {r['max_abs_area_error_percent']:.0f} "
            f"| {r['flagged']} / {r['tracked_frames']} "
            f"| {r['seconds_per_frame']:.3f} |"
        )
    return "\n".join(lines)


class _Frames:
    """The echo phantom's frames as the few attributes the methods read."""

    def __init__(self, phantom):
        self.images = phantom.images
        self.affine = phantom.affine
        self.valid = phantom.valid
        self.spacing = np.linalg.norm(phantom.affine[:3, :3], axis=0)

    def frame(self, t):
        return np.asarray(self.images[..., t], dtype=np.float64)


PHANTOM_CASES = (
    ("plain: speckle 0.8, noise 0.03", {}),
    ("near-field clutter 0.3", {"clutter": 0.3}),
    ("clutter 0.8, noise 0.1", {"clutter": 0.8, "noise": 0.1}),
    (
        "from mid-systole, papillary muscles, apex recedes 6 mm, clutter 0.8",
        {"clutter": 0.8, "noise": 0.1, "first_phase": 0.25, "papillary": True},
    ),
    ("weak speckle 0.3, seed 5", {"speckle": 0.3, "seed": 5}),
)


def phantom_rows(*, quick: bool = False):
    """The 2D echo phantom (truth known at every frame), the same methods.

    Two beats of 30 frames (20 with ``quick``); Dice and area error against
    the true cavity at every frame, the drift (mean node distance between
    the same phase of the two beats), frames flagged; demons in the first
    case only (its speed ratio).
    """
    from modalmotion.imaging import HeartPhantom, echo_phantom

    per_beat = 20 if quick else 30
    out = []
    for k, (name, case) in enumerate(PHANTOM_CASES):
        c = dict(case)
        seed = c.pop("seed", 0)
        papillary = c.pop("papillary", False)
        heart = HeartPhantom(
            atrium=True, papillary=papillary, apex_recession=6.0 * papillary
        )
        e = echo_phantom(frames=per_beat, beats=2, params=heart, rng=seed, **c)
        seq = _Frames(e)
        frames = e.images.shape[-1]
        methods = [
            ("modalmotion, echo preset", TrackingSettings.preset("echo")),
            ("modalmotion, defaults (edges)", TrackingSettings()),
        ]
        results = []
        for method, settings in methods:
            start = contour_from_polygon(e.start.tolist(), e.affine, valve_plane=True)
            nodes, seconds, flagged = [], [], 0
            t0 = time.perf_counter()
            for done in track(
                (seq.frame(t) for t in range(frames)),
                e.affine,
                start,
                settings,
                valid=e.valid,
            ):
                nodes.append(done.fit.surface.nodes[:, :2].copy())
                flagged += done.quality.flagged
                t1 = time.perf_counter()
                seconds.append(t1 - t0)
                t0 = t1
            results.append(
                (method, np.array(nodes), statistics.median(seconds[1:]), flagged)
            )
        if k == 0:
            nodes, seconds = _demons(seq, frames, e.start.tolist())
            results.append(("SimpleITK demons, frame to frame", nodes, seconds, None))
        for method, nodes, seconds, flagged in results:
            scores, errors = [], []
            for t in range(frames):
                mask = polygon_mask(nodes[t].tolist(), e.images.shape[:3], e.affine)
                scores.append(dice(mask, e.cavity[..., t]))
                errors.append(100 * (_area(nodes[t]) / e.areas_mm2[t] - 1))
            drift = float(np.linalg.norm(nodes[per_beat] - nodes[0], axis=1).mean())
            out.append(
                {
                    "case": name,
                    "method": method,
                    "min_dice": min(scores),
                    "median_dice": float(np.median(scores)),
                    "max_abs_area_error_percent": float(np.max(np.abs(errors))),
                    "drift_mm": drift,
                    "flagged": flagged,
                    "seconds_per_frame": seconds,
                }
            )
    return out


def phantom_table(results):
    lines = [
        "| echo phantom (2 beats) | method | min / median Dice | max area error % "
        "| drift mm (one beat) | flagged | s / frame |",
        "|---|---|---:|---:|---:|---:|---:|",
    ]
    for r in results:
        flagged = "n/a" if r["flagged"] is None else str(r["flagged"])
        lines.append(
            f"| {r['case']} | {r['method']} | {r['min_dice']:.3f} / "
            f"{r['median_dice']:.3f} | {r['max_abs_area_error_percent']:.1f} "
            f"| {r['drift_mm']:.2f} | {flagged} | {r['seconds_per_frame']:.3f} |"
        )
    return "\n".join(lines)


def random_phantoms(
    count: int = 10, *, seed: int = 7, first: int = 900
) -> list[tuple[str, Any, Any, int]]:
    """Echo phantoms drawn at random for :func:`random_phantom_rows`.

    Hearts of EDV 70-200 ml, EF 0.3-0.7, walls 7-12 mm, long axes 45-65 mm,
    twist 0-20 degrees, each with an atrium (the valve opens), half with
    papillary muscles and an apex receding 0-8 mm; rendered with speckle
    0.3-0.9, near-field clutter 0-0.8, noise 0.02-0.1, pixels of 0.4-0.8 mm,
    the clip starting at end-diastole, early or mid-systole. Phantom seeds
    ``first`` on (900: the first draw's). ``(name, heart, rendering, seed)``
    each.
    """
    import random

    from modalmotion.imaging import HeartPhantom

    r = random.Random(seed)
    cases = []
    for k in range(count):
        heart = {
            "edv_ml": round(r.uniform(70, 200)),
            "ef": round(r.uniform(0.3, 0.7), 2),
            "thickness": round(r.uniform(7, 12), 1),
            "long_axis": round(r.uniform(45, 65)),
            "twist": round(r.uniform(0, 20)),
            "atrium": True,
            "papillary": r.random() < 0.5,
        }
        heart["apex_recession"] = round(r.uniform(0, 8)) if heart["papillary"] else 0
        look = {
            "speckle": round(r.uniform(0.3, 0.9), 2),
            "clutter": round(r.uniform(0, 0.8), 2),
            "noise": round(r.uniform(0.02, 0.1), 2),
            "first_phase": r.choice([0.0, 0.0, 0.25, 0.5]),
            "pixel": round(r.uniform(0.4, 0.8), 2),
        }
        name = (
            f"EDV {heart['edv_ml']}, EF {heart['ef']}"
            + (
                f", papillary, apex {heart['apex_recession']}"
                if heart["papillary"]
                else ""
            )
            + f"; speckle {look['speckle']}, clutter {look['clutter']}, "
            f"noise {look['noise']}, {look['pixel']} mm, from phase {look['first_phase']}"
        )
        cases.append((name, HeartPhantom(**heart), look, first + k))
    return cases


def random_phantom_rows(*, quick: bool = False, seed: int = 7, first: int = 900):
    """The echo preset on :func:`random_phantoms` (two beats of 30 frames).

    Drawn after the preset was chosen, run once as they came: the lowest
    and median Dice and the largest area error against the true cavity over
    every frame, and the frames flagged.
    """
    from modalmotion.imaging import echo_phantom

    rows = []
    for name, heart, look, phantom_seed in random_phantoms(
        2 if quick else 10, seed=seed, first=first
    ):
        e = echo_phantom(
            frames=20 if quick else 30, beats=2, params=heart, rng=phantom_seed, **look
        )
        images = np.asarray(e.images, dtype=np.float64)
        low, median, error = _phantom_scores(e, images, TrackingSettings.preset("echo"))
        rows.append(
            {
                "case": f"{name}, seed {phantom_seed}",
                "min_dice": low,
                "median_dice": median,
                "max_abs_area_error_percent": error,
            }
        )
    return rows


def second_draw_rows(*, quick: bool = False):
    """A second draw of :func:`random_phantoms` (seed 8, phantom seeds 920 on).

    Drawn after every 2D setting was chosen (the base term, the refit of
    the boundary's own polarity), run once as it came.
    """
    return random_phantom_rows(quick=quick, seed=8, first=920)


def random_phantom_table(rows):
    lines = [
        "| echo phantom drawn at random (echo preset, 2 beats) | min / median Dice "
        "| max area error % |",
        "|---|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {r['min_dice']:.3f} / {r['median_dice']:.3f} "
            f"| {r['max_abs_area_error_percent']:.1f} |"
        )
    return "\n".join(lines)


AUTO_PHANTOMS = (
    ("MR-like (no speckle), dark blood, 1 mm pixels", {"pixel": 1.0}, False),
    ("MR-like (no speckle), bright blood, 1 mm pixels", {"pixel": 1.0}, True),
    (
        "MR-like (no speckle), bright blood, 1.5 mm pixels, noise 0.06",
        {"pixel": 1.5, "noise": 0.06},
        True,
    ),
)
"""2D phantoms without speckle for :func:`auto_rows` (the echo phantom's heart
with an atrium, speckle 0; bright blood: the grey levels inverted in the
sector), seed 3: never used to choose a setting."""


def _phantom_scores(e, images, settings):
    """The lowest and median Dice and the largest area error (%) against the truth."""
    start = contour_from_polygon(e.start.tolist(), e.affine, valve_plane=True)
    frames = (images[..., t] for t in range(images.shape[-1]))
    scores, errors = [], []
    for t, done in enumerate(track(frames, e.affine, start, settings, valid=e.valid)):
        x = done.fit.surface.nodes[:, :2]
        mask = polygon_mask(x.tolist(), images.shape[:3], e.affine)
        scores.append(dice(mask, e.cavity[..., t]))
        errors.append(100 * (_area(x) / e.areas_mm2[t] - 1))
    return min(scores), float(np.median(scores)), float(np.max(np.abs(errors)))


def auto_rows(*, quick: bool = False):
    """The preset ``track`` picks for 2D+time clips (``echo``) against ``phantom``.

    :func:`~modalmotion.imaging.pipeline.auto_preset`. The real clip from its
    frame-0 contour (the columns of :func:`rows`' Dice, area error and FAC),
    and :data:`AUTO_PHANTOMS` (two beats of 25 frames, 12 with ``quick``):
    min / median Dice and the largest area error against the truth.
    """
    from modalmotion.imaging import HeartPhantom, echo_phantom
    from modalmotion.imaging.pipeline import auto_preset

    out = []
    seq = open_sequence(echo_clip_path())
    frames = 32 if quick else BEATS[-1][1] + 1
    auto = auto_preset(seq.shape)
    for preset in (auto, "phantom"):
        nodes, seconds = _ours(seq, frames, TrackingSettings.preset(preset), True)
        r = _score(seq, "real clip", nodes, seconds)
        fac = " / ".join(f"{m:.0f}:{t:.0f}" for m, t in r["fac_manual_tracked"])
        out.append(
            {
                "case": "the real echo clip, from the frame-0 manual contour",
                "preset": preset + (" (auto)" if preset == auto else ""),
                "min_dice": r["min_dice"],
                "median_dice": float(np.median([f["dice"] for f in r["frames"]])),
                "max_abs_area_error_percent": r["max_abs_area_error_percent"],
                "fac": fac,
            }
        )
    for name, kw, bright in AUTO_PHANTOMS:
        e = echo_phantom(
            frames=12 if quick else 25,
            beats=2,
            params=HeartPhantom(atrium=True),
            rng=3,
            speckle=0.0,
            **kw,
        )
        images = np.asarray(e.images, dtype=np.float64)
        if bright:  # bright blood, dark wall (bright-blood cine MR)
            images = np.where(e.valid[..., None], 1.0 - images, 0.0)
        auto = auto_preset(images.shape[:3])
        for preset in (auto, "phantom"):
            low, median, error = _phantom_scores(
                e, images, TrackingSettings.preset(preset)
            )
            out.append(
                {
                    "case": name,
                    "preset": preset + (" (auto)" if preset == auto else ""),
                    "min_dice": low,
                    "median_dice": median,
                    "max_abs_area_error_percent": error,
                    "fac": "",
                }
            )
    return out


def auto_table(results):
    lines = [
        "| 2D+time clip | preset | min / median Dice | max area error % "
        "| FAC % manual:tracked per beat |",
        "|---|---|---:|---:|---|",
    ]
    for r in results:
        lines.append(
            f"| {r['case']} | {r['preset']} | {r['min_dice']:.3f} / "
            f"{r['median_dice']:.3f} | {r['max_abs_area_error_percent']:.1f} "
            f"| {r['fac'] or '-'} |"
        )
    return "\n".join(lines)


def table(results):
    lines = [
        "| method | Dice at ED / ES (beats 1-3) | min Dice | max area error % "
        "| FAC % manual / tracked per beat | ED area spread % "
        "| ED beat 1 -> 3 node distance mm | s / frame | demons time / ours |",
        "|---|---|---:|---:|---|---:|---:|---:|---:|",
    ]
    demons = results[-1]["seconds_per_frame"]
    for r in results:
        dices = " ".join(f"{f['dice']:.2f}" for f in r["frames"])
        fac = " / ".join(f"{m:.0f}:{t:.0f}" for m, t in r["fac_manual_tracked"])
        lines.append(
            f"| {r['method']} | {dices} | {r['min_dice']:.3f} "
            f"| {r['max_abs_area_error_percent']:.0f} | {fac} "
            f"| {r['ed_area_spread_percent']:.0f} | {r['ed_drift_mm']:.1f} "
            f"| {r['seconds_per_frame']:.3f} "
            f"| {demons / r['seconds_per_frame']:.1f} |"
        )
    lines.append(
        "\nThe manual ED contours of beats 1 and 3 are "
        f"{manual_ed_distance_mm():.1f} mm apart (mean symmetric distance)."
    )
    return "\n".join(lines)


if __name__ == "__main__":
    print(table(rows()))
    print(variant_table(variant_rows()))
