"""GET /v1/runs/{id}/series: a run's time series, read from its MCAP archive, for plotting."""

from __future__ import annotations

import math
from typing import Annotated

from fastapi import APIRouter, HTTPException, Query, status

from ...db import runs_table
from ...plots.run_series import NotARunArchive, run_series
from ...schemas.errors import NOT_FOUND, ErrorBody, Responses
from ...schemas.series import RunSeries, SeriesOut
from ..deps import StateDep
from .runs import archive_file

router = APIRouter(prefix="/v1/runs", tags=["runs"])

SERIES_ERRORS: Responses = {
    **NOT_FOUND,
    500: {"model": ErrorBody, "description": "the run's archive is not a run archive of a known"
          " kind (the message says what it holds)"},
}  # fmt: skip


def _finite(values: list[float]) -> list[float | None]:
    return [v if math.isfinite(v) else None for v in values]


@router.get("/{run_id}/series", response_model=RunSeries, responses=SERIES_ERRORS)
def get_run_series(
    run_id: str,
    state: StateDep,
    max_points: Annotated[
        int, Query(ge=10, le=100_000, description="at most this many points per series")
    ] = 2000,
) -> RunSeries:
    """A run's series against time (SI units), each sampled down to at most `max_points` by
    keeping every bucket's minimum and maximum. Which series, by the archive's kind: a
    simulation's or a hindcast's drive speed, bit speed, bit torque, motor torque and ROP
    (when the formation has an ROP model); an estimate's top speed, surface torque, the
    estimated bit speed and torque on bit with their band (`_lo_`, `_hi_`) and what the
    record measured (`measured_`); a stream's surface signals and its live estimate.

    A run whose archive is not a run archive of a known kind is a 500 with a message: the
    file is the server's own, the request is not at fault and cannot be corrected."""
    row = runs_table.get_run(state.db, run_id)
    if row is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no run {run_id!r}")
    try:
        data = run_series(archive_file(state, row), max_points=max_points)
    except NotARunArchive as exc:
        raise HTTPException(
            status.HTTP_500_INTERNAL_SERVER_ERROR, f"run {run_id}'s archive: {exc}"
        ) from exc
    return RunSeries(
        run_id=run_id,
        kind=data.kind,
        n_samples=data.n_samples,
        max_points=max_points,
        decimation="min-max" if data.decimated else "none",
        series={
            name: SeriesOut(
                unit=data.specs[name].unit,
                description=data.specs[name].description,
                t_s=s.t_s.tolist(),
                values=_finite(s.values.tolist()),
            )
            for name, s in data.series.items()
        },
    )
