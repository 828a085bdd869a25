"""A run's summary as columns of its database row: one column per field of
:class:`simcore.Summary`, the settled window (a pair) as two.

Every writer of a run row (a simulated run's, :mod:`service.jobs.work.rows`; an estimate's,
:mod:`service.jobs.work.estimate`; a stream's) and the runs table's column list take them from
here, so a field added to the summary is a column of every kind of run at once (its
migration aside). It stands below the database and the streams so that all of them can.
"""

from __future__ import annotations

from typing import Any

from simcore.results.plain import finite_or_none, json_safe
from simcore.results.result import SUMMARY_FIELDS, Summary

WINDOW = "settled_window_s"  # the one field stored as two columns
WINDOW_COLUMNS = ("settled_window_start_s", "settled_window_end_s")

SUMMARY_COLUMNS: tuple[str, ...] = tuple(
    c for name in SUMMARY_FIELDS for c in (WINDOW_COLUMNS if name == WINDOW else (name,))
)


def summary_columns(summary: Summary) -> dict[str, Any]:
    """The summary's values under :data:`SUMMARY_COLUMNS`, in their order (non-finite
    numbers as None)."""
    fields = summary.to_dict()
    out: dict[str, Any] = {}
    for name in SUMMARY_FIELDS:
        if name == WINDOW:
            for column, edge in zip(WINDOW_COLUMNS, summary.settled_window_s, strict=True):
                out[column] = finite_or_none(float(edge))
        else:
            out[name] = json_safe(fields[name])
    return out
