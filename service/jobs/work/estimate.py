"""The estimate job: read the measurement, estimate downhole from its surface signals.

One task on one worker (the estimate is a few linear passes over the record: seconds, no
simulations to spread). The measurement travels in the job's spec (base64); its result is
the estimate's plain data, as ``stickslip estimate --json`` prints it.
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any

from simcore.estimate import EstimateOptions, estimate
from simcore.spec.model_plain import model_from_dict

from ...measured import default_map, parse_map, read_measured
from ...measured.options import parse_window, with_motor_line
from ...schemas.estimates import EstimateRequest, estimate_options
from .job import JobSpec, TaskOutcome
from .limits import StopWatch
from .outcomes import Channel
from .phases import SIMULATED
from .rows import clean


def read_window(req: EstimateRequest) -> Any:
    m = req.measurement
    with tempfile.TemporaryDirectory(prefix="stickslip-estimate-") as tmp:
        path = Path(tmp) / f"measurement.{m.format}"
        path.write_bytes(m.data())
        entries = m.map or default_map(str(path)) or ()
        columns = parse_map(entries, sample_hz=m.sample_hz)
        series = read_measured(path, columns, header=m.header, drop_empty=not m.map)
    line = None if req.motor_line is None else f"{req.motor_line[0]!r}:{req.motor_line[1]!r}"
    return with_motor_line(series.window(*parse_window(req.window)), line)


def options_of(req: EstimateRequest) -> EstimateOptions:
    return estimate_options(
        method=req.method,
        sensor_time_constant_s=req.sensor_time_constant_s,
        speed_noise_rpm=req.speed_noise_rpm,
        torque_noise_nm=req.torque_noise_nm,
        cutoff_hz=req.cutoff_hz,
        band_sigma=req.band_sigma,
        stick_threshold_rpm=req.stick_threshold_rpm,
    )


def run_estimate(job: JobSpec, channel: Channel | None, watch: StopWatch) -> TaskOutcome:
    """The estimate of ``job`` (its model already an object: a name is resolved when the
    job is accepted, so the job is data on its own)."""
    req = EstimateRequest.model_validate(job.spec)
    if not isinstance(req.model, dict):  # accepted jobs hold the model itself
        raise ValueError("an estimate job's spec holds the model object")
    string = model_from_dict(req.model)[0]
    est = estimate(string, read_window(req), options=options_of(req))
    if channel is not None:
        channel.report(SIMULATED)
    return TaskOutcome(job.job_id, ok=True, result=clean(est.to_dict(series=req.series)), runs=[])
