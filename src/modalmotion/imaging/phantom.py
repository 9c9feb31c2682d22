r"""A beating left-ventricle phantom with known motion (3D+time, MR-like).

No real 3D+time cardiac sequence ships in any installable package, so the
tests and the demo use this phantom, whose motion is known exactly.

**Geometry.** The left-ventricular cavity and the epicardium are truncated
prolate spheroids sharing their long axis (world ``z``, apex down) and a base
plane at ``z = beta c`` of the cavity (``beta = 1/2``). At end-diastole the
cavity has semi-axes ``a0`` (short) and ``c0`` (long) chosen for the
end-diastolic volume, and the wall is ``thickness`` mm thick. A right
ventricle (an ellipsoidal blood pool) lies beside the septum, on ``-x``.

**Kinematics** over one cycle (phase ``phi`` in ``[0, 1)``, end-diastole at
0): the volume fraction ``v(phi) = V / EDV`` is a periodic monotone cubic
(PCHIP) through fast ejection (to ``1 - EF`` at ``phi = 0.35``), rapid filling,
diastasis and the atrial kick. With the contraction ``e = (1 - v) / EF`` in
``[0, 1]``: the long axes shorten by ``shortening * e`` (the epicardial apex
stays fixed, the base descends), the wall thickens by ``thickening * e``,
the cavity's short semi-axis follows from the volume (so ``V = EDV v``
exactly), and the wall twists by ``twist * e`` (apex counter-clockwise,
base clockwise seen from the apex, linear in height). A material point has
fixed coordinates ``(lam, h, psi)``: transmural depth, normalised height from
apex to base, and angle; its position at each frame is known in closed form.

**Image formation.** Labels (blood 1.0, myocardium 0.35, background 0.08)
are averaged over ``supersample^3`` points per voxel (partial volume), blurred
by a Gaussian (``blur`` voxels), and corrupted by Rician noise
``sqrt((I + n1)^2 + n2^2)`` with ``n ~ N(0, noise)``. Twist is invisible in
the image (the shapes are surfaces of revolution), as in untagged MR; it is
in the material-point ground truth.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.ndimage
from scipy.interpolate import PchipInterpolator

from modalmotion._typing import FloatArray
from modalmotion.core._validate import (
    as_count,
    as_non_negative,
    as_positive,
    check_fits_in_memory,
)
from modalmotion.errors import InputError

__all__ = [
    "CohortSubject",
    "HeartPhantom",
    "HeartTruth",
    "draw_cohort",
    "heart_phantom",
]

_BETA = 0.5  # base plane of the cavity at z = beta c
_BLOOD, _MYO, _BACKGROUND = 1.0, 0.35, 0.08


def _cap_factor(beta: float | FloatArray) -> Any:
    """``V / (pi a^2 c)`` of a prolate spheroid cut at ``z = beta c`` (apex at -c)."""
    return (beta + 1.0) - (beta**3 + 1.0) / 3.0


@dataclass(frozen=True)
class HeartPhantom:
    """Parameters of the phantom (lengths in mm, volumes in mL, angles in degrees).

    Attributes
    ----------
    edv_ml, ef : float
        End-diastolic volume and ejection fraction (``0 < ef < 1``).
    thickness : float
        End-diastolic wall thickness.
    thickening : float
        Fractional wall thickening at end-systole (0.4: 40 %).
    shortening : float
        Fractional long-axis shortening at end-systole.
    twist : float
        Apex-to-base twist at end-systole.
    long_axis : float
        End-diastolic cavity long semi-axis ``c0``.
    period_s : float
        Cardiac cycle length (s).
    atrium : bool
        Realistic anatomy at the base: a left atrium above the base plane
        whose blood is continuous with the ventricle's through the mitral
        orifice, and an aortic outflow tract, so that no edge marks the valve
        plane (the truth still closes the cavity there).
    papillary : bool
        Two papillary muscles (myocardium-bright, inside the cavity, moving
        with the lateral wall): structures a tracker must not follow. The
        truth cavity includes them (ASE).
    apex_recession : float
        mm the epicardial apex moves toward the base at end-systole (0: the
        apex stays fixed).
    breathing : float
        Amplitude (mm) of a rigid breathing shift, a sine of period
        ``breathing_period_s`` along a fixed oblique direction.
    breathing_period_s : float
    speckle : float
        Speckle in [0, 1]: the myocardium's intensity multiplied by a
        Rayleigh texture attached to the material (it moves and twists with
        the wall, so block matching can follow it, twist included), the
        blood's by one drawn anew every frame (blood decorrelates), mixed as
        ``(1 - speckle) + speckle * R``.
    tags : float
        SPAMM tag spacing (mm; 0: no tags), as in tagged MR: the myocardium's
        intensity modulated by a grid of dark lines in the short-axis plane,
        ``cos^2`` along x and along y of each material point's end-diastolic
        position (so the grid deforms and twists with the wall), its contrast
        fading over the cycle as T1 relaxation does (``exp(-t / 0.8 s)``);
        the blood carries none (flow washes its tags out). 6-10 mm is usual.
    """

    edv_ml: float = 120.0
    ef: float = 0.6
    thickness: float = 9.0
    thickening: float = 0.4
    shortening: float = 0.15
    twist: float = 12.0
    long_axis: float = 45.0
    period_s: float = 0.8
    atrium: bool = False
    papillary: bool = False
    apex_recession: float = 0.0
    breathing: float = 0.0
    breathing_period_s: float = 4.0
    speckle: float = 0.0
    tags: float = 0.0

    def __post_init__(self) -> None:
        """Validate the parameters."""
        for name in ("edv_ml", "thickness", "long_axis", "period_s"):
            as_positive(name, getattr(self, name))
        for name in (
            "thickening",
            "shortening",
            "twist",
            "apex_recession",
            "breathing",
        ):
            if as_non_negative(name, getattr(self, name)) > 1e6:  # float overflow
                raise InputError(f"{name}={getattr(self, name)!r} must be at most 1e6")
        as_positive("breathing_period_s", self.breathing_period_s)
        if not 0.0 <= self.speckle <= 1.0:
            raise InputError(f"speckle={self.speckle!r} must lie in [0, 1]")
        if as_non_negative("tags", self.tags) and not 2.0 <= self.tags <= 50.0:
            raise InputError(
                f"tags={self.tags!r} mm must be 0 (none) or a spacing in 2..50 mm"
            )
        if self.apex_recession >= 0.5 * self.long_axis:
            raise InputError(
                f"apex_recession={self.apex_recession!r} mm must be below half the "
                "long axis"
            )
        if not 0.0 < self.ef < 1.0:
            raise InputError(f"ef={self.ef!r} must lie strictly between 0 and 1")
        if self.shortening >= 0.5:
            raise InputError(f"shortening={self.shortening!r} must be below 0.5")

    # -- kinematics -----------------------------------------------------------

    def volume_fraction(self, phase: Any) -> FloatArray:
        """``V(phi) / EDV``: 1 at end-diastole, ``1 - ef`` at end-systole (0.35)."""
        es = 1.0 - self.ef
        knots = np.array([0.0, 0.10, 0.30, 0.35, 0.45, 0.55, 0.80, 0.90, 1.0])
        # fast ejection, end-systole, rapid filling, diastasis, atrial kick
        frac = np.array([0.0, 0.40, 0.97, 1.0, 0.62, 0.22, 0.16, 0.02, 0.0])
        values = 1.0 - frac * (1.0 - es)
        # monotone cubic between the knots (no overshoot past ED or ES), with the
        # knots wrapped once on each side so that the curve is smooth at phi = 0
        curve = PchipInterpolator(
            np.concatenate((knots[-3:-1] - 1.0, knots, knots[1:3] + 1.0)),
            np.concatenate((values[-3:-1], values, values[1:3])),
        )
        p = np.mod(np.asarray(phase, dtype=np.float64), 1.0)
        return np.asarray(curve(p))

    def contraction(self, phase: Any) -> FloatArray:
        """``e = (1 - v) / ef`` in ``[0, 1]``."""
        return np.asarray((1.0 - self.volume_fraction(phase)) / self.ef)

    def shape_at(self, phase: float) -> dict[str, float]:
        """Semi-axes, base plane and axial shift of cavity and epicardium."""
        v = float(self.volume_fraction(phase))
        e = float(self.contraction(phase))
        s = 1.0 - self.shortening * e
        c0 = self.long_axis
        a0 = math.sqrt(self.edv_ml * 1e3 / (math.pi * c0 * _cap_factor(_BETA)))
        c = c0 * s
        a = math.sqrt(self.edv_ml * 1e3 * v / (math.pi * c * _cap_factor(_BETA)))
        wall = self.thickness * (1.0 + self.thickening * e)
        a_epi = a + wall
        c_epi = c + self.thickness * (1.0 + self.thickening * e)
        c_epi0 = c0 + self.thickness
        # the epicardial apex back to -c_epi0, then up by the apex recession
        shift = c_epi - c_epi0 + self.apex_recession * e
        return {
            "a": a,
            "c": c,
            "a_epi": a_epi,
            "c_epi": c_epi,
            "z_base": _BETA * c,
            "shift": shift,
            "a0": a0,
            "e": e,
            "v": v,
        }

    def breathing_offset(self, time: float) -> FloatArray:
        """The rigid breathing shift (mm) at a time (s)."""
        direction = np.array([0.3, 0.2, 0.93]) / np.linalg.norm([0.3, 0.2, 0.93])
        angle = 2.0 * np.pi * time / self.breathing_period_s
        return np.asarray(self.breathing * np.sin(angle) * direction)

    def material_coordinates(
        self, xyz: FloatArray, phase: float
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(lam, height, psi)`` of world points in the wall.

        The inverse of :meth:`material_points`; points off the wall get
        clipped values.
        """
        g = self.shape_at(phase)
        x, y, z = xyz[..., 0], xyz[..., 1], xyz[..., 2] - g["shift"]
        rho = np.hypot(x, y)
        lo = np.zeros(x.shape)
        hi = np.ones(x.shape)
        for _ in range(30):  # the ellipsoid through the point: bisection in lam
            mid = 0.5 * (lo + hi)
            a_l = g["a"] + mid * (g["a_epi"] - g["a"])
            c_l = g["c"] + mid * (g["c_epi"] - g["c"])
            outside = (rho / a_l) ** 2 + (z / c_l) ** 2 > 1.0
            lo = np.where(outside, mid, lo)
            hi = np.where(outside, hi, mid)
        lam = 0.5 * (lo + hi)
        a_l = g["a"] + lam * (g["a_epi"] - g["a"])
        c_l = g["c"] + lam * (g["c_epi"] - g["c"])
        u = np.arctan2(rho / a_l, -z / c_l)
        u_base = np.arccos(np.clip(-g["z_base"] / c_l, -1.0, 1.0))
        height = np.clip(u / u_base, 0.0, 1.0)
        theta = np.deg2rad(self.twist) * g["e"] * (0.5 - height)
        psi = np.mod(np.arctan2(y, x) - theta, 2.0 * np.pi)
        return lam, height, psi

    def material_points(
        self, lam: Any, height: Any, psi: Any, phase: float
    ) -> FloatArray:
        """Positions (mm) of material points at one phase, shape ``(..., 3)``.

        ``lam`` in [0, 1] (endocardium to epicardium), ``height`` in [0, 1]
        (apex to base), ``psi`` an angle (rad); broadcast together.
        """
        g = self.shape_at(phase)
        lam, height, psi = np.broadcast_arrays(
            np.asarray(lam, float), np.asarray(height, float), np.asarray(psi, float)
        )
        a_l = g["a"] + lam * (g["a_epi"] - g["a"])
        c_l = g["c"] + lam * (g["c_epi"] - g["c"])
        u_base = np.arccos(np.clip(-g["z_base"] / c_l, -1.0, 1.0))
        u = height * u_base
        theta = np.deg2rad(self.twist) * g["e"] * (0.5 - height)
        r = a_l * np.sin(u)
        return np.stack(
            [
                r * np.cos(psi + theta),
                r * np.sin(psi + theta),
                -c_l * np.cos(u) + g["shift"],
            ],
            axis=-1,
        )

    def cavity_boundary(
        self, phase: float, *, n_height: int = 300, n_angle: int = 400
    ) -> FloatArray:
        """Points ``(M, 3)`` (mm) densely on the closed cavity boundary at a phase.

        The endocardial wall (a ``n_height x n_angle`` grid of material points)
        and the base disc that closes it, spaced alike; for measuring the
        distance from a tracked closed surface to the true one.
        """
        nh = as_count("n_height", n_height, low=2)
        na = as_count("n_angle", n_angle, low=3)
        h = np.linspace(0.0, 1.0, nh)[:, None]
        psi = np.linspace(0.0, 2 * np.pi, na, endpoint=False)[None, :]
        wall = self.material_points(0.0, h, psi, phase).reshape(-1, 3)
        rim = self.material_points(0.0, 1.0, psi[0], phase)  # (na, 3)
        centre = np.array([0.0, 0.0, rim[0, 2]])
        radius = float(np.linalg.norm(rim[0, :2]))
        step = 2 * np.pi * radius / na
        s = np.linspace(0.0, 1.0, max(2, round(radius / step) + 1))[:-1, None, None]
        disc = (centre + s * (rim[None] - centre)).reshape(-1, 3)
        return np.asarray(np.vstack([wall, disc]))

    def labels(
        self,
        xyz: FloatArray,
        phase: float,
        *,
        texture: Callable[[FloatArray, FloatArray, FloatArray], FloatArray]
        | None = None,
        blood_texture: FloatArray | None = None,
    ) -> FloatArray:
        """Intensities (blood, myocardium, background) at world points ``(..., 3)``.

        ``texture(lam, height, psi)`` multiplies the myocardium's intensity
        (material speckle) and ``blood_texture`` (shaped like the points) the
        blood's.
        """
        g = self.shape_at(phase)
        x, y, z = xyz[..., 0], xyz[..., 1], xyz[..., 2] - g["shift"]
        rho2 = x * x + y * y
        below = z <= g["z_base"]
        cavity = below & (rho2 / g["a"] ** 2 + z * z / g["c"] ** 2 <= 1.0)
        wall = (
            below & (rho2 / g["a_epi"] ** 2 + z * z / g["c_epi"] ** 2 <= 1.0) & ~cavity
        )
        atrium = np.zeros(x.shape, dtype=bool)
        atrial_wall = np.zeros(x.shape, dtype=bool)
        if self.atrium:
            # the left atrium above the base plane, its blood continuous with the
            # cavity's through the mitral orifice, and the aortic outflow tract
            r_base = g["a"] * math.sqrt(max(1.0 - _BETA**2, 0.0))
            la_c, la_a = 24.0, 0.95 * r_base
            zc = g["z_base"] + la_c - 2.0
            la = (rho2 / la_a**2 + ((z - zc) / la_c) ** 2 <= 1.0) & ~below
            la_outer = (
                rho2 / (la_a + 2.5) ** 2 + ((z - zc) / (la_c + 2.5)) ** 2 <= 1.0
            ) & ~below
            ax, ay = 0.45 * r_base, 0.0
            outflow = (
                ((x - ax) ** 2 + (y - ay) ** 2 <= 10.0**2)
                & (z > g["z_base"] - 6.0)
                & (z < g["z_base"] + 40.0)
                & (rho2 <= g["a"] ** 2)
            )
            atrium = la | (outflow & ~wall)
            atrial_wall = la_outer & ~atrium
            wall = wall & ~(outflow & (z > g["z_base"] - 6.0))
        papillary = np.zeros(x.shape, dtype=bool)
        if self.papillary:
            for angle in (0.55, -0.55):
                root = self.material_points(0.0, 0.4, angle, phase)
                tip = self.material_points(0.0, 0.62, angle, phase)
                inward = -np.array([math.cos(angle), math.sin(angle), 0.0])
                root = root + 2.0 * inward - np.array([0.0, 0.0, g["shift"]])
                tip = tip + 6.0 * inward - np.array([0.0, 0.0, g["shift"]])
                d = tip - root
                rel = np.stack([x, y, z], -1) - root
                s_ = np.clip(rel @ d / float(d @ d), 0.0, 1.0)
                near = np.linalg.norm(rel - s_[..., None] * d, axis=-1) <= 3.5
                papillary |= near & cavity
        # right ventricle: an ellipsoid beside the septum, shrinking with contraction
        k = 1.0 - 0.3 * g["e"]
        rv_c = np.array([-(g["a_epi"] + 14.0 * k), 0.0, -8.0])
        rv = ((x - rv_c[0]) / (14.0 * k)) ** 2 + ((y - rv_c[1]) / (26.0 * k)) ** 2 + (
            (z - rv_c[2]) / (34.0 * k)
        ) ** 2 <= 1.0
        out = np.full(x.shape, _BACKGROUND)
        out[rv & ~wall] = _BLOOD
        out[atrial_wall] = _MYO
        out[wall] = _MYO
        out[cavity | atrium] = _BLOOD
        out[papillary] = _MYO
        if texture is not None and wall.any():
            lam, height, psi = self.material_coordinates(xyz[wall], phase)
            out[wall] = out[wall] * texture(lam, height, psi)
        if blood_texture is not None:
            blood = out == _BLOOD
            out[blood] = out[blood] * blood_texture[blood]
        return out

    def cavity_mask(self, xyz: FloatArray, phase: float) -> Any:
        """Boolean cavity mask at world points ``(..., 3)``."""
        g = self.shape_at(phase)
        x, y, z = xyz[..., 0], xyz[..., 1], xyz[..., 2] - g["shift"]
        return (z <= g["z_base"]) & (
            (x * x + y * y) / g["a"] ** 2 + z * z / g["c"] ** 2 <= 1.0
        )


@dataclass(frozen=True, eq=False)
class HeartTruth:
    """Ground truth of a phantom sequence (mm, mL, seconds).

    Attributes
    ----------
    times : ndarray, shape (T,)
    volumes_ml : ndarray, shape (T,)
        Exact cavity volume per frame.
    endocardium, epicardium : ndarray, shape (T, n_height, n_angle, 3)
        Material points on the two surfaces (the same points in every frame).
    trajectories : ndarray, shape (T, n_points, 3)
        Random material points in the wall.
    wall_thickness : ndarray, shape (T,)
        Wall thickness at mid-height.
    long_axis_length : ndarray, shape (T,)
        Cavity length from apex to base plane.
    offsets : ndarray, shape (T, 3), or None
        The rigid breathing shift of each frame (mm), in every point above.
    """

    times: FloatArray
    volumes_ml: FloatArray
    endocardium: FloatArray
    epicardium: FloatArray
    trajectories: FloatArray
    wall_thickness: FloatArray
    long_axis_length: FloatArray
    offsets: FloatArray | None = None
    params: dict[str, float] = field(default_factory=dict)

    def cavity_boundary(self, phantom: HeartPhantom, t: int) -> FloatArray:
        """Points on the true cavity boundary of frame ``t`` (mm, breathing in)."""
        frames = len(self.times)
        points = phantom.cavity_boundary(t / frames)
        return points if self.offsets is None else points + self.offsets[t]

    def as_arrays(self) -> dict[str, Any]:
        """The truth as a flat dict of arrays (for ``.npz`` files)."""
        out: dict[str, Any] = {
            k: getattr(self, k)
            for k in (
                "times",
                "volumes_ml",
                "endocardium",
                "epicardium",
                "trajectories",
                "wall_thickness",
                "long_axis_length",
            )
        }
        out.update({f"param_{k}": np.asarray(v) for k, v in self.params.items()})
        return out


def _rayleigh(shape: tuple[int, ...], amount: float, gen: np.random.Generator) -> Any:
    """``(1 - amount) + amount * R``, ``R`` Rayleigh with mean 1 (speckle)."""
    r = gen.rayleigh(1.0 / math.sqrt(math.pi / 2.0), shape)
    return (1.0 - amount) + amount * r


TAG_T1_S = 0.8
"""T1 (s) with which the tags' contrast fades over the cycle."""


def _tag_texture(
    heart: HeartPhantom, time_s: float
) -> Callable[[FloatArray, FloatArray, FloatArray], FloatArray]:
    """SPAMM tags: ``cos^2`` lines along x and y at the end-diastolic positions.

    Multiplies the myocardium by ``1 - f (1 - m)`` with ``m`` the grid
    (``cos^2(pi x0 / s) cos^2(pi y0 / s)``, dark lines where either is 0)
    and ``f = exp(-t / T1)`` the tags' fading contrast.
    """
    fade = math.exp(-time_s / TAG_T1_S)
    spacing = heart.tags

    def texture(lam: FloatArray, height: FloatArray, psi: FloatArray) -> FloatArray:
        x0 = heart.material_points(lam, height, psi, 0.0)
        grid = (np.cos(np.pi * x0[..., 0] / spacing) ** 2) * (
            np.cos(np.pi * x0[..., 1] / spacing) ** 2
        )
        return np.asarray(1.0 - fade * (1.0 - grid))

    return texture


def _both(
    first: Callable[..., FloatArray] | None, second: Callable[..., FloatArray] | None
) -> Callable[..., FloatArray] | None:
    """The product of two wall textures (either may be None)."""
    if first is None or second is None:
        return first or second

    def texture(*coords: FloatArray) -> FloatArray:
        return np.asarray(first(*coords) * second(*coords))

    return texture


def _material_texture(
    amount: float, gen: np.random.Generator
) -> Callable[[FloatArray, FloatArray, FloatArray], FloatArray]:
    """A speckle texture attached to the wall's material coordinates.

    Rayleigh samples on a grid of (depth, height, angle) about a millimetre
    apart on the default ventricle, interpolated (so the grain moves, thickens
    and twists with the wall).
    """
    grid = _rayleigh((4, 32, 96), amount, gen)

    def texture(lam: FloatArray, height: FloatArray, psi: FloatArray) -> FloatArray:
        coords = np.stack(
            [
                np.clip(lam, 0.0, 1.0) * (grid.shape[0] - 1),
                np.clip(height, 0.0, 1.0) * (grid.shape[1] - 1),
                psi / (2.0 * np.pi) * grid.shape[2],
            ]
        )
        return np.asarray(
            scipy.ndimage.map_coordinates(grid, coords, order=1, mode="grid-wrap")
        )

    return texture


def heart_phantom(
    *,
    frames: int = 20,
    size: int = 96,
    spacing: Any = None,
    noise: float = 0.05,
    blur: float = 0.6,
    supersample: int = 2,
    rng: np.random.Generator | int | None = 0,
    params: HeartPhantom | None = None,
    grid: tuple[int, int] = (24, 48),
    n_points: int = 500,
    on_frame: Callable[[int, FloatArray], None] | None = None,
) -> tuple[FloatArray, FloatArray, Any, HeartTruth]:
    """Generate the beating-heart sequence, its first-frame cavity mask and the truth.

    Parameters
    ----------
    frames : int, default 20
        Frames over one cardiac cycle (end-diastole first).
    size : int, default 96
        Voxels along x and y (and along z for isotropic spacing); the field
        of view is 144 mm in each direction.
    spacing : sequence of 3 floats, optional
        Voxel size (mm), for instance ``(1.5, 1.5, 3.0)``; default isotropic
        ``144 / size``. The number of voxels per axis is ``144 / spacing``.
    noise : float, default 0.05
        Rician noise level (standard deviation of each Gaussian part).
    blur : float, default 0.6
        Gaussian blur in voxels (point-spread function).
    supersample : int, default 2
        Sub-voxel points per axis for partial volume.
    rng : numpy.random.Generator, int or None
        Noise and material-point seed.
    params : HeartPhantom, optional
        Kinematic parameters (defaults: EDV 120 mL, EF 60 %, ...).
    grid : (int, int)
        Material points of the true surfaces: heights x angles.
    n_points : int
        Random material points in the wall.
    on_frame : callable, optional
        ``on_frame(t, image)`` after each frame (progress, streaming writes);
        frames are built one at a time.

    Returns
    -------
    images : ndarray of float32, shape (X, Y, Z, T)
        The sequence (nibabel's axis order).
    affine : ndarray, shape (4, 4)
        Voxel to world (mm) transform, the same for every frame.
    mask0 : ndarray of uint8, shape (X, Y, Z)
        The cavity at the first frame (voxel centre inside).
    truth : HeartTruth
        The ground truth.
    """
    t_count = as_count("frames", frames, low=2)
    p = params if params is not None else HeartPhantom()
    fov = 144.0
    if spacing is None:
        n = as_count("size", size, low=8)
        h = np.full(3, fov / n)
    else:
        h = np.array([as_positive(f"spacing[{i}]", v) for i, v in enumerate(spacing)])
        if h.shape != (3,):
            raise InputError(f"spacing={spacing!r} must have 3 values (mm)")
    dims = np.maximum(8, np.rint(fov / h).astype(int))
    voxels = math.prod(int(d) for d in dims)  # Python ints: no overflow
    # the sequence (float32 per frame), the voxel centres and two float64 buffers
    check_fits_in_memory(
        voxels * (4 * t_count + 24 + 16 + 16),
        f"a {'x'.join(str(int(d)) for d in dims)} phantom of {t_count} frames",
        "use a smaller --size, larger --spacing or fewer --frames",
    )
    noise_sd = as_non_negative("noise", noise)
    if noise_sd > 1e6:  # relative to intensities of order 1; beyond: float overflow
        raise InputError(f"noise={noise!r} must be at most 1e6 (intensities are ~1)")
    blur_sd = as_non_negative("blur", blur)
    ss = as_count("supersample", supersample)
    gen = np.random.default_rng(rng)
    origin = -0.5 * (dims - 1) * h + np.array([-12.0, 0.0, -14.0])  # centre on LV + RV
    affine = np.eye(4)
    affine[:3, :3] = np.diag(h)
    affine[:3, 3] = origin
    # sub-voxel offsets (in voxels) for partial volume
    sub = (np.arange(ss) + 0.5) / ss - 0.5
    offsets = np.stack(np.meshgrid(sub, sub, sub, indexing="ij"), -1).reshape(-1, 3)
    axes = [origin[a] + h[a] * np.arange(dims[a]) for a in range(3)]
    centres = np.stack(np.meshgrid(*axes, indexing="ij"), -1)  # (X, Y, Z, 3) mm
    images = np.empty((*dims, t_count), dtype=np.float32)
    times = np.arange(t_count) * p.period_s / t_count
    phases = np.arange(t_count) / t_count
    texture = _material_texture(p.speckle, gen) if p.speckle > 0 else None
    shifts = np.array([p.breathing_offset(float(tt)) for tt in times])
    for t, phase in enumerate(phases):
        acc = np.zeros(tuple(dims))
        blood = _rayleigh(tuple(dims), p.speckle, gen) if p.speckle > 0 else None
        tags = _tag_texture(p, float(times[t])) if p.tags > 0 else None
        for off in offsets:
            acc += p.labels(
                centres + off * h - shifts[t],
                phase,
                texture=_both(texture, tags),
                blood_texture=blood,
            )
        img = acc / len(offsets)
        if blur_sd > 0:
            img = scipy.ndimage.gaussian_filter(img, blur_sd)
        if noise_sd > 0:
            n1 = gen.normal(0.0, noise_sd, img.shape)
            n2 = gen.normal(0.0, noise_sd, img.shape)
            img = np.sqrt((img + n1) ** 2 + n2**2)
        images[..., t] = img.astype(np.float32)
        if on_frame is not None:
            on_frame(t, images[..., t])
    mask0 = p.cavity_mask(centres - shifts[0], 0.0).astype(np.uint8)
    nh, na = grid
    hh = np.linspace(0.0, 1.0, nh)[:, None]
    psi = np.linspace(0.0, 2 * np.pi, na, endpoint=False)[None, :]
    lam_r = gen.uniform(0.0, 1.0, n_points)
    h_r = gen.uniform(0.05, 1.0, n_points)
    psi_r = gen.uniform(0.0, 2 * np.pi, n_points)
    endo, epi, traj, thick, length, vols = [], [], [], [], [], []
    for t, phase in enumerate(phases):
        endo.append(p.material_points(0.0, hh, psi, phase) + shifts[t])
        epi.append(p.material_points(1.0, hh, psi, phase) + shifts[t])
        traj.append(p.material_points(lam_r, h_r, psi_r, phase) + shifts[t])
        g = p.shape_at(phase)
        thick.append(g["a_epi"] - g["a"])
        length.append(g["c"] + g["z_base"])
        vols.append(p.edv_ml * g["v"])
    truth = HeartTruth(
        times=times,
        volumes_ml=np.array(vols),
        endocardium=np.array(endo),
        epicardium=np.array(epi),
        trajectories=np.array(traj),
        wall_thickness=np.array(thick),
        long_axis_length=np.array(length),
        offsets=shifts,
        params={
            "edv_ml": p.edv_ml,
            "ef": p.ef,
            "thickness": p.thickness,
            "thickening": p.thickening,
            "shortening": p.shortening,
            "twist": p.twist,
            "noise": noise_sd,
            "blur": blur_sd,
        },
    )
    return images, affine, mask0, truth


@dataclass(frozen=True)
class CohortSubject:
    """One subject of a phantom cohort: the heart and how it is imaged.

    Attributes
    ----------
    id : str
        ``"subject-001"``, ...
    params : HeartPhantom
        The heart (EDV, EF, wall, twist, anatomy).
    spacing : (float, float, float)
        Voxel size (mm); the field of view is 144 mm.
    frames : int
        Frames over the cycle.
    noise : float
        Rician noise level.
    valve_plane : bool
        The subject has the realistic anatomy (an atrium continuous with the
        cavity): its tracking should carry the valve plane.
    """

    id: str
    params: HeartPhantom
    spacing: tuple[float, float, float]
    frames: int
    noise: float
    valve_plane: bool


def draw_cohort(
    n: int,
    *,
    size: int = 48,
    frames: int = 12,
    rng: np.random.Generator | int | None = 0,
    realistic_every: int = 6,
) -> list[CohortSubject]:
    """Draw ``n`` varied phantom subjects.

    EF and EDV are stratified (each of ``n`` equal bins of EF 30-70 % and EDV
    80-200 mL holds one subject, in independent random orders) so that
    small cohorts span the range; the long axis grows as ``EDV^(1/3)``
    (times 0.92-1.08). Long-axis shortening, wall thickening and twist fall
    with EF as they do in patients (mitral annular excursion, thickening and
    torsion are reduced in a failing ventricle), each with its own scatter:
    with ``e = (EF - 30 %) / 40 %``, shortening ``8 + 10 e`` % (+-2),
    thickening ``25 + 30 e`` % (+-5), twist ``6 + 10 e`` degrees (+-3). Wall
    thickness 7-12 mm, period 0.6-1.1 s, noise 0.02-0.08, isotropic voxels
    of ``144 / size`` mm times 0.85-1.2 (the second of every three subjects
    with slices 1.5 times thicker), ``frames - 2`` to ``frames + 4`` frames;
    every ``realistic_every``-th subject has the realistic anatomy (atrium,
    aortic outflow, papillary muscles).

    Parameters
    ----------
    n : int
        Subjects, 1 or more.
    size : int, default 48
        Typical voxels per axis.
    frames : int, default 12
        Typical frames per cycle (4 or more).
    rng : numpy.random.Generator, int or None
        Seed.
    realistic_every : int, default 6
        0: no realistic anatomy.

    Returns
    -------
    list of CohortSubject
    """
    count = as_count("n", n)
    base = as_count("size", size, low=16)
    t0 = as_count("frames", frames, low=4)
    if realistic_every < 0:
        raise InputError(f"realistic_every={realistic_every!r} must be 0 or more")
    gen = np.random.default_rng(rng)

    def stratified(lo: float, hi: float) -> FloatArray:
        u = (gen.permutation(count) + gen.uniform(0.05, 0.95, count)) / count
        return lo + (hi - lo) * u

    ef, edv = stratified(0.30, 0.70), stratified(80.0, 200.0)
    subjects = []
    for i in range(count):
        h = 144.0 / base * gen.uniform(0.85, 1.2)
        spacing = (h, h, h * (1.5 if i % 3 == 1 else 1.0))
        realistic = realistic_every > 0 and i % realistic_every == realistic_every - 1
        e = (ef[i] - 0.30) / 0.40
        params = HeartPhantom(
            edv_ml=float(edv[i]),
            ef=float(ef[i]),
            thickness=float(gen.uniform(7.0, 12.0)),
            thickening=float(0.25 + 0.30 * e + gen.uniform(-0.05, 0.05)),
            shortening=float(0.08 + 0.10 * e + gen.uniform(-0.02, 0.02)),
            twist=float(6.0 + 10.0 * e + gen.uniform(-3.0, 3.0)),
            long_axis=float(
                45.0 * (edv[i] / 120.0) ** (1 / 3) * gen.uniform(0.92, 1.08)
            ),
            period_s=float(gen.uniform(0.6, 1.1)),
            atrium=realistic,
            papillary=realistic,
        )
        subjects.append(
            CohortSubject(
                id=f"subject-{i + 1:03d}",
                params=params,
                spacing=tuple(float(v) for v in spacing),  # type: ignore[arg-type]
                frames=max(4, int(t0 + gen.integers(-2, 5))),
                noise=float(gen.uniform(0.02, 0.08)),
                valve_plane=realistic,
            )
        )
    return subjects
