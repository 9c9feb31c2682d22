"""Animation in modal space: interpolated or driven modal amplitudes, level of detail.

Builds on :mod:`modalmotion.core` and :mod:`modalmotion.dynamics` (arrays in,
arrays out; exporting the frames is :mod:`modalmotion.io`).
"""

from __future__ import annotations

from modalmotion.animate.modal import (
    ModalAnimation,
    drive,
    impulse_response,
    mode_values_at,
)

__all__ = ["ModalAnimation", "drive", "impulse_response", "mode_values_at"]
