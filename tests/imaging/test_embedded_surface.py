"""Tracking any shape with embedded modes: the phantom's LV + RV blood pools."""

import numpy as np
import pytest
from clitools import run
from scipy.spatial import cKDTree
from skimage.measure import marching_cubes

from modalmotion.errors import InputError
from modalmotion.imaging import HeartPhantom, heart_phantom
from modalmotion.imaging.phantom import _BLOOD
from modalmotion.imaging.pipeline import TrackingSettings, track
from modalmotion.imaging.surface import EmbeddedSurface, embedded_from_mask
from modalmotion.io.images import save_sequence, save_volume
from modalmotion.io.meshes import save_ply

pytestmark = pytest.mark.slow

FRAMES, SIZE = 8, 40


@pytest.fixture(scope="module")
def phantom():
    p = HeartPhantom()
    images, affine, _, _ = heart_phantom(frames=FRAMES, size=SIZE, params=p, rng=3)
    return p, images, affine


def _blood(p, affine, shape, phase, fine=1):
    """The true blood (LV cavity + RV) at the voxel centres, or on a finer grid."""
    h = affine[0, 0]
    axes = [
        affine[a, 3] - h / 2 + h / fine * (np.arange(shape[a] * fine) + 0.5)
        for a in range(3)
    ]
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), -1)
    return p.labels(pts, phase) == _BLOOD, pts


def _distances(p, affine, shape, phase, nodes):
    """Distance (voxels) of nodes to the true boundary (isosurface at 2x)."""
    blood, pts = _blood(p, affine, shape, phase, fine=2)
    v, _, _, _ = marching_cubes(np.pad(blood, 1).astype(np.float32), 0.5)
    world = (v - 1) * (affine[0, 0] / 2) + pts[0, 0, 0]
    d, _ = cKDTree(world).query(nodes)
    return d / affine[0, 0]


def test_lv_plus_rv_tracked_within_half_a_voxel_every_frame(phantom):
    p, images, affine = phantom
    m0, _ = _blood(p, affine, images.shape[:3], 0.0)
    start = embedded_from_mask(m0, affine)
    # two pieces (the septum's myocardium parts the pools): one lattice for both
    assert start.volume() / 1e3 == pytest.approx(
        m0.sum() * affine[0, 0] ** 3 / 1e3, rel=0.08
    )
    settings = TrackingSettings.preset("phantom")
    done = list(track((images[..., t] for t in range(FRAMES)), affine, start, settings))
    assert len(done) == FRAMES
    means = [
        _distances(p, affine, images.shape[:3], t / FRAMES, d.fit.surface.nodes).mean()
        for t, d in enumerate(done)
    ]
    assert max(means) <= 0.5, np.round(means, 3)
    # it moved: the end-systolic frame is far from the first one
    es = int(np.argmin([d.fit.surface.volume() for d in done]))
    assert es > 0
    moved = np.linalg.norm(done[es].fit.surface.nodes - start.nodes, axis=1).mean()
    assert moved > affine[0, 0]


def test_track_any_topology_and_a_surface_mesh_from_the_command_line(
    phantom, tmp_path, capsys
):
    import json

    p, images, affine = phantom
    save_sequence(tmp_path / "seq.nii.gz", images, affine, frame_duration=0.1)
    m0, _ = _blood(p, affine, images.shape[:3], 0.0)
    save_volume(tmp_path / "blood.nii.gz", m0.astype(np.uint8), affine)
    code, _, err = run(
        capsys, "track", str(tmp_path / "seq.nii.gz"), "--mask",
        str(tmp_path / "blood.nii.gz"), "--topology", "any", "--out",
        str(tmp_path / "a"), "--quiet",
    )  # fmt: skip
    assert code == 0, err
    summary = json.loads((tmp_path / "a" / "summary.json").read_text())
    assert summary["topology"] == "any"
    assert summary["frames_tracked"] == FRAMES
    # the modal analysis of an embedded track: nested least squares
    code, _, err = run(capsys, "analyze", str(tmp_path / "a"), "--quiet")
    assert code == 0, err
    analysis = json.loads((tmp_path / "a" / "summary.json").read_text())
    assert 1 <= analysis["modes_for_95_percent"] <= 60
    # tracked in the lowest 60 modes: they explain (almost) all of it
    assert analysis["rms_error_percent_at_p"]["60"] < 2.0
    # the same start as a mesh file
    start = embedded_from_mask(m0, affine)
    save_ply(tmp_path / "start.ply", start.nodes, start.faces())
    code, _, err = run(
        capsys, "track", str(tmp_path / "seq.nii.gz"), "--surface",
        str(tmp_path / "start.ply"), "--out", str(tmp_path / "b"), "--quiet",
    )  # fmt: skip
    assert code == 0, err
    with np.load(tmp_path / "b" / "track.npz") as f:
        nodes = f["nodes"]
    assert nodes.shape == (FRAMES, len(start.nodes), 3)
    d = _distances(p, affine, images.shape[:3], 3 / FRAMES, nodes[3])
    assert d.mean() <= 0.5
    # the same mesh 200 mm beside the image: refused in one line, nothing written
    save_ply(tmp_path / "beside.ply", start.nodes + 200.0, start.faces())
    code, _, err = run(
        capsys, "track", str(tmp_path / "seq.nii.gz"), "--surface",
        str(tmp_path / "beside.ply"), "--out", str(tmp_path / "c"), "--quiet",
    )  # fmt: skip
    assert code == 2
    assert f"of {len(start.nodes)} points lie off the image" in err
    assert len(err.strip().splitlines()) == 1
    assert not (tmp_path / "c").exists()


def test_embedded_surface_checks_its_input():
    x = np.random.default_rng(0).normal(size=(10, 3))
    with pytest.raises(InputError, match="triangles"):
        EmbeddedSurface.around(x, [[0, 1, 20]])
