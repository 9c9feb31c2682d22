import numpy as np
import pytest

from modalmotion import InputError, Lattice
from modalmotion.imaging import HeartPhantom
from modalmotion.imaging.analysis import motion_spectrum


def test_spectrum_matches_explicit_truncation():
    lat = Lattice.cylinder(6, 8)
    rng = np.random.default_rng(0)
    x = rng.standard_normal((5, 48, 3))
    spec = motion_spectrum(lat, x)
    u = x - x[:1]
    assert spec.cumulative[0] == 0.0
    assert spec.cumulative[-1] == pytest.approx(1.0)
    assert spec.rms_displacement_mm == pytest.approx(np.sqrt(np.mean(u**2)))
    for p in (1, 7, 20, 48):
        modes = lat.lowest_modes(p)
        rec = np.stack([modes.reconstruct(modes.project(ut)) for ut in u])
        assert spec.rms_error_mm[p] == pytest.approx(
            np.sqrt(np.mean((u - rec) ** 2)), abs=1e-12
        )
    assert spec.modes_for(1.0) <= 48


def test_true_phantom_motion_needs_few_modes():
    p = HeartPhantom()
    h = np.linspace(0, 1, 24)[:, None]
    psi = np.linspace(0, 2 * np.pi, 48, endpoint=False)[None, :]
    x = np.array(
        [p.material_points(0.0, h, psi, t / 20).reshape(-1, 3) for t in range(20)]
    )
    spec = motion_spectrum(Lattice.cylinder(24, 48), x)
    assert spec.modes_for(0.95) <= 10
    assert spec.modes_for(0.99) <= 20
    assert np.all(np.diff(spec.rms_error_mm) <= 1e-12)


def test_bad_input():
    with pytest.raises(InputError, match=r"must be \(T, 48, 3\)"):
        motion_spectrum(Lattice.cylinder(6, 8), np.zeros((3, 47, 3)))
    with pytest.raises(InputError, match="do not move"):
        motion_spectrum(Lattice.cylinder(6, 8), np.zeros((3, 48, 3)))
