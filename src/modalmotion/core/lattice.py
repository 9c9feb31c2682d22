"""The lattice model: a grid of nodes joined by springs to their grid neighbours.

See ``docs/conventions.md`` for the node order, field shapes and units used
throughout modalmotion.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal, get_args

import numpy as np

from modalmotion._typing import FloatArray
from modalmotion.core._chain import axis_omega2
from modalmotion.core._validate import as_count, as_positive
from modalmotion.errors import InputError

if TYPE_CHECKING:
    from scipy.sparse import csr_array

    from modalmotion.core.modes import ModeSet

__all__ = ["TOPOLOGIES", "Lattice", "Topology"]

Topology = Literal["open-chain", "closed-chain", "plane", "cylinder", "torus", "volume"]
TOPOLOGIES: tuple[str, ...] = get_args(Topology)

#: Number of axes and closed flags of each named topology (``None``: given by the user).
_TOPOLOGY_AXES: dict[str, tuple[int, tuple[bool, ...] | None]] = {
    "open-chain": (1, (False,)),
    "closed-chain": (1, (True,)),
    "plane": (2, (False, False)),
    "cylinder": (2, (False, True)),
    "torus": (2, (True, True)),
    "volume": (3, None),
}


def _per_axis_stiffness(value: Any, ndim: int) -> tuple[float, ...]:
    if np.ndim(value) == 0:
        k = as_positive("stiffness", value)
        return (k,) * ndim
    values = list(np.asarray(value, dtype=object).ravel())
    if len(values) != ndim:
        raise InputError(
            f"stiffness={list(values)!r} has {len(values)} values for a lattice with "
            f"{ndim} axes; give one number, or one per axis"
        )
    return tuple(as_positive(f"stiffness[{a}]", v) for a, v in enumerate(values))


@dataclass(frozen=True, init=False)
class Lattice:
    r"""A regular lattice of equal masses joined by springs to their grid neighbours.

    The model of the report (sections 1, 5 and 9): ``N = prod(shape)`` nodes of
    mass ``M`` on a grid; along axis ``a`` each node is joined to its neighbour
    by a spring of stiffness ``K_a`` with potential
    :math:`\tfrac{K_a}{2}(u_n - u_{n+1})^2`. An *open* axis has free ends
    (``N_a - 1`` springs); a *closed* axis is periodic (Born-von Karman,
    ``N_a`` springs, node ``N_a - 1`` tied to node ``0``). The equations of
    motion are ``M U'' + K U = F`` with the ``N x N`` stiffness matrix
    :math:`K = \sum_a I \otimes \dots \otimes K_a L_a \otimes \dots \otimes I`
    acting on each of the x, y, z displacement components.

    Parameters
    ----------
    shape : sequence of int
        Nodes per axis ``(n_0, ..., n_{d-1})``, ``d`` in 1..3, each ``>= 1``.
    closed : bool or sequence of bool
        Per axis, whether the axis is periodic. One bool applies to every axis.
    stiffness : float or sequence of float, default 1.0
        Spring stiffness ``K_a`` (force / length), one number or one per axis.
    mass : float, default 1.0
        Mass ``M`` of every node. Angular frequencies are in rad per unit of
        ``sqrt(mass / stiffness)``.

    Notes
    -----
    Node ``(i_0, ..., i_{d-1})`` is row ``np.ravel_multi_index((i_0, ...), shape)``
    of every ``(N, 3)`` field (C order). Instances are immutable and hashable.

    Examples
    --------
    >>> lat = Lattice((7, 9), closed=(False, True), stiffness=(1.0, 2.0))
    >>> lat.n_nodes, lat.topology
    (63, 'cylinder')
    >>> Lattice.torus(4, 4).lowest_modes(5).multiplicity.tolist()
    [1, 4, 4, 4, 4]
    """

    shape: tuple[int, ...]
    closed: tuple[bool, ...]
    stiffness: tuple[float, ...]
    mass: float

    def __init__(
        self,
        shape: Sequence[int] | int,
        *,
        closed: bool | Sequence[bool],
        stiffness: float | Sequence[float] = 1.0,
        mass: float = 1.0,
    ) -> None:
        if np.ndim(shape) == 0:
            shape = (shape,)  # type: ignore[assignment]
        sizes = list(shape)  # type: ignore[arg-type]
        if not 1 <= len(sizes) <= 3:
            raise InputError(
                f"shape={tuple(sizes)!r} has {len(sizes)} axes; a lattice has 1, 2 or 3"
            )
        dims = tuple(as_count(f"shape[{a}]", n) for a, n in enumerate(sizes))
        ndim = len(dims)
        if isinstance(closed, bool | np.bool_):
            flags = (bool(closed),) * ndim
        else:
            items: list[Any] = list(closed)
            if len(items) != ndim or not all(
                isinstance(c, bool | np.bool_) or c in (0, 1) for c in items
            ):
                raise InputError(
                    f"closed={tuple(items)!r} must be one bool per axis ({ndim} for "
                    f"shape {dims}), or a single bool"
                )
            flags = tuple(bool(c) for c in items)
        object.__setattr__(self, "shape", dims)
        object.__setattr__(self, "closed", flags)
        object.__setattr__(self, "stiffness", _per_axis_stiffness(stiffness, ndim))
        object.__setattr__(self, "mass", as_positive("mass", mass))

    # -- named constructors -------------------------------------------------

    @classmethod
    def chain(
        cls, n: int, *, closed: bool, stiffness: float = 1.0, mass: float = 1.0
    ) -> Lattice:
        """Return a chain of ``n`` nodes, open (free ends) or closed (a ring)."""
        return cls((n,), closed=(closed,), stiffness=stiffness, mass=mass)

    @classmethod
    def plane(
        cls,
        n0: int,
        n1: int,
        *,
        stiffness: float | Sequence[float] = 1.0,
        mass: float = 1.0,
    ) -> Lattice:
        """Return an open ``n0 x n1`` patch (report section 9.2)."""
        return cls((n0, n1), closed=(False, False), stiffness=stiffness, mass=mass)

    @classmethod
    def cylinder(
        cls,
        n_open: int,
        n_closed: int,
        *,
        stiffness: float | Sequence[float] = 1.0,
        mass: float = 1.0,
    ) -> Lattice:
        """Return a cylinder: axis 0 open (along the axis), axis 1 closed (rings).

        As in report section 9.3. For a surface of revolution, axis 0 runs
        from one end ring to the other and axis 1 around each ring.
        """
        return cls(
            (n_open, n_closed), closed=(False, True), stiffness=stiffness, mass=mass
        )

    @classmethod
    def torus(
        cls,
        n0: int,
        n1: int,
        *,
        stiffness: float | Sequence[float] = 1.0,
        mass: float = 1.0,
    ) -> Lattice:
        """Return a torus: both axes closed (report section 9.1)."""
        return cls((n0, n1), closed=(True, True), stiffness=stiffness, mass=mass)

    @classmethod
    def volume(
        cls,
        n0: int,
        n1: int,
        n2: int,
        *,
        closed: bool | Sequence[bool],
        stiffness: float | Sequence[float] = 1.0,
        mass: float = 1.0,
    ) -> Lattice:
        """Return a 3D grid with any mix of open and closed axes."""
        return cls((n0, n1, n2), closed=closed, stiffness=stiffness, mass=mass)

    @classmethod
    def from_topology(
        cls,
        topology: str,
        shape: Sequence[int],
        *,
        closed: Sequence[bool] | None = None,
        stiffness: float | Sequence[float] = 1.0,
        mass: float = 1.0,
    ) -> Lattice:
        """Return the lattice of a named topology (one of :data:`TOPOLOGIES`).

        ``closed`` is required for ``"volume"`` and refused for the others,
        whose closed axes the name fixes.
        """
        if topology not in _TOPOLOGY_AXES:
            raise InputError(
                f"unknown topology {topology!r}; expected one of "
                f"{', '.join(TOPOLOGIES)}"
            )
        ndim, flags = _TOPOLOGY_AXES[topology]
        sizes = tuple(shape)
        if len(sizes) != ndim:
            raise InputError(
                f"shape {sizes!r} has {len(sizes)} axes, but topology {topology!r} "
                f"needs {ndim}"
            )
        if flags is None:
            if closed is None:
                raise InputError(
                    f"topology {topology!r} needs closed flags, one per axis "
                    "(for example closed=(False, False, True))"
                )
            flags = tuple(closed)
        elif closed is not None and tuple(bool(c) for c in closed) != flags:
            raise InputError(
                f"closed={tuple(closed)!r} contradicts topology {topology!r}, whose "
                f"axes are closed={flags}; omit closed or use topology 'volume'"
            )
        return cls(sizes, closed=flags, stiffness=stiffness, mass=mass)

    # -- derived properties --------------------------------------------------

    @property
    def ndim(self) -> int:
        """Number of axes ``d``."""
        return len(self.shape)

    @property
    def n_nodes(self) -> int:
        """Number of nodes ``N = prod(shape)``."""
        return math.prod(self.shape)

    @property
    def topology(self) -> str:
        """Name of the topology: one of :data:`TOPOLOGIES`, or ``"grid"``."""
        for name, (ndim, flags) in _TOPOLOGY_AXES.items():
            if ndim == self.ndim and flags in (None, self.closed):
                return name
        return "grid"

    def axis_omega2(self, axis: int) -> FloatArray:
        """Squared angular frequencies contributed by one axis, shape ``(n_axis,)``.

        Entry ``k`` is ``(K_a / M) lambda_k`` for per-axis mode index ``k``
        (non-decreasing in ``k``); ``omega^2`` of a mode is the sum over axes.
        """
        a = as_count("axis", axis, low=0, high=self.ndim - 1)
        return axis_omega2(
            self.shape[a],
            closed=self.closed[a],
            stiffness=self.stiffness[a],
            mass=self.mass,
        )

    def omega2_grid(self) -> FloatArray:
        """``omega^2`` of every mode in the coefficient layout, shape ``shape``.

        Entry ``[k_0, ..., k_{d-1}]`` is the eigenvalue of the mode whose
        coefficient :meth:`transform` puts at that position.
        """
        grid = np.zeros(self.shape)
        for a in range(self.ndim):
            index = [None] * self.ndim
            index[a] = slice(None)  # type: ignore[call-overload]
            grid = grid + self.axis_omega2(a)[tuple(index)]
        return grid

    # -- thin aliases of the free functions of the layers above ----------------
    # (imported when called: the lattice is the data the stack is built on, and
    # imports nothing above it when loaded; see the contract in pyproject.toml)

    def lowest_modes(self, n_modes: int) -> ModeSet:
        """Return the ``n_modes`` lowest analytic modes; see :func:`~modalmotion.core.modes.lowest_modes`."""  # noqa: E501
        from modalmotion.core.modes import lowest_modes

        return lowest_modes(self, n_modes)

    def transform(self, field: Any) -> FloatArray:
        """Return all modal coefficients of a field; see :func:`~modalmotion.core.transform.forward`."""  # noqa: E501
        from modalmotion.core.transform import forward

        return forward(self, field)

    def inverse_transform(self, coefficients: Any) -> FloatArray:
        """Return the field with these modal coefficients; see :func:`~modalmotion.core.transform.inverse`."""  # noqa: E501
        from modalmotion.core.transform import inverse

        return inverse(self, coefficients)

    def stiffness_matrix(self) -> csr_array:
        """Return the assembled ``N x N`` stiffness matrix ``K`` (CSR)."""
        from modalmotion.core.assembly import stiffness_matrix

        return stiffness_matrix(self)

    def mass_matrix(self) -> csr_array:
        """Return the assembled ``N x N`` lumped mass matrix ``M = m I`` (CSR)."""
        from modalmotion.core.assembly import mass_matrix

        return mass_matrix(self)

    def __repr__(self) -> str:
        return (
            f"Lattice(shape={self.shape}, closed={self.closed}, "
            f"stiffness={self.stiffness}, mass={self.mass})"
        )
