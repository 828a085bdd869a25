"""Measurement resources: the figures, quality and rig activities of an uploaded log."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

from simcore.results.activities import KINDS

Format = Literal["csv", "las", "parquet", "mat", "mcap"]
ActivityKind = Literal[KINDS]  # type: ignore[valid-type]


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


class Quality(BaseModel):
    """What reading the file found and did, each count in rows."""

    rows_read: int
    rows_without_time: int = Field(description="dropped: no time to place them at")
    missing: dict[str, int] = Field(
        description="per signal: null sentinels, empty cells, NaN (missing, never data)"
    )
    repeated_timestamps: int = Field(description="rows dropped: their time was read before")
    out_of_order: int = Field(description="steps backwards in time in the file (rows sorted)")
    gaps: int = Field(description="steps longer than 1.5 times the median step")
    longest_gap_s: float
    gap_total_s: float
    sample_hz: float = Field(description="1 / median step")
    nulls: list[float] = Field(description="values taken for missing, in the file's units")


class ActivityBasis(BaseModel):
    """The channel each fact was read from; null: the log cannot tell."""

    rotating: str | None
    on_bottom: str | None
    circulating: str | None


class ActivityTotal(BaseModel):
    intervals: int
    duration_s: float
    share: float = Field(description="of the log's span")


class ActivityOut(BaseModel):
    kind: ActivityKind
    start_s: float
    end_s: float
    duration_s: float
    samples: int
    top_speed_mean_rad_s: float | None
    surface_torque_mean_nm: float | None
    torque_index_mean: float | None = Field(
        description="surface-torque index (T_max - T_min) / T_mean over the rolling window"
    )
    torque_index_max: float | None
    speed_ssi_mean: float | None
    speed_ssi_max: float | None
    figures: MeasuredFiguresOut | None = Field(
        description="stick-slip figures of a drilling interval (rotating, when on bottom "
        "cannot be told)"
    )


class MeasurementOut(MeasuredFiguresOut):
    """The log's figures (over its longest stretch without a gap), and its report."""

    quality: Quality
    activity_basis: ActivityBasis
    severity_window_s: float
    activity_totals: dict[str, ActivityTotal]
    activities: list[ActivityOut]
