"""Measurement resources: the figures of an uploaded measured run."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

Format = Literal["csv", "parquet", "mat", "mcap"]


class SignalLevels(BaseModel):
    mean: float | None
    min: float | None
    max: float | None


class BitFigures(BaseModel):
    """The bit's figures, by the definitions of a simulated run's summary."""

    regime: Literal["stuck", "stick_slip", "smooth"]
    first_slip_s: float | None
    stick_slip_ended_s: float | None
    bit_speed_mean_rad_s: float | None
    bit_speed_max_rad_s: float | None
    ssi: float | None
    stick_fraction: float | None = Field(description="time below the stick threshold")
    period_s: float | None = Field(
        description="the oscillation's time per cycle, when the regime is stick_slip"
    )
    drive_bit_lag_rad: float | None = Field(description="unknown for a measurement: null")
    rop_mean_m_per_h: float | None
    rop_peak_m_per_h: float | None
    settled_window_s: list[float | None]
    n_events: int
    settled: bool
    stick_threshold_rad_s: float
    oscillation_period_s: float | None
    cycles: int | None = Field(None, description="peak-to-peak cycles of the bit speed")
    cycles_stuck: int | None = Field(None, description="of those, the cycles holding a stick")
    noise_floor_rad_s: float | None = Field(None, description="the bit speed's noise floor")
    stick_threshold_rule: str | None = Field(
        None, description="fixed (given), noise (3 x noise floor) or floor (1 r/min)"
    )


class MeasuredFiguresOut(BaseModel):
    source: str
    window_s: list[float]
    signals: list[str]
    stick_threshold_rad_s: float
    stick_threshold_rule: str = Field(
        description="fixed (given), noise (3 x noise floor) or floor (1 r/min)"
    )
    noise_floor_rad_s: float | None = Field(
        description="the noise floor of the bit speed (else the top speed), null without one"
    )
    bit: BitFigures | None = Field(description="null without a bit speed (surface-only)")
    oscillation_period_s: float | None = Field(
        description="dominant period, also of an oscillation that never sticks"
    )
    period_signal: str | None
    cycles: int | None = Field(description="peak-to-peak cycles of the period signal")
    levels: dict[str, SignalLevels] = Field(description="per signal (SI, unit in the key)")
