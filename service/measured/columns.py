"""The user's column map: which column of a file holds which signal, in which unit.

    bit_speed=Bit_Speed:rpm  top_speed=#2:rpm  surface_torque=TQ:kft lbf  wob=WOB:klbf
    time=Time:ms             (or a sample rate instead of a time column)

A column is named as the file names it (a CSV header, a Parquet column, a MATLAB variable,
an MCAP ``/topic.field``) or by its 1-based number ``#N`` (a headerless CSV; ``VAR#N`` is
column N of a MATLAB matrix). Every signal needs its unit (a unit of the registry in
:mod:`simcore.units`: a forgotten "rpm" would silently be a factor 9.5): given in the map,
or, for a file that declares its units (LAS), left out (``bit_speed=RPMB``) to take the
file's; time defaults to s (or the file's).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from simcore.errors import ParameterError, check_positive
from simcore.results.measured import MAP_SIGNALS
from simcore.units import Unit, unit_named

TIME = "time"


@dataclass(frozen=True)
class ColumnRef:
    """One entry of the map: ``signal=column:unit``."""

    signal: str
    column: str
    unit: Unit | None  # None: the file's own (LAS headers); an error for a file without

    @property
    def quantity(self) -> str:
        return "time" if self.signal == TIME else MAP_SIGNALS[self.signal][1]

    @property
    def number(self) -> int | None:
        """The 1-based column number of a ``#N`` reference, else None."""
        if self.column.startswith("#") and self.column[1:].isdigit():
            return int(self.column[1:])
        return None


@dataclass(frozen=True)
class ColumnMap:
    """Signals to read (at least one) and the time base: a column or a sample rate."""

    signals: tuple[ColumnRef, ...]
    time: ColumnRef | None = None
    sample_hz: float | None = None

    def __post_init__(self) -> None:
        if not self.signals:
            raise ParameterError("map", "", f"a map of at least one signal of {list(MAP_SIGNALS)}")
        if self.time is not None and self.sample_hz is not None:
            raise ParameterError(
                "sample_hz", self.sample_hz, "a rate given only without a time column", "Hz"
            )
        if self.sample_hz is not None:
            check_positive("sample_hz", self.sample_hz, "Hz")


def parse_entry(text: str) -> ColumnRef:
    """``signal=column[:unit]``.

    Raises:
        ParameterError: no ``=``, an unknown signal, an empty column, or a unit that is
            unknown or of another quantity (naming the signal). A signal without a unit
            takes the file's, at reading (an error there for a file that declares none).
    """
    name, sep, rest = text.partition("=")
    name = name.strip()
    if not sep or not rest.strip():
        raise ParameterError(
            "map", text, "a signal=column:unit entry, e.g. bit_speed=Bit_Speed:rpm"
        )
    if name != TIME and name not in MAP_SIGNALS:
        raise ParameterError("map", name, f"one of {[*MAP_SIGNALS, TIME]}")
    column, colon, unit_text = rest.rpartition(":")
    if not colon:
        column, unit_text = rest, ""
    column = column.strip()
    if not column:
        raise ParameterError(f"map.{name}", text, "a column name or #number before the ':'")
    quantity = "time" if name == TIME else MAP_SIGNALS[name][1]
    if not unit_text.strip():
        return ColumnRef(name, column, None)
    return ColumnRef(name, column, unit_named(unit_text, quantity, f"map.{name}"))


def parse_map(entries: Iterable[str], *, sample_hz: float | None = None) -> ColumnMap:
    """The map from ``signal=column:unit`` entries (each may hold several, comma-separated).

    Raises:
        ParameterError: a bad entry (see :func:`parse_entry`), a signal mapped twice, no
            signal, or both a time column and a sample rate.
    """
    refs: dict[str, ColumnRef] = {}
    for entry in entries:
        for part in entry.split(","):
            if not part.strip():
                continue
            ref = parse_entry(part)
            if ref.signal in refs:
                raise ParameterError(f"map.{ref.signal}", part.strip(), "mapped once")
            refs[ref.signal] = ref
    time = refs.pop(TIME, None)
    return ColumnMap(signals=tuple(refs.values()), time=time, sample_hz=sample_hz)
