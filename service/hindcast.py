"""A hindcast: a model driven by a record's measured inputs, and its fit to the record.

One code path for ``stickslip simulate --inputs`` and the API's hindcast job
(``POST /v1/simulations/hindcast``): both read the record's window, then call
:func:`run_hindcast`, which builds the case (:func:`simcore.studies.calibrate_hindcast.
hindcast_case`), simulates it and says how well the run follows the record
(:func:`simcore.studies.calibrate_quality.assess`, the waveform included).

Clocks: the run starts ``warmup_s`` before the record's first sample, so simulated time
``warmup_s + (t - t0)`` is record time ``t``. :func:`measured_on_run_clock` puts the record on
the run's clock (how the overlay's archive and the dashboard draw them on one axis).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from simcore import OutputOptions, SolverOptions, simulate
from simcore.results.figures import measured_figures, measured_from_result
from simcore.results.measured import MeasuredSeries
from simcore.results.result import SimulationResult
from simcore.spec.case import SimulationCase
from simcore.studies.calibrate_hindcast import hindcast_case, replayed
from simcore.studies.calibrate_quality import FitQuality, assess

# the channels a hindcast lays over each other, measured against simulated (SI, unit in name)
OVERLAID = ("bit_speed_rad_s", "top_speed_rad_s", "bit_torque_nm", "surface_torque_nm")


@dataclass(frozen=True)
class Hindcast:
    """The run, the measured window it replayed, and how well the two agree.

    ``simulated``: the run's replayed part as a measurement, on the record's clock (None
    when the run failed or kept no series)."""

    result: SimulationResult
    measured: MeasuredSeries
    simulated: MeasuredSeries | None
    quality: FitQuality
    replayed: tuple[str, ...]
    warmup_s: float
    stick_threshold_rad_s: float

    def to_dict(self) -> dict[str, Any]:
        """The ``hindcast`` block of the CLI's ``--json`` and of the job's result."""
        t = self.measured.t_s
        return {
            "replayed": list(self.replayed),
            "window_s": [float(t[0]), float(t[-1])],
            "warmup_s": self.warmup_s,
            "stick_threshold_rad_s": self.stick_threshold_rad_s,
            **self.quality.to_dict(),
        }


def run_hindcast(
    template: SimulationCase,
    measured: MeasuredSeries,
    *,
    warmup_s: float,
    sample_hz: float,
    stick_threshold_rad_s: float | None = None,
    solver: SolverOptions | None = None,
    method: str | None = None,
    stop: np.ndarray | None = None,
) -> Hindcast:
    """``template`` driven by the inputs of ``measured`` (its WOB and, with an imposed-speed
    drive, its top speed), simulated and compared with it.

    ``stick_threshold_rad_s`` None: the record's own (3 x its bit speed's noise floor, at
    least the floor), the one its figures use, applied to the run too.

    Raises:
        ParameterError: the record holds no input the template can take.
    """
    if stick_threshold_rad_s is None:
        stick_threshold_rad_s = measured_figures(measured).stick_threshold_rad_s
    case = hindcast_case(template, measured, warmup_s=warmup_s)
    result = simulate(
        case,
        solver=solver,
        output=OutputOptions(sample_hz=sample_hz, stick_threshold_rad_s=stick_threshold_rad_s,
                             settled_fraction=measured.duration_s / case.duration_s),
        method=method,
        stop=stop,
    )  # fmt: skip
    simulated = None
    if result.status.ok and result.series is not None and len(result.series) >= 2:
        window = measured_from_result(result).window(warmup_s, None)
        simulated = replace(window, t_s=window.t_s - warmup_s + float(measured.t_s[0]))
    quality = assess(measured, simulated, stick_threshold_rad_s, waveform=True)
    return Hindcast(result, measured, simulated, quality, replayed(measured, template),
                    warmup_s, stick_threshold_rad_s)  # fmt: skip


def measured_on_run_clock(measured: MeasuredSeries, warmup_s: float) -> MeasuredSeries:
    """``measured`` with its time the run's (its first sample at ``warmup_s``)."""
    return replace(measured, t_s=measured.t_s - float(measured.t_s[0]) + warmup_s)


def overlay_series(measured: MeasuredSeries, warmup_s: float, max_points: int) -> dict[str, Any]:
    """The record's overlaid channels on the run's clock, at most ``max_points`` each (block
    means: a plot's pixel holds many samples of a 1 kHz record), ``{t_s, <channel>: [...]}``
    with only the channels the record has."""
    on_run = measured_on_run_clock(measured, warmup_s)
    n = len(on_run.t_s)
    block = max(1, -(-n // max_points))
    usable = n // block * block  # the last partial block is dropped: < block samples

    def means(x: np.ndarray) -> list[float | None]:
        blocks = x[:usable].reshape(-1, block)
        finite = np.isfinite(blocks)
        counts = finite.sum(axis=1)
        sums = np.where(finite, blocks, 0.0).sum(axis=1)
        return [float(s / c) if c else None for s, c in zip(sums, counts, strict=True)]

    out: dict[str, Any] = {"t_s": means(np.asarray(on_run.t_s, dtype=float))}
    for name in OVERLAID:
        values = getattr(on_run, name, None)
        if values is not None:
            out[name] = means(np.asarray(values, dtype=float))
    return out
