"""Fitting and tracking the phantom's endocardium (known motion)."""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from modalmotion.imaging import (
    HeartPhantom,
    canny_edges,
    cylinder_from_mask,
    edge_map,
    heart_phantom,
)
from modalmotion.imaging.fit import fit_surface, surface_normals, track_surface


def true_endocardium(phase):
    h = np.linspace(0, 1, 300)[:, None]
    psi = np.linspace(0, 2 * np.pi, 400, endpoint=False)[None, :]
    return cKDTree(HeartPhantom().material_points(0.0, h, psi, phase).reshape(-1, 3))


@pytest.mark.slow
def test_tracking_follows_the_true_endocardium():
    frames = 10
    images, affine, mask0, truth = heart_phantom(frames=frames, size=64, rng=0)
    voxel = float(np.diag(affine)[0])
    reference = cylinder_from_mask(mask0, affine)

    def maps():
        for t in range(frames):
            edges, _ = canny_edges(
                images[..., t], affine, sigma=voxel, low=0.1, high=0.25
            )
            yield edge_map(edges, affine)

    fits = track_surface(reference, maps(), n_modes=60, stiffness=0.02)
    assert len(fits) == frames
    for t, fit in enumerate(fits):
        assert fit.converged, t
        distance, _ = true_endocardium(t / frames).query(fit.surface.nodes)
        assert distance.mean() < 0.5 * voxel, (t, distance.mean() / voxel)
    volumes = np.array([f.surface.volume() / 1e3 for f in fits])
    assert volumes[0] == pytest.approx(truth.volumes_ml[0], rel=0.08)
    # systole: the tracked volume falls with the true one
    es = int(np.argmin(truth.volumes_ml))
    assert volumes[es] == pytest.approx(truth.volumes_ml[es], rel=0.15)


def test_fit_recovers_a_sphere_from_a_smaller_start():
    shape = np.array([40, 40, 40])
    affine = np.diag([1.0, 1.0, 1.0, 1.0])
    affine[:3, 3] = -(shape - 1) / 2
    idx = np.indices(shape).reshape(3, -1).T
    xyz = (idx + affine[:3, 3]).reshape(*shape, 3)
    r = np.linalg.norm(xyz, axis=-1)
    edges, _ = canny_edges((r < 12).astype(float), affine, sigma=1.0)
    start = cylinder_from_mask(r < 9, affine, grid=(16, 32))
    fit = fit_surface(start, edge_map(edges, affine), n_modes=30, stiffness=0.0)
    radius = np.linalg.norm(fit.surface.nodes, axis=1)
    assert fit.converged
    assert abs(radius.mean() - 12.0) < 0.6
    assert fit.mean_distance < 0.5
    normals = surface_normals(fit.surface)
    assert np.all(np.einsum("ij,ij->i", normals, fit.surface.nodes) > 0)  # outward


@pytest.mark.slow
def test_closed_surface_tracks_the_ejection_fraction():
    from modalmotion.imaging.surface import sphere_from_mask

    frames = 10
    images, affine, mask0, truth = heart_phantom(frames=frames, size=64, rng=0)
    voxel = float(np.diag(affine)[0])
    maps = [
        edge_map(
            canny_edges(images[..., t], affine, sigma=voxel, low=0.1, high=0.25)[0],
            affine,
        )
        for t in range(frames)
    ]
    fits = track_surface(
        sphere_from_mask(mask0, affine), maps, n_modes=60, stiffness=0.02
    )
    volumes = np.array([f.surface.volume() / 1e3 for f in fits])
    true_ef = 1 - truth.volumes_ml.min() / truth.volumes_ml.max()
    ef = 1 - volumes.min() / volumes.max()
    assert abs(ef - true_ef) < 0.03
    assert int(np.argmin(volumes)) == int(np.argmin(truth.volumes_ml))
    assert volumes[0] == pytest.approx(truth.volumes_ml[0], rel=0.08)
