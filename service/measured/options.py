"""A measurement's options in their text forms, read the same by the CLI, the API and the
jobs: the window ``A:B`` (seconds, either end open) and the motor line ``A:B`` (slope,
no-load speed) that gives a record without a surface torque one.
"""

from __future__ import annotations

from dataclasses import replace

from simcore.errors import ParameterError
from simcore.results.measured import MeasuredSeries


def parse_window(text: str | None) -> tuple[float | None, float | None]:
    if text is None:
        return None, None
    start, colon, end = text.partition(":")
    if not colon:
        raise ParameterError("window", text, "a range A:B in seconds (A or B may be empty)")
    try:
        lo = float(start) if start.strip() else None
        hi = float(end) if end.strip() else None
    except ValueError:
        raise ParameterError("window", text, "a range A:B of numbers in seconds") from None
    return lo, hi


def with_motor_line(series: MeasuredSeries, text: str | None) -> MeasuredSeries:
    if text is None:
        return series
    a, colon, b = text.partition(":")
    try:
        if not colon:
            raise ValueError
        slope, no_load = float(a), float(b)
    except ValueError:
        raise ParameterError("motor_line", text, "A:B, numbers (N m s/rad : rad/s)") from None
    if series.top_speed_rad_s is None:
        raise ParameterError("motor_line", text, "given with a mapped top_speed")
    if series.surface_torque_nm is not None:
        raise ParameterError("motor_line", text, "given only without a mapped surface_torque")
    return replace(series, surface_torque_nm=slope * (no_load - series.top_speed_rad_s))
