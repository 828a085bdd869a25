"""The hindcast job: read the record's window, replay its inputs, archive the run.

A simulation job whose spec is a :class:`~service.schemas.hindcast.HindcastRequest` (it
holds ``measurement``; a plain simulation's never does). The run is
:func:`service.hindcast.run_hindcast`, the CLI's ``simulate --inputs`` path; its result is
the run's summary (as a simulation's) plus ``hindcast``: what was replayed, the fit's
figures and verdict, and the record's overlaid channels on the run's clock
(``measured_series``, at most :data:`MEASURED_POINTS` each) for a plot over the run's
``/series``. The viewer's overlay reads the record again (:func:`read_hindcast_window`).
"""

from __future__ import annotations

from typing import Any

from simcore.results.plain import json_safe
from simcore.spec.model_plain import case_from_model
from simcore.units import rpm_to_rad_s

from ...config import Settings
from ...hindcast import overlay_series, run_hindcast
from ...measured.limits import UploadLimits
from ...measured.options import parse_window
from ...measured.upload_pool import read_measurement
from ...schemas.hindcast import HindcastRequest
from .job import JobSpec, TaskOutcome
from .limits import StopWatch
from .outcomes import Channel, one_run_outcome

MEASURED_POINTS = 2000


def is_hindcast(spec: dict[str, Any]) -> bool:
    """Whether a simulation job's spec is a hindcast's."""
    return "measurement" in spec


def read_hindcast_window(req: HindcastRequest, limits: UploadLimits | None = None) -> Any:
    """The record's window, read under the upload limits (the API's capped pool where one
    is installed, else this process; ``limits`` default to the settings')."""
    m = req.measurement
    return read_measurement(
        m.data(), f"measurement.{m.format}", limits or Settings().upload_limits,
        map=tuple(m.map), sample_hz=m.sample_hz, header=m.header,
        window=parse_window(req.window), drop_empty=not m.map,
    )  # fmt: skip


def threshold_of(req: HindcastRequest) -> float | None:
    return None if req.stick_threshold_rpm is None else rpm_to_rad_s(req.stick_threshold_rpm)


def run_hindcast_job(job: JobSpec, channel: Channel | None, watch: StopWatch) -> TaskOutcome:
    req = HindcastRequest.model_validate(job.spec)
    series = read_hindcast_window(req)
    watch.check()
    h = run_hindcast(case_from_model(req.model, 1.0), series, warmup_s=req.warmup_s,
                     sample_hz=req.sample_hz, stick_threshold_rad_s=threshold_of(req),
                     method=req.method, stop=watch.flag)  # fmt: skip
    run, body = one_run_outcome(
        h.result, job=job, sample_hz=req.sample_hz, channel=channel, watch=watch
    )
    body["hindcast"] = json_safe(
        {**h.to_dict(), "source": series.source,
         "measured_series": overlay_series(series, req.warmup_s, MEASURED_POINTS)}
    )  # fmt: skip
    return TaskOutcome(job.job_id, ok=True, result=body, runs=[run])
