"""Reading coupling files for the dynamical matrix (JSON).

Format::

    {"primitive_vectors": [[ax, ay, az], ...],   # d rows, mm
     "mass": m,
     "couplings": [{"offset": [i, j, k], "block": [[...], [...], [...]]}, ...]}

Offsets are integers in units of the primitive vectors; an offset given
without its opposite gets ``D(-R) = D(R)^T``; the on-site block follows from
the acoustic sum rule (if given, it must agree). Other keys (such as
``"description"``) are ignored.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from modalmotion.core.dynmat import Couplings
from modalmotion.errors import InputError

__all__ = ["load_couplings"]


def load_couplings(path: str | os.PathLike[str]) -> Couplings:
    """Load and validate a coupling file; errors name the file and the entry."""
    p = Path(path)
    if not p.is_file():
        raise InputError(f"coupling file {str(p)!r} does not exist")
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputError(
            f"coupling file {str(p)!r} is not valid JSON ({exc})"
        ) from None
    if not isinstance(data, dict):
        raise InputError(f"coupling file {str(p)!r} must hold a JSON object")
    missing = [k for k in ("primitive_vectors", "couplings") if k not in data]
    if missing:
        raise InputError(
            f"coupling file {str(p)!r} lacks {', '.join(missing)}; see the format in "
            "examples/simple_cubic.json"
        )
    entries = data["couplings"]
    if not isinstance(entries, list) or not entries:
        raise InputError(
            f"coupling file {str(p)!r}: 'couplings' must be a non-empty list"
        )
    pairs = []
    for i, entry in enumerate(entries):
        if not isinstance(entry, dict) or "offset" not in entry or "block" not in entry:
            raise InputError(
                f"coupling file {str(p)!r}: couplings[{i}] needs 'offset' and 'block'"
            )
        if not isinstance(entry["offset"], list):
            raise InputError(
                f"coupling file {str(p)!r}: couplings[{i}].offset must be a list of "
                "integers"
            )
        pairs.append((entry["offset"], entry["block"]))
    try:
        return Couplings.from_blocks(
            data["primitive_vectors"], pairs, mass=data.get("mass", 1.0)
        )
    except InputError as exc:
        raise InputError(f"coupling file {str(p)!r}: {exc}") from None
