"""CSV files (Python's csv module, checked row by row) and Parquet files (DuckDB).

A CSV is read here rather than by DuckDB's sniffer because a damaged field log must be
refused, not guessed at: on a file with one short row, the sniffer skips to the last
consistent block and returns a fraction of the rows without a word. Here every row must
have the header's (or the first row's) number of fields, and a cell of a mapped column is a
number or a null (empty, NaN, NULL, N/A, -); anything else is an error naming its row (the
file's line number) and column.

The delimiter is sniffed among ``, ; TAB |`` and runs of spaces; a header row is detected
(a row with a cell that is not a number), and a second such row right under it is taken
as the units row that rig exports write (``s, rpm, kft.lbf``): a map entry without a unit
takes its column's unit from it.
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path

import duckdb
import numpy as np

from simcore.errors import ParameterError

from .columns import ColumnRef
from .source import Column, file_error

# Cells that mean "no value" in the logs this reads (case-insensitive).
NULL_TOKENS = frozenset({"", "nan", "null", "none", "n/a", "na", "-", "--", "#n/a", "nodata"})
_DELIMITERS = ",;\t|"
_SNIFF_BYTES = 64 * 1024


def read_csv(
    path: Path, refs: Sequence[ColumnRef], *, header: bool | None = None
) -> dict[str, Column]:
    """The columns ``refs`` name, from a CSV file (``header`` None: detected)."""
    try:
        text = path.read_text(encoding="utf-8-sig", errors="strict")
    except UnicodeDecodeError as exc:
        raise file_error(path, "a text CSV file in UTF-8", exc) from exc
    except OSError as exc:
        raise file_error(path, "a readable CSV file", exc) from exc
    lines = [(n, line) for n, line in enumerate(text.splitlines(), start=1)]
    lines = [(n, line) for n, line in lines if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise ParameterError("file", str(path), "a CSV file with rows (it is empty)")
    delimiter = _delimiter(text[:_SNIFF_BYTES])
    if delimiter == " ":
        split: list[list[str]] = [line.split() for _, line in lines]
    else:  # one line, one row: a quoted field over two lines is no field log's
        split = list(csv.reader((line for _, line in lines), delimiter=delimiter))
    rows = [(n, cells) for (n, _), cells in zip(lines, split, strict=True)]
    first_n, first = rows[0]
    has_header = (not all(_numeric_or_null(c) for c in first)) if header is None else header
    names = [c.strip() for c in first] if has_header else [f"column{i}" for i in range(len(first))]
    body = rows[1:] if has_header else rows
    units: list[str] | None = None
    if has_header and body and _units_row(body[0][1]):
        units = [c.strip() for c in body[0][1]]  # a units row under the header
        body = body[1:]
    width = len(first)
    for n, cells in body:
        if len(cells) != width:
            raise ParameterError(
                f"file {path.name}, line {n}",
                f"{len(cells)} fields",
                f"a row of {width} fields like {'the header' if has_header else f'line {first_n}'}",
            )
    out: dict[str, Column] = {}
    for ref in refs:
        k = _index_of(ref, names, path)
        unit = units[k] if units and units[k] else None
        out[ref.column] = Column(_floats(path, ref, names[k], k, body), unit=unit)
    return out


def _delimiter(sample: str) -> str:
    try:
        return csv.Sniffer().sniff(sample, delimiters=_DELIMITERS).delimiter
    except csv.Error:
        first = sample.splitlines()[0] if sample.splitlines() else ""
        return "," if "," in first or len(first.split()) < 2 else " "


def _units_row(cells: list[str]) -> bool:
    """No number in it and some text that is not a null (a row of empty cells is data)."""
    if any(_number(c) for c in cells):
        return False
    return any(c.strip().lower() not in NULL_TOKENS for c in cells)


def _number(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True


def _numeric_or_null(cell: str) -> bool:
    return cell.strip().lower() in NULL_TOKENS or _number(cell)


def _floats(
    path: Path, ref: ColumnRef, name: str, k: int, body: list[tuple[int, list[str]]]
) -> np.ndarray:
    cells = [cells[k].strip() for _, cells in body]
    try:  # the fast path: every cell a number (numpy parses "nan" too)
        return np.array(cells, dtype=np.float64)
    except ValueError:
        pass
    out = np.empty(len(cells), dtype=np.float64)
    for i, cell in enumerate(cells):
        if cell.lower() in NULL_TOKENS:
            out[i] = np.nan
            continue
        try:
            out[i] = float(cell)
        except ValueError:
            raise ParameterError(
                f"map.{ref.signal}",
                ref.column,
                f"a numeric column of {path.name}: line {body[i][0]}, column "
                f"{k + 1} ({name}) holds {cell[:40]!r}",
            ) from None
    return out


def _index_of(ref: ColumnRef, names: list[str], path: Path) -> int:
    number = ref.number
    if number is not None:
        if not 1 <= number <= len(names):
            raise ParameterError(
                f"map.{ref.signal}",
                ref.column,
                f"a column number in [1, {len(names)}] of {path.name}",
            )
        return number - 1
    if ref.column in names:
        return names.index(ref.column)
    shown = names if len(names) <= 30 else [*names[:30], "..."]
    raise ParameterError(
        f"map.{ref.signal}",
        ref.column,
        f"a column of {path.name}: one of {shown} (or #1..#{len(names)})",
    )


def read_parquet(
    path: Path, refs: Sequence[ColumnRef], *, header: bool | None = None
) -> dict[str, Column]:
    """The columns ``refs`` name, from a Parquet file (``header`` is meaningless and ignored);
    a null is a missing value (NaN)."""
    del header
    con = duckdb.connect()
    try:
        rel = con.read_parquet(str(path))
        names = list(rel.columns)
        types = {n: str(t) for n, t in zip(names, rel.types, strict=True)}
        picked = {ref.column: names[_index_of(ref, names, path)] for ref in refs}
        for ref in refs:
            kind = types[picked[ref.column]]
            if not kind.startswith(_NUMERIC):
                raise ParameterError(
                    f"map.{ref.signal}",
                    ref.column,
                    f"a numeric column of {path.name} (it is {kind})",
                )
        wanted = sorted(set(picked.values()), key=names.index)
        quoted = ", ".join('"' + n.replace('"', '""') + '"' for n in wanted)
        data = rel.project(quoted).fetchnumpy()
    except duckdb.Error as exc:
        raise file_error(path, "a readable Parquet file", exc) from exc
    finally:
        con.close()
    out = {}
    for ref in refs:
        values = data[picked[ref.column]]
        arr = np.ma.filled(np.ma.asarray(values).astype(np.float64), np.nan)
        out[ref.column] = Column(np.asarray(arr, dtype=np.float64))
    return out


# DuckDB's numeric column types (DECIMAL(p, s) is matched by its prefix).
_NUMERIC = ("DOUBLE", "FLOAT", "REAL", "DECIMAL", "BIGINT", "INTEGER", "SMALLINT", "TINYINT",
            "HUGEINT", "UBIGINT", "UINTEGER", "USMALLINT", "UTINYINT")  # fmt: skip
