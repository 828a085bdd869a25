"""LAS files (Log ASCII Standard, CWLS: 1.2, 2.0, and 3.0 as far as lasio reads it), via lasio.

A column is a curve's mnemonic (``RPM``, ``TQ``; matched exactly, else ignoring case) or
``#N`` (the N-th curve, 1-based; ``#1`` is the index). Each curve brings the unit of its
``~Curve`` line, taken when the map gives none, and the file's ``NULL`` (``~Well``), which
lasio already reads as NaN and which is recorded as one of the log's nulls. A log indexed
by time (the index curve in a time unit: ``TIME.s``, ``ETIM.min``) needs no time column in
the map: each value keeps its index time; a depth-indexed log does.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import lasio
import numpy as np

from simcore.errors import ParameterError
from simcore.units import UNITS, normalise_unit

from .columns import ColumnRef
from .source import Column, file_error


def read_las(
    path: Path, refs: Sequence[ColumnRef], *, header: bool | None = None
) -> dict[str, Column]:
    del header
    try:
        las = lasio.read(str(path))
    except Exception as exc:  # lasio raises many types on a foreign or broken file
        raise file_error(path, "a readable LAS file", exc) from exc
    curves = list(las.curves)
    if not curves:
        raise ParameterError("file", str(path), "a LAS file with curves (it has none)")
    nulls = _nulls(las)
    index = curves[0]
    t_s = _index_seconds(index, nulls)
    out: dict[str, Column] = {}
    for ref in refs:
        curve = _curve(ref, curves, path)
        data = np.asarray(curve.data)
        if data.dtype.kind not in "fiub":
            raise ParameterError(
                f"map.{ref.signal}",
                ref.column,
                f"a numeric curve of {path.name} (it holds text, e.g. {str(data[0])[:30]!r})",
            )
        unit = str(curve.unit).strip() or None
        out[ref.column] = Column(
            np.asarray(data, dtype=np.float64), t_s=t_s, unit=unit, nulls=nulls
        )
    return out


def _nulls(las: lasio.LASFile) -> tuple[float, ...]:
    try:
        value = float(las.well["NULL"].value)
    except (KeyError, TypeError, ValueError):
        return ()
    return (value,) if math.isfinite(value) else ()


def _index_seconds(index: lasio.CurveItem, nulls: tuple[float, ...]) -> np.ndarray | None:
    """The index curve in s if it is in a time unit, else None (a depth index); its NULLs
    are missing times (lasio leaves the index's as they are: a row stamped -999.25 s was
    sorted to the front of the log, a gap of 999 s before it)."""
    unit = UNITS.get(normalise_unit(str(index.unit)))
    data = np.asarray(index.data)
    if unit is None or unit.quantity != "time" or data.dtype.kind not in "fiub":
        return None
    t = np.array(data, dtype=np.float64)
    if nulls:
        t[np.isin(t, np.asarray(nulls, dtype=np.float64))] = np.nan
    return t * unit.to_si


def _curve(ref: ColumnRef, curves: list[lasio.CurveItem], path: Path) -> lasio.CurveItem:
    number = ref.number
    if number is not None:
        if not 1 <= number <= len(curves):
            raise ParameterError(
                f"map.{ref.signal}",
                ref.column,
                f"a curve number in [1, {len(curves)}] of {path.name}",
            )
        return curves[number - 1]
    mnemonics = [c.mnemonic for c in curves]
    if ref.column in mnemonics:
        return curves[mnemonics.index(ref.column)]
    folded = [m.casefold() for m in mnemonics]
    if folded.count(ref.column.casefold()) == 1:
        return curves[folded.index(ref.column.casefold())]
    described = [f"{c.mnemonic} [{c.unit}]" if c.unit else c.mnemonic for c in curves]
    shown = described if len(described) <= 40 else [*described[:40], "..."]
    raise ParameterError(
        f"map.{ref.signal}", ref.column, f"a curve mnemonic of {path.name}: one of {shown}"
    )
