"""Plain values of results: the one NaN-to-null rule, and deep freezing of mappings.

JSON has no NaN or Infinity, so every JSON shape (the CLI's ``--json``, the service's rows
and responses, archive messages and metadata) turns a non-finite float into null here, and
only here: :func:`json_safe` is the one JSON-safe copy in the project.
Results hold plain data (provenance, a sweep's drive) frozen: a mapping becomes a read-only
``MappingProxyType`` and a list a tuple, all the way down; :func:`json_safe` thaws them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import MappingProxyType
from typing import Any

import numpy as np


def finite_or_none(v: object) -> object:
    """A non-finite float (NaN, +-Infinity) becomes None; anything else is returned as is."""
    if isinstance(v, float | np.floating) and not math.isfinite(float(v)):
        return None
    return v


def json_safe(value: Any) -> Any:
    """A JSON-ready copy: mappings -> dicts (string keys), sequences and arrays -> lists,
    numpy scalars -> Python numbers, non-finite floats -> None."""
    if isinstance(value, Mapping):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        value = value.tolist()  # Python scalars; a 0-d array becomes its one value
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    if isinstance(value, bool | np.bool_):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        f = float(value)
        return f if math.isfinite(f) else None
    return value


def freeze(value: Any) -> Any:
    """A deeply read-only copy: mappings -> ``MappingProxyType``, lists -> tuples."""
    if isinstance(value, Mapping):
        return MappingProxyType({k: freeze(v) for k, v in value.items()})
    if isinstance(value, list | tuple):
        return tuple(freeze(v) for v in value)
    return value
