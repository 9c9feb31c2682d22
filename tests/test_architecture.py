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
