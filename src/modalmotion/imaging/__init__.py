"""Imaging: synthetic and real 3D+time images as arrays with a voxel-to-mm affine.

Builds on :mod:`modalmotion.core` and :mod:`modalmotion.dynamics`; takes and
returns arrays (never paths): reading and writing files is :mod:`modalmotion.io`.
"""

from __future__ import annotations

from modalmotion.imaging.contour import LatticeContour, contour_from_mask
from modalmotion.imaging.echo_phantom import EchoPhantom, echo_phantom
from modalmotion.imaging.edges import (
    EdgeMap,
    canny_edges,
    edge_map,
    mask_boundary,
    smoothed_gradient,
)
from modalmotion.imaging.fit import (
    FitResult,
    fit_surface,
    surface_normals,
    track_surface,
)
from modalmotion.imaging.phantom import (
    CohortSubject,
    HeartPhantom,
    HeartTruth,
    draw_cohort,
    heart_phantom,
)
from modalmotion.imaging.pipeline import TrackingSettings, track
from modalmotion.imaging.scoring import (
    ContourScore,
    SurfaceScore,
    score_contour,
    score_contour_on_mask,
    score_surface,
    score_track,
    score_track_on_masks,
)
from modalmotion.imaging.surface import (
    LatticePatch,
    LatticeSurface,
    cylinder_faces,
    cylinder_from_mask,
    plane_faces,
    plane_from_mask,
    sphere_from_mask,
)

__all__ = [
    "CohortSubject",
    "ContourScore",
    "EchoPhantom",
    "EdgeMap",
    "FitResult",
    "HeartPhantom",
    "HeartTruth",
    "LatticeContour",
    "LatticePatch",
    "LatticeSurface",
    "SurfaceScore",
    "TrackingSettings",
    "canny_edges",
    "contour_from_mask",
    "cylinder_faces",
    "cylinder_from_mask",
    "draw_cohort",
    "echo_phantom",
    "edge_map",
    "fit_surface",
    "heart_phantom",
    "mask_boundary",
    "plane_faces",
    "plane_from_mask",
    "score_contour",
    "score_contour_on_mask",
    "score_surface",
    "score_track",
    "score_track_on_masks",
    "smoothed_gradient",
    "sphere_from_mask",
    "surface_normals",
    "track",
    "track_surface",
]
