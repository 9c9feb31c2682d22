"""Regenerate viewer/test/fixtures/tiny.mmscene (read by the Python and JS tests)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

from test_scene import FIXTURE, tiny_scene  # noqa: E402

from modalmotion.viewer.scene import write_scene  # noqa: E402

if __name__ == "__main__":
    write_scene(FIXTURE, tiny_scene())
    print(f"wrote {FIXTURE}")
