"""A run's time series sampled down for plotting (GET /v1/runs/{id}/series)."""

from __future__ import annotations

from pydantic import BaseModel, Field


class SeriesOut(BaseModel):
    unit: str = Field(description="SI unit of `values`")
    description: str
    t_s: list[float] = Field(description="simulated time of each kept sample [s]")
    values: list[float | None] = Field(description="null where the sample was not finite")


class RunSeries(BaseModel):
    run_id: str
    kind: str = Field(
        description="the archive's kind: 'simulation' (a hindcast's too), 'estimate', 'stream';"
        " it decides which series there are"
    )
    n_samples: int = Field(description="samples per channel in the archive")
    max_points: int = Field(description="at most this many points per series are returned")
    decimation: str = Field(
        description="'none' (every sample) or 'min-max' (each bucket's extremes, in time"
        " order, so stick phases and torque peaks survive)"
    )
    series: dict[str, SeriesOut]
