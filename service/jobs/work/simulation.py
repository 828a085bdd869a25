"""The simulation as one task: one run, archived when sampled (a hindcast, a run driven by
a record's inputs, is a simulation job too: :mod:`.hindcast`)."""

from __future__ import annotations

from simcore import OutputOptions, simulate

from ...convert import case_of
from ...schemas.simulations import SimulationRequest
from .hindcast import is_hindcast, run_hindcast_job
from .job import JobSpec, TaskOutcome
from .limits import StopWatch
from .outcomes import Channel, one_run_outcome


def run_simulation(job: JobSpec, channel: Channel | None, watch: StopWatch) -> TaskOutcome:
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
    run, body = one_run_outcome(
        result, job=job, sample_hz=req.sample_hz, channel=channel, watch=watch
    )
    return TaskOutcome(job.job_id, ok=True, result=body, runs=[run])
