"""Fitting a lattice surface: the modal Gauss-Newton step and fits to known shapes."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from modalmotion import InputError
from modalmotion.core import Lattice
from modalmotion.imaging import canny_edges, cylinder_from_mask, edge_map
from modalmotion.imaging.fit import (
    _modal_solve,
    fit_surface,
    scale_coupling,
    surface_normals,
)


def sphere_image(radius, shape=(40, 40, 40)):
    shape = np.array(shape)
    affine = np.diag([1.0, 1.0, 1.0, 1.0])
    affine[:3, 3] = -(shape - 1) / 2
    idx = np.indices(shape).reshape(3, -1).T
    xyz = (idx + affine[:3, 3]).reshape(*shape, 3)
    # partial volume: 4^3 sub-samples per voxel
    sub = (np.arange(4) + 0.5) / 4 - 0.5
    img = np.zeros(tuple(shape))
    for off in np.stack(np.meshgrid(sub, sub, sub, indexing="ij"), -1).reshape(-1, 3):
        img += np.linalg.norm(xyz + off, axis=-1) < radius
    return img / 64, affine, np.linalg.norm(xyz, axis=-1)


def _dense(phi, a):
    """The 3N x 3p basis Phi (x) I3 and block-diagonal A (N 3x3 blocks), dense."""
    n = len(a)
    big_a = np.zeros((3 * n, 3 * n))
    for k in range(n):
        big_a[3 * k : 3 * k + 3, 3 * k : 3 * k + 3] = a[k]
    return np.kron(phi, np.eye(3)), big_a


def test_modal_step_solves_the_explicit_linear_system():
    rng = np.random.default_rng(1)
    modes = Lattice.cylinder(6, 8).lowest_modes(7)
    phi = modes.vectors
    n, p = phi.shape
    a = rng.standard_normal((n, 3, 3))
    a = a @ a.transpose(0, 2, 1)
    b, x0 = rng.standard_normal((n, 3)), rng.standard_normal((n, 3))
    diagonal, extra = rng.uniform(0.1, 1, 3 * p), rng.standard_normal((p, 3))
    q = _modal_solve(phi, a, b, x0, diagonal, extra)
    # reference: the 3N x 3p basis Phi (x) I3 and block-diagonal A, assembled densely
    big_phi, big_a = _dense(phi, a)
    lhs = np.diag(diagonal) + big_phi.T @ big_a @ big_phi
    rhs = big_phi.T @ (b.reshape(-1) - big_a @ x0.reshape(-1)) + extra.reshape(-1)
    reference = np.linalg.solve(lhs, rhs)
    assert_allclose(q.reshape(-1), reference, rtol=1e-10, atol=1e-12)
    # Phi^T A Phi formed in float32 (large shapes): within float32's digits
    single = _modal_solve(phi, a, b, x0, diagonal, extra, gram=phi.astype(np.float32))
    assert not np.array_equal(single, q)  # the float32 product was used
    assert_allclose(
        single.reshape(-1), reference, rtol=0, atol=1e-5 * np.abs(reference).max()
    )


def test_a_free_scale_solves_the_problem_with_the_scale_as_an_unknown():
    # reference: the energy minimised jointly over q and the scale s, the
    # stiffness measured from the reference scaled by s, as one (3p + 1) system
    rng = np.random.default_rng(2)
    modes = Lattice.cylinder(6, 8).lowest_modes(9)
    phi = modes.vectors
    n, p = phi.shape
    x0 = rng.standard_normal((n, 3)) * [3.0, 2.0, 1.0] + 5.0
    a = rng.standard_normal((n, 3, 3))
    a = 0.2 * a @ a.transpose(0, 2, 1)
    b, extra = rng.standard_normal((n, 3)), rng.standard_normal((p, 3))
    stiffness = np.repeat(np.asarray(modes.omega2) * 4.0, 3)
    damping = 0.05
    u = scale_coupling(phi, x0, stiffness)
    q = _modal_solve(phi, a, b, x0, stiffness + damping, extra, rank_one=u)
    big_phi, big_a = _dense(phi, a)
    g = big_phi.T @ (x0 - x0.mean(axis=0)).reshape(-1)  # the scaling field's amplitudes
    w = np.diag(stiffness)
    joint = np.zeros((3 * p + 1, 3 * p + 1))
    joint[:-1, :-1] = w + damping * np.eye(3 * p) + big_phi.T @ big_a @ big_phi
    joint[:-1, -1] = joint[-1, :-1] = -w @ g
    joint[-1, -1] = g @ w @ g
    rhs = np.zeros(3 * p + 1)
    rhs[:-1] = big_phi.T @ (b.reshape(-1) - big_a @ x0.reshape(-1)) + extra.reshape(-1)
    both = np.linalg.solve(joint, rhs)
    assert_allclose(q.reshape(-1), both[:-1], rtol=1e-9, atol=1e-11)
    # and it differs from the plain solve (the scale is not held)
    plain = _modal_solve(phi, a, b, x0, stiffness + damping, extra)
    assert np.abs(plain - q).max() > 1e-3
    # no stiffness, nothing to remove
    assert scale_coupling(phi, x0, np.zeros(3 * p)) is None


def test_a_stiff_model_with_a_free_scale_reaches_a_larger_sphere():
    # a sphere of radius 12 from the outline of radius 9: stiff springs hold
    # the start's size unless the scale is free (the shape is the same)
    img, affine, r = sphere_image(12.0)
    edges, grad = canny_edges(img, affine, sigma=1.0)
    emap = edge_map(edges, affine, gradient=grad)
    start = cylinder_from_mask(r < 9, affine, grid=(16, 32))
    options = {"n_modes": 30, "stiffness": 30.0}
    held = fit_surface(start, emap, **options)
    free = fit_surface(start, emap, free_scale=True, **options)
    inner = slice(2 * 32, 14 * 32)  # off the rims
    held_r = np.linalg.norm(held.surface.nodes[inner], axis=1).mean()
    free_r = np.linalg.norm(free.surface.nodes[inner], axis=1).mean()
    assert held_r < 11.0, held_r
    assert abs(free_r - 12.0) < 0.4, free_r
    assert free.mean_distance < 0.5 < held.mean_distance
    with pytest.raises(InputError, match="free_scale needs the modal model"):
        fit_surface(start, emap, model="nodal", free_scale=True)


def test_point_fit_recovers_a_sphere_from_a_smaller_start():
    img, affine, r = sphere_image(12.0)
    edges, _ = canny_edges(img, affine, sigma=1.0)
    start = cylinder_from_mask(r < 9, affine, grid=(16, 32))
    fit = fit_surface(start, edge_map(edges, affine), n_modes=30, stiffness=0.0)
    radius = np.linalg.norm(fit.surface.nodes, axis=1)
    assert fit.converged
    assert abs(radius.mean() - 12.0) < 0.6
    assert fit.mean_distance < 0.5
    normals = surface_normals(fit.surface)
    assert np.all(np.einsum("ij,ij->i", normals, fit.surface.nodes) > 0)  # outward


@pytest.mark.parametrize("radius", [10.3, 11.7, 12.5])
def test_plane_fit_is_sub_voxel(radius):
    # sub-voxel edge points + point-to-plane force: no voxel staircase
    img, affine, r = sphere_image(radius)
    edges, grad = canny_edges(img, affine, sigma=1.0)
    start = cylinder_from_mask(r < radius - 3, affine, grid=(16, 32))
    emap = edge_map(edges, affine, gradient=grad)
    fit = fit_surface(start, emap, n_modes=40)
    assert fit.converged
    inner = fit.surface.nodes.reshape(16, 32, 3)[2:-2].reshape(-1, 3)  # off the rims
    err = np.linalg.norm(inner, axis=1) - radius
    # smoothing a curved boundary moves its edge inward by about sigma^2 / R
    assert abs(err.mean() + 1.0 / radius) < 0.1, err.mean()
    assert np.abs(err).max() < 0.4


def test_fit_options_are_checked():
    img, affine, r = sphere_image(8.0, shape=(24, 24, 24))
    edges, _ = canny_edges(img, affine, sigma=1.0)
    emap = edge_map(edges, affine)
    start = cylinder_from_mask(r < 6, affine, grid=(6, 8))
    with pytest.raises(InputError, match=r"q0 of shape \(2, 3\)"):
        fit_surface(start, emap, n_modes=5, q0=np.zeros((2, 3)))
    with pytest.raises(InputError, match=r"metric='plane'"):
        fit_surface(start, emap, n_modes=5, metric="plane")  # no gradient given
    with pytest.raises(InputError, match=r"stiffness"):
        fit_surface(start, emap, n_modes=5, stiffness=-1.0)


@pytest.mark.parametrize("metric", ["point", "plane"])
def test_all_modes_equal_the_nodal_model(metric):
    # with p = N the modal basis spans every displacement: the modal fit and the
    # sparse nodal solve (k K assembled directly) are the same problem
    img, affine, r = sphere_image(9.0, shape=(28, 28, 28))
    edges, grad = canny_edges(img, affine, sigma=1.0)
    emap = edge_map(edges, affine, gradient=grad)
    start = cylinder_from_mask(r < 7, affine, grid=(8, 12))
    options = {"stiffness": 0.5, "metric": metric, "max_iterations": 15, "tol": 1e-12}
    modal = fit_surface(start, emap, n_modes=96, **options)
    nodal = fit_surface(start, emap, model="nodal", **options)
    assert modal.iterations == nodal.iterations == 15
    assert_allclose(modal.surface.nodes, nodal.surface.nodes, atol=1e-8)
    assert nodal.amplitudes.shape == (96, 3)


def test_patch_fit_through_the_shape_protocol():
    from modalmotion.imaging.surface import plane_from_mask

    img, affine, r = sphere_image(12.0)
    edges, grad = canny_edges(img, affine, sigma=1.0)
    start = plane_from_mask(
        r < 10, affine, direction=(0, 0, 1), grid=(10, 10), extent=(-6, 6, -6, 6)
    )
    fit = fit_surface(start, edge_map(edges, affine, gradient=grad), n_modes=20)
    assert fit.converged
    assert type(fit.surface) is type(start)
    err = np.linalg.norm(fit.surface.nodes, axis=1) - 12.0
    assert np.abs(err).mean() < 0.3


def test_the_edge_force_beside_the_other_terms_changes_no_number(monkeypatch):
    # workers=2: each step's edge force on a second thread, the terms here
    import threading

    import modalmotion.imaging.fit as fit_module
    from modalmotion.imaging.appearance import MatchedTargets
    from modalmotion.imaging.edges import EdgeMap

    img, affine, r = sphere_image(11.0, shape=(32, 32, 32))
    edges, grad = canny_edges(img, affine, sigma=1.0)
    emap = edge_map(edges, affine, gradient=grad)
    start = cylinder_from_mask(r < 8, affine, grid=(10, 16))
    rng = np.random.default_rng(4)
    pull = MatchedTargets(
        targets=start.nodes * 1.3 + rng.normal(0, 0.3, start.nodes.shape),
        scores=np.ones(len(start.nodes)),
        weights=rng.uniform(0, 1, len(start.nodes)),
    )
    where = []
    force = EdgeMap.linear_force

    def recorded(self, *args, **kwargs):
        where.append(threading.current_thread().name)
        return force(self, *args, **kwargs)

    monkeypatch.setattr(EdgeMap, "linear_force", recorded)
    fits = {}
    for workers, least in ((1, 0), (2, 0), (2, 10_000)):
        monkeypatch.setattr(fit_module, "BESIDE_NODES", least)
        where.clear()
        fit = fit_surface(start, emap, n_modes=20, terms=[(0.5, pull)], workers=workers)
        fits[workers, least] = fit
        # every step's edge force on the fit's thread, or none of them
        beside = sum(w.startswith("modalmotion-fit") for w in where)
        assert beside == (fit.iterations if (workers, least) == (2, 0) else 0)
    one, two = fits[1, 0], fits[2, 0]
    np.testing.assert_array_equal(one.amplitudes, two.amplitudes)
    np.testing.assert_array_equal(one.amplitudes, fits[2, 10_000].amplitudes)
    assert one.iterations == two.iterations > 1
    assert not [
        t for t in threading.enumerate() if t.name.startswith("modalmotion-fit")
    ]
    with pytest.raises(InputError, match="workers"):
        fit_surface(start, emap, n_modes=5, workers=0)


class _SwitchingPull:
    """Pulls each node ``h`` mm past the radius ``r0``, to the side it is not on.

    A correspondence that switches sides at ``r0`` (as a nearest edge or a
    region's split does at a voxel's scale): no fixed point but ``r0``'s
    neighbourhood, so Gauss-Newton flip-flops across it.
    """

    def __init__(self, r0, h):
        self.r0, self.h = r0, h

    def linear_force(self, points, normals):
        r = np.linalg.norm(points, axis=1, keepdims=True)
        target = points / r * np.where(r < self.r0, self.r0 + self.h, self.r0 - self.h)
        return np.broadcast_to(np.eye(3), (len(points), 3, 3)).copy(), target


def test_a_flip_flop_ends_at_its_midpoint_within_the_tolerance():
    """Steps that turn back damp the fit, which stops between the two sides.

    Before, the damping grew on a step that did not shrink and halved on one
    that did: across a switching correspondence it rose and fell in turn and
    the fit ran on (the tail of a 128^3 frame with all four terms).
    """
    img, affine, r = sphere_image(8.0, shape=(24, 24, 24))
    edges, _ = canny_edges(img, affine, sigma=1.0)
    start = cylinder_from_mask(r < 6, affine, grid=(8, 12))
    tol = 1e-3
    fit = fit_surface(
        start,
        edge_map(edges, affine),
        n_modes=20,
        stiffness=0.0,
        tol=tol,
        terms=[(1e3, _SwitchingPull(7.0, 0.5))],  # the edges at 8 mm: a whisper
    )
    assert fit.converged
    assert fit.iterations < 30, fit.iterations
    radius = np.linalg.norm(fit.surface.nodes, axis=1)
    assert np.abs(radius - 7.0).mean() < 0.05, np.abs(radius - 7.0).mean()


def test_the_fit_runs_on_one_blas_thread_and_gives_the_others_back():
    """The small dense products of a step are faster on one BLAS thread.

    The limit is set through pools found once (``fit._blas``), so it must
    still reach every BLAS library and be lifted after the fit.
    """
    from threadpoolctl import threadpool_info

    def blas_threads():
        return [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"]

    seen = []

    class Watch:
        def linear_force(self, points, normals):
            seen.append(blas_threads())
            n = len(points)
            return np.zeros((n, 3, 3)), np.zeros((n, 3))

    before = blas_threads()
    img, affine, r = sphere_image(8.0, shape=(24, 24, 24))
    edges, _ = canny_edges(img, affine, sigma=1.0)
    start = cylinder_from_mask(r < 6, affine, grid=(6, 8))
    fit_surface(start, edge_map(edges, affine), n_modes=5, terms=[(1.0, Watch())])
    assert seen
    assert all(threads == [1] * len(before) for threads in seen), seen
    assert blas_threads() == before
