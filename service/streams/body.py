"""A batch of samples as it comes: NDJSON or CSV, in the stream's declared units.

Both carry per sample a time and the two surface signals, named as the stream declared
them: ``{"t": 12.31, "top_speed": 61.2, "surface_torque": 4.1}`` per NDJSON line, or a CSV
with the header ``t,top_speed,surface_torque`` (any order). The batch is then tidied as a
measured file is (:func:`simcore.results.log.tidy_log`: sorted, a repeated time kept once
with its first value), and what that did is counted.
"""

from __future__ import annotations

import csv
import io
import json
import json.decoder
import json.scanner
import math
from dataclasses import dataclass

import numpy as np

from simcore.errors import ParameterError
from simcore.results.log import tidy_log
from simcore.units import Unit, to_si

COLUMNS = ("t", "top_speed", "surface_torque")


@dataclass(frozen=True)
class Batch:
    """A tidied batch in SI; the counts of what tidying found."""

    t_s: np.ndarray
    top_speed_rad_s: np.ndarray
    surface_torque_nm: np.ndarray
    rows: int
    repeated: int
    out_of_order: int
    incomplete: int  # rows without a time or a signal: not used


# json.loads(line) without its Python wrapper (decode, raw_decode): the C scanner and the
# same whitespace rule, what a line costs being most of a batch's parsing
_SCAN = json.scanner.make_scanner(json.JSONDecoder())  # type: ignore[arg-type]  # typeshed
_SPACE = json.decoder.WHITESPACE.match  # type: ignore[attr-defined]  # typeshed omits it


def _loads(line: str) -> object:
    """``json.loads(line)``: one JSON value, JSON's whitespace around it.

    Raises:
        ValueError: anything else (json.JSONDecodeError is one).
    """
    try:
        obj, end = _SCAN(line, _SPACE(line, 0).end())
    except StopIteration:
        raise ValueError("not a JSON value") from None
    if _SPACE(line, end).end() != len(line):
        raise ValueError("more than one JSON value")
    return obj


def _rows_ndjson(text: str) -> list[list[float]]:
    out = []
    for i, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        try:
            obj = _loads(line)
        except ValueError:
            raise ParameterError(f"samples[line {i}]", line[:40], "a JSON object") from None
        if not isinstance(obj, dict):
            raise ParameterError(f"samples[line {i}]", line[:40], "a JSON object")
        out.append([_number(obj.get(c), i, c) for c in COLUMNS])
    return out


def _rows_csv(text: str) -> list[list[float]]:
    reader = csv.reader(io.StringIO(text))
    header = [h.strip() for h in next(reader, [])]
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise ParameterError("samples.header", ",".join(header), f"the columns {list(COLUMNS)}")
    idx = [header.index(c) for c in COLUMNS]
    out = []
    for i, row in enumerate(reader, start=2):
        if not row:
            continue
        cells = [row[j].strip() if j < len(row) else "" for j in idx]
        out.append([_number(c or None, i, name) for c, name in zip(cells, COLUMNS, strict=True)])
    return out


def _number(value: object, line: int, column: str) -> float:
    if type(value) is float and not math.isinf(value):  # nearly every value: JSON's own
        return value
    if value is None:
        return float("nan")
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ParameterError(
            f"samples[line {line}].{column}", str(value)[:40], "a number"
        ) from None
    if isinstance(value, bool) or math.isinf(x):
        raise ParameterError(f"samples[line {line}].{column}", str(value)[:40], "a finite number")
    return x


PARSERS = {"application/x-ndjson": _rows_ndjson, "application/json": _rows_ndjson,
           "text/csv": _rows_csv}  # fmt: skip


def parse_batch(text: str, content_type: str, units: dict[str, Unit], max_rows: int) -> Batch:
    """The batch of ``text`` (NDJSON or CSV by ``content_type``) in SI, tidied.

    Raises:
        ParameterError: a line that is not a sample, an unknown content type.
        BatchTooLarge: more than ``max_rows`` samples.
    """
    kind = content_type.split(";")[0].strip().lower()
    parser = PARSERS.get(kind)
    if parser is None:
        raise ParameterError("Content-Type", kind or "absent", f"one of {sorted(PARSERS)}")
    rows = parser(text)
    if len(rows) > max_rows:
        raise BatchTooLarge(len(rows), max_rows)
    a = np.array(rows, dtype=np.float64).reshape(-1, 3)
    complete = np.all(np.isfinite(a), axis=1)
    a_ok = a[complete]
    empty = np.empty(0)
    if len(a_ok) == 0:
        return Batch(empty, empty, empty, len(a), 0, 0, int(len(a)))
    t = to_si(a_ok[:, 0], units["time"])
    w = to_si(a_ok[:, 1], units["top_speed"])
    tq = to_si(a_ok[:, 2], units["surface_torque"])
    if np.all(np.diff(t) > 0):  # in order, no time twice (a rig's batch): tidying keeps it all
        return Batch(t, w, tq, len(a), 0, 0, int(len(a) - len(t)))
    if np.all(t == t[0]):  # one time (tidy_log needs two): its first row
        return Batch(t[:1], w[:1], tq[:1], len(a), len(t) - 1, 0, int(len(a) - len(t)))
    log = tidy_log(t, {"top_speed": w, "surface_torque": tq})
    q = log.quality
    return Batch(
        t_s=log.t_s,
        top_speed_rad_s=np.asarray(log.values["top_speed"]),
        surface_torque_nm=np.asarray(log.values["surface_torque"]),
        rows=len(a),
        repeated=q.repeated_timestamps,
        out_of_order=q.out_of_order,
        incomplete=int(len(a) - len(a_ok)),
    )


class BatchTooLarge(Exception):
    def __init__(self, rows: int, limit: int) -> None:
        super().__init__(
            f"a batch of {rows} samples is more than the limit of {limit} samples per batch"
            " (STICKSLIP_MAX_STREAM_BATCH_SAMPLES)"
        )
