"""The core layer imports no image, file, plotting or terminal library."""

import subprocess
import sys

import pytest

HEAVY = ["nibabel", "SimpleITK", "meshio", "rich", "matplotlib"]


@pytest.mark.parametrize(
    "module",
    [
        "modalmotion",
        "modalmotion.core",
        "modalmotion.dynamics",
        "modalmotion.imaging",
        "modalmotion.animate",
    ],
)
def test_core_does_not_import_heavy_dependencies(module):
    code = f"import {module}, sys; print([m for m in {HEAVY!r} if m in sys.modules])"
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    )
    assert out.stdout.strip() == "[]"


# Functions of the CLI over 60 lines when this check was written (issue #12:
# none may be): they may only shrink, and no other may grow past 60.
_LONG_CLI_FUNCTIONS = {
    "batch.py:_run_tasks": 68,
    "batch.py:run_batch": 78,
    "commands.py:run_dispersion": 61,
    "demo.py:_heart": 65,
    "demo_media.py:write_report": 93,
    "head.py:run_head": 71,
    "phonons.py:run_phonon_dispersion": 69,
    "simulate.py:run_simulate": 73,
}


def test_cli_functions_are_short_or_shrinking():
    import ast
    from pathlib import Path

    import modalmotion.cli

    grown = []
    for path in sorted(Path(modalmotion.cli.__file__).parent.glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                length = node.end_lineno - node.lineno + 1
                allowed = _LONG_CLI_FUNCTIONS.get(f"{path.name}:{node.name}", 60)
                if length > allowed:
                    grown.append(f"{path.name}:{node.name} {length} > {allowed}")
    assert grown == []
