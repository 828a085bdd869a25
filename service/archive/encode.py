"""Fast JSON encoding of sampled rows: one printf-style template per channel.

``json.dumps`` per message would cost more than the rest of the archive together, so each
channel's message is a fixed template, filled row by row by ``%`` formatting (done in C).
Sampled floats are rounded to a number of decimal places (:func:`rounded_column`; ``None``:
the shortest repr that round-trips), the quaternions of ``/tf`` to significant digits.
JSON has no NaN or Infinity: a column holding any is formatted value by value, and
:func:`fill` leaves those values out of their messages (a viewer's schema parser takes no
``["number", "null"]``, so a missing value is an absent field).
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Sequence
from typing import Any

import numpy as np

from simcore.results.plain import json_safe

from .fixed import fill_fixed


def float_spec(digits: int | None) -> str:
    return "%r" if digits is None else f"%.{int(digits)}g"


def format_float(x: float, digits: int | None) -> str:
    """One float as JSON (``null`` if not finite)."""
    return float_spec(digits) % float(x) if math.isfinite(x) else "null"


def float_column(values: np.ndarray, digits: int | None) -> tuple[str, list[Any]]:
    """``(placeholder, values)`` for a float column of a template."""
    arr = np.asarray(values, dtype=np.float64)
    spec = float_spec(digits)
    if np.isfinite(arr).all():
        return spec, arr.tolist()  # python floats: '%r' of a numpy scalar is not JSON
    return "%s", [format_float(x, digits) for x in arr.tolist()]


FIXED = "%%.%df"  # a fixed number of decimals: formats twice as fast as %.15g, compresses better


def rounded_column(values: np.ndarray, places: int | None) -> tuple[str, Any]:
    """``(placeholder, values)`` for a float column rounded to ``places`` decimals.

    Every value is written with exactly ``places`` decimals (3123.4, 0.001, 0.000: measured
    smaller once compressed than the same values without trailing zeros); ``None`` keeps
    every bit (``%r``)."""
    arr = np.asarray(values, dtype=np.float64)
    if places is None:
        return float_column(arr, None)
    # + 0.0 turns the -0.0 of a small negative value into 0.0 (no "-0" in the file)
    rounded = np.round(arr, int(places)) + 0.0
    if np.isfinite(rounded).all():
        return FIXED % int(places), rounded  # an array: fill formats it whole (fixed.py)
    spec = FIXED % int(places)
    return "%s", [spec % x if math.isfinite(x) else "null" for x in rounded.tolist()]


def rounded_array(values: np.ndarray, places: int | None) -> tuple[str, list[Any]]:
    """``(placeholder, columns)`` for a JSON array per row of ``values`` (samples x k).

    JSON has no NaN and the viewers' schemas no null, and an array cannot leave out one
    value without shifting the others: a row holding a non-finite value is written as
    ``null`` for the whole array, which :func:`fill` then leaves out of its message. So it
    is for quantities whose rows are each all finite or all missing (a simulation's);
    :func:`rounded_by_name` is for the others (a measurement with an element unmeasured)."""
    arr = np.atleast_2d(np.asarray(values, dtype=np.float64).T).T
    cols = [rounded_column(arr[:, j], places) for j in range(arr.shape[1])]
    if all(p != "%s" for p, _ in cols):
        return "[" + ",".join(p for p, _ in cols) + "]", [c for _, c in cols]
    finite = [bool(ok) for ok in np.asarray(np.isfinite(arr).all(axis=1))]
    texts = [[p % v if p != "%s" else v for v in c] for p, c in cols]
    rows = [
        "[" + ",".join(r) + "]" if ok else "null"
        for ok, r in zip(finite, zip(*texts, strict=True), strict=True)
    ]
    return "%s", [rows]


def rounded_by_name(
    values: np.ndarray, places: int | None, names: Sequence[str]
) -> tuple[str, list[Any]]:
    """``(placeholder, columns)`` for an object per row of ``values`` (samples x k), keyed by
    ``names``: a value that is not finite is left out of its row's object alone (so an
    unmeasured element does not take a measured one with it, as a whole array would), and a
    row with no finite value is ``null``, which :func:`fill` leaves out of its message."""
    arr = np.atleast_2d(np.asarray(values, dtype=np.float64).T).T
    if arr.shape[1] != len(names):
        raise ValueError(f"{arr.shape[1]} values a row for {len(names)} names")
    spec = "%r" if places is None else FIXED % int(places)
    if places is not None:
        arr = np.round(arr, int(places)) + 0.0
    keys = [dumps(str(n)) + ":" for n in names]
    rows = []
    for row in arr.tolist():
        fields = [k + spec % v for k, v in zip(keys, row, strict=True) if math.isfinite(v)]
        rows.append("{" + ",".join(fields) + "}" if fields else "null")
    return "%s", [rows]


def literal(value: Any) -> str:
    """A constant JSON value, safe to embed in a template."""
    return dumps(value).replace("%", "%%")


def obj(pairs: Sequence[tuple[str, str]]) -> str:
    """A JSON object template from ``(key, placeholder-or-literal)`` pairs."""
    return "{" + ",".join(f'"{k}":{v}' for k, v in pairs) + "}"


# A field whose value is null, with the comma that joins it to its neighbour (the one
# after it, else the one before it). Templates hold numbers and fixed strings only, so a
# quote always starts or ends a key or a string value.
_NULL_FIELD = re.compile(rb'"[^"]*":null,?|,"[^"]*":null')


def fill(template: str, columns: Sequence[Any], n: int) -> list[bytes]:
    """``n`` messages: ``template`` filled with row ``k`` of every column (a list, or an
    array of rounded floats); a field that came out ``null`` (a non-finite float) is left
    out of its message. Columns all finite are formatted whole with numpy
    (:func:`service.archive.fixed.fill_fixed`: 5x faster, padded with spaces)."""
    if not columns:
        return [(template % ()).encode()] * n
    fast = fill_fixed(template, columns, n)
    if fast is not None:
        return fast
    lists = [c.tolist() if isinstance(c, np.ndarray) else c for c in columns]  # str, float
    out = [(template % row).encode() for row in zip(*lists, strict=True)]
    # a column with non-finite values is formatted as text, "null" where one was
    if any(c and isinstance(c[0], str) and "null" in c for c in lists):
        out = [drop_nulls(m) for m in out]
    return out


def drop_nulls(message: bytes) -> bytes:
    """``message`` without its null-valued fields (flat template messages only)."""
    return _NULL_FIELD.sub(b"", message) if b":null" in message else message


def dumps(value: Any) -> str:
    """Compact JSON that never contains NaN or Infinity."""
    return json.dumps(json_safe(value), separators=(",", ":"), allow_nan=False)
