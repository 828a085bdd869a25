"""The optimisation as one task on one worker: simcore.optimise with progress and
cancellation, every cell archived in turn; and the row of each of its cells."""

from __future__ import annotations

from typing import Any

from simcore import OptimisationRequest as CoreRequest
from simcore import OutputOptions, SweepCell, model_version, run_request
from simcore.results.plain import json_safe

from ...convert import optimisation_of
from ...schemas.optimisations import OptimisationRequest
from .job import JobSpec, TaskOutcome, run_id_for
from .limits import StopWatch
from .outcomes import outcome_of_run
from .phases import ARCHIVED, SIMULATED, Phase, share


def cell_row(
    job: JobSpec, index: int, cell: SweepCell, run_id: str | None, request: CoreRequest
) -> dict[str, Any]:
    d = json_safe(cell.to_dict())
    torque = cell.control == "torque"
    return {
        "job_id": job.job_id,
        "cell_index": index,
        "run_id": run_id,
        "status": cell.status.value,
        "formation": request.template.formation.name,
        "drive_kind": request.template.drive.kind,
        "torque_nm": cell.value if torque else None,
        "speed_rad_s": None if torque else cell.value,
        "wob_n": cell.wob_n,
        "regime": cell.regime,
        "stick_slip": cell.regime != "smooth",
        "robust": cell.robust,
        "rop_mean_m_per_h": d["rop_mean_m_per_h"],
        "ssi": d["ssi"],
        "settled": bool(cell.settled),
        "model_version": model_version(),
        "string_key": request.template.string.content_key(),
        "string_name": request.template.string.name,
        "cell": d,
    }


def run_optimisation(job: JobSpec, channel: Any, watch: StopWatch) -> TaskOutcome:
    req = OptimisationRequest.model_validate(job.spec)
    request = optimisation_of(req)

    def progress(done: int, total: int) -> None:
        watch.check()  # between cells: a cancel or the deadline ends the sweep here
        if channel is not None:
            channel.report(share(done / max(total, 1), 0.0, SIMULATED), Phase.simulating)

    watch.check()
    # one process per job: the executor already spreads jobs over the workers
    result = run_request(
        request,
        output=OutputOptions(sample_hz=req.sample_hz),
        method=req.method,
        workers=1,
        progress=progress,
    )
    runs = []
    total = len(result.cell_results)
    for i, r in enumerate(result.cell_results):
        watch.check()  # archiving every cell takes a while too
        runs.append(
            outcome_of_run(
                r, job=job, cell_index=i, sample_hz=req.sample_hz, should_stop=watch.should_stop
            )
        )
        if channel is not None:  # the archives are the last part of the work: show it
            channel.report(share((i + 1) / total, SIMULATED, ARCHIVED), Phase.archiving)
    cells = [
        cell_row(job, i, c, run_id_for(job.job_id, i) if i < len(runs) else None, request)
        for i, c in enumerate(result.cells)
    ]
    body = json_safe(result.to_dict())
    body["run_ids"] = [r.run_id for r in runs]
    return TaskOutcome(job.job_id, ok=True, result=body, runs=runs, cells=cells)
