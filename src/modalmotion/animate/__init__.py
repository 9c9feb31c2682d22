"""Animation in modal space: interpolated or driven modal amplitudes, level of detail.

Builds on :mod:`modalmotion.core` and :mod:`modalmotion.dynamics` (arrays in,
arrays out; exporting the frames is :mod:`modalmotion.io`).
"""

from __future__ import annotations

from modalmotion.animate.embedded import (
    cycle_amplitudes,
    frames_of,
    frequency_scale,
    push_amplitudes,
)
from modalmotion.animate.modal import (
    ModalAnimation,
    drive,
    impulse_response,
    modal_cycle,
    mode_values_at,
    ring_down,
)

__all__ = [
    "ModalAnimation",
    "cycle_amplitudes",
    "drive",
    "frames_of",
    "frequency_scale",
    "impulse_response",
    "modal_cycle",
    "mode_values_at",
    "push_amplitudes",
    "ring_down",
]
