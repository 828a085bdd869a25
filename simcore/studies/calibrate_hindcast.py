"""A hindcast: the model driven by a record's own measured inputs.

The measured weight on bit becomes the case's WOB schedule and, with an imposed-speed drive
(:class:`~simcore.spec.drive.ImposedSpeedDrive`), the measured top speed the drive's speed
schedule; a set-point drive (PI loop, motor line) keeps its own law, its set point the
template's. Both are dense piecewise-linear :class:`~simcore.spec.schedule.Schedule` s
(every point is the end of an integration interval, so the run follows the record's inputs
exactly between the points), the record first averaged onto :data:`INPUT_HZ` (a sensor's
noise above the string's dynamics would only cut the run into more intervals).

The run starts from rest ``warmup_s`` before the record's first sample, the inputs held at
their first values during the warm-up (a schedule keeps its field's own value before its
first point), so that the replayed part starts from a settled cycle. Simulated time
``warmup_s + (t - t0)`` is record time ``t``.

With the surface motion imposed the drive leaves the fit: what the bit does is the string's
and the friction's answer to the measured top speed, and its waveform can be laid over the
measured bit speed sample by sample (:func:`simcore.studies.calibrate_quality.assess` with
``waveform=True``).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import ParameterError
from ..results.measured import MeasuredSeries
from ..spec.bounds import BOUNDS
from ..spec.case import SimulationCase
from ..spec.drive import ImposedSpeedDrive
from ..spec.schedule import Schedule

INPUT_HZ = 200.0
MIN_SPEED_RAD_S = 1e-3  # an imposed speed is > 0 (the bounds table's open limit)
INPUTS = ("wob", "top_speed")


def _resampled(t: np.ndarray, x: np.ndarray, hz: float) -> tuple[np.ndarray, np.ndarray]:
    """Block means of ``x`` over ``1 / hz`` (centred), as points ``(t, x)``."""
    step = 1.0 / hz
    edges = np.arange(t[0], t[-1] + step, step)
    idx = np.searchsorted(edges, t, side="right") - 1
    sums = np.bincount(idx, weights=x, minlength=len(edges))
    counts = np.bincount(idx, minlength=len(edges))
    keep = counts > 0
    centres = np.bincount(idx, weights=t, minlength=len(edges))[keep] / counts[keep]
    return centres, sums[keep] / counts[keep]


def angle_kept_clip(t: np.ndarray, w: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """``w(t)`` held in ``[lo, hi]`` with the top's angle (the integral of ``w``, what
    twists the string) kept: the angle a clipped sample misses is carried into the next
    samples as far as the bounds allow. A plain clip would drop the negative half of a
    stopped motor's noisy readout (a rig's encoder reads +-100 r/min about zero while the
    motor stands still) and turn the top at the mean of the positive half: a string wound
    up that in fact stood still."""
    if not np.any((w < lo) | (w > hi)):
        return w
    h = np.diff(t, append=t[-1] + (t[-1] - t[-2] if len(t) > 1 else 1.0))
    out = np.empty_like(w)
    debt = 0.0  # angle still owed to the record [rad]: + behind it, - ahead of it
    for i, (wi, hi_) in enumerate(zip(w, h, strict=True)):
        want = wi + debt / hi_
        out[i] = min(max(want, lo), hi)
        debt = (want - out[i]) * hi_
    return out


def without_replayed_inputs(case: SimulationCase, series: MeasuredSeries) -> SimulationCase:
    """``case`` after a hindcast of ``series`` with the window's replayed inputs taken out:
    its mean WOB and, for an imposed speed, its mean top speed. The schedules sit on the
    hindcast's clock (warm-up then the window) and stand for that window alone: a model
    for another record, or for ``simulate --model``, is the fitted string and friction
    at the window's operating point."""
    changes: dict[str, object] = {}
    if case.wob_schedule is not None and series.wob_n is not None:
        changes["wob_schedule"] = None
        changes["wob_n"] = float(np.clip(np.mean(series.wob_n), 0.0, BOUNDS["wob_n"].hi))
    drive = case.drive
    if isinstance(drive, ImposedSpeedDrive) and drive.schedule is not None:
        w = series.top_speed_rad_s
        mean = drive.speed_rad_s if w is None else float(np.mean(w))
        speed = min(max(mean, MIN_SPEED_RAD_S), BOUNDS["drive.speed_rad_s"].hi)
        changes["drive"] = ImposedSpeedDrive(speed_rad_s=speed)
    return replace(case, **changes)  # type: ignore[arg-type]


def replayed(series: MeasuredSeries, case: SimulationCase) -> tuple[str, ...]:
    """The inputs a hindcast of ``case`` takes from ``series``."""
    out = []
    if series.wob_n is not None:
        out.append("wob")
    if series.top_speed_rad_s is not None and isinstance(case.drive, ImposedSpeedDrive):
        out.append("top_speed")
    return tuple(out)


def hindcast_case(
    case: SimulationCase,
    series: MeasuredSeries,
    *,
    warmup_s: float,
    input_hz: float = INPUT_HZ,
) -> SimulationCase:
    """``case`` driven by the measured inputs of ``series`` (see the module docstring);
    its duration ``warmup_s`` plus the record's.

    Raises:
        ParameterError: the record holds no input the case can take (no WOB, and no top
            speed or a drive that is not an imposed speed).
    """
    inputs = replayed(series, case)
    if not inputs:
        raise ParameterError(
            "inputs",
            list(series.signals),
            "a WOB signal, or a top speed with an imposed-speed drive (drive kind imposed_speed)",
        )
    t = np.asarray(series.t_s)
    t0 = float(t[0])
    duration = warmup_s + float(t[-1] - t0)
    changes: dict[str, object] = {"duration_s": duration}
    if "wob" in inputs:
        tw, wob = _resampled(t, np.asarray(series.wob_n), input_hz)
        wob = np.clip(wob, 0.0, BOUNDS["wob_n"].hi)
        changes["wob_n"] = float(wob[0])
        changes["wob_schedule"] = Schedule(
            tuple(float(x) for x in warmup_s + tw - t0), tuple(float(x) for x in wob), "wob_n"
        )
    if "top_speed" in inputs:
        ts, w = _resampled(t, np.asarray(series.top_speed_rad_s), input_hz)
        w = angle_kept_clip(ts, w, MIN_SPEED_RAD_S, BOUNDS["drive.speed_rad_s"].hi)
        schedule = Schedule(tuple(float(x) for x in warmup_s + ts - t0),
                            tuple(float(x) for x in w), "drive.speed_rad_s")  # fmt: skip
        changes["drive"] = ImposedSpeedDrive(speed_rad_s=float(w[0]), schedule=schedule)
    return replace(case, **changes)  # type: ignore[arg-type]
