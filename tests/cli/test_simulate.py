import numpy as np
import pytest
from clitools import run
from numpy.testing import assert_allclose

from modalmotion import Lattice
from modalmotion.dynamics import damping_coefficients, simulate


def test_simulate_writes_the_run_and_matches_the_library(capsys, tmp_path):
    out = tmp_path / "run.npz"
    code, stdout, err = run(
        capsys,
        "simulate",
        "--topology",
        "cylinder",
        "--shape",
        "6x8",
        "--modes",
        "12",
        "--force",
        "2,3:0,0,1@0-0.3",
        "--force",
        "5,0:1,0,0",
        "--damping",
        "0.1,0.02",
        "--dt",
        "0.1",
        "--steps",
        "40",
        "--out",
        str(out),
        "--plot",
    )
    assert code == 0, err
    assert "40 of 40" in stdout
    with np.load(out) as f:
        assert f["times"].shape == (41,)
        assert f["displacements"].shape == (41, 48, 3)
        assert f["amplitudes"].shape == (41, 12, 3)
        assert f["energy"].shape == (41,)
        assert f["omega2"].shape == (12,)
        lat = Lattice.cylinder(6, 8)
        modes = lat.lowest_modes(12)
        # the windows as rectangular pulses (a force held from T0 to T1)
        tap = np.zeros((48, 3))
        tap[2 * 8 + 3, 2] = 1.0
        held = np.zeros((48, 3))
        held[5 * 8 + 0, 0] = 1.0
        ref = simulate(
            modes,
            dt=0.1,
            n_steps=40,
            pulses=[(tap, 0.0, 0.3), (held, 0.0, np.inf)],
            damping=damping_coefficients(modes.omega2, alpha=0.1, beta=0.02),
        )
        assert_allclose(f["amplitudes"], ref.amplitudes, atol=1e-12)
        assert_allclose(f["displacements"], ref.displacements(), atol=1e-12)
    assert (tmp_path / "run_amplitudes.png").exists()
    assert (tmp_path / "run_energy.png").exists()


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--force", "9,0:0,0,1"], "node (9, 0) is outside the 6x8 lattice"),
        (["--force", "1:0,0,1"], "has 1 indices for a lattice with 2 axes"),
        (["--force", "1,1:0,1"], "give three finite components"),
        (["--force", "1,1"], "has no ':'"),
        (["--force", "1,1:0,0,1@2-1"], "needs 0 <= T0 <= T1"),
        (["--dt", "0"], "--dt '0' must be a finite number > 0"),
        (["--dt", "nan"], "--dt 'nan' must be a finite number > 0"),
        (["--damping", "-1,0"], "alpha=-1.0 must be a finite number >= 0"),
        (["--steps", "0"], "--steps 0 must be an integer >= 1"),
        (["--modes", "49"], "--count 49 is outside 1..48"),
    ],
)
def test_simulate_bad_input(capsys, tmp_path, extra, message):
    base = {
        "--topology": "cylinder",
        "--shape": "6x8",
        "--modes": "4",
        "--dt": "0.1",
        "--steps": "3",
        "--out": str(tmp_path / "r.npz"),
    }
    argv = ["simulate"]
    override = dict(zip(extra[::2], extra[1::2], strict=True))
    forces = [v for k, v in override.items() if k == "--force"]
    for key, value in {
        **base,
        **{k: v for k, v in override.items() if k != "--force"},
    }.items():
        argv.append(f"{key}={value}")
    argv += [f"--force={f}" for f in forces]
    code, _out, err = run(capsys, *argv)
    assert code == 2
    assert err.startswith("error: ")
    assert err.count("\n") == 1
    assert message in err
    assert not (tmp_path / "r.npz").exists()


def test_a_force_window_does_not_depend_on_the_step(capsys, tmp_path):
    runs = {}
    for dt, steps in (("0.1", "30"), ("0.3", "10"), ("0.075", "40")):
        out = tmp_path / f"run{dt}.npz"
        code, _, err = run(
            capsys,
            "simulate",
            "--topology",
            "plane",
            "--shape",
            "4x5",
            "--modes",
            "20",
            "--force",
            "2,3:0,0.5,1@0.05-1.02",
            "--damping",
            "0.05,0.02",
            "--dt",
            dt,
            "--steps",
            steps,
            "--out",
            str(out),
        )
        assert code == 0, err
        with np.load(out) as f:
            runs[dt] = (f["times"], f["displacements"])
    common = [0.3, 0.9, 1.5, 2.1, 3.0]
    picks = {
        dt: d[[int(np.argmin(np.abs(t - c))) for c in common]]
        for dt, (t, d) in runs.items()
    }
    scale = np.abs(picks["0.1"]).max()
    for dt in ("0.3", "0.075"):
        assert np.abs(picks[dt] - picks["0.1"]).max() <= 1e-9 * scale
