"""POST /v1/estimates: a measurement of surface signals (its bytes in base64 and its column
map) and a model (an object or a calibrated model's name); the job's result is the
estimate's JSON (``stickslip estimate --json``)."""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from simcore.errors import ParameterError
from simcore.estimate import EstimateOptions
from simcore.spec.bounds import MAX_DRIVE_TORQUE_NM
from simcore.units import knm_to_nm, rpm_to_rad_s

from .calibrations import MeasurementIn
from .common import CustomFormation, FieldError, Strict

STATIC_TORQUE_HELP = (
    "the bit's static friction capacity mu_s WOB R_bit: a stop the estimate finds lasts while"
    " the string's torque at the bit stays within it (Karnopp's rule); default: not known, a"
    " stop ends where the smoothed speed leaves zero"
)
# field -> (largest value, unit, factor to N m): the static capacity in either unit
STATIC_TORQUE_FIELDS = {
    "static_torque_nm": (MAX_DRIVE_TORQUE_NM, "N m", 1.0),
    "static_torque_knm": (MAX_DRIVE_TORQUE_NM * 1e-3, "kN m", knm_to_nm(1.0)),
}


def static_torque_of(*, nm: float | None, knm: float | None) -> float | None:
    """The static capacity [N m] given in N m or kN m (at most one), checked against its
    bound in the unit it was given in.

    Raises:
        ParameterError: naming the field given (or both, when both are).
    """
    given = {f: v for f, v in (("static_torque_nm", nm), ("static_torque_knm", knm))
             if v is not None}  # fmt: skip
    if len(given) > 1:
        raise ParameterError("static_torque_knm", knm, "given alone, not with static_torque_nm")
    for field, value in given.items():
        top, unit, to_nm = STATIC_TORQUE_FIELDS[field]
        if not (math.isfinite(value) and 0 < value <= top):
            raise ParameterError(field, value, f"in (0, {top:g}]", unit)
        return value * to_nm
    return None


class EstimateRequest(Strict):
    """Estimate the bit's speed, torque on bit and twist of ``measurement`` from its surface
    signals (``top_speed`` and ``surface_torque`` in the map, or ``motor_line``)."""

    measurement: MeasurementIn
    model: dict[str, Any] | str = Field(
        description="the model {string, formation, drive, wob_n}, or a calibrated model's name"
    )
    window: str | None = Field(None, description="A:B [s], either end may be empty")
    method: Literal["auto", "kalman", "wave"] = Field(
        "auto", description="kalman (lumped chain), wave (distributed string), auto: by the string"
    )
    # a list, not a tuple: under strict validation a JSON body's [A, B] is no tuple, and
    # every motor line sent over HTTP was refused
    motor_line: Annotated[list[float], Field(min_length=2, max_length=2)] | None = Field(
        None, description="no surface torque recorded: T = A (B - w_top), [A N m s/rad, B rad/s]"
    )
    sensor_time_constant_s: float = Field(0.0, ge=0, le=60, description="sensors' filter [s]")
    speed_noise_rpm: float | None = Field(
        None, gt=0, le=1e4, description="default: from the record"
    )
    torque_noise_nm: float | None = Field(
        None, gt=0, le=1e7, description="default: from the record"
    )
    cutoff_hz: float | None = Field(None, gt=0, le=1e5, description="the wave inversion's cutoff")
    band_sigma: float = Field(2.0, gt=0, le=10)
    stick_threshold_rpm: float = Field(1.0, ge=0, le=1000)
    static_torque_nm: float | None = Field(
        None, gt=0, le=MAX_DRIVE_TORQUE_NM, description=STATIC_TORQUE_HELP + " [N m]"
    )
    static_torque_knm: float | None = Field(
        None, gt=0, le=MAX_DRIVE_TORQUE_NM * 1e-3,
        description="static_torque_nm in kN m (give one of the two)",
    )  # fmt: skip
    series: bool = Field(False, description="the result holds the sampled estimate and its std")

    @model_validator(mode="after")
    def _decodes(self) -> EstimateRequest:
        try:
            static_torque_of(nm=self.static_torque_nm, knm=self.static_torque_knm)
        except ParameterError as exc:  # both given (each alone is bounded by its Field)
            raise FieldError(exc.field, str(exc)) from None
        self.measurement.data()
        if isinstance(self.model, dict):
            _ = self.formation
        return self

    @property
    def formation(self) -> CustomFormation:
        """The model's formation (what :func:`service.jobs.coordinate.submit.accept` records)."""
        f = self.model.get("formation") if isinstance(self.model, dict) else None
        if not isinstance(f, dict):
            raise FieldError("model.formation", "model.formation must be an object")
        return CustomFormation.model_validate(f)


def estimate_options(
    *,
    method: str,
    sensor_time_constant_s: float,
    speed_noise_rpm: float | None,
    torque_noise_nm: float | None,
    cutoff_hz: float | None,
    band_sigma: float,
    stick_threshold_rpm: float,
    static_torque_nm: float | None = None,
    static_torque_knm: float | None = None,
) -> EstimateOptions:
    """simcore's estimate options from the edge's units (r/min, kN m or N m): the CLI's
    options and the job's request convert here, once.

    Raises:
        ParameterError: a static capacity out of its bound, or given in both units.
    """
    return EstimateOptions(
        method=method,
        sensor_time_constant_s=sensor_time_constant_s,
        speed_noise_rad_s=None if speed_noise_rpm is None else rpm_to_rad_s(speed_noise_rpm),
        torque_noise_nm=torque_noise_nm,
        cutoff_hz=cutoff_hz,
        band_sigma=band_sigma,
        stick_threshold_rad_s=rpm_to_rad_s(stick_threshold_rpm),
        static_torque_nm=static_torque_of(nm=static_torque_nm, knm=static_torque_knm),
    )
