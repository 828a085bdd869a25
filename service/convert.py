"""Request schemas -> simcore's frozen dataclasses. Pydantic stays at the edge.

Used twice with the same input: by the API when a job is accepted (so a ParameterError is
a 422 before anything is queued) and by the worker task that runs it.
"""

from __future__ import annotations

from simcore import (
    Bit,
    ConstantTorqueDrive,
    DrillString,
    Formation,
    RopParameters,
    Section,
    SimulationCase,
    SpeedControlledDrive,
    from_geometry,
    presets,
)

from .schemas.common import CustomFormation, GeometryString, LumpedString
from .schemas.simulations import SimulationRequest


def formation_of(spec: str | CustomFormation) -> Formation:
    if isinstance(spec, str):
        return presets.formation_preset(spec)
    rop = RopParameters(**spec.rop.model_dump()) if spec.rop else None
    return Formation(
        spec.name,
        mu_c=spec.mu_c,
        mu_s=spec.mu_s,
        stribeck_gamma_s_per_rad=spec.stribeck_gamma_s_per_rad,
        rop=rop,
    )


def formation_name(spec: str | CustomFormation) -> str:
    return spec if isinstance(spec, str) else spec.name


def string_of(spec: str | LumpedString | GeometryString | None, formation: str) -> DrillString:
    if spec is None:
        return presets.string_preset(presets.default_string_for(formation))
    if isinstance(spec, str):
        return presets.string_preset(spec)
    if isinstance(spec, LumpedString):
        return DrillString.from_lumped(
            drive_inertia_kg_m2=spec.drive_inertia_kg_m2,
            pipe_inertia_kg_m2=spec.pipe_inertia_kg_m2,
            collar_inertia_kg_m2=spec.collar_inertia_kg_m2,
            bit_inertia_kg_m2=spec.bit_inertia_kg_m2,
            stiffness_nm_per_rad=spec.stiffness_nm_per_rad,
            damping_nms_per_rad=spec.damping_nms_per_rad,
            drive_damping_nms_per_rad=spec.drive_damping_nms_per_rad,
            bit=Bit(radius_m=spec.bit_radius_m, damping_nms_per_rad=spec.bit_damping_nms_per_rad),
            name=spec.name,
        )
    return from_geometry(
        pipe=Section(**spec.pipe.model_dump(), label="string.pipe"),
        collar=Section(**spec.collar.model_dump(), label="string.collar"),
        drive_inertia_kg_m2=spec.drive_inertia_kg_m2,
        bit_inertia_kg_m2=spec.bit_inertia_kg_m2,
        bit=Bit(radius_m=spec.bit_radius_m, damping_nms_per_rad=spec.bit_damping_nms_per_rad),
        drive_damping_nms_per_rad=spec.drive_damping_nms_per_rad,
        damping_per_stiffness_s=spec.damping_per_stiffness_s,
        name=spec.name,
    )


def drive_of(req: SimulationRequest) -> ConstantTorqueDrive | SpeedControlledDrive:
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
    name = formation_name(req.formation)
    return SimulationCase(
        string=string_of(req.string, name),
        formation=formation_of(req.formation),
        drive=drive_of(req),
        wob_n=req.wob_n,
        duration_s=req.duration_s,
    )
