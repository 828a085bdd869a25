"""The one pattern every name that is stored or drawn follows (a formation, a string, a
section's label, a calibrated model): letters, digits, ``_ . -``, at most 64, starting
with a letter or digit (so ``.``, ``..`` and ``-`` are no names, and none reads as a
path, an option or matplotlib math-text)."""

from __future__ import annotations

import re
from typing import Any

NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$"
NAME_HELP = "letters, digits, _ . - (<= 64), starting with a letter or digit"
_NAME = re.compile(NAME_PATTERN)
# the keys of a plain model (simcore.spec.model_plain) whose values are names
NAME_KEYS = ("name", "label")


def is_name(value: object) -> bool:
    return isinstance(value, str) and _NAME.fullmatch(value) is not None


def bad_name(data: Any, where: str) -> tuple[str, object] | None:
    """The first ``(field, value)`` of a plain object (a model, a string, a formation)
    whose ``name`` or ``label`` does not follow the pattern; None when all do."""
    if isinstance(data, dict):
        for key, value in data.items():
            field = f"{where}.{key}"
            if key in NAME_KEYS and isinstance(value, str) and not is_name(value):
                return field, value
            found = bad_name(value, field)
            if found is not None:
                return found
    elif isinstance(data, list):
        for i, value in enumerate(data):
            found = bad_name(value, f"{where}[{i}]")
            if found is not None:
                return found
    return None
