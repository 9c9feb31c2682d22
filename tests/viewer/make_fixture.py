"""Regenerate viewer/test/fixtures/*.mmscene (read by the Python and JS tests)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

from test_scene import (
    EMBEDDED_FIXTURE,
    EMBEDDED_SHAPES_FIXTURE,
    FIXTURE,
    MESH_FIXTURE,
    embedded_scene,
    embedded_shapes_scene,
    mesh_scene,
    tiny_scene,
)

from modalmotion.viewer.scene import write_scene

if __name__ == "__main__":
    for path, scene in (
        (FIXTURE, tiny_scene()),
        (MESH_FIXTURE, mesh_scene()),
        (EMBEDDED_FIXTURE, embedded_scene()),
        (EMBEDDED_SHAPES_FIXTURE, embedded_shapes_scene()),
    ):
        write_scene(path, scene)
        sys.stdout.write(f"wrote {path}\n")
