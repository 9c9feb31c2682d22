"""The viewer's scene file: layout, closed-form mode shapes, checks, shared fixture."""

import struct
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose, assert_array_equal

from modalmotion import InputError, Lattice
from modalmotion.imaging import cylinder_faces
from modalmotion.viewer.scene import (
    MAGIC,
    Scene,
    _dominant,
    encode_scene,
    read_scene,
    scene_from_nodes,
    write_scene,
)

FIXTURES = Path(__file__).parents[2] / "viewer" / "test" / "fixtures"
FIXTURE = FIXTURES / "tiny.mmscene"
MESH_FIXTURE = FIXTURES / "mesh.mmscene"
EMBEDDED_FIXTURE = FIXTURES / "embedded.mmscene"
EMBEDDED_SHAPES_FIXTURE = FIXTURES / "embedded_shapes.mmscene"


def tiny_scene():
    """The shared fixture: a 6x10 cylinder, 12 modes, 5 frames (deterministic)."""
    lattice = Lattice.cylinder(6, 10)
    psi = 2 * np.pi * np.arange(10) / 10
    z = np.linspace(-20, 20, 6)
    x0 = np.stack(
        np.broadcast_arrays(15 * np.cos(psi)[None], 15 * np.sin(psi)[None], z[:, None]),
        -1,
    ).reshape(-1, 3)
    t = np.arange(5) * 0.1
    breathe = 1 + 0.15 * np.sin(2 * np.pi * t / 0.5)
    nodes = x0[None] * np.array([1, 1, 0])[None, None] * breathe[:, None, None]
    nodes[..., 2] = x0[:, 2][None] * (1 - 0.05 * np.sin(2 * np.pi * t / 0.5))[:, None]
    return scene_from_nodes(
        lattice, nodes, t, cylinder_faces(6, 10), n_modes=12, title="tiny"
    )


def mesh_scene():
    """A mesh scene with uploaded shapes (the tiny cylinder's triangles, 10 shapes)."""
    lattice = tiny_scene()
    modes = lattice.lattice.lowest_modes(10)
    x0 = lattice.reference
    t = np.arange(4) * 0.1
    u = np.stack([np.sin(2 * np.pi * tk / 0.4) * 0.1 * x0 for tk in t])
    q = np.stack([modes.project(ut) for ut in u])
    return Scene.from_shapes(
        modes.vectors, modes.omega2, x0, lattice.faces, t, q, title="mesh"
    )


def embedded_scene():
    """An embedded scene: an ellipsoid's mesh in a 5x4x6 lattice (axis 1 closed).

    91 vertices: not a multiple of the viewer's four nodes a texel.
    """
    from modalmotion.core import EmbeddedModes

    rings, around = 7, 13
    th = np.pi * (np.arange(rings) + 0.5) / rings
    ps = 2 * np.pi * np.arange(around) / around
    t, p = np.meshgrid(th, ps, indexing="ij")
    x0 = np.stack(
        [30 * np.sin(t) * np.cos(p), 20 * np.sin(t) * np.sin(p), 45 * np.cos(t)], -1
    ).reshape(-1, 3)
    lattice = Lattice.volume(5, 4, 6, closed=(False, True, False), mass=2.0)
    emb = EmbeddedModes(lattice.lowest_modes(18), [-35.0, -25.0, -50.0], [70, 50, 100])
    times = np.arange(5) * 0.1
    q = np.zeros((5, 18, 3))
    for k in range(5):
        q[k, :, 0] = np.sin(0.7 * np.arange(18) + k) * 4.0
        q[k, :, 2] = np.cos(0.3 * np.arange(18) - k) * 3.0
    return Scene.from_embedded(
        emb, x0, cylinder_faces(rings, around), times, q, title="embedded"
    )


def embedded_shapes_scene():
    """The embedded scene with its mode values uploaded (a mesh scene of shapes).

    The browser test renders both: the same picture from two code paths.
    """
    scene = embedded_scene()
    return Scene.from_shapes(
        scene.mode_shapes(),
        scene.omega2,
        scene.reference,
        scene.faces,
        scene.times,
        scene.amplitudes,
        title="embedded (shapes)",
    )


def test_embedded_scene_round_trip_without_any_n_by_p_buffer(tmp_path):
    scene = embedded_scene()
    write_scene(tmp_path / "e.mmscene", scene)
    data = (tmp_path / "e.mmscene").read_bytes()
    import json

    (length,) = struct.unpack("<I", data[8:12])
    header = json.loads(data[12 : 12 + length])
    assert header["kind"] == "embedded"
    assert "shapes" not in header["buffers"]
    assert header["buffers"]["mode_index"]["shape"] == [18, 3]
    back = read_scene(tmp_path / "e.mmscene")
    assert back.embedded is not None
    assert back.embedded.lattice.shape == (5, 4, 6)
    # the mode values come back from the wave numbers and the box alone
    assert_allclose(
        back.mode_shapes(), scene.embedded.evaluate(scene.reference), atol=1e-5
    )
    assert_allclose(
        back.displacement(back.amplitudes[3]),
        scene.embedded.reconstruct(scene.reference, scene.amplitudes[3]),
        atol=1e-3,
    )


def test_embedded_scenes_keep_to_the_viewers_mode_budget():
    from modalmotion.core import EmbeddedModes

    emb = EmbeddedModes(
        Lattice.volume(8, 8, 8, closed=False).lowest_modes(101), [0, 0, 0], [1, 1, 1]
    )
    x0 = np.random.default_rng(0).uniform(size=(5, 3))
    with pytest.raises(InputError, match="at most 100"):
        Scene.from_embedded(emb, x0, [[0, 1, 2]], [0.0], np.zeros((1, 101, 3)))


@pytest.mark.parametrize(
    "lattice",
    [Lattice.cylinder(5, 8, mass=2.0), Lattice.plane(4, 7), Lattice.torus(6, 5)],
)
def test_closed_form_mode_shapes_equal_the_library_modes(lattice):
    modes = lattice.lowest_modes(lattice.n_nodes)
    q = np.zeros((1, lattice.n_nodes, 3))
    scene = Scene.from_modes(
        modes, np.zeros((lattice.n_nodes, 3)), np.zeros((0, 3), int), [0.0], q
    )
    assert_allclose(scene.mode_shapes(), modes.vectors, atol=1e-14)


def test_round_trip_and_check_buffer(tmp_path):
    scene = tiny_scene()
    write_scene(tmp_path / "a.mmscene", scene)
    back = read_scene(tmp_path / "a.mmscene")
    assert back.lattice == scene.lattice
    assert_allclose(back.reference, scene.reference, rtol=1e-6)
    assert_allclose(back.amplitudes, scene.amplitudes, rtol=1e-6, atol=1e-6)
    assert_array_equal(back.mode_index, scene.mode_index)
    assert back.title == "tiny"
    assert back.dominant == scene.dominant
    data = (tmp_path / "a.mmscene").read_bytes()
    assert data[:8] == MAGIC
    (length,) = struct.unpack("<I", data[8:12])
    assert length % 4 == 0
    # the stored check is Phi q of the last frame, against the library's modes
    modes = scene.lattice.lowest_modes(12)
    expected = modes.reconstruct(scene.amplitudes[-1])
    import json

    header = json.loads(data[12 : 12 + length])
    spec = header["buffers"]["check"]
    body = data[12 + length :]
    check = np.frombuffer(body[spec["offset"] : spec["offset"] + spec["length"]], "<f4")
    assert_allclose(check.reshape(-1, 3), expected, atol=1e-4)


def test_the_shared_fixtures_are_current():
    # the JS tests (viewer/test/) read the same files; float32 content compared
    # with a tolerance (the last bit of a cosine may differ between machines)
    for path, scene in (
        (FIXTURE, tiny_scene()),
        (MESH_FIXTURE, mesh_scene()),
        (EMBEDDED_FIXTURE, embedded_scene()),
        (EMBEDDED_SHAPES_FIXTURE, embedded_shapes_scene()),
    ):
        stored = read_scene(path)
        hint = f"{path.name} is stale: run 'python tests/viewer/make_fixture.py'"
        assert stored.title == scene.title, hint
        assert stored.dominant == scene.dominant, hint
        for name in ("reference", "amplitudes", "omega2", "times"):
            assert_allclose(
                getattr(stored, name),
                getattr(scene, name),
                rtol=1e-6,
                atol=1e-6,
                err_msg=hint,
            )
        assert_array_equal(stored.faces, scene.faces, err_msg=hint)


def test_mesh_scene_with_uploaded_shapes(tmp_path):
    scene = mesh_scene()
    write_scene(tmp_path / "m.mmscene", scene)
    back = read_scene(tmp_path / "m.mmscene")
    assert back.lattice is None
    assert back.shapes.shape == (60, 10)
    assert_allclose(
        back.displacement(back.amplitudes[2]),
        scene.displacement(scene.amplitudes[2]),
        atol=1e-4,
    )
    with pytest.raises(InputError, match=r"must be \(N, p\)"):
        Scene.from_shapes(
            np.zeros((5, 2)),
            [1.0],
            np.zeros((5, 3)),
            np.zeros((0, 3), int),
            [0.0],
            np.zeros((1, 2, 3)),
        )


def test_bad_scene_files(tmp_path):
    data = encode_scene(tiny_scene())
    (tmp_path / "magic.mmscene").write_bytes(b"NOTSCENE" + data[8:])
    with pytest.raises(InputError, match=r"not a modalmotion scene"):
        read_scene(tmp_path / "magic.mmscene")
    (tmp_path / "short.mmscene").write_bytes(data[:-100])
    with pytest.raises(InputError, match=r"truncated: buffer 'check'"):
        read_scene(tmp_path / "short.mmscene")
    bumped = data.replace(b'"version": 1', b'"version": 9')
    (tmp_path / "v9.mmscene").write_bytes(bumped)
    with pytest.raises(InputError, match=r"version 9"):
        read_scene(tmp_path / "v9.mmscene")
    wrong = data.replace(b'"frames": 5', b'"frames": 4')
    (tmp_path / "sizes.mmscene").write_bytes(wrong)
    with pytest.raises(InputError, match=r"buffer 'times' has shape \(5,\)"):
        read_scene(tmp_path / "sizes.mmscene")
    with pytest.raises(InputError, match=r"does not exist"):
        read_scene(tmp_path / "none.mmscene")


def test_scene_needs_a_2d_lattice():
    modes = Lattice.chain(8, closed=True).lowest_modes(3)
    with pytest.raises(InputError, match=r"2D lattices"):
        Scene.from_modes(
            modes, np.zeros((8, 3)), np.zeros((0, 3), int), [0.0], np.zeros((1, 3, 3))
        )


@given(st.integers(0, 2**32 - 1))
@settings(max_examples=25, deadline=None)
def test_dominant_modes_do_not_depend_on_rounding_noise(seed):
    # modes 1 and 4 move alike (a tie), mode 6 moves most, the others only
    # by rounding noise: the choice is the same for any noise
    rng = np.random.default_rng(seed)
    q = 1e-15 * rng.standard_normal((5, 8, 3))
    wave = np.sin(np.arange(5))[:, None]
    q[:, 6] += 3.0 * wave
    q[:, 1] += wave
    q[:, 4] += wave * (1 + 1e-14 * rng.standard_normal())
    assert _dominant(q, 4) == (6, 1, 4, 0)


def test_frequency_scale_travels_in_the_header_and_bad_values_are_refused(tmp_path):
    from dataclasses import replace

    scene = replace(tiny_scene(), frequency_scale=2.5, damping_ratio=1.5)
    write_scene(tmp_path / "s.mmscene", scene)
    back = read_scene(tmp_path / "s.mmscene")
    assert back.frequency_scale == 2.5
    assert back.damping_ratio == 1.5  # over-damped is a valid choice
    data = (tmp_path / "s.mmscene").read_bytes()
    for bad in (b'"frequency_scale": 0.0', b'"frequency_scale": -25'):
        damaged = data.replace(b'"frequency_scale": 2.5', bad)
        assert damaged != data
        (tmp_path / "bad.mmscene").write_bytes(damaged)
        with pytest.raises(InputError, match="frequency_scale"):
            read_scene(tmp_path / "bad.mmscene")
