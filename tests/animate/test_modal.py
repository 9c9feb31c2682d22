"""Modal animation: keys exact with all modes, truncation as in the analysis."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from modalmotion import InputError, Lattice, truncation_error
from modalmotion.animate import ModalAnimation, drive


def states(lattice, k=4, seed=0):
    rng = np.random.default_rng(seed)
    base = rng.standard_normal((lattice.n_nodes, 3)) * 10
    smooth = np.cumsum(rng.standard_normal((k, lattice.n_nodes, 3)), axis=1) * 0.1
    return base[None] + smooth


@pytest.mark.parametrize(
    "lattice",
    [Lattice.cylinder(6, 10), Lattice.plane(5, 7), Lattice.chain(12, closed=True)],
)
@pytest.mark.parametrize("easing", ["linear", "eased", "periodic"])
def test_all_modes_give_the_keys_back(lattice, easing):
    x = states(lattice)
    times = np.array([0.0, 0.1, 0.25, 0.4])
    anim = ModalAnimation.from_states(lattice, x, times)
    frames = anim.frames(times, easing=easing)
    assert_allclose(frames, x, atol=1e-10)


def test_frames_beyond_memory_are_refused_before_they_are_allocated():
    lattice = Lattice.cylinder(6, 10)
    anim = ModalAnimation.from_states(lattice, states(lattice), [0.0, 0.1, 0.2, 0.3])
    many = np.broadcast_to(0.05, (10**13,))  # a view: no memory of its own
    with pytest.raises(InputError, match="10000000000000 frames of 60 nodes"):
        anim.frames(many)


def test_linear_and_eased_between_two_states():
    lattice = Lattice.cylinder(4, 8)
    x = states(lattice, k=2)
    anim = ModalAnimation.from_states(lattice, x, [0.0, 1.0])
    mid = anim.frames([0.5])[0]
    assert_allclose(mid, 0.5 * (x[0] + x[1]), atol=1e-10)
    eased = anim.frames([0.25], easing="eased")[0]
    s = 0.25**2 * (3 - 2 * 0.25)
    assert_allclose(eased, (1 - s) * x[0] + s * x[1], atol=1e-10)
    # eased: zero velocity at the keys (finite difference)
    d = anim.frames([0.0, 1e-4], easing="eased")
    assert np.abs(d[1] - d[0]).max() < 1e-6


@pytest.mark.parametrize("p", [1, 5, 17, 40])
def test_truncation_error_equals_the_analysis(p):
    lattice = Lattice.cylinder(6, 8)
    x = states(lattice, k=3, seed=3)
    anim = ModalAnimation.from_states(lattice, x, [0.0, 0.5, 1.0])
    frame = anim.frames([1.0], p=p)[0]
    u = x[2] - x[0]
    expected = truncation_error(lattice, u)[p]  # relative error with p modes
    err = np.linalg.norm(frame - x[2]) / np.linalg.norm(u)
    assert err == pytest.approx(expected, rel=1e-9, abs=1e-12)


def test_amplitudes_are_the_projections_on_the_lowest_modes():
    lattice = Lattice.cylinder(5, 9)
    x = states(lattice, k=2, seed=4)
    anim = ModalAnimation.from_states(lattice, x, [0.0, 1.0])
    modes, q = anim.amplitudes(12)
    assert q.shape == (2, 12, 3)
    assert_allclose(q[1], modes.project(x[1] - x[0]), atol=1e-10)
    assert_allclose(
        x[0] + modes.reconstruct(q[1]), anim.frames([1.0], p=12)[0], atol=1e-10
    )


def test_periodic_cycle_wraps_smoothly():
    lattice = Lattice.chain(16, closed=True)
    x = states(lattice, k=5, seed=5)
    times = np.arange(5) * 0.2
    anim = ModalAnimation.from_states(lattice, x, times, period=1.0)
    assert_allclose(anim.frames([1.0], easing="periodic")[0], x[0], atol=1e-10)
    assert_allclose(anim.frames([1.4], easing="periodic")[0], x[2], atol=1e-10)
    # continuous first derivative across the wrap (periodic spline)
    h = 1e-5
    f = anim.frames([1.0 - h, 1.0, 1.0 + h], easing="periodic")
    assert_allclose(f[1] - f[0], f[2] - f[1], atol=1e-7)


@settings(max_examples=20, deadline=None)
@given(
    t=st.lists(st.floats(0.0, 1.0), min_size=1, max_size=6),
    p=st.integers(1, 40),
)
def test_frames_are_linear_in_the_states(t, p):
    # interpolation and truncation commute with adding states (a linear map)
    lattice = Lattice.cylinder(5, 8)
    a, b = states(lattice, k=3, seed=6), states(lattice, k=3, seed=7)
    times = [0.0, 0.4, 1.0]
    fa = ModalAnimation.from_states(lattice, a, times).frames(t, p=p, easing="eased")
    fb = ModalAnimation.from_states(lattice, b, times).frames(t, p=p, easing="eased")
    fab = ModalAnimation.from_states(lattice, a + b, times).frames(
        t, p=p, easing="eased"
    )
    assert_allclose(fab, fa + fb, atol=1e-9)


def test_drive_starts_at_one_key_and_settles_on_the_other():
    lattice = Lattice.cylinder(6, 10)
    x = states(lattice, k=2, seed=8)
    anim = ModalAnimation.from_states(lattice, x, [0.0, 1.0])
    times = np.linspace(0.0, 400.0, 50)
    out = drive(anim, times, damping_ratio=0.7, frequency_scale=1.0)
    assert_allclose(out[0], x[0], atol=1e-10)
    assert np.abs(out[-1] - x[1]).max() < 1e-6 * np.abs(x[1] - x[0]).max()
    # the slow modes lag: on the way after 8 s, not yet arrived
    mid = np.linalg.norm(out[1] - x[1]) / np.linalg.norm(x[0] - x[1])
    assert 0.01 < mid < 1.0


def test_drive_one_mode_matches_the_damped_oscillator():
    lattice = Lattice.chain(8, closed=False)
    x = np.zeros((2, 8, 3))
    anim0 = ModalAnimation.from_states(lattice, x + 0.0, [0.0, 1.0])
    # a state that is one mode: the displacement decays as the oscillator's response
    modes = lattice.lowest_modes(3)
    u = modes.vectors[:, 2:3] * np.array([[1.0, 0.0, 0.0]])
    anim = ModalAnimation.from_states(
        lattice, np.stack([u, 0 * u]), [0.0, 1.0], reference=np.zeros((8, 3))
    )
    zeta, w = 0.2, np.sqrt(modes.omega2[2])
    times = np.linspace(0, 10, 21)
    out = drive(anim, times, damping_ratio=zeta)
    wd = w * np.sqrt(1 - zeta**2)
    h = np.exp(-zeta * w * times) * (
        np.cos(wd * times) + zeta * w / wd * np.sin(wd * times)
    )
    assert_allclose(out[:, :, 0], h[:, None] * u[None, :, 0], atol=1e-12)
    assert anim0.n_modes == 8


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (
            lambda lat: ModalAnimation.from_states(lat, np.zeros((1, 12, 3)), [0.0]),
            r"K >= 2",
        ),
        (
            lambda lat: ModalAnimation.from_states(
                lat, np.zeros((2, 12, 3)), [1.0, 0.0]
            ),
            r"increasing",
        ),
        (
            lambda lat: ModalAnimation.from_states(
                lat, np.zeros((2, 12, 3)), [0.0, 1.0], period=0.5
            ),
            r"period=0.5",
        ),
        (
            lambda lat: ModalAnimation.from_states(
                lat, np.zeros((2, 12, 3)), [0, 1]
            ).frames([0.5], p=13),
            r"p",
        ),
        (
            lambda lat: ModalAnimation.from_states(
                lat, np.zeros((2, 12, 3)), [0, 1]
            ).frames([0.5], easing="cubic"),
            r"easing='cubic'",
        ),
        (
            lambda lat: drive(
                ModalAnimation.from_states(lat, np.zeros((2, 12, 3)), [0, 1]),
                [0.0],
                target=5,
            ),
            r"target=5",
        ),
    ],
)
def test_bad_input(call, message):
    with pytest.raises(InputError, match=message):
        call(Lattice.chain(12, closed=True))


def test_impulse_response_against_solve_ivp():
    from scipy.integrate import solve_ivp

    from modalmotion.animate import impulse_response, mode_values_at

    lattice = Lattice.plane(5, 6)
    modes = lattice.lowest_modes(8)
    assert_allclose(mode_values_at(modes, 13), modes.vectors[13], atol=1e-14)
    times = np.linspace(0, 6, 13)
    q = impulse_response(modes, 13, [0.0, 0.0, 2.0], times, damping_ratio=0.1)
    # reference: the full nodal system M U'' + C U' + K U = 0 (C from the same modes)
    w2 = np.where(modes.omega2 > 0, modes.omega2, modes.omega2[modes.omega2 > 0].min())
    for m in range(8):
        w = np.sqrt(w2[m])
        sol = solve_ivp(
            lambda t, y, w=w: [y[1], -(w**2) * y[0] - 2 * 0.1 * w * y[1]],
            (0, 6),
            [0.0, modes.vectors[13, m] * 2.0],
            t_eval=times,
            rtol=1e-11,
            atol=1e-13,
        )
        assert_allclose(q[:, m, 2], sol.y[0], atol=1e-8)
    assert_allclose(q[:, :, :2], 0.0)
