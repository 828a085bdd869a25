"""POST /v1/estimates: a measurement of surface signals (its bytes in base64 and its column
map) and a model (an object or a calibrated model's name); the job's result is the
estimate's JSON (``stickslip estimate --json``)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, model_validator

from simcore.estimate import EstimateOptions
from simcore.units import rpm_to_rad_s

from .calibrations import MeasurementIn
from .common import CustomFormation, FieldError, Strict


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
    motor_line: tuple[float, float] | None = Field(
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
    series: bool = Field(False, description="the result holds the sampled estimate and its std")

    @model_validator(mode="after")
    def _decodes(self) -> EstimateRequest:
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
) -> EstimateOptions:
    """simcore's estimate options from the edge's units (r/min): the CLI's options and the
    job's request convert here, once."""
    return EstimateOptions(
        method=method,
        sensor_time_constant_s=sensor_time_constant_s,
        speed_noise_rad_s=None if speed_noise_rpm is None else rpm_to_rad_s(speed_noise_rpm),
        torque_noise_nm=torque_noise_nm,
        cutoff_hz=cutoff_hz,
        band_sigma=band_sigma,
        stick_threshold_rad_s=rpm_to_rad_s(stick_threshold_rpm),
    )
