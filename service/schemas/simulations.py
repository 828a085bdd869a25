"""POST /v1/simulations: the CLI's simulate options as JSON, defaulting to the paper's base case."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from simcore import presets
from simcore.spec.bounds import MAX_DRIVE_SPEED_RAD_S
from simcore.spec.bounds import MAX_DURATION_S as SIMCORE_MAX_DURATION_S
from simcore.units import rad_s_to_rpm

from .common import FieldError, FormationIn, SpeedGains, StringIn, core, take_model
from .drives import DriveIn, WobSchedule
from .inputs import ModelDict

# one duration limit for the CLI and the API (simcore's); what a job may cost is the
# budget of service.jobs.coordinate.cost (element steps, archived samples), named in its 422
MAX_DURATION_S = SIMCORE_MAX_DURATION_S
MAX_SAMPLE_HZ = 200.0
MAX_SAMPLES = 360_000
MODEL_PARTS = frozenset({"string", "formation", "torque_nm", "speed_rad_s", "speed_rpm", "wob_n",
                         "kp_nms_per_rad", "ki_nm_per_rad", "torque_limit_nm", "drive",
                         "wob_schedule"})  # fmt: skip  # duration_s * sample_hz: what one run's archive may hold


class SimulationRequest(SpeedGains):
    """One run. ``{}`` is the paper's base case (Wang et al. 2023, Table 1): the ``wang2023``
    string in ``wang2023_base`` rock, constant torque 9400 N m, WOB 97,347 N, 100 s from rest.
    A formation given without a string uses ``wang2023_case_study`` (the case-study bit)."""

    model: ModelDict | None = Field(
        None,
        description="a whole model {string, formation, drive, wob_n} as a calibration returns "
        "it (its `model`), instead of string, formation, the drive fields and wob_n",
    )
    string: StringIn | None = Field(
        None,
        description="a string preset name, or {kind: lumped, ...}, or {kind: geometry, ...};"
        " default: wang2023, or wang2023_case_study when a case-study formation is given",
    )
    formation: FormationIn = Field("wang2023_base", description="formation preset or custom")
    torque_nm: float | None = Field(
        None,
        **core("drive.torque_nm"),
        description="constant drive torque T_m [N m] (default 9400)",
    )
    speed_rad_s: float | None = Field(
        None,
        **core("drive.speed_rad_s"),
        description="speed set point of a PI-controlled drive [rad/s]",
    )
    speed_rpm: float | None = Field(
        None,
        gt=0,
        le=rad_s_to_rpm(MAX_DRIVE_SPEED_RAD_S),
        description="speed set point of a PI-controlled drive [r/min]",
    )
    drive: DriveIn | None = Field(
        None,
        description="the drive as {kind: constant_torque | speed_pi | imposed_speed | "
        "motor_line, ...its fields, schedule?: {times_s, values}}, instead of torque_nm, "
        "speed_rad_s, speed_rpm and the gains",
    )
    wob_n: float = Field(
        presets.BASE_WOB_N, **core("wob_n"), description="weight on bit W [N]; 0: off bottom"
    )
    wob_schedule: WobSchedule | None = Field(
        None,
        description="steps and ramps of the WOB in time, {times_s, values [N]}; wob_n holds "
        "until the first point, two points at one time are a step",
    )
    duration_s: float = Field(
        presets.BASE_DURATION_S,
        **core("duration_s", le=MAX_DURATION_S),
        description="simulated time [s]",
    )
    sample_hz: float = Field(
        50.0,
        **core("sample_hz", le=MAX_SAMPLE_HZ),
        description="archive sample rate [Hz]; 0 keeps no series",
    )
    method: Literal["kernel", "reference"] | None = Field(
        None, description="integrator; default: the compiled kernel when available"
    )

    @model_validator(mode="after")
    def _one_drive(self) -> SimulationRequest:
        if self.duration_s * self.sample_hz > MAX_SAMPLES:
            raise FieldError(
                "sample_hz",
                f"sample_hz * duration_s must be <= {MAX_SAMPLES} samples (the archive budget)",
            )
        if self.model is not None:
            return self._from_model()
        given = [
            n
            for n in ("drive", "torque_nm", "speed_rad_s", "speed_rpm")
            if getattr(self, n) is not None
        ]
        if len(given) > 1:
            raise FieldError(
                given[1], f"give one of drive, torque_nm, speed_rad_s, speed_rpm, not {given}"
            )
        if self.torque_nm is not None or self.drive is not None or not given:
            for gain in ("kp_nms_per_rad", "ki_nm_per_rad", "torque_limit_nm"):
                if getattr(self, gain) is not None:
                    where = " given as speed_rad_s or speed_rpm (in drive, give it there)"
                    raise FieldError(
                        gain, f"{gain} applies only to a speed-controlled drive{where}"
                    )
        return self

    def _from_model(self) -> SimulationRequest:
        take_model(self, MODEL_PARTS)
        return self
