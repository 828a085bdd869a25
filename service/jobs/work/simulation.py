"""The simulation as one task: one run, archived when sampled (a hindcast, a run driven by
a record's inputs, is a simulation job too: :mod:`.hindcast`)."""

from __future__ import annotations

from simcore import OutputOptions, simulate
from simcore.results.plain import json_safe

from ...convert import case_of
from ...schemas.simulations import SimulationRequest
from .hindcast import is_hindcast, run_hindcast_job
from .job import JobSpec, TaskOutcome
from .limits import StopWatch
from .outcomes import Channel, outcome_of_run
from .phases import ARCHIVED, SIMULATED, Phase, share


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
