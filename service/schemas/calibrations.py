"""POST /v1/calibrations: a measurement (its bytes in base64 and its column map), the
template model and what to fit; the job's result is the calibration's JSON."""

from __future__ import annotations

import base64
import binascii
from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from simcore.spec.friction_law import FRICTION_LAWS
from simcore.spec.options import SolverOptions
from simcore.studies.calibrate import CalibrationOptions
from simcore.studies.calibrate_params import FITTABLE
from simcore.units import rpm_to_rad_s

from .common import CustomFormation, FieldError, Name, Strict, check_model_names
from .inputs import ModelDict
from .measurements import Format

MAX_MEASUREMENT_BYTES = 32 * 1024 * 1024
FrictionLawName = Literal[tuple(FRICTION_LAWS)]  # type: ignore[valid-type]
REMOVED_WORKERS = (
    "not a field any more: a calibration job spreads its simulations over every worker of "
    "the service (STICKSLIP_WORKERS processes, or the Dask cluster's workers); remove it"
)


class MeasurementIn(Strict):
    format: Format = Field(description="the file's type")
    data_base64: str = Field(description="the file's bytes, base64", max_length=45_000_000)
    map: list[str] = Field(
        default_factory=list,
        max_length=16,
        description="signal=column:unit entries as `stickslip measure --map` (none for our MCAP)",
    )
    sample_hz: float | None = Field(None, gt=0, le=1e7, description="rate, without a time column")
    header: bool | None = Field(None, description="CSV: a header row (default: detect)")

    def data(self) -> bytes:
        try:
            raw = base64.b64decode(self.data_base64, validate=True)
        except (binascii.Error, ValueError):
            raise FieldError("measurement.data_base64", "not valid base64") from None
        if len(raw) > MAX_MEASUREMENT_BYTES:
            raise FieldError("measurement.data_base64", f"more than {MAX_MEASUREMENT_BYTES} bytes")
        return raw


class CalibrationRequest(Strict):
    """Fit ``fit`` of ``model`` to ``measurement`` on ``window``. The job records the
    template's formation (under its own name, as any job does); the fitted model's formation
    takes ``name`` and enters the formations table, with the fitted coefficients, when the
    model is first simulated (``POST /v1/simulations`` with ``"model"``)."""

    name: Name = Field(description="the calibrated model's name (and its formation's)")
    measurement: MeasurementIn
    window: str | None = Field(None, description="A:B [s], either end may be empty")
    model: ModelDict = Field(
        description="the template {string, formation, drive, wob_n}: structure, first guess "
        "and every value not fitted"
    )
    fit: list[str] = Field(
        min_length=1,
        max_length=16,
        description=f"parameters to fit, of: {', '.join(FITTABLE)}",
    )
    # a JSON list [lo, hi]: strict mode takes no list for a tuple
    bounds: dict[str, Annotated[list[float], Field(min_length=2, max_length=2)]] = Field(
        default_factory=dict, description="search range [lo, hi] per fitted parameter [SI]"
    )
    popsize: int = Field(10, ge=1, le=100)
    maxiter: int = Field(20, ge=0, le=1000)
    local_nfev: int = Field(20, ge=0, le=1000)
    seed: int = Field(0, ge=0, le=2**31)
    warmup_s: float = Field(6.0, ge=0, le=600)
    stick_threshold_rpm: float | None = Field(
        None, ge=0, le=1000, description="a fixed stick threshold (default: measure's rule)"
    )
    bit_torque_sensor: Literal["above_bit", "at_contact"] = "above_bit"
    friction_law: FrictionLawName | None = Field(  # type: ignore[valid-type]
        None,
        description="the bit's friction law in every run (default: the template "
        "formation's, lugre when it has bristles, else hybrid; simcore.spec.friction_law): "
        f"{'; '.join(f'{k}: {v.summary}' for k, v in FRICTION_LAWS.items())}. With lugre, "
        "bristle_stiffness and bristle_damping can be fitted; a template without "
        "formation.bristles starts from a first guess, said in the result's notes",
    )
    replay_inputs: bool = Field(
        False,
        description="drive every run with the measurement's WOB and, with an imposed_speed "
        "drive, its top speed (a hindcast: the drive leaves the fit; the bit speed's waveform "
        "correlation joins the verdict's figures)",
    )
    bootstrap_windows: int = Field(
        0,
        ge=0,
        le=64,
        description="also repeat the fit on this many contiguous windows of the record, for "
        "each value's `window_std` (batch means; 0: the curvature's std only; else >= 2)",
    )

    @model_validator(mode="before")
    @classmethod
    def _no_workers(cls, data: Any) -> Any:
        if isinstance(data, dict) and "workers" in data:
            raise FieldError("workers", REMOVED_WORKERS)
        return data

    @classmethod
    def of_stored(cls, spec: dict[str, Any]) -> CalibrationRequest:
        """The request of a stored job; a job accepted while requests had ``workers``
        (always stored, with its default) runs as any other."""
        return cls.model_validate({k: v for k, v in spec.items() if k != "workers"})

    @model_validator(mode="after")
    def _windows(self) -> CalibrationRequest:
        if self.bootstrap_windows == 1:
            raise FieldError("bootstrap_windows", "0 or at least 2 windows")
        return self

    @model_validator(mode="after")
    def _decodes(self) -> CalibrationRequest:
        self.measurement.data()
        check_model_names(self.model)
        _ = self.formation
        return self

    @property
    def bound_pairs(self) -> dict[str, tuple[float, float]]:
        """``bounds`` as simcore takes them, ``{name: (lo, hi)}``."""
        return {k: (v[0], v[1]) for k, v in self.bounds.items()}

    @property
    def formation(self) -> CustomFormation:
        """The template's formation (what :func:`service.jobs.coordinate.submit.accept` records)."""
        f = self.model.get("formation")
        if not isinstance(f, dict):
            raise FieldError("model.formation", "model.formation must be an object")
        return CustomFormation.model_validate(f)


def calibration_options(
    *, stick_threshold_rpm: float | None, friction_law: str | None = None, **settings: Any
) -> CalibrationOptions:
    """The core's options from a request's or the CLI's settings: the one conversion of the
    stick threshold from r/min (None: the record's own, measure's rule), the friction law
    into the runs' solver options."""
    threshold = None if stick_threshold_rpm is None else rpm_to_rad_s(stick_threshold_rpm)
    solver = SolverOptions(friction=friction_law)  # type: ignore[arg-type]
    return CalibrationOptions(stick_threshold_rad_s=threshold, solver=solver, **settings)
