"""POST /v1/streams: what a live stream is opened with."""

from __future__ import annotations

from typing import Any

from pydantic import Field

from ..schemas.common import Strict


class StreamUnits(Strict):
    """The units the samples come in (any of simcore.units' registry for the quantity)."""

    time: str = "s"
    top_speed: str = "rpm"
    surface_torque: str = "N m"


class StreamOpen(Strict):
    """A stream of a model's surface signals; a formation (and string) for the advice."""

    model: dict[str, Any] | str = Field(
        description="the model {string, formation, drive, wob_n}, or a calibrated model's name"
    )
    sample_hz: float = Field(gt=0, description="the samples' rate; they sit on its grid [Hz]")
    units: StreamUnits = Field(default_factory=StreamUnits)
    formation: str | None = Field(None, description="for the advice: the stored stick-slip map")
    string: str | None = Field(None, description="the map's string (name or key), if several")
    strategy: str = Field("min_change", description="the recommendation's strategy")
    wob_kn: float | None = Field(None, ge=0, le=1e4, description="WOB now; default the model's")
    sensor_time_constant_s: float = Field(0.0, ge=0, le=60)
    speed_noise_rpm: float | None = Field(None, gt=0, le=1e4, description="default: first batch")
    torque_noise_nm: float | None = Field(None, gt=0, le=1e7, description="default: first batch")
    bit_torque_time_s: float | None = Field(None, gt=0, le=1e6)
    band_sigma: float = Field(2.0, gt=0, le=10)
    stick_threshold_rpm: float = Field(1.0, ge=0, le=1000)
    severity_window_s: float = Field(10.0, gt=0, le=3600)
    archive: bool = Field(True, description="archive the stream to MCAP as it runs")
