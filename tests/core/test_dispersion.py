import numpy as np
import pytest
from numpy.testing import assert_allclose

from modalmotion import InputError, Lattice, dispersion_along_axis
from modalmotion.core import allowed_wavenumbers, chain_omega


@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("n", [1, 2, 5, 6])
def test_discrete_points_are_the_chain_eigenvalues(n, closed):
    lat = Lattice.chain(n, closed=closed, stiffness=2.0, mass=0.5)
    curve = dispersion_along_axis(lat, 0)
    assert_allclose(
        np.sort(curve.omega_modes**2), lat.lowest_modes(n).omega2, atol=1e-12
    )


def test_axes_of_an_anisotropic_lattice():
    lat = Lattice.cylinder(6, 8, stiffness=(1.0, 3.0))
    modes = lat.lowest_modes(lat.n_nodes)
    for axis in (0, 1):
        curve = dispersion_along_axis(lat, axis)
        on_axis = [i for i, k in enumerate(modes.wavenumbers) if k[1 - axis] == 0]
        assert_allclose(
            np.sort(curve.omega_modes**2), modes.omega2[on_axis], atol=1e-12
        )


def test_long_waves_are_sound_waves():
    # omega = a sqrt(K/M) |k| for small k (report eq. 27)
    k = np.array([1e-4, -2e-4])
    assert_allclose(
        chain_omega(k, stiffness=4.0, mass=1.0, spacing=0.5),
        0.5 * 2.0 * np.abs(k),
        rtol=1e-8,
    )
    assert chain_omega(np.pi) == pytest.approx(2.0)  # zone boundary: 2 sqrt(K/M)


def test_brillouin_zone():
    p, k = allowed_wavenumbers(6, closed=True, spacing=2.0)
    assert p.tolist() == [-2, -1, 0, 1, 2, 3]
    assert_allclose(k, 2 * np.pi * p / 12)
    p, _ = allowed_wavenumbers(5, closed=True)
    assert p.tolist() == [-2, -1, 0, 1, 2]
    assert allowed_wavenumbers(4, closed=False)[0].tolist() == [0, 1, 2, 3]


def test_bad_axis():
    with pytest.raises(InputError, match=r"axis=2 is out of range"):
        dispersion_along_axis(Lattice.plane(3, 3), 2)
