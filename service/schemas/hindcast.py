"""POST /v1/simulations/hindcast: a model driven by an uploaded record's measured inputs.

The route takes the file's bytes as ``/v1/measurements/figures`` does (its Content-Type or
``format``, ``map``, ``window``) and stores this request as the job's spec: the file in
base64 (:class:`~service.schemas.calibrations.MeasurementIn`, as a calibration's), so that
any worker can run it, and the window closed to the span the route read, so that the job's
cost is known before it is queued. A hindcast is a simulation job (its result the run's
summary plus ``hindcast``); its run opens with the record in the viewer (an overlay).
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, model_validator

from .calibrations import MeasurementIn
from .common import CustomFormation, FieldError, Strict, check_model_names
from .inputs import ModelDict
from .simulations import MAX_DURATION_S, MAX_SAMPLE_HZ, MAX_SAMPLES

MAX_WARMUP_S = 600.0
DEFAULT_WARMUP_S = 3.0
DEFAULT_SAMPLE_HZ = 200.0  # the record's oscillation (a rig's ~3 Hz) drawn, not aliased


class HindcastRequest(Strict):
    """Simulate ``model`` driven by the WOB and (with an ``imposed_speed`` drive) the top
    speed of ``measurement`` over ``window``, after ``warmup_s`` with the inputs held."""

    model: ModelDict = Field(
        description="the model {string, formation, drive, wob_n}, as a calibration returns it;"
        " its drive kind imposed_speed replays the record's top speed, any drive its WOB"
    )
    measurement: MeasurementIn
    window: str | None = Field(
        None, max_length=100, description="A:B [s] of the record replayed; either end may be empty"
    )
    warmup_s: float = Field(
        DEFAULT_WARMUP_S,
        ge=0,
        le=MAX_WARMUP_S,
        description="simulated time before the record's first sample, its inputs held [s]",
    )
    sample_hz: float = Field(
        DEFAULT_SAMPLE_HZ, gt=0, le=MAX_SAMPLE_HZ, description="the run's archive rate [Hz]"
    )
    stick_threshold_rpm: float | None = Field(
        None,
        ge=0,
        le=1000,
        description="stuck below this speed [r/min], record and run alike; default: the "
        "record's own (3 x its bit speed's noise floor, at least 1 r/min)",
    )
    method: Literal["kernel", "reference"] | None = Field(
        None, description="integrator; default: the compiled kernel when available"
    )

    @model_validator(mode="after")
    def _checked(self) -> HindcastRequest:
        self.measurement.data()
        check_model_names(self.model)
        _ = self.formation
        span = self.window_span_s
        if span is not None:
            if self.warmup_s + span > MAX_DURATION_S:
                raise FieldError(
                    "window",
                    f"warmup_s + the window's length must be <= {MAX_DURATION_S:g} s",
                )
            if (self.warmup_s + span) * self.sample_hz > MAX_SAMPLES:
                raise FieldError(
                    "sample_hz",
                    f"sample_hz * (warmup_s + the window's length) must be <= {MAX_SAMPLES}"
                    " samples (the archive budget)",
                )
        return self

    @property
    def window_span_s(self) -> float | None:
        """The window's length [s], None while either end is open."""
        from ..measured.options import parse_window

        lo, hi = parse_window(self.window)
        for end in (lo, hi):
            if end is not None and not math.isfinite(end):
                raise FieldError("window", f"window = {self.window!r}: its ends must be finite")
        if lo is None or hi is None:
            return None
        if hi <= lo:
            raise FieldError("window", f"window = {self.window!r}: A must be less than B")
        return hi - lo

    @property
    def formation(self) -> CustomFormation:
        """The model's formation (what :func:`service.jobs.coordinate.submit.accept` records)."""
        f = self.model.get("formation")
        if not isinstance(f, dict):
            raise FieldError("model.formation", "model.formation must be an object")
        return CustomFormation.model_validate(f)
