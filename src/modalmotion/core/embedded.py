r"""Modes of a volume lattice evaluated anywhere in its box: any shape, analytic modes.

The modes of a regular lattice are products of per-axis cosines of known wave
numbers (:mod:`modalmotion.core.modes`), so they are defined at every point of
space, not only at the nodes. An object embedded in a volume lattice's box (a
mesh, a point cloud, a surface of any topology) deforms with that lattice's
modes: the displacement at a point ``x`` is
:math:`u(x) = \sum_j q_j \phi_j(x)`, with :math:`\phi_j(x) = \prod_a
f^{(a)}_{k_{aj}}(s_a(x))` and the box coordinate
:math:`s_a = n_a (x_a - o_a) / L_a \in [0, n_a]` (node ``i`` of axis ``a`` sits
at :math:`s_a = i + 1/2`, the centre of its cell):

* open axis (free ends): :math:`f_k(s) = c_k \cos(\pi k s / n)`;
* closed axis (periodic): :math:`f(s) = c \cos(2\pi j (s - 1/2) / n)` for
  the cosine of frequency ``j``, :math:`c \sin(\dots)` for the sine;

with the lattice's normalisation (``c_0 = 1/sqrt(n)``, else ``sqrt(2/n)``,
divided by ``sqrt(mass)``). At the nodes these are exactly the lattice's mode
vectors; between them they are the smooth continuation, exact at any
position (no interpolation). The low modes are the smooth bends, twists and
stretches of the embedding block; an anisotropic lattice (more nodes, or
another stiffness, along one axis) suits an elongated object.

Fields are ``(N, C)`` float64 arrays over the points, in the points' order;
positions in mm. Nothing of size ``N x p`` is kept: evaluations run in
chunks of points.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.linalg

from modalmotion._typing import FloatArray, IntArray
from modalmotion.core._validate import as_count, check_fits_in_memory
from modalmotion.core.lattice import Lattice
from modalmotion.core.modes import ModeSet
from modalmotion.errors import InputError

__all__ = ["EmbeddedModes", "axis_factors"]

MAX_EDGE_NODES = 4096
"""Most nodes along the embedding box's longest edge (4096^3: 6.9e10 nodes)."""

_CHUNK = 8192  # points per evaluation chunk (a chunk of p = 100 modes: 6.6 MB)


def axis_factors(n: int, k: Any, s: Any, *, closed: bool) -> FloatArray:
    """Per-axis mode functions of a chain at continuous box coordinates.

    Parameters
    ----------
    n : int
        Nodes of the axis.
    k : array_like of int, shape (K,)
        Per-axis mode indices, as in :func:`~modalmotion.core.modes.axis_vectors`.
    s : array_like, shape (N,)
        Box coordinates in node units (node ``i`` at ``i + 0.5``).
    closed : bool
        Periodic axis.

    Returns
    -------
    ndarray of float64, shape (N, K)
        Equal to ``axis_vectors(n, k)`` at ``s = i + 0.5``.
    """
    n = as_count("n", n)
    kk = np.asarray(k, dtype=np.int64).ravel()
    if kk.size and (kk.min() < 0 or kk.max() >= n):
        raise InputError(f"mode indices must lie in 0..{n - 1}")
    ss = np.asarray(s, dtype=np.float64).ravel()
    return np.ascontiguousarray(_axis_rows(n, kk, ss, closed=closed).T)


def _harmonics(
    theta: FloatArray, k: IntArray, *, sines: bool
) -> tuple[FloatArray, FloatArray | None]:
    """``cos(k theta)`` (and ``sin``) as rows ``(K, N)``, for integers ``k >= 0``.

    Low harmonics (the usual case: ``k`` up to a few dozen) by recurrences
    from one ``cos`` (and one ``sin``) per point, row by contiguous row:
    Chebyshev's ``c_m = 2 c_1 c_{m-1} - c_{m-2}`` for cosines alone, angle
    addition for both (error about ``k`` ulps); others directly.
    """
    top = int(k.max(initial=0))
    if top > 64 or top + 1 > 4 * max(len(k), 1):
        angle = k[:, None] * theta[None, :]
        return np.cos(angle), (np.sin(angle) if sines else None)
    c = np.empty((top + 1, len(theta)))
    c[0] = 1.0
    sn = np.empty_like(c) if sines else None
    if sn is not None:
        sn[0] = 0.0
    if top >= 1:
        c1 = np.cos(theta)
        c[1] = c1
        if sn is None:
            twice = 2.0 * c1
            for m in range(2, top + 1):
                np.multiply(twice, c[m - 1], out=c[m])
                c[m] -= c[m - 2]
        else:
            s1 = np.sin(theta)
            sn[1] = s1
            for m in range(2, top + 1):
                c[m] = c[m - 1] * c1 - sn[m - 1] * s1
                sn[m] = sn[m - 1] * c1 + c[m - 1] * s1
    return c[k], (sn[k] if sn is not None else None)


def _axis_rows(n: int, k: IntArray, s: FloatArray, *, closed: bool) -> FloatArray:
    """:func:`axis_factors` as rows ``(K, N)`` (validated ``k``)."""
    if closed:
        j = (k + 1) // 2
        sine = (k % 2 == 0) & (k > 0) & ~((n % 2 == 0) & (k == n - 1))
        cos_j, sin_j = _harmonics((2.0 * np.pi / n) * (s - 0.5), j, sines=True)
        assert sin_j is not None
        out = np.where(sine[:, None], sin_j, cos_j)
        single = (j == 0) | (2 * j == n)
    else:
        out = _harmonics((np.pi / n) * s, k, sines=False)[0]
        single = k == 0
    out *= np.where(single, math.sqrt(1.0 / n), math.sqrt(2.0 / n))[:, None]
    return np.asarray(out, dtype=np.float64)


@dataclass(frozen=True, eq=False)
class EmbeddedModes:
    """The lowest modes of a volume lattice, evaluated at points in its box.

    Attributes
    ----------
    modes : ModeSet
        The lattice's lowest modes (``omega2``, ``wavenumbers``).
    origin : ndarray, shape (3,)
        The box's lower corner (mm).
    size : ndarray, shape (3,)
        The box's edge lengths (mm); node spacing ``size / lattice.shape``.
    """

    modes: ModeSet
    origin: FloatArray
    size: FloatArray
    _unique: list[tuple[IntArray, IntArray]] = field(
        init=False, repr=False, compare=False
    )
    _pairs: tuple[IntArray, IntArray, IntArray] = field(
        init=False, repr=False, compare=False
    )

    def __post_init__(self) -> None:
        """Check the lattice and the box."""
        lat = self.modes.lattice
        if lat is None or lat.ndim != 3:
            raise InputError("embedded modes need the modes of a 3D volume lattice")
        o = np.asarray(self.origin, dtype=np.float64).reshape(-1)
        s = np.asarray(self.size, dtype=np.float64).reshape(-1)
        if o.shape != (3,) or s.shape != (3,) or not np.all(np.isfinite(o)):
            raise InputError(f"origin {o.shape} and size {s.shape} must be 3 numbers")
        if not np.all(np.isfinite(s)) or np.any(s <= 0):
            raise InputError(f"box size {s.tolist()} must be positive (mm)")
        o.flags.writeable = False
        s.flags.writeable = False
        object.__setattr__(self, "origin", o)
        object.__setattr__(self, "size", s)
        unique = []
        for a in range(3):
            values, where = np.unique(self.modes.wavenumbers[:, a], return_inverse=True)
            unique.append((values, where.ravel()))
        object.__setattr__(self, "_unique", unique)
        # modes grouped by their (k0, k1) pair: u = sum over pairs of
        # f0 f1 * (f2 @ Q_pair), the inner sums one matrix product (BLAS)
        w = np.stack([unique[a][1] for a in range(3)], axis=1)
        pairs, pair_of = np.unique(w[:, :2], axis=0, return_inverse=True)
        object.__setattr__(self, "_pairs", (pairs, pair_of.ravel(), w[:, 2]))

    # -- construction ------------------------------------------------------

    @classmethod
    def around(
        cls,
        points: Any,
        n_modes: int,
        *,
        nodes: int = 16,
        margin: float = 0.05,
        stiffness: tuple[float, float, float] = (1.0, 1.0, 1.0),
        mass: float = 1.0,
        closed: tuple[bool, bool, bool] = (False, False, False),
    ) -> EmbeddedModes:
        """Embed points in a lattice on their bounding box (grown by ``margin``).

        Parameters
        ----------
        points : array_like, shape (N, 3)
            Positions (mm).
        n_modes : int
            Lowest modes to keep.
        nodes : int, default 16
            Nodes along the box's longest edge; the other axes get nodes in
            proportion to their lengths (at least 2), so that the spacing is
            about the same along every axis.
        margin : float, default 0.05
            Fraction of each edge added on both sides.
        stiffness, mass, closed
            As :meth:`Lattice.volume`.
        """
        x = _points(points)
        lo, hi = x.min(axis=0), x.max(axis=0)
        extent = hi - lo
        longest = float(extent.max())
        if longest <= 0:
            raise InputError("the points all coincide; nothing to embed")
        extent = np.maximum(extent, 1e-3 * longest)
        if not (math.isfinite(margin) and margin >= 0):
            raise InputError(f"margin={margin!r} must be 0 or more")
        grow = float(margin)
        origin = lo - grow * extent
        size = extent * (1.0 + 2.0 * grow)
        # analytic modes cost nothing at any size, but their index tables need
        # a node count that numpy can index (1e11 along an edge: a ValueError)
        top = as_count("nodes", nodes, low=2, high=MAX_EDGE_NODES)
        shape = tuple(
            int(max(2, round(top * float(v) / float(size.max())))) for v in size
        )
        lattice = Lattice.volume(*shape, closed=closed, stiffness=stiffness, mass=mass)
        return cls(lattice.lowest_modes(n_modes), origin, size)

    # -- what a ModeSet has ------------------------------------------------

    @property
    def lattice(self) -> Lattice:
        """The embedding volume lattice."""
        assert self.modes.lattice is not None
        return self.modes.lattice

    @property
    def omega2(self) -> FloatArray:
        """Squared angular frequencies ``(p,)``, ascending."""
        return self.modes.omega2

    @property
    def wavenumbers(self) -> IntArray:
        """Per-axis mode indices ``(p, 3)``."""
        return self.modes.wavenumbers

    @property
    def n_modes(self) -> int:
        """Number of modes ``p``."""
        return self.modes.n_modes

    def box_coordinates(self, points: Any) -> FloatArray:
        """Box coordinates ``(N, 3)`` in node units (node ``i`` at ``i + 0.5``)."""
        return self._box(_points(points))

    def _box(self, x: FloatArray) -> FloatArray:
        shape = np.asarray(self.lattice.shape, dtype=np.float64)
        return np.asarray((x - self.origin) * (shape / self.size), dtype=np.float64)

    def axis_tables(self, points: Any) -> list[FloatArray]:
        """Per-axis factors ``(N, K_a)`` at the points, one per distinct mode index."""
        return [np.ascontiguousarray(t.T) for t in self._rows(_points(points))]

    def _rows(self, x: FloatArray) -> list[FloatArray]:
        """Per-axis factors as rows ``(K_a, N)`` (mass scaling on axis 0)."""
        s = self._box(x)
        lat = self.lattice
        rows = [
            _axis_rows(lat.shape[a], self._unique[a][0], s[:, a], closed=lat.closed[a])
            for a in range(3)
        ]
        if lat.mass != 1.0:
            rows[0] *= 1.0 / math.sqrt(lat.mass)
        return rows

    def _chunks(self, points: Any, chunk: int) -> Iterator[tuple[slice, FloatArray]]:
        x = _points(points)
        w = [self._unique[a][1] for a in range(3)]
        for start in range(0, len(x), chunk):
            part = slice(start, min(start + chunk, len(x)))
            t = self._rows(x[part])
            phi = t[0][w[0]]
            phi *= t[1][w[1]]
            phi *= t[2][w[2]]
            yield part, phi.T

    def evaluate(self, points: Any) -> FloatArray:
        """The mode shapes at the points, ``(N, p)``, mass-normalised as the lattice's.

        Forms the dense matrix (refused up front if it would not fit in
        memory); :meth:`reconstruct` and :meth:`project` never do.
        """
        x = _points(points)
        check_fits_in_memory(
            8 * len(x) * self.n_modes,
            f"{len(x)} x {self.n_modes} mode values",
            "use reconstruct() / project(), which work in chunks",
        )
        out = np.empty((len(x), self.n_modes))
        for part, phi in self._chunks(x, _CHUNK):
            out[part] = phi
        return out

    def reconstruct(
        self, points: Any, amplitudes: Any, *, chunk: int = _CHUNK
    ) -> FloatArray:
        """The field ``u(x) = sum_j q_j phi_j(x)`` at the points.

        Parameters
        ----------
        points : array_like, shape (N, 3)
            Positions (mm).
        amplitudes : array_like, shape (p, C)
            Modal amplitudes (mm for displacements).
        chunk : int
            Points evaluated at once.

        Returns
        -------
        ndarray of float64, shape (N, C)
        """
        x = _points(points)
        q = _amplitudes(amplitudes, self.n_modes)
        c = q.shape[1]
        pairs, pair_of, k2 = self._pairs
        k2_count = len(self._unique[2][0])
        # amplitudes as (pairs * C, K2): the row of a pair and a component
        grouped = np.zeros((len(pairs), c, k2_count))
        grouped[pair_of, :, k2] = q
        table = grouped.reshape(-1, k2_count)
        out = np.empty((c, len(x)))  # component rows, transposed at the end
        step = as_count("chunk", chunk)
        for start in range(0, len(x), step):
            part = slice(start, min(start + step, len(x)))
            t0, t1, t2 = self._rows(x[part])
            f01 = t0[pairs[:, 0]]
            f01 *= t1[pairs[:, 1]]  # (pairs, n)
            inner = (table @ t2).reshape(len(pairs), c, -1)  # (pairs, C, n)
            inner *= f01[:, None, :]
            np.sum(inner, axis=0, out=out[:, part])
        return np.ascontiguousarray(out.T)

    def gram(self, points: Any, *, weights: Any = None) -> FloatArray:
        """``Phi^T W Phi`` ``(p, p)`` over the points (``W`` diagonal, default 1)."""
        x = _points(points)
        w = _weights(weights, len(x))
        g = np.zeros((self.n_modes, self.n_modes))
        for part, phi in self._chunks(x, _CHUNK):
            g += phi.T @ (phi * w[part, None])
        return g

    def project(
        self,
        points: Any,
        field: Any,
        *,
        weights: Any = None,
        rcond: float = 1e-10,
    ) -> FloatArray:
        """Least-squares amplitudes: ``q = argmin sum_n w_n |u_n - Phi(x_n) q|^2``.

        The points need not be nodes; modes the points cannot tell apart
        (all points on a plane where a mode is constant, say) get the
        minimum-norm solution (eigenvalues of ``Phi^T W Phi`` below
        ``rcond`` times the largest are dropped).

        Parameters
        ----------
        points : array_like, shape (N, 3)
            Positions (mm).
        field : array_like, shape (N, C)
            Values at the points (mm for displacements).
        weights : array_like, shape (N,), optional
            Non-negative weight per point (a vertex's area, say).
        rcond : float
            Relative cut-off of the normal equations' eigenvalues.

        Returns
        -------
        ndarray of float64, shape (p, C)
        """
        x = _points(points)
        u = np.asarray(field, dtype=np.float64)
        if u.ndim != 2 or u.shape[0] != len(x) or not np.all(np.isfinite(u)):
            raise InputError(f"field of shape {u.shape} must be finite ({len(x)}, C)")
        w = _weights(weights, len(x))
        g = np.zeros((self.n_modes, self.n_modes))
        rhs = np.zeros((self.n_modes, u.shape[1]))
        for part, phi in self._chunks(x, _CHUNK):
            wphi = phi * w[part, None]
            g += phi.T @ wphi
            rhs += wphi.T @ u[part]
        vals, vecs = scipy.linalg.eigh(g)
        keep = vals > rcond * max(float(vals.max()), 1e-300)
        inv = np.where(keep, 1.0 / np.where(keep, vals, 1.0), 0.0)
        return np.asarray(vecs @ (inv[:, None] * (vecs.T @ rhs)), dtype=np.float64)


def _points(points: Any) -> FloatArray:
    x = np.asarray(points, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] != 3 or len(x) == 0:
        raise InputError(f"points of shape {x.shape} must be (N >= 1, 3) (mm)")
    if not np.all(np.isfinite(x)):
        bad = int(np.argmax(~np.isfinite(x).all(axis=1)))
        raise InputError(f"point {bad} is not finite ({x[bad].tolist()})")
    return x


def _amplitudes(amplitudes: Any, p: int) -> FloatArray:
    q = np.asarray(amplitudes, dtype=np.float64)
    if q.ndim == 1:
        q = q[:, None]
    if q.ndim != 2 or q.shape[0] != p or not np.all(np.isfinite(q)):
        raise InputError(f"amplitudes of shape {q.shape} must be finite ({p}, C)")
    return q


def _weights(weights: Any, n: int) -> FloatArray:
    if weights is None:
        return np.ones(n)
    w = np.asarray(weights, dtype=np.float64).reshape(-1)
    if w.shape != (n,) or not np.all(np.isfinite(w)) or np.any(w < 0):
        raise InputError(f"weights of shape {w.shape} must be {n} non-negative numbers")
    return w
