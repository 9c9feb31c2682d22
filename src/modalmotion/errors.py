"""Errors that modalmotion raises on purpose.

Every error meant for a user derives from :class:`ModalMotionError`; the CLI
turns it into a one-line message and exit status 2.
"""

from __future__ import annotations

__all__ = ["InputError", "ModalMotionError", "NumericalError"]


class ModalMotionError(Exception):
    """Base class of every error that modalmotion raises on purpose."""


class InputError(ModalMotionError, ValueError):
    """An argument, file or option has a value the library cannot use."""


class NumericalError(ModalMotionError, ArithmeticError):
    """A numerical method could not produce a result it can vouch for."""
