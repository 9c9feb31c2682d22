"""Modal dynamics: decoupled damped oscillators driven by nodal forces.

Builds on :mod:`modalmotion.core` only. The lowest ``p`` modes of a
:class:`~modalmotion.core.modes.ModeSet` turn ``M U'' + C U' + K U = F`` into
``q_i'' + c_i q_i' + omega_i^2 q_i = f_i(t)`` (report eq. 3), integrated here
exactly (:func:`exact_step`) or by Newmark's average-acceleration rule.
"""

from __future__ import annotations

from modalmotion.dynamics.damping import damping_coefficients
from modalmotion.dynamics.integrate import (
    ModalTrajectory,
    SimulationInterrupted,
    simulate,
)
from modalmotion.dynamics.oscillator import StepMap, exact_step_map, newmark_step_map
from modalmotion.dynamics.static import StaticResponse, static_response

__all__ = [
    "ModalTrajectory",
    "SimulationInterrupted",
    "StaticResponse",
    "StepMap",
    "damping_coefficients",
    "exact_step_map",
    "newmark_step_map",
    "simulate",
    "static_response",
]
