"""Fuzz the option parser: hostile values for every value-taking option.

For each of the numerical subcommands, a small valid command line (fast to
run) gets one to three of its options replaced by values from a pool of
hostile classes (empty, not a number, NaN, infinities, zero, negative, huge,
tiny, malformed lists, very long, non-ASCII). The command must either run
(exit 0) or refuse with one line (exit 2, ``error: ...``): never a traceback,
never a hang (each run under an alarm), never a file outside its folder.
Output paths are never fuzzed (they point into the test's folder).
"""

from __future__ import annotations

import signal
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from modalmotion.cli.main import build_parser, main

HOSTILE = [
    "",
    " ",
    "abc",
    "nan",
    "inf",
    "-inf",
    "0",
    "-1",
    "1",
    "2",
    "1e308",
    "-1e308",
    "1e-300",
    "99999999999",
    "3e8",
    "0.5",
    "1,2",
    "1,2,3,4",
    "-4x5",
    "2x2x2x2",
    "0x0",
    "1:2",
    "9" * 400,
    "é",
    "--",
]
# options that name files or folders (never fuzzed: they point into tmp_path)
PATHS = {
    *("out", "save", "couplings", "field", "mesh", "manifest", "volume", "mask"),
    *("surface", "sequence"),
}
SECONDS = 30  # a run longer than this is a hang


def _base(tmp_path: Path) -> dict[str, list[str]]:
    field = tmp_path / "field.npy"
    np.save(field, np.random.default_rng(0).standard_normal((16, 3)))
    obj = tmp_path / "tetra.obj"
    obj.write_text(
        "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n"
    )
    out = tmp_path / "out"
    out.mkdir(exist_ok=True)  # the files' folder (a command makes its own folders)
    return {
        "simulate": [
            "simulate", "--topology", "plane", "--shape", "4x4", "--modes", "3",
            "--force", "1,1:0,0,1", "--dt", "0.1", "--steps", "3",
            "--out", str(out / "run.npz"),
        ],
        "modes": ["modes", "--topology", "plane", "--shape", "4x4", "--count", "3"],
        "dispersion": ["dispersion", "--topology", "open-chain", "--shape", "5"],
        "transform": [
            "transform", str(field), "--topology", "plane", "--shape", "4x4",
            "--count", "3",
        ],
        "phantom heart": [
            "phantom", "heart", "--size", "16", "--frames", "2",
            "--out", str(out / "heart.nii.gz"),
        ],
        "phantom echo": [
            "phantom", "echo", "--frames", "4", "--out", str(out / "echo.nii.gz"),
        ],
        "mesh": [
            "mesh", str(obj), "--out", str(out / "mesh"), "--modes", "3",
            "--frames", "2", "--size", "64x64",
        ],
    }  # fmt: skip


def _options(command: str) -> list[str]:
    """The value-taking optional arguments of a (sub)subcommand."""
    parser = build_parser()
    for word in command.split():
        sub = next(
            a
            for a in parser._actions
            if a.__class__.__name__.endswith("SubParsersAction")
        )
        parser = sub.choices[word]  # type: ignore[attr-defined]
    found = []
    for action in parser._actions:
        flags = [f for f in action.option_strings if f.startswith("--")]
        if not flags or action.nargs == 0 or action.dest in PATHS:
            continue
        if action.choices is not None:  # argparse itself checks choices
            continue
        found.append(flags[0])
    return found


def _with(argv: list[str], flag: str, value: str) -> list[str]:
    """``argv`` with ``flag`` set to ``value`` (replaced, or appended)."""
    out = list(argv)
    if flag in out:
        out[out.index(flag) + 1] = value
    else:
        out += [flag, value]
    return out


class _Hang(Exception):
    pass


def _alarm(signum, frame):
    raise _Hang


COMMANDS = [
    "simulate",
    "modes",
    "dispersion",
    "transform",
    "phantom heart",
    "phantom echo",
    "mesh",
]


@pytest.mark.parametrize("command", COMMANDS)
def test_every_base_command_line_runs(tmp_path, capsys, command):
    """The lines the hostile values go into run as they are.

    A base that is refused itself fuzzed nothing: every example ended at
    that refusal. ``phantom echo --frames 2`` and ``mesh --size 32x32``
    were under their minimums, and ``simulate`` and ``phantom`` wrote into
    a folder that did not exist; ``mesh --duration 1e-300`` and ``--nodes
    1e11`` kept their tracebacks.
    """
    code = main(_base(tmp_path)[command])
    assert code == 0, capsys.readouterr().err


@pytest.fixture(scope="module")
def tracked_phantom(tmp_path_factory):
    """A 16^3, two-frame phantom and its mask, for ``track``'s options."""
    folder = tmp_path_factory.mktemp("fuzz-phantom")
    seq = folder / "seq.nii.gz"
    argv = ["phantom", "heart", "--size", "16", "--frames", "2", "--out", str(seq)]
    assert main(argv) == 0
    return seq, folder / "seq_mask0.nii.gz"


@pytest.mark.parametrize("command", [*COMMANDS, "track"])
@given(data=st.data())
@settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
def test_hostile_option_values(tmp_path, capsys, tracked_phantom, command, data):
    options = _options(command)
    assert options, f"{command} has value-taking options"
    if command == "track":  # a start region of its own: not --seed / --contour
        seq, mask = tracked_phantom
        argv = [
            *("track", str(seq), "--mask", str(mask), "--grid", "6x8"),
            *("--modes", "5", "--out", str(tmp_path / "out" / "track")),
        ]
        options = [o for o in options if o not in ("--seed", "--contour")]
    else:
        argv = _base(tmp_path)[command]
    for flag in data.draw(
        st.lists(st.sampled_from(options), min_size=1, max_size=3, unique=True)
    ):
        argv = _with(argv, flag, data.draw(st.sampled_from(HOSTILE)))
    before = set(Path.cwd().iterdir())
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(SECONDS)
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse: usage errors and --help
        code = exc.code
    except _Hang:
        pytest.fail(f"modalmotion {' '.join(argv)!r} ran past {SECONDS} s")
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    out, err = capsys.readouterr()
    assert code in (0, 2), f"exit {code} for {argv}: {err}"
    assert "Traceback" not in out + err, argv
    if code == 2:
        lines = [line for line in err.splitlines() if line.strip()]
        assert lines, argv
        assert lines[-1].startswith("error: "), (argv, err)
    assert set(Path.cwd().iterdir()) == before, f"{argv} wrote into the working folder"
