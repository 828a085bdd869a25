"""The worker side's entry for a whole job: plain inputs in, a plain outcome out.

:func:`run_job` is what every executor runs (a local process or a Dask worker), handed the
job, its channel and the kind's serial run (``SerialRun``: a top-level function of this
layer, named in the coordinator's table of kinds, :mod:`service.jobs.coordinate.kinds`;
this side never looks a kind up). It never raises: an exception becomes
``TaskOutcome.error``. It opens no database. Its archives are written by the task itself
when the job names an archive folder the worker shares with the API
(``JobSpec.archive_dir``, a local pool), else returned as bytes; the API process stores
the rest of what it returns (summary rows) and points them to the archives.
"""

from __future__ import annotations

import traceback
from collections.abc import Callable

from simcore import ParameterError

from .job import JobCancelled, JobSpec, TaskOutcome
from .limits import DeadlineExceeded, StopWatch, memory_error_message
from .outcomes import Channel

__all__ = ["Channel", "JobCancelled", "SerialRun", "run_job"]

# a job kind's run as one task: (job, its channel or None, its stop watch) -> its outcome
SerialRun = Callable[[JobSpec, Channel | None, StopWatch], TaskOutcome]


def run_job(
    job: JobSpec, channel: Channel | None = None, run: SerialRun | None = None
) -> TaskOutcome:
    """Run one job to its outcome with ``run`` (None: its kind is unknown to the table).
    Plain in, plain out; exceptions are recorded.

    The job is stopped (its outcome: cancelled, or failed naming the bound) once its channel
    says cancelled, once ``job.deadline_s`` has passed, or when it runs out of memory."""
    begin = getattr(channel, "begin", None)
    if begin is not None:
        begin()  # tells the executor this job now runs, and in which process
    if run is None:
        return TaskOutcome(job.job_id, ok=False, error=f"unknown job kind {job.kind!r}")
    watch = StopWatch(channel, job.deadline_s)
    try:
        with watch:
            return run(job, channel, watch)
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
