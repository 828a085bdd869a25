"""The input-error channel of simcore.

Bad input raises :class:`ParameterError` at construction time, naming the field,
the value and the bound (numerical trouble is reported as a status on the result
instead; see :mod:`simcore.results.result`).
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence


class ParameterError(ValueError):
    """A parameter is outside its domain.

    Attributes:
        field: dotted name of the offending field, e.g. ``"string.inertia_kg_m2[2]"``.
        value: the value given.
        bound: a human-readable statement of the bound, e.g. ``"> 0"``.
    """

    def __init__(self, field: str, value: object, bound: str, unit: str = "") -> None:
        self.field = field
        self.value = value
        self.bound = bound
        self.unit = unit
        u = f" {unit}" if unit else ""
        shown = _plain(value)
        # A wrong kind of value is "invalid"; a number past its bound is "out of range".
        what = (
            "invalid" if bound.startswith(("a ", "an ", "one of", "the fields")) else "out of range"
        )
        super().__init__(f"{field} = {shown!r}{u} is {what}: must be {bound}{u}")


def _plain(value: object) -> object:
    """``value`` with numpy scalars as Python numbers: a message says ``0.0``, not
    ``np.float64(0.0)`` (numpy 2's repr)."""
    if type(value).__module__ == "numpy" and getattr(value, "shape", None) == ():
        return value.item()  # type: ignore[attr-defined]
    if isinstance(value, list | tuple):
        return type(value)(_plain(v) for v in value)
    return value


def check_finite(field: str, value: float, unit: str = "") -> float:
    # bool is an int to Python, but true/false is no torque or length.
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(field, value, "a number", unit)
    v = float(value)
    if not math.isfinite(v):
        raise ParameterError(field, value, "a finite number", unit)
    return v


def check_positive(field: str, value: float, unit: str = "") -> float:
    v = check_finite(field, value, unit)
    if v <= 0.0:
        raise ParameterError(field, value, "> 0", unit)
    return v


def check_nonnegative(field: str, value: float, unit: str = "") -> float:
    v = check_finite(field, value, unit)
    if v < 0.0:
        raise ParameterError(field, value, ">= 0", unit)
    return v


def check_range(
    field: str,
    value: float,
    lo: float,
    hi: float,
    unit: str = "",
    *,
    lo_open: bool = False,
) -> float:
    v = check_finite(field, value, unit)
    if (v <= lo if lo_open else v < lo) or v > hi:
        left = "(" if lo_open else "["
        raise ParameterError(field, value, f"in {left}{lo:g}, {hi:g}]", unit)
    return v


def check_each(
    field: str, values: Sequence[float], check: object, unit: str = ""
) -> tuple[float, ...]:
    """Apply a scalar check to every entry, naming the index in the error."""
    out = []
    for i, v in enumerate(values):
        out.append(check(f"{field}[{i}]", v, unit))  # type: ignore[operator]
    return tuple(out)
