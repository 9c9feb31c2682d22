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
        [sys.executable, "-c", code], capture_output=True, encoding="utf-8", check=True
    )
    assert out.stdout.strip() == "[]"


# No function of the CLI over 60 lines (issue #12): a subcommand parses, calls
# the library and writes; anything longer is logic that belongs elsewhere.
_CLI_FUNCTION_LINES = 60


def test_cli_functions_are_short():
    import ast
    from pathlib import Path

    import modalmotion.cli

    grown = []
    for path in sorted(Path(modalmotion.cli.__file__).parent.glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                length = node.end_lineno - node.lineno + 1
                if length > _CLI_FUNCTION_LINES:
                    grown.append(f"{path.name}:{node.name} {length} lines")
    assert grown == []
