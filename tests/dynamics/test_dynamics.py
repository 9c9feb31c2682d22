"""Modal dynamics against solve_ivp on the full nodal system, and its invariants."""

import itertools

import numpy as np
import pytest
import scipy.sparse.linalg as spla
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from modalmotion import InputError, Lattice
from modalmotion.dynamics import (
    SimulationInterrupted,
    damping_coefficients,
    exact_step_map,
    newmark_step_map,
    simulate,
    static_response,
)

LATTICES = [
    Lattice.chain(5, closed=False, mass=1.3),
    Lattice.chain(6, closed=True, stiffness=2.0),
    Lattice.plane(3, 4, stiffness=(1.0, 2.0)),
    Lattice.cylinder(3, 4, mass=0.7),
    Lattice.torus(4, 3),
    Lattice.volume(2, 3, 2, closed=(True, False, True)),
]


def nodal_reference(lat, *, alpha, beta, force_at, u0, v0, times):
    """Integrate M U'' + C U' + K U = F(t) on the assembled matrices with DOP853."""
    K = lat.stiffness_matrix().toarray()
    M = lat.mass_matrix().toarray()
    C = alpha * M + beta * K
    n = lat.n_nodes

    def rhs(t, y):
        u = y[: 3 * n].reshape(n, 3)
        v = y[3 * n :].reshape(n, 3)
        a = np.linalg.solve(M, force_at(t) - C @ v - K @ u)
        return np.concatenate([v.ravel(), a.ravel()])

    y0 = np.concatenate([u0.ravel(), v0.ravel()])
    sol = solve_ivp(
        rhs,
        (times[0], times[-1]),
        y0,
        t_eval=times,
        method="DOP853",
        rtol=1e-12,
        atol=1e-13,
    )
    assert sol.success
    return sol.y[: 3 * n].T.reshape(len(times), n, 3)


@pytest.mark.parametrize("lat", LATTICES, ids=repr)
@pytest.mark.parametrize("method", ["exact"])
def test_all_modes_match_solve_ivp_on_the_nodal_system(lat, method):
    rng = np.random.default_rng(5)
    n = lat.n_nodes
    modes = lat.lowest_modes(n)
    alpha, beta = 0.05, 0.02
    F0, F1 = rng.standard_normal((n, 3)), rng.standard_normal((n, 3))
    u0, v0 = 0.1 * rng.standard_normal((n, 3)), 0.1 * rng.standard_normal((n, 3))
    dt, steps = 0.05, 100
    times = dt * np.arange(steps + 1)
    force = F0[None] + F1[None] * times[:, None, None]  # linear in t: exact per step
    M = lat.mass_matrix()
    traj = simulate(
        modes,
        dt=dt,
        n_steps=steps,
        force=force,
        damping=damping_coefficients(modes.omega2, alpha=alpha, beta=beta),
        q0=modes.project(u0),
        v0=modes.project(v0),
        method=method,
    )
    ref = nodal_reference(
        lat,
        alpha=alpha,
        beta=beta,
        force_at=lambda t: F0 + F1 * t,
        u0=u0,
        v0=v0,
        times=times,
    )
    got = traj.displacements()
    scale = np.abs(ref).max()
    assert np.abs(got - ref).max() <= 1e-8 * scale
    assert M.shape == (n, n)


def test_truncation_error_falls_with_more_modes():
    lat = Lattice.plane(6, 7)
    n = lat.n_nodes
    x = np.linspace(-1, 1, 6)[:, None] * np.ones((1, 7))
    y = np.ones((6, 1)) * np.linspace(-1, 1, 7)[None, :]
    smooth = np.stack([np.exp(-(x**2 + y**2)), x * y, np.cos(x)], axis=-1).reshape(n, 3)
    smooth -= smooth.mean(axis=0)  # balanced load
    dt, steps = 0.1, 60
    times = dt * np.arange(steps + 1)
    ref = nodal_reference(
        lat,
        alpha=0.1,
        beta=0.0,
        force_at=lambda t: smooth,
        u0=np.zeros((n, 3)),
        v0=np.zeros((n, 3)),
        times=times,
    )
    errors = []
    for p in (1, 4, 10, 20, n):
        modes = lat.lowest_modes(p)
        traj = simulate(modes, dt=dt, n_steps=steps, force=smooth, damping=0.1)
        errors.append(np.abs(traj.displacements() - ref).max())
    assert all(b <= a * (1 + 1e-12) for a, b in itertools.pairwise(errors))
    assert errors[0] > 1e-2
    assert errors[-1] < 1e-8 * np.abs(ref).max()


def test_energy_is_conserved_without_damping_over_1e5_steps():
    lat = Lattice.torus(16, 16)
    modes = lat.lowest_modes(20)
    rng = np.random.default_rng(1)
    traj = simulate(
        modes,
        dt=0.37,
        n_steps=100_000,
        q0=rng.standard_normal((20, 3)),
        v0=rng.standard_normal((20, 3)),
    )
    e = traj.energy
    # rounding: at most about one ulp of drift per step
    eps = np.finfo(np.float64).eps
    assert np.abs(e - e[0]).max() <= 1e5 * eps * e[0]
    # each mode separately keeps its energy too (the modes are decoupled)
    me = traj.mode_energy
    assert np.abs(me - me[0]).max() <= 1e5 * eps * me[0].max()


@pytest.mark.parametrize("omega_dt", [1e-3, 1.0, 1e2, 1e4])
@pytest.mark.parametrize("zeta", [0.0, 0.1, 1.0, 10.0])
def test_exact_step_is_stable_for_huge_omega_dt(omega_dt, zeta):
    dt = 0.01
    w = omega_dt / dt
    w2 = np.array([w * w])
    c = damping_coefficients(w2, ratio=zeta)
    m = exact_step_map(w2, c, dt)
    # energy never grows over a step, with or without damping
    q, v = np.array([[1.0]]), np.array([[0.0]])
    e0 = 0.5 * (v**2 + w2 * q**2)
    for _ in range(200):
        q, v = m.apply(q, v, 0 * q, 0 * q)
    e = 0.5 * (v**2 + w2 * q**2)
    assert np.all(np.isfinite(e))
    assert e[0, 0] <= e0[0, 0] * (1 + 1e-9)
    if zeta == 0.0:
        assert e[0, 0] == pytest.approx(e0[0, 0], rel=1e-9)
    # a constant force: the static solution is a fixed point
    f = np.array([[3.0]])
    qs = f / w2[:, None]
    q1, v1 = m.apply(qs, 0 * qs, f, f)
    assert_allclose(q1, qs, rtol=1e-9)
    assert abs(v1[0, 0]) <= 1e-9 * abs(qs[0, 0]) * w


@pytest.mark.parametrize(
    ("w2", "c"),
    [
        (4.0, 0.0),
        (4.0, 1.0),
        (4.0, 4.0),
        (4.0, 9.0),
        (0.0, 0.0),
        (0.0, 1.5),
        (1e-8, 2.0),
        (1e-3, 0.0),
    ],
)
def test_one_exact_step_matches_solve_ivp_in_every_regime(w2, c):
    h = 0.9
    q0, v0, f0, f1 = 0.3, -0.2, 1.1, -0.4
    m = exact_step_map([w2], [c], h)
    q1, v1 = m.apply(*(np.array([[x]]) for x in (q0, v0, f0, f1)))
    sol = solve_ivp(
        lambda t, y: [y[1], f0 + (f1 - f0) * t / h - c * y[1] - w2 * y[0]],
        (0, h),
        [q0, v0],
        method="DOP853",
        rtol=1e-13,
        atol=1e-15,
    )
    assert_allclose([q1[0, 0], v1[0, 0]], sol.y[:, -1], rtol=1e-11, atol=1e-13)


def test_newmark_converges_at_second_order_to_the_exact_step():
    w2, c = np.array([1.0, 9.0]), np.array([0.1, 0.3])
    T = 4.0
    errs = []
    for steps in (40, 80, 160):
        h = T / steps
        ex, nm = exact_step_map(w2, c, h), newmark_step_map(w2, c, h)
        qe = qn = np.ones((2, 1))
        ve = vn = np.zeros((2, 1))
        for _ in range(steps):
            qe, ve = ex.apply(qe, ve, np.ones((2, 1)), np.ones((2, 1)))
            qn, vn = nm.apply(qn, vn, np.ones((2, 1)), np.ones((2, 1)))
        errs.append(np.abs(qe - qn).max())
    assert 3.5 < errs[0] / errs[1] < 4.5
    assert 3.5 < errs[1] / errs[2] < 4.5


def test_callable_force_predictor_corrector_converges():
    # F(t, U) = -kappa U adds kappa / m to every omega^2: compare with the exact shift
    lat = Lattice.cylinder(5, 6, mass=2.0)
    modes = lat.lowest_modes(12)
    kappa = 0.8
    q0 = np.random.default_rng(3).standard_normal((12, 3))
    T = 3.0
    errs = []
    for steps in (30, 60, 120):
        h = T / steps
        got = simulate(modes, dt=h, n_steps=steps, force=lambda t, u: -kappa * u, q0=q0)
        m = exact_step_map(np.asarray(modes.omega2) + kappa / lat.mass, 0.0, h)
        q, v = q0, np.zeros_like(q0)
        for _ in range(steps):
            q, v = m.apply(q, v, 0 * q, 0 * q)
        errs.append(np.abs(got.amplitudes[-1] - q).max())
    assert errs[-1] < 1e-3
    assert errs[0] / errs[1] > 3.0
    assert errs[1] / errs[2] > 3.0


def test_static_response_solves_k_u_equals_f():
    lat = Lattice.volume(
        4, 3, 5, closed=(False, True, False), stiffness=(1, 2, 3), mass=1.5
    )
    n = lat.n_nodes
    rng = np.random.default_rng(2)
    F = rng.standard_normal((n, 3))
    F -= F.mean(axis=0)  # no resultant
    res = static_response(lat.lowest_modes(n), F)
    K = lat.stiffness_matrix()
    assert res.balanced
    assert_allclose(K @ res.displacements, F, atol=1e-10)
    assert_allclose(res.displacements.mean(axis=0), 0.0, atol=1e-12)
    assert res.rigid_modes.tolist() == [0]
    # against a sparse solver on the grounded system (node 0 fixed, then mean removed)
    Kg = K.tolil()
    Kg[0, :] = 0
    Kg[0, 0] = 1
    rhs = F.copy()
    rhs[0] = 0
    U = spla.spsolve(Kg.tocsc(), rhs)
    U -= U.mean(axis=0)
    assert_allclose(res.displacements, U, atol=1e-9)


def test_static_response_reports_an_unbalanced_load():
    lat = Lattice.plane(3, 3)
    F = np.zeros((9, 3))
    F[4] = [1.0, 0.0, 0.0]  # a net force: the model accelerates, no equilibrium
    res = static_response(lat.lowest_modes(9), F)
    assert not res.balanced
    assert_allclose(res.unbalanced, [[1.0 / 3.0, 0.0, 0.0]])  # Phi_0 = 1/3 everywhere
    assert np.all(np.isfinite(res.displacements))


def test_damped_motion_converges_to_the_static_solution():
    lat = Lattice.plane(5, 5)
    modes = lat.lowest_modes(25)
    F = np.random.default_rng(4).standard_normal((25, 3))
    F -= F.mean(axis=0)
    traj = simulate(
        modes,
        dt=0.5,
        n_steps=400,
        force=F,
        damping=damping_coefficients(modes.omega2, ratio=0.7),
    )
    assert_allclose(
        traj.displacement(-1), static_response(modes, F).displacements, atol=1e-8
    )


def test_interrupt_keeps_the_steps_done():
    modes = Lattice.chain(8, closed=True).lowest_modes(4)

    def stop_at_5(k):
        if k == 5:
            raise KeyboardInterrupt

    with pytest.raises(SimulationInterrupted) as info:
        simulate(modes, dt=0.1, n_steps=50, q0=np.ones((4, 3)), callback=stop_at_5)
    partial = info.value.partial
    assert partial.times.shape == (6,)
    assert not partial.completed
    full = simulate(modes, dt=0.1, n_steps=5, q0=np.ones((4, 3)))
    assert_allclose(partial.amplitudes, full.amplitudes)


def test_modal_force_and_nodal_force_agree():
    lat = Lattice.torus(4, 5, mass=1.7)
    modes = lat.lowest_modes(10)
    F = np.random.default_rng(6).standard_normal((20, 3))
    a = simulate(modes, dt=0.2, n_steps=20, force=F)
    b = simulate(modes, dt=0.2, n_steps=20, modal_force=modes.vectors.T @ F)
    assert_allclose(a.amplitudes, b.amplitudes, atol=1e-13)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"dt": 0.0}, r"dt=0\.0 must be a finite number > 0"),
        ({"dt": np.nan}, r"dt=nan must be a finite number > 0"),
        ({"n_steps": -1}, r"n_steps=-1 is out of range"),
        ({"damping": -0.1}, r"damping must be finite and >= 0"),
        ({"force": np.zeros((5, 3))}, r"force has shape \(5, 3\); expected \(12, 3\)"),
        ({"force": np.zeros((12, 3)), "modal_force": np.zeros((4, 3))}, r"not both"),
        ({"method": "euler"}, r"method='euler' is unknown"),
        (
            {"q0": np.zeros((3, 3))},
            r"q0 of shape \(3, 3\) must be finite of shape \(4, 3\)",
        ),
    ],
)
def test_bad_input(kwargs, message):
    modes = Lattice.plane(3, 4).lowest_modes(4)
    args = {"dt": 0.1, "n_steps": 3, **kwargs}
    with pytest.raises(InputError, match=message):
        simulate(modes, **args)


def test_bad_damping_values():
    with pytest.raises(InputError, match=r"alpha=-1\.0 must be a finite number >= 0"):
        damping_coefficients([1.0], alpha=-1.0)
    with pytest.raises(InputError, match=r"ratio=-0\.5 must be finite and >= 0"):
        damping_coefficients([1.0], ratio=-0.5)
    with pytest.raises(InputError, match="not both"):
        damping_coefficients([1.0], alpha=1.0, ratio=0.5)


def _pulse_reference(lat, *, alpha, beta, pulse, t0, t1, times):
    """solve_ivp on the nodal system, restarted at the pulse's edges."""
    K = lat.stiffness_matrix().toarray()
    M = lat.mass_matrix().toarray()
    C = alpha * M + beta * K
    n = lat.n_nodes
    y = np.zeros(6 * n)
    out = np.empty((len(times), n, 3))
    pieces = [(0.0, t0, 0.0), (t0, t1, 1.0), (t1, times[-1], 0.0)]
    for a, b, on in pieces:
        inside = (times >= a) & (times <= b)

        def rhs(t, state, on=on):
            u = state[: 3 * n].reshape(n, 3)
            v = state[3 * n :].reshape(n, 3)
            acc = np.linalg.solve(M, on * pulse - C @ v - K @ u)
            return np.concatenate([v.ravel(), acc.ravel()])

        sol = solve_ivp(
            rhs,
            (a, b),
            y,
            t_eval=times[inside],
            method="DOP853",
            rtol=1e-12,
            atol=1e-14,
            dense_output=True,
        )
        assert sol.success
        out[inside] = sol.y[: 3 * n].T.reshape(-1, n, 3)
        y = sol.sol(b)
    return out


@pytest.mark.parametrize("dt", [0.07, 0.3, 0.0625])
def test_rectangular_pulses_equal_solve_ivp_at_any_step(dt):
    # the window's edges fall inside steps: the step is split there, so the
    # result is the rectangular pulse's whatever dt (no ramp over a step)
    lat = Lattice.plane(3, 4, stiffness=(1.0, 2.0))
    n = lat.n_nodes
    pulse = np.zeros((n, 3))
    pulse[5] = [0.0, 0.5, 1.0]
    modes = lat.lowest_modes(n)
    alpha, beta = 0.05, 0.02
    steps = round(3.0 / dt)
    traj = simulate(
        modes,
        dt=dt,
        n_steps=steps,
        damping=damping_coefficients(modes.omega2, alpha=alpha, beta=beta),
        pulses=[(pulse, 0.13, 1.01)],
    )
    times = np.asarray(traj.times)
    ref = _pulse_reference(
        lat, alpha=alpha, beta=beta, pulse=pulse, t0=0.13, t1=1.01, times=times
    )
    assert np.abs(traj.displacements() - ref).max() <= 1e-8 * np.abs(ref).max()


def test_pulses_are_validated():
    modes = Lattice.chain(4, closed=False).lowest_modes(4)
    with pytest.raises(InputError, match="pulses"):
        simulate(modes, dt=0.1, n_steps=3, pulses=[(np.zeros((4, 3)), 1.0, 0.5)])
    with pytest.raises(InputError, match="pulses"):
        simulate(modes, dt=0.1, n_steps=3, pulses=[(np.zeros((3, 3)), 0.0, 0.5)])
