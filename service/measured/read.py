"""Read a measured log from a file: the reader by file type, then one assembly into SI.

    log = read_log(path, parse_map(["bit_speed=Bit_Speed:rpm", "time=Time:s"]))
    series = read_measured(path, columns)  # the same, as one MeasuredSeries (no gap allowed)

The time base is the map's time column, else ``sample_hz`` (``t = i / f``), else (MCAP,
time-indexed LAS) the file's own times of the first mapped signal; a signal stamped with its
own times (another MCAP topic) is interpolated linearly onto that base, and must cover it.

Every null becomes a missing value (NaN) before anything else: the file's declared NULL
(LAS), the ``nulls`` given (by default the oilfield -999.25 and -999), empty cells and NaN.
Then :func:`simcore.results.log.tidy_log` places the rows in time (repeats, order, gaps) and
counts what it did in the log's ``quality``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from simcore.errors import ParameterError
from simcore.results.log import MeasuredLog, tidy_log
from simcore.results.measured import MeasuredSeries
from simcore.units import Unit, to_si, unit_named

from .columns import ColumnMap, ColumnRef
from .las import read_las
from .matlab import read_mat
from .mcap_source import read_mcap
from .source import Column
from .tables import read_csv, read_parquet

Reader = Callable[..., dict[str, Column]]

# file suffix -> reader(path, refs, *, header) -> {column: Column}
READERS: dict[str, Reader] = {
    ".csv": read_csv,
    ".txt": read_csv,
    ".tsv": read_csv,
    ".parquet": read_parquet,
    ".mat": read_mat,
    ".mcap": read_mcap,
    ".las": read_las,
}

# The oilfield's null values: -999.25 is LAS's customary NULL, and loggers write -999 too.
DEFAULT_NULLS = (-999.25, -999.0)


def read_log(
    path: str | Path,
    columns: ColumnMap,
    *,
    header: bool | None = None,
    drop_empty: bool = False,
    nulls: Sequence[float] = DEFAULT_NULLS,
) -> MeasuredLog:
    """The measured log in ``path`` (SI, missing values NaN, rows placed in time).

    Args:
        header: CSV only: True / False forces a header row or none; None detects it.
        drop_empty: leave out a signal that holds no value at all (an archive's channel of
            something not measured); else that is an error.
        nulls: values (in the file's units) that mean "no value", besides the file's own.

    Raises:
        ParameterError: naming the file (missing, unreadable, an unknown type), the column
            (absent, not numeric: its line and column, of another length) or the unit.
    """
    path = Path(path)
    reader = READERS.get(path.suffix.lower())
    if reader is None:
        raise ParameterError("file", str(path), f"a file of one of the types {sorted(READERS)}")
    if not path.is_file():
        raise ParameterError("file", str(path), "an existing, readable file")
    refs: list[ColumnRef] = [*columns.signals, *([columns.time] if columns.time else [])]
    data = reader(path, refs, header=header)
    declared = tuple(sorted({v for c in data.values() for v in c.nulls}))
    all_nulls = (*declared, *(float(v) for v in nulls if float(v) not in declared))
    t = _time_base(path, columns, data, all_nulls)
    arrays: dict[str, np.ndarray] = {}
    for ref in columns.signals:
        col = data[ref.column]
        values = _nulled(col.values, all_nulls)
        stamped = col.t_s is not None and columns.time is None and columns.sample_hz is None
        if stamped:
            values = _onto(t, col, values, ref, path)
        elif len(values) != len(t):
            raise ParameterError(
                f"map.{ref.signal}",
                ref.column,
                f"a column of {len(t)} values like the time base in {path.name}, not {len(values)}",
            )
        if np.all(np.isnan(values)):
            if drop_empty:
                continue
            where = (
                f"a numeric field of its messages in {path.name}: one of {list(col.missing_from)}"
                if col.missing_from
                else f"a signal with values in {path.name} (it holds none)"
            )
            raise ParameterError(f"map.{ref.signal}", ref.column, where)
        arrays[ref.signal] = to_si(values, _unit(ref, col, path))
    return tidy_log(t, arrays, source=path.name, nulls=all_nulls)


def read_measured(
    path: str | Path,
    columns: ColumnMap,
    *,
    header: bool | None = None,
    drop_empty: bool = False,
    nulls: Sequence[float] = DEFAULT_NULLS,
) -> MeasuredSeries:
    """The log in ``path`` as one :class:`MeasuredSeries` of its stick-slip signals.

    Raises:
        ParameterError: as :func:`read_log`, and when the log has a gap or a missing value
            (naming the first: a figure cannot be taken across it).
    """
    log = read_log(path, columns, header=header, drop_empty=drop_empty, nulls=nulls)
    return log.series()


def _nulled(values: np.ndarray, nulls: Sequence[float]) -> np.ndarray:
    out = np.array(values, dtype=np.float64)
    if nulls:
        out[np.isin(out, np.asarray(nulls, dtype=np.float64))] = np.nan
    return out


def _unit(ref: ColumnRef, col: Column, path: Path) -> Unit:
    if ref.unit is not None:
        return ref.unit
    if col.unit is None:
        if ref.signal == "time":
            return unit_named("s", "time", "map.time")
        raise ParameterError(
            f"map.{ref.signal}.unit",
            "",
            f"a unit after the column, e.g. {ref.signal}={ref.column}:<unit> "
            f"({path.name} declares none for {ref.column})",
        )
    try:
        return unit_named(col.unit, ref.quantity, f"map.{ref.signal}")
    except ParameterError as exc:
        raise ParameterError(
            exc.field,
            col.unit,
            f"{exc.bound} (the unit {path.name} declares for {ref.column}; or give one in the "
            f"map, {ref.signal}={ref.column}:<unit>)",
        ) from None


def _time_base(
    path: Path, columns: ColumnMap, data: dict[str, Column], nulls: Sequence[float]
) -> np.ndarray:
    if columns.time is not None:
        col = data[columns.time.column]
        return to_si(_nulled(col.values, nulls), _unit(columns.time, col, path))
    first = data[columns.signals[0].column]
    if columns.sample_hz is not None:
        return np.arange(len(first.values), dtype=np.float64) / columns.sample_hz
    if first.t_s is not None:
        return first.t_s
    raise ParameterError(
        "map.time",
        str(path.name),
        "a time column (time=COLUMN:unit) or a sample rate (sample_hz)"
        + (
            " (this LAS file is indexed by depth, not time)"
            if path.suffix.lower() == ".las"
            else ""
        ),
    )


def _onto(t: np.ndarray, col: Column, values: np.ndarray, ref: ColumnRef, path: Path) -> np.ndarray:
    ts = col.t_s
    assert ts is not None
    if len(ts) == len(t) and np.array_equal(ts, t, equal_nan=True):
        return values
    if ts[0] > t[0] or ts[-1] < t[-1]:
        raise ParameterError(
            f"map.{ref.signal}", ref.column,
            f"a signal covering the time base [{t[0]:g}, {t[-1]:g}] s of {path.name} (it spans [{ts[0]:g}, {ts[-1]:g}] s)",
        )  # fmt: skip
    return np.interp(t, ts, values)


def default_map(path: str | Path) -> Sequence[str] | None:
    """The map to use when none is given: our own run archives have one; other files not."""
    from .mcap_source import ARCHIVE_MAP

    return ARCHIVE_MAP if Path(path).suffix.lower() == ".mcap" else None
