"""The estimate job: read the measurement, estimate downhole from its surface signals.

One task on one worker (the estimate is a few linear passes over the record: seconds, no
simulations to spread). The measurement travels in the job's spec (base64); its result is
the estimate's plain data, as ``stickslip estimate --json`` prints it. The estimate is also
the job's run 0: a row whose figures are the estimated bit speed's and whose archive is the
one ``stickslip estimate --archive`` writes (surface signals, the estimate with its band,
the measured downhole signals), written by the run archives' atomic path (a temporary name
renamed, and no row until the job's commit: a crash leaves no half-written file behind a
row, and the start-up sweep removes a file without one).
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from simcore.estimate import Estimate, EstimateOptions, estimate
from simcore.results.measured import MeasuredSeries
from simcore.results.plain import json_safe
from simcore.spec.drillstring import DrillString
from simcore.spec.model_plain import model_from_dict

from ...measured import default_map, parse_map, read_measured
from ...measured.options import parse_window, with_motor_line
from ...run_columns import summary_columns
from ...schemas.estimates import EstimateRequest, estimate_options
from .job import JobSpec, RunOutcome, TaskOutcome, run_id_for
from .limits import StopWatch
from .outcomes import Channel, placed_outcome
from .phases import ARCHIVED, SIMULATED, Phase
from .rows import model_columns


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
        static_torque_nm=req.static_torque_nm,
        static_torque_knm=req.static_torque_knm,
    )


def estimate_row(
    est: Estimate, model: dict[str, Any], *, run_id: str, job_id: str, wob_n: float | None
) -> dict[str, Any]:
    """The run row of an estimate: the estimated bit speed's figures in the summary columns
    (the same definitions as a simulated run's), the model's string, formation and drive, the
    record's window as the duration; ``wob_n``: the record's mean WOB (the model's if None)."""
    string, formation, drive, model_wob = model_from_dict(model)
    bit = est.figures.bit
    assert bit is not None  # an estimate always has a bit speed
    body = json_safe(est.to_dict())
    body["run_id"] = run_id
    return {
        "id": run_id,
        "job_id": job_id,
        "cell_index": 0,
        "status": "success",
        "message": f"estimate ({est.method}): {est.method_reason}",
        **summary_columns(bit),
        **model_columns(string, formation, drive),
        "wob_n": float(model_wob if wob_n is None else wob_n),
        "duration_s": float(est.t_s[-1] - est.t_s[0]),
        "sample_hz": float((len(est.t_s) - 1) / (est.t_s[-1] - est.t_s[0])),
        "initial_state": None,
        "archive_path": None,
        "archive_bytes": None,
        "result": body,
    }


def estimate_run(
    job: JobSpec, est: Estimate, series: MeasuredSeries, model: dict[str, Any]
) -> RunOutcome:
    """The estimate as the job's run 0, with its archive (:func:`estimate_archive`)."""
    from ...archive.estimate_archive import estimate_archive

    run_id = run_id_for(job.job_id, 0)
    logged = np.asarray(series.wob_n if series.wob_n is not None else [], dtype=np.float64)
    logged = logged[np.isfinite(logged)]
    wob = float(logged.mean()) if len(logged) else None  # no WOB logged: the model's
    row = estimate_row(est, model, run_id=run_id, job_id=job.job_id, wob_n=wob)
    data = estimate_archive(est, series, epoch_ns=job.epoch_ns)
    return placed_outcome(job, run_id, 0, row, data)


def run_estimate(job: JobSpec, channel: Channel | None, watch: StopWatch) -> TaskOutcome:
    """The estimate of ``job`` (its model already an object: a name is resolved when the
    job is accepted, so the job is data on its own)."""
    req = EstimateRequest.model_validate(job.spec)
    if not isinstance(req.model, dict):  # accepted jobs hold the model itself
        raise ValueError("an estimate job's spec holds the model object")
    string: DrillString = model_from_dict(req.model)[0]
    series = read_window(req)
    est = estimate(string, series, options=options_of(req))
    if channel is not None:
        channel.report(SIMULATED, Phase.archiving)
    run = estimate_run(job, est, series, req.model)
    if channel is not None:
        channel.report(ARCHIVED, Phase.archiving)
    result = json_safe(est.to_dict(series=req.series))
    result["run_id"] = run.run_id
    return TaskOutcome(job.job_id, ok=True, result=result, runs=[run])
