"""The tracking pipeline: image forces around the surface, then the modal fit.

One frame costs a 3D Canny (:func:`~modalmotion.imaging.edges.canny_edges`),
a nearest-edge map (:func:`~modalmotion.imaging.edges.edge_map`) and the
modal fit (:func:`~modalmotion.imaging.fit.fit_surface`). The forces are only
needed near the surface, so by default both are computed on the box around
the current surface grown by ``margin`` mm (the crop keeps its own affine, so
everything stays in world mm); ``margin=None`` uses the whole frame.
Hysteresis thresholds are fractions of the largest gradient in that box.
"""

from __future__ import annotations

import functools
import math
import os
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np
import scipy.fft
import scipy.ndimage

from modalmotion._typing import FloatArray
from modalmotion.core import ModeSet
from modalmotion.core._validate import as_count, as_non_negative, as_positive
from modalmotion.errors import InputError
from modalmotion.imaging._sampling import (
    smooth_frame,
    subdivide_thick_axes,
    to_voxels,
)
from modalmotion.imaging.appearance import (
    appearance_map,
    node_patches,
    search_windows,
    window_geometry,
)
from modalmotion.imaging.base import BaseProfile, base_term, learn_base
from modalmotion.imaging.edges import (
    EdgeMap,
    _canny_edge_map,
    _smoothed_and_gradient,
    _spacing,
    boundary_fraction,
)
from modalmotion.imaging.fit import (
    DeformableShape,
    FitResult,
    ForceTerm,
    fit_surface,
    stiff_lattice,
    supported_nodes,
)
from modalmotion.imaging.quality import (
    FrameQuality,
    band_measures,
    base_reversal,
    frame_quality,
    self_intersects,
    wrong_side_fraction,
)
from modalmotion.imaging.region import RegionModel, learn_region

__all__ = [
    "PRESETS",
    "TrackedFrame",
    "TrackingSettings",
    "auto_preset",
    "crop_box",
    "edge_sigma",
    "halve",
    "image_forces",
    "refit_levels",
    "track",
]


@dataclass(frozen=True)
class TrackingSettings:
    """Parameters of the tracking pipeline (defaults used by the CLI).

    Attributes
    ----------
    n_modes : int
        Modes ``p`` of the surface lattice.
    stiffness : float
        Spring stiffness relative to the image-force weight.
    sigma : float
        Edge smoothing in voxels: along an axis of longer voxels, half a
        slice times ``sigma``, within ``sigma`` finest voxels and ``sigma``
        of its own (:func:`edge_sigma`).
    sigma_mm : float or None
        Edge smoothing in mm in place of ``sigma``: ``sigma`` becomes
        ``sigma_mm`` over the sequence's finest voxel side (of the axes of
        more than one voxel), at least :data:`MIN_SIGMA_FROM_MM` voxels, when
        tracking starts (:meth:`voxel_sigma`), so that the same anatomy is
        smoothed alike at any pixel size. None (the default): ``sigma``
        voxels. The echo preset: 0.5 mm, since speckle and the endocardium
        have sizes in mm, not pixels. Measured on the real clip averaged
        over 2 x 2 to 4 x 4 pixels (1.02-2.04 mm, four draws each,
        ``bench_echo.pixel_rows``): min Dice 0.79-0.85 -> 0.87-0.89 against
        the manual contours, the largest area error 18-38 -> 10-16 %; as
        read, within the clip's noise floor (``docs/tracking.md``).
        Changing ``sigma`` alone through :meth:`preset` or :meth:`with_`
        turns it off.
    low, high : float
        Hysteresis thresholds (fractions of the largest gradient).
    margin : float or None
        Crop the image to the surface's box grown by this (mm); None: whole frame.
    max_aspect : float or None
        Largest ratio of a voxel's sides the forces see (default 2): a frame
        whose voxels are longer along an axis (a cine MR short-axis stack,
        8-10 mm slices of 1.2-1.5 mm pixels) is interpolated linearly along
        it, the crop alone, its slices kept
        (:func:`~modalmotion.imaging._sampling.subdivide_thick_axes`);
        None: as given. Measured (``docs/tracking.md``): on 1.2 x 1.2 x 10
        mm voxels the worst frame's mean node distance 6.2 -> 1.5 mm.
    metric : {"point", "plane"}
        Image force (see :meth:`~modalmotion.imaging.edges.EdgeMap.force`).
    polarity : {"any", "along", "against", "auto"}
        Edge polarity filter (see :meth:`~modalmotion.imaging.edges.EdgeMap.force`):
        every edge, or only those whose gradient points along (or against)
        the outward normal. ``"auto"`` learns it on the first frame from the
        given shape (:attr:`~modalmotion.imaging.region.RegionModel.polarity`:
        ``"along"`` for a darker inside, ``"against"`` for a brighter one,
        ``"any"`` when the two sides do not differ);
        :attr:`TrackedFrame.polarity` says which was used. A dark blood pool
        in echo lies among speckle edges of both kinds: inside the cavity a
        bright fleck's rim darkens outward where the endocardium brightens
        (the echo preset learns it; measured in ``docs/tracking.md``).
    levels : int
        Resolution levels. 1 (the default) fits the full image only. With 2
        each frame is first fitted on the image halved along every axis of 16
        voxels or more (forces with the same ``sigma`` in coarse voxels, so
        twice the smoothing), then on the full image from that result: for
        sequences with few frames per cycle, whose large motion between
        frames takes the surface past the nearest wrong edge (the heart
        phantom at 5 frames a cycle: worst frame 0.18 voxel with 2 levels,
        1.3 with 1), at about twice the time per frame; the coarse level needs
        voxels of about 2 mm or less (at 3 mm it fails: 6 mm coarse voxels).
        3 and 4 halve again. At one level a frame that is flagged or whose
        edge distance jumps is fitted again from :func:`refit_levels` levels
        (coarsest voxels near 6 mm) unless block matching is on, and a 3D
        frame still flagged then once more from one level coarser.
    appearance : float
        Weight of the appearance term (each node's patch matched against the
        previous frame, :mod:`~modalmotion.imaging.appearance`) relative to
        the edge force; 0 (the default, for now) tracks by edges alone. On
        the real echo clip edges alone lose the ventricle in two beats (41 of
        113 frames flagged) where ``appearance=1`` keeps it (6 flagged); on
        the isotropic phantom both are within 0.18 voxel (at 1.5-3x the
        time), but on 2.25 x 2.25 x 4.5 mm voxels the term costs volume
        accuracy (one frame 6.05 % low against < 6 % with edges alone), so
        it is not yet the default.
    patch_radius : float
        Radius (mm) of the appearance patches.
    patch_offset : float
        Patch centres this far (mm) along the outward normals from the nodes
        (into the wall: its speckle moves with the tissue, the blood's does
        not); 0 centres them on the nodes.
    fit_first : bool
        Fit the first frame too (the default: the mask's outline moves to the
        image's edges), or take the outline of the given mask or contour as
        the first frame's result (a segmentation drawn by hand is the
        reference; edges of a real image pull it astray).
    region : float
        Weight of the region term (where the inside's intensity, learned on
        the first frame, turns into the wall's along each normal,
        :mod:`~modalmotion.imaging.region`; learned at the nodes the image
        supports, not beyond a carried valve plane); 0 (the default) leaves
        it out.
    region_reach : float
        Half-length (mm) of the profiles it searches.
    matching : float
        Weight of the block-matching term (each node's patch found in a
        window of ``search`` mm of the current frame,
        :func:`~modalmotion.imaging.appearance.block_match`); 0 leaves it out.
    search : float
        Half-width (mm) of the block-matching window: the largest motion of
        a node from one frame to the next that the search reaches.
    predict : bool
        Centre each block-matching window on the node's position predicted
        from its last displacement, ``x_{t-1} + (x_{t-1} - x_{t-2})``, and
        search half of ``search`` around it (the prediction's error, a change
        of velocity, is what the window must cover; at least
        :data:`PREDICTED_REACH` voxels; the second frame, with no
        displacement yet, searches the whole ``search``). Off by default.
        Measured (``docs/changelog.md``): a 128^3 frame with all four
        terms 0.81-0.86x the time. Before block matches peaking on their
        window's border stopped pulling, the windows on the nodes also lost
        a receding apex at 10 frames a cycle that the prediction kept up
        with; since then both keep up (worst frame 0.28 voxel, EF 59 against
        58). On the speckled phantom (block matching alone, before that
        rule) faces folded at 5 of 10 frames (flagged) where they did not
        without it; on the real echo clip, from every traced start, Dice is
        lower (mean 0.860 against 0.879).
    anchor : float
        Weight of the first frame's patches matched around the latest nodes
        (only matches with a correlation over 0.6 pull): at the same phase of
        a later beat the tissue looks as it did, and the anchor pulls the
        nodes back where they were, against the drift of frame-to-frame
        tracking; 0 leaves it out.
    base : float
        Weight of the base term (:mod:`~modalmotion.imaging.base`): on a
        surface whose valve plane is carried (``support`` 0), the ring of
        nodes around it held, along the long axis, at the height where the
        wall just outside ends, found each frame by matching that band's
        profile along the axis against the first frame's. No edge marks a
        base whose blood goes on into the atrium, and without it the nodes
        next to the cap slid up the atrium's wall in systole (measured on 81
        carried-valve phantom variants: ``bench_tracking.base_rows``). 0
        leaves it out; a shape without carried nodes, or a first frame
        without a wall end near its annulus, gets no term whatever the
        weight.
    free_scale : bool
        Measure the model's elastic energy from the reference scaled to the
        current size (:func:`~modalmotion.imaging.fit.fit_surface`): a
        uniform contraction or filling costs nothing, only changes of shape
        do. Off by default; the echo preset turns it on (its stiffness 3,
        ten times the default's, held the contour near the first frame's
        size). Measured on the real clip (``benchmarks/bench_echo.py``): from
        every traced start mean Dice 0.879 -> 0.887, mean area error 14.3 ->
        11.5 %; on the echo phantom unchanged within 0.003 Dice. Not for 3D
        surfaces with a carried valve plane at the default stiffness: on
        the unseen phantom variants the carried base drifts (worst frame
        0.20-0.30 -> 0.55-0.87 voxel).
    tol : float
        Stop a frame's Gauss-Newton steps when the RMS nodal change is below
        this (mm): 0.01 (the library's :func:`~modalmotion.imaging.fit.fit_surface`
        takes 1e-3). Measured side by side against 1e-3 on the phantoms
        (96^3 defaults, 2x noise, 1.5 x 1.5 x 3 mm, the realistic-anatomy
        rows): every worst-frame distance within 0.004 voxel and EF within
        0.01 point, at 25-35 % less time a frame (128^3 with all four terms:
        23 steps a frame -> 4).
    threads : int or None
        Threads a frame may use: the block matching runs beside the edge map
        (they are independent), its transforms use ``scipy.fft``'s workers
        (one fewer than ``threads``: the calling thread works beside them),
        and each Gauss-Newton step evaluates the edge force beside the other
        terms on shapes of :data:`~modalmotion.imaging.fit.BESIDE_NODES`
        nodes or more (``fit_surface(workers=...)``). None (the default):
        the cores this process may run on; 1: everything in the calling
        thread (``batch`` gives each Dask worker one). The tracked nodes do
        not depend on it (a test).
    relaxation, model, max_iterations
        See :func:`~modalmotion.imaging.fit.fit_surface` (``model="nodal"``:
        the nodal model, every node free, for comparison).
    """

    n_modes: int = 60
    stiffness: float = 0.3
    sigma: float = 1.0
    sigma_mm: float | None = None
    low: float = 0.1
    high: float = 0.25
    margin: float | None = 15.0
    max_aspect: float | None = 2.0
    metric: Literal["point", "plane"] = "plane"
    polarity: Literal["any", "along", "against", "auto"] = "any"
    relaxation: float = 0.01
    model: Literal["modal", "nodal"] = "modal"
    levels: int = 1
    appearance: float = 0.0
    patch_radius: float = 4.0
    patch_offset: float = 0.0
    fit_first: bool = True
    region: float = 0.0
    region_reach: float = 5.0
    matching: float = 0.0
    search: float = 6.0
    predict: bool = False
    anchor: float = 0.0
    base: float = 1.0
    free_scale: bool = False
    max_iterations: int = 200
    tol: float = 0.01
    threads: int | None = None

    def __post_init__(self) -> None:
        """Validate."""
        as_count("n_modes", self.n_modes)
        as_non_negative("stiffness", self.stiffness)
        if as_positive("sigma", self.sigma) < MIN_SIGMA:  # 1e-300: 1 / 0 in the kernel
            raise InputError(
                f"sigma={self.sigma:g} voxels is below {MIN_SIGMA}: a Gaussian that "
                f"narrow has no derivative, so no edges; give {MIN_SIGMA} or more (1 "
                "is the default)"
            )
        if self.sigma_mm is not None:
            _within_a_metre("sigma_mm", as_positive("sigma_mm", self.sigma_mm))
        as_count("levels", self.levels, high=4)
        for name in ("appearance", "region", "matching", "anchor", "base"):
            weight = as_non_negative(name, getattr(self, name))
            if weight > MAX_WEIGHT:  # 1e308 overflowed the fit's normal equations
                raise InputError(
                    f"{name}={weight:g} is a weight relative to the edges' 1; give "
                    f"0 to {MAX_WEIGHT:g}"
                )
        for name in ("patch_radius", "region_reach", "search"):
            mm = as_positive(name, getattr(self, name))
            _within_a_metre(name, mm)
            if mm < MIN_REACH:  # 1e-300 overflowed the patches' Gaussian weights
                raise InputError(
                    f"{name}={mm:g} mm is under {MIN_REACH:g} mm, less than any "
                    "voxel; give a few mm"
                )
        offset = float(self.patch_offset)
        if not np.isfinite(offset):
            raise InputError(f"patch_offset={offset} must be a finite number (mm)")
        _within_a_metre("patch_offset", offset)
        if self.margin is not None:
            as_positive("margin", self.margin)
        if self.max_aspect is not None and not 1.0 <= self.max_aspect < math.inf:
            raise InputError(
                f"max_aspect={self.max_aspect} must be a ratio of a voxel's sides, "
                "1 or more (None, --max-aspect 0: never interpolate)"
            )
        if self.free_scale and self.model == "nodal":
            raise InputError(
                "free_scale needs the modal model; give model='modal' or "
                "free_scale=False"
            )
        if self.polarity not in ("any", "along", "against", "auto"):
            raise InputError(
                f"polarity={self.polarity!r} must be any, along, against or auto"
            )
        if self.threads is not None:
            as_count("threads", self.threads, high=1024)

    @classmethod
    def preset(cls, name: str, **changes: Any) -> TrackingSettings:
        """Named settings for a kind of image, with any field changed.

        ``"phantom"``: the defaults (edges of 3D volumes with clean
        boundaries). ``"echo"``: 2D echocardiography, where speckle gives edges
        everywhere and the valve opens: block matching against the previous
        frame and the first frame (the anchor against drift), the region term
        learned on the first frame, a smoother model (12 modes, stiffness 3),
        the first frame taken as drawn, and the edge polarity learned on it
        (``polarity="auto"``: a dark cavity keeps only the edges that
        brighten outward), and the model's size left free
        (``free_scale``: its elastic energy measured from the first frame's
        shape scaled to the current size), the edges smoothed 0.5 mm at any
        pixel size (``sigma_mm``). Measured on the real clip in
        ``benchmarks/bench_echo.py`` (the README's table). ``"texture"``: 3D
        images whose wall carries a texture that moves with it (the speckle
        of 3D echo, myocardial tags): the patch term (Lucas-Kanade against
        the previous frame) with the edges, weighing twice as much as they
        do, on patches of the default 4 mm radius centred 4 mm along the
        outward normals, so that each lies wholly in the wall (the blood's
        speckle is new in every frame): it follows the material, the twist
        that edges cannot see included
        (``benchmarks/bench_tracking.twist_rows``; weighed as the edges, the
        elastic model held a quarter to a third of the twist back on a
        speckled ellipsoid that no setting was chosen on).
        """
        if name not in PRESETS:
            raise InputError(
                f"preset {name!r} is unknown; choose from {', '.join(sorted(PRESETS))}"
            )
        return cls(**PRESETS[name]).with_(**changes)

    def with_(self, **changes: Any) -> TrackingSettings:
        """A copy with some fields changed (``sigma`` alone: ``sigma_mm`` None)."""
        if "sigma" in changes and "sigma_mm" not in changes:
            changes = {**changes, "sigma_mm": None}
        return replace(self, **changes)

    def voxel_sigma(self, shape: tuple[int, ...], affine: Any) -> float:
        """The edge smoothing in voxels for frames of this shape and affine.

        ``sigma``, or with ``sigma_mm`` that over the finest voxel side of
        the axes of more than one voxel (at least :data:`MIN_SIGMA_FROM_MM`).

        Parameters
        ----------
        shape : tuple of int
            A frame's ``(X, Y, Z)``.
        affine : array_like, shape (4, 4)
            Its voxel to world (mm).

        Returns
        -------
        float
            Voxels.

        Examples
        --------
        >>> import numpy as np
        >>> s = TrackingSettings.preset("echo")
        >>> round(s.voxel_sigma((640, 480, 1), np.diag([0.25, 0.25, 1.0, 1.0])), 6)
        2.0
        >>> s.with_(sigma=1.5).voxel_sigma((640, 480, 1), np.eye(4))
        1.5
        """
        if self.sigma_mm is None:
            return float(self.sigma)
        spacing = _spacing(np.asarray(affine, dtype=np.float64))
        many = np.asarray(shape) > 1
        finest = float(spacing[many].min() if many.any() else spacing.min())
        return max(float(self.sigma_mm) / finest, MIN_SIGMA_FROM_MM)


def _within_a_metre(name: str, mm: float) -> None:
    """Refuse a length (mm) that no image holds: its voxel counts would overflow."""
    if abs(mm) > 1000.0:
        raise InputError(f"{name}={mm:g} mm is over a metre; give it in mm")


MIN_SIGMA = 0.125
"""Least edge smoothing (voxels): a narrower Gaussian's kernel is its centre
alone (scipy's radius ``int(4 sigma + 0.5)`` is 0), a copy of the image, and
its derivative is zero: no edges at all (``--sigma 0.1`` stopped the track
with "no edge voxels")."""

MIN_SIGMA_FROM_MM = 0.25
"""Least edge smoothing (voxels) that ``sigma_mm`` gives on coarse voxels: a
Gaussian's derivative narrower than a quarter voxel has no samples but its
centre's (scipy's kernel of radius 0 below 0.125 voxel: no gradient at all)."""

MIN_REACH = 0.01
"""Least patch radius, region reach and search (mm): far under any voxel."""

MAX_WEIGHT = 1e6
"""Largest weight of a term beyond the edges (relative to the edges' 1)."""

PATCH_SIGMA = 1.0
"""Smoothing (voxels) of the frames before the patch terms, against speckle."""

PRESETS: dict[str, dict[str, Any]] = {
    "phantom": {},
    "texture": {"appearance": 2.0, "patch_offset": 4.0},
    "echo": {
        "n_modes": 12,
        "stiffness": 3.0,
        "matching": 1.0,
        "anchor": 1.0,
        "region": 1.0,
        "fit_first": False,
        "polarity": "auto",
        "free_scale": True,
        "sigma_mm": 0.5,
    },
}


def auto_preset(frame_shape: tuple[int, ...]) -> str:
    """The preset for frames of this shape: ``"echo"`` in a plane, else ``"phantom"``.

    What ``modalmotion track`` uses unless ``--preset`` names one. A 2D+time
    clip (``Z = 1``: echo, cine MR slices) gets the ``echo`` preset and a
    volume the defaults. Measured (``docs/tracking.md``): on the real echo
    clip from its frame-0 contour the defaults lose the ventricle (min Dice
    0.77, FAC 9 / 8 / 8 % against 47 / 53 / 47) where the echo preset
    keeps it (0.880); on 2D phantoms without speckle (MR-like, dark or bright
    blood, 1-1.5 mm pixels) the two are within 0.01 Dice (0.965-0.974
    against 0.971-0.980). The 3D presets are left to the user: the patch
    term follows a textured wall's twist, but costs volume accuracy on
    anisotropic voxels.

    Parameters
    ----------
    frame_shape : tuple of int
        ``(X, Y, Z)`` of a frame.

    Returns
    -------
    str
        A key of :data:`PRESETS`.
    """
    if len(frame_shape) != 3:
        raise InputError(f"frame shape {tuple(frame_shape)} must be (X, Y, Z)")
    return "echo" if int(frame_shape[2]) == 1 else "phantom"


def crop_box(
    shape: tuple[int, ...], affine: Any, points: Any, margin: float
) -> tuple[tuple[slice, slice, slice], FloatArray]:
    """The voxel box around world points grown by ``margin`` mm, and its affine.

    Parameters
    ----------
    shape : (int, int, int)
        Image shape.
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    points : array_like, shape (N, 3)
        World points (mm).
    margin : float
        mm on every side.

    Returns
    -------
    box : tuple of 3 slices
        Index the image with it.
    affine : ndarray, shape (4, 4)
        Voxel to world of the crop (the origin moved to the box corner).
    """
    a = np.asarray(affine, dtype=np.float64)
    spacing = _spacing(a)
    p = np.asarray(points, dtype=np.float64)
    vox = to_voxels(a, p)
    grow = margin / spacing
    lo = np.clip(np.floor(vox.min(axis=0) - grow).astype(int), 0, np.array(shape) - 1)
    hi = np.clip(np.ceil(vox.max(axis=0) + grow).astype(int) + 1, lo + 1, shape)
    box = (slice(lo[0], hi[0]), slice(lo[1], hi[1]), slice(lo[2], hi[2]))
    out = a.copy()
    out[:3, 3] = a[:3, :3] @ lo + a[:3, 3]
    return box, out


def image_forces(
    image: Any,
    affine: Any,
    settings: TrackingSettings,
    *,
    around: Any = None,
    valid: Any = None,
    gradient: Any = None,
    fraction: float | None = None,
    acquired: Any = None,
) -> EdgeMap:
    """Canny edges and the nearest-edge map of one frame (cropped around points).

    Parameters
    ----------
    image : array_like, shape (X, Y, Z)
        One frame.
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    settings : TrackingSettings
        ``sigma`` (or ``sigma_mm``, :meth:`TrackingSettings.voxel_sigma`),
        ``low``, ``high`` and ``margin`` are used.
    around : array_like, shape (N, 3), optional
        World points (the current surface) to crop around.
    valid : array_like of bool, shape (X, Y, Z), optional
        Where the image holds data (see
        :func:`~modalmotion.imaging.edges.canny_edges`).
    gradient : array_like, shape (X, Y, Z, 3), optional
        The image's smoothed gradient at ``settings.sigma`` if already
        computed (:func:`~modalmotion.imaging.edges.smoothed_gradient`).
    fraction : float, optional
        The tracked boundary's contrast learned on the first frame, as a
        fraction of the largest gradient
        (:func:`~modalmotion.imaging.edges.boundary_fraction`): the hysteresis
        thresholds' scale (default 1, the largest gradient).
    acquired : array_like, shape (3,), optional
        The voxel size (mm) the frame was acquired at, where ``image`` is
        interpolated along its thick axes
        (:func:`~modalmotion.imaging._sampling.subdivide_thick_axes`): the
        edges' smoothing along them (:func:`edge_sigma`). Default: the
        affine's.
    """
    img = np.asarray(image)
    a = np.asarray(affine, dtype=np.float64)
    if img.ndim != 3:
        raise InputError(f"frame of shape {img.shape} must be 3D (X, Y, Z)")
    voxels = settings.voxel_sigma(img.shape, a)  # of the whole frame's voxels
    if around is not None and settings.margin is not None:
        box, a = crop_box(img.shape, a, around, settings.margin)
        img = img[box]
        valid = None if valid is None else np.asarray(valid)[box]
        gradient = None if gradient is None else np.asarray(gradient)[box]
    sigma = edge_sigma(voxels, a, img.shape, acquired=acquired)
    # Canny and the map sharing the suppression's samples (the same numbers)
    return _canny_edge_map(
        img,
        a,
        sigma=tuple(sigma),
        low=settings.low,
        high=settings.high,
        valid=valid,
        gradient=gradient,
        fraction=fraction,
    )


def edge_sigma(
    sigma: float, affine: Any, shape: tuple[int, ...], *, acquired: Any = None
) -> FloatArray:
    """The edges' Gaussian smoothing (mm) along each voxel axis of a frame.

    ``sigma`` voxels (:attr:`TrackingSettings.sigma`) along each axis of
    isotropic voxels. Along an axis of longer voxels, ``sigma`` times half
    the slice thickness as acquired, between ``sigma`` finest voxels and
    ``sigma`` of its own: a slice is already a blur, and a full slice more
    blurs the edges that cross it (on 2 x 2 x 4 mm voxels the base of a
    ventricle beneath its atrium lost its edge, and the surface climbed into
    the atrium: 2.7 voxels at the 95th percentile against 0.95); a thick
    slice interpolated in two or more (``max_aspect``) keeps ``sigma`` of
    its interpolated voxels.

    Parameters
    ----------
    sigma : float
        Smoothing in voxels (> 0).
    affine : array_like, shape (4, 4)
        The frame's voxel to world (mm).
    shape : tuple of int
        The frame's shape ``(X, Y, Z)``: an axis of one voxel (a 2D image's
        third) keeps ``sigma`` of its voxel size.
    acquired : array_like, shape (3,), optional
        The voxel size (mm) as acquired, where the frame is interpolated
        along thick axes or halved (each axis: the larger of the two).
        Default: the affine's.

    Returns
    -------
    ndarray of float64, shape (3,)
        Standard deviations (mm) along the voxel axes.
    """
    spacing = _spacing(np.asarray(affine, dtype=np.float64))
    size = np.asarray(spacing if acquired is None else acquired, dtype=np.float64)
    if size.shape != (3,) or not np.all(np.isfinite(size) & (size > 0)):
        raise InputError(f"acquired={acquired!r} must be 3 voxel sizes (mm), each > 0")
    if len(shape) != 3:
        raise InputError(f"shape {tuple(shape)} must be a frame's (X, Y, Z)")
    slices = np.maximum(size, spacing)
    many = np.array(shape) > 1
    if not many.any():
        return np.asarray(sigma * spacing)
    wide = np.clip(0.5 * slices, spacing[many].min(), spacing)
    return np.asarray(sigma * np.where(many, wide, spacing))


def _patch_frame(
    image: FloatArray,
    affine: FloatArray,
    s: TrackingSettings,
    *,
    then: Callable[[FloatArray], None] | None = None,
    acquired: Any = None,
) -> tuple[FloatArray, FloatArray | None]:
    """The frame smoothed for the patch terms, and the edges' gradient if shared.

    Where the edges smooth a volume as the patches do (``sigma`` =
    :data:`PATCH_SIGMA` voxels, the defaults), one set of passes gives both
    (:func:`~modalmotion.imaging.edges.smoothed_gradient`, the same values);
    otherwise the gradient is ``None`` (the edges smooth on their own).
    ``then(smoothed)`` is called as soon as the smoothed frame exists (the
    block matching starts on it while the gradient is computed).
    """
    spacing = _spacing(affine)
    # in voxels, as image_forces gives them to canny_edges
    edges = edge_sigma(s.sigma, affine, image.shape, acquired=acquired) / spacing
    if image.shape[2] > 1 and np.array_equal(edges, np.full(3, PATCH_SIGMA)):
        smoothed, gradient = _smoothed_and_gradient(image, edges, spacing, then=then)
        assert smoothed is not None
        return smoothed, gradient
    smoothed = smooth_frame(image, PATCH_SIGMA)
    if then is not None:
        then(smoothed)
    return smoothed, None


def halve(image: Any, affine: Any) -> tuple[FloatArray, FloatArray]:
    """The image at half resolution (axes of 16 voxels or more) and its affine.

    A Gaussian of half a coarse voxel against aliasing, then every second
    voxel from the first: coarse voxel ``i`` is fine voxel ``2 i``.
    """
    img = np.asarray(image, dtype=np.float64)
    step = np.where(np.array(img.shape) >= 16, 2, 1)
    smooth = scipy.ndimage.gaussian_filter(img, np.where(step > 1, 0.5 * step, 0.0))
    coarse = smooth[tuple(slice(None, None, int(k)) for k in step)]
    a = np.asarray(affine, dtype=np.float64).copy()
    a[:3, :3] = a[:3, :3] * step[None, :]
    return coarse, a


@dataclass(frozen=True, eq=False)
class TrackedFrame:
    """One tracked frame.

    Attributes
    ----------
    index : int
    fit : FitResult
    seconds_forces, seconds_fit : float
        Wall time of the fit, and of everything else of the frame (edges,
        patches, block matching, quality).
    quality : FrameQuality
        The frame's confidence (:mod:`~modalmotion.imaging.quality`).
    refitted : bool
        Whether the frame was fitted again and that fit kept: from its
        half-resolution image first (a one-level fit that was flagged or
        whose mean edge distance jumped, :data:`REFIT_DISTANCE`), or with
        the edges of the boundary's own polarity alone (part of its wall
        turned round, :data:`TURNED_REFIT`).
    polarity : {"any", "along", "against"}
        The edge polarity the fit used (the one learned on the first frame
        for ``TrackingSettings(polarity="auto")``).
    base_matched : bool or None
        Whether the base term (:mod:`~modalmotion.imaging.base`) found the
        wall's end at this frame: ``None`` where the run has none (no carried
        cap, a first frame without contrast there, ``base=0``) and at the
        first frame; ``False`` where it found no match, so that the carried
        base followed the model alone.
    base_shift_mm : float or None
        How far (mm) the base term found the annulus moved along the long
        axis (toward the carried cap) since the frame tracked before; ``None``
        where ``base_matched`` is not ``True``.
    """

    index: int
    fit: FitResult
    seconds_forces: float
    seconds_fit: float
    quality: FrameQuality
    refitted: bool = False
    polarity: str = "any"
    base_matched: bool | None = None
    base_shift_mm: float | None = None


def _patch_args(
    ref: Any,
    image: FloatArray,
    affine: FloatArray,
    valid: Any,
    s: TrackingSettings,
    **extra: Any,
) -> dict[str, Any]:
    """Arguments matching the patches of a past frame ``ref`` in this frame.

    ``ref`` is ``(image, affine, valid, (nodes, normals))`` of that frame;
    both images are smoothed already (:data:`PATCH_SIGMA`).
    """
    img, aff, _, (nodes, normals) = ref
    return {
        "previous": img,
        "previous_affine": aff,
        "previous_nodes": nodes,
        "current": image,
        "current_affine": affine,
        "radius": s.patch_radius,
        "valid": valid,
        "shift": None if s.patch_offset == 0 else s.patch_offset * normals,
        "sigma": 0.0,
        **extra,
    }


QUALITY_NODES = 256
"""Nodes (evenly spread) whose patch correlation gives a frame's confidence."""


def _sample_of(n: int, most: int) -> Any:
    """Up to ``most`` of ``n`` indices, evenly spread (all when ``n <= most``)."""
    if n <= most:
        return slice(None)
    return np.unique(np.linspace(0, n - 1, most).round().astype(np.int64))


MATCHED_NODES = 384
"""Nodes (evenly spread) whose patches block matching and the patch term use.

A surface of more nodes is matched at this many, each match's weight scaled
by ``N / 384`` so that the term pulls as hard as with every node: the modal
model has far fewer unknowns (60 modes: 180) than 384 matches give equations,
and the patches are the cost (a 128^3 frame's 1,152 windows: 0.36 s of 0.66;
the patch term, resampled at every Gauss-Newton step: 1.1 -> 0.6 s a frame at
128^3, the recovered twist unchanged within 0.2 degree).
"""


@dataclass(frozen=True, eq=False)
class _Subset:
    """A force term evaluated at the nodes ``pick`` alone, as a term of every node.

    Scaled by ``N / len(pick)`` so that it pulls as hard as on every node
    (the others get no force from it).
    """

    term: ForceTerm
    pick: Any
    n: int

    def linear_force(
        self, points: Any, normals: Any = None
    ) -> tuple[FloatArray, FloatArray]:
        """``A (N, 3, 3)`` and ``b (N, 3)``, zero off the picked nodes."""
        x = np.asarray(points, dtype=np.float64)
        some = None if normals is None else np.asarray(normals)[self.pick]
        a_some, b_some = self.term.linear_force(x[self.pick], some)
        weight = self.n / len(self.pick)
        a = np.zeros((len(x), 3, 3))
        b = np.zeros((len(x), 3))
        a[self.pick] = weight * a_some
        b[self.pick] = weight * b_some
        return a, b


def _on_nodes(term: ForceTerm, pick: Any, n: int) -> ForceTerm:
    """``term`` (built on the nodes ``pick`` of ``n``) as a term of every node."""
    return term if isinstance(pick, slice) else _Subset(term, pick, n)


def available_cores() -> int:
    """The cores this process may run on (its CPU affinity where the OS has one)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # macOS, Windows
        return max(1, os.cpu_count() or 1)


@dataclass
class _BlockMatching:
    """Block matching of one frame against the previous frame and the first.

    Both search around the previous frame's nodes (at most
    :data:`MATCHED_NODES` of them; with ``patch_offset``, around the patch
    centres along its normals): one set of this frame's windows
    (:func:`~modalmotion.imaging.appearance.search_windows`, transformed
    once) serves both, and the first frame's patches (along the first
    frame's normals), the same at every frame, are transformed once (kept
    in ``kept``, once per window size). With ``moved`` (the nodes' last
    displacements, :attr:`TrackingSettings.predict`) each window is centred
    where its node goes if it keeps its velocity, and reaches half of
    ``search`` around it.

    :meth:`start` puts the windows, the previous frame's match and then
    the anchor's search on a pool's thread (beside the edge maps, which do
    not need them); :meth:`result` searches the anchor's patches in the
    caller's thread instead if the pool has not begun them (the caller's
    edges done first), and waits for the rest. Without :meth:`start`,
    :meth:`result` does all of it in turn. The terms are the same either way.
    """

    previous: Any
    first: Any
    here: tuple[Any, ...]
    kept: dict[str, Any]
    moved: Any = None  # each node's last displacement (N, 3), mm, if predicting
    ahead: Future[Any] | None = None  # the previous frame's patches (_patches_ahead)
    windows: Future[Any] | None = None
    matched: Future[Any] | None = None
    anchored: Future[Any] | None = None
    found: tuple[ForceTerm | None, ForceTerm | None] | None = None

    def begin(
        self,
        pool: ThreadPoolExecutor | None,
        workers: int,
        smoothed: FloatArray,
    ) -> None:
        """The frame smoothed (``here``'s first item): started on ``pool`` if any.

        Called by :func:`_patch_frame` as soon as the smoothed frame exists,
        before the edges' gradient: the windows do not wait for it.
        """
        self.here = (smoothed, *self.here[1:])
        if pool is not None:
            self.start(pool, workers)

    def start(self, pool: ThreadPoolExecutor, workers: int) -> None:
        """Search windows, the previous frame's match and the anchor on ``pool``.

        ``workers`` threads for their transforms (``scipy.fft``'s setting
        is thread-local: these calls alone).
        """
        self.windows = pool.submit(_with_workers, workers, self._windows)
        self.matched = pool.submit(_with_workers, workers, self._match_previous)
        self.anchored = pool.submit(_with_workers, workers, self._anchor)

    def result(self) -> tuple[ForceTerm | None, ForceTerm | None]:
        """The matching and the anchor terms (``None`` where the weight is 0)."""
        if self.found is None:
            if self.matched is None:  # not started: all in this thread
                windows = self._windows()  # once, for both searches
                self.found = (self._match_previous(windows), self._anchor(windows))
            else:
                assert self.windows is not None
                assert self.anchored is not None
                if self.anchored.cancel():  # not begun there: here, meanwhile
                    with scipy.fft.set_workers(1):  # the pool's thread is busy
                        anchored = self._anchor(self.windows.result())
                else:
                    anchored = self.anchored.result()
                self.found = (self.matched.result(), anchored)
                self.windows = self.matched = self.anchored = None
        return self.found

    def _started(self) -> Any:
        """The windows started on the pool (:meth:`start`), awaited."""
        assert self.windows is not None
        return self.windows.result()

    def _windows(self) -> Any:
        image, affine, valid, s = self.here  # built only if matching or anchor
        nodes, normals = self.previous[3]
        pick, offset = _matched_nodes(nodes, normals, s)
        centres = nodes[pick] if offset is None else nodes[pick] + offset
        if self.moved is not None:  # where each node goes if it keeps its velocity
            centres = centres + self.moved[pick]
        reach = _reach(s, image, affine, predicting=self.moved is not None)
        windows = search_windows(
            image, affine, centres, radius=s.patch_radius, search=reach, valid=valid
        )
        return windows, pick, offset

    def _match_previous(self, found: Any = None) -> ForceTerm | None:
        s = self.here[3]
        if s.matching == 0:
            return None
        windows, pick, offset = self._started() if found is None else found
        nodes = self.previous[3][0]
        ahead = None if self.ahead is None else self.ahead.result()
        if (
            ahead is not None
            and ahead[1].size == tuple(windows.size)
            and np.allclose(ahead[0], windows.affine[:3, :3])
        ):  # transformed while this frame was read: the same patches
            matched = windows.find(ahead[1])
        else:
            matched = windows.match(
                self.previous[0], self.previous[1], nodes[pick], shift=offset
            )
        return _on_nodes(matched, pick, len(nodes))

    def _anchor(self, found: Any = None) -> ForceTerm | None:
        s = self.here[3]
        if s.anchor == 0:
            return None
        windows, pick, offset = self._started() if found is None else found
        key = f"anchor {tuple(windows.size)}"  # one size a reach (see predict)
        patches = self.kept.get(key)
        if patches is None:  # the first frame's patches along its own normals
            first_nodes, first_normals = self.first[3]
            shift = None if offset is None else s.patch_offset * first_normals[pick]
            patches = windows.patches(
                self.first[0], self.first[1], first_nodes[pick], shift=shift
            )
            self.kept[key] = patches
        anchored = windows.find(patches, floor=0.6)
        return _on_nodes(anchored, pick, len(self.previous[3][0]))


def _check_patches_fit(
    s: TrackingSettings, shape: tuple[int, ...], affine: FloatArray
) -> None:
    """Refuse patches or search windows wider than the frame.

    Patches are sampled whatever the terms (the confidence's patch
    correlation): a radius of 999 mm on a 144 mm frame sampled 11 million
    points a node, a MemoryError or minutes, never a match.
    """
    spacing = _spacing(affine)
    extent = np.array(shape) * spacing
    inside = extent[np.array(shape) > 1].min()  # the plane's, for a 2D frame
    for name, mm in (("patch_radius", s.patch_radius), ("search", s.search)):
        if 2.0 * mm > inside:
            raise InputError(
                f"{name}={mm:g} mm spans {2 * mm:g} mm, more than the frame's "
                f"{inside:.0f} mm; give a few mm (the defaults: patch_radius 4, "
                "search 6)"
            )


def _matched_nodes(nodes: Any, normals: Any, s: TrackingSettings) -> tuple[Any, Any]:
    """The block-matched nodes (:data:`MATCHED_NODES`) and their patch shifts (mm)."""
    pick = _sample_of(len(nodes), MATCHED_NODES)
    offset = None if s.patch_offset == 0 else s.patch_offset * normals[pick]
    return pick, offset


def _reach(s: TrackingSettings, image: Any, affine: Any, *, predicting: bool) -> float:
    """The block matching's search half-width (mm): ``search``, less if predicting."""
    if not predicting:
        return s.search
    return min(s.search, max(0.5 * s.search, PREDICTED_REACH * _voxel(image, affine)))


def _patches_ahead(
    previous: tuple[Any, ...], s: TrackingSettings, predicting: bool
) -> tuple[FloatArray, Any]:
    """A frame's patches, transformed for the next frame's windows before it comes.

    Run on the block matching's thread once the frame is tracked, while the
    next one is read and smoothed (that thread is idle then); the next
    frame's match uses them where its windows have this geometry (the same
    voxel axes: :class:`_BlockMatching` checks). Returns the voxel axes
    assumed and the :class:`~modalmotion.imaging.appearance.Patches`.
    """
    smoothed, affine, _, (nodes, normals) = previous
    pick, offset = _matched_nodes(nodes, normals, s)
    steps = np.asarray(affine, dtype=np.float64)[:3, :3]
    half, room = window_geometry(
        affine,
        smoothed.shape[2] == 1,
        radius=s.patch_radius,
        search=_reach(s, smoothed, affine, predicting=predicting),
    )
    patches = node_patches(
        smoothed, affine, nodes[pick], steps=steps, half=half, room=room, shift=offset
    )
    return steps, patches


@dataclass
class _AheadOf:
    """:func:`_patches_ahead` of a frame started on ``pool`` once it is fitted.

    Called with the frame's fit (:func:`_fit_and_judge`'s ``then``): keeps
    the frame as the next one's ``previous`` (its smoothed crop, affine,
    valid region, nodes and normals) and the future of its patches, while
    the caller judges the fit. ``before`` is the frame before's
    ``previous``: the patches are for a predicted window if it exists.
    """

    pool: ThreadPoolExecutor
    threads: int
    frame: tuple[Any, Any, Any]
    s: TrackingSettings
    before: Any
    fit: FitResult | None = None
    previous: Any = None
    future: Future[Any] | None = None

    def __call__(self, fit: FitResult) -> None:
        shape = fit.surface
        self.fit = fit
        self.previous = (*self.frame, (shape.nodes, shape.normals()))
        predicting = self.s.predict and self.before is not None
        self.future = self.pool.submit(
            _with_workers,
            self.threads,
            functools.partial(_patches_ahead, self.previous, self.s, predicting),
        )


PREDICTED_REACH = 2.0
"""Least reach (voxels) of a window centred on a prediction (``predict``).

Half of ``search`` unless that is under two voxels: the prediction errs
by a voxel or so, and the sub-voxel peak needs a neighbour on each side
(at 2.25 mm voxels, 2 mm windows folded faces of the speckled phantom).
"""


def _voxel(image: Any, affine: Any) -> float:
    """The largest voxel side (mm) along the axes an image extends along."""
    sides = np.linalg.norm(np.asarray(affine, dtype=np.float64)[:3, :3], axis=0)
    return float(max(sides[k] for k in range(3) if np.shape(image)[k] > 1))


def _with_workers(workers: int, call: Callable[[], Any]) -> Any:
    """``call()`` with ``workers`` threads for its ``scipy.fft`` transforms."""
    with scipy.fft.set_workers(workers):  # thread-local: this call alone
        return call()


def _as_given(
    reference: DeformableShape, forces: EdgeMap, q: Any, s: TrackingSettings
) -> FitResult:
    """The reference itself as the first frame's result (``fit_first=False``)."""
    shape = (reference.nodes.shape[0] if s.model == "nodal" else s.n_modes, 3)
    nodes = reference.nodes
    held = np.linalg.norm(forces.force(nodes), axis=1)[supported_nodes(reference)]
    return FitResult(
        surface=reference.with_nodes(nodes),
        amplitudes=np.zeros(shape) if q is None else np.asarray(q),
        iterations=0,
        converged=True,
        mean_distance=float(held.mean()),
        far_distance=float(np.percentile(held, 95)),
    )


def track(
    frames: Iterable[Any],
    affine: Any,
    reference: DeformableShape,
    settings: TrackingSettings | None = None,
    *,
    modes: ModeSet | None = None,
    valid: Any = None,
) -> Iterator[TrackedFrame]:
    """Track a lattice surface through frames, one frame at a time.

    Each frame starts from the previous one's amplitudes and its forces are
    computed around the previous frame's surface. A one-level frame that is
    flagged, or whose mean edge distance jumps past :data:`REFIT_DISTANCE`
    times the median before it, is fitted again from a coarse image first
    (:func:`refit_levels`; a 3D frame still flagged, once more from one
    level coarser; each kept if better, :attr:`TrackedFrame.refitted`). A
    generator: frames are read lazily and a caller can stop (or be
    interrupted) at any frame, keeping the frames done. A frame that holds
    one value around the surface (a dropped frame) is flagged with
    confidence 0 and the frame before's surface carried into it; the next
    is matched against the last frame that showed the image. Intensities in
    any unit: a first frame beyond :data:`INTENSITY_RANGE` is scaled, with
    every frame after it, by an exact power of two (:func:`intensity_scale`).

    Parameters
    ----------
    frames : iterable of arrays (X, Y, Z)
        The sequence, in time order.
    affine : array_like, shape (4, 4)
        Voxel to world (mm), the same for every frame.
    reference : LatticeSurface or LatticeContour
        ``X0`` (for instance :func:`~modalmotion.imaging.sphere_from_mask` of
        the first frame's mask).
    settings : TrackingSettings, optional
    modes : ModeSet, optional
        Modes of ``stiff_lattice(reference, settings.stiffness)`` (built when
        omitted).
    valid : array_like of bool, shape (X, Y, Z), optional
        Where the frames hold data (an ultrasound sector): edges, patches and
        the quality's statistics ignore the rest.

    Yields
    ------
    TrackedFrame
    """
    s = settings if settings is not None else TrackingSettings()
    if modes is None and s.model == "modal":
        lattice = stiff_lattice(reference, s.stiffness)
        modes = lattice.lowest_modes(
            as_count("n_modes", s.n_modes, high=lattice.n_nodes)
        )
    cores = available_cores()
    threads = min(cores, s.threads or cores)
    options = {
        "modes": modes,
        "stiffness": s.stiffness,
        "relaxation": s.relaxation,
        "max_iterations": s.max_iterations,
        "tol": s.tol,
        "polarity": s.polarity,
        "metric": s.metric,
        "model": s.model,
        "free_scale": s.free_scale,
        "workers": threads,  # the edge force beside the other terms
    }
    pool = None
    if threads > 1 and (s.matching > 0 or s.anchor > 0):
        pool = ThreadPoolExecutor(1, thread_name_prefix="modalmotion-match")
    try:
        yield from _frames(frames, affine, reference, s, options, valid, pool, threads)
    finally:  # also when the caller stops early (the generator closed)
        if pool is not None:
            pool.shutdown(wait=True, cancel_futures=True)


def _pyramid(image: Any, affine: Any, valid: Any, levels: int) -> list[Any]:
    """``[(image, affine, valid)]`` from the finest level to the coarsest."""
    pyramid = [(image, affine, valid)]
    for _ in range(levels - 1):
        coarse, coarse_affine = halve(*pyramid[-1][:2])
        coarse_valid = pyramid[-1][2]
        if coarse_valid is not None:
            coarse_valid = halve(coarse_valid.astype(float), pyramid[-1][1])[0]
            coarse_valid = coarse_valid > 0.99
        pyramid.append((coarse, coarse_affine, coarse_valid))
    return pyramid


REFIT_DISTANCE = 1.5
"""A one-level frame whose mean edge distance exceeds this multiple of the
median over the frames before (or that is flagged) is fitted again from a
coarse image first (:func:`track`, :func:`refit_levels`), unless block
matching (whose search reaches 6 mm) is on: edges and patches capture a few
voxels of motion, and a speckled wall has edges inside it to lock onto."""

REFIT_SCALE = 6.0
"""Voxel side (mm) that a refit's coarsest level comes nearest to.

The coarse level's forces smooth by one of its voxels, so its reach grows
with the voxel; it must still resolve the wall (a myocardium of about 10 mm).
Measured on the heart phantom at 4 frames a cycle (end-diastole to
end-systole in one frame, the volume halved: ``docs/tracking.md``): the
coarsest voxel at 4.5-7.2 mm recovers the end-systolic volume at every
resolution from 2.25 to 0.75 mm voxels; at 3.0-3.6 mm the surface stays on
the epicardium at 0.75-0.9 mm voxels, and one halving alone (the refit
before) lost it at every voxel of 1.5 mm or less.
"""


def refit_levels(shape: tuple[int, ...], affine: Any) -> int:
    """The levels of a frame's refit: its voxels halved toward :data:`REFIT_SCALE`.

    The number of halvings whose coarsest voxel is nearest to
    :data:`REFIT_SCALE` on a log scale, at least one, and no more than
    :func:`halve` can make (it halves axes of 16 voxels or more). A 2D image
    (one slice) refits from half resolution, as before the scale was
    measured: on the real echo clip with the edges alone, refits from 8 mm
    pixels lost it sooner (min Dice 0.694 -> 0.648; lost either way) and no
    2D case was found that they help.

    Parameters
    ----------
    shape : tuple of int
        ``(X, Y, Z)`` of the frame's crop (``Z = 1`` for 2D images).
    affine : array_like, shape (4, 4)
        Voxel to world (mm).

    Returns
    -------
    int
        The levels, 2 or more (the finest included).

    Examples
    --------
    >>> import numpy as np
    >>> [refit_levels((80, 80, 80), np.diag([v, v, v, 1])) for v in (2.25, 1.125, 0.75)]
    [2, 3, 4]
    """
    dims = np.array([int(n) for n in shape])
    extends = dims > 1
    if np.count_nonzero(extends) < 3:
        return 2
    voxel = float(_spacing(np.asarray(affine, dtype=np.float64))[extends].max())
    wanted = max(1, round(math.log2(REFIT_SCALE / voxel)))
    return 1 + max(min(wanted, _halvings(shape)), 1)


def _halvings(shape: tuple[int, ...]) -> int:
    """How many times :func:`halve` halves a frame of ``shape`` (axes of 16 or more)."""
    dims = np.array([int(n) for n in shape])
    count = 0
    while np.any(dims >= 16):
        dims = np.where(dims >= 16, (dims + 1) // 2, dims)
        count += 1
    return count


@dataclass
class _Run:
    """What the frames of one :func:`track` carry from frame to frame."""

    q: Any = None
    edge_fraction: float | None = None  # edges.boundary_fraction on the first frame
    history: list[float] = field(default_factory=list)
    distances: list[float] = field(default_factory=list)
    contrasts: list[float] = field(default_factory=list)  # the kept frames'
    wrong_sides: list[float] = field(default_factory=list)  # the kept frames'
    size_before: float | None = None
    largest: float = 0.0
    far_first: float | None = None  # the first frame's 95th-percentile edge distance
    region: RegionModel | None = None
    base: BaseProfile | None = None  # the first frame's, for the base term
    base_shift: float | None = None  # the base term's at the previous frame (mm)
    wall_polarity: str = "any"  # the tracked boundary's, learned on frame 0
    kept: dict[str, Any] = field(default_factory=dict)  # the anchor's patches
    scale: float = 1.0  # the frames' intensity factor, from the first frame
    last: TrackedFrame | None = None  # the frame tracked last (a blank frame's)


INTENSITY_RANGE = (2.0**-12, 2.0**32)
"""Largest intensities (absolute) that :func:`track` takes as they are.

A first frame whose largest absolute value lies outside is scaled, with all
the frames after it, by the power of two that brings it into [0.5, 1): a
factor that is exact in floating point, so nothing but the units changes. The
terms are relative to the image's own contrast, but a few floors are not
(the region term's spread, the confidence's contrast ratio), and the block
matching's float32 transforms overflow beyond about 1e19: the real echo
clip's phantom at 1e-5 times its grey levels, or 1e20, tracked otherwise
(FAC 42.2 / 47.1 against 42.3 %). Images in any usual unit (0-1, 0-255,
12- or 16-bit, Hounsfield units, raw MR to 1e9) are taken as they are,
bit for bit.
"""


def intensity_scale(image: Any, valid: Any = None) -> float:
    """The power of two that brings a frame's intensities into range, or 1.

    Parameters
    ----------
    image : array_like, shape (X, Y, Z)
        The first frame.
    valid : array_like of bool, shape (X, Y, Z), optional
        Where it holds data.

    Returns
    -------
    float
        ``1.0`` where the largest absolute value (inside ``valid``) lies in
        :data:`INTENSITY_RANGE`, is 0 or is not finite (the caller refuses
        those); else ``2 ** -e`` with the largest value in ``[2 ** (e - 1),
        2 ** e)``.

    Examples
    --------
    >>> intensity_scale(np.full((2, 2, 1), 255.0))
    1.0
    >>> intensity_scale(np.full((2, 2, 1), 3e-6)) == 2.0**18
    True
    """
    span = _value_range(image, valid)
    if span is None:
        return 1.0
    peak = max(abs(span[0]), abs(span[1]))
    low, high = INTENSITY_RANGE
    if not np.isfinite(peak) or peak == 0.0 or low <= peak <= high:
        return 1.0
    return float(2.0 ** -math.frexp(peak)[1])


def _value_range(image: Any, valid: Any) -> tuple[float, float] | None:
    """The least and largest value of ``image`` where ``valid`` (no copy), or ``None``.

    ``None`` where nothing is valid.
    """
    values = np.asarray(image)
    if valid is None:
        return (float(values.min()), float(values.max())) if values.size else None
    where = np.asarray(valid, dtype=bool)
    if not where.any():
        return None
    seen = values[np.unravel_index(int(np.argmax(where)), where.shape)]  # a valid one
    low = values.min(where=where, initial=seen)
    return float(low), float(values.max(where=where, initial=seen))


def _blank(image: Any, valid: Any) -> float | None:
    """The one value a frame (or its box) holds everywhere it is valid, or ``None``."""
    span = _value_range(image, valid)
    if span is None or span[0] != span[1] or not np.isfinite(span[0]):
        return None  # (NaN, inf: refused later)
    return span[0]


def _carried(t: int, last: TrackedFrame, value: float, began: float) -> TrackedFrame:
    """A blank frame's record: the frame before's nodes, flagged with no evidence."""
    reason = (
        f"blank frame (every voxel around the surface is {value:g}): "
        "the frame before's nodes carried"
    )
    quality = replace(
        last.quality,
        confidence=0.0,
        contrast=0.0,
        match=0.0,
        ncc=0.0,
        size_jump=0.0,
        wrong_side=0.0,
        off_edges=1.0,
        flagged=True,
        reasons=(reason,),
    )
    return replace(
        last,
        index=t,
        seconds_forces=time.perf_counter() - began,
        seconds_fit=0.0,
        quality=quality,
        refitted=False,
        base_matched=None,
        base_shift_mm=None,
    )


@dataclass
class _FinestTerms:
    """The finest level's terms beyond edges, built once (waiting on the match)."""

    s: TrackingSettings
    matcher: Any
    watched: Any
    n: int
    matching: _BlockMatching | None
    region: RegionModel | None
    frame: tuple[Any, Any, Any]  # the crop, its affine and valid region
    nodes: Any  # the previous frame's, where the fit starts
    gradient: Any = None  # the crop's smoothed gradient, if shared with the patches
    fraction: float | None = None  # the edges' threshold scale, learned on frame 0
    acquired: Any = None  # the frames' voxel size as acquired (mm)
    terms: list[tuple[float, ForceTerm]] | None = None
    forces: EdgeMap | None = None
    base: ForceTerm | None = None  # the base term (on the whole frame)

    def edge_map(self) -> EdgeMap:
        """The finest level's edge map, built once (a refit uses it again)."""
        if self.forces is None:
            image, affine, valid = self.frame
            self.forces = image_forces(
                image,
                affine,
                self.s,
                valid=valid,
                gradient=self.gradient,
                fraction=self.fraction,
                acquired=self.acquired,
            )
            self.gradient = None  # three volumes, not needed again
            if self.matching is not None and self.matching.matched is not None:
                self.forces.prefetch(self.nodes)  # while the block matching runs
        return self.forces

    def __call__(self) -> list[tuple[float, ForceTerm]]:
        """The terms with their weights (the block matching's result awaited)."""
        if self.terms is not None:
            return self.terms
        s = self.s
        region = None
        if self.region is not None:  # smoothed while the block matching runs
            image, affine, valid = self.frame
            region = self.region.bind(image, affine, valid=valid)
        found = (None, None) if self.matching is None else self.matching.result()
        terms: list[tuple[float, ForceTerm]] = []
        if self.matcher is not None and s.appearance > 0:
            terms.append((s.appearance, _on_nodes(self.matcher, self.watched, self.n)))
        for weight, term in zip((s.matching, s.anchor), found, strict=True):
            if term is not None:
                terms.append((weight, term))
        if region is not None:
            terms.append((s.region, region))
        if self.base is not None:
            terms.append((s.base, self.base))
        self.terms = terms
        return terms


def _fit_levels(
    pyramid: list[Any],
    reference: DeformableShape,
    s: TrackingSettings,
    options: dict[str, Any],
    q: Any,
    finest_terms: Any,
    as_given: bool,
) -> tuple[FitResult, float]:
    """Fit the levels coarse to fine; ``finest_terms()`` gives the finest's terms.

    ``finest_terms.edge_map()`` its edges (built once a frame: a refit from
    half resolution uses them again).

    Returns the fit and the seconds spent fitting (the forces excluded).
    """
    t_fit = 0.0
    fit = None
    for k, (level_image, lev_affine, lev_valid) in enumerate(reversed(pyramid)):
        finest = k == len(pyramid) - 1
        forces = (
            finest_terms.edge_map()
            if finest
            else image_forces(
                level_image,
                lev_affine,
                s,
                valid=lev_valid,
                fraction=finest_terms.fraction,
                acquired=finest_terms.acquired,
            )
        )
        terms = finest_terms() if finest else []
        t1 = time.perf_counter()
        if as_given:
            fit = _as_given(reference, forces, q, s)
        else:
            fit = fit_surface(reference, forces, q0=q, terms=terms, **options)
        t_fit += time.perf_counter() - t1
        q = fit.amplitudes
    assert fit is not None
    return fit, t_fit


def _frames(
    frames: Iterable[Any],
    affine: Any,
    reference: DeformableShape,
    s: TrackingSettings,
    options: dict[str, Any],
    valid: Any,
    pool: ThreadPoolExecutor | None,
    threads: int,
) -> Iterator[TrackedFrame]:
    """The loop of :func:`track` (``pool``: where the block matching runs)."""
    run = _Run()
    acquired = _spacing(np.asarray(affine, dtype=np.float64))  # before max_aspect
    # the pool's transforms: one thread fewer, this one works beside them (at
    # 128^3 on two cores, two there: windows 56-78 ms a frame, one: 43-67)
    pooled = max(1, threads - 1)
    current = reference.nodes
    mask = None if valid is None else np.asarray(valid, dtype=bool)
    previous: tuple[FloatArray, FloatArray, Any, tuple[Any, Any]] | None = None
    first: tuple[FloatArray, FloatArray, Any, tuple[Any, Any]] | None = None
    before: Any = None  # the nodes of the frame before the previous one
    ahead: Future[Any] | None = None  # the previous frame's patches, transformed
    for t, frame in enumerate(frames):
        frame_start = time.perf_counter()
        image = np.asarray(frame)
        if image.dtype.kind not in "biuf":
            raise InputError(f"frame of type {image.dtype} must be real numbers")
        level_affine = np.asarray(affine, dtype=np.float64)
        if image.ndim != 3:
            raise InputError(f"frame of shape {image.shape} must be 3D (X, Y, Z)")
        crop_valid = mask
        if mask is not None and mask.shape != image.shape:
            raise InputError(
                f"valid mask of shape {mask.shape} must be the frame's {image.shape}"
            )
        if t == 0:  # intensities in any unit: an exact power of two, if any
            run.scale = intensity_scale(image, mask)
            if s.sigma_mm is not None:  # the smoothing in this sequence's voxels
                s = replace(s, sigma=s.voxel_sigma(image.shape, affine), sigma_mm=None)
        if run.scale != 1.0:
            image = image * run.scale
        box = None  # the box around the current surface, once
        if s.margin is not None:
            box, crop_affine = crop_box(image.shape, level_affine, current, s.margin)
        value = _blank(
            image if box is None else image[box],
            mask if box is None or mask is None else mask[box],
        )
        if value is not None:  # a dropped frame: nothing to fit
            if run.last is None:
                raise InputError(
                    f"the first frame holds the one value {value:g} around the start "
                    "surface: nothing to fit; start from a frame that shows the image "
                    "(track --start-frame N)"
                )
            run.last = _carried(t, run.last, value, frame_start)
            yield run.last
            continue
        if t == 0:
            _check_patches_fit(s, image.shape, level_affine)
            if s.base > 0:
                run.base = learn_base(reference, image, level_affine, valid=mask)
        # the base term on the whole frame (its profile reaches past the crop)
        held = shift = None
        if run.base is not None:  # (the first frame's holds the ring where it is)
            held, shift = base_term(run.base, image, level_affine, current, valid=mask)
        if box is not None:
            image, level_affine = image[box], crop_affine
            crop_valid = None if mask is None else mask[box]
        image = np.ascontiguousarray(image, dtype=np.float64)  # the crop alone
        if s.max_aspect is not None:  # thick slices interpolated, the crop alone
            image, level_affine, crop_valid = subdivide_thick_axes(
                image, level_affine, crop_valid, max_aspect=s.max_aspect
            )
        full = (image, level_affine)
        if t == 0 and s.polarity in ("auto", "any"):
            run.wall_polarity = _learned_polarity(reference, *full, crop_valid)
            if s.polarity == "auto":
                options = {**options, "polarity": run.wall_polarity}

        matching = None
        if previous is not None and (s.matching > 0 or s.anchor > 0):
            moved = None
            if s.predict and before is not None:  # its last displacement
                moved = previous[3][0] - before
            coming = (None, full[1], crop_valid, s)  # the smoothed frame to come
            matching = _BlockMatching(previous, first, coming, run.kept, moved, ahead)
        # once for every patch term (and, at the defaults, the edges' gradient);
        # the block matching starts on the smoothed frame, beside the edge maps
        smoothed, gradient = _patch_frame(
            *full,
            s,
            then=None
            if matching is None
            else functools.partial(matching.begin, pool, pooled),
            acquired=acquired,
        )
        here = (smoothed, full[1], crop_valid, s)
        matcher = None
        watched = slice(None)  # the nodes whose patch correlation is the quality's
        if previous is not None:  # the match is also the quality's evidence
            # the patch term on at most MATCHED_NODES nodes; as evidence only,
            # the median of a smaller sample
            most = MATCHED_NODES if s.appearance > 0 else QUALITY_NODES
            watched = _sample_of(len(previous[3][0]), most)
            nodes, normals = previous[3]
            matcher = appearance_map(
                **_patch_args(
                    (*previous[:3], (nodes[watched], normals[watched])),
                    *here,
                    previous_valid=previous[2],
                )
            )

        if t == 0 and s.region == 0:  # the tracked boundary's contrast, known here
            # (with the region term, which learns the boundary's two sides, the
            # extra speckle edges cost the real echo clip: min Dice 0.877 -> 0.865)
            run.edge_fraction = boundary_fraction(
                image,
                level_affine,
                current,
                sigma=edge_sigma(s.sigma, level_affine, image.shape, acquired=acquired),
                valid=crop_valid,
                gradient=gradient,  # the patch frame's, where the two share it
            )
        finest_terms = _FinestTerms(
            s,
            matcher,
            watched,
            len(current),
            matching,
            run.region,
            (image, level_affine, crop_valid),
            current,
            gradient,
            run.edge_fraction,
            acquired,
            base=held,
        )
        del gradient  # the finest terms drop it once their edge map is built
        # the patches for the next frame's windows, on the pool's thread as
        # soon as the fit is known (the judge then runs beside them)
        ahead_of = (
            _AheadOf(pool, pooled, (smoothed, full[1], crop_valid), s, previous)
            if pool is not None and s.matching > 0
            else None
        )
        fit_at = functools.partial(
            _fit_and_judge,
            frame=(image, level_affine, crop_valid),
            full=full,
            reference=reference,
            s=s,
            options=options,
            run=run,
            finest_terms=finest_terms,
            evidence=(matcher, watched),
            t=t,
        )
        fit, judged, t_fit = fit_at(s.levels, then=ahead_of)
        refitted, kept_levels = False, s.levels
        if _needs_refit(s, t, fit, judged[0], run):
            # lost at one level (the motion beyond the edges' reach): again from
            # a coarse image first, kept if it is better on both counts; a 3D
            # frame still flagged then, once more from one level coarser
            coarse = refit_levels(image.shape, level_affine)
            for levels in (coarse, coarse + 1):
                if levels > coarse and not (
                    judged[0].flagged and _coarser_refit(image.shape, coarse)
                ):
                    break
                again, second, t_again = fit_at(levels)
                t_fit += t_again
                if _refit_is_better(again, second, fit, judged, run):
                    fit, judged, refitted, kept_levels = again, second, True, levels
        if _turned_round(s, t, judged[0], run, options):
            # part of the wall on an edge of the other polarity (the epicardium
            # where the endocardium moved past it): again with the edges of
            # the boundary's own polarity alone, kept if fewer nodes are turned
            own = {**options, "polarity": run.wall_polarity}
            again, second, t_again = fit_at(kept_levels, options=own)
            t_fit += t_again
            if _fewer_turned(second, judged, run):
                fit, judged, refitted = again, second, True
        del fit_at, finest_terms, matching  # this frame's edge map and terms
        reversed_base = base_reversal(run.base_shift, shift if t > 0 else None)
        if reversed_base is not None:  # a report: nothing above can mend it
            judged = (_flag(judged[0], reversed_base), *judged[1:])
        run.base_shift = shift if t > 0 else None  # (the first frame's is 0)
        quality = judged[0]
        run.q = fit.amplitudes
        current = fit.surface.nodes
        shape = fit.surface
        _remember(run, fit, judged, matcher is not None, t, s, full, crop_valid)
        before = None if previous is None else previous[3][0]
        if ahead_of is not None and ahead_of.fit is fit:  # (no refit with matching)
            previous, ahead = ahead_of.previous, ahead_of.future
        else:
            previous = (smoothed, full[1], crop_valid, (current, shape.normals()))
            ahead = None
        if t == 0:
            first = previous
        run.last = TrackedFrame(
            index=t,
            fit=fit,
            seconds_forces=time.perf_counter() - frame_start - t_fit,
            seconds_fit=t_fit,
            quality=quality,
            refitted=refitted,
            polarity=options["polarity"],
            base_matched=None if run.base is None or t == 0 else shift is not None,
            base_shift_mm=None if t == 0 else shift,
        )
        yield run.last


def _fit_and_judge(
    levels: int,
    *,
    frame: tuple[Any, Any, Any],
    full: tuple[Any, Any],
    reference: DeformableShape,
    s: TrackingSettings,
    options: dict[str, Any],
    run: _Run,
    finest_terms: Any,
    evidence: tuple[Any, Any],
    t: int,
    then: Callable[[FitResult], None] | None = None,
) -> tuple[FitResult, tuple[FrameQuality, float, float], float]:
    """A frame fitted on ``levels`` levels: the fit, :func:`_judge`'s, seconds.

    ``then(fit)`` is called between the fit and the judge.
    """
    image, affine, valid = frame
    fit, seconds = _fit_levels(
        _pyramid(image, affine, valid, levels),
        reference,
        s,
        options,
        run.q,
        finest_terms,
        t == 0 and not s.fit_first,
    )
    if then is not None:
        then(fit)
    return fit, _judge(fit, full, valid, *evidence, reference, run, t, s), seconds


def _refit_is_better(
    again: FitResult, second: Any, fit: FitResult, judged: Any, run: _Run
) -> bool:
    """Whether a refit (``again``, judged ``second``) is kept over ``fit``."""
    return bool(
        second[0].confidence >= judged[0].confidence
        and again.mean_distance < fit.mean_distance
        and _no_worse(second, judged, run)
    )


def _no_worse(second: Any, judged: Any, run: _Run) -> bool:
    """Whether a refit's judgement (``second``) fails no check the first passed.

    No more flags and no new failure (a contour collapsed onto the edges of
    a coarse image is near them too, but it turns and jumps), and the same
    boundary: no further from the frames' typical inside / outside contrast
    (a CT surface moved onto the epicardium's clean edges is nearer them,
    its contrast 4x).
    """
    return bool(
        second[0].flagged <= judged[0].flagged
        and len(second[0].reasons) <= len(judged[0].reasons)
        and _contrast_change(second[1], run)
        <= _contrast_change(judged[1], run) + REFIT_CONTRAST
    )


TURNED_REFIT = 0.02
"""Least fraction of turned nodes (and twice the typical) that fits a frame
again with the boundary's own edge polarity alone (:func:`track`)."""


def _turned_round(
    s: TrackingSettings, t: int, quality: FrameQuality, run: _Run, options: Any
) -> bool:
    """Whether part of the wall turned round where every edge pulls (see above)."""
    typical = float(np.median(run.wrong_sides)) if run.wrong_sides else 0.0
    return bool(
        t > 0
        and options["polarity"] == "any"
        and run.wall_polarity in ("along", "against")
        and quality.wrong_side > max(TURNED_REFIT, 2.0 * typical)
    )


def _fewer_turned(second: Any, judged: Any, run: _Run) -> bool:
    """Whether a refit of the boundary's own polarity is kept (fewer turned nodes)."""
    return bool(
        second[0].wrong_side < judged[0].wrong_side and _no_worse(second, judged, run)
    )


def _coarser_refit(shape: tuple[int, ...], levels: int) -> bool:
    """Whether a 3D frame's refit can start one level coarser than ``levels``.

    Not for 2D images (:func:`refit_levels`: coarser pixels lost the real
    echo clip sooner), and only where :func:`halve` can make one halving
    more (an axis of 16 voxels or more after ``levels - 1`` of them).
    """
    if np.count_nonzero(np.array(shape) > 1) < 3:
        return False
    return _halvings(shape) > levels - 1


REFIT_CONTRAST = 0.25
"""How much further (a fraction of the typical contrast) a refit's
inside/outside contrast may lie from the frames before than the first
fit's, for the refit to be kept (:func:`track`)."""


def _contrast_change(contrast: float, run: _Run) -> float:
    """``|contrast / typical - 1|``, the typical the median of the kept frames'."""
    if not run.contrasts:
        return 0.0
    typical = float(np.median(run.contrasts))
    return abs(contrast / typical - 1.0) if typical != 0 else 0.0


def _needs_refit(
    s: TrackingSettings, t: int, fit: FitResult, quality: FrameQuality, run: _Run
) -> bool:
    """A one-level frame (without block matching) flagged or far from its edges."""
    typical = float(np.median(run.distances)) if run.distances else math.inf
    return (
        s.levels == 1
        and s.matching == 0  # block matching searches +-6 mm already
        and s.anchor == 0
        and t > 0
        and (quality.flagged or fit.mean_distance > REFIT_DISTANCE * typical)
    )


def _flag(quality: FrameQuality, reason: str) -> FrameQuality:
    """``quality`` flagged for one more reason."""
    return replace(quality, flagged=True, reasons=(*quality.reasons, reason))


def _rms_radius(points: Any) -> float:
    """The RMS distance (mm) of ``points (N, 3)`` from their centroid."""
    x = np.asarray(points, dtype=np.float64)
    return float(np.sqrt(((x - x.mean(axis=0)) ** 2).sum(axis=1).mean()))


def _judge(
    fit: FitResult,
    full: tuple[Any, Any],
    crop_valid: Any,
    matcher: Any,
    watched: Any,
    reference: DeformableShape,
    run: _Run,
    t: int,
    s: TrackingSettings,
) -> tuple[FrameQuality, float, float]:
    """The frame's confidence, its raw contrast and its size (``run`` unchanged)."""
    shape = fit.surface
    nodes = shape.nodes
    size = float(shape.area() if hasattr(shape, "area") else shape.volume())
    wall = supported_nodes(shape)  # a carried valve plane has blood on both sides
    contrast, per_node = band_measures(
        full[0], full[1], nodes[wall], shape.normals()[wall], valid=crop_valid
    )
    typical = float(np.median(run.contrasts)) if t else contrast
    turned = wrong_side_fraction(per_node, np.sign(typical))
    ncc = None
    if matcher is not None:
        ncc = float(np.median(matcher.ncc(nodes[watched])))
    quality = frame_quality(
        contrast=contrast,
        contrast_typical=typical,
        ncc=ncc,
        ncc_history=run.history,
        intersecting=self_intersects(shape, reference),
        size=size,
        size_before=run.size_before,
        largest=max(run.largest, size),
        wrong_side=turned,
        wrong_side_typical=float(np.median(run.wrong_sides)) if t else turned,
        far=fit.far_distance,
        far_first=run.far_first if t else fit.far_distance,
        voxel=_voxel(*full),
        radius=_rms_radius(nodes[wall]),
    )
    return quality, contrast, size


def _learned_polarity(
    shape: DeformableShape, image: Any, affine: Any, valid: Any
) -> str:
    """The edge polarity of the region ``shape`` outlines on the first frame.

    From the intensity statistics just inside and outside it, at the nodes
    the image supports; ``"any"`` where there are too few samples to learn.
    """
    try:
        model = _wall_region(shape, image, affine, valid)
    except InputError:  # the shape lies (almost) wholly outside the image
        return "any"
    return model.polarity


def _wall_region(
    shape: DeformableShape, image: Any, affine: Any, valid: Any, reach: float = 5.0
) -> RegionModel:
    """:func:`learn_region` at the nodes the image supports (``supported_nodes``)."""
    wall = supported_nodes(shape)  # beyond a carried valve plane is blood
    return learn_region(
        image,
        affine,
        shape.nodes[wall],
        shape.normals()[wall],
        reach=reach,
        valid=valid,
    )


def _remember(
    run: _Run,
    fit: FitResult,
    judged: tuple[FrameQuality, float, float],
    matched: bool,
    t: int,
    s: TrackingSettings,
    full: tuple[Any, Any],
    crop_valid: Any,
) -> None:
    """Carry the kept frame's measures on (the first frame's: the region too).

    ``judged`` is :func:`_judge`'s result; ``matched``: the frame had a patch
    correlation (every frame after the first).
    """
    quality, contrast, size = judged
    if t == 0:
        run.far_first = fit.far_distance
    if t == 0 and s.region > 0:
        run.region = _wall_region(fit.surface, *full, crop_valid, s.region_reach)
    if t == 0 or not quality.flagged:
        run.contrasts.append(contrast)
        run.wrong_sides.append(quality.wrong_side)
    if matched and not quality.flagged:
        run.history.append(quality.ncc)
    if not quality.flagged:
        run.distances.append(fit.mean_distance)
    run.largest = max(run.largest, size)
    run.size_before = size
