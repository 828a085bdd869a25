"""The surface signals an estimate starts from: top speed and surface torque on one uniform
time base, with the white-noise level of each (given, or read off the record)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..results.measured import MeasuredSeries

# 1.4826 MAD is the standard deviation of a normal variable; the second difference of white
# noise of std s has std s sqrt(6).
_MAD_TO_STD = 1.4826
_SECOND_DIFFERENCE_GAIN = np.sqrt(6.0)
# a uniform record's steps may wobble by this (a logger's clock rounded to its digits)
UNIFORM_TOLERANCE = 1e-3


@dataclass(frozen=True)
class SurfaceSignals:
    """Top speed [rad/s] and surface torque [N m] at the uniform times ``t_s``."""

    t_s: np.ndarray
    speed_rad_s: np.ndarray
    torque_nm: np.ndarray
    speed_noise_rad_s: float
    torque_noise_nm: float
    resampled: bool

    @property
    def dt_s(self) -> float:
        return float(self.t_s[1] - self.t_s[0])


def noise_std(x: np.ndarray) -> float:
    """The white-noise level of ``x`` from its second differences (robust: the signal's own
    curvature is small beside the noise at the sample scale), floored at the rounding."""
    d2 = np.diff(x, 2)
    mad = float(np.median(np.abs(d2 - np.median(d2))))
    floor = 1e-9 * max(float(np.max(np.abs(x))), 1e-300)
    return max(_MAD_TO_STD * mad / _SECOND_DIFFERENCE_GAIN, floor)


def surface_signals(
    series: MeasuredSeries, speed_noise: float | None = None, torque_noise: float | None = None
) -> SurfaceSignals:
    """The top speed and surface torque of ``series``, resampled to its median step where
    the record is not uniform.

    Raises:
        ParameterError: the record lacks the top speed or the surface torque, or is too short.
    """
    where = f" in {series.source}" if series.source else ""
    for name in ("top_speed", "surface_torque"):
        if series.signal(name) is None:
            raise ParameterError(
                f"{name}{where}",
                "absent",
                "a mapped signal: an estimate needs both top_speed and surface_torque (a "
                "record without surface torque: derive it from the motor's torque-speed line, "
                "stickslip estimate --motor-line, POST /v1/estimates motor_line)",
            )
    if len(series.t_s) < 16:
        raise ParameterError(f"time{where}", f"{len(series.t_s)} samples", "at least 16 samples")
    t = series.t_s
    speed = np.asarray(series.top_speed_rad_s)
    torque = np.asarray(series.surface_torque_nm)
    steps = np.diff(t)
    dt = float(np.median(steps))
    uniform = bool(np.max(np.abs(steps - dt)) <= UNIFORM_TOLERANCE * dt)
    if uniform:
        tu = t[0] + dt * np.arange(len(t))
    else:
        tu = t[0] + dt * np.arange(int(np.floor((t[-1] - t[0]) / dt)) + 1)
        speed, torque = np.interp(tu, t, speed), np.interp(tu, t, torque)
    return SurfaceSignals(
        t_s=tu,
        speed_rad_s=np.array(speed, dtype=np.float64),
        torque_nm=np.array(torque, dtype=np.float64),
        speed_noise_rad_s=speed_noise if speed_noise is not None else noise_std(speed),
        torque_noise_nm=torque_noise if torque_noise is not None else noise_std(torque),
        resampled=not uniform,
    )
