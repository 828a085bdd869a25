"""The optimisation task (runs in a worker): simcore.optimise with progress and cancellation."""

from __future__ import annotations

from typing import Any

from simcore import (
    Grid,
    Limits,
    OutputOptions,
    ParameterError,
    SimulationCase,
    SweepCell,
    model_version,
    run_request,
)
from simcore import OptimisationRequest as CoreRequest
from simcore.results.plain import json_safe
from simcore.spec.drive import grid_drive
from simcore.spec.model_plain import case_from_model
from simcore.spec.presets import case_study_of

from ..convert import formation_name, formation_of, string_of
from ..schemas.optimisations import OptimisationRequest
from .limits import StopWatch
from .model import JobSpec, TaskOutcome, run_id_for
from .outcomes import outcome_of_run
from .phases import ARCHIVED, SIMULATED, Phase, share


def build_request(req: OptimisationRequest) -> CoreRequest:
    """The simcore request; grids left out default to the paper's case study.

    Raises:
        ParameterError: a value the physics refuses, a model by name (resolve it first:
            :func:`service.models.with_stored_model`), a speed grid on a torque-driven model.
    """
    if isinstance(req.model, str):
        raise ParameterError("model", req.model, "resolved to the stored model before running")
    name = formation_name(req.formation)
    paper = None if req.model is not None else case_study_of(name)
    torques = req.torque_nm
    speeds = req.speed_rad_s
    wobs = req.wob_n or (list(paper.grid.wobs_n) if paper else None)
    if torques is None and speeds is None and paper is not None:
        torques = list(paper.grid.values)
    current = None
    cur_value = req.current_torque_nm if speeds is None else req.current_speed_rad_s
    values: tuple[float, ...] = tuple(speeds if speeds is not None else torques or ())
    if cur_value is not None or req.current_wob_n is not None:
        current = (cur_value if cur_value is not None else min(values or (1.0,)),
                   req.current_wob_n if req.current_wob_n is not None else max(wobs or [1.0]))  # fmt: skip
    model = None if req.model is None else case_from_model(req.model, req.duration_s)
    # the schema let through only the parameters the drive of drive_kind takes
    params: dict[str, Any] = {k: getattr(req, k) for k in ("kp_nms_per_rad", "ki_nm_per_rad",
                              "torque_limit_nm", "stall_torque_nm") if getattr(req, k) is not None}  # fmt: skip
    drive = grid_drive("speed" if speeds is not None else "torque", values[0],
                       kind=req.drive_kind, like=model.drive if model else None, **params)  # fmt: skip
    string_default = req.string if req.string is not None else "wang2023_case_study"
    grid = Grid(values, tuple(wobs or ()))
    template = SimulationCase(
        string=model.string if model is not None else string_of(string_default, name),
        formation=model.formation if model is not None else formation_of(req.formation),
        drive=drive,
        wob_n=grid.wobs_n[0],
        duration_s=req.duration_s,
    )
    return CoreRequest(
        template=template,
        grid=grid,
        strategy=req.strategy,
        target_rop_m_per_h=req.target_rop_m_per_h,
        current=current,
        limits=Limits(**req.limits.model_dump()),
        safety_margin=req.safety_margin,
        robust_only=req.robust_only,
    )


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
    request = build_request(req)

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
