"""Request schemas -> simcore's frozen dataclasses. Pydantic stays at the edge.

Used twice with the same input: by the API when a job is accepted (so a ParameterError is
a 422 before anything is queued) and by the worker task that runs it.
"""

from __future__ import annotations

from typing import Any

from simcore import (
    ConstantTorqueDrive,
    DrillString,
    Formation,
    Grid,
    Limits,
    ParameterError,
    SimulationCase,
    SpeedControlledDrive,
    presets,
)
from simcore import OptimisationRequest as CoreRequest
from simcore.spec.drive import Drive, grid_drive
from simcore.spec.model_plain import case_from_model, drive_from_dict
from simcore.spec.plain import formation_from_dict, string_from_dict
from simcore.spec.presets import case_study_of
from simcore.spec.schedule import for_field

from .schemas.common import CustomFormation, GeometryString, LumpedString, SectionsString
from .schemas.drives import drive_plain
from .schemas.optimisations import OptimisationRequest
from .schemas.simulations import SimulationRequest


def formation_of(spec: str | CustomFormation) -> Formation:
    if isinstance(spec, str):
        return presets.formation_preset(spec)
    # a curve or gamma left out is absent, not null (the core's default curve applies)
    absent = {k for k in ("curve", "stribeck_gamma_s_per_rad") if getattr(spec, k) is None}
    return formation_from_dict(spec.model_dump(exclude=absent))


def formation_name(spec: str | CustomFormation) -> str:
    return spec if isinstance(spec, str) else spec.name


def string_of(
    spec: str | LumpedString | GeometryString | SectionsString | None, formation: str
) -> DrillString:
    """The request's string; lumped and geometric ones go through :mod:`simcore.spec`, the
    same conversion the CLI's ``--string-json`` uses."""
    if spec is None:
        return presets.string_preset(presets.default_string_for(formation))
    if isinstance(spec, str):
        return presets.string_preset(spec)
    if isinstance(spec, SectionsString):
        return string_from_dict({"geometry": spec.plain()})
    return string_from_dict({spec.kind: spec.model_dump(exclude={"kind"})})


def drive_of(req: SimulationRequest) -> Drive:
    if req.drive is not None:
        return drive_from_dict(drive_plain(req.drive))
    if req.speed_rad_s is None and req.speed_rpm is None:
        return ConstantTorqueDrive(req.torque_nm or presets.BASE_TORQUE_NM)
    gains = {
        k: v
        for k, v in (
            ("kp_nms_per_rad", req.kp_nms_per_rad),
            ("ki_nm_per_rad", req.ki_nm_per_rad),
            ("torque_limit_nm", req.torque_limit_nm),
        )
        if v is not None
    }
    if req.speed_rpm is not None:
        return SpeedControlledDrive.from_rpm(req.speed_rpm, **gains)
    return SpeedControlledDrive(speed_rad_s=req.speed_rad_s, **gains)  # type: ignore[arg-type]


def case_of(req: SimulationRequest) -> SimulationCase:
    """Raises simcore.ParameterError naming the field when the physics refuses a value."""
    if req.model is not None:
        return case_from_model(req.model, req.duration_s)
    name = formation_name(req.formation)
    return SimulationCase(
        string=string_of(req.string, name),
        formation=formation_of(req.formation),
        drive=drive_of(req),
        wob_n=req.wob_n,
        duration_s=req.duration_s,
        wob_schedule=None
        if req.wob_schedule is None
        else for_field("wob_n", req.wob_schedule.model_dump()),
    )


def optimisation_of(req: OptimisationRequest) -> CoreRequest:
    """The simcore request; grids left out default to the paper's case study.

    Raises:
        ParameterError: a value the physics refuses, a model by name (resolve it first:
            :func:`service.db.models.with_stored_model`), a speed grid on a torque-driven model.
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
