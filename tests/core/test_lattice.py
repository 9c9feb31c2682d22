import numpy as np
import pytest

from modalmotion import InputError, Lattice


def test_named_constructors():
    assert Lattice.chain(5, closed=True).topology == "closed-chain"
    assert Lattice.chain(5, closed=False).topology == "open-chain"
    assert Lattice.plane(3, 4).closed == (False, False)
    assert Lattice.cylinder(3, 4).closed == (False, True)
    assert Lattice.torus(3, 4).topology == "torus"
    vol = Lattice.volume(
        2, 3, 4, closed=(True, False, True), stiffness=(1, 2, 3), mass=2
    )
    assert (vol.shape, vol.stiffness, vol.mass, vol.n_nodes) == (
        (2, 3, 4),
        (1.0, 2.0, 3.0),
        2.0,
        24,
    )
    assert Lattice((3, 4), closed=(True, False)).topology == "grid"


def test_from_topology():
    lat = Lattice.from_topology("cylinder", (4, 5), stiffness=(1.0, 2.0))
    assert lat == Lattice.cylinder(4, 5, stiffness=(1.0, 2.0))
    assert hash(lat) == hash(Lattice.cylinder(4, 5, stiffness=(1.0, 2.0)))
    assert Lattice.from_topology("volume", (2, 2, 2), closed=(1, 0, 1)).closed == (
        True,
        False,
        True,
    )


def test_immutable():
    lat = Lattice.plane(3, 4)
    with pytest.raises(AttributeError):
        lat.shape = (4, 4)  # type: ignore[misc]


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: Lattice((0, 3), closed=False), r"shape\[0\]=0 is out of range"),
        (lambda: Lattice((-2,), closed=False), r"shape\[0\]=-2 is out of range"),
        (
            lambda: Lattice((2.5, 3), closed=False),
            r"shape\[0\]=2\.5 must be an integer",
        ),
        (
            lambda: Lattice((2, 2, 2, 2), closed=False),
            r"has 4 axes; a lattice has 1, 2 or 3",
        ),
        (lambda: Lattice((), closed=False), r"has 0 axes"),
        (
            lambda: Lattice((3, 3), closed=(True,)),
            r"closed=\(True,\) must be one bool per axis",
        ),
        (
            lambda: Lattice((3, 3), closed=False, stiffness=0.0),
            r"stiffness=0\.0 must be a finite",
        ),
        (
            lambda: Lattice((3, 3), closed=False, stiffness=(1, -1)),
            r"stiffness\[1\]=-1 must be",
        ),
        (
            lambda: Lattice((3, 3), closed=False, stiffness=(1, 2, 3)),
            r"has 3 values for a lattice",
        ),
        (
            lambda: Lattice((3,), closed=False, mass=np.inf),
            r"mass=inf must be a finite number",
        ),
        (
            lambda: Lattice((3,), closed=False, mass="heavy"),
            r"mass='heavy' must be a finite",
        ),
        (
            lambda: Lattice.from_topology("sphere", (3,)),
            r"unknown topology 'sphere'; expected",
        ),
        (
            lambda: Lattice.from_topology("plane", (3,)),
            r"shape \(3,\) has 1 axes, but topology",
        ),
        (lambda: Lattice.from_topology("volume", (3, 3, 3)), r"needs closed flags"),
        (
            lambda: Lattice.from_topology("torus", (3, 3), closed=(False, True)),
            r"contradicts",
        ),
    ],
)
def test_bad_input_names_the_value(call, message):
    with pytest.raises(InputError, match=message):
        call()
