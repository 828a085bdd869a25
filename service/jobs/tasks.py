"""The worker side: top-level functions of plain inputs that return plain outputs.

:func:`run_job` is what every executor runs (a local process or a Dask worker). It never
raises: an exception becomes ``TaskOutcome.error``. It opens no database. Its archives are
written by the task itself when the job names an archive folder the worker shares with
the API (``JobSpec.archive_dir``, a local pool), else returned as bytes; the API process
stores the rest of what it returns (summary rows) and points them to the archives.
"""

from __future__ import annotations

import traceback

from simcore import OutputOptions, ParameterError, simulate
from simcore.results.plain import json_safe

from ..convert import case_of
from ..schemas.simulations import SimulationRequest
from .limits import DeadlineExceeded, StopWatch, memory_error_message
from .model import JobCancelled, JobKind, JobSpec, TaskOutcome
from .optimisation_task import run_optimisation
from .outcomes import Channel, outcome_of_run
from .phases import ARCHIVED, SIMULATED, Phase, share

__all__ = ["Channel", "JobCancelled", "run_job"]


def run_job(job: JobSpec, channel: Channel | None = None) -> TaskOutcome:
    """Run one job to its outcome. Plain in, plain out; exceptions are recorded.

    The job is stopped (its outcome: cancelled, or failed naming the bound) once its channel
    says cancelled, once ``job.deadline_s`` has passed, or when it runs out of memory."""
    begin = getattr(channel, "begin", None)
    if begin is not None:
        begin()  # tells the executor this job now runs, and in which process
    watch = StopWatch(channel, job.deadline_s)
    try:
        with watch:
            if job.kind == JobKind.simulation.value:
                return _simulation(job, channel, watch)
            if job.kind == JobKind.optimisation.value:
                return run_optimisation(job, channel, watch)
            if job.kind == JobKind.calibration.value:
                from .calibration_task import run_calibration

                return run_calibration(job, channel)
            if job.kind == JobKind.estimate.value:
                from .estimate_task import run_estimate

                return run_estimate(job, channel)
            return TaskOutcome(job.job_id, ok=False, error=f"unknown job kind {job.kind!r}")
    except JobCancelled:
        if watch.expired:  # the archive writer saw the flag the deadline raised
            return TaskOutcome(
                job.job_id, ok=False, error=str(DeadlineExceeded(job.deadline_s or 0))
            )
        return TaskOutcome(job.job_id, ok=False, cancelled=True, error="cancelled")
    except DeadlineExceeded as exc:
        return TaskOutcome(job.job_id, ok=False, error=str(exc))
    except MemoryError:
        return TaskOutcome(job.job_id, ok=False, error=memory_error_message())
    except ParameterError as exc:
        return TaskOutcome(job.job_id, ok=False, error=f"bad parameter: {exc}")
    except Exception as exc:  # recorded, not raised: a job's failure is its outcome
        tb = traceback.format_exception_only(type(exc), exc)
        return TaskOutcome(job.job_id, ok=False, error="".join(tb).strip())


def _simulation(job: JobSpec, channel: Channel | None, watch: StopWatch) -> TaskOutcome:
    from .hindcast_task import is_hindcast, run_hindcast_job

    if is_hindcast(job.spec):  # driven by a record's inputs (POST /v1/simulations/hindcast)
        return run_hindcast_job(job, channel, watch)
    req = SimulationRequest.model_validate(job.spec)
    watch.check()
    # the compiled loop reads the watch's flag: a cancel or the deadline stops it mid-run
    result = simulate(
        case_of(req),
        output=OutputOptions(sample_hz=req.sample_hz),
        method=req.method,
        stop=watch.flag,
    )
    watch.check()
    if channel is not None:
        channel.report(SIMULATED, Phase.archiving)

    def archived(fraction: float) -> None:
        if channel is not None:
            channel.report(share(fraction, SIMULATED, ARCHIVED), Phase.archiving)

    run = outcome_of_run(
        result, job=job, cell_index=0, sample_hz=req.sample_hz, should_stop=watch.should_stop,
        progress=archived,
    )  # fmt: skip
    watch.check()
    body = json_safe(result.to_dict())
    body["run_id"] = run.run_id
    return TaskOutcome(job.job_id, ok=True, result=body, runs=[run])
