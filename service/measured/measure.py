"""One measurement of a log, as the CLI and the API both take it: read, window, report."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

from simcore.errors import ParameterError, check_positive
from simcore.results.activities import ActivityRules
from simcore.results.figures import MeasuredFigures
from simcore.results.log_report import LogReport, log_report
from simcore.results.severity import DEFAULT_WINDOW_S

from .columns import ColumnMap
from .read import DEFAULT_NULLS, read_log


def measure_log(
    path: str | Path,
    columns: ColumnMap,
    *,
    header: bool | None = None,
    window: tuple[float | None, float | None] = (None, None),
    nulls: Sequence[float] = DEFAULT_NULLS,
    drop_empty: bool = False,
    rules: ActivityRules | None = None,
    stick_threshold_rad_s: float | None = None,
    severity_window_s: float = DEFAULT_WINDOW_S,
) -> tuple[LogReport, MeasuredFigures]:
    """The report of the log in ``path`` and its stick-slip figures (over the log, or its
    longest stretch without a gap or a missing value). ``stick_threshold_rad_s``: a fixed
    threshold; None derives it from the bit speed's noise floor.

    Raises:
        ParameterError: as :func:`read_log`; a bad window; no stretch of 2 samples with
            every stick-slip signal present.
    """
    check_positive("severity_window_s", severity_window_s, "s")
    log = read_log(path, columns, header=header, drop_empty=drop_empty, nulls=nulls)
    report = log_report(
        log.window(*window),
        rules=rules,
        stick_threshold_rad_s=stick_threshold_rad_s,
        severity_window_s=severity_window_s,
    )
    if report.figures is None:
        raise ParameterError(
            f"signals in {log.source}",
            "no stretch of 2 samples",
            "a log with at least 2 consecutive samples where every stick-slip signal has a value",
        )
    return report, report.figures


def measurement_dict(report: LogReport, figures: MeasuredFigures) -> dict[str, object]:
    """The figures' fields, then the report's (quality, activities ...): JSON-ready."""
    return finite({**figures.to_dict(), **report.to_dict()})  # type: ignore[return-value]


def finite(value: object) -> object:
    """JSON has no NaN: a non-finite float becomes None, in nested dicts and lists too."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [finite(v) for v in value]
    return value
