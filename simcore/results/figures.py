"""Stick-slip figures of a measured run, by the definitions and code of a simulated one.

A measured bit speed becomes what an integrator hands to :mod:`simcore.results.metrics`:
events (a stick where ``|w|`` falls below the stick threshold, a break-away where it rises
above it, see :mod:`simcore.results.threshold`) and statistics rows (one per interval of
constant mode, split at :func:`simcore.results.raw.split_times`), with the same columns as
a simulated run's (the angle change is the exact integral of the piecewise-linear speed).
The regime, settled window, stick fraction, speed mean and max and SSI then come from the
same functions :func:`classify`, :func:`window_start`, :func:`window_stats` and :func:`ssi`
as for a simulation, and the period, cycles and stuck cycles from the same oscillation
(:func:`simcore.results.threshold.speed_oscillation`). The stick threshold is by default
the speed's own (:func:`simcore.results.threshold.stick_threshold`: from its noise floor).

Differences a measurement forces, each stated:

* the record is taken as settled as given: the window is all of it by default
  (``settled_fraction = 1``; cut it with :meth:`MeasuredSeries.window`);
* "stuck for good" (regime ``stuck``) is a bit below the threshold for the whole second
  half of the window: a measurement has no future to look ahead into;
* ``drive_bit_lag_rad`` is unknown (NaN): speeds do not give the absolute twist.

A simulated run's sampled series goes through the same path with :func:`measured_from_result`,
so a simulation and a measurement can be compared by one set of figures.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from ..spec.codes import EVENT_SLIP, EVENT_STICK
from .measured import SIGNALS, MeasuredSeries
from .metrics import agreeing, classify, cycles_stuck, ssi, window_start, window_stats
from .oscillation import Oscillation, oscillation_of
from .raw import split_times
from .result import SEGMENT_DTYPE, SimulationResult, Summary
from .threshold import (
    STICK_THRESHOLD_RAD_S,
    StickThreshold,
    speed_oscillation,
    stick_threshold,
    stuck_intervals,
)


@dataclass(frozen=True)
class Levels:
    """Time-weighted mean (trapezoid rule), minimum and maximum of one signal [SI]."""

    mean: float
    min: float
    max: float


@dataclass(frozen=True)
class MeasuredFigures:
    """The figures of a measured run.

    Attributes:
        stick_threshold_rad_s: the threshold applied to the bit speed (the top speed's
            when there is none); ``stick_threshold_rule`` says how it was chosen (``fixed``:
            given; ``noise``: 3 x ``noise_floor_rad_s``; ``floor``: the 1 r/min floor).
        noise_floor_rad_s: that speed's noise floor (None without a speed).
        bit: the bit's summary (same fields and definitions as a simulated run's), or None
            when the record has no bit speed (surface-only).
        oscillation_period_s: period of the first present of bit speed, top speed,
            surface torque, bit torque (``period_signal``); defined without sticking too.
            ``cycles``: the peak-to-peak cycles of that signal.
        levels: per present signal, its mean, min and max in SI.
    """

    source: str
    window_s: tuple[float, float]
    signals: tuple[str, ...]
    stick_threshold_rad_s: float
    bit: Summary | None
    oscillation_period_s: float | None
    period_signal: str | None
    levels: dict[str, Levels]
    stick_threshold_rule: str = "floor"
    noise_floor_rad_s: float | None = None
    cycles: int | None = None

    def to_dict(self) -> dict[str, object]:
        out: dict[str, object] = {
            "source": self.source,
            "window_s": list(self.window_s),
            "signals": list(self.signals),
            "stick_threshold_rad_s": self.stick_threshold_rad_s,
            "stick_threshold_rule": self.stick_threshold_rule,
            "noise_floor_rad_s": self.noise_floor_rad_s,
            "bit": None if self.bit is None else self.bit.to_dict(),
            "oscillation_period_s": self.oscillation_period_s,
            "period_signal": self.period_signal,
            "cycles": self.cycles,
            "levels": {SIGNALS[name][0]: asdict(lv) for name, lv in self.levels.items()},
        }
        return out


def measured_figures(
    series: MeasuredSeries,
    *,
    stick_threshold_rad_s: float | None = None,
    settled_fraction: float = 1.0,
) -> MeasuredFigures:
    """The stick-slip figures of ``series`` (see the module docstring for the definitions).

    ``stick_threshold_rad_s``: a fixed threshold; None (default) derives it from the bit
    speed's noise floor (:func:`simcore.results.threshold.stick_threshold`).
    """
    t = series.t_s
    bit = series.bit_speed_rad_s
    speed = bit if bit is not None else series.top_speed_rad_s
    threshold = None if speed is None else stick_threshold(t, speed, stick_threshold_rad_s)
    summary = None if bit is None else bit_summary(t, bit, threshold, settled_fraction)
    period, cycles, which = None, None, None
    if summary is not None and math.isclose(summary.settled_window_s[0], t[0], abs_tol=1e-9):
        # the bit's own oscillation over the whole window: the same numbers, computed once
        period, cycles, which = summary.oscillation_period_s, summary.cycles, "bit_speed"
    for name in ("bit_speed", "top_speed", "surface_torque", "bit_torque"):
        x = series.signal(name)
        if which is None and x is not None:
            osc: Oscillation | None
            if name.endswith("speed"):
                osc = speed_oscillation(t, x, threshold)  # type: ignore[arg-type]
            else:
                osc = oscillation_of(t, x)
            period, cycles = (None, None) if osc is None else (osc.period_s, osc.cycles)
            which = name
    levels = {name: levels_of(t, series.signal(name)) for name in series.signals}  # type: ignore[arg-type]
    if threshold is None:  # no speed: a torque's period needs no threshold
        applied = stick_threshold_rad_s
        rule = "fixed" if applied is not None else "floor"
        value = float(applied) if applied is not None else STICK_THRESHOLD_RAD_S
    else:
        rule, value = threshold.rule, threshold.rad_s
    return MeasuredFigures(
        source=series.source,
        window_s=(float(t[0]), float(t[-1])),
        signals=series.signals,
        stick_threshold_rad_s=value,
        bit=summary,
        oscillation_period_s=period,
        period_signal=which,
        levels=levels,
        stick_threshold_rule=rule,
        noise_floor_rad_s=None if threshold is None else threshold.noise.sigma_rad_s,
        cycles=cycles,
    )


def levels_of(t: np.ndarray, x: np.ndarray) -> Levels:
    mean = float(np.trapezoid(x, t) / (t[-1] - t[0]))
    return Levels(mean=mean, min=float(np.min(x)), max=float(np.max(x)))


def trace_events_and_rows(
    t: np.ndarray, w: np.ndarray, threshold: float, settled_fraction: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Events and statistics rows of the speed trace ``w(t)`` (``t`` starting at 0).

    Returns:
        ``(event_t, event_kind, segments, stuck)``: as in :class:`simcore.results.raw.RawRun`,
        plus the stuck intervals ``(k, 2)``.
    """
    duration = float(t[-1])
    stuck = stuck_intervals(t, w, threshold)
    ev = [(float(s), EVENT_STICK) for s in stuck[:, 0] if s > 0.0]
    ev += [(float(e), EVENT_SLIP) for e in stuck[:, 1] if e < duration]
    ev.sort()
    event_t = np.array([e for e, _ in ev], dtype=np.float64)
    event_kind = np.array([k for _, k in ev], dtype=np.int64)
    cuts = np.unique(
        np.concatenate([[0.0, duration], event_t, split_times(duration, settled_fraction)])
    )
    a, b = cuts[:-1], cuts[1:]
    mid = 0.5 * (a + b)
    k = np.searchsorted(stuck[:, 0], mid, side="right") - 1
    in_stuck = (
        (k >= 0) & (mid < stuck[np.maximum(k, 0), 1]) if len(stuck) else np.zeros(len(mid), bool)
    )
    rows = np.zeros(len(a), dtype=SEGMENT_DTYPE)
    rows["t_start"], rows["t_end"] = a, b
    rows["mode"] = np.where(in_stuck, 0, 1)
    rows["bit_angle_change_rad"] = _integral(t, w, b) - _integral(t, w, a)
    wa, wb = np.interp(a, t, w), np.interp(b, t, w)
    lo_i = np.searchsorted(t, a, side="right")
    hi_i = np.searchsorted(t, b, side="left")
    for r in range(len(a)):
        inner = w[lo_i[r] : hi_i[r]]
        rows["bit_speed_max_rad_s"][r] = (
            max(wa[r], wb[r], inner.max()) if len(inner) else max(wa[r], wb[r])
        )
        rows["bit_speed_min_rad_s"][r] = (
            min(wa[r], wb[r], inner.min()) if len(inner) else min(wa[r], wb[r])
        )
    return event_t, event_kind, rows, stuck


def _integral(t: np.ndarray, w: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``int_{t0}^{x} w`` of the piecewise-linear interpolant, at each ``x``."""
    h = np.diff(t)
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (w[:-1] + w[1:]) * h)])
    i = np.clip(np.searchsorted(t, x, side="right") - 1, 0, len(t) - 2)
    dx = x - t[i]
    slope = (w[i + 1] - w[i]) / h[i]
    return cum[i] + w[i] * dx + 0.5 * slope * dx * dx


def bit_summary(
    t_abs: np.ndarray,
    w: np.ndarray,
    threshold: StickThreshold | float | None = None,
    settled_fraction: float = 1.0,
) -> Summary:
    """A :class:`Summary` of a measured bit speed, times in the record's own clock.

    ``threshold``: the :class:`StickThreshold` to apply, a fixed value [rad/s], or None
    for the default from the speed's noise floor."""
    if not isinstance(threshold, StickThreshold):
        threshold = stick_threshold(t_abs, w, threshold)
    thr = threshold.rad_s
    t0 = float(t_abs[0])
    t = t_abs - t0
    duration = float(t[-1])
    event_t, event_kind, rows, stuck = trace_events_and_rows(t, w, thr, settled_fraction)
    final_mode = 0 if (len(stuck) and stuck[-1, 1] >= duration) else 1
    stuck_for_good = final_mode == 0 and stuck[-1, 0] <= 0.5 * duration
    verdict = classify(event_t, event_kind, duration, final_mode, stuck_for_good, settled_fraction)
    t_w = window_start(rows, verdict.settled_after_s)
    stats = window_stats(rows, t_w, duration)
    slips = event_t[event_kind == EVENT_SLIP]
    inside = t >= t_w - 1e-12
    # a record that opens turning broke away before it began: a log that turns, then stops
    # at its end without an earlier stick (a field log's last connection; the UFRJ rig
    # sampled at 1 Hz) is no bit that "never turned"
    opens_turning = not (len(stuck) and stuck[0, 0] <= 0.0)
    verdict = agreeing(verdict, breakaways=len(slips) + int(opens_turning),
                       stick_fraction=stats["stick_fraction"])  # fmt: skip
    osc = speed_oscillation(t[inside], w[inside], threshold)
    period = None if osc is None else osc.period_s
    return Summary(
        regime=verdict.regime,
        first_slip_s=float(slips[0]) + t0 if len(slips) else None,
        stick_slip_ended_s=None
        if verdict.stick_slip_ended_s is None
        else verdict.stick_slip_ended_s + t0,
        bit_speed_mean_rad_s=stats["mean"],
        bit_speed_max_rad_s=stats["max"],
        # a still bit's readout is its noise about an offset: (max - min) / (2 mean) of
        # that is no severity (2.1 on the UFRJ rig's stuck 28.2-29.4 s), as for a run
        ssi=None if verdict.regime == "stuck" else ssi(stats["max"], stats["min"], stats["mean"]),
        stick_fraction=stats["stick_fraction"],
        period_s=period if verdict.regime == "stick_slip" else None,
        drive_bit_lag_rad=math.nan,
        rop_mean_m_per_h=None,
        rop_peak_m_per_h=None,
        settled_window_s=(t_w + t0, duration + t0),
        n_events=len(event_t),
        settled=verdict.settled,
        stick_threshold_rad_s=thr,
        oscillation_period_s=period,
        cycles=None if osc is None else osc.cycles,
        cycles_stuck=None if osc is None else cycles_stuck(osc.peak_t_s, stuck),
        noise_floor_rad_s=threshold.noise.sigma_rad_s,
        stick_threshold_rule=threshold.rule,
    )


def measured_from_result(result: SimulationResult) -> MeasuredSeries:
    """A simulated run's sampled series as a measurement of it: what a rig would log (the
    torque on bit is the torque in the string just above the bit, as a downhole sub sees it)."""
    s = result.series
    if s is None or len(s) < 2:
        raise ValueError("the result has no sampled series: simulate with sample_hz > 0")
    return MeasuredSeries(
        t_s=s.t_s,
        bit_speed_rad_s=s.speed_rad_s[:, -1],
        top_speed_rad_s=s.speed_rad_s[:, 0],
        bit_torque_nm=s.link_torque_nm[:, -1],
        surface_torque_nm=s.drive_torque_nm,
        wob_n=np.full(len(s), result.case.wob_n),
        source="simulation",
    )


def figures_of_result(result: SimulationResult) -> MeasuredFigures | None:
    """A simulated run's figures as a measurement's, over its settled window (so that a
    measured record cut to its settled part compares like with like); None without a
    sampled series. The threshold is the run's own (``OutputOptions.stick_threshold_rad_s``:
    a fixed one, or by default derived from the sampled speed as a measurement's)."""
    if result.series is None or len(result.series) < 2:
        return None
    t_w, t_end = result.summary.settled_window_s
    series = measured_from_result(result).window(t_w, t_end)
    return measured_figures(
        series, stick_threshold_rad_s=result.output_options.stick_threshold_rad_s
    )
