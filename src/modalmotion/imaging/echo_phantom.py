"""A 2D+time echocardiography phantom: an apical long-axis view of the heart phantom.

The beating ventricle of :class:`~modalmotion.imaging.phantom.HeartPhantom`
cut by its long-axis plane and imaged as an ultrasound scanner shows it: a
fan-shaped sector from a transducer above the apex, dark blood, bright
myocardium with multiplicative speckle that moves and twists with the wall
(the blood's drawn anew each frame), a Gaussian point-spread function,
optional near-field clutter (a haze that fades with depth, as reverberation
fills the apex of real apical views), optional reverberation (the same haze
with a speckle grain that stays where it is, frame after frame, whatever the
tissue does: what a real clip's near field shows, and what block matching
finds unmoved), an optional grey rim of the cavity (the blood greying
toward the endocardium over a few mm, as trabeculae and a wide beam make
it: a boundary that is a ramp, not a step) and additive noise. Pixel sizes are
those of echo (0.5 mm by default), not of the 3D phantom's voxels.

The truth is exact: the cavity's cross-section in the plane at every frame
(closed by the valve plane, as the ASE convention traces it) and the
starting polygon from one mitral hinge round the apex to the other, in the
image's world mm (``x = column * dx``, ``y = row * dy``, as
:func:`~modalmotion.io.dicom.open_dicom_sequence` reads ultrasound).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.ndimage

from modalmotion._typing import FloatArray
from modalmotion.core._validate import (
    as_count,
    as_non_negative,
    as_positive,
    check_fits_in_memory,
)
from modalmotion.errors import InputError
from modalmotion.imaging.phantom import (
    _BETA,
    _BLOOD,
    _MYO,
    HeartPhantom,
    _material_texture,
    _rayleigh,
)

__all__ = ["EchoPhantom", "echo_phantom"]

MAX_PIXEL = 10.0
"""Largest pixel (mm) of :func:`echo_phantom`: the fan then spans a few dozen."""

RAMP_MM = 4.0
"""Depth (mm) into the cavity over which :func:`echo_phantom`'s ``ramp`` fades."""

#: Echo grey levels of the phantom's classes (blood dark, tissue bright).
_ECHO = {"blood": 0.1, "myocardium": 0.9, "background": 0.35}


@dataclass(frozen=True, eq=False)
class EchoPhantom:
    """A 2D+time echo phantom and its truth.

    Attributes
    ----------
    images : ndarray of float32, shape (X, Y, 1, T)
        The frames (``X`` columns across the sector, ``Y`` rows in depth).
    affine : ndarray, shape (4, 4)
        Pixel to world (mm): ``x = column * dx``, ``y = row * dy``.
    valid : ndarray of bool, shape (X, Y, 1)
        The sector.
    times : ndarray, shape (T,)
        Seconds.
    cavity : ndarray of bool, shape (X, Y, 1, T)
        The true cavity at every frame (closed at the valve plane).
    start : ndarray, shape (K, 2)
        The first frame's cavity outline (world mm) from one mitral hinge
        round the apex to the other: its closing side is the valve plane.
    areas_mm2 : ndarray, shape (T,)
        The true cavity areas.
    """

    images: Any
    affine: FloatArray
    valid: Any
    times: FloatArray
    cavity: Any
    start: FloatArray
    areas_mm2: FloatArray


def _intensity(name: str, value: float) -> float:
    """``value`` >= 0 of the 0-1 grey scale, at most 1e6 (beyond: float overflow)."""
    amount = as_non_negative(name, value)
    if amount > 1e6:
        raise InputError(f"{name}={value!r} must be at most 1e6 (intensities are ~1)")
    return amount


def echo_phantom(
    *,
    frames: int = 30,
    beats: int = 2,
    pixel: float = 0.5,
    speckle: float = 0.8,
    clutter: float = 0.0,
    reverberation: float = 0.0,
    ramp: float = 0.0,
    noise: float = 0.03,
    blur: float = 1.0,
    first_phase: float = 0.0,
    params: HeartPhantom | None = None,
    rng: np.random.Generator | int | None = 0,
) -> EchoPhantom:
    """Render the apical long-axis echo phantom.

    Parameters
    ----------
    frames : int, default 30
        Frames per cardiac cycle (end-diastole first).
    beats : int, default 2
        Cycles rendered (the texture's grain is the same every beat: what a
        tracker shows at the same phase of a later beat is its drift).
    pixel : float, default 0.5
        Pixel size (mm), both axes.
    speckle : float, default 0.8
        Multiplicative Rayleigh speckle in [0, 1] (0: none).
    clutter : float, default 0.0
        Near-field haze at the transducer, fading over about 15 mm of depth
        (0: none; 0.3 is about the real clip's at its apex).
    reverberation : float, default 0.0
        Stationary near-field clutter: a Rayleigh speckle pattern of mean
        ``reverberation`` drawn once and added to every frame, fading over
        the same 15 mm of depth as ``clutter`` (0: none). It does not move
        with the heart, so it holds a frame-to-frame match to no motion
        where it outshines the tissue's own speckle.
    ramp : float, default 0.0
        Grey in the blood near the myocardium, in [0, 1]: at the wall the
        blood takes this fraction of the way to the wall's grey level,
        fading over :data:`RAMP_MM` into the blood (0: none; the truth
        stays the wall). The real clip's apical cavity greys over 10-15 mm
        toward its wall.
    noise : float, default 0.03
        Additive Gaussian noise (of the 0-1 grey scale).
    blur : float, default 1.0
        Point-spread function (pixels, Gaussian).
    first_phase : float, default 0.0
        Phase of the cycle at the first frame (0: end-diastole; a clip
        recorded from mid-systole starts at about 0.2).
    params : HeartPhantom, optional
        The heart (default: ``HeartPhantom(speckle=speckle)``); its
        ``speckle`` is replaced by this one.
    rng : numpy.random.Generator, int or None

    Returns
    -------
    EchoPhantom
    """
    per_beat = as_count("frames", frames, low=4)
    n_beats = as_count("beats", beats)
    h = as_positive("pixel", pixel)
    if h > MAX_PIXEL:  # 1e308 overflowed the pixels' coordinates
        raise InputError(
            f"pixel={pixel!r} mm is over {MAX_PIXEL:g} mm, coarser than any echo "
            "resolves a ventricle; give 0.2-1 mm"
        )
    amount = as_non_negative("speckle", speckle)
    if amount > 1.0:
        raise InputError(f"speckle={speckle!r} must lie in [0, 1]")
    haze = _intensity("clutter", clutter)
    echoes = _intensity("reverberation", reverberation)
    grey = as_non_negative("ramp", ramp)
    if grey > 1.0:
        raise InputError(f"ramp={ramp!r} must lie in [0, 1]")
    noise_sd = _intensity("noise", noise)
    blur_px = as_non_negative("blur", blur)
    phase0 = as_non_negative("first_phase", first_phase) % 1.0
    base = params if params is not None else HeartPhantom()
    p = HeartPhantom(**{**base.__dict__, "speckle": amount})
    gen = np.random.default_rng(rng)
    g0 = p.shape_at(0.0)
    # the transducer 12 mm above the epicardial apex; the fan opens along +z
    probe = -g0["c_epi"] - 12.0
    depth = 2.0 * g0["c_epi"] + 50.0  # mm, past the base into the atrium
    half_width = 0.5 * depth * math.tan(math.radians(40.0)) + 10.0
    nx = math.ceil(2 * half_width / h)
    ny = math.ceil(depth / h)
    count = per_beat * n_beats
    check_fits_in_memory(
        nx * ny * (4 * count + 1 + 40),
        f"a {nx}x{ny} echo phantom of {count} frames",
        "use a larger pixel or fewer frames",
    )
    cols = (np.arange(nx) - 0.5 * (nx - 1)) * h  # phantom x
    rows = probe + np.arange(ny) * h  # phantom z
    affine = np.diag([h, h, 1.0, 1.0])
    angle = np.arctan2(cols[:, None], rows[None, :] - probe)
    reach = np.hypot(cols[:, None], rows[None, :] - probe)
    fan = (np.abs(angle) < math.radians(40.0)) & (reach < depth)
    texture = _material_texture(p.speckle, gen) if p.speckle > 0 else None
    near = np.exp(-(rows[None, :] - probe) / 15.0)  # the near field's fade
    # drawn once (and only when asked: the other draws as they were)
    still = echoes * _rayleigh((nx, ny), 1.0, gen) * near if echoes > 0 else 0.0
    sub = (np.arange(2) + 0.5) / 2 - 0.5

    def points(dx: float = 0.0, dz: float = 0.0) -> FloatArray:
        x = np.broadcast_to(cols[:, None] + dx * h, (nx, ny))
        z = np.broadcast_to(rows[None, :] + dz * h, (nx, ny))
        return np.stack((x, np.zeros_like(x), z), axis=-1)

    images = np.empty((nx, ny, 1, count), dtype=np.float32)
    cavity = np.empty((nx, ny, 1, count), dtype=bool)
    areas = np.empty(count)
    times = np.arange(count) * p.period_s / per_beat
    for t in range(count):
        phase = (phase0 + t / per_beat) % 1.0
        acc = np.zeros((nx, ny))
        for dx in sub:
            for dz in sub:
                xyz = points(dx, dz)
                plain = p.labels(xyz, phase)
                blood = _rayleigh((nx, ny), p.speckle, gen) if p.speckle > 0 else None
                textured = p.labels(xyz, phase, texture=texture, blood_texture=blood)
                grain = np.divide(
                    textured, plain, out=np.ones_like(plain), where=plain > 0
                )
                echo = np.select(
                    [np.isclose(plain, _BLOOD), np.isclose(plain, _MYO)],
                    [_ECHO["blood"], _ECHO["myocardium"]],
                    _ECHO["background"],
                )
                acc += echo * grain
        img = acc / 4.0 + haze * near + still
        centres = points()
        inside = p.cavity_mask(centres, phase)
        if grey > 0:  # the blood greying toward the wall (not the valve plane)
            classes = p.labels(centres, phase)
            blood = np.isclose(classes, _BLOOD)
            wall = np.isclose(classes, _MYO)
            depth_in = scipy.ndimage.distance_transform_edt(~wall) * h
            step = _ECHO["myocardium"] - _ECHO["blood"]
            img = img + blood * step * grey * np.exp(-depth_in / RAMP_MM)
        if blur_px > 0:
            img = scipy.ndimage.gaussian_filter(img, blur_px)
        if noise_sd > 0:
            img = img + gen.normal(0.0, noise_sd, img.shape)
        images[:, :, 0, t] = np.where(fan, np.clip(img, 0.0, None), 0.0)
        cavity[:, :, 0, t] = inside
        areas[t] = float(cavity[:, :, 0, t].sum()) * h * h
    # the first frame's outline: the cavity's ellipse x^2/a^2 + z^2/c^2 = 1
    # below the valve plane z = beta c, as x = a sin u, z = -c cos u from one
    # hinge (u = -u_base) round the apex (u = 0) to the other
    g = p.shape_at(phase0)
    u_base = math.acos(-_BETA)
    u = np.linspace(-u_base, u_base, 64)
    start = np.column_stack(
        (g["a"] * np.sin(u) - cols[0], -g["c"] * np.cos(u) + g["shift"] - probe)
    )
    return EchoPhantom(
        images=images,
        affine=affine,
        valid=fan[:, :, None],
        times=times,
        cavity=cavity,
        start=np.asarray(start),
        areas_mm2=areas,
    )
