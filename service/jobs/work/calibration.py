"""The calibration job: read the measurement, calibrate, archive the best fit.

The measurement travels in the job's spec (base64) so that any process can run it; it is
read from a temporary copy. Progress is the calibration's own (generations and local
steps). The best fit's run (warm-up and the compared window, at the measurement's rate) is
the job's run 0 with its archive; the result holds the fitted model, uncertainties and the
comparison.

A calibration is fanned out (``run_fanned_calibration`` of
:mod:`service.jobs.coordinate.fanned`, above this layer): simcore's ``calibrate`` runs in
the API process with a ``map_fn`` that spreads every batch of simulations over the workers
(a generation, a Jacobian, a local step, the bootstrap windows, the best fit's run), so that
process only reads the measurement, fits the linear stage and keeps the search's books;
the best fit's archive is encoded where that run ran (:class:`ArchiveBest`). Both it and
:func:`run_calibration` (the same job as one task on one worker, its simulations in turn)
are built of :func:`calibrate_job` and :func:`calibration_outcome`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any, cast

from simcore.results.plain import json_safe
from simcore.results.result import SimulationResult
from simcore.spec.model_plain import case_from_model, model_to_dict
from simcore.studies.calibrate import Calibration, calibrate

from ...config import Settings
from ...measured.limits import UploadLimits
from ...measured.options import parse_window
from ...measured.upload_pool import read_measurement
from ...schemas.calibrations import CalibrationRequest, calibration_options
from .chunks import chunk_should_stop, keep_run
from .job import JobCancelled, JobSpec, RunOutcome, TaskOutcome
from .limits import StopWatch
from .outcomes import Channel, outcome_of_run, raise_if_cancelled
from .phases import ARCHIVED, SIMULATED, Phase, share


def read_window(req: CalibrationRequest, limits: UploadLimits | None = None) -> Any:
    """The measurement's window, read under the upload limits: in the API's upload pool
    where this runs in the API process (a fanned-out calibration's coordinator), else here
    (a job worker, capped itself); ``limits`` default to the settings' (the environment)."""
    m = req.measurement
    return read_measurement(
        m.data(), f"measurement.{m.format}", limits or Settings().upload_limits,
        map=tuple(m.map), sample_hz=m.sample_hz, header=m.header,
        window=parse_window(req.window), drop_empty=not m.map,
    )  # fmt: skip


@dataclass(frozen=True)
class ArchiveBest:
    """The best fit's run as the job's run 0 with its archive, made where the run ran (a
    top-level object: it travels to the worker with the run's task)."""

    job: JobSpec

    def __call__(self, best: SimulationResult) -> RunOutcome:
        run = outcome_of_run(best, job=self.job, cell_index=0,
                             sample_hz=best.output_options.sample_hz,
                             should_stop=chunk_should_stop())  # fmt: skip
        return keep_run(run)


def calibrate_job(
    job: JobSpec, progress: Callable[[float], None], map_fn: Any, archived: JobSpec
) -> tuple[CalibrationRequest, Any, Calibration]:
    """The calibration of ``job``; its best fit archived as a run of ``archived`` (the job
    without its spec: the measurement's bytes need not travel with that run)."""
    req = CalibrationRequest.of_stored(job.spec)
    series = read_window(req)
    options = calibration_options(
        popsize=req.popsize,
        maxiter=req.maxiter,
        local_nfev=req.local_nfev,
        seed=req.seed,
        warmup_s=req.warmup_s,
        stick_threshold_rpm=req.stick_threshold_rpm,
        bit_torque_sensor=req.bit_torque_sensor,
        friction_law=req.friction_law,
        bootstrap_windows=req.bootstrap_windows,
        replay_inputs=req.replay_inputs,
    )
    cal = calibrate(case_from_model(req.model, 1.0), series, fit=req.fit, bounds=req.bound_pairs,
                    options=options, map_fn=map_fn, progress=progress,
                    keep_best=ArchiveBest(archived))  # fmt: skip
    return req, series, cal


def calibration_outcome(
    job: JobSpec, req: CalibrationRequest, series: Any, cal: Calibration, runs: list[RunOutcome],
    **extra: object,
) -> TaskOutcome:  # fmt: skip
    body = json_safe(cal.to_dict())
    named = replace(cal.portable, formation=replace(cal.portable.formation, name=req.name))
    body["model"] = model_to_dict(named)
    body["name"] = req.name
    body["run_id"] = runs[0].run_id
    body["source"] = series.source
    body.update(extra)
    return TaskOutcome(job.job_id, ok=True, result=body, runs=runs)


def run_calibration(job: JobSpec, channel: Channel | None, watch: StopWatch) -> TaskOutcome:
    """The calibration as one task (its simulations in turn, in this process)."""

    def progress(fraction: float) -> None:
        raise_if_cancelled(channel)
        if channel is not None:
            channel.report(share(fraction, 0.0, SIMULATED))  # fitting: simulations

    # the archive is written where the job names a folder this worker shares (a local pool)
    req, series, cal = calibrate_job(job, progress, map, replace(job, spec={}))
    raise_if_cancelled(channel)
    if channel is not None:
        channel.report(ARCHIVED, Phase.archiving)  # the archive was encoded with its run
    # ArchiveBest's run, made outside a chunk: with its archive's bytes
    return calibration_outcome(job, req, series, cal, [cast(RunOutcome, cal.kept)])


__all__ = ["ArchiveBest", "JobCancelled", "calibrate_job", "calibration_outcome", "run_calibration"]
