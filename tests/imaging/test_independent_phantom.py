"""Tracking a phantom that ``heart_phantom`` did not make: no setting was chosen on it.

An ellipsoidal cavity inside an ellipsoidal wall 8 mm thick, shortening
18 % across and 10 % along its axis over a cosine cycle (ejection fraction
39.5 %), its own grey levels (a bright or a dark cavity), Gaussian blur of
1 mm and additive Gaussian noise, optionally tilted in the world. Written
for the hostile-input sweep of the release notes (``docs/changelog.md``),
none of the tracker's defaults looked at it. The issue's targets: every
frame's mean node distance to the true cavity <= 0.4 voxel, the 95th
percentile <= 1.2, the ejection fraction within 2 points. The same
ellipsoid with a speckled wall that twists with it found the texture
preset's patch term too weak against the elastic model (a twin of it, in
the release notes, chose its weight of 2): the twist within 2 degrees.
"""

import numpy as np
import pytest
import scipy.ndimage as ndi
from scipy.spatial import cKDTree

from modalmotion.imaging import sphere_from_mask
from modalmotion.imaging.pipeline import track

FRAMES = 12


def _semi_axes(t: int) -> np.ndarray:
    """The cavity's semi-axes (mm) at frame ``t`` of the cycle."""
    s = (1 - np.cos(2 * np.pi * t / FRAMES)) / 2
    return np.array([20 * (1 - 0.18 * s), 18 * (1 - 0.18 * s), 34 * (1 - 0.10 * s)])


def _turn(tilt: float) -> np.ndarray:
    """World rotation by ``tilt`` degrees about y (the ellipsoid's frame to world)."""
    c, s = np.cos(np.radians(tilt)), np.sin(np.radians(tilt))
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _ellipsoid_sequence(*, voxel, levels, noise, tilt, rng):
    """Frames ``(X, Y, Z)`` float32, the affine and the first frame's cavity mask."""
    n = int(96 / voxel)
    axis = (np.arange(n) - n / 2 + 0.5) * voxel
    world = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1)
    local = world @ _turn(tilt)  # rows: world -> the ellipsoid's own frame
    cavity, wall, outside = levels
    frames = []
    for t in range(FRAMES):
        a = _semi_axes(t)
        r_in = np.linalg.norm(local / a, axis=-1)
        r_out = np.linalg.norm(local / (a + 8.0), axis=-1)
        image = np.where(r_in < 1, cavity, np.where(r_out < 1, wall, outside))
        image = ndi.gaussian_filter(image.astype(np.float64), 1.0 / voxel)
        frames.append((image + rng.normal(0.0, noise, image.shape)).astype(np.float32))
        if t == 0:
            mask = r_in < 1
    affine = np.diag([voxel, voxel, voxel, 1.0])
    affine[:3, 3] = axis[0]
    return frames, affine, mask


def _true_cavity(t: int, tilt: float, rng) -> cKDTree:
    """Points 0.2 mm apart or closer on the true cavity boundary at frame ``t``."""
    u = rng.normal(size=(200_000, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    return cKDTree((u * _semi_axes(t)) @ _turn(tilt).T)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("voxel", "levels", "noise", "tilt"),
    [
        (1.5, (200.0, 80.0, 20.0), 40.0, 0.0),  # bright cavity, SNR 3 at the wall
        (1.5, (20.0, 150.0, 60.0), 40.0, 35.0),  # dark cavity, tilted
        (2.5, (200.0, 80.0, 20.0), 15.0, 0.0),  # coarse voxels
    ],
    ids=["bright-noisy", "dark-tilted", "coarse"],
)
def test_an_ellipsoid_phantom_of_other_grey_levels_meets_the_targets(
    voxel, levels, noise, tilt
):
    rng = np.random.default_rng(7)
    frames, affine, mask = _ellipsoid_sequence(
        voxel=voxel, levels=levels, noise=noise, tilt=tilt, rng=rng
    )
    out = list(track(iter(frames), affine, sphere_from_mask(mask, affine)))
    assert not any(f.quality.flagged for f in out)
    for t, frame in enumerate(out):
        d, _ = _true_cavity(t, tilt, rng).query(frame.fit.surface.nodes)
        d /= voxel
        assert d.mean() <= 0.4, (t, d.mean())
        assert np.percentile(d, 95) <= 1.2, (t, np.percentile(d, 95))
    volumes = np.array([f.fit.surface.volume() for f in out])
    true = np.array([4 / 3 * np.pi * np.prod(_semi_axes(t)) for t in range(FRAMES)])
    ef = 100 * (1 - volumes.min() / volumes.max())
    true_ef = 100 * (1 - true.min() / true.max())
    assert abs(ef - true_ef) <= 2.0, (ef, true_ef)


def _speckle(rng, grid, grain):
    """Developed speckle on ``grid`` (mm): the modulus of smoothed complex noise."""
    g = grain / (grid[1] - grid[0])
    shape = (len(grid),) * 3
    f = np.abs(
        ndi.gaussian_filter(rng.normal(size=shape), g)
        + 1j * ndi.gaussian_filter(rng.normal(size=shape), g)
    )
    return f / f.mean()


def _twisting_speckled_sequence(*, voxel, twist, grain, rng):
    """The ellipsoid with a wall of speckle that moves and twists with it.

    Each point of the wall at frame ``t`` samples a fixed speckle volume at
    its end-diastolic (material) position: along each direction from the
    centre, the wall's fraction of the way from the cavity to the 8 mm
    outer surface is kept, and the material turns about the long axis by
    ``twist * s(t) * z / 34`` degrees (``s``: the cycle's contraction, 0 to
    1; ``z``: the height, -34 mm at the apex), so the apex and the base turn
    opposite ways. The blood's speckle is drawn anew every frame, as blood
    decorrelates.
    """
    n = int(96 / voxel)
    axis = (np.arange(n) - n / 2 + 0.5) * voxel
    x = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1)
    r = np.linalg.norm(x, axis=-1) + 1e-9
    u = x / r[..., None]
    grid = np.arange(-64.0, 64.01, 0.5)
    wall = _speckle(rng, grid, grain)
    a0 = _semi_axes(0)
    inner0 = 1 / np.linalg.norm(u / a0, axis=-1)
    outer0 = 1 / np.linalg.norm(u / (a0 + 8.0), axis=-1)
    frames = []
    for t in range(FRAMES):
        a = _semi_axes(t)
        inner = 1 / np.linalg.norm(u / a, axis=-1)
        outer = 1 / np.linalg.norm(u / (a + 8.0), axis=-1)
        fraction = (r - inner) / (outer - inner)
        r0 = np.where(
            r >= outer, r - outer + outer0, inner0 + fraction * (outer0 - inner0)
        )
        p0 = u * r0[..., None]
        turn = (
            np.radians(twist)
            * (1 - np.cos(2 * np.pi * t / FRAMES))
            / 2
            * p0[..., 2]
            / 34
        )
        c, s = np.cos(-turn), np.sin(-turn)
        p0 = np.stack(
            [
                c * p0[..., 0] - s * p0[..., 1],
                s * p0[..., 0] + c * p0[..., 1],
                p0[..., 2],
            ],
            -1,
        )
        texture = ndi.map_coordinates(
            wall, ((p0 - grid[0]) / 0.5).reshape(-1, 3).T, order=1
        ).reshape(r.shape)
        blood = rng.rayleigh(0.8, r.shape)
        image = np.where(
            r < inner,
            20 * (0.1 + 0.9 * blood),
            np.where(r < outer, 150.0, 50.0) * (0.1 + 0.9 * texture),
        )
        image = ndi.gaussian_filter(image, 0.6) + rng.normal(0.0, 5.0, r.shape)
        frames.append(image.astype(np.float32))
        if t == 0:
            mask = r < inner
    affine = np.diag([voxel, voxel, voxel, 1.0])
    affine[:3, 3] = axis[0]
    return frames, affine, mask


@pytest.mark.slow
@pytest.mark.parametrize("grain", [1.2, 2.0])
def test_the_texture_preset_follows_the_twist_of_an_ellipsoid_it_was_not_chosen_on(
    grain,
):
    # the texture preset's patch term weighed as the edges (1, before this
    # test) recovered 6.2 / 6.6 of these 10 degrees; twice that, 8.2 / 8.3
    from modalmotion.imaging.pipeline import TrackingSettings

    rng = np.random.default_rng(3)
    frames, affine, mask = _twisting_speckled_sequence(
        voxel=1.5, twist=10.0, grain=grain, rng=rng
    )
    settings = TrackingSettings.preset("texture")
    out = list(track(iter(frames), affine, sphere_from_mask(mask, affine), settings))
    assert not any(f.quality.flagged for f in out)
    for t, frame in enumerate(out):
        d, _ = _true_cavity(t, 0.0, rng).query(frame.fit.surface.nodes)
        assert d.mean() / 1.5 <= 0.4, t
        assert np.percentile(d, 95) / 1.5 <= 1.2, t
    start, end = out[0].fit.surface.nodes, out[FRAMES // 2].fit.surface.nodes
    turned = np.degrees(
        np.angle(
            np.exp(
                1j
                * (
                    np.arctan2(end[:, 1], end[:, 0])
                    - np.arctan2(start[:, 1], start[:, 0])
                )
            )
        )
    )
    away = np.hypot(start[:, 0], start[:, 1]) > 5.0  # the poles' angles mean little
    slope = np.polyfit(start[away, 2] / 34.0, turned[away], 1)[0]
    assert abs(slope - 10.0) <= 2.0, slope
