"""A value that changes in time as experiments and wells change it: steps and ramps.

A :class:`Schedule` is a list of points ``(t_i, v_i)`` with non-decreasing times. Before
the first point the scheduled field keeps its own value (the drive's set point, the case's
WOB); between two points at different times the value moves linearly (a ramp); two points
at the same time are a step (the value jumps there, and is the second one from that time
on); after the last point the last value holds. So ``[(10, 12)]`` is a step to 12 at 10 s,
``[(10, 6), (20, 12)]`` a ramp from 6 to 12 between 10 s and 20 s, and
``[(10, 12), (30, 12), (30, 6)]`` a step up at 10 s and back down at 30 s.

The value is right-continuous: at a step's time it is the value after the step. The
integrators never step over a point: every distinct time is the end of one integration
interval and the start of the next (docs/model.md section 3), so a step is hit exactly and
a ramp's kinks are never inside a step of the method, whose error control assumes a smooth
right-hand side. Inside an interval the value is linear in time, :meth:`piece`.

Values are checked against the bound of the field the schedule drives (:func:`for_field`);
times against ``[0, MAX_DURATION_S]``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, check_finite
from .bounds import BOUNDS, MAX_DURATION_S

DESCRIBED_POINTS = 12  # a longer schedule is described by its span, not point by point


@dataclass(frozen=True)
class Schedule:
    """Points ``(time_s, value)`` of a piecewise-linear schedule (see the module docstring).

    ``field`` is the scheduled field's name in :data:`simcore.spec.bounds.BOUNDS`
    (``"drive.speed_rad_s"``, ``"wob_n"``): its bound checks every value. Errors name the
    schedule where it sits in a case (``drive.schedule.values[2]``, ``wob_schedule.times_s[0]``,
    :func:`schedule_name`). Values are in that field's SI unit.
    """

    times_s: tuple[float, ...]
    values: tuple[float, ...]
    field: str

    def __post_init__(self) -> None:
        name = schedule_name(self.field)
        if self.field not in BOUNDS:
            raise ParameterError(f"{name}.field", self.field, f"one of {sorted(BOUNDS)}")
        times = tuple(float(check_finite(f"{name}.times_s[{i}]", t, "s"))
                      for i, t in enumerate(self.times_s))  # fmt: skip
        if not times:
            raise ParameterError(f"{name}.times_s", [], "a list of at least one time", "s")
        if len(self.values) != len(times):
            raise ParameterError(
                f"{name}.values", len(self.values), f"of the same length as times_s ({len(times)})"
            )
        bound = BOUNDS[self.field]
        values = tuple(bound.check(f"{name}.values[{i}]", v) for i, v in enumerate(self.values))
        for i, t in enumerate(times):
            if not 0.0 <= t <= MAX_DURATION_S:
                raise ParameterError(f"{name}.times_s[{i}]", t, f"in [0, {MAX_DURATION_S:g}]", "s")
            if i and t < times[i - 1]:
                raise ParameterError(
                    f"{name}.times_s[{i}]", t, f">= the time before it ({times[i - 1]:g})", "s"
                )
            if i >= 2 and t == times[i - 2]:
                raise ParameterError(
                    f"{name}.times_s[{i}]", t, "at most two points at one time (a step)", "s"
                )
        object.__setattr__(self, "times_s", times)
        object.__setattr__(self, "values", values)

    @classmethod
    def steps(cls, field: str, *changes: tuple[float, float], start: float) -> Schedule:
        """Steps only: ``start`` until the first change, then each ``(time_s, value)``."""
        times: list[float] = []
        values: list[float] = []
        last = start
        for t, v in changes:
            times += [t, t]
            values += [last, v]
            last = v
        return cls(tuple(times), tuple(values), field)

    @property
    def breakpoints_s(self) -> tuple[float, ...]:
        """The distinct times where the value jumps or the ramp changes slope."""
        return tuple(sorted(set(self.times_s)))

    def piece(self, t: float, before: float) -> tuple[float, float]:
        """``(value, rate)`` of the linear piece that starts at ``t`` (right side of ``t``);
        ``before`` is the field's own value, held until the first point."""
        v, r = pieces(np.array(self.times_s), np.array(self.values), before, t)
        return float(v), float(r)

    def value_at(self, t: np.ndarray | float, before: float) -> np.ndarray:
        """The value at each time (right-continuous: after a step at its own time)."""
        return pieces(np.array(self.times_s), np.array(self.values), before, t)[0]

    def to_dict(self) -> dict[str, object]:
        return {"times_s": list(self.times_s), "values": list(self.values)}

    def describe(self, unit: str) -> str:
        if len(self.times_s) > DESCRIBED_POINTS:  # a measured series replayed: its span
            return (f"schedule ({len(self.times_s)} points, {min(self.values):g} .. "
                    f"{max(self.values):g} {unit} from {self.times_s[0]:g} to "
                    f"{self.times_s[-1]:g} s)")  # fmt: skip
        pts = ", ".join(
            f"{v:g} {unit} at {t:g} s" for t, v in zip(self.times_s, self.values, strict=True)
        )
        return f"schedule ({pts})"


def pieces(
    times: np.ndarray, values: np.ndarray, before: float, t: np.ndarray | float
) -> tuple[np.ndarray, np.ndarray]:
    """``(value, rate)`` at each ``t`` of the piecewise-linear points ``(times, values)``:
    the linear piece that starts at ``t`` (right-continuous), ``before`` until the first
    point, the last value after the last. The one rule; the compiled kernel's
    ``simcore.solvers.kernel.schedules.piece`` is its scalar copy (the agreement tests
    compare the two paths on every schedule)."""
    tq = np.asarray(t, dtype=np.float64)
    i = np.searchsorted(times, tq, side="right") - 1  # the last point at or before t
    last = len(times) - 1
    j = np.clip(i, 0, max(last - 1, 0))
    k = np.minimum(j + 1, last)
    dt = times[k] - times[j]
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = np.where(dt > 0.0, (values[k] - values[j]) / np.where(dt > 0.0, dt, 1.0), 0.0)
    inside = (i >= 0) & (i < last)
    rate = np.where(inside, slope, 0.0)
    ii = np.clip(i, 0, last)
    value = np.where(i < 0, before, values[ii] + rate * (tq - times[ii]))
    return value, rate


def schedule_name(field: str) -> str:
    """Where the schedule of ``field`` sits in a case: ``drive.schedule`` (the drive's set
    point), ``wob_schedule``."""
    return (
        "drive.schedule" if field.startswith("drive.") else f"{field.removesuffix('_n')}_schedule"
    )


def for_field(field: str, data: object) -> Schedule | None:
    """A schedule for ``field`` from ``None``, a Schedule or ``{"times_s": [...], "values": [...]}``
    (``[[t, v], ...]`` too), with errors that name it (:func:`schedule_name`)."""
    if data is None or isinstance(data, Schedule):
        if isinstance(data, Schedule) and data.field != field:
            return Schedule(data.times_s, data.values, field)
        return data
    name = schedule_name(field)
    if isinstance(data, dict):
        extra = sorted(set(data) - {"times_s", "values"})
        if extra or "times_s" not in data or "values" not in data:
            raise ParameterError(name, sorted(data), "the fields ['times_s', 'values']")
        times, values = data["times_s"], data["values"]
    elif isinstance(data, list | tuple):
        try:
            times, values = (list(c) for c in zip(*data, strict=True)) if data else ([], [])
        except (TypeError, ValueError):
            raise ParameterError(name, data, "a list of [time_s, value] pairs") from None
    else:
        raise ParameterError(name, data, "an object {times_s, values} or a list of pairs")
    if not isinstance(times, list | tuple) or not isinstance(values, list | tuple):
        raise ParameterError(name, data, "an object {times_s, values} of two lists")
    return Schedule(tuple(times), tuple(values), field)


__all__ = ["Schedule", "for_field", "pieces", "schedule_name"]
