"""GET /v1/runs/{id}/series: a run's time series, read from its MCAP archive, for plotting."""

from __future__ import annotations

import math
from typing import Annotated

from fastapi import APIRouter, HTTPException, Query, status

from ...db import runs_table
from ...plots.run_series import SERIES, run_series
from ...schemas.errors import NOT_FOUND
from ...schemas.series import RunSeries, SeriesOut
from ..deps import StateDep
from .runs import archive_file

router = APIRouter(prefix="/v1/runs", tags=["runs"])


def _finite(values: list[float]) -> list[float | None]:
    return [v if math.isfinite(v) else None for v in values]


@router.get("/{run_id}/series", response_model=RunSeries, responses=NOT_FOUND)
def get_run_series(
    run_id: str,
    state: StateDep,
    max_points: Annotated[
        int, Query(ge=10, le=100_000, description="at most this many points per series")
    ] = 2000,
) -> RunSeries:
    """Drive speed, bit speed, bit torque, motor torque and ROP (when the formation has an ROP
    model) against time (SI units), each sampled down to at most `max_points` by keeping
    every bucket's minimum and maximum."""
    row = runs_table.get_run(state.db, run_id)
    if row is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no run {run_id!r}")
    data = run_series(archive_file(state, row), max_points=max_points)
    return RunSeries(
        run_id=run_id,
        n_samples=data.n_samples,
        max_points=max_points,
        decimation="min-max" if data.decimated else "none",
        series={
            name: SeriesOut(
                unit=SERIES[name].unit,
                description=SERIES[name].description,
                t_s=s.t_s.tolist(),
                values=_finite(s.values.tolist()),
            )
            for name, s in data.series.items()
        },
    )
