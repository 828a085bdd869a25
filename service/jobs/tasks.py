"""The worker side: top-level functions of plain inputs that return plain outputs.

:func:`run_job` is what every executor runs (a local process or a Dask worker). It never
raises: an exception becomes ``TaskOutcome.error``. It opens no database and writes no
file; the API process stores what it returns (summary rows and archive bytes).
"""

from __future__ import annotations

import traceback
from typing import Any, Protocol

from simcore import OutputOptions, ParameterError, simulate

from ..convert import case_of
from ..schemas.simulations import SimulationRequest
from .model import JobKind, JobSpec, RunOutcome, TaskOutcome, run_id_for
from .rows import clean, run_row


class Channel(Protocol):
    """How a running task reports progress and learns that it was cancelled."""

    def report(self, fraction: float) -> None: ...

    def cancelled(self) -> bool: ...


class JobCancelled(Exception):
    pass


def run_job(job: JobSpec, channel: Channel | None = None) -> TaskOutcome:
    """Run one job to its outcome. Plain in, plain out; exceptions are recorded."""
    try:
        if job.kind == JobKind.simulation.value:
            return _simulation(job)
        if job.kind == JobKind.optimisation.value:
            from .optimisation_task import run_optimisation

            return run_optimisation(job, channel)
        return TaskOutcome(job.job_id, ok=False, error=f"unknown job kind {job.kind!r}")
    except JobCancelled:
        return TaskOutcome(job.job_id, ok=False, cancelled=True, error="cancelled")
    except ParameterError as exc:
        return TaskOutcome(job.job_id, ok=False, error=f"bad parameter: {exc}")
    except Exception as exc:  # recorded, not raised: a job's failure is its outcome
        tb = traceback.format_exception_only(type(exc), exc)
        return TaskOutcome(job.job_id, ok=False, error="".join(tb).strip())


def archive_bytes(result: Any, run_id: str, epoch_ns: int) -> bytes | None:
    if result.series is None or len(result.series) == 0:
        return None
    from ..archive.writer import write_run_archive

    return write_run_archive(result, run_id=run_id, epoch_ns=epoch_ns)


def outcome_of_run(result: Any, *, job: JobSpec, cell_index: int, sample_hz: float) -> RunOutcome:
    run_id = run_id_for(job.job_id, cell_index)
    row = run_row(
        result, run_id=run_id, job_id=job.job_id, cell_index=cell_index, sample_hz=sample_hz
    )
    data = archive_bytes(result, run_id, job.epoch_ns) if sample_hz > 0 else None
    return RunOutcome(run_id=run_id, cell_index=cell_index, row=row, archive=data)


def _simulation(job: JobSpec) -> TaskOutcome:
    req = SimulationRequest.model_validate(job.spec)
    result = simulate(
        case_of(req), output=OutputOptions(sample_hz=req.sample_hz), method=req.method
    )
    run = outcome_of_run(result, job=job, cell_index=0, sample_hz=req.sample_hz)
    body = clean(result.to_dict())
    body["run_id"] = run.run_id
    return TaskOutcome(job.job_id, ok=True, result=body, runs=[run])
