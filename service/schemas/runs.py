"""Run resources: one stored simulation (a single run or a grid cell of an optimisation)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field


class RunOut(BaseModel):
    id: str
    kind: Literal["simulation", "stream"] = Field(
        "simulation",
        description="a job's simulation, or a live stream's estimate (its job_id"
        " is the stream's id; its figures are those of the estimated bit speed)",
    )
    job_id: str
    cell_index: int = Field(description="0 for a single run; the grid cell for an optimisation")
    status: str = Field(description="integration status (success, max_steps, ...)")
    message: str | None
    regime: Literal["stuck", "stick_slip", "smooth"]
    first_slip_s: float | None
    stick_slip_ended_s: float | None
    bit_speed_mean_rad_s: float | None
    bit_speed_max_rad_s: float | None
    ssi: float | None = Field(description="stick-slip severity index (w_max - w_min) / (2 w_mean)")
    stick_fraction: float | None
    period_s: float | None = Field(
        description="the oscillation's time per cycle when the regime is stick_slip"
    )
    drive_bit_lag_rad: float | None
    rop_mean_m_per_h: float | None
    rop_peak_m_per_h: float | None
    settled_window_s: list[float | None]
    n_events: int | None
    settled: bool | None = Field(
        description="false when the run ended too soon to trust its regime (a stick-slip"
        " verdict without a sustained cycle in the settled window); null for runs stored"
        " before this was recorded"
    )
    stick_threshold_rad_s: float | None = Field(
        None, description="the bit counts as stuck below this speed (null for older runs)"
    )
    stick_threshold_rule: str | None = Field(
        None, description="fixed (given), noise (3 x noise floor) or floor (1 r/min)"
    )
    noise_floor_rad_s: float | None = Field(None, description="the sampled bit speed's")
    oscillation_period_s: float | None = Field(
        None, description="the bit speed's time per cycle, also when it never sticks"
    )
    cycles: int | None = Field(None, description="peak-to-peak cycles in the settled window")
    cycles_stuck: int | None = Field(None, description="of those, the cycles holding a stick")
    drive_kind: str
    torque_nm: float | None
    speed_rad_s: float | None
    wob_n: float
    duration_s: float
    sample_hz: float
    initial_state: str | None
    formation: str
    string: str
    drive: dict[str, Any]
    model_version: str
    mcap_url: str | None = Field(description="the archive, or null for a run kept without series")
    archive_bytes: int | None
    viewer_url: str | None = Field(
        description="opens the run in Lichtblick with its layout (a redirect to the viewer the"
        " service ships at /viewer/, or STICKSLIP_VIEWER_URL's); null without an archive"
    )


class RunDetail(RunOut):
    result: dict[str, Any] = Field(description="the run in the CLI's --json shape")
    formation_spec: dict[str, Any]
    string_spec: dict[str, Any]
    measured_mcap_url: str | None = Field(
        description="a calibration's run (the measurement it was fitted to) or a hindcast's"
        " (the record whose inputs it replayed): that window as an archive on /measured/*"
        " topics that opens beside the run's; null for other runs"
    )
    overlay_viewer_url: str | None = Field(
        description="a calibration's or a hindcast's run: opens the run and its measurement"
        " together in Lichtblick, each measured series plotted against the simulated one; an"
        " estimate's run: the estimate, its band and the measured downhole signals on the same"
        " axes;"
        " null otherwise"
    )


class RunList(BaseModel):
    runs: list[RunOut]
    limit: int
    offset: int
