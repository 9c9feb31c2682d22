"""A tracked sequence as a record: nodes, sizes, quality, cycle, and its summary.

:class:`TrackRecord` gathers the frames that :func:`~modalmotion.imaging.pipeline.track`
yields (frame by frame, so an interrupted run keeps what is done) and
derives what a user reads: areas or volumes, the ejection fraction or
fractional area change overall and per beat (ED and ES found by
:func:`~modalmotion.imaging.cycles.cardiac_cycle`, flagged frames left
out), the per-frame confidence and the flagged frames, and the modal
spectrum of the motion. :func:`region_from_seed` grows the first frame's
region from a point, for users without a mask; :func:`region_on_grid`
carries a mask saved on another grid (a segmentation cropped to its
extent, a finer label map) onto the image's; :func:`require_on_image`
refuses a start shape drawn beside the image.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
import scipy.ndimage as ndi

from modalmotion._typing import BoolArray, FloatArray
from modalmotion.errors import InputError
from modalmotion.imaging._sampling import to_voxels
from modalmotion.imaging.analysis import motion_spectrum
from modalmotion.imaging.cycles import cardiac_cycle
from modalmotion.imaging.pipeline import TrackedFrame, TrackingSettings

__all__ = ["TrackRecord", "region_from_seed", "region_on_grid", "require_on_image"]


def region_on_grid(
    mask: Any, mask_affine: Any, shape: tuple[int, ...], affine: Any
) -> BoolArray:
    """A mask's region (values above 0.5) on another grid of the same world.

    Each voxel of the target grid takes the mask's trilinear value at its
    centre, 0 beyond the mask's grid, and is inside where that is above 0.5
    (the same region in world mm, whatever the two grids' origins, voxel
    sizes and orientations). A mask of one slice holds its plane: a point
    within half a slice of it takes the slice's value. Slice by slice,
    so the coordinates never take more than one slice's memory.

    Parameters
    ----------
    mask : array_like, shape (X', Y', Z')
        The mask's values.
    mask_affine, affine : array_like, shape (4, 4)
        Voxel to world (mm) of the mask and of the target grid.
    shape : tuple of int
        ``(X, Y, Z)`` of the target grid.

    Returns
    -------
    ndarray of bool, shape (X, Y, Z)
    """
    m = np.asarray(mask, dtype=np.float64)
    if m.ndim != 3:
        raise InputError(f"mask of shape {m.shape} must be 3D (X, Y, Z)")
    to_mask = np.linalg.solve(
        np.asarray(mask_affine, dtype=np.float64), np.asarray(affine, dtype=np.float64)
    )  # target voxel -> mask voxel
    nx, ny, nz = (int(v) for v in shape)
    ii, jj = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    plane = np.stack([ii.ravel(), jj.ravel(), np.zeros(ii.size)]).astype(np.float64)
    flat = [k for k in range(3) if m.shape[k] == 1]
    out = np.zeros((nx, ny, nz), dtype=bool)
    for z in range(nz):
        plane[2] = z
        vox = to_mask[:3, :3] @ plane + to_mask[:3, 3:4]
        beyond = np.zeros(vox.shape[1], dtype=bool)
        for k in flat:  # one slice: its plane, half a slice either side
            beyond |= np.abs(vox[k]) > 0.5
            vox[k] = 0.0
        values = ndi.map_coordinates(m, vox, order=1, mode="constant", cval=0.0)
        out[:, :, z] = ((values > 0.5) & ~beyond).reshape(nx, ny)
    return out


def region_from_seed(
    frame: Any, affine: Any, point: Any, *, threshold: float | None = None
) -> BoolArray:
    """The connected region around a world point (mm), holes filled.

    The frame is smoothed (1 voxel); the region is the connected component
    containing the point above ``threshold`` (default half the smoothed
    intensity at the point).
    """
    img = np.asarray(frame, dtype=np.float64)
    p = np.asarray(point, dtype=np.float64)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise InputError(f"seed {p.tolist()} must be three finite numbers x,y,z (mm)")
    a = np.asarray(affine, dtype=np.float64)
    ijk = np.rint(np.linalg.solve(a, np.append(p, 1.0))[:3]).astype(int)
    if np.any(ijk < 0) or np.any(ijk >= np.array(img.shape)):
        raise InputError(
            f"seed {p.tolist()} (voxel {ijk.tolist()}) is outside the image "
            f"{list(img.shape)}"
        )
    smooth = ndi.gaussian_filter(img, np.where(np.array(img.shape) > 1, 1.0, 0.0))
    level = 0.5 * float(smooth[tuple(ijk)]) if threshold is None else float(threshold)
    labels, _ = ndi.label(smooth > level)
    if labels[tuple(ijk)] == 0:
        raise InputError(f"seed {p.tolist()} lies below the threshold {level:.4g}")
    return np.asarray(ndi.binary_fill_holes(labels == labels[tuple(ijk)]), dtype=bool)


def require_on_image(
    points: Any, shape: Any, affine: Any, *, what: str, reach: float = 1.0
) -> None:
    """Refuse world points (mm) that lie beside an image rather than on it.

    A start shape (a traced polygon, a mesh) whose points lie beyond the
    image has no image force there: it would be tracked as the model alone
    and every frame flagged. Points up to ``reach`` voxels past the outer
    voxels' faces are accepted (a segmentation's mesh touching the border).

    Parameters
    ----------
    points : array_like, shape (N, 3)
        World points (mm).
    shape : tuple of int
        The image's shape ``(X, Y, Z)``.
    affine : array_like, shape (4, 4)
        Voxel to world (mm).
    what : str
        The points' name in the message (``"--contour 'lv.json'"``).
    reach : float, default 1.0
        Voxels allowed beyond the image.

    Raises
    ------
    InputError
        Naming how many points lie off the image, the first of them and the
        image's extent in world mm.
    """
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    n = np.asarray(shape, dtype=np.float64)[:3]
    vox = to_voxels(affine, p)
    off = np.any((vox < -0.5 - reach) | (vox > n - 0.5 + reach), axis=1)
    if not off.any():
        return
    a = np.asarray(affine, dtype=np.float64)
    corners = np.array(list(np.ndindex(2, 2, 2)), dtype=np.float64) * n - 0.5
    world = corners @ a[:3, :3].T + a[:3, 3]
    span = ", ".join(
        f"{axis} {lo:.4g} to {hi:.4g}"
        for axis, lo, hi in zip("xyz", world.min(0), world.max(0), strict=True)
    )
    first = ", ".join(f"{v:.4g}" for v in p[np.argmax(off)])
    raise InputError(
        f"{what}: {int(off.sum())} of {len(p)} points lie off the image, the first "
        f"at ({first}) mm, while the image spans {span} mm; give points in the "
        "image's world coordinates (mm)"
    )


@dataclass
class TrackRecord:
    """The frames of one tracking run, as they come.

    Attributes
    ----------
    start : LatticeSurface or LatticeContour
        The reference shape.
    times : ndarray, shape (T_total,)
        Seconds at every frame of the sequence.
    settings : TrackingSettings
    """

    start: Any
    times: FloatArray
    settings: TrackingSettings
    nodes: list[FloatArray] = field(default_factory=list)
    quality: list[dict[str, Any]] = field(default_factory=list)
    distances: list[float] = field(default_factory=list)
    seconds: list[float] = field(default_factory=list)
    refitted: list[int] = field(default_factory=list)
    polarity: str | None = None
    base: list[tuple[bool | None, float | None]] = field(default_factory=list)

    def add(self, frame: TrackedFrame) -> None:
        """Keep one tracked frame."""
        self.polarity = frame.polarity
        self.base.append((frame.base_matched, frame.base_shift_mm))
        if frame.refitted:
            self.refitted.append(len(self.nodes))
        self.nodes.append(np.array(frame.fit.surface.nodes, copy=True))
        self.quality.append(frame.quality.as_dict())
        self.distances.append(float(frame.fit.mean_distance))
        self.seconds.append(frame.seconds_forces + frame.seconds_fit)

    @property
    def planar(self) -> bool:
        """A contour in a 2D image (areas, FAC) rather than a surface (volumes, EF)."""
        return hasattr(self.start, "area")

    def positions(self) -> FloatArray:
        """Node positions ``(T, N, 3)`` (mm) of the frames done."""
        if not self.nodes:
            raise InputError("no frame was tracked")
        return np.asarray(np.stack(self.nodes))

    def sizes(self) -> FloatArray:
        """Area (mm^2) or volume (mL) per frame done."""
        shapes = (self.start.with_nodes(x) for x in self.nodes)
        if self.planar:
            return np.array([s.area() for s in shapes])
        return np.array([s.volume() / 1e3 for s in shapes])

    def cells(self) -> Any:
        """Segments (contours) or triangles (surfaces) of the shape."""
        return self.start.segments() if self.planar else self.start.faces()

    def spectrum(self, x: Any = None) -> Any:
        """The motion's modal spectrum (embedded surfaces: nested least squares).

        ``x``: the positions (default :meth:`positions`).
        """
        from modalmotion.core.embedded import EmbeddedModes
        from modalmotion.imaging.analysis import embedded_spectrum
        from modalmotion.imaging.surface import EmbeddedSurface

        x = self.positions() if x is None else x
        if not isinstance(self.start, EmbeddedSurface):  # a lattice shape
            return motion_spectrum(self.start.lattice, x)

        lattice = self.start.lattice
        modes = lattice.lowest_modes(min(100, lattice.n_nodes, len(x[0])))
        emb = EmbeddedModes(modes, self.start.origin, self.start.size)
        return embedded_spectrum(emb, x[0], x)

    def after(self, back: TrackRecord, times: Any) -> TrackRecord:
        """The frames tracked back from this run's first frame, then this run's.

        ``back`` tracked the sequence backward from the same start at the
        same frame (its frames ``K, K - 1, ...``: its first is this run's
        first, the same fit, left out). The record returned holds the frames
        in time order, from the earliest ``back`` reached.

        Parameters
        ----------
        back : TrackRecord
            The backward run, of the same start and settings.
        times : array_like, shape (T,)
            Seconds at every frame from the earliest one ``back`` reached.

        Returns
        -------
        TrackRecord
        """
        if back.start is not self.start or not back.nodes or not self.nodes:
            raise InputError("a backward run joins a forward one of the same start")
        n = len(back.nodes) - 1  # the frames before this run's first
        return TrackRecord(
            start=self.start,
            times=np.asarray(times, dtype=np.float64),
            settings=self.settings,
            nodes=back.nodes[:0:-1] + self.nodes,
            quality=back.quality[:0:-1] + self.quality,
            distances=back.distances[:0:-1] + self.distances,
            seconds=back.seconds[:0:-1] + self.seconds,
            refitted=sorted(n - i for i in back.refitted if i > 0)
            + [n + i for i in self.refitted],
            polarity=self.polarity,
            base=back.base[:0:-1] + self.base,
        )

    def flagged(self) -> list[int]:
        """Frames whose confidence checks failed."""
        return [t for t, q in enumerate(self.quality) if q["flagged"]]

    def base_summary(self) -> dict[str, Any]:
        """What the base term (:mod:`~modalmotion.imaging.base`) found, per frame.

        ``base_term``: whether the run had one (a carried cap whose first
        frame showed the wall's end); ``base_shift_mm``: the annulus's motion
        along the long axis found at each frame (``None`` at the first frame
        and where none was found); ``base_unmatched_frames``: the frames where
        it found no match, so that the carried base followed the model alone
        (not flagged: the other checks judge the fit).
        """
        pad = [(None, None)] * (len(self.nodes) - len(self.base))  # (built without)
        both = pad + self.base
        return {
            "base_term": any(m is not None for m, _ in both),
            "base_shift_mm": [s for _, s in both],
            "base_unmatched_frames": [t for t, (m, _) in enumerate(both) if m is False],
        }

    def summary(self) -> dict[str, Any]:
        """The run's figures under the keys ``summary.json`` documents."""
        x = self.positions()
        sizes = self.sizes()
        times = self.times[: len(x)]
        flagged = self.flagged()
        change = float(100 * (1 - sizes.min() / sizes.max()))
        out: dict[str, Any] = {}
        if self.planar:
            out["areas_mm2"] = sizes.tolist()
            out["fractional_area_change_percent"] = change
        else:
            out["volumes_ml"] = sizes.tolist()
            out["edv_ml"] = float(sizes.max())
            out["esv_ml"] = float(sizes.min())
            out["ejection_fraction_percent"] = change
        metric = "fractional area change" if self.planar else "ejection fraction"
        out |= {
            "frame_times_s": times.tolist(),
            "confidence": [q["confidence"] for q in self.quality],
            "frame_quality": self.quality,
            "flagged_frames": flagged,
            "reliable": not flagged,
            "reliability": (
                f"the {metric} is unreliable: {len(flagged)} frame(s) flagged "
                f"({', '.join(str(t) for t in flagged[:10])}"
                f"{', ...' if len(flagged) > 10 else ''})"
                if flagged
                else "every frame passed the confidence checks"
            ),
            "mean_edge_distance_mm": self.distances,
            "refitted_frames": self.refitted,
            **self.base_summary(),
            "seconds_per_frame": float(np.median(self.seconds)),
            "edge_polarity": self.polarity,  # the one used (settings: "auto")
            "settings": {  # the keys of earlier releases, then every field
                "stiffness": self.settings.stiffness,
                "sigma_voxels": self.settings.sigma,
                "margin_mm": self.settings.margin,
                "metric": self.settings.metric,
                "levels": self.settings.levels,
            }
            | asdict(self.settings),
        }
        if len(x) >= 4:
            cycle = cardiac_cycle(sizes, times, exclude=flagged)
            if cycle.beats:
                out["cycle"] = cycle.as_dict()
                out["per_beat_change_percent"] = [
                    round(b.change_percent, 2) for b in cycle.beats
                ]
        if len(x) > 1 and np.ptp(x, axis=0).max() > 0:
            spectrum = self.spectrum(x)
            out["modes_for_95_percent"] = spectrum.modes_for(0.95)
            out["modes_for_99_percent"] = spectrum.modes_for(0.99)
        return out
