"""Shared terminal output of the subcommands (rich)."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.progress import Progress, ProgressColumn
from rich.table import Table

__all__ = ["print_summary", "progress_bar"]


def progress_bar(console: Console, *columns: str | ProgressColumn) -> Progress:
    """A transient progress bar on ``console``, drawn only on a terminal.

    Piped or redirected output gets none (rich would draw nothing there but
    leave an empty line where the bar was).
    """
    return Progress(
        *columns, console=console, transient=True, disable=not console.is_terminal
    )


def print_summary(
    console: Console,
    title: str,
    rows: Iterable[tuple[str, Any]],
    written: Iterable[str | Path] = (),
) -> None:
    """Print a two-column quantity/value table, then one ``wrote PATH`` line per file.

    Floats are shown with 4 significant digits; other values as ``str``.
    """
    table = Table(title=title)
    table.add_column("quantity")
    table.add_column("value", justify="right")
    for name, value in rows:
        table.add_row(name, f"{value:.4g}" if isinstance(value, float) else str(value))
    console.print(table)
    for path in written:
        console.print(f"wrote {path}")
