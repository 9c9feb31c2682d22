"""The heart phantom: kinematics against the specification, images against truth."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from modalmotion import InputError
from modalmotion.imaging import HeartPhantom, heart_phantom


def test_kinematic_parameters_are_exact():
    p = HeartPhantom()
    phase = np.linspace(0, 1, 401)
    v = p.volume_fraction(phase)
    assert v.max() == pytest.approx(1.0)
    assert v.min() == pytest.approx(0.4, abs=1e-3)  # EF 60 %
    assert phase[np.argmin(v)] == pytest.approx(0.35, abs=0.01)  # end-systole
    ed, es = p.shape_at(0.0), p.shape_at(0.35)
    assert (es["a_epi"] - es["a"]) / (ed["a_epi"] - ed["a"]) == pytest.approx(1.4)
    length = lambda g: g["c"] + g["z_base"]  # noqa: E731
    assert 1 - length(es) / length(ed) == pytest.approx(0.15)
    # the epicardial apex stays put
    assert ed["shift"] - ed["c_epi"] == pytest.approx(es["shift"] - es["c_epi"])


def test_volume_curve_has_the_cardiac_phases():
    v = HeartPhantom().volume_fraction(np.linspace(0, 1, 101))
    d = np.diff(v)
    assert np.all(d[:34] < 0)  # ejection
    assert d[36:54].mean() > 3 * abs(d[56:79].mean())  # rapid filling, then diastasis
    assert d[81:99].mean() > abs(d[56:79].mean())  # atrial kick


def test_cavity_volume_of_the_shape_matches_the_curve():
    # count sub-millimetre points inside the cavity: the analytic volume is exact
    p = HeartPhantom()
    h = 0.5
    axes = [
        np.arange(-40, 40, h) + h / 2,
        np.arange(-40, 40, h) + h / 2,
        np.arange(-60, 30, h) + h / 2,
    ]
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), -1)
    for phase in (0.0, 0.35, 0.7):
        counted = p.cavity_mask(pts, phase).sum() * h**3 / 1e3
        assert counted == pytest.approx(
            120.0 * float(p.volume_fraction(phase)), rel=5e-3
        )


def test_twist_of_material_points():
    p = HeartPhantom(twist=12.0)
    psi = np.linspace(0, 2 * np.pi, 16, endpoint=False)

    def angle(h, phase):
        x = p.material_points(0.0, h, psi, phase)
        return np.unwrap(np.arctan2(x[:, 1], x[:, 0]))

    # twist is linear in height: +6 degrees at the apex (h = 0), -6 at the base
    near_apex = np.mean(angle(0.1, 0.35) - angle(0.1, 0.0))
    base = np.mean(angle(1.0, 0.35) - angle(1.0, 0.0))
    assert np.rad2deg(near_apex - base) == pytest.approx(12.0 * 0.9)
    apex = near_apex
    assert np.rad2deg(apex) > 0 > np.rad2deg(base)


def test_sequence_images_and_truth_agree():
    images, affine, mask0, truth = heart_phantom(
        frames=8, size=40, noise=0.0, blur=0.0, rng=1
    )
    assert images.shape == (40, 40, 40, 8)
    assert images.dtype == np.float32
    assert_allclose(np.diag(affine)[:3], 144 / 40)
    voxel_ml = np.prod(np.diag(affine)[:3]) / 1e3
    # without noise or blur, bright voxels of the LV cavity track the true volume
    assert mask0.sum() * voxel_ml == pytest.approx(truth.volumes_ml[0], rel=0.05)
    assert truth.endocardium.shape == (8, 24, 48, 3)
    assert truth.trajectories.shape == (8, 500, 3)
    # every true endocardial point lies on the cavity boundary of its frame
    from modalmotion.imaging.phantom import HeartPhantom as P

    p = P()
    for t in (0, 3):
        x = truth.endocardium[t, 1:-1]  # off the apex and base rim
        g = p.shape_at(t / 8)
        rho2 = x[..., 0] ** 2 + x[..., 1] ** 2
        z = x[..., 2] - g["shift"]
        assert_allclose(rho2 / g["a"] ** 2 + z**2 / g["c"] ** 2, 1.0, atol=1e-12)


def test_noise_and_anisotropic_voxels():
    a, aff, _, _ = heart_phantom(frames=2, spacing=(3.0, 3.0, 6.0), noise=0.05, rng=3)
    b, _, _, _ = heart_phantom(frames=2, spacing=(3.0, 3.0, 6.0), noise=0.05, rng=3)
    assert a.shape[:3] == (48, 48, 24)
    assert_allclose(np.diag(aff)[:3], [3.0, 3.0, 6.0])
    np.testing.assert_array_equal(a, b)  # seeded
    background = a[:4, :4, :4, 0]
    # Rician noise on the 0.08 background: positive, spread about the noise level
    assert background.min() > 0
    assert 0.02 < background.std() < 0.08


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"frames": 1}, r"frames=1 is out of range"),
        ({"size": 4}, r"size=4 is out of range"),
        ({"noise": -0.1}, r"noise=-0\.1 must be a finite number >= 0"),
        (
            {"spacing": (1.0, 0.0, 1.0)},
            r"spacing\[1\]=0\.0 must be a finite number > 0",
        ),
        ({"params": None, "spacing": (1.0, 1.0)}, r"must have 3 values"),
    ],
)
def test_bad_input(kwargs, message):
    with pytest.raises(InputError, match=message):
        heart_phantom(**kwargs)


def _material_sample(seed, n, *, depth, height):
    """Random material coordinates ``(lam, height, psi)`` in the given ranges."""
    rng = np.random.default_rng(seed)
    return (
        rng.uniform(*depth, n),
        rng.uniform(*height, n),
        rng.uniform(0, 6.28, n),
    )


def test_bad_parameters():
    with pytest.raises(InputError, match=r"ef=1\.2 must lie strictly between 0 and 1"):
        HeartPhantom(ef=1.2)


def test_material_coordinates_invert_material_points():
    p = HeartPhantom(twist=20.0)
    lam, h, psi = _material_sample(0, 200, depth=(0.05, 0.95), height=(0.1, 0.95))
    for phase in (0.0, 0.2, 0.35):
        xyz = p.material_points(lam, h, psi, phase)
        back = p.material_coordinates(xyz, phase)
        assert_allclose(back[0], lam, atol=1e-6)
        assert_allclose(back[1], h, atol=1e-6)
        assert_allclose(np.mod(back[2] - psi + np.pi, 2 * np.pi) - np.pi, 0, atol=1e-6)


def test_atrium_removes_the_base_edge_and_keeps_the_truth():
    plain = HeartPhantom()
    real = HeartPhantom(atrium=True)
    g = real.shape_at(0.0)
    # just above the base plane, on the long axis: background without, blood with
    above = np.array([[0.0, 0.0, g["z_base"] + g["shift"] + 2.0]])
    assert plain.labels(above, 0.0)[0] < 0.2
    assert real.labels(above, 0.0)[0] == pytest.approx(1.0)
    # the cavity itself (the truth) is unchanged
    assert_allclose(real.cavity_boundary(0.3), plain.cavity_boundary(0.3))


def test_apex_recession_and_breathing_move_the_truth():
    p = HeartPhantom(apex_recession=8.0)
    ed, es = p.shape_at(0.0), p.shape_at(0.35)
    apex = lambda g: g["shift"] - g["c_epi"]  # noqa: E731
    assert apex(es) - apex(ed) == pytest.approx(8.0)
    q = HeartPhantom(breathing=5.0, breathing_period_s=4.0)
    images, _, _, truth = heart_phantom(frames=4, size=32, params=q, noise=0.0)
    assert truth.offsets is not None
    assert_allclose(
        np.linalg.norm(truth.offsets, axis=1),
        5 * np.abs(np.sin(2 * np.pi * truth.times / 4)),
    )
    # every true point carries the frame's offset; the image moves with it
    still, *_ = heart_phantom(frames=4, size=32, params=HeartPhantom(), noise=0.0)
    _, _, _, still_truth = heart_phantom(frames=4, size=32, noise=0.0)
    for t in range(4):
        assert_allclose(
            truth.endocardium[t] - still_truth.endocardium[t],
            np.broadcast_to(truth.offsets[t], truth.endocardium[t].shape),
            atol=1e-9,
        )
    assert not np.allclose(images[..., 1], still[..., 1])


def test_speckle_moves_with_the_wall():
    # the myocardium's texture is attached to the material: a point's texture
    # value is the same in every frame, the blood's is drawn anew
    p = HeartPhantom(speckle=1.0)
    from modalmotion.imaging.phantom import _material_texture

    texture = _material_texture(1.0, np.random.default_rng(3))
    lam, h, psi = _material_sample(1, 50, depth=(0.2, 0.8), height=(0.2, 0.8))
    values = []
    for phase in (0.0, 0.2, 0.35):
        xyz = p.material_points(lam, h, psi, phase)
        values.append(p.labels(xyz, phase, texture=texture))
    assert_allclose(values[0], values[1], rtol=1e-6)
    assert_allclose(values[0], values[2], rtol=1e-6)
    assert np.std(values[0]) > 0.1 * np.mean(values[0])  # textured


def test_papillary_muscles_lie_inside_the_cavity():
    p = HeartPhantom(papillary=True)
    axes = [np.arange(-40, 40, 1.0)] * 2 + [np.arange(-50, 30, 1.0)]
    xyz = np.stack(np.meshgrid(*axes, indexing="ij"), -1)
    muscle = np.isclose(p.labels(xyz, 0.2), 0.35) & p.cavity_mask(xyz, 0.2)
    assert 200 < muscle.sum() < 5000  # two muscles of a few cm^3, within the cavity


def test_tags_are_dark_lines_at_the_end_diastolic_grid_and_fade():
    """SPAMM tags: dark lines at the end-diastolic grid, fading as T1.

    Dark where a material point's ED x or y is half a spacing off the grid,
    unmodulated where both are on it.
    """
    from modalmotion.imaging.phantom import TAG_T1_S, _tag_texture

    p = HeartPhantom(tags=8.0)
    lam, h, psi = _material_sample(4, 400, depth=(0.1, 0.9), height=(0.1, 0.9))
    x0 = p.material_points(lam, h, psi, 0.0)
    grid = np.cos(np.pi * x0[:, 0] / 8.0) ** 2 * np.cos(np.pi * x0[:, 1] / 8.0) ** 2
    for t in (0.0, 0.3):
        fade = np.exp(-t / TAG_T1_S)
        value = _tag_texture(p, t)(lam, h, psi)
        assert_allclose(value, 1 - fade * (1 - grid), atol=1e-12)
    # the same material points keep their tag value as the wall moves
    texture = _tag_texture(p, 0.0)
    values = [
        p.labels(p.material_points(lam, h, psi, phase), phase, texture=texture)
        for phase in (0.0, 0.35)
    ]
    assert_allclose(values[0], values[1], rtol=1e-6)
    assert values[0].min() < 0.2 * values[0].max()  # the lines are dark
    with pytest.raises(InputError, match=r"tags=1\.0 mm must be 0"):
        HeartPhantom(tags=1.0)
